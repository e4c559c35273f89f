// Google Benchmark programs for hnav::tsp: exact certification of TSPLIB instances (compare CPU time with the
// reference Concorde figures quoted in issue 3, or with `hnav tsp bench --concorde PATH`, which runs Concorde
// beside ours) and Lin–Kernighan on a280 and on 1,000 random uniform points.
// Run: build/release/bin/bench_tsp --benchmark_filter=exactTsplib   (needs $HNAV_DATA_DIR/tsplib); the 1,000-point
// LK references (60 s LK, 120 s exact bound) take about 3 minutes: --benchmark_filter=linKernighan|exactRandom

#include <benchmark/benchmark.h>

#include <optional>
#include <random>

#include "hnav/core/io.hpp"
#include "hnav/tsp/lin_kernighan.hpp"
#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"

namespace {

using namespace hnav::tsp;

/// Reads $HNAV_DATA_DIR/tsplib/<file>, or marks the benchmark skipped when it is absent.
std::optional<TspProblem> loadInstance(benchmark::State& state, const char* file) {
  const auto path = hnav::findDataFile(std::string("tsplib/") + file);
  if (!path) {
    state.SkipWithError("skipped: TSPLIB file not found");
    return std::nullopt;
  }
  return readTsplib(*path);
}

void exactTsplib(benchmark::State& state, const char* file) {
  const auto loaded = loadInstance(state, file);
  if (!loaded) return;
  const TspProblem& problem = *loaded;
  TspSolverOptions options;
  options.method = SolveMethod::kExact;
  options.time_limit_s = 120;
  options.tune_allocator = true;  // the benchmark owns its process, like the CLI: time what `hnav tsp` runs
  TspSummary summary;
  for (auto _ : state) {
    summary = TspSolver::solve(problem, options);
    benchmark::DoNotOptimize(summary.tour.data());
    benchmark::ClobberMemory();
  }
  state.counters["length"] = summary.length;
  state.counters["proved"] = summary.optimal ? 1 : 0;
  state.counters["nodes"] = static_cast<double>(summary.nodes);
  state.counters["cuts"] = static_cast<double>(summary.cuts);
  state.counters["rows_max"] = static_cast<double>(summary.lp_rows_max);
  state.counters["rows_mean"] = summary.lp_rows_mean;
}

void linKernighanTsplib(benchmark::State& state, const char* file, double optimum) {
  const auto loaded = loadInstance(state, file);
  if (!loaded) return;
  const TspProblem& problem = *loaded;
  LinKernighanOptions options;
  options.time_limit_s = 0.1;
  LinKernighanResult result;
  for (auto _ : state) {
    result = linKernighan(problem, options);
    benchmark::DoNotOptimize(result.route.data());
    benchmark::ClobberMemory();
  }
  state.counters["gap_percent"] = 100.0 * (result.length - optimum) / optimum;
}

/// The benchmark's random instance: n uniform points in the unit square (seed 7).
TspProblem uniformInstance(int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector2d> points(static_cast<std::size_t>(n));
  for (auto& p : points) p = Eigen::Vector2d(u(rng), u(rng));
  return TspProblem::fromPoints(points, "uniform");
}

/// LK for time_limit_s on the random instance; the counter is the tour length (compare the reference rows).
void linKernighanRandom(benchmark::State& state, double time_limit_s, long kicks) {
  const TspProblem problem = uniformInstance(static_cast<int>(state.range(0)));
  LinKernighanOptions options;
  options.time_limit_s = time_limit_s;
  options.max_kicks = kicks;
  LinKernighanResult result;
  for (auto _ : state) {
    result = linKernighan(problem, options);
    benchmark::DoNotOptimize(result.route.data());
    benchmark::ClobberMemory();
  }
  state.counters["length"] = result.length;
  state.counters["kicks"] = static_cast<double>(result.kicks);
}

/// The proved lower bound of a time-limited exact solve of the random instance (reference for the LK gap).
void exactRandomBound(benchmark::State& state) {
  const TspProblem problem = uniformInstance(static_cast<int>(state.range(0)));
  TspSolverOptions options;
  options.method = SolveMethod::kExact;
  options.time_limit_s = 120;
  options.tune_allocator = true;
  TspSummary summary;
  for (auto _ : state) summary = TspSolver::solve(problem, options);
  state.counters["lower_bound"] = summary.lower_bound;
  state.counters["length"] = summary.length;
  state.counters["proved"] = summary.optimal ? 1 : 0;
}

}  // namespace

BENCHMARK_CAPTURE(exactTsplib, kroA100, "kroA100.tsp")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(exactTsplib, ch130, "ch130.tsp")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(exactTsplib, a280, "a280.tsp")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(exactTsplib, pr76, "pr76.tsp")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK_CAPTURE(exactTsplib, ry48p, "ry48p.atsp")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(exactTsplib, p43, "p43.atsp")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(linKernighanTsplib, a280, "a280.tsp", 2579.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(linKernighanRandom, one_second, 1.0, -1)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
// References for the 1 s row (about 3 minutes together; filter them out for quick runs):
BENCHMARK_CAPTURE(linKernighanRandom, reference_60s, 60.0, 1000000)->Arg(1000)->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(exactRandomBound)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

