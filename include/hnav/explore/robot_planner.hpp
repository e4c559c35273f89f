#pragma once
/// @file
/// The robot's path planning during exploration: a fine mask at the map resolution (cells within the robot radius
/// of a known wall are blocked; unknown cells are traversable, as the ROS stack plans towards frontiers) and a
/// coarse copy at the assignment resolution (0.15 m, ch. 3.4.4) on which the distance field to every frontier
/// is computed once per decision, nine times fewer cells than the fine grid. A coarse cell is open while any of
/// its fine cells is open, so the coarse grid never closes a passage the fine grid keeps; the path to the chosen
/// goal is then planned exactly by A* on the fine mask. Besides, a flood fill marks the coarse cells the robot
/// reaches through space it has actually observed, so that frontiers reachable only across unknown space (seen
/// through gaps, or along single laser streaks) can be put last.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hnav/core/grid.hpp"
#include "hnav/core/grid_search.hpp"

namespace hnav::explore {

/// The cell offsets within `radius_cells` of a cell (the robot's disc, for inflating walls as they appear).
std::vector<Cell> discOffsets(double radius_cells);

/// Fine + coarse traversability of the robot's map, updated as walls appear.
class RobotPlanner {
 public:
  /// An all-open `width` × `height` fine grid of `resolution` metres, coarse cells of `factor` × `factor`.
  RobotPlanner(int width, int height, double resolution, int factor);

  /// Marks a fine cell as not traversable (a known wall within the robot radius, or a bumper stop).
  void block(Cell fine);
  /// Blocks every traversable fine cell at `centre` + an offset (a known wall inflated by the robot's disc).
  void blockAround(Cell centre, std::span<const Cell> offsets);
  /// True when the fine cell is inside the grid and traversable.
  bool traversable(Cell fine) const noexcept { return fine_.traversable(fine); }

  /// Computes the coarse distance field from the robot's fine cell.
  void computeField(Cell robot);
  /// Path distance (metres) from the robot to a fine cell by the last field; +inf when unreachable.
  double distance(Cell fine) const noexcept;
  /// The exact shortest path (fine cells, robot first) from `from` to `goal` on the fine mask, or nullopt.
  std::optional<GridPath> path(Cell from, Cell goal);

  /// Flood fill (4-connected) from the robot's coarse cell over open coarse cells with at most `max_unknown` of
  /// their fine cells unknown by `is_unknown(fine cell)`: the part of the map reached through observed space.
  template <class IsUnknown>
  void computeObservedReach(Cell robot, int max_unknown, IsUnknown is_unknown);
  /// True when the fine cell's coarse cell was reached by the last computeObservedReach(), or one of its 8
  /// neighbours was and a straight run of open fine cells joins the two (a frontier cell borders unknown space,
  /// so its own coarse cell may not qualify; the run keeps the test from reaching across a thin wall).
  bool observedReachable(Cell fine) const noexcept;

  int factor() const noexcept { return factor_; }
  /// Fine cells the last computeField() expanded on the coarse grid, for benchmarks.
  std::size_t lastFieldExpansions() const noexcept { return coarse_.lastExpansions(); }

 private:
  Cell coarseOf(Cell fine) const noexcept { return {fine.x / factor_, fine.y / factor_}; }

  double resolution_;
  int factor_;
  GridSearcher fine_, coarse_;
  Grid2D<std::uint16_t> open_fine_;  // per coarse cell, how many of its fine cells are open
  Grid2D<std::uint32_t> reach_stamp_;  // coarse cells reached by the observed flood fill number reach_round_
  std::uint32_t reach_round_ = 0;
  std::vector<Cell> reach_queue_;
};

template <class IsUnknown>
void RobotPlanner::computeObservedReach(Cell robot, int max_unknown, IsUnknown is_unknown) {
  ++reach_round_;
  const int cw = reach_stamp_.width(), ch = reach_stamp_.height();
  const int fw = fine_.width(), fh = fine_.height();
  auto qualifies = [&](Cell c) {
    if (!coarse_.traversable(c)) return false;
    const int x0 = c.x * factor_, x1 = std::min(fw, x0 + factor_), y0 = c.y * factor_, y1 = std::min(fh, y0 + factor_);
    int unknown = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        if (is_unknown(Cell{x, y}) && ++unknown > max_unknown) return false;
      }
    }
    return true;
  };
  reach_queue_.clear();
  const Cell start = coarseOf(robot);
  reach_stamp_(start.x, start.y) = reach_round_;  // the robot's own cell, whatever it holds
  reach_queue_.push_back(start);
  for (std::size_t head = 0; head < reach_queue_.size(); ++head) {
    const Cell c = reach_queue_[head];
    constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};  // 4-connected: no leak through corners
    for (const auto& step : kSteps) {
      const Cell n{c.x + step[0], c.y + step[1]};
      if (n.x < 0 || n.y < 0 || n.x >= cw || n.y >= ch) continue;
      if (reach_stamp_(n.x, n.y) == reach_round_ || !qualifies(n)) continue;
      reach_stamp_(n.x, n.y) = reach_round_;
      reach_queue_.push_back(n);
    }
  }
}

}  // namespace hnav::explore
