/// @file
/// TourGuided's refinements of the tour's pick (ch. 3.3.4): frontiers taken in passing, the greedy fallback,
/// and the run's diagnostics of how the tour's order held (target reversals, returns to finished regions).

#include "hnav/explore/strategy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hnav/core/grid_search.hpp"
#include "hnav/explore/node_anchor.hpp"

namespace hnav::explore {
namespace {

double choiceFrontierGain(const Frontier& f, double resolution) { return static_cast<double>(f.cells.size()) * resolution; }

}  // namespace

int TourGuided::greedyFallback(const DecisionInput& input, int best) const {
  // Greedy's pick among the frontiers the tour may take (eq. 3.1 without α4).
  FrontierCostWeights greedy = options_.weights;
  greedy.alpha4 = 0.0;
  int nearest = -1;
  double nearest_cost = std::numeric_limits<double>::infinity();
  const std::vector<Frontier>& frontiers = *input.frontiers;
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    const Frontier& f = frontiers[i];
    if (excludedNode(f.node)) continue;
    const double orientation = orientationDifference(input.robot, input.heading_rad, f.centroid);
    const double cost =
        frontierCost(greedy, f.distance_m, orientation, choiceFrontierGain(f, input.map.geometry().resolution()), 0.0);
    if (cost < nearest_cost) nearest_cost = cost, nearest = static_cast<int>(i);
  }
  if (nearest < 0) return best;
  const double near_m = std::max(frontiers[static_cast<std::size_t>(nearest)].distance_m,
                                 options_.greedy_fallback_floor_m);
  const double limit = options_.greedy_fallback_ratio * near_m;
  return frontiers[static_cast<std::size_t>(best)].distance_m > limit ? nearest : best;
}

void TourGuided::takePassingFrontiers(const DecisionInput& input, std::vector<double>& d, int best) {
  const std::vector<Frontier>& frontiers = *input.frontiers;
  const Frontier& aim = frontiers[static_cast<std::size_t>(best)];
  const double aim_d = d[static_cast<std::size_t>(best)];
  if (!std::isfinite(aim.distance_m)) return;
  // The way to the aim's node may grow by passing_detour_m in all, counted from where the robot stood when it
  // first headed for that node: a budget per leg of the tour, so that frontiers found one after another along a
  // wall cannot lead the robot away step by step.
  const bool new_leg = aim.node != passing_.aim_node;
  const double travelled = new_leg ? 0.0 : passing_.travelled_m;
  // r → f → aim within the budget needs |r f| ≤ direct + detour − travelled by the triangle inequality; the
  // field from the aim is searched only when some frontier is that close.
  const double slack = options_.passing_detour_m - travelled;
  const double reach = (new_leg ? aim.distance_m : passing_.direct_m) + slack;
  bool any = false;
  for (std::size_t i = 0; i < frontiers.size() && !any; ++i) {
    any = d[i] > aim_d && frontiers[i].distance_m <= reach && !excludedNode(frontiers[i].node);
  }
  if (!any && !new_leg) return;
  GridSearcher searcher(assigner_->coarseTraversable(input.map));
  const Cell source[1] = {assigner_->coarseOf(aim.goal)};
  searcher.computeField(source);
  const double res = assigner_->coarseResolution();
  if (new_leg) {
    // The robot's way to the aim on the same field as the onward ways (the robot's own field may be longer where
    // it keeps to observed space), so that a detour is never underestimated.
    passing_ = {aim.node, std::min(aim.distance_m, searcher.fieldDistance(assigner_->coarseOf(input.robot_cell)) * res),
                0.0};
  }
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    const Frontier& f = frontiers[i];
    if (d[i] <= aim_d || excludedNode(f.node)) continue;
    const double onward = searcher.fieldDistance(assigner_->coarseOf(f.goal)) * res;
    if (passing_.travelled_m + f.distance_m + onward <= passing_.direct_m + options_.passing_detour_m) d[i] = aim_d;
  }
}

bool TourGuided::snapNodesToWallSide(const DecisionInput& input) {
  GridMask blocked = assigner_->coarseTraversable(input.map);
  for (auto& cell : blocked.data()) cell = cell ? 0 : 1;
  // The lines are followed from the drawn positions (the sketch), not from anchor moves: each node moves at most once.
  const std::vector<Cell> sides = wallSideCells(blocked, drawn_cells_, drawn_edges_,
                                                options_.effectiveWallSideRadius(), assigner_->coarseResolution());
  bool moved = false;
  for (int v = 0; v < graph_.numNodes(); ++v) {
    if (wall_snapped_[v] || sides[v] == drawn_cells_[v]) continue;
    const Eigen::Vector2d at = assigner_->coarseCentre(sides[v]);
    assigner_->moveNode(v, at);
    graph_.setPosition(v, at);
    wall_snapped_[v] = true;
    ++wall_side_moves_;
    moved = true;
  }
  if (moved) updateAssignment(input);
  return moved;
}

int TourGuided::nextTarget(int current) const {
  // The first node of the tour, other than `current`, not yet completed: where the robot is heading.
  int target = -1;
  for (int v = 0; v < graph_.numNodes(); ++v) {
    if (v == current || tour_distance_[v] < 0.0 || (!completed_.empty() && completed_[v])) continue;
    if (target < 0 || tour_distance_[v] < tour_distance_[target]) target = v;
  }
  return target;
}

void TourGuided::countRevisit(const DecisionInput& input) {
  // A region is left "done" when the robot walks out of it while it holds no frontier; walking into it again
  // is a revisit (passing through a corridor already explored counts too: the figure compares runs, not rooms).
  const int region = assigner_->nodeOf(input.robot_cell);
  if (region == region_) return;
  if (region_ >= 0 && frontier_count_[region_] == 0) left_done_[region_] = true;
  if (region >= 0 && left_done_[region]) {
    ++revisits_;
    left_done_[region] = false;
  }
  region_ = region;
}

}  // namespace hnav::explore
