#include "hnav/explore/simulator.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <sstream>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/explore/decision.hpp"
#include "hnav/explore/simulated_robot.hpp"

namespace hnav::explore {

bool SimulatorOptions::isValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!laser.isValid(error)) return false;
  if (!checkRange(robot_radius_m, 0.0, 100.0, "robot_radius_m", error) ||
      !checkRange(speed_mps, 0.0, 1000.0, "speed_mps", error, true) ||
      !checkRange(decision_period_s, 0.0, 1e6, "decision_period_s", error, true) ||
      !checkRange(scan_rate_hz, 0.0, 1e3, "scan_rate_hz", error, true) ||
      !checkRange(min_frontier_size_m, 0.0, 1e4, "min_frontier_size_m", error) ||
      !checkRange(field_resolution_m, 0.0, 100.0, "field_resolution_m", error, true) ||
      !checkRange(max_time_s, 0.0, 1e9, "max_time_s", error, true) ||
      !checkRange(min_explored_fraction, 0.0, 1.0, "min_explored_fraction", error) ||
      !checkRange(progress_timeout_s, 0.0, 1e9, "progress_timeout_s", error) ||
      !checkRange(smoothing_lookahead_m, 0.0, 1e4, "smoothing_lookahead_m", error)) {
    return false;
  }
  if (std::isnan(observed_max_unknown_share) || observed_max_unknown_share > 1) {
    return fail("observed_max_unknown_share must be ≤ 1 (< 0: off)");
  }
  return true;
}

int SimulatorOptions::observedMaxUnknownCells(int cells) const {
  if (observed_max_unknown_share < 0) return -1;
  return static_cast<int>(std::floor(observed_max_unknown_share * cells + 1e-9));
}

int plannerFactor(const SimulatorOptions& options, double resolution_m) {
  return std::clamp(static_cast<int>(std::lround(options.field_resolution_m / resolution_m)), 1, 64);
}

DecisionRules decisionRules(const SimulatorOptions& options, double resolution_m) {
  DecisionRules rules;
  rules.min_frontier_cells =
      std::max(1, static_cast<int>(std::ceil(options.min_frontier_size_m / resolution_m - 1e-9)));
  const int factor = plannerFactor(options, resolution_m);
  rules.observed_max_unknown = options.observedMaxUnknownCells(factor * factor);
  rules.progress_timeout_s = options.progress_timeout_s;
  return rules;
}

nlohmann::json SimulationSummary::toJson() const {
  nlohmann::json samples = nlohmann::json::array();
  for (const ProgressSample& s : progress) samples.push_back({s.travelled_m, s.explored_m2});
  return {{"strategy", strategy},
          {"travelled_m", travelled_m},
          {"explored_fraction", explored_fraction},
          {"reachable_area_m2", reachable_area_m2},
          {"decisions", decisions},
          {"blacklisted", blacklisted},
          {"set_aside", set_aside},
          {"bumper_stops", bumper_stops},
          {"simulated_s", simulated_s},
          {"wall_s", wall_s},
          {"termination", termination},
          {"success", success},
          {"tsp", strategy_details},
          {"progress_m_m2", samples}};
}

GridMask reachableFreeSpace(const OccupancyGrid& truth, Cell start, double robot_radius_m) {
  const GridMask inflated = inflateObstacles(truth.obstacleMask(), robot_radius_m / truth.resolution());
  GridMask open(truth.width(), truth.height(), 0);
  for (std::size_t i = 0; i < open.size(); ++i) open[i] = inflated[i] ? 0 : 1;
  const Cell sources[1] = {start};
  const Grid2D<double> field = gridDijkstra(open, sources);
  GridMask out(truth.width(), truth.height(), 0);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::isfinite(field[i]) ? 1 : 0;
  return out;
}

