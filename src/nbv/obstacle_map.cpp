// The floor grid of a scene: triangles clipped to the robot's height band, projected onto the floor and
// rasterised conservatively (every cell whose square the projected polygon touches).

#include "hnav/nbv/obstacle_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "hnav/core/error.hpp"

namespace hnav::nbv {
namespace {

using Polygon = std::vector<Eigen::Vector3d>;

// Sutherland–Hodgman against one plane: keeps the part where sign · (z − level) ≥ 0.
Polygon clipZ(const Polygon& in, double level, double sign) {
  Polygon out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const double da = sign * (a.z() - level);
    const double db = sign * (b.z() - level);
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// Separating-axis test of a convex polygon (projected, in cell units) against the unit square at (x, y).
bool overlapsCell(const std::vector<Eigen::Vector2d>& poly, int x, int y) {
  const Eigen::Vector2d corners[4] = {{x, y}, {x + 1.0, y}, {x + 1.0, y + 1.0}, {x, y + 1.0}};
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d edge = poly[(i + 1) % poly.size()] - poly[i];
    const Eigen::Vector2d axis(-edge.y(), edge.x());
    if (axis.squaredNorm() < 1e-18) continue;
    double pmin = std::numeric_limits<double>::infinity(), pmax = -pmin;
    for (const auto& v : poly) {
      pmin = std::min(pmin, axis.dot(v));
      pmax = std::max(pmax, axis.dot(v));
    }
    double cmin = std::numeric_limits<double>::infinity(), cmax = -cmin;
    for (const auto& c : corners) {
      cmin = std::min(cmin, axis.dot(c));
      cmax = std::max(cmax, axis.dot(c));
    }
    if (pmax < cmin || cmax < pmin) return false;
  }
  return true;
}

}  // namespace

bool ObstacleMapOptions::isValid(std::string* why) const {
  if (!checkRange(cells, 2, 8192, "cells", why)) return false;
  if (!checkRange(min_height, -1e3, 1e3, "min_height", why)) return false;
  if (!checkRange(max_height, min_height, 1e3, "max_height", why, true)) return false;
  return true;
}

Eigen::Vector2d FloorGrid::cellCentre(Cell c) const {
  return origin + resolution * Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
}

FloorGrid obstacleMap(const scene::Scene& scene, const scene::ArticulationState& state,
                      const ObstacleMapOptions& options) {
  requireValid(options, "obstacle map options");
  if (scene.semantic.floor.empty()) throw InputError("scene", "no floor part (a node named 'floor')");
  std::set<std::uint32_t> floor_ids, ignored_ids;
  for (int node : scene.semantic.floor) floor_ids.insert(scene.nodes[static_cast<std::size_t>(node)].object_id);
  ignored_ids = floor_ids;
  for (int node : scene.semantic.camera_surfaces) {
    ignored_ids.insert(scene.nodes[static_cast<std::size_t>(node)].object_id);
  }
  ignored_ids.erase(0u);
  floor_ids.erase(0u);
  const scene::PosedGeometry geometry = scene::poseScene(scene, state);

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::size_t v = 0; v < geometry.positions.size(); ++v) {
    if (floor_ids.count(geometry.object_ids[v]) == 0) continue;
    lo = lo.cwiseMin(geometry.positions[v].cast<double>());
    hi = hi.cwiseMax(geometry.positions[v].cast<double>());
  }
  if (!(hi.x() > lo.x() && hi.y() > lo.y())) throw InputError("scene", "the floor part has no extent in x and y");

  FloorGrid grid;
  grid.floor_z = hi.z();
  grid.origin = lo.head<2>();
  grid.resolution = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / options.cells;
  const int width = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / grid.resolution - 1e-9)));
  const int height = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / grid.resolution - 1e-9)));
  grid.obstacles = GridMask(width, height, 0);
  const double z_lo = grid.floor_z + options.min_height;
  const double z_hi = grid.floor_z + options.max_height;

  for (const auto& tri : geometry.triangles) {
    if (ignored_ids.count(geometry.object_ids[tri[0]]) != 0) continue;
    Polygon poly;
    for (std::uint32_t v : tri) poly.push_back(geometry.positions[v].cast<double>());
    poly = clipZ(clipZ(poly, z_lo, 1.0), z_hi, -1.0);
    if (poly.empty()) continue;
    std::vector<Eigen::Vector2d> cells_poly;
    Eigen::Vector2d pmin = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), pmax = -pmin;
    for (const auto& p : poly) {
      cells_poly.push_back((p.head<2>() - grid.origin) / grid.resolution);
      pmin = pmin.cwiseMin(cells_poly.back());
      pmax = pmax.cwiseMax(cells_poly.back());
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(pmin.x())));
    const int y0 = std::max(0, static_cast<int>(std::floor(pmin.y())));
    const int x1 = std::min(width - 1, static_cast<int>(std::floor(pmax.x())));
    const int y1 = std::min(height - 1, static_cast<int>(std::floor(pmax.y())));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (grid.obstacles(x, y) == 0 && overlapsCell(cells_poly, x, y)) grid.obstacles(x, y) = 1;
      }
    }
  }
  return grid;
}

GridMask padGrid(const GridMask& grid, int width, int height, std::uint8_t fill) {
  if (width < grid.width() || height < grid.height()) throw std::logic_error("padGrid: the new size is smaller");
  GridMask out(width, height, fill);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) out(x, y) = grid(x, y);
  }
  return out;
}

}  // namespace hnav::nbv
