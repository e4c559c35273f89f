#include "hnav/core/floor_plan.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "hnav/core/error.hpp"

namespace hnav {

bool FloorPlanOptions::isValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  const double values[] = {width_m, height_m, resolution, min_room_m, max_room_m, wall_thickness_m, door_width_m,
                           extra_door_probability, furniture_probability, margin_m};
  for (const double v : values) {
    if (!std::isfinite(v)) return fail("all lengths and probabilities must be finite");
  }
  if (!(resolution > 0.0)) return fail("resolution must be positive");
  if (!(wall_thickness_m >= resolution)) return fail("wall_thickness_m must be at least one cell");
  if (!(door_width_m >= 2.0 * resolution)) return fail("door_width_m must be at least two cells");
  // Rooms on the two sides of a wall overlap along it by at least half a room: room for a door.
  if (!(min_room_m >= 2.0 * (door_width_m + wall_thickness_m))) {
    return fail("min_room_m must be at least twice door_width_m + wall_thickness_m");
  }
  if (!(max_room_m >= 2.0 * min_room_m)) return fail("max_room_m must be at least twice min_room_m");
  if (!(width_m >= min_room_m + 2.0 * wall_thickness_m) || !(height_m >= min_room_m + 2.0 * wall_thickness_m)) {
    return fail("the building must hold at least one room of min_room_m");
  }
  if (margin_m > 1000.0) return fail("margin_m must be at most 1000 m");
  const double cells_x = (width_m + 2.0 * margin_m) / resolution, cells_y = (height_m + 2.0 * margin_m) / resolution;
  if (cells_x > 20000 || cells_y > 20000 || cells_x * cells_y > 1e8) {
    return fail("the map would exceed 20000 cells a side or 1e8 cells in all");
  }
  if (extra_door_probability < 0 || extra_door_probability > 1 || furniture_probability < 0 ||
      furniture_probability > 1) {
    return fail("probabilities must lie in [0, 1]");
  }
  if (margin_m < 0) return fail("margin_m must not be negative");
  return true;
}

namespace {

/// Integer rectangle of cells, [x0, x1) × [y0, y1).
struct CellRect {
  int x0, y0, x1, y1;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

/// A wall laid by one split: the line of cells at `position` along `axis` (0: vertical wall at x, 1: horizontal
/// at y), spanning [from, to) on the other axis, separating the rectangles `low` and `high` of the split.
struct SplitWall {
  int axis, position, from, to;
};

class Builder {
 public:
  explicit Builder(const FloorPlanOptions& o)
      : options_(o),
        rng_(o.seed),
        wall_(std::max(1, static_cast<int>(std::lround(o.wall_thickness_m / o.resolution)))),
        door_(std::max(2, static_cast<int>(std::lround(o.door_width_m / o.resolution)))),
        min_room_(static_cast<int>(std::ceil(o.min_room_m / o.resolution))),
        max_room_(static_cast<int>(std::floor(o.max_room_m / o.resolution))),
        margin_(static_cast<int>(std::lround(o.margin_m / o.resolution))) {}

  FloorPlan build() {
    const int inner_w = static_cast<int>(std::lround(options_.width_m / options_.resolution));
    const int inner_h = static_cast<int>(std::lround(options_.height_m / options_.resolution));
    MapMetadata meta;
    meta.resolution = options_.resolution;
    meta.origin = Pose2{-margin_ * options_.resolution, -margin_ * options_.resolution, 0.0};
    plan_.map = OccupancyGrid(inner_w + 2 * margin_, inner_h + 2 * margin_, meta, OccupancyGrid::kUnknown);
    fill({margin_, margin_, margin_ + inner_w, margin_ + inner_h}, OccupancyGrid::kOccupied);
    split({margin_ + wall_, margin_ + wall_, margin_ + inner_w - wall_, margin_ + inner_h - wall_});
    for (const CellRect& r : leaves_) fill(r, OccupancyGrid::kFree);
    for (std::size_t i = 0; i < leaves_.size(); ++i) addRoom(static_cast<int>(i));
    for (const SplitWall& w : walls_) addDoor(w, /*required=*/true);
    addExtraDoors();
    addFurniture();
    return std::move(plan_);
  }

 private:
  void fill(const CellRect& r, std::int8_t value) {
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) plan_.map.cells()(x, y) = value;
  }

  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double uniform01() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }

  // Binary space partition: split along the longer side until rooms are at most max_room_ long.
  void split(const CellRect& r) {
    const bool can_x = r.width() >= 2 * min_room_ + wall_;
    const bool can_y = r.height() >= 2 * min_room_ + wall_;
    const bool must = std::max(r.width(), r.height()) > max_room_;
    if ((!can_x && !can_y) || (!must && uniform01() < 0.4)) {
      leaves_.push_back(r);
      return;
    }
    const int axis = (can_x && (!can_y || r.width() >= r.height())) ? 0 : 1;
    const int lo = axis == 0 ? r.x0 : r.y0;
    const int size = axis == 0 ? r.width() : r.height();
    const int pos = lo + uniformInt(min_room_, size - min_room_ - wall_);
    if (axis == 0) {
      walls_.push_back({0, pos, r.y0, r.y1});
      split({r.x0, r.y0, pos, r.y1});
      split({pos + wall_, r.y0, r.x1, r.y1});
    } else {
      walls_.push_back({1, pos, r.x0, r.x1});
      split({r.x0, r.y0, r.x1, pos});
      split({r.x0, pos + wall_, r.x1, r.y1});
    }
  }

