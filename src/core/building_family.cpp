#include "hnav/core/building_family.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "hnav/core/error.hpp"

namespace hnav {

std::string toString(BuildingKind kind) {
  switch (kind) {
    case BuildingKind::kCorridor: return "corridor";
    case BuildingKind::kRing: return "ring";
    case BuildingKind::kHall: return "hall";
    case BuildingKind::kWings: return "wings";
  }
  return "corridor";
}

BuildingKind parseBuildingKind(const std::string& name) {
  for (const BuildingKind k : {BuildingKind::kCorridor, BuildingKind::kRing, BuildingKind::kHall, BuildingKind::kWings}) {
    if (toString(k) == name) return k;
  }
  throw InputError("building kind", "'" + name + "' is not one of corridor, ring, hall, wings");
}

BuildingKind buildingKindOfSeed(std::uint64_t seed) {
  constexpr BuildingKind kinds[4] = {BuildingKind::kWings, BuildingKind::kCorridor, BuildingKind::kRing,
                                     BuildingKind::kHall};
  return kinds[seed % 4];
}

bool BuildingOptions::isValid(std::string* why) const {
  return checkRange(resolution, 0.01, 0.1, "resolution", why) &&
         checkRange(wall_thickness_m, resolution, 1.0, "wall_thickness_m", why) &&
         checkRange(door_width_m, std::max(0.5, 2.0 * resolution), 1.5, "door_width_m", why) &&
         checkRange(extra_door_probability, 0.0, 1.0, "extra_door_probability", why) &&
         checkRange(furniture_probability, 0.0, 1.0, "furniture_probability", why) &&
         checkRange(margin_m, 0.0, 100.0, "margin_m", why);
}

namespace {

using Box = Eigen::AlignedBox2d;

Box box(double x0, double y0, double x1, double y1) { return Box(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)); }

/// One free space of the layout: a room, a corridor strip or the hall.
struct Space {
  Box bounds;
  bool corridor = false;
};

/// Lays out spaces as rectangles (metres), connects them with doors and rasterises the result.
class Layout {
 public:
  explicit Layout(const BuildingOptions& o) : o_(o), rng_(o.seed * 0x9E3779B97F4A7C15ull + 17) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double wall() const { return o_.wall_thickness_m; }

  int add(const Box& b, bool corridor = false) {
    spaces_.push_back({b, corridor});
    return static_cast<int>(spaces_.size()) - 1;
  }

  /// Rooms side by side along `axis` (0: x, 1: y) from lo to hi, walls between, the other axis spanning
  /// [across0, across1]; widths drawn from [min_m, max_m].
  void addRow(int axis, double lo, double hi, double across0, double across1, double min_m, double max_m) {
    double at = lo;
    while (hi - at >= min_m - 1e-9) {
      double width = uniform(min_m, max_m);
      if (hi - at - width - wall() < min_m) width = hi - at;  // the last room takes what is left
      const double end = std::min(hi, at + width);
      add(axis == 0 ? box(at, across0, end, across1) : box(across0, at, across1, end));
      at = end + wall();
    }
  }

