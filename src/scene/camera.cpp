// Camera models from scene cameras or from a pose and intrinsics.

#include "hnav/scene/camera.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "hnav/core/error.hpp"

namespace hnav::scene {
namespace {

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& source) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    bool ok = false;
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      ok = used == item.size() && std::isfinite(values.back());
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok) throw InputError(source, "'" + item + "' is not a finite number");
  }
  if (values.size() != count) {
    throw InputError(source, "expected " + std::to_string(count) + " comma-separated numbers, got " +
                                 std::to_string(values.size()));
  }
  return values;
}

}  // namespace

bool CameraModel::isValid(std::string* why) const {
  std::string reason;
  if (width < 1 || height < 1 || width > 16384 || height > 16384) reason = "image size must be 1..16384 pixels";
  else if (!(fx > 0.0 && fy > 0.0 && std::isfinite(fx) && std::isfinite(fy))) reason = "focal lengths must be > 0";
  else if (!(std::isfinite(cx) && std::isfinite(cy))) reason = "principal point must be finite";
  else if (!(near > 0.0 && far > near && std::isfinite(far))) reason = "need 0 < near < far";
  else if (!pose.matrix().allFinite()) reason = "pose must be finite";
  if (why != nullptr) *why = reason;
  return reason.empty();
}

CameraModel sceneCamera(const Scene& scene, int index, const ArticulationState& state, int width) {
  if (index < 0 || index >= static_cast<int>(scene.cameras.size())) {
    throw InputError("--camera", "scene has no camera " + std::to_string(index));
  }
  if (width < 1) throw InputError("--width", "must be positive");
  const Camera& camera = scene.cameras[static_cast<std::size_t>(index)];
  const Eigen::Affine3d world = nodeWorldTransforms(scene, state)[static_cast<std::size_t>(camera.node)];
  const Eigen::Vector3d origin = world * camera.position;
  const Eigen::Vector3d forward = (world.linear() * camera.look_at).normalized();
  Eigen::Vector3d up = world.linear() * camera.up;
  up = (up - up.dot(forward) * forward).normalized();
  CameraModel model;
  Eigen::Matrix3d rotation;
  rotation.col(2) = forward;
  rotation.col(1) = -up;
  rotation.col(0) = rotation.col(1).cross(rotation.col(2));
  model.pose = Eigen::Isometry3d::Identity();
  model.pose.linear() = rotation;
  model.pose.translation() = origin;
  model.width = width;
  model.height = std::max(1, static_cast<int>(std::lround(width / camera.aspect)));
  model.fx = 0.5 * width / std::tan(0.5 * camera.horizontal_fov);
  model.fy = model.fx;
  model.cx = 0.5 * (width - 1);
  model.cy = 0.5 * (model.height - 1);
  model.near = camera.near;
  model.far = camera.far;
  return model;
}

CameraModel parseCamera(const std::string& pose, const std::string& intrinsics) {
  const auto p = parseNumbers(pose, 7, "--pose");
  const auto k = parseNumbers(intrinsics, 6, "--intrinsics");
  Eigen::Quaterniond q(p[6], p[3], p[4], p[5]);
  if (q.norm() < 1e-9) throw InputError("--pose", "quaternion must not be zero");
  CameraModel model;
  model.pose = Eigen::Isometry3d::Identity();
  model.pose.linear() = q.normalized().toRotationMatrix();
  model.pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  model.fx = k[0];
  model.fy = k[1];
  model.cx = k[2];
  model.cy = k[3];
  if (!(k[4] >= 1 && k[4] <= 16384 && k[5] >= 1 && k[5] <= 16384)) throw InputError("--intrinsics", "w and h must be 1..16384");
  if (k[4] != std::floor(k[4]) || k[5] != std::floor(k[5])) throw InputError("--intrinsics", "w and h must be integers");
  model.width = static_cast<int>(k[4]);
  model.height = static_cast<int>(k[5]);
  std::string why;
  if (!model.isValid(&why)) throw InputError("--intrinsics", why);
  return model;
}

}  // namespace hnav::scene
