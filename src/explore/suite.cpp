#include "hnav/explore/suite.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <thread>

#include "hnav/core/building_family.hpp"
#include "hnav/core/error.hpp"

namespace hnav::explore {

SuiteCase makeBuildingCase(std::uint64_t seed, const SketchOptions& sketch, double resolution) {
  BuildingOptions b;
  b.kind = buildingKindOfSeed(seed);
  b.seed = seed;
  b.resolution = resolution;
  SuiteCase c;
  c.name = "building " + std::to_string(seed);
  c.kind = toString(b.kind);
  const FloorPlan plan = generateBuilding(b);
  c.graph = sketchGraph(idealSketch(plan, sketch), plan.map, sketch, seed);
  c.map = plan.map;
  return c;
}

SuiteCase makeRealCase(const std::string& name, OccupancyGrid map, const TopoMetricGraph& graph,
                       const SketchOptions& sketch, std::uint64_t seed) {
  SuiteCase c;
  c.name = name;
  c.kind = "real";
  c.graph = sketchGraph(graph, map, sketch, seed);
  c.map = std::move(map);
  return c;
}

bool SuiteOptions::isValid(std::string* why) const {
  std::string inner;
  if (!bench.isValid(&inner)) {
    if (why != nullptr) *why = "bench: " + inner;
    return false;
  }
  return checkRange(threads, 1, 256, "threads", why);
}

namespace {

nlohmann::json testJson(const PairedTTest& t) {
  return {{"n", t.n}, {"mean_difference", t.mean_difference}, {"std_difference", t.std_difference},
          {"t", std::isfinite(t.t) ? nlohmann::json(t.t) : nlohmann::json(nullptr)}, {"p_value", t.p_value}};
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// p values keep two significant digits however small they are.
std::string pValue(double p) {
  std::ostringstream s;
  if (p >= 0.001) s << std::fixed << std::setprecision(p >= 0.01 ? 2 : 3) << p;
  else s << std::scientific << std::setprecision(1) << p;
  return s.str();
}

}  // namespace

nlohmann::json SuitePooled::toJson() const {
  return {{"maps", maps},
          {"runs", runs},
          {"runs_test", testJson(runs_test)},
          {"mean_run_gain_percent", mean_run_gain_percent},
          {"maps_test", testJson(maps_test)},
          {"mean_map_gain_percent", mean_map_gain_percent},
          {"worst_map_gain_percent", worst_map_gain_percent},
          {"maps_better", maps_better},
          {"maps_significant", maps_significant},
          {"explored_fraction_min", explored_fraction_min},
          {"failures", failures}};
}

SuitePooled poolSuite(const std::vector<BenchmarkSummary>& maps) {
  SuitePooled out;
  std::vector<double> run_gain, map_gain;
  for (const BenchmarkSummary& m : maps) {
    for (const BenchmarkRun& r : m.runs) {
      run_gain.push_back(100.0 * (r.greedy.travelled_m - r.tsp.travelled_m) / std::max(1e-9, r.greedy.travelled_m));
    }
    map_gain.push_back(m.gain_percent);
    out.maps_better += m.gain_percent > 0 ? 1 : 0;
    out.maps_significant += m.gain_percent > 0 && m.test.p_value < 0.05 ? 1 : 0;
    out.explored_fraction_min = std::min(out.explored_fraction_min, m.explored_fraction_min);
    out.failures += m.failures;
  }
  out.maps = static_cast<int>(maps.size());
  out.runs = static_cast<int>(run_gain.size());
  out.runs_test = pairedTTest(run_gain, std::vector<double>(run_gain.size(), 0.0));
  out.mean_run_gain_percent = out.runs_test.mean_difference;
  out.maps_test = pairedTTest(map_gain, std::vector<double>(map_gain.size(), 0.0));
  out.mean_map_gain_percent = out.maps_test.mean_difference;
  out.worst_map_gain_percent = map_gain.empty() ? 0.0 : *std::min_element(map_gain.begin(), map_gain.end());
  return out;
}

nlohmann::json SuiteSummary::toJson() const {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < maps.size(); ++i) {
    nlohmann::json row = maps[i].toJson();
    row["name"] = names[i];
    row["kind"] = kinds[i];
    row["nodes"] = nodes[i];
    row["edges"] = edges[i];
    rows.push_back(std::move(row));
  }
  const SuitePooled& p = pooled;
  const double share = p.maps > 0 ? static_cast<double>(p.maps_better) / p.maps : 0.0;
  const nlohmann::json targets = {
      {"pooled_p_below_0_05", p.maps_test.p_value < 0.05 && p.mean_map_gain_percent > 0},
      {"maps_better_share", share},
      {"maps_better_at_least_75_percent", share >= 0.75},
      {"mean_gain_at_least_5_percent", p.mean_map_gain_percent >= 5.0},
      {"never_worse_than_3_percent", p.worst_map_gain_percent >= -3.0},
      {"explored_at_least_99_percent", p.explored_fraction_min >= 0.99}};
  return {{"maps", rows}, {"pooled", p.toJson()}, {"targets", targets}};
}

std::string SuiteSummary::toMarkdown() const {
  std::ostringstream s;
  s << "| map | kind | nodes | greedy mean | TSP-guided mean | gain | p (paired, two-sided) | TSP shorter from | "
       "re-plans | explored (min) |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const BenchmarkSummary& m = maps[i];
    int shorter = 0, replans = 0;
    for (const BenchmarkRun& r : m.runs) {
      shorter += r.tsp.travelled_m < r.greedy.travelled_m ? 1 : 0;
      if (r.tsp.strategy_details.is_object()) replans += r.tsp.strategy_details.value("replans", 0);
    }
    s << "| " << names[i] << " | " << kinds[i] << " | " << nodes[i] << " | " << fixed(m.mean_greedy_m, 1) << " m | "
      << fixed(m.mean_tsp_m, 1) << " m | " << fixed(m.gain_percent, 1) << " % | " << pValue(m.test.p_value) << " | "
      << shorter << " of " << m.runs.size() << " | " << replans << " | "
      << fixed(100.0 * m.explored_fraction_min, 2) << " % |\n";
  }
  const SuitePooled& p = pooled;
  s << "\nPooled over " << p.maps << " maps (" << p.runs << " paired runs): mean gain per map "
    << fixed(p.mean_map_gain_percent, 1) << " % (t-test over maps p = " << pValue(p.maps_test.p_value)
    << "), per run " << fixed(p.mean_run_gain_percent, 1) << " % (p = " << pValue(p.runs_test.p_value)
    << "); TSP-guided shorter on " << p.maps_better << " of " << p.maps << " maps (significantly on "
    << p.maps_significant << "), worst map " << fixed(p.worst_map_gain_percent, 1) << " %, explored ≥ "
    << fixed(100.0 * p.explored_fraction_min, 2) << " %, failures " << p.failures << ".\n";
  // Every failed run by name, so a run that hit the time limit (a strategy driving on without end) is never
  // hidden in a mean.
  for (std::size_t i = 0; i < maps.size(); ++i) {
    for (std::size_t k = 0; k < maps[i].runs.size(); ++k) {
      for (const SimulationSummary* r : {&maps[i].runs[k].greedy, &maps[i].runs[k].tsp}) {
        if (r->success) continue;
        s << "\nFailed: " << names[i] << ", start " << k << ", " << r->strategy << ": " << r->termination << " after "
          << fixed(r->simulated_s, 0) << " s, " << fixed(r->travelled_m, 1) << " m, "
          << fixed(100.0 * r->explored_fraction, 2) << " % explored.\n";
      }
    }
  }
  return s.str();
}