  /// Doors: every room to its best adjacent corridor, then rooms left unconnected to a connected neighbour,
  /// then extra doors between adjacent rooms.
  void connect() {
    const int n = static_cast<int>(spaces_.size());
    std::vector<int> component(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i) {
      if (spaces_[static_cast<std::size_t>(i)].corridor) component[static_cast<std::size_t>(i)] = 0;
    }
    if (n > 0 && component[0] < 0 && std::none_of(component.begin(), component.end(), [](int c) { return c == 0; })) {
      component[0] = 0;  // no corridor at all: grow from the first space
    }
    for (int i = 0; i < n; ++i) {
      if (spaces_[static_cast<std::size_t>(i)].corridor) continue;
      int best = -1;
      double best_overlap = 0.0;
      for (int j = 0; j < n; ++j) {
        if (!spaces_[static_cast<std::size_t>(j)].corridor) continue;
        const double ov = overlap(i, j);
        if (ov > best_overlap) best_overlap = ov, best = j;
      }
      if (best >= 0) {
        door(i, best);
        component[static_cast<std::size_t>(i)] = 0;
      }
    }
    for (bool grew = true; grew;) {
      grew = false;
      for (int i = 0; i < n; ++i) {
        if (component[static_cast<std::size_t>(i)] == 0) continue;
        for (int j = 0; j < n; ++j) {
          if (component[static_cast<std::size_t>(j)] == 0 && overlap(i, j) > 0.0) {
            door(i, j);
            component[static_cast<std::size_t>(i)] = 0;
            grew = true;
            break;
          }
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      if (component[static_cast<std::size_t>(i)] != 0) throw std::logic_error("building: a room has no neighbour");
    }
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (spaces_[static_cast<std::size_t>(i)].corridor || spaces_[static_cast<std::size_t>(j)].corridor) continue;
        if (!hasDoor(i, j) && overlap(i, j) > 0.0 && uniform(0.0, 1.0) < o_.extra_door_probability) door(i, j);
      }
    }
  }

  /// Rasterises walls around every space, the spaces, the doors and the furniture.
  FloorPlan build() {
    Box all;
    for (const Space& s : spaces_) all.extend(s.bounds);
    const double res = o_.resolution, pad = wall() + o_.margin_m;
    MapMetadata meta;
    meta.resolution = res;
    meta.origin = Pose2{all.min().x() - pad, all.min().y() - pad, 0.0};
    const int w = static_cast<int>(std::ceil((all.sizes().x() + 2 * pad) / res));
    const int h = static_cast<int>(std::ceil((all.sizes().y() + 2 * pad) / res));
    FloorPlan plan;
    plan.map = OccupancyGrid(w, h, meta, OccupancyGrid::kUnknown);
    origin_ = Eigen::Vector2d(meta.origin.x, meta.origin.y);
    const Eigen::Vector2d thick = Eigen::Vector2d::Constant(wall());
    for (const Space& s : spaces_) fill(plan.map, Box(s.bounds.min() - thick, s.bounds.max() + thick), OccupancyGrid::kOccupied);
    for (const Space& s : spaces_) fill(plan.map, s.bounds, OccupancyGrid::kFree);
    for (const DoorRect& d : doors_) fill(plan.map, d.opening, OccupancyGrid::kFree);
    for (std::size_t i = 0; i < spaces_.size(); ++i) {
      const Space& s = spaces_[i];
      const std::string name = (s.corridor ? "corridor " : "room ") + std::to_string(i);
      plan.rooms.push_back({static_cast<int>(i), name, s.bounds, s.corridor});
    }
    for (const DoorRect& d : doors_) plan.doors.push_back({d.a, d.b, d.opening.center()});
    addFurniture(plan.map);
    return plan;
  }

 private:
  struct DoorRect {
    int a, b;
    Box opening;
  };

  // Length along which spaces i and j face each other across one wall, less the door's clearance; 0 when they
  // are not neighbours or the shared stretch cannot hold a door.
  double overlap(int i, int j) const {
    const Box& a = spaces_[static_cast<std::size_t>(i)].bounds;
    const Box& b = spaces_[static_cast<std::size_t>(j)].bounds;
    const double tol = 0.5 * o_.resolution;
    for (int axis = 0; axis < 2; ++axis) {
      const double gap = std::max(b.min()(axis) - a.max()(axis), a.min()(axis) - b.max()(axis));
      if (std::abs(gap - wall()) > tol) continue;
      const int other = 1 - axis;
      const double lo = std::max(a.min()(other), b.min()(other)), hi = std::min(a.max()(other), b.max()(other));
      const double usable = hi - lo - o_.door_width_m - 0.4;
      if (usable > 0.0) return usable;
    }
    return 0.0;
  }

  bool hasDoor(int i, int j) const {
    return std::any_of(doors_.begin(), doors_.end(),
                       [&](const DoorRect& d) { return (d.a == i && d.b == j) || (d.a == j && d.b == i); });
  }

