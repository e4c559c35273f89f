#pragma once
/// @file
/// The 2D exploration simulator shared by every strategy: a round robot with a known pose (SLAM is not
/// simulated) drives at constant speed on the ground-truth map, scans with a 360° laser into a log-odds map and
/// decides at 1 Hz of simulated time. Planning runs on the robot's own map, inflated by the robot radius, with
/// unknown cells traversable only for reaching frontiers (as the ROS navigation stack plans towards frontiers).
/// Exploration ends only when no reachable, non-blacklisted frontier is left; the summary reports the observed
/// fraction of the free space reachable from the start and marks runs below the threshold as failures.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/explore/decision.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/robot_planner.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {

/// Every knob of the simulator, with its default.
struct SimulatorOptions {
  LaserOptions laser;                      ///< 360 beams, 8 m
  double robot_radius_m = 0.2;             ///< obstacles are inflated by this radius
  double speed_mps = 0.5;                  ///< constant driving speed, metres per second
  double decision_period_s = 1.0;          ///< the robot re-decides at this period (1 Hz)
  double scan_rate_hz = 4.0;               ///< laser scans per second while driving
  double min_frontier_size_m = 0.25;       ///< frontiers with fewer cells than this length are ignored
  double field_resolution_m = 0.15;        ///< grid of the robot's distance field to frontiers (RobotPlanner)
  bool return_to_start = true;             ///< drive back to the start after exploring (counted in the distance)
  double max_time_s = 20000.0;             ///< simulated-time guard; reaching it is a failure
  double min_explored_fraction = 0.99;     ///< a run that observes less of the reachable free space fails
  /// Frontiers the robot reaches through observed space come first (as explore_lite's frontier search grows
  /// through free cells only); those reachable only across unknown space — seen through gaps, or single laser
  /// streaks into closed areas — are chosen from only when no other is left, so runs still never stop early.
  /// A coarse cell counts as observed while at most this share of its cells is unknown; < 0 turns the
  /// preference off (every reachable frontier competes, as the ROS stack's planner allows).
  double observed_max_unknown_share = 1.0 / 3.0;
  /// explore_lite's progress timeout: a frontier the robot has driven towards for this long (simulated
  /// seconds) without getting closer than before is set aside, and only tried again once no other frontier is
  /// left (then without a timeout, so a run still never stops early). 0 turns it off.
  double progress_timeout_s = 30.0;
  /// The driven path is string-pulled over the known free cells (path_smoothing.hpp), as a robot's local
  /// planner drives straight where it sees free space; a straight line reaches at most this far ahead along the
  /// grid path. 0: drive the 8-connected grid path as it is (steps of 1 or √2 cells).
  double smoothing_lookahead_m = 10.0;

  /// True when every field is in range; otherwise false with the reason in *error.
  bool isValid(std::string* error) const;
  /// observed_max_unknown_share as a count of the `cells` fine cells of one coarse cell; -1 when off.
  int observedMaxUnknownCells(int cells) const;
};

/// Fine cells per side of the robot planner's coarse cells on a map of `resolution_m`: field_resolution_m over
/// the resolution, rounded, in 1..64.
int plannerFactor(const SimulatorOptions& options, double resolution_m);

/// The decision rules of `options` (minimum frontier, observed-reach preference, progress timeout) on a map of
/// `resolution_m` (the ROS node builds its rules the same way).
DecisionRules decisionRules(const SimulatorOptions& options, double resolution_m);

/// One sample of the exploration progress (Fig. 3.8).
struct ProgressSample {
  double travelled_m = 0.0;
  double explored_m2 = 0.0;  ///< observed area of the reachable free space
};

/// What one exploration run did.
struct SimulationSummary {
  std::string strategy;
  double travelled_m = 0.0;          ///< length of the executed path, return included
  double explored_fraction = 0.0;    ///< observed share of the target free space (reachable, skip areas excluded)
  double reachable_area_m2 = 0.0;    ///< area of the target free space
  int decisions = 0;
  int blacklisted = 0;               ///< frontier cells blacklisted after the robot reached them without result
  int set_aside = 0;                 ///< frontiers set aside by the progress timeout (tried again at the end)
  int bumper_stops = 0;              ///< steps refused because the ground truth was closer than the robot radius
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::string termination;           ///< "no_frontiers" (success path) or "time_limit"
  bool success = false;              ///< termination by no frontiers and explored_fraction ≥ threshold
  std::vector<Eigen::Vector2d> trajectory;  ///< executed positions (metres), start first
  std::vector<ProgressSample> progress;
  OccupancyGrid final_map;           ///< the robot's map at the end
  nlohmann::json strategy_details;   ///< ExplorationStrategy::toJson()

  /// The result.json document (trajectory and map left out; progress included).
  nlohmann::json toJson() const;
};

/// What an observer sees at each decision (for animations): the map, the path so far, the candidates and the
/// choice (index into frontiers, -1 when exploration ends).
struct DecisionSnapshot {
  int decision = 0;                                   ///< 0-based decision count
  double travelled_m = 0.0;
  const LogOddsMap* map = nullptr;
  const std::vector<Eigen::Vector2d>* trajectory = nullptr;
  const std::vector<Frontier>* frontiers = nullptr;
  int chosen = -1;
};

/// Called by simulateExploration() after every choice (OMPL-style planner progress hook).
class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  virtual void onDecision(const DecisionSnapshot& snapshot) = 0;
};

/// Free cells (not within robot_radius of a wall) reachable from `start` in the ground truth.
GridMask reachableFreeSpace(const OccupancyGrid& truth, Cell start, double robot_radius_m);

/// The frontiers a strategy may choose from, one decision's worth of work after the map update: detection (split
/// by the strategy's node assignment), skip-node exclusion, the robot's distance field on `planner`, and for each
/// frontier its nearest non-blacklisted cell as goal with the path distance (metres). Unreachable frontiers are
/// dropped for this decision. With `observed_max_unknown` ≥ 0 (fine cells per coarse cell, see
/// SimulatorOptions::observed_max_unknown_share), only frontiers reachable through observed space are returned
/// while there is any.
std::vector<Frontier> reachableFrontiers(const LogOddsMap& map, const ExplorationStrategy& strategy,
                                         RobotPlanner& planner, Cell robot, const GridMask& blacklist,
                                         int min_cells, int observed_max_unknown = -1);

/// Runs one exploration of the ground-truth `truth` (only free cells are free) from `start` (metres) with
/// `strategy`. Throws InputError when the options are invalid or the start is not in the inflated free space.
SimulationSummary simulateExploration(const OccupancyGrid& truth, const Eigen::Vector2d& start,
                                      ExplorationStrategy& strategy, const SimulatorOptions& options,
                                      Progress* progress = nullptr, SimulationObserver* observer = nullptr);

}  // namespace hnav::explore
