// Views that cannot gain a texel (see view_cull.hpp): live region-of-interest triangles against a view's frustum
// and facing.

#include "view_cull.hpp"

#include <algorithm>
#include <cmath>

namespace hnav::nbv::detail {
namespace {

// Texels added on each side of a triangle's texel range (interpolated texture coordinates may round across).
constexpr int kTexelMargin = 1;
// Pixels added on each side of the image, and the relative widening of the near and far planes.
constexpr double kPixelMargin = 2.0;
constexpr double kDepthMargin = 1e-3;
// Metres: an eye at most this far behind a triangle's plane still counts as in front of it.
constexpr double kFacingMargin = 1e-4;

// Whether texel range [i0, i1] × [j0, j1] of `grid` holds a texel of the region that is not observed.
bool holdsUnseen(const TexelGrid& grid, const std::vector<std::uint8_t>& observed, int i0, int i1, int j0, int j1) {
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::size_t k = grid.index(i, j);
      if (grid.inside[k] && !observed[k]) return true;
    }
  }
  return false;
}

}  // namespace

LiveTriangles::LiveTriangles(const scene::PosedGeometry& geometry, const RoiTexels& roi,
                             const TexelObservations& seen) {
  for (std::size_t t = 0; t < roi.triangle_roi.size() && t < geometry.triangles.size(); ++t) {
    const std::int32_t r = roi.triangle_roi[t];
    if (r < 0 || static_cast<std::size_t>(r) >= seen.observed.size()) continue;
    const TexelGrid& grid = roi.grids[static_cast<std::size_t>(r)];
    const auto& uv = roi.triangle_uv[t];
    std::array<int, 2> lo{grid.size, grid.size};
    std::array<int, 2> hi{-1, -1};
    for (const Eigen::Vector2f& c : uv) {
      const auto texel = texelOf(c, grid.size);
      for (std::size_t k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], texel[k]);
        hi[k] = std::max(hi[k], texel[k]);
      }
    }
    const auto clampTexel = [&](int v) { return std::clamp(v, 0, grid.size - 1); };
    if (!holdsUnseen(grid, seen.observed[static_cast<std::size_t>(r)], clampTexel(lo[0] - kTexelMargin),
                     clampTexel(hi[0] + kTexelMargin), clampTexel(lo[1] - kTexelMargin),
                     clampTexel(hi[1] + kTexelMargin))) {
      continue;
    }
    const auto& tri = geometry.triangles[t];
    for (std::uint32_t v : tri) corners_.push_back(geometry.positions[v].cast<double>());
    const std::size_t a = corners_.size() - 3;
    const Eigen::Vector3d n = (corners_[a + 1] - corners_[a]).cross(corners_[a + 2] - corners_[a]);
    normals_.push_back(n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero());
  }
}

bool LiveTriangles::mayGain(const scene::CameraModel& camera) const {
  const Eigen::Matrix3d rt = camera.pose.linear().transpose();
  const Eigen::Vector3d eye = camera.pose.translation();
  // Half-spaces of the widened frustum in camera coordinates (OpenCV axes, z forward): a point is outside a side
  // when its value there is negative. Pixel u = fx x / z + cx covers [−0.5, width − 0.5].
  const double left = camera.cx + 0.5 + kPixelMargin;
  const double right = camera.width - 0.5 - camera.cx + kPixelMargin;
  const double top = camera.cy + 0.5 + kPixelMargin;
  const double bottom = camera.height - 0.5 - camera.cy + kPixelMargin;
  const double near = camera.near * (1.0 - kDepthMargin);
  const double far = camera.far * (1.0 + kDepthMargin);
  const auto sides = [&](const Eigen::Vector3d& p) {
    return std::array<double, 6>{camera.fx * p.x() + left * p.z(),  camera.fx * -p.x() + right * p.z(),
                                 camera.fy * p.y() + top * p.z(),   camera.fy * -p.y() + bottom * p.z(),
                                 p.z() - near,                      far - p.z()};
  };
  for (std::size_t t = 0; t < normals_.size(); ++t) {
    const Eigen::Vector3d* c = &corners_[3 * t];
    if (normals_[t].dot(eye - c[0]) < -kFacingMargin) continue;  // back face: culled by the marking pass
    const std::array<std::array<double, 6>, 3> s{sides(rt * (c[0] - eye)), sides(rt * (c[1] - eye)),
                                                 sides(rt * (c[2] - eye))};
    bool outside = false;
    for (std::size_t k = 0; k < 6 && !outside; ++k) outside = s[0][k] < 0.0 && s[1][k] < 0.0 && s[2][k] < 0.0;
    if (!outside) return true;
  }
  return false;
}

}  // namespace hnav::nbv::detail
