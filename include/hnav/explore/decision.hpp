#pragma once
/// @file
/// One exploration decision, shared by the simulator and the ROS node (apps/ros): the strategy prepares, the
/// reachable frontiers are found on the robot's map, the strategy chooses, and the simulator's rules are applied
/// to the choice — explore_lite's progress timeout sets a frontier aside, a goal without an exact path or one the
/// robot already stands on is blacklisted, and the set-aside frontiers get a second chance before exploration may
/// end. Whoever calls it executes the returned path (the simulator drives it, the node sends its goal to
/// move_base) and calls decide() again.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/explore/frontier.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/robot_planner.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {

/// The simulator's decision rules (a subset of SimulatorOptions, see there).
struct DecisionRules {
  int min_frontier_cells = 1;          ///< frontiers with fewer cells are ignored
  int observed_max_unknown = -1;       ///< fine cells per coarse cell; < 0: no preference for observed reach
  double progress_timeout_s = 30.0;    ///< 0: off

  /// True when min_frontier_cells ≥ 1 and the timeout is finite and ≥ 0; otherwise false with the reason.
  bool isValid(std::string* why) const;
};

/// What one decide() call found.
struct Decision {
  /// kGoal: drive `path` to `goal`; kRetry: the choice was set aside or blacklisted, decide again at once;
  /// kFinished: no reachable, non-blacklisted frontier is left (the strategy chose none).
  enum class Outcome { kGoal, kRetry, kFinished };
  Outcome outcome = Outcome::kFinished;
  std::vector<Frontier> frontiers;  ///< the candidates the strategy chose from
  int chosen = -1;                  ///< index into frontiers (-1 when none)
  Cell goal;                        ///< valid for kGoal
  GridPath path;                    ///< exact path on the robot's planner, robot first (kGoal)
};

/// The decision state that lives across decisions: blacklist, set-aside frontiers and the progress timer.
class DecisionCycle {
 public:
  /// For maps of `width` × `height` cells. Throws InputError when !rules.isValid().
  DecisionCycle(int width, int height, const DecisionRules& rules);
  /// One decision: strategy.prepare(), the reachable frontiers (reachableFrontiers on `planner`, which must
  /// reflect `map`), strategy.choose() and the rules above. `time_s` is the time since the start (seconds).
  Decision decide(ExplorationStrategy& strategy, const LogOddsMap& map, RobotPlanner& planner,
                  const Eigen::Vector2d& robot, Cell robot_cell, double heading_rad, double time_s);
  /// Blacklists the cells of a frontier whose goal the robot could not reach (move_base aborted it).
  void blacklist(const std::vector<Cell>& cells);
  /// Frontier cells blacklisted so far (goals without a path, goals the robot stood on).
  int blacklisted() const noexcept { return blacklisted_; }
  /// Frontiers set aside by the progress timeout so far.
  int setAside() const noexcept { return set_aside_count_; }
  /// Number of decide() calls.
  int decisions() const noexcept { return decisions_; }

 private:
  struct ChaseTimer {
    bool chasing = false;
    Eigen::Vector2d target{0.0, 0.0};
    double best_m = 0.0, since_s = 0.0;
    bool expired(const Frontier& chosen, double time_s, double timeout_s);
  };
  DecisionRules rules_;
  GridMask blacklist_, set_aside_;  // set_aside_: blacklisted or timed out
  bool timeouts_on_;
  ChaseTimer chase_;
  int blacklisted_ = 0, set_aside_count_ = 0, decisions_ = 0;
};

}  // namespace hnav::explore