  // Opens a door at a random place of the wall between neighbours i and j.
  void door(int i, int j) {
    const Box& a = spaces_[static_cast<std::size_t>(i)].bounds;
    const Box& b = spaces_[static_cast<std::size_t>(j)].bounds;
    const double tol = 0.5 * o_.resolution, half = 0.5 * o_.door_width_m;
    for (int axis = 0; axis < 2; ++axis) {
      const bool b_after = std::abs(b.min()(axis) - a.max()(axis) - wall()) <= tol;
      const bool b_before = std::abs(a.min()(axis) - b.max()(axis) - wall()) <= tol;
      if (!b_after && !b_before) continue;
      const int other = 1 - axis;
      const double lo = std::max(a.min()(other), b.min()(other)) + 0.2 + half;
      const double hi = std::min(a.max()(other), b.max()(other)) - 0.2 - half;
      if (hi < lo) continue;
      const double at = uniform(lo, hi);
      const double w0 = b_after ? a.max()(axis) : b.max()(axis);
      Eigen::Vector2d p0, p1;
      p0(axis) = w0 - o_.resolution, p1(axis) = w0 + wall() + o_.resolution;
      p0(other) = at - half, p1(other) = at + half;
      doors_.push_back({i, j, Box(p0, p1)});
      return;
    }
    throw std::logic_error("building: door between spaces that are not neighbours");
  }

  Cell toCell(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround((p.x() - origin_.x()) / o_.resolution)),
            static_cast<int>(std::lround((p.y() - origin_.y()) / o_.resolution))};
  }

  void fill(OccupancyGrid& map, const Box& b, std::int8_t value) const {
    const Cell lo = toCell(b.min()), hi = toCell(b.max());
    for (int y = std::max(0, lo.y); y < std::min(map.height(), hi.y); ++y) {
      for (int x = std::max(0, lo.x); x < std::min(map.width(), hi.x); ++x) map.cells()(x, y) = value;
    }
  }

  // Boxes kept 1 m (rooms) or 1.5 m (halls) from walls, so no door or passage is ever blocked.
  void addFurniture(OccupancyGrid& map) {
    for (const Space& s : spaces_) {
      const bool hall = s.corridor && s.bounds.sizes().minCoeff() > 4.0;
      if (s.corridor && !hall) continue;
      const double keep = hall ? 1.5 : 1.0;
      const int count = hall ? uniformInt(2, 5) : (uniform(0.0, 1.0) < o_.furniture_probability ? 1 : 0);
      const Eigen::Vector2d lo = s.bounds.min() + Eigen::Vector2d::Constant(keep);
      const Eigen::Vector2d hi = s.bounds.max() - Eigen::Vector2d::Constant(keep);
      if ((hi - lo).minCoeff() < 0.6) continue;
      for (int k = 0; k < count; ++k) {
        const double bw = uniform(0.4, std::min(1.6, 0.5 * (hi.x() - lo.x())));
        const double bh = uniform(0.4, std::min(1.6, 0.5 * (hi.y() - lo.y())));
        const double x0 = uniform(lo.x(), hi.x() - bw), y0 = uniform(lo.y(), hi.y() - bh);
        fill(map, box(x0, y0, x0 + bw, y0 + bh), OccupancyGrid::kOccupied);
      }
    }
  }

  const BuildingOptions& o_;
  std::mt19937_64 rng_;
  std::vector<Space> spaces_;
  std::vector<DoorRect> doors_;
  Eigen::Vector2d origin_{0.0, 0.0};
};

// A long corridor along x with a row of rooms on each side.
void layCorridor(Layout& l) {
  const double w = l.wall(), length = l.uniform(30.0, 48.0), cw = l.uniform(1.8, 2.5);
  const double below = l.uniform(4.0, 6.0), above = l.uniform(4.0, 6.0);
  l.addRow(0, 0.0, length, 0.0, below, 3.0, 5.5);
  const double c0 = below + w;
  l.add(box(0.0, c0, length, c0 + cw), true);
  l.addRow(0, 0.0, length, c0 + cw + w, c0 + cw + w + above, 3.0, 5.5);
}

