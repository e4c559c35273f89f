// Exact solves of generated instance families (issue 20): the root bound, its gap to the optimum, the
// branch-and-bound nodes and the CPU time per family and seed. Every instance is generated from its seed (none is
// stored): integer costs, nint of the Euclidean distance as TSPLIB's EUC_2D.
// Families: uniform (n points in a 10^6 square, as Concorde's `-k`), clustered (n/10 normal clusters, as the DIMACS
// challenge's portcgen), grid (a 14 × 14 lattice of spacing 10 rattled by up to ±4 per coordinate, like rat195) and
// drill (two-row chip footprints of pins 100 apart, like the drilling boards pcb442 and d198).
// Seeds 1–5 are the tuning set; 11–15, 21–25, 31–35, 41–45, 51–55, 56–60, 61–65 and 66–70 report sets, each used once
// (docs/benchmarks.md). HNAV_TSP_BENCH_LIMIT_S (seconds, default 3600) sets each solve's wall-clock limit:
//   build/release/bin/bench_tsp --benchmark_filter='exactFamily/.*/(1|2|3|4|5)/'      (tuning)
//   build/release/bin/bench_tsp --benchmark_filter='exactFamily/.*/(66|67|68|69|70)/' (latest report set)

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hnav/tsp/solver.hpp"

namespace {

using namespace hnav::tsp;
using Point = std::pair<double, double>;

/// TSPLIB EUC_2D costs (nint of the distance) between the points.
TspProblem euclideanInstance(const std::vector<Point>& points, const std::string& name) {
  const int n = static_cast<int>(points.size());
  std::vector<double> costs(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double dx = points[i].first - points[j].first;
      const double dy = points[i].second - points[j].second;
      costs[static_cast<std::size_t>(i) * n + j] = i == j ? 0.0 : std::floor(std::sqrt(dx * dx + dy * dy) + 0.5);
    }
  }
  return TspProblem::fromMatrix(n, std::move(costs), name);
}

std::vector<Point> uniformPoints(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1e6);
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {std::floor(u(rng)), std::floor(u(rng))};
  return p;
}

std::vector<Point> clusteredPoints(int n, std::mt19937_64& rng) {
  const std::vector<Point> centres = uniformPoints(std::max(1, n / 10), rng);
  std::normal_distribution<double> offset(0.0, 1e6 / std::sqrt(static_cast<double>(n)));
  std::uniform_int_distribution<std::size_t> pick(0, centres.size() - 1);
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) {
    const Point& c = centres[pick(rng)];
    q = {std::floor(c.first + offset(rng)), std::floor(c.second + offset(rng))};
  }
  return p;
}

std::vector<Point> gridPoints(int side, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> jitter(-4, 4);
  std::vector<Point> p;
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) p.emplace_back(10.0 * c + jitter(rng), 10.0 * r + jitter(rng));
  return p;
}

std::vector<Point> drillPoints(int n, std::mt19937_64& rng) {
  // Chips: two parallel rows of 4–12 pins 100 apart, the rows 300 apart, horizontal or vertical, placed on a
  // 100-lattice of a 4000 × 3000 board; pins that coincide with earlier ones are dropped.
  std::uniform_int_distribution<int> pins(4, 12);
  std::uniform_int_distribution<int> gx(0, 40);
  std::uniform_int_distribution<int> gy(0, 30);
  std::bernoulli_distribution vertical(0.3);
  std::set<Point> seen;
  std::vector<Point> p;
  while (static_cast<int>(p.size()) < n) {
    const int len = pins(rng);
    const double x0 = 100.0 * gx(rng);
    const double y0 = 100.0 * gy(rng);
    const bool down = vertical(rng);
    for (int row = 0; row < 2; ++row) {
      for (int k = 0; k < len && static_cast<int>(p.size()) < n; ++k) {
        const double along = 100.0 * k;
        const double across = 300.0 * row;
        const Point q = down ? Point{x0 + across, y0 + along} : Point{x0 + along, y0 + across};
        if (seen.insert(q).second) p.push_back(q);
      }
    }
  }
  return p;
}

