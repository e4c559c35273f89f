#include "hnav/explore/simulator.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <sstream>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/explore/path_smoothing.hpp"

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

// Ground truth, the robot's map and its inflated planning mask, kept up to date scan by scan.
class World {
 public:
  World(const OccupancyGrid& truth, const SimulatorOptions& options)
      : truth_(truth), options_(options), walls_(truth.obstacleMask()),
        truth_inflated_(inflateObstacles(walls_, options.robot_radius_m / truth.resolution())), map_(truth),
        planner_(truth.width(), truth.height(), truth.resolution(),
                 std::clamp(static_cast<int>(std::lround(options.field_resolution_m / truth.resolution())), 1, 64)) {
    const double r = options.robot_radius_m / truth.resolution();
    const int ri = static_cast<int>(std::floor(r));
    for (int dy = -ri; dy <= ri; ++dy) {
      for (int dx = -ri; dx <= ri; ++dx) {
        if (dx * dx + dy * dy <= r * r + 1e-9) disc_.push_back({dx, dy});
      }
    }
  }

  void scan(const Eigen::Vector2d& position) {
    new_occupied_.clear();
    map_.integrateScan(walls_, position, options_.laser, &new_occupied_);
    for (const Cell& c : new_occupied_) {
      for (const Cell& d : disc_) {
        const Cell q{c.x + d.x, c.y + d.y};
        if (planner_.traversable(q)) planner_.block(q);
      }
    }
  }

  const OccupancyGrid& truth() const { return truth_; }
  const LogOddsMap& map() const { return map_; }
  /// The robot's planner: traversable = not within its radius of a known wall (unknown is traversable).
  RobotPlanner& planner() { return planner_; }
  bool truthInflated(Cell c) const { return truth_inflated_[c] != 0; }
  void forbid(Cell c) { planner_.block(c); }

 private:
  const OccupancyGrid& truth_;
  const SimulatorOptions& options_;
  GridMask walls_, truth_inflated_;
  LogOddsMap map_;
  RobotPlanner planner_;
  std::vector<Cell> disc_, new_occupied_;
};

// The robot: pose, odometry of the executed path, scans while driving.
class Robot {
 public:
  Robot(World& world, Cell start, const SimulatorOptions& options, SimulationSummary& summary)
      : world_(world), options_(options), summary_(summary), cell_(start) {
    summary_.trajectory.push_back(position());
    world_.scan(position());
  }

  Cell cell() const { return cell_; }
  Eigen::Vector2d position() const { return world_.truth().cellToWorld(cell_); }
  double heading() const { return heading_; }

  /// Drives along the grid `path` (from the robot's cell; string-pulled unless smoothing is off) for at most
  /// budget_m metres; returns the metres driven. Stops early before a cell the current map blocks, or that the
  /// ground truth forbids (a bumper stop).
  double drive(const std::vector<Cell>& grid_path, double budget_m) {
    const double res = world_.truth().resolution();
    const double scan_spacing_m = options_.speed_mps / options_.scan_rate_hz;
    const auto lookahead = static_cast<std::size_t>(std::floor(options_.smoothing_lookahead_m / res));
    const DrivePath path =
        lookahead < 2 ? gridDrivePath(grid_path)
                      : smoothPath(grid_path, [&](Cell c) { return world_.planner().traversable(c) && !world_.map().isUnknown(c); },
                                   lookahead, budget_m / res + 1.0);
    double driven = 0.0;
    for (std::size_t i = 1; i < path.cells.size() && driven < budget_m; ++i) {
      const Cell next = path.cells[i];
      if (!world_.planner().traversable(next)) break;
      if (world_.truthInflated(next)) {
        world_.forbid(next);
        ++summary_.bumper_stops;
        break;
      }
      const int dx = next.x - cell_.x, dy = next.y - cell_.y;
      const double step = path.step_cells[i] * res;
      heading_ = std::atan2(dy, dx);
      cell_ = next;
      driven += step;
      since_scan_ += step;
      summary_.trajectory.push_back(position());
      if (since_scan_ >= scan_spacing_m) {
        world_.scan(position());
        since_scan_ = 0.0;
      }
    }
    if (since_scan_ > 0.0) {
      world_.scan(position());
      since_scan_ = 0.0;
    }
    summary_.travelled_m += driven;
    return driven;
  }

 private:
  World& world_;
  const SimulatorOptions& options_;
  SimulationSummary& summary_;
  Cell cell_;
  double heading_ = 0.0;
  double since_scan_ = 0.0;
};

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

// The progress timeout (progress_timeout_s): the frontier being driven to (by centroid), its closest distance so
// far and since when.
struct ChaseTimer {
  bool chasing = false;
  Eigen::Vector2d target{0.0, 0.0};
  double best_m = std::numeric_limits<double>::infinity(), since_s = 0.0;

  // Whether the chosen frontier made no progress for longer than `timeout_s` (then the chase ends).
  bool expired(const Frontier& chosen, double time_s, double timeout_s) {
    // The frontier's cells shift as it is observed: a chosen frontier whose centroid lies within this
    // distance of the last one continues the same chase.
    constexpr double kSameTargetM = 5.0;
    const bool same = chasing && (chosen.centroid - target).norm() <= kSameTargetM;
    if (!same || chosen.distance_m < best_m - 1e-9) {  // a new target, or progress
      chasing = true;
      target = chosen.centroid;
      best_m = chosen.distance_m;
      since_s = time_s;
      return false;
    }
    if (time_s - since_s > timeout_s) {
      chasing = false;
      return true;
    }
    return false;
  }
};

