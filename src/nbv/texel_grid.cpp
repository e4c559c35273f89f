// Texel grids of the regions of interest: sizes from surface area, membership by texel centre, UV atlases.

#include "hnav/nbv/texel_grid.hpp"

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"

namespace hnav::nbv {

bool TexelGridOptions::isValid(std::string* why) const {
  if (!checkRange(texel_size, 0.0, 10.0, "texel_size", why, true)) return false;
  if (!checkRange(max_size, 1, 16384, "max_size", why)) return false;
  if (size != 0 && !checkRange(size, 1, max_size, "size (0 or at most max_size)", why)) return false;
  return true;
}

std::size_t RoiTexels::texelCount() const {
  std::size_t n = 0;
  for (const auto& g : grids) n += g.texel_count;
  return n;
}

int RoiTexels::maxSize() const {
  int n = 0;
  for (const auto& g : grids) n = std::max(n, g.size);
  return n;
}

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Marks the texels whose centres lie in the UV triangle (edges included, either winding).
void markTriangle(TexelGrid& grid, const std::array<Eigen::Vector2f, 3>& uv) {
  const Eigen::Vector2d a = uv[0].cast<double>();
  const Eigen::Vector2d b = uv[1].cast<double>();
  const Eigen::Vector2d c = uv[2].cast<double>();
  const double area = cross2(b - a, c - a);
  if (area == 0.0 || !std::isfinite(area)) return;
  const double n = grid.size;
  const auto lo = [&](double x) { return std::clamp(static_cast<int>(std::floor(x * n - 0.5)), 0, grid.size - 1); };
  const auto hi = [&](double x) { return std::clamp(static_cast<int>(std::ceil(x * n - 0.5)), 0, grid.size - 1); };
  const double eps = 1e-12 * std::abs(area);
  for (int j = lo(std::min({a.y(), b.y(), c.y()})); j <= hi(std::max({a.y(), b.y(), c.y()})); ++j) {
    for (int i = lo(std::min({a.x(), b.x(), c.x()})); i <= hi(std::max({a.x(), b.x(), c.x()})); ++i) {
      const Eigen::Vector2d p((i + 0.5) / n, (j + 0.5) / n);
      const double w0 = cross2(b - a, p - a) / area;
      const double w1 = cross2(c - b, p - b) / area;
      const double w2 = cross2(a - c, p - c) / area;
      if (w0 >= -eps && w1 >= -eps && w2 >= -eps) grid.inside[grid.index(i, j)] = 1;
    }
  }
}

double uvArea(const std::array<Eigen::Vector2f, 3>& uv) {
  return 0.5 * std::abs(cross2((uv[1] - uv[0]).cast<double>(), (uv[2] - uv[0]).cast<double>()));
}

}  // namespace

RoiTexels buildRoiTexels(const scene::Scene& scene, const scene::PosedGeometry& geometry,
                         const TexelGridOptions& options) {
  requireValid(options, "texel grid options");
  RoiTexels out;
  const std::size_t triangles = geometry.triangles.size();
  out.triangle_roi.assign(triangles, -1);
  out.triangle_uv.assign(triangles, {Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero()});
  for (int node : scene.semantic.regions_of_interest) {
    TexelGrid grid;
    grid.node = node;
    grid.name = scene.nodes[static_cast<std::size_t>(node)].name;
    grid.object_id = scene.nodes[static_cast<std::size_t>(node)].object_id;
    out.grids.push_back(grid);
  }
  // The region's triangles and their areas in the world and in UV space.
  std::vector<std::vector<std::size_t>> members(out.grids.size());
  for (std::size_t t = 0; t < triangles; ++t) {
    const auto& tri = geometry.triangles[t];
    for (std::size_t r = 0; r < out.grids.size(); ++r) {
      if (out.grids[r].object_id != 0 && geometry.object_ids[tri[0]] == out.grids[r].object_id) {
        out.triangle_roi[t] = static_cast<std::int32_t>(r);
        members[r].push_back(t);
        for (int k = 0; k < 3; ++k) out.triangle_uv[t][static_cast<std::size_t>(k)] = geometry.uvs[tri[static_cast<std::size_t>(k)]];
      }
    }
  }
  for (std::size_t r = 0; r < out.grids.size(); ++r) {
    TexelGrid& grid = out.grids[r];
    double world_area = 0.0;
    double uv_area = 0.0;
    for (std::size_t t : members[r]) {
      const auto& tri = geometry.triangles[t];
      const Eigen::Vector3d e1 = (geometry.positions[tri[1]] - geometry.positions[tri[0]]).cast<double>();
      const Eigen::Vector3d e2 = (geometry.positions[tri[2]] - geometry.positions[tri[0]]).cast<double>();
      world_area += 0.5 * e1.cross(e2).norm();
      uv_area += uvArea(out.triangle_uv[t]);
    }
    if (!(uv_area > 1e-12) && !members[r].empty()) {
      // No usable texture coordinates: triangle k gets the lower-left half of atlas cell k (a small margin keeps
      // cells apart).
      grid.generated_uvs = true;
      const int cells = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(members[r].size()))));
      const float cell = 1.0f / static_cast<float>(cells);
      uv_area = 0.0;
      for (std::size_t k = 0; k < members[r].size(); ++k) {
        const Eigen::Vector2f corner(static_cast<float>(k % static_cast<std::size_t>(cells)) * cell,
                                     static_cast<float>(k / static_cast<std::size_t>(cells)) * cell);
        const float m = 0.05f * cell;
        auto& uv = out.triangle_uv[members[r][k]];
        uv = {corner + Eigen::Vector2f(m, m), corner + Eigen::Vector2f(cell - m, m), corner + Eigen::Vector2f(m, cell - m)};
        uv_area += uvArea(uv);
      }
    }
    if (options.size > 0) {
      grid.size = options.size;
    } else {
      const double texels = uv_area > 0.0 ? std::sqrt(world_area / uv_area) / options.texel_size : 1.0;
      grid.size = static_cast<int>(std::clamp(std::ceil(texels), 1.0, static_cast<double>(options.max_size)));
    }
    grid.inside.assign(static_cast<std::size_t>(grid.size) * static_cast<std::size_t>(grid.size), 0);
    for (std::size_t t : members[r]) markTriangle(grid, out.triangle_uv[t]);
    grid.texel_count = static_cast<std::size_t>(std::count(grid.inside.begin(), grid.inside.end(), 1));
  }
  return out;
}

TexelObservations TexelObservations::none(const RoiTexels& roi) {
  TexelObservations out;
  for (const auto& g : roi.grids) out.observed.emplace_back(g.inside.size(), 0);
  return out;
}

std::size_t TexelObservations::observedCount(const RoiTexels& roi) const {
  std::size_t n = 0;
  for (std::size_t r = 0; r < roi.grids.size() && r < observed.size(); ++r) {
    const auto& inside = roi.grids[r].inside;
    for (std::size_t i = 0; i < inside.size() && i < observed[r].size(); ++i) n += inside[i] && observed[r][i];
  }
  return n;
}

double TexelObservations::coverage(const RoiTexels& roi) const {
  const std::size_t total = roi.texelCount();
  return total == 0 ? 0.0 : static_cast<double>(observedCount(roi)) / static_cast<double>(total);
}

}  // namespace hnav::nbv
