#pragma once
/// @file
/// The building suite: Table 3.1 over a seeded family of buildings (core/building_family) with sketched graphs
/// (sketch.hpp), and optionally real maps with sketched copies of their hand-made graphs, plus a pooled paired
/// test over all of them. Every (building, start) run is independent, so the runs are spread over threads; the
/// results are the same for any thread count.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/explore/benchmark.hpp"
#include "hnav/explore/sketch.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {

/// One map of the suite with the graph the strategies are given.
struct SuiteCase {
  std::string name;   ///< "building 7" or the real map's name
  std::string kind;   ///< building kind ("corridor", …) or "real"
  OccupancyGrid map;
  TopoMetricGraph graph;
};

/// Building `seed` of the family (kind buildingKindOfSeed(seed)) with its person-sketched graph (sketch seeded
/// by the building seed too). Throws InputError for invalid sketch options or a resolution outside [0.01, 0.1].
SuiteCase makeBuildingCase(std::uint64_t seed, const SketchOptions& sketch, double resolution = 0.05);

/// A real map with a sketched copy (sketchGraph, seeded by `seed`) of its hand-made graph.
SuiteCase makeRealCase(const std::string& name, OccupancyGrid map, const TopoMetricGraph& graph,
                       const SketchOptions& sketch, std::uint64_t seed);

/// Options of runSuite().
struct SuiteOptions {
  BenchmarkOptions bench;  ///< starts per map, start seed, simulator and strategy options, extra node noise
  int threads = 1;         ///< worker threads, 1..256; results do not depend on it

  /// True when bench is valid and threads in 1..256; otherwise false with the reason in *why.
  bool isValid(std::string* why) const;
};

/// Pooled results and the issue-15 targets.
struct SuitePooled {
  int maps = 0, runs = 0;
  PairedTTest runs_test;      ///< over every run: relative difference (greedy − tsp) / greedy against 0
  double mean_run_gain_percent = 0.0;
  PairedTTest maps_test;      ///< over maps: each map's gain (percent) against 0 (maps are independent)
  double mean_map_gain_percent = 0.0;
  double worst_map_gain_percent = 0.0;
  int maps_better = 0;        ///< maps with gain > 0
  int maps_significant = 0;   ///< maps with gain > 0 and p < 0.05
  double explored_fraction_min = 1.0;
  int failures = 0;
  nlohmann::json toJson() const;
};

/// Everything a suite run measured.
struct SuiteSummary {
  std::vector<std::string> names, kinds;
  std::vector<int> nodes, edges;
  std::vector<BenchmarkSummary> maps;  ///< one Table 3.1 row per case, in case order
  SuitePooled pooled;
  /// {"maps": [{name, kind, nodes, edges, …BenchmarkSummary}], "pooled": …, "targets": {…}}.
  nlohmann::json toJson() const;
  /// Table 3.1 per map and the pooled rows as a markdown table.
  std::string toMarkdown() const;
};

/// Pooled statistics of per-map summaries.
SuitePooled poolSuite(const std::vector<BenchmarkSummary>& maps);

/// Runs both strategies from options.bench.starts seeded starts on every case, over options.threads threads.
/// Throws InputError("suite options", …) when !options.isValid(); an exception in a run is rethrown.
SuiteSummary runSuite(const std::vector<SuiteCase>& cases, const SuiteOptions& options, Progress* progress = nullptr);

}  // namespace hnav::explore