  void addRoom(int id) {
    const CellRect& r = leaves_[static_cast<std::size_t>(id)];
    const double res = options_.resolution;
    const Eigen::Vector2d lo = plan_.map.cellToWorld({r.x0, r.y0}) - Eigen::Vector2d::Constant(0.5 * res);
    const Eigen::Vector2d hi = plan_.map.cellToWorld({r.x1 - 1, r.y1 - 1}) + Eigen::Vector2d::Constant(0.5 * res);
    plan_.rooms.push_back({id, "room " + std::to_string(id), Eigen::AlignedBox2d(lo, hi), false});
  }

  int leafAt(int x, int y) const {
    for (std::size_t i = 0; i < leaves_.size(); ++i) {
      const CellRect& r = leaves_[i];
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) return static_cast<int>(i);
    }
    return -1;
  }

  // Cells just before and after the wall at offset t along it.
  void sides(const SplitWall& w, int t, Cell* before, Cell* after) const {
    if (w.axis == 0) {
      *before = {w.position - 1, t};
      *after = {w.position + wall_, t};
    } else {
      *before = {t, w.position - 1};
      *after = {t, w.position + wall_};
    }
  }

  // Opens a door in the wall where a door-wide run has the same free room on both sides.
  bool addDoor(const SplitWall& w, bool required, int room_a = -1, int room_b = -1) {
    std::vector<int> starts;
    for (int t = w.from; t + door_ <= w.to; ++t) {
      Cell b0, a0, b1, a1;
      sides(w, t, &b0, &a0);
      sides(w, t + door_ - 1, &b1, &a1);
      const int lb = leafAt(b0.x, b0.y), la = leafAt(a0.x, a0.y);
      if (lb < 0 || la < 0 || lb != leafAt(b1.x, b1.y) || la != leafAt(a1.x, a1.y)) continue;
      if (room_a >= 0 && !((lb == room_a && la == room_b) || (lb == room_b && la == room_a))) continue;
      starts.push_back(t);
    }
    if (starts.empty()) {
      if (required) throw std::logic_error("floor plan: no place for a door (options too tight)");
      return false;
    }
    const int t = starts[static_cast<std::size_t>(uniformInt(0, static_cast<int>(starts.size()) - 1))];
    for (int k = 0; k < door_; ++k)
      for (int d = 0; d < wall_; ++d) {
        if (w.axis == 0) plan_.map.cells()(w.position + d, t + k) = OccupancyGrid::kFree;
        else plan_.map.cells()(t + k, w.position + d) = OccupancyGrid::kFree;
      }
    Cell b, a;
    sides(w, t + door_ / 2, &b, &a);
    const Cell mid = w.axis == 0 ? Cell{w.position + wall_ / 2, t + door_ / 2} : Cell{t + door_ / 2, w.position + wall_ / 2};
    plan_.doors.push_back({leafAt(b.x, b.y), leafAt(a.x, a.y), plan_.map.cellToWorld(mid)});
    return true;
  }

  bool connected(int a, int b) const {
    return std::any_of(plan_.doors.begin(), plan_.doors.end(), [&](const FloorPlanDoor& d) {
      return (d.room_a == a && d.room_b == b) || (d.room_a == b && d.room_b == a);
    });
  }

  // Adjacent rooms without a door between them get one with the given probability (loops in the building).
  void addExtraDoors() {
    for (const SplitWall& w : walls_) {
      std::vector<std::pair<int, int>> pairs;
      for (int t = w.from; t < w.to; ++t) {
        Cell b, a;
        sides(w, t, &b, &a);
        const int lb = leafAt(b.x, b.y), la = leafAt(a.x, a.y);
        if (lb >= 0 && la >= 0 && std::find(pairs.begin(), pairs.end(), std::make_pair(lb, la)) == pairs.end()) {
          pairs.emplace_back(lb, la);
        }
      }
      for (const auto& [lb, la] : pairs) {
        if (!connected(lb, la) && uniform01() < options_.extra_door_probability) addDoor(w, false, lb, la);
      }
    }
  }

  // One box per room, well away from walls so it never blocks a door or splits a room.
  void addFurniture() {
    const int clearance = static_cast<int>(std::ceil(1.0 / options_.resolution));
    for (const CellRect& r : leaves_) {
      if (uniform01() >= options_.furniture_probability) continue;
      const int free_w = r.width() - 2 * clearance, free_h = r.height() - 2 * clearance;
      if (free_w < 4 || free_h < 4) continue;
      const int bw = uniformInt(2, std::max(2, free_w / 2)), bh = uniformInt(2, std::max(2, free_h / 2));
      const int x0 = r.x0 + clearance + uniformInt(0, free_w - bw), y0 = r.y0 + clearance + uniformInt(0, free_h - bh);
      fill({x0, y0, x0 + bw, y0 + bh}, OccupancyGrid::kOccupied);
    }
  }

  const FloorPlanOptions& options_;
  std::mt19937_64 rng_;
  int wall_, door_, min_room_, max_room_, margin_;
  std::vector<CellRect> leaves_;
  std::vector<SplitWall> walls_;
  FloorPlan plan_;
};

}  // namespace

FloorPlan generateFloorPlan(const FloorPlanOptions& options) {
  std::string error;
  requireValid(options, "FloorPlanOptions");
  return Builder(options).build();
}

}  // namespace hnav
