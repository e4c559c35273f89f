#pragma once
/// @file
/// Spherical panoramas with semantic information (thesis Algorithm 6.5): the scene rendered into the six faces
/// of a cube map from a virtual camera at the edge of an articulated object, then projected to equirectangular
/// coordinates. Each pixel says what the first surface in its direction is (an unobserved or observed texel of a
/// region of interest, or anything else) and, where a camera surface is visible, the world position of that
/// reachable camera pose (the thesis's index texture). Camera surfaces are lifted by the camera height (the
/// scenes mark the floor under the reachable poses) and hide nothing. The GL version renders all six faces in
/// one geometry-shader pass (gl_Layer) where the driver has geometry shaders, six passes otherwise; the CPU
/// reference casts one Embree ray through the centre of the cube-map texel GL samples.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hnav/gl/context.hpp"
#include "hnav/gl/objects.hpp"
#include "hnav/nbv/information_gain.hpp"
#include "hnav/nbv/texel_grid.hpp"
#include "hnav/scene/pose.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv {

/// Sizes and geometry of a panorama.
struct PanoramaOptions {
  int face_size = 1024;         ///< texels per side of each cube face (1..4096)
  int width = 1024;             ///< equirectangular width, pixels, even (2..8192; the height is width / 2)
  double camera_height = 0.55;  ///< metres the robot's camera is above a camera surface
  double near = 0.005;          ///< metres
  double far = 50.0;            ///< metres
  bool layered = true;          ///< GL: one geometry-shader pass for all faces where available (false: six passes)

  bool isValid(std::string* why) const;
};

/// What a panorama pixel sees first.
enum class PanoramaLabel : std::uint8_t {
  kNothing = 0,     ///< background, an obstacle, or the back of a region
  kUnobserved = 1,  ///< a texel of a region of interest not observed yet
  kObserved = 2,    ///< an observed texel (or a region's surface outside its texel grid)
};

/// An equirectangular panorama: pixel (x, y) looks at azimuth −π + 2π (x + ½) / width (from +x towards +y) and
/// elevation π/2 − π (y + ½) / height (row 0 at the zenith; world z up).
struct Panorama {
  int width = 0;
  int height = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< the virtual camera, world metres
  std::vector<std::uint8_t> label;                   ///< PanoramaLabel per pixel, row-major
  std::vector<std::uint8_t> reachable;               ///< 1 where a (lifted) camera surface is visible
  std::vector<Eigen::Vector2f> surface_xy;           ///< world x, y of that camera pose, metres (0 elsewhere)

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
};

/// The unit direction of panorama pixel (x, y), in float as the GL kernel computes it.
Eigen::Vector3f panoramaDirection(int x, int y, int width, int height);

/// The cube-map texel GL samples for direction `d` on faces of `size` texels (GLES 3.2 §8.13 face selection,
/// nearest texel): face 0..5 (+X, −X, +Y, −Y, +Z, −Z), column s and row t; and the direction through its centre.
struct CubeTexel {
  int face = 0;
  int s = 0;
  int t = 0;
};
CubeTexel cubeTexel(const Eigen::Vector3f& d, int size);
Eigen::Vector3d cubeTexelDirection(const CubeTexel& texel, int size);

/// Algorithm 6.5 on the CPU (Embree): the reference of GlPanorama.
class CpuPanorama {
 public:
  CpuPanorama(const scene::Scene& scene, const scene::PosedGeometry& geometry, const RoiTexels& roi,
              const PanoramaOptions& options = {});
  ~CpuPanorama();
  CpuPanorama(const CpuPanorama&) = delete;
  CpuPanorama& operator=(const CpuPanorama&) = delete;

  /// The panorama at `centre` with the regions' texels labelled by `observations`.
  Panorama render(const Eigen::Vector3d& centre, const TexelObservations& observations) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Algorithm 6.5 with OpenGL ES 3.2: cube map (RGBA32F + 32-bit float depth) → equirectangular RGBA32F texture
/// (r: label, g, b: surface x, y, a: 1 where reachable), kept on the GPU for the utility map (Alg. 6.6).
class GlPanorama {
 public:
  /// Whether a context with `features` can run it (GLES 3.2, 32-bit float colour attachments); otherwise false
  /// with the reason in *why, for a caller to fall back to CpuPanorama.
  static bool supported(const gl::Features& features, std::string* why);
  /// Needs `context` current while it lives; throws InputError("panorama options", …) on bad options.
  GlPanorama(gl::Context& context, const scene::Scene& scene, const scene::PosedGeometry& geometry,
             const RoiTexels& roi, const PanoramaOptions& options = {});
  ~GlPanorama();
  GlPanorama(const GlPanorama&) = delete;
  GlPanorama& operator=(const GlPanorama&) = delete;

  /// Replaces the geometry (another articulation state).
  void setGeometry(const scene::Scene& scene, const scene::PosedGeometry& geometry, const RoiTexels& roi);
  /// Renders the panorama at `centre` with the observed texels of `observed` (its texel array is sampled).
  void render(const Eigen::Vector3d& centre, const GlInformationGain& observed);
  /// Reads the last panorama back.
  Panorama read() const;
  /// The equirectangular RGBA32F texture of the last render.
  const gl::Texture& texture() const;
  /// Whether the cube faces are rendered in one geometry-shader pass.
  bool layered() const;
  /// "" or why six passes are used instead of one layered pass (e.g. the driver has no geometry shaders).
  const std::string& note() const;
  const PanoramaOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hnav::nbv
