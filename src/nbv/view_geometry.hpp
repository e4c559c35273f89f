#pragma once
// Private helpers of the view kernels (Alg. 6.4–6.6): which triangles are camera surfaces, triangle subsets for
// the ray-cast references, vertex buffers for the GL kernels.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hnav/gl/objects.hpp"
#include "hnav/nbv/panorama.hpp"
#include "hnav/nbv/texel_grid.hpp"
#include "hnav/scene/camera.hpp"
#include "hnav/scene/pose.hpp"

namespace hnav::nbv::detail {

/// Per triangle of `geometry`: whether it belongs to a camera surface (Scene::semantic.camera_surfaces), the
/// reachable camera poses, which are no obstacle to the robot's view.
std::vector<std::uint8_t> cameraSurfaceTriangles(const scene::Scene& scene, const scene::PosedGeometry& geometry);

/// `geometry` with only the triangles where keep[t] == wanted (all vertices kept); `source` gets the original
/// triangle index of every kept triangle.
scene::PosedGeometry selectTriangles(const scene::PosedGeometry& geometry, const std::vector<std::uint8_t>& keep,
                                     std::uint8_t wanted, std::vector<std::uint32_t>* source);

/// Camera ← world followed by the GL projection of `camera` (scene::projectionMatrix), column-major for GL.
Eigen::Matrix4f viewProjection(const scene::CameraModel& camera);

/// One vertex of a region-of-interest triangle for the GL kernels: world position, texel coordinates and the
/// region's layer in the observed-texel array and its grid side.
struct RoiVertex {
  float position[3];
  float uv[2];
  std::int32_t layer;
  std::int32_t size;
};

/// Three unshared vertices per region-of-interest triangle.
std::vector<RoiVertex> roiVertices(const scene::PosedGeometry& geometry, const RoiTexels& roi);

/// Layer of RoiVertex for camera-surface vertices (regions have layers ≥ 0, other surfaces −1).
constexpr std::int32_t kSurfaceLayer = -2;

/// Three unshared vertices per triangle with keep[t] == wanted: regions carry their layer and texel coordinates,
/// other triangles layer −1, or kSurfaceLayer for all when `surfaces`; raised by `lift` metres.
std::vector<RoiVertex> labelledVertices(const scene::PosedGeometry& geometry, const RoiTexels& roi,
                                        const std::vector<std::uint8_t>& keep, std::uint8_t wanted, bool surfaces,
                                        float lift);

/// Positions (xyz floats) of the triangles with keep[t] == wanted, three per triangle, raised by `lift` metres.
std::vector<float> trianglePositions(const scene::PosedGeometry& geometry, const std::vector<std::uint8_t>& keep,
                                     std::uint8_t wanted, float lift = 0.0f);

/// Uploads interleaved RoiVertex data into `vao`/`buffer`: location 0 position, 1 uv, 2 ivec2 (layer, size).
void uploadRoiVertices(const gl::VertexArray& vao, gl::Buffer& buffer, const std::vector<RoiVertex>& vertices);
/// Uploads xyz positions into `vao`/`buffer` at location 0.
void uploadPositions(const gl::VertexArray& vao, gl::Buffer& buffer, const std::vector<float>& positions);

/// Per triangle of `geometry`: 1 for the region-of-interest triangles of `roi`.
std::vector<std::uint8_t> roiTriangles(const RoiTexels& roi);

/// Whether the triangle faces a ray with direction `d` (counter-clockwise front faces, like GL's default).
bool frontFacing(const scene::PosedGeometry& geometry, std::uint32_t triangle, const Eigen::Vector3d& d);

/// Texel coordinates of a ray hit on a region-of-interest triangle.
Eigen::Vector2f hitUv(const RoiTexels& roi, std::uint32_t triangle, float b1, float b2);

/// View-projection of cube face `face` (0..5: +X, −X, +Y, −Y, +Z, −Z) at `centre`, so that window column and row
/// are the face's s and t texels (a mirrored frame: cube faces are seen from inside).
Eigen::Matrix4f cubeFaceViewProjection(int face, const Eigen::Vector3d& centre, const PanoramaOptions& options);

}  // namespace hnav::nbv::detail
