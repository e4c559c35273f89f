#include "hnav/explore/laser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hnav/core/error.hpp"

namespace hnav::explore {

bool LaserOptions::isValid(std::string* why) const {
  return checkRange(beams, 1, 100000, "laser.beams", why) &&
         checkRange(max_range_m, 0.0, 1e4, "laser.max_range_m", why, true);
}

RayHit castRay(const GridMask& walls, double resolution, const Eigen::Vector2d& grid_origin,
               const Eigen::Vector2d& origin, double angle, double max_range_m) {
  RayHit result;
  result.range_m = max_range_m;
  // Work in cell units: cell (x, y) covers [x, x+1) × [y, y+1).
  const Eigen::Vector2d p = (origin - grid_origin) / resolution;
  const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
  const double max_t = max_range_m / resolution;
  int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
  const int step_x = dir.x() > 0 ? 1 : -1, step_y = dir.y() > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dt_x = std::abs(dir.x()) > 1e-12 ? 1.0 / std::abs(dir.x()) : kInf;
  const double dt_y = std::abs(dir.y()) > 1e-12 ? 1.0 / std::abs(dir.y()) : kInf;
  double next_x = dt_x == kInf ? kInf : (step_x > 0 ? (cx + 1 - p.x()) : (p.x() - cx)) * dt_x;
  double next_y = dt_y == kInf ? kInf : (step_y > 0 ? (cy + 1 - p.y()) : (p.y() - cy)) * dt_y;
  double t = 0.0;  // distance travelled to the entry of the current cell
  while (true) {
    if (!walls.inBounds(cx, cy) || walls(cx, cy)) {
      result.hit = walls.inBounds(cx, cy);
      result.wall = {cx, cy};
      result.range_m = t * resolution;
      if (!result.hit) result.range_m = std::min(max_range_m, t * resolution);
      return result;
    }
    result.free_cells.push_back({cx, cy});
    if (next_x < next_y) {
      t = next_x;
      next_x += dt_x;
      cx += step_x;
    } else {
      t = next_y;
      next_y += dt_y;
      cy += step_y;
    }
    if (t > max_t) return result;
  }
}

LogOddsMap::LogOddsMap(const OccupancyGrid& like)
    : geometry_(like.width(), like.height(), like.metadata(), OccupancyGrid::kUnknown),
      log_odds_(like.width(), like.height(), 0.0f) {}

int LogOddsMap::update(Cell c, float delta, std::vector<Cell>* new_occupied) {
  float& l = log_odds_[c];
  touched_lo_ = {std::min(touched_lo_.x, c.x), std::min(touched_lo_.y, c.y)};
  touched_hi_ = {std::max(touched_hi_.x, c.x), std::max(touched_hi_.y, c.y)};
  const bool was_known = std::abs(l) > kThreshold, was_occupied = l > kThreshold;
  l = std::clamp(l + delta, -kClamp, kClamp);
  const bool known = std::abs(l) > kThreshold, occupied = l > kThreshold;
  if (known && !was_known) ++known_;
  if (!known && was_known) --known_;
  if (occupied && !was_occupied && new_occupied != nullptr) new_occupied->push_back(c);
  return (known != was_known || occupied != was_occupied) ? 1 : 0;
}

int LogOddsMap::integrateScan(const GridMask& walls, const Eigen::Vector2d& origin, const LaserOptions& laser,
                              std::vector<Cell>* new_occupied) {
  const auto& md = geometry_.metadata();
  const Eigen::Vector2d grid_origin(md.origin.x, md.origin.y);
  int changed = 0;
  for (int b = 0; b < laser.beams; ++b) {
    const double angle = 2.0 * std::numbers::pi * b / laser.beams;
    const RayHit ray = castRay(walls, md.resolution, grid_origin, origin, angle, laser.max_range_m);
    for (const Cell& c : ray.free_cells) {
      if (log_odds_[c] > -kClamp) changed += update(c, kMissUpdate, new_occupied);
    }
    if (ray.hit) changed += update(ray.wall, kHitUpdate, new_occupied);
  }
  return changed;
}

int LogOddsMap::assignState(Cell c, std::int8_t state, std::vector<Cell>* new_occupied) {
  const float target = state == OccupancyGrid::kOccupied ? kClamp : (state == OccupancyGrid::kFree ? -kClamp : 0.0f);
  const float l = log_odds_[c];
  return l == target ? 0 : update(c, target - l, new_occupied);
}

OccupancyGrid LogOddsMap::toOccupancyGrid() const {
  OccupancyGrid out = geometry_;
  for (std::size_t i = 0; i < log_odds_.size(); ++i) {
    const float l = log_odds_[i];
    out.cells()[i] = l > kThreshold ? OccupancyGrid::kOccupied : (l < -kThreshold ? OccupancyGrid::kFree
                                                                                  : OccupancyGrid::kUnknown);
  }
  return out;
}

}  // namespace hnav::explore
