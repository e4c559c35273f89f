#include "hnav/explore/benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"

namespace hnav::explore {

ArtificialMap makeArtificialMap(int index, std::uint64_t seed, double resolution) {
  std::string why;
  if (!checkRange(resolution, 0.01, 0.15, "resolution", &why)) throw InputError("artificial map", why);
  FloorPlanOptions o;
  o.resolution = resolution;
  o.seed = seed;
  ArtificialMap out;
  switch (index) {
    case 1:  // a tree of small rooms: every room has one way in
      o.min_room_m = 3.0, o.max_room_m = 6.0, o.extra_door_probability = 0.0;
      break;
    case 2:  // small rooms with many loops
      o.min_room_m = 2.5, o.max_room_m = 5.0, o.extra_door_probability = 0.7;
      break;
    case 3:  // few large rooms: close to one open space
      o.min_room_m = 6.0, o.max_room_m = 13.0, o.extra_door_probability = 0.5;
      break;
    case 4:  // a long building, some loops
      o.width_m = 36.0, o.height_m = 10.0, o.min_room_m = 3.0, o.max_room_m = 6.0, o.extra_door_probability = 0.2;
      break;
    default:
      throw InputError("artificial map", "index must be 1..4, not " + std::to_string(index));
  }
  out.name = "map" + std::to_string(index);
  out.plan = generateFloorPlan(o);
  out.graph = graphFromFloorPlan(out.plan);
  return out;
}

std::vector<Eigen::Vector2d> randomStarts(const OccupancyGrid& truth, const TopoMetricGraph& graph, int count,
                                          std::uint64_t seed, double clearance_m, double robot_radius_m) {
  // Label the connected regions of the robot's free space that hold explore-nodes; keep the one with most.
  Grid2D<int> region(truth.width(), truth.height(), -1);
  std::map<int, int> nodes_in_region;
  for (const int v : graph.exploreNodes()) {
    const auto c = truth.worldToCell(graph.nodes()[v].position);
    if (!c) continue;
    if (region[*c] < 0) {
      const GridMask reach = reachableFreeSpace(truth, *c, robot_radius_m);
      if (!reach[*c]) continue;  // node on furniture or a wall
      for (std::size_t i = 0; i < reach.size(); ++i) {
        if (reach[i]) region[i] = v;
      }
    }
    ++nodes_in_region[region[*c]];
  }
  int best = -1, most = 0;
  for (const auto& [r, n] : nodes_in_region) {
    if (n > most) most = n, best = r;
  }
  const GridMask clear = inflateObstacles(truth.obstacleMask(), clearance_m / truth.resolution());
  std::vector<Cell> candidates;
  for (std::size_t i = 0; i < region.size(); ++i) {
    if (best >= 0 && region[i] == best && !clear[i]) candidates.push_back(region.cellOf(i));
  }
  if (candidates.empty()) {
    throw InputError("graph", "no free cell at least " + std::to_string(clearance_m) +
                                  " m from walls in the region of the explore-nodes");
  }
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
  std::vector<Eigen::Vector2d> starts;
  for (int k = 0; k < count; ++k) starts.push_back(truth.cellToWorld(candidates[pick(rng)]));
  return starts;
}

TopoMetricGraph perturbGraph(const TopoMetricGraph& graph, double sigma_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  TopoMetricGraph out;
  for (GraphNode n : graph.nodes()) {
    if (sigma_m > 0) n.position += Eigen::Vector2d(noise(rng), noise(rng));
    out.addNode(n);
  }
  for (const GraphEdge& e : graph.edges()) out.addEdge(e.a, e.b, sigma_m > 0 ? -1.0 : e.length_m);
  return out;
}

nlohmann::json BenchmarkSummary::toJson() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const BenchmarkRun& r : runs) {
    rows.push_back({{"start", {r.start.x(), r.start.y()}},
                    {"greedy_m", r.greedy.travelled_m},
                    {"tsp_m", r.tsp.travelled_m},
                    {"greedy_explored_fraction", r.greedy.explored_fraction},
                    {"tsp_explored_fraction", r.tsp.explored_fraction},
                    {"greedy_success", r.greedy.success},
                    {"tsp_success", r.tsp.success},
                    {"greedy_termination", r.greedy.termination},
                    {"tsp_termination", r.tsp.termination},
                    {"tsp_seconds", r.tsp.strategy_details.value("tsp_seconds", 0.0)},
                    {"replans", r.tsp.strategy_details.value("replans", 0)},
                    {"reversals", r.tsp.strategy_details.value("reversals", 0)},
                    {"revisits", r.tsp.strategy_details.value("revisits", 0)},
                    {"anchor_moves", r.tsp.strategy_details.value("anchor_moves", 0)},
                    {"wall_side_moves", r.tsp.strategy_details.value("wall_side_moves", 0)},
                    {"corrected_edges", r.tsp.strategy_details.value("blocked_edges", nlohmann::json::array()).size() +
                                            r.tsp.strategy_details.value("lengthened_edges", nlohmann::json::array()).size()}});
  }
  return {{"runs", rows},
          {"mean_greedy_m", mean_greedy_m},
          {"mean_tsp_m", mean_tsp_m},
          {"mean_difference_m", test.mean_difference},
          {"gain_percent", gain_percent},
          {"t", std::isfinite(test.t) ? nlohmann::json(test.t) : nlohmann::json(nullptr)},
          {"p_value", test.p_value},
          {"tsp_relative_percent", tsp_relative_mean},
          {"tsp_relative_ci95_percent", tsp_relative_ci95},
          {"explored_fraction_min", explored_fraction_min},
          {"tsp_seconds", tsp_seconds},
          {"failures", failures}};
}

