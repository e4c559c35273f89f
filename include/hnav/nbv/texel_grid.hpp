#pragma once
/// @file
/// Texel grids of the regions of interest (thesis ch. 6.3, 6.4.4): the information gain counts texels of R, so
/// every region gets a square grid over its texture coordinates. The scene file's own texture (the thesis's
/// `target.png`) is not needed: a grid is built from the mesh's UVs alone, and a mesh without usable UVs gets
/// an atlas with one cell per triangle. Shared by the GL kernels and their CPU references.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hnav/scene/pose.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv {

/// How fine the texel grids are.
struct TexelGridOptions {
  double texel_size = 0.005;  ///< metres: the edge of one texel on the surface, used when `size` is 0
  int size = 0;               ///< texels per side of every region's grid (e.g. 1024 as in the thesis); 0 = from texel_size
  int max_size = 2048;        ///< upper bound of a grid's side, texels

  bool isValid(std::string* why) const;
};

/// One region's grid: size × size texels over texture coordinates [0, 1]²; texel (i, j) covers
/// u ∈ [i, i + 1) / size and v ∈ [j, j + 1) / size (v upwards). A texel belongs to the region when its centre
/// lies in the UV image of one of the region's triangles; only those texels are counted and covered.
struct TexelGrid {
  std::string name;                  ///< the region's node name
  int node = -1;                     ///< index into Scene::nodes
  std::uint32_t object_id = 0;       ///< the node's object id
  int size = 0;                      ///< texels per side
  bool generated_uvs = false;        ///< the mesh had no usable UVs: one atlas cell per triangle
  std::vector<std::uint8_t> inside;  ///< size², 1 for the region's texels; index j · size + i
  std::size_t texel_count = 0;       ///< texels with inside = 1

  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(size) + static_cast<std::size_t>(i);
  }
};

/// The regions of interest of one posed scene: their grids and, per triangle of the posed geometry, which region
/// it belongs to and the texel coordinates of its corners.
struct RoiTexels {
  std::vector<TexelGrid> grids;                             ///< Scene::semantic.regions_of_interest order
  std::vector<std::int32_t> triangle_roi;                   ///< per PosedGeometry triangle: region index, −1 = none
  std::vector<std::array<Eigen::Vector2f, 3>> triangle_uv;  ///< per triangle: texel coordinates (0 for none)

  /// Texels of all regions.
  std::size_t texelCount() const;
  /// The largest grid side (0 without regions).
  int maxSize() const;
};

/// Builds the grids for `geometry` (posed from `scene`); throws InputError("texel grid options", …) on bad
/// options. A region whose triangles span no UV area gets a generated atlas. Grid sizes come from the posed
/// surface area, so poses of rigidly moving regions give the same grids.
RoiTexels buildRoiTexels(const scene::Scene& scene, const scene::PosedGeometry& geometry,
                         const TexelGridOptions& options = {});

/// The texel of texture coordinates `uv` on a size × size grid: clamp(floor(uv · size), 0, size − 1), in float
/// arithmetic exactly as the GL kernels compute it.
inline std::array<int, 2> texelOf(const Eigen::Vector2f& uv, int size) {
  const float n = static_cast<float>(size);
  std::array<int, 2> t{};
  for (int k = 0; k < 2; ++k) {
    const float f = std::floor(uv[k] * n);
    t[static_cast<std::size_t>(k)] = !(f >= 0.0f) ? 0 : (f > n - 1.0f ? size - 1 : static_cast<int>(f));
  }
  return t;
}

/// Which texels of each region have been observed: the state Algorithm 6.4 updates.
struct TexelObservations {
  std::vector<std::vector<std::uint8_t>> observed;  ///< per region, size² flags (1 = observed)

  /// Nothing observed yet.
  static TexelObservations none(const RoiTexels& roi);
  /// Observed texels of the regions (texels outside a region are not counted).
  std::size_t observedCount(const RoiTexels& roi) const;
  /// observedCount / RoiTexels::texelCount (0 without texels).
  double coverage(const RoiTexels& roi) const;
};

}  // namespace hnav::nbv
