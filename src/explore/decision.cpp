#include "hnav/explore/decision.hpp"

#include <limits>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/explore/simulator.hpp"

namespace hnav::explore {

bool DecisionRules::isValid(std::string* why) const {
  if (min_frontier_cells < 1) {
    if (why != nullptr) *why = "min_frontier_cells must be ≥ 1";
    return false;
  }
  return checkRange(progress_timeout_s, 0.0, 1e9, "progress_timeout_s", why);
}

DecisionCycle::DecisionCycle(int width, int height, const DecisionRules& rules)
    : rules_(rules), blacklist_(width, height, 0), set_aside_(width, height, 0),
      timeouts_on_(rules.progress_timeout_s > 0) {
  requireValid(rules_, "decision rules");
}

// Whether the chosen frontier made no progress for longer than `timeout_s` (then the chase ends).
bool DecisionCycle::ChaseTimer::expired(const Frontier& chosen, double time_s, double timeout_s) {
  // The frontier's cells shift as it is observed: a chosen frontier whose centroid lies within this distance
  // of the last one continues the same chase.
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

void DecisionCycle::blacklist(const std::vector<Cell>& cells) {
  for (const Cell& c : cells) {
    if (!blacklist_.inBounds(c)) continue;
    blacklist_[c] = set_aside_[c] = 1;
  }
  blacklisted_ += static_cast<int>(cells.size());
}

Decision DecisionCycle::decide(ExplorationStrategy& strategy, const LogOddsMap& map, RobotPlanner& planner,
                               const Eigen::Vector2d& robot, Cell robot_cell, double heading_rad, double time_s) {
  DecisionInput in{map, robot, robot_cell, heading_rad, time_s, nullptr};
  strategy.prepare(in);
  Decision d;
  d.frontiers = reachableFrontiers(map, strategy, planner, robot_cell, timeouts_on_ ? set_aside_ : blacklist_,
                                   rules_.min_frontier_cells, rules_.observed_max_unknown);
  if (d.frontiers.empty() && timeouts_on_ && set_aside_count_ > 0) {
    // Nothing else is left: the frontiers set aside by the progress timeout get their second chance, now
    // without a timeout, so exploration ends only when no reachable frontier is left at all.
    timeouts_on_ = false;
    d.frontiers = reachableFrontiers(map, strategy, planner, robot_cell, blacklist_, rules_.min_frontier_cells,
                                     rules_.observed_max_unknown);
  }
  ++decisions_;
  in.frontiers = &d.frontiers;
  d.chosen = strategy.choose(in);
  if (d.chosen < 0) {
    d.outcome = Decision::Outcome::kFinished;
    return d;
  }
  const Frontier& chosen = d.frontiers[d.chosen];
  d.outcome = Decision::Outcome::kRetry;
  if (timeouts_on_ && chase_.expired(chosen, time_s, rules_.progress_timeout_s)) {
    for (const Cell& c : chosen.cells) set_aside_[c] = 1;
    ++set_aside_count_;
    return d;
  }
  auto found = planner.path(robot_cell, chosen.goal);
  if (!found) {  // reachable on the coarse grid only (walls thinner than a coarse cell): drop the frontier
    blacklist(chosen.cells);
    return d;
  }
  if (found->cells.size() <= 1) {  // standing on a frontier cell that scanning did not resolve
    blacklist_[chosen.goal] = set_aside_[chosen.goal] = 1;
    ++blacklisted_;
    return d;
  }
  d.outcome = Decision::Outcome::kGoal;
  d.goal = chosen.goal;
  d.path = std::move(*found);
  return d;
}

}  // namespace hnav::explore
