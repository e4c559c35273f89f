#pragma once
/// @file
/// Renders of a posed scene: colour, metric depth, normals and object ids — from OpenGL ES 3.2 into framebuffer
/// objects (GlRenderer), and from an Embree ray caster (RayCaster), the independent reference every GL render is
/// tested against. Both sample each pixel at its centre.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/gl/context.hpp"
#include "hnav/scene/camera.hpp"
#include "hnav/scene/pose.hpp"

namespace hnav::scene {

/// Which images a render produces.
struct RenderSelection {
  bool colour = true;
  bool depth = true;
  bool normal = false;
  bool object_id = false;

  /// Parses "colour,depth,normal,id" (also "color"); throws InputError naming `source`.
  static RenderSelection parse(const std::string& list, const std::string& source = "--what");
};

/// The images of one render, row 0 at the top; empty vectors for images not selected.
struct RenderImages {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> colour;       ///< RGB, 8 bits: diffuse colour × head-light shading; background black
  std::vector<float> depth;               ///< metres along the optical axis (z in the camera frame); 0 = no surface
  std::vector<float> normal;              ///< world-frame unit normal (xyz per pixel); 0 = no surface
  std::vector<std::uint32_t> object_id;   ///< Node::object_id of the visible surface; 0 = background

  float depthAt(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
  std::uint32_t idAt(int u, int v) const { return object_id[static_cast<std::size_t>(v) * width + u]; }
};

/// The first triangle a ray meets: its index into PosedGeometry::triangles and barycentric coordinates, so a
/// caller can interpolate any vertex attribute (texture coordinates → texels, the CPU reference of ch. 6.4.4).
struct RayHit {
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;  ///< `primitive` of a ray that hits nothing
  std::uint32_t primitive = kNone;  ///< triangle index
  float b1 = 0.0f;                  ///< barycentric weight of the triangle's second vertex
  float b2 = 0.0f;                  ///< barycentric weight of the third (the first has 1 − b1 − b2)
  float distance = 0.0f;            ///< ray parameter of the hit: metres × |direction|

  bool hit() const { return primitive != kNone; }
};

/// A CPU ray caster (Embree 3) over the triangles of a posed scene.
class RayCaster {
 public:
  explicit RayCaster(const PosedGeometry& geometry);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Casts one ray per pixel centre.
  RenderImages render(const CameraModel& camera, const RenderSelection& what = {}) const;
  /// The hit of one pixel-centre ray per pixel (row-major, row 0 at the top); distance = depth along the axis.
  std::vector<RayHit> pixelHits(const CameraModel& camera) const;
  /// The hit of the ray origin + t · direction for t ∈ [near, far].
  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double near, double far) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Renders with OpenGL ES 3.2 into an FBO: colour RGBA8, linear metric depth written by the fragment shader to an
/// R32F attachment (so depth precision is float precision of camera-frame z, not the depth buffer's), normals
/// RGBA16F, object ids R32UI; a 32-bit float depth buffer only orders the fragments.
class GlRenderer {
 public:
  /// Needs `context` current while the renderer lives and renders.
  explicit GlRenderer(gl::Context& context);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  /// Uploads the triangles to draw (replaces the previous geometry).
  void setGeometry(const PosedGeometry& geometry);
  /// Draws and reads back the selected images.
  RenderImages render(const CameraModel& camera, const RenderSelection& what = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The OpenGL projection matrix for a pinhole camera whose NDC y points down the image (so GL row 0 is image
/// row 0) and whose pixel centres land on GL fragment centres.
Eigen::Matrix4f projectionMatrix(const CameraModel& camera);

/// Writes the selected images of a render into `dir`: colour.png, depth.png (16-bit, depth × depth_scale,
/// 0 = no surface; depth_scale 1000 = millimetres, TUM uses 5000) with depth.json {"depth_scale", "unit"}
/// beside it, normal.png ((n + 1) / 2 as RGB) and id.png (16-bit object ids). Returns the files written.
std::vector<std::filesystem::path> writeRenderImages(const RenderImages& images, const std::filesystem::path& dir,
                                                     double depth_scale = 1000.0);

/// Encodes a 16-bit greyscale PNG (row 0 at the top).
std::string encodePng16(int width, int height, const std::vector<std::uint16_t>& pixels);

/// Encodes the colour image as PNG.
std::string encodeColourPng(const RenderImages& images);

}  // namespace hnav::scene
