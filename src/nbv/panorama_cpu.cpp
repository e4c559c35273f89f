// Algorithm 6.5 pieces shared by GL and CPU (options, directions, cube-map texels) and the Embree reference.

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/nbv/panorama.hpp"
#include "hnav/scene/render.hpp"
#include "view_geometry.hpp"

namespace hnav::nbv {

bool PanoramaOptions::isValid(std::string* why) const {
  if (!checkRange(face_size, 1, 4096, "face_size", why)) return false;
  if (!checkRange(width, 2, 8192, "width", why)) return false;
  if (width % 2 != 0) {
    if (why != nullptr) *why = "width must be even (the height is width / 2)";
    return false;
  }
  if (!checkRange(camera_height, -100.0, 100.0, "camera_height", why)) return false;
  if (!checkRange(near, 0.0, 1e3, "near", why, true)) return false;
  if (!checkRange(far, near, 1e6, "far (> near)", why, true)) return false;
  return true;
}

Eigen::Vector3f panoramaDirection(int x, int y, int width, int height) {
  const float pi = 3.14159265358979f;
  const float azimuth = -pi + 2.0f * pi * (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
  const float elevation = 0.5f * pi - pi * (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

namespace {

// Face f's major axis and the axes along which its column s and row t grow (GLES 3.2 table 8.19).
struct FaceAxes {
  Eigen::Vector3d major;
  Eigen::Vector3d s;
  Eigen::Vector3d t;
};

FaceAxes faceAxes(int face) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  switch (face) {
    case 0: return {x, -z, -y};
    case 1: return {-x, z, -y};
    case 2: return {y, x, z};
    case 3: return {-y, x, -z};
    case 4: return {z, x, -y};
    default: return {-z, -x, -y};
  }
}

int nearestTexel(float coordinate, int size) {
  const float f = std::floor(0.5f * (coordinate + 1.0f) * static_cast<float>(size));
  return std::clamp(static_cast<int>(f), 0, size - 1);
}

}  // namespace

CubeTexel cubeTexel(const Eigen::Vector3f& d, int size) {
  const Eigen::Vector3f a = d.cwiseAbs();
  CubeTexel out;
  if (a.x() >= a.y() && a.x() >= a.z()) {
    out.face = d.x() > 0.0f ? 0 : 1;
  } else if (a.y() >= a.z()) {
    out.face = d.y() > 0.0f ? 2 : 3;
  } else {
    out.face = d.z() > 0.0f ? 4 : 5;
  }
  const FaceAxes axes = faceAxes(out.face);
  const float major = static_cast<float>(axes.major.cast<float>().dot(d));
  out.s = nearestTexel(axes.s.cast<float>().dot(d) / major, size);
  out.t = nearestTexel(axes.t.cast<float>().dot(d) / major, size);
  return out;
}

Eigen::Vector3d cubeTexelDirection(const CubeTexel& texel, int size) {
  const FaceAxes axes = faceAxes(texel.face);
  const double n = size;
  return axes.major + (2.0 * (texel.s + 0.5) / n - 1.0) * axes.s + (2.0 * (texel.t + 0.5) / n - 1.0) * axes.t;
}

namespace detail {

Eigen::Matrix4f cubeFaceViewProjection(int face, const Eigen::Vector3d& centre, const PanoramaOptions& options) {
  const FaceAxes axes = faceAxes(face);
  // A mirrored "camera" (rows s, t, major): cube faces are seen from inside, so their frames are left-handed.
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = axes.s.transpose();
  view.block<1, 3>(1, 0) = axes.t.transpose();
  view.block<1, 3>(2, 0) = axes.major.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * centre;
  scene::CameraModel camera;
  camera.width = camera.height = options.face_size;
  camera.fx = camera.fy = 0.5 * options.face_size;
  camera.cx = camera.cy = 0.5 * options.face_size - 0.5;
  camera.near = options.near;
  camera.far = options.far;
  return scene::projectionMatrix(camera) * view.cast<float>();
}

}  // namespace detail

struct CpuPanorama::Impl {
  const RoiTexels* roi;
  PanoramaOptions options;
  scene::PosedGeometry obstacles;
  std::vector<std::uint32_t> source;
  std::unique_ptr<scene::RayCaster> obstacle_caster;
  scene::PosedGeometry surfaces;
  std::unique_ptr<scene::RayCaster> surface_caster;
};

CpuPanorama::CpuPanorama(const scene::Scene& scene, const scene::PosedGeometry& geometry, const RoiTexels& roi,
                         const PanoramaOptions& options)
    : impl_(std::make_unique<Impl>()) {
  requireValid(options, "panorama options");
  if (roi.triangle_roi.size() != geometry.triangles.size()) {
    throw std::invalid_argument("CpuPanorama: the texel grids belong to other geometry");
  }
  impl_->roi = &roi;
  impl_->options = options;
  const auto surface = detail::cameraSurfaceTriangles(scene, geometry);
  impl_->obstacles = detail::selectTriangles(geometry, surface, 0, &impl_->source);
  impl_->obstacle_caster = std::make_unique<scene::RayCaster>(impl_->obstacles);
  impl_->surfaces = detail::selectTriangles(geometry, surface, 1, nullptr);
  for (auto& p : impl_->surfaces.positions) p.z() += static_cast<float>(options.camera_height);
  impl_->surface_caster = std::make_unique<scene::RayCaster>(impl_->surfaces);
}

CpuPanorama::~CpuPanorama() = default;

Panorama CpuPanorama::render(const Eigen::Vector3d& centre, const TexelObservations& observations) const {
  const PanoramaOptions& o = impl_->options;
  const RoiTexels& roi = *impl_->roi;
  if (observations.observed.size() != roi.grids.size()) throw std::invalid_argument("CpuPanorama: observations of other grids");
  Panorama out;
  out.width = o.width;
  out.height = o.width / 2;
  out.centre = centre;
  const std::size_t pixels = static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height);
  out.label.assign(pixels, 0);
  out.reachable.assign(pixels, 0);
  out.surface_xy.assign(pixels, Eigen::Vector2f::Zero());
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const Eigen::Vector3d d = cubeTexelDirection(cubeTexel(panoramaDirection(x, y, out.width, out.height), o.face_size), o.face_size);
      const std::size_t i = out.index(x, y);
      const scene::RayHit hit = impl_->obstacle_caster->cast(centre, d, o.near, o.far);
      if (hit.hit()) {
        const std::uint32_t t = impl_->source[hit.primitive];
        const std::int32_t r = roi.triangle_roi[t];
        if (r >= 0 && detail::frontFacing(impl_->obstacles, hit.primitive, d)) {
          const TexelGrid& grid = roi.grids[static_cast<std::size_t>(r)];
          const auto texel = texelOf(detail::hitUv(roi, t, hit.b1, hit.b2), grid.size);
          const std::size_t k = grid.index(texel[0], texel[1]);
          const bool observed = !grid.inside[k] || observations.observed[static_cast<std::size_t>(r)][k];
          out.label[i] = static_cast<std::uint8_t>(observed ? PanoramaLabel::kObserved : PanoramaLabel::kUnobserved);
        }
      }
      const scene::RayHit surface = impl_->surface_caster->cast(centre, d, o.near, o.far);
      if (surface.hit() && (!hit.hit() || surface.distance < hit.distance)) {
        out.reachable[i] = 1;
        out.surface_xy[i] = (centre + d * static_cast<double>(surface.distance)).head<2>().cast<float>();
      }
    }
  }
  return out;
}

}  // namespace hnav::nbv