SuiteSummary runSuite(const std::vector<SuiteCase>& cases, const SuiteOptions& options, Progress* progress) {
  requireValid(options, "suite options");
  struct Task {
    std::size_t map;
    int k;
    Eigen::Vector2d start;
  };
  std::vector<Task> tasks;
  std::vector<std::vector<BenchmarkRun>> runs(cases.size());
  for (std::size_t m = 0; m < cases.size(); ++m) {
    const auto starts = benchmarkStarts(cases[m].map, cases[m].graph, options.bench);
    runs[m].resize(starts.size());
    for (std::size_t k = 0; k < starts.size(); ++k) tasks.push_back({m, static_cast<int>(k), starts[k]});
  }
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards done, error and progress
  std::size_t done = 0;
  std::exception_ptr error;
  auto work = [&] {
    for (std::size_t t = next++; t < tasks.size(); t = next++) {
      const Task& task = tasks[t];
      try {
        const SuiteCase& c = cases[task.map];
        BenchmarkRun run = runBenchmarkStart(c.map, c.graph, options.bench, task.start, task.k);
        for (SimulationSummary* s : {&run.greedy, &run.tsp}) {  // keep the numbers, not hundreds of maps
          s->final_map = OccupancyGrid();
          s->trajectory.clear();
          s->progress.clear();
        }
        runs[task.map][static_cast<std::size_t>(task.k)] = std::move(run);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = tasks.size();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress != nullptr) progress->update(static_cast<double>(done) / static_cast<double>(tasks.size()), "exploring");
    }
  };
  const int threads = std::min<int>(options.threads, static_cast<int>(std::max<std::size_t>(1, tasks.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  if (progress != nullptr) progress->finish();
  SuiteSummary out;
  for (std::size_t m = 0; m < cases.size(); ++m) {
    out.names.push_back(cases[m].name);
    out.kinds.push_back(cases[m].kind);
    out.nodes.push_back(cases[m].graph.numNodes());
    out.edges.push_back(static_cast<int>(cases[m].graph.edges().size()));
    out.maps.push_back(summarizeBenchmark(std::move(runs[m])));
  }
  out.pooled = poolSuite(out.maps);
  return out;
}

}  // namespace hnav::explore