bool BenchmarkOptions::isValid(std::string* why) const {
  std::string inner;
  if (!simulator.isValid(&inner)) {
    if (why != nullptr) *why = "simulator: " + inner;
    return false;
  }
  if (!tour_guided.isValid(&inner)) {
    if (why != nullptr) *why = "tour_guided: " + inner;
    return false;
  }
  if (!greedy_weights.isValid(&inner)) {
    if (why != nullptr) *why = "greedy_weights: " + inner;
    return false;
  }
  // With declare_noise the sigma becomes the strategy's declared_noise_m, whose range is the narrower one.
  return checkRange(starts, 1, 100000, "starts", why) &&
         checkRange(node_noise_sigma_m, 0.0, declare_noise ? 1e3 : 1e6, "node_noise_sigma_m", why);
}

std::vector<Eigen::Vector2d> benchmarkStarts(const OccupancyGrid& truth, const TopoMetricGraph& graph,
                                             const BenchmarkOptions& options) {
  return randomStarts(truth, graph, options.starts, options.seed, 0.5, options.simulator.robot_radius_m);
}

BenchmarkRun runBenchmarkStart(const OccupancyGrid& truth, const TopoMetricGraph& graph,
                               const BenchmarkOptions& options, const Eigen::Vector2d& start, int k) {
  TourGuidedOptions tour = options.tour_guided;
  tour.tour.return_to_start = options.simulator.return_to_start;
  if (options.declare_noise) tour.declared_noise_m = options.node_noise_sigma_m;
  BenchmarkRun run;
  run.start = start;
  GreedyFrontier greedy(options.greedy_weights);
  run.greedy = simulateExploration(truth, start, greedy, options.simulator);
  TourGuided guided(perturbGraph(graph, options.node_noise_sigma_m, options.seed * 1000003u + static_cast<unsigned>(k)),
                    tour);
  if (options.noise_oracle != NoiseOracle::kNone) guided.setNoiseOracle(graph, options.noise_oracle);
  run.tsp = simulateExploration(truth, start, guided, options.simulator);
  return run;
}

BenchmarkSummary summarizeBenchmark(std::vector<BenchmarkRun> runs) {
  BenchmarkSummary out;
  std::vector<double> greedy_m, tsp_m, relative;
  const double n = static_cast<double>(runs.size());
  for (const BenchmarkRun& run : runs) {
    greedy_m.push_back(run.greedy.travelled_m);
    tsp_m.push_back(run.tsp.travelled_m);
    relative.push_back(100.0 * run.tsp.travelled_m / std::max(1e-9, run.greedy.travelled_m));
    out.explored_fraction_min =
        std::min({out.explored_fraction_min, run.greedy.explored_fraction, run.tsp.explored_fraction});
    out.failures += (run.greedy.success ? 0 : 1) + (run.tsp.success ? 0 : 1);
    if (run.tsp.strategy_details.is_object()) out.tsp_seconds += run.tsp.strategy_details.value("tsp_seconds", 0.0) / n;
  }
  out.runs = std::move(runs);
  for (std::size_t k = 0; k < out.runs.size(); ++k) {
    out.mean_greedy_m += greedy_m[k] / n;
    out.mean_tsp_m += tsp_m[k] / n;
    out.tsp_relative_mean += relative[k] / n;
  }
  out.test = pairedTTest(greedy_m, tsp_m);
  out.gain_percent = out.mean_greedy_m > 0 ? 100.0 * out.test.mean_difference / out.mean_greedy_m : 0.0;
  if (out.runs.size() > 1) {
    double ss = 0.0;
    for (const double r : relative) ss += (r - out.tsp_relative_mean) * (r - out.tsp_relative_mean);
    out.tsp_relative_ci95 = studentT975(n - 1.0) * std::sqrt(ss / (n - 1.0)) / std::sqrt(n);
  }
  return out;
}

BenchmarkSummary runBenchmark(const OccupancyGrid& truth, const TopoMetricGraph& graph,
                              const BenchmarkOptions& options, Progress* progress) {
  requireValid(options, "benchmark options");
  const std::vector<Eigen::Vector2d> starts = benchmarkStarts(truth, graph, options);
  std::vector<BenchmarkRun> runs;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    if (progress != nullptr) progress->update(static_cast<double>(k) / starts.size(), "exploring");
    runs.push_back(runBenchmarkStart(truth, graph, options, starts[k], static_cast<int>(k)));
  }
  if (progress != nullptr) progress->finish();
  return summarizeBenchmark(std::move(runs));
}

nlohmann::json NoiseRun::toJson() const {
  const BenchmarkSummary& s = summary;
  return {{"sigma_m", sigma_m}, {"gain_percent", s.gain_percent}, {"p_value", s.test.p_value},
          {"mean_difference_m", s.test.mean_difference}, {"tsp_relative_percent", s.tsp_relative_mean},
          {"tsp_relative_ci95_percent", s.tsp_relative_ci95}, {"explored_fraction_min", s.explored_fraction_min},
          {"failures", s.failures}, {"runs", s.toJson()["runs"]}};
}

std::vector<NoiseRun> runNoiseSweep(const OccupancyGrid& truth, const TopoMetricGraph& graph, BenchmarkOptions options,
                                    const std::vector<double>& sigmas_m, Progress* progress) {
  std::vector<NoiseRun> out;
  for (const double sigma : sigmas_m) {
    options.node_noise_sigma_m = sigma;
    out.push_back({sigma, runBenchmark(truth, graph, options, progress)});
  }
  return out;
}

}  // namespace hnav::explore
