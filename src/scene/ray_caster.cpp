// The Embree 3 ray caster: the CPU reference for every GL render.

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "hnav/core/error.hpp"
#include "hnav/scene/render.hpp"
#include "shading.hpp"

namespace hnav::scene {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  PosedGeometry geometry;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const PosedGeometry& geometry) : impl_(std::make_unique<Impl>()) {
  impl_->geometry = geometry;
  impl_->device = rtcNewDevice("threads=1");  // BVH builds are small; rays are spread over threads below
  if (impl_->device == nullptr) throw std::runtime_error("rtcNewDevice failed");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  if (!geometry.triangles.empty()) {
    RTCGeometry mesh = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), geometry.positions.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), geometry.triangles.size()));
    for (std::size_t i = 0; i < geometry.positions.size(); ++i) {
      for (int k = 0; k < 3; ++k) vertices[3 * i + static_cast<std::size_t>(k)] = geometry.positions[i][k];
    }
    for (std::size_t i = 0; i < geometry.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k) indices[3 * i + static_cast<std::size_t>(k)] = geometry.triangles[i][static_cast<std::size_t>(k)];
    }
    rtcCommitGeometry(mesh);
    rtcAttachGeometry(impl_->scene, mesh);
    rtcReleaseGeometry(mesh);
  }
  rtcCommitScene(impl_->scene);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) throw std::runtime_error("Embree scene build failed");
}

RayCaster::~RayCaster() = default;

namespace {

RayHit castOne(RTCScene scene, RTCIntersectContext& context, const Eigen::Vector3d& origin,
               const Eigen::Vector3d& direction, double near, double far) {
  RTCRayHit ray{};
  ray.ray.org_x = static_cast<float>(origin.x());
  ray.ray.org_y = static_cast<float>(origin.y());
  ray.ray.org_z = static_cast<float>(origin.z());
  ray.ray.dir_x = static_cast<float>(direction.x());
  ray.ray.dir_y = static_cast<float>(direction.y());
  ray.ray.dir_z = static_cast<float>(direction.z());
  ray.ray.tnear = static_cast<float>(near);
  ray.ray.tfar = static_cast<float>(far);
  ray.ray.mask = 0xFFFFFFFFu;
  ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &ray);
  RayHit out;
  if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.primitive = ray.hit.primID;
  out.b1 = ray.hit.u;
  out.b2 = ray.hit.v;
  out.distance = ray.ray.tfar;
  return out;
}

// Runs rows(first, step) on up to 8 threads, interleaving rows.
template <typename Rows>
void forRows(const Rows& rows) {
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
  std::vector<std::thread> workers;
  for (int i = 1; i < threads; ++i) workers.emplace_back(rows, i, threads);
  rows(0, threads);
  for (auto& worker : workers) worker.join();
}

}  // namespace

RayHit RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double near,
                       double far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  return castOne(impl_->scene, context, origin, direction, near, far);
}

std::vector<RayHit> RayCaster::pixelHits(const CameraModel& camera) const {
  std::string why;
  if (!camera.isValid(&why)) throw InputError("camera", why);
  std::vector<RayHit> out(static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height));
  const Eigen::Matrix3d rotation = camera.pose.linear();
  const Eigen::Vector3d origin = camera.pose.translation();
  forRows([&](int first, int step) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int v = first; v < camera.height; v += step) {
      for (int u = 0; u < camera.width; ++u) {
        out[static_cast<std::size_t>(v) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(u)] =
            castOne(impl_->scene, context, origin, rotation * camera.rayDirection(u, v), camera.near, camera.far);
      }
    }
  });
  return out;
}

RenderImages RayCaster::render(const CameraModel& camera, const RenderSelection& what) const {
  std::string why;
  if (!camera.isValid(&why)) throw InputError("camera", why);
  RenderImages out;
  out.width = camera.width;
  out.height = camera.height;
  const auto pixels = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  if (what.colour) out.colour.assign(3 * pixels, 0);
  if (what.depth) out.depth.assign(pixels, 0.0f);
  if (what.normal) out.normal.assign(3 * pixels, 0.0f);
  if (what.object_id) out.object_id.assign(pixels, 0);
  const PosedGeometry& g = impl_->geometry;
  const Eigen::Matrix3d rotation = camera.pose.linear();
  const Eigen::Vector3d origin = camera.pose.translation();

  auto rows = [&](int first, int step) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int v = first; v < camera.height; v += step) {
      for (int u = 0; u < camera.width; ++u) {
        const Eigen::Vector3d local = camera.rayDirection(u, v);
        const Eigen::Vector3d direction = rotation * local;  // z component along the axis is 1: t = depth
        const RayHit hit = castOne(impl_->scene, context, origin, direction, camera.near, camera.far);
        if (!hit.hit()) continue;
        const std::size_t pixel = static_cast<std::size_t>(v) * static_cast<std::size_t>(camera.width) +
                                  static_cast<std::size_t>(u);
        const auto& t = g.triangles[hit.primitive];
        const float b1 = hit.b1;
        const float b2 = hit.b2;
        const float b0 = 1.0f - b1 - b2;
        Eigen::Vector3f normal = b0 * g.normals[t[0]] + b1 * g.normals[t[1]] + b2 * g.normals[t[2]];
        if (normal.norm() > 0.0f) normal.normalize();
        if (what.depth) out.depth[pixel] = hit.distance;
        if (what.normal) {
          for (int k = 0; k < 3; ++k) out.normal[3 * pixel + static_cast<std::size_t>(k)] = normal[k];
        }
        if (what.object_id) out.object_id[pixel] = g.object_ids[t[0]];
        if (what.colour) {
          Eigen::Vector3f base = b0 * g.colours[t[0]] + b1 * g.colours[t[1]] + b2 * g.colours[t[2]];
          const std::int32_t texture = g.texture_ids[t[0]];
          if (texture >= 0) {
            const Eigen::Vector2f uv = b0 * g.uvs[t[0]] + b1 * g.uvs[t[1]] + b2 * g.uvs[t[2]];
            base = base.cwiseProduct(sampleTexture(g.textures[static_cast<std::size_t>(texture)], uv));
          }
          const Eigen::Vector3f c = detail::shade(base, normal, direction.normalized().cast<float>());
          for (int k = 0; k < 3; ++k) out.colour[3 * pixel + static_cast<std::size_t>(k)] = detail::toByte(c[k]);
        }
      }
    }
  };
  forRows(rows);
  return out;
}

}  // namespace hnav::scene
