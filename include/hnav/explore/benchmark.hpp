#pragma once
/// @file
/// The experiments of ch. 3.4: seeded artificial maps with graphs (Fig. 3.4a–d), seeded start positions, both
/// strategies from each start, and the paired statistics of Table 3.1 (mean difference, gain, two-sided p).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/core/floor_plan.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {

/// Result of a paired two-sided t-test of a − b.
struct PairedTTest {
  int n = 0;
  double mean_difference = 0.0;  ///< mean(a − b)
  double std_difference = 0.0;   ///< sample standard deviation of a − b
  double t = 0.0;
  double p_value = 1.0;          ///< two-sided; 1 when n < 2, 0 when all differences are equal and non-zero
};

/// Paired t-test on equally long samples (throws std::logic_error when the sizes differ).
PairedTTest pairedTTest(const std::vector<double>& a, const std::vector<double>& b);

/// Regularised incomplete beta function I_x(a, b) (continued fraction), for x in [0, 1], a, b > 0.
double regularizedIncompleteBeta(double a, double b, double x);

/// CDF of Student's t distribution with `dof` degrees of freedom.
double studentTCdf(double t, double dof);

/// Two-sided 95 % quantile of Student's t (for confidence intervals), dof ≥ 1.
double studentT975(double dof);

/// A generated map with the graph a person would draw for it.
struct ArtificialMap {
  std::string name;
  FloorPlan plan;
  TopoMetricGraph graph;
};

/// Map 1–4 of Fig. 3.4 (different connectedness), from generateFloorPlan: 1 a tree of small rooms, 2 small
/// rooms with many loops, 3 few large rooms (nearly open space), 4 a long building with some loops.
/// Throws InputError for an index outside 1..4 or a resolution outside [0.01, 0.15] m (walls are 0.15 m thick).
ArtificialMap makeArtificialMap(int index, std::uint64_t seed, double resolution = 0.05);

/// `count` seeded start positions: free cells at least `clearance_m` from walls, in the connected free region
/// (for a robot of `robot_radius_m`) that holds most explore-nodes. Throws InputError when there is none.
std::vector<Eigen::Vector2d> randomStarts(const OccupancyGrid& truth, const TopoMetricGraph& graph, int count,
                                          std::uint64_t seed, double clearance_m = 0.5,
                                          double robot_radius_m = 0.2);

/// Options of runBenchmark().
struct BenchmarkOptions {
  int starts = 10;                 ///< seeded start positions
  std::uint64_t seed = 1;
  SimulatorOptions simulator;      ///< return_to_start is copied into the tour options
  TourGuidedOptions tour_guided;
  FrontierCostWeights greedy_weights;
  double node_noise_sigma_m = 0.0; ///< Gaussian noise on node positions (Fig. 3.7); lengths become Euclidean
  /// Diagnosis only: with node noise, this part of the TSP-guided run works from the noise-free graph
  /// (noise_oracle.hpp); kNone for every measurement of the strategy itself.
  NoiseOracle noise_oracle = NoiseOracle::kNone;
  /// The TSP-guided strategy is told the extra noise it runs under (tour_guided.declared_noise_m becomes
  /// node_noise_sigma_m), as a user would say how rough a sketch is; false: declared_noise_m as given.
  bool declare_noise = true;

  /// True for 1..100000 starts, valid simulator, strategy and greedy options and a sigma in [0, 1e6] m;
  /// otherwise false with the reason in *why.
  bool isValid(std::string* why) const;
};

/// One start of the benchmark: both runs.
struct BenchmarkRun {
  Eigen::Vector2d start{0.0, 0.0};  ///< metres
  SimulationSummary greedy, tsp;
};

/// Table 3.1 for one map.
struct BenchmarkSummary {
  std::vector<BenchmarkRun> runs;
  PairedTTest test;                  ///< greedy − tsp
  double mean_greedy_m = 0.0, mean_tsp_m = 0.0;
  double gain_percent = 0.0;         ///< 100 · mean(greedy − tsp) / mean(greedy)
  double tsp_relative_mean = 0.0;    ///< mean(tsp / greedy) in percent (Fig. 3.6)
  double tsp_relative_ci95 = 0.0;    ///< half width of its 95 % confidence interval, percent
  double explored_fraction_min = 1.0;
  double tsp_seconds = 0.0;          ///< mean TSP time per run
  int failures = 0;                  ///< runs that did not succeed (either strategy)
  nlohmann::json toJson() const;
};

/// Adds seeded Gaussian noise of sigma metres to every node position (edge lengths become Euclidean).
TopoMetricGraph perturbGraph(const TopoMetricGraph& graph, double sigma_m, std::uint64_t seed);

/// The seeded starts of a benchmark (randomStarts with options.starts and options.seed, 0.5 m clearance).
std::vector<Eigen::Vector2d> benchmarkStarts(const OccupancyGrid& truth, const TopoMetricGraph& graph,
                                             const BenchmarkOptions& options);

/// Both strategies from start number k (its noisy graph is seeded by options.seed and k). Independent of every
/// other start, so starts may run in parallel. Options are not validated here.
BenchmarkRun runBenchmarkStart(const OccupancyGrid& truth, const TopoMetricGraph& graph,
                               const BenchmarkOptions& options, const Eigen::Vector2d& start, int k);

/// Table 3.1 statistics of the runs (in their order).
BenchmarkSummary summarizeBenchmark(std::vector<BenchmarkRun> runs);

/// Runs both strategies from each start. Throws InputError("benchmark options", …) when !options.isValid().
BenchmarkSummary runBenchmark(const OccupancyGrid& truth, const TopoMetricGraph& graph,
                              const BenchmarkOptions& options, Progress* progress = nullptr);

/// One point of the noise sweep (Fig. 3.7): the benchmark with Gaussian noise of sigma_m on the node positions.
struct NoiseRun {
  double sigma_m = 0.0;
  BenchmarkSummary summary;
  /// {"sigma_m", "gain_percent", "p_value", "mean_difference_m", "tsp_relative_percent",
  /// "tsp_relative_ci95_percent", "explored_fraction_min", "failures", "runs"}.
  nlohmann::json toJson() const;
};

/// runBenchmark once per sigma (metres, in order) with options.node_noise_sigma_m set to it.
std::vector<NoiseRun> runNoiseSweep(const OccupancyGrid& truth, const TopoMetricGraph& graph, BenchmarkOptions options,
                                    const std::vector<double>& sigmas_m, Progress* progress = nullptr);

}  // namespace hnav::explore