// A ring of corridors around a core of rooms, rooms along the outside.
void layRing(Layout& l) {
  const double w = l.wall(), width = l.uniform(26.0, 36.0), height = l.uniform(20.0, 26.0);
  const double d = l.uniform(3.5, 5.0), cw = l.uniform(1.8, 2.4);
  l.addRow(0, 0.0, width, 0.0, d, 3.0, 5.5);                        // bottom band
  l.addRow(0, 0.0, width, height - d, height, 3.0, 5.5);            // top band
  const double x0 = d + w, x1 = width - d - w, y0 = d + w, y1 = height - d - w;
  l.addRow(1, y0, y1, 0.0, d, 3.0, 5.5);                            // left band
  l.addRow(1, y0, y1, width - d, width, 3.0, 5.5);                  // right band
  l.add(box(x0, y0, x1, y0 + cw), true);
  l.add(box(x0, y1 - cw, x1, y1), true);
  l.add(box(x0, y0, x0 + cw, y1), true);
  l.add(box(x1 - cw, y0, x1, y1), true);
  l.addRow(0, x0 + cw + w, x1 - cw - w, y0 + cw + w, y1 - cw - w, 3.5, 8.0);  // the core
}

// An open-plan hall (with furniture) and rows of side rooms along two or three of its walls.
void layHall(Layout& l) {
  const double w = l.wall(), width = l.uniform(20.0, 30.0), hall = l.uniform(9.0, 14.0);
  const double below = l.uniform(3.5, 5.0), above = l.uniform(3.5, 5.0);
  l.addRow(0, 0.0, width, 0.0, below, 3.0, 5.0);
  const double h0 = below + w, h1 = h0 + hall;
  l.add(box(0.0, h0, width, h1), true);
  l.addRow(0, 0.0, width, h1 + w, h1 + w + above, 3.0, 5.0);
  if (l.uniform(0.0, 1.0) < 0.5) l.addRow(1, h0, h1, width + w, width + w + l.uniform(3.5, 5.0), 3.0, 5.0);
}

// A spine corridor with rooms below it and two or three wings going up from it, each a corridor between two
// rows of rooms; outside between the wings.
void layWings(Layout& l) {
  const double w = l.wall(), cw = l.uniform(1.8, 2.4), below = l.uniform(4.0, 5.5);
  const int wings = l.uniformInt(2, 3);
  std::vector<double> corridor_x;
  double x = 0.0;
  const double spine0 = below + w, spine1 = spine0 + cw;
  for (int k = 0; k < wings; ++k) {
    const double left = l.uniform(3.5, 5.0), right = l.uniform(3.5, 5.0), length = l.uniform(12.0, 22.0);
    const double c0 = x + left + w;
    l.addRow(1, spine1 + w, spine1 + w + length, x, x + left, 3.0, 5.0);
    l.add(box(c0, spine0, c0 + cw, spine1 + w + length), true);
    l.addRow(1, spine1 + w, spine1 + w + length, c0 + cw + w, c0 + cw + w + right, 3.0, 5.0);
    x = c0 + cw + w + right + (k + 1 < wings ? l.uniform(3.0, 6.0) : 0.0);
  }
  l.add(box(0.0, spine0, x, spine1), true);
  l.addRow(0, 0.0, x, 0.0, below, 3.0, 5.5);
}

}  // namespace

FloorPlan generateBuilding(const BuildingOptions& options) {
  requireValid(options, "building options");
  Layout layout(options);
  switch (options.kind) {
    case BuildingKind::kCorridor: layCorridor(layout); break;
    case BuildingKind::kRing: layRing(layout); break;
    case BuildingKind::kHall: layHall(layout); break;
    case BuildingKind::kWings: layWings(layout); break;
  }
  layout.connect();
  return layout.build();
}

}  // namespace hnav
