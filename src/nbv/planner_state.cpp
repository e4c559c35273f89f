// Geometry of the next-best-view loop's states: moving parts of articulations, panorama centres at openings,
// camera-surface heights per floor cell, the robot's nearest free cell.

#include "planner_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hnav/core/error.hpp"
#include "view_geometry.hpp"

namespace hnav::nbv::detail {

std::vector<MovingPart> movingParts(const scene::Scene& scene) {
  const scene::ArticulationState closed = scene::ArticulationState::uniform(scene, 0.0);
  const scene::PosedGeometry rest = scene::poseScene(scene, closed);
  std::vector<MovingPart> parts(scene.articulations.size());
  for (std::size_t a = 0; a < parts.size(); ++a) {
    scene::ArticulationState open = closed;
    open.p[a] = 1.0;
    const scene::PosedGeometry moved = scene::poseScene(scene, open);
    if (moved.positions.size() != rest.positions.size()) continue;  // a pose that changes the mesh: no box
    MovingPart& part = parts[a];
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (std::size_t v = 0; v < rest.positions.size(); ++v) {
      if ((moved.positions[v] - rest.positions[v]).norm() <= 1e-5f) continue;
      part.vertices.push_back(static_cast<std::uint32_t>(v));
      lo = lo.cwiseMin(rest.positions[v].cast<double>());
      hi = hi.cwiseMax(rest.positions[v].cast<double>());
    }
    if (!part.vertices.empty()) {
      part.closed_min = lo;
      part.closed_max = hi;
    }
  }
  return parts;
}

namespace {

void addCentre(std::vector<Eigen::Vector3d>& centres, const Eigen::Vector3d& c) {
  for (const Eigen::Vector3d& other : centres) {
    if ((other - c).norm() < 0.05) return;
  }
  centres.push_back(c);
}

}  // namespace

std::vector<Eigen::Vector3d> panoramaCentres(const StateData& data, const std::vector<MovingPart>& parts) {
  std::vector<Eigen::Vector3d> centres;
  for (std::size_t a = 0; a < parts.size() && a < data.state.p.size(); ++a) {
    const MovingPart& part = parts[a];
    if (data.state.p[a] <= 0.0 || part.vertices.empty()) continue;
    const Eigen::Vector3d lo = part.closed_min, hi = part.closed_max;
    const Eigen::Vector3d mid = 0.5 * (lo + hi);
    addCentre(centres, mid);
    const int axis = hi.x() - lo.x() >= hi.y() - lo.y() ? 0 : 1;
    for (double f : {0.1, 0.9}) {
      Eigen::Vector3d end = mid;
      end[axis] = lo[axis] + f * (hi[axis] - lo[axis]);
      addCentre(centres, end);
    }
    Eigen::Vector3d now_lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d now_hi = -now_lo;
    for (std::uint32_t v : part.vertices) {
      if (v >= data.geometry.positions.size()) continue;
      now_lo = now_lo.cwiseMin(data.geometry.positions[v].cast<double>());
      now_hi = now_hi.cwiseMax(data.geometry.positions[v].cast<double>());
    }
    if (now_lo.allFinite() && now_hi.allFinite()) {
      addCentre(centres, {0.5 * (now_lo.x() + now_hi.x()), 0.5 * (now_lo.y() + now_hi.y()), now_hi.z() + 0.02});
    }
  }
  for (std::size_t r = 0; r < data.roi.grids.size(); ++r) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (std::size_t t = 0; t < data.roi.triangle_roi.size(); ++t) {
      if (data.roi.triangle_roi[t] != static_cast<std::int32_t>(r)) continue;
      for (std::uint32_t v : data.geometry.triangles[t]) {
        lo = lo.cwiseMin(data.geometry.positions[v].cast<double>());
        hi = hi.cwiseMax(data.geometry.positions[v].cast<double>());
      }
    }
    if (lo.allFinite() && hi.allFinite()) addCentre(centres, 0.5 * (lo + hi));
  }
  return centres;
}

Grid2D<float> cameraSurfaceHeights(const scene::Scene& scene, const scene::PosedGeometry& geometry,
                                   const FloorGrid& floor) {
  const int w = floor.obstacles.width(), h = floor.obstacles.height();
  Grid2D<float> z(w, h, std::numeric_limits<float>::quiet_NaN());
  const std::vector<std::uint8_t> surface = cameraSurfaceTriangles(scene, geometry);
  const double res = floor.resolution;
  for (std::size_t t = 0; t < geometry.triangles.size(); ++t) {
    if (!surface[t]) continue;
    const auto& tri = geometry.triangles[t];
    const Eigen::Vector3d a = geometry.positions[tri[0]].cast<double>();
    const Eigen::Vector3d b = geometry.positions[tri[1]].cast<double>();
    const Eigen::Vector3d c = geometry.positions[tri[2]].cast<double>();
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-12) continue;  // vertical in the floor's projection
    const double xmin = std::min({a.x(), b.x(), c.x()}), xmax = std::max({a.x(), b.x(), c.x()});
    const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
    const int x0 = std::max(0, static_cast<int>(std::floor((xmin - floor.origin.x()) / res - 0.5)));
    const int x1 = std::min(w - 1, static_cast<int>(std::ceil((xmax - floor.origin.x()) / res - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor((ymin - floor.origin.y()) / res - 0.5)));
    const int y1 = std::min(h - 1, static_cast<int>(std::ceil((ymax - floor.origin.y()) / res - 0.5)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d p = floor.cellCentre({x, y});
        const double l1 = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / det;
        const double l2 = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / det;
        if (l1 < -1e-9 || l2 < -1e-9 || l1 + l2 > 1.0 + 1e-9) continue;
        const auto height = static_cast<float>(a.z() + l1 * (b.z() - a.z()) + l2 * (c.z() - a.z()));
        if (std::isnan(z(x, y)) || height > z(x, y)) z(x, y) = height;
      }
    }
  }
  return z;
}

Cell nearestFreeCell(const CostMap& map, const FloorGrid& floor, const Eigen::Vector2d& xy) {
  Cell best{-1, -1};
  double best_d = std::numeric_limits<double>::infinity();
  for (int y = 0; y < map.cost.height(); ++y) {
    for (int x = 0; x < map.cost.width(); ++x) {
      if (!std::isfinite(map.cost(x, y))) continue;
      const double d = (floor.cellCentre({x, y}) - xy).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = {x, y};
      }
    }
  }
  if (best.x < 0) throw InputError("scene", "every floor cell is within the lethal margin of an obstacle");
  return best;
}

}  // namespace hnav::nbv::detail