namespace {

// Observed share of `target` cells (count of known ones, total).
std::pair<std::size_t, std::size_t> observedCells(const GridMask& target, const LogOddsMap& map) {
  std::size_t known = 0, total = 0;
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (!target[i]) continue;
    ++total;
    if (!map.isUnknown(target.cellOf(i))) ++known;
  }
  return {known, total};
}

// Number of the listed cells (row-major indices) that the map knows.
std::size_t knownOf(const std::vector<std::uint32_t>& cells, const LogOddsMap& map) {
  std::size_t known = 0;
  const int w = map.width();
  for (const std::uint32_t i : cells) known += map.isUnknown({static_cast<int>(i % w), static_cast<int>(i / w)}) ? 0 : 1;
  return known;
}

}  // namespace

std::vector<Frontier> reachableFrontiers(const LogOddsMap& map, const ExplorationStrategy& strategy,
                                         RobotPlanner& planner, Cell robot, const GridMask& blacklist,
                                         int min_cells, int observed_max_unknown) {
  std::vector<Frontier> candidates = detectFrontiers(map, strategy.assigner(), min_cells);
  planner.computeField(robot);
  const bool prefer_observed = observed_max_unknown >= 0;
  if (prefer_observed) {
    planner.computeObservedReach(robot, observed_max_unknown, [&](Cell c) { return map.isUnknown(c); });
  }
  std::vector<Frontier> frontiers, observed;
  for (Frontier& f : candidates) {
    if (strategy.excludedNode(f.node)) continue;  // skip-node frontiers are blacklisted
    // The goal is the frontier's nearest cell; with the preference, its nearest cell reached through observed
    // space when it has one (the other part of a long frontier may lie behind a wall).
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double best = kInf, best_observed = kInf;
    Cell goal_observed;
    for (const Cell& c : f.cells) {
      if (blacklist[c]) continue;
      const double d = planner.distance(c);
      if (d < best) best = d, f.goal = c;
      if (prefer_observed && d < best_observed && planner.observedReachable(c)) best_observed = d, goal_observed = c;
    }
    if (!std::isfinite(best)) continue;  // unreachable: blacklisted for this decision
    if (std::isfinite(best_observed)) {
      f.goal = goal_observed;
      f.distance_m = best_observed;
      observed.push_back(std::move(f));
    } else {
      f.distance_m = best;
      frontiers.push_back(std::move(f));
    }
  }
  if (!observed.empty()) return observed;
  return frontiers;
}

namespace {

// The reachable free space the robot should see, from a start that must be free and clear of walls.
GridMask startTarget(const OccupancyGrid& truth, const Eigen::Vector2d& start, const SimulatorOptions& options,
                     Cell* start_cell) {
  const auto cell = truth.worldToCell(start);
  std::ostringstream where;
  where << "start (" << start.x() << ", " << start.y() << ")";
  if (!cell) throw InputError("--start", where.str() + " lies outside the map");
  GridMask target = reachableFreeSpace(truth, *cell, options.robot_radius_m);
  if (!target[*cell]) {
    throw InputError("--start", where.str() + " is not free space at least the robot radius away from walls");
  }
  *start_cell = *cell;
  return target;
}

// Drives back to the start cell (up to 100 legs); returns the time taken, seconds.
double returnToStart(SimulatedRobot& robot, Cell start_cell, const SimulatorOptions& options) {
  double time_s = 0.0;
  for (int attempt = 0; attempt < 100 && !(robot.cell() == start_cell); ++attempt) {
    const auto path = robot.planner().path(robot.cell(), start_cell);
    if (!path) break;
    time_s += robot.drive(path->cells, std::numeric_limits<double>::infinity()) / options.speed_mps;
  }
  return time_s;
}

// Fills the summary's results once exploration has ended.
void finishSummary(SimulationSummary& summary, GridMask& target, const SimulatedRobot& robot,
                   const ExplorationStrategy& strategy, const SimulatorOptions& options, double time_s) {
  const double res = robot.truth().resolution();
  summary.travelled_m = robot.travelledM();
  summary.bumper_stops = robot.bumperStops();
  summary.trajectory = robot.trajectory();
  // The target excludes the areas of skip-nodes (their frontiers were left open on purpose).
  if (const FrontierAssigner* assigner = strategy.assigner()) {
    for (std::size_t i = 0; i < target.size(); ++i) {
      if (target[i] && strategy.excludedNode(assigner->nodeOf(target.cellOf(i)))) target[i] = 0;
    }
  }
  const auto [known, total] = observedCells(target, robot.map());
  summary.explored_fraction = total > 0 ? static_cast<double>(known) / static_cast<double>(total) : 1.0;
  summary.reachable_area_m2 = static_cast<double>(total) * res * res;
  summary.progress.push_back({summary.travelled_m, static_cast<double>(known) * res * res});
  summary.simulated_s = time_s;
  summary.success = summary.termination == "no_frontiers" && summary.explored_fraction >= options.min_explored_fraction;
  summary.final_map = robot.map().toOccupancyGrid();
  summary.strategy_details = strategy.toJson();
}

}  // namespace