/// The instance of a family (see the file comment) with n cities (grid: the nearest square) from the seed.
TspProblem familyInstance(const std::string& family, int n, int seed) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(n));
  const std::string name = family + std::to_string(n) + "_" + std::to_string(seed);
  if (family == "clustered") return euclideanInstance(clusteredPoints(n, rng), name);
  if (family == "grid") {
    const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
    return euclideanInstance(gridPoints(side, rng), name);
  }
  if (family == "drill") return euclideanInstance(drillPoints(n, rng), name);
  return euclideanInstance(uniformPoints(n, rng), name);
}

/// The wall-clock limit of one solve: HNAV_TSP_BENCH_LIMIT_S when set to a positive number, else 3600 s.
double familyBenchLimitSeconds() {
  const char* text = std::getenv("HNAV_TSP_BENCH_LIMIT_S");
  const double value = text != nullptr ? std::atof(text) : 0.0;
  return value > 0.0 ? value : 3600.0;
}

/// One exact solve (wall-clock limit familyBenchLimitSeconds(): the CPU time is the measure, and other load
/// stretches the wall); counters:
/// root bound, root gap to the best tour in percent (to the optimum when proved), the LK start's gap to the same
/// tour in percent, the root LK run's gain in percent of it, nodes, cuts, proved, and the CPU profile (root, LP,
/// separation, strong branching).
void exactFamily(benchmark::State& state, const std::string& family, int n, int seed) {
  const TspProblem problem = familyInstance(family, n, seed);
  TspSolverOptions options;
  options.method = SolveMethod::kExact;
  options.time_limit_s = familyBenchLimitSeconds();
  options.tune_allocator = true;
  TspSummary summary;
  for (auto _ : state) {
    summary = TspSolver::solve(problem, options);
    benchmark::DoNotOptimize(summary.tour.data());
  }
  state.counters["n"] = problem.size();
  state.counters["length"] = summary.length;
  state.counters["root_bound"] = summary.root_bound;
  state.counters["root_gap_pct"] =
      summary.length > 0.0 ? 100.0 * (summary.length - summary.root_bound) / summary.length : 0.0;
  state.counters["lk_gap_pct"] =
      summary.length > 0.0 ? 100.0 * (summary.lk_length - summary.length) / summary.length : 0.0;
  state.counters["nodes"] = static_cast<double>(summary.nodes);
  state.counters["lp_s"] = summary.lp_seconds;
  state.counters["separation_s"] = summary.separation_seconds;
  state.counters["strong_s"] = summary.strong_seconds;
  state.counters["cuts"] = static_cast<double>(summary.cuts);
  state.counters["rows_max"] = static_cast<double>(summary.lp_rows_max);
  state.counters["rows_mean"] = summary.lp_rows_mean;
  state.counters["proved"] = summary.optimal ? 1 : 0;
  state.counters["root_s"] = summary.root_seconds;
  state.counters["node_fixed"] = static_cast<double>(summary.node_fixed);
  state.counters["root_lk_gain_pct"] = summary.length > 0.0 ? 100.0 * summary.root_lk_gain / summary.length : 0.0;
}

/// Registers family/n/seed for the tuning seeds 1–5 and the report seeds 11–15, 21–25, 31–35, 41–45, 51–55, 56–60,
/// 61–65, 66–70, 71–75.
const bool kRegistered = [] {
  const std::vector<std::pair<std::string, int>> families = {
      {"uniform", 200}, {"uniform", 300}, {"clustered", 200}, {"grid", 196}, {"drill", 200}};
  for (const auto& [family, n] : families) {
    for (int seed : {1, 2, 3, 4, 5, 11, 12, 13, 14, 15, 21, 22, 23, 24, 25, 31, 32, 33, 34, 35, 41, 42, 43, 44, 45,
                     51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
                     71, 72, 73, 74, 75}) {
      const std::string name = "exactFamily/" + family + "/" + std::to_string(n) + "/" + std::to_string(seed);
      benchmark::RegisterBenchmark(name.c_str(), [family = family, n = n, seed](benchmark::State& s) {
        exactFamily(s, family, n, seed);
      })->Unit(benchmark::kSecond)->MeasureProcessCPUTime()->Iterations(1);
    }
  }
  return true;
}();

}  // namespace
