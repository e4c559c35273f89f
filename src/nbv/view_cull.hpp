#pragma once
// Private to the next-best-view loop: which views cannot gain a texel, decided on the CPU before rendering.
// A view marks a texel only where it rasterises the front face of a region-of-interest triangle whose texture
// coordinates reach an unseen texel; a view whose frustum holds no front face of such a "live" triangle gains 0,
// so it need not be rendered (Alg. 6.4 would count 0 for it). The test is conservative — occlusion is ignored and
// the frustum and texel ranges are widened by a margin — so no view that could gain is ever dropped.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hnav/nbv/texel_grid.hpp"
#include "hnav/scene/camera.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv::detail {

/// The live region-of-interest triangles of one posed state (those whose texel range holds an unseen texel of
/// their region), with their corners in world metres.
class LiveTriangles {
 public:
  /// `roi` must be the texel grids of `geometry`; `seen` the committed observations of those grids.
  LiveTriangles(const scene::PosedGeometry& geometry, const RoiTexels& roi, const TexelObservations& seen);

  /// False only when `camera` cannot see an unseen texel: every live triangle lies outside its (widened)
  /// frustum or turns its back to the camera's eye.
  bool mayGain(const scene::CameraModel& camera) const;
  /// Live triangles.
  std::size_t size() const { return corners_.size() / 3; }

 private:
  std::vector<Eigen::Vector3d> corners_;  // three per live triangle, counter-clockwise seen from its front
  std::vector<Eigen::Vector3d> normals_;  // per live triangle: unit normal of its front side
};

}  // namespace hnav::nbv::detail
