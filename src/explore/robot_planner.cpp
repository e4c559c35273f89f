#include "hnav/explore/robot_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "hnav/core/error.hpp"

namespace hnav::explore {

std::vector<Cell> discOffsets(double radius_cells) {
  std::vector<Cell> disc;
  const int ri = static_cast<int>(std::floor(radius_cells));
  for (int dy = -ri; dy <= ri; ++dy) {
    for (int dx = -ri; dx <= ri; ++dx) {
      if (dx * dx + dy * dy <= radius_cells * radius_cells + 1e-9) disc.push_back({dx, dy});
    }
  }
  return disc;
}

void RobotPlanner::blockAround(Cell centre, std::span<const Cell> offsets) {
  for (const Cell& d : offsets) {
    const Cell q{centre.x + d.x, centre.y + d.y};
    if (traversable(q)) block(q);
  }
}

RobotPlanner::RobotPlanner(int width, int height, double resolution, int factor)
    : resolution_(resolution), factor_(factor), fine_(GridMask(width, height, 1)),
      coarse_(GridMask((width + factor - 1) / factor, (height + factor - 1) / factor, 1)),
      open_fine_((width + factor - 1) / factor, (height + factor - 1) / factor, 0),
      reach_stamp_((width + factor - 1) / factor, (height + factor - 1) / factor, 0) {
  if (width <= 0 || height <= 0 || !(resolution > 0) || factor < 1 || factor > 64) {
    throw InputError("robot planner", "RobotPlanner: sizes, resolution and factor (1..64) must be positive");
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) ++open_fine_(x / factor, y / factor);
  }
}

void RobotPlanner::block(Cell fine) {
  if (!fine_.traversable(fine)) return;
  fine_.setTraversable(fine, false);
  const Cell c = coarseOf(fine);
  if (--open_fine_[c] == 0) coarse_.setTraversable(c, false);
}

void RobotPlanner::computeField(Cell robot) {
  const Cell sources[1] = {coarseOf(robot)};
  coarse_.computeField(sources);
}

double RobotPlanner::distance(Cell fine) const noexcept {
  if (!fine_.traversable(fine)) return std::numeric_limits<double>::infinity();
  return coarse_.fieldDistance(coarseOf(fine)) * resolution_ * factor_;
}

bool RobotPlanner::observedReachable(Cell fine) const noexcept {
  const Cell c = coarseOf(fine);
  if (reach_stamp_(c.x, c.y) == reach_round_) return true;
  if (!fine_.traversable(fine)) return false;
  // A neighbouring reached coarse cell counts when a straight run of open fine cells joins its nearest fine
  // cell to `fine`: open cells keep the robot radius from every known wall, so the run cannot cross one.
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      if ((dx == 0 && dy == 0) || n.x < 0 || n.y < 0 || n.x >= reach_stamp_.width() ||
          n.y >= reach_stamp_.height() || reach_stamp_(n.x, n.y) != reach_round_) {
        continue;
      }
      const Cell q{std::clamp(fine.x, n.x * factor_, n.x * factor_ + factor_ - 1),
                   std::clamp(fine.y, n.y * factor_, n.y * factor_ + factor_ - 1)};
      const int steps = std::max(std::abs(q.x - fine.x), std::abs(q.y - fine.y));
      bool open = true;
      for (int i = 1; i <= steps && open; ++i) {  // the run from `fine` towards q, q included
        const Cell r{fine.x + static_cast<int>(std::lround(static_cast<double>(q.x - fine.x) * i / steps)),
                     fine.y + static_cast<int>(std::lround(static_cast<double>(q.y - fine.y) * i / steps))};
        open = fine_.traversable(r);
      }
      if (open) return true;
    }
  }
  return false;
}

std::optional<GridPath> RobotPlanner::path(Cell from, Cell goal) { return fine_.aStar(from, goal); }

}  // namespace hnav::explore
