#pragma once
/// @file
/// Information gain of a viewpoint (thesis Algorithm 6.4, eq. 6.2's IG(v)): the number of region-of-interest
/// texels visible from a camera pose that have not been observed before. The GL kernel renders every surface to
/// depth, then the front faces of the regions with early depth tests, and each surviving fragment marks its texel
/// in an "observed" texel image with imageAtomicMax and counts it with an atomic counter when it was new; the
/// CPU reference casts one Embree ray per pixel centre and maps the hit (triangle, barycentrics) to its texel.
/// Camera surfaces (the reachable camera poses) are no obstacles in either.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hnav/gl/context.hpp"
#include "hnav/gl/objects.hpp"
#include "hnav/nbv/texel_grid.hpp"
#include "hnav/scene/camera.hpp"
#include "hnav/scene/pose.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv {

/// Algorithm 6.4 on the CPU: the exact reference of GlInformationGain.
class CpuInformationGain {
 public:
  /// `roi` must be built from the same `geometry`.
  CpuInformationGain(const scene::Scene& scene, const scene::PosedGeometry& geometry, const RoiTexels& roi);
  ~CpuInformationGain();
  CpuInformationGain(const CpuInformationGain&) = delete;
  CpuInformationGain& operator=(const CpuInformationGain&) = delete;

  /// Per region, size² flags of the texels of the region that front-facing pixel-centre rays hit first.
  std::vector<std::vector<std::uint8_t>> seenTexels(const scene::CameraModel& camera) const;
  /// IG(v): seen texels not observed yet; with `commit` they are marked observed in `observations`.
  std::size_t gain(const scene::CameraModel& camera, TexelObservations& observations, bool commit) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Algorithm 6.4 with OpenGL ES 3.2 (imageAtomicMax on an R32UI texel array, early fragment tests, an atomic
/// counter). The observed-texel array has one layer per region: 0xFFFFFFFF for observed texels and texels outside
/// the region, 0 for unobserved ones; an uncommitted evaluation leaves a stamp below 0xFFFFFFFF that the next
/// evaluation (a larger stamp) counts again, so evaluating candidates needs no clearing pass.
class GlInformationGain {
 public:
  /// Whether a context with `features` can run it (GLES 3.2 image atomics, image units and atomic counters in
  /// fragment shaders); otherwise false with the reason in *why, for a caller to fall back to CpuInformationGain.
  static bool supported(const gl::Features& features, std::string* why);
  /// Needs `context` current while it lives. Throws GlError when the driver lacks image atomics.
  GlInformationGain(gl::Context& context, const scene::Scene& scene, const scene::PosedGeometry& geometry,
                    const RoiTexels& roi);
  ~GlInformationGain();
  GlInformationGain(const GlInformationGain&) = delete;
  GlInformationGain& operator=(const GlInformationGain&) = delete;

  /// Replaces the geometry (another articulation state); `roi` must have the same grids as before.
  void setGeometry(const scene::Scene& scene, const scene::PosedGeometry& geometry, const RoiTexels& roi);
  /// Uploads observation flags (replaces the GPU state).
  void setObservations(const TexelObservations& observations);
  /// Reads the committed observations back.
  TexelObservations observations() const;
  /// IG(v) of `camera` against the committed observations; with `commit` the seen texels become observed.
  std::size_t gain(const scene::CameraModel& camera, bool commit);
  /// IG(v) of each camera, every one against the committed observations alone (e.g. the orientations sampled at
  /// the best utility-map cell, ch. 6.4.6), drawn back to back with one read-back at the end; with `commit` the
  /// views are committed in order, so each counts only what the earlier ones did not see.
  std::vector<std::size_t> gains(const std::vector<scene::CameraModel>& cameras, bool commit = false);

  /// The R32UI 2D-array texture of observed texels (layer = region), for the panorama (Alg. 6.5).
  const gl::Texture& observedTexture() const;
  /// Side of the array's layers (the largest grid); region r uses its own grid size inside it.
  int arraySize() const;

 private:
  void drawView(const scene::CameraModel& camera, std::uint32_t stamp, std::size_t slot);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hnav::nbv