SimulationSummary simulateExploration(const OccupancyGrid& truth, const Eigen::Vector2d& start,
                                      ExplorationStrategy& strategy, const SimulatorOptions& options,
                                      Progress* progress, SimulationObserver* observer) {
  std::string error;
  if (!options.isValid(&error)) throw InputError("simulator options", error);
  Cell start_cell{};
  GridMask target = startTarget(truth, start, options, &start_cell);
  const Stopwatch watch;
  SimulationSummary summary;
  summary.strategy = strategy.name();
  SimulatedRobot robot(truth, start_cell, options);
  const double res = truth.resolution();
  DecisionCycle cycle(truth.width(), truth.height(), decisionRules(options, res));
  strategy.begin(DecisionInput{robot.map(), robot.position(), robot.cell(), robot.heading(), 0.0, nullptr});
  double time_s = 0.0;
  std::vector<std::uint32_t> target_list;  // the target's cells, for the per-decision progress count
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i]) target_list.push_back(static_cast<std::uint32_t>(i));
  }
  const std::size_t target_cells = target_list.size();
  while (true) {
    if (time_s > options.max_time_s) {
      summary.termination = "time_limit";
      break;
    }
    const Decision decision = cycle.decide(strategy, robot.map(), robot.planner(), robot.position(), robot.cell(),
                                           robot.heading(), time_s);
    summary.progress.push_back({robot.travelledM(),
                                static_cast<double>(knownOf(target_list, robot.map())) * res * res});
    if (observer != nullptr) {
      observer->onDecision({cycle.decisions() - 1, robot.travelledM(), &robot.map(), &robot.trajectory(),
                            &decision.frontiers, decision.chosen});
    }
    if (decision.outcome == Decision::Outcome::kFinished) {
      summary.termination = "no_frontiers";
      break;
    }
    if (decision.outcome == Decision::Outcome::kRetry) continue;
    const double driven = robot.drive(decision.path.cells, options.speed_mps * options.decision_period_s);
    time_s += driven > 0.0 ? driven / options.speed_mps : 0.1 * options.decision_period_s;
    if (progress != nullptr && target_cells > 0) {
      progress->update(static_cast<double>(knownOf(target_list, robot.map())) / target_cells, "exploring");
    }
  }
  summary.decisions = cycle.decisions();
  summary.blacklisted = cycle.blacklisted();
  summary.set_aside = cycle.setAside();
  if (options.return_to_start && summary.termination == "no_frontiers") {
    time_s += returnToStart(robot, start_cell, options);
  }
  finishSummary(summary, target, robot, strategy, options, time_s);
  summary.wall_s = watch.wallSeconds();
  if (progress != nullptr) progress->finish();
  return summary;
}

}  // namespace hnav::explore