// Drives back to the start cell (up to 100 legs); returns the time taken, seconds.
double returnToStart(World& world, Robot& robot, Cell start_cell, const SimulatorOptions& options) {
  double time_s = 0.0;
  for (int attempt = 0; attempt < 100 && !(robot.cell() == start_cell); ++attempt) {
    const auto path = world.planner().path(robot.cell(), start_cell);
    if (!path) break;
    time_s += robot.drive(path->cells, std::numeric_limits<double>::infinity()) / options.speed_mps;
  }
  return time_s;
}

// Fills the summary's results once exploration has ended.
void finishSummary(SimulationSummary& summary, GridMask& target, const World& world,
                   const ExplorationStrategy& strategy, const SimulatorOptions& options, double time_s) {
  const double res = world.truth().resolution();
  // The target excludes the areas of skip-nodes (their frontiers were left open on purpose).
  if (const FrontierAssigner* assigner = strategy.assigner()) {
    for (std::size_t i = 0; i < target.size(); ++i) {
      if (target[i] && strategy.excludedNode(assigner->nodeOf(target.cellOf(i)))) target[i] = 0;
    }
  }
  const auto [known, total] = observedCells(target, world.map());
  summary.explored_fraction = total > 0 ? static_cast<double>(known) / static_cast<double>(total) : 1.0;
  summary.reachable_area_m2 = static_cast<double>(total) * res * res;
  summary.progress.push_back({summary.travelled_m, static_cast<double>(known) * res * res});
  summary.simulated_s = time_s;
  summary.success = summary.termination == "no_frontiers" && summary.explored_fraction >= options.min_explored_fraction;
  summary.final_map = world.map().toOccupancyGrid();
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
  World world(truth, options);
  Robot robot(world, start_cell, options, summary);
  const double res = truth.resolution();
  const int min_cells = std::max(1, static_cast<int>(std::ceil(options.min_frontier_size_m / res - 1e-9)));
  GridMask blacklist(truth.width(), truth.height(), 0);
  const int observed_max_unknown =
      options.observedMaxUnknownCells(world.planner().factor() * world.planner().factor());
  GridMask set_aside(truth.width(), truth.height(), 0);  // blacklisted or timed out (progress_timeout_s)
  bool timeouts_on = options.progress_timeout_s > 0;
  ChaseTimer chase;
  auto input = [&](double t) {
    return DecisionInput{world.map(), robot.position(), robot.cell(), robot.heading(), t, nullptr};
  };
  strategy.begin(input(0.0));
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
    DecisionInput in = input(time_s);
    strategy.prepare(in);
    RobotPlanner& planner = world.planner();
    std::vector<Frontier> frontiers = reachableFrontiers(world.map(), strategy, planner, robot.cell(),
                                                         timeouts_on ? set_aside : blacklist, min_cells,
                                                         observed_max_unknown);
    if (frontiers.empty() && timeouts_on && summary.set_aside > 0) {
      // Nothing else is left: the frontiers set aside by the progress timeout get their second chance, now
      // without a timeout, so exploration ends only when no reachable frontier is left at all.
      timeouts_on = false;
      frontiers = reachableFrontiers(world.map(), strategy, planner, robot.cell(), blacklist, min_cells,
                                     observed_max_unknown);
    }
    ++summary.decisions;
    summary.progress.push_back({summary.travelled_m,
                                static_cast<double>(knownOf(target_list, world.map())) * res * res});
    in.frontiers = &frontiers;
    const int choice = strategy.choose(in);
    if (observer != nullptr) {
      observer->onDecision({summary.decisions - 1, summary.travelled_m, &world.map(), &summary.trajectory, &frontiers,
                            choice});
    }
    if (choice < 0) {
      summary.termination = "no_frontiers";
      break;
    }
    const Cell goal = frontiers[choice].goal;
    if (timeouts_on && chase.expired(frontiers[choice], time_s, options.progress_timeout_s)) {
      for (const Cell& c : frontiers[choice].cells) set_aside[c] = 1;
      ++summary.set_aside;
      continue;
    }
    const auto found = planner.path(robot.cell(), goal);
    if (!found) {  // reachable on the coarse grid only (walls thinner than a coarse cell): drop the frontier
      for (const Cell& c : frontiers[choice].cells) blacklist[c] = set_aside[c] = 1;
      summary.blacklisted += static_cast<int>(frontiers[choice].cells.size());
      continue;
    }
    const std::vector<Cell>& path = found->cells;
    if (path.size() <= 1) {  // standing on a frontier cell that scanning did not resolve
      blacklist[goal] = set_aside[goal] = 1;
      ++summary.blacklisted;
      continue;
    }
    const double driven = robot.drive(path, options.speed_mps * options.decision_period_s);
    time_s += driven > 0.0 ? driven / options.speed_mps : 0.1 * options.decision_period_s;
    if (progress != nullptr && target_cells > 0) {
      progress->update(static_cast<double>(knownOf(target_list, world.map())) / target_cells, "exploring");
    }
  }
  if (options.return_to_start && summary.termination == "no_frontiers") {
    time_s += returnToStart(world, robot, start_cell, options);
  }
  finishSummary(summary, target, world, strategy, options, time_s);
  summary.wall_s = watch.wallSeconds();
  if (progress != nullptr) progress->finish();
  return summary;
}

}  // namespace hnav::explore
