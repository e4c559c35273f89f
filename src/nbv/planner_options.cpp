// The next-best-view loop's options, its steps as JSON, and the view geometry it samples orientations with.

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/nbv/planner.hpp"

namespace hnav::nbv {

NbvOptions::NbvOptions() {
  candidates.positions = {0.0, 1.0};
  // Gains are texels × gain_factor (1 cm texels × 1e-4: 0.1–1 for a good view); opening a door must cost less
  // than what it uncovers, so c(p_prev, p) is 0.05 + 0.1 · |Δp| metres of path here.
  candidates.articulation.fixed = 0.05;
  candidates.articulation.per_unit = 0.1;
  candidates.obstacles.cells = 128;
  texels.texel_size = 0.01;
  panorama.face_size = 256;
  panorama.width = 512;
  panorama.camera_height = 0.55;
}

bool NbvOptions::isValid(std::string* why) const {
  if (!checkRange(camera_height_min, -100.0, 100.0, "camera_height_min", why)) return false;
  if (!checkRange(camera_height_max, camera_height_min, 100.0, "camera_height_max (≥ camera_height_min)", why)) {
    return false;
  }
  if (!checkRange(camera_heights, 1, 16, "camera_heights", why)) return false;
  if (!checkRange(camera_width, 8, 4096, "camera_width", why)) return false;
  if (!checkRange(camera_aspect, 0.1, 10.0, "camera_aspect", why)) return false;
  if (!checkRange(orientations, 0, 4096, "orientations", why)) return false;
  if (!checkRange(max_elevation, 0.0, 0.5 * M_PI, "max_elevation", why)) return false;
  if (!checkRange(checked_cells, 1, 1024, "checked_cells", why)) return false;
  if (!checkRange(static_cast<double>(min_gain), 1.0, 1e12, "min_gain", why)) return false;
  if (!checkRange(max_steps, 1, 100000, "max_steps", why)) return false;
  if (!checkRange(fallback_views, 1, 100000, "fallback_views", why)) return false;
  if (!checkRange(gain_floor, 0.0, 1.0, "gain_floor", why)) return false;
  if (!checkRange(state_margin, 0.0, 1e6, "state_margin", why)) return false;
  if (!checkRange(new_panoramas, 0, 1000000, "new_panoramas", why)) return false;
  if (start && (!checkRange(start->x(), -1e6, 1e6, "start x", why) || !checkRange(start->y(), -1e6, 1e6, "start y", why))) {
    return false;
  }
  return candidates.isValid(why) && texels.isValid(why) && panorama.isValid(why) && utility.isValid(why);
}

scene::CameraModel NbvOptions::camera(const Eigen::Isometry3d& pose) const {
  scene::CameraModel c;
  c.pose = pose;
  c.width = camera_width;
  c.height = std::max(1, static_cast<int>(std::lround(camera_width / camera_aspect)));
  c.fx = c.fy = 0.5 * camera_width / std::tan(0.5 * utility.horizontal_fov);
  c.cx = 0.5 * c.width - 0.5;
  c.cy = 0.5 * c.height - 0.5;
  c.near = 0.01;
  c.far = panorama.far;
  return c;
}

nlohmann::json NbvStepTimes::toJson() const {
  return {{"states_s", states},       {"paths_s", paths},     {"utility_s", utility}, {"checks_s", checks},
          {"candidates", candidates}, {"skipped", skipped},   {"views", views},
          {"culled", culled},         {"cells", cells},       {"fallback_views", fallback_views},
          {"panoramas", panoramas},   {"deferred", deferred}};
}

nlohmann::json NbvStep::toJson() const {
  const Eigen::Vector3d t = camera.pose.translation();
  const Eigen::Quaterniond q(camera.pose.linear());
  return {{"articulation", articulation},
          {"p", p},
          {"state", state.p},
          {"position_m", {t.x(), t.y(), t.z()}},
          {"orientation_xyzw", {q.x(), q.y(), q.z(), q.w()}},
          {"gain_texels", gain},
          {"estimated_gain_pixels", estimated_gain},
          {"path_cost_m", path_cost},
          {"articulation_cost", articulation_cost},
          {"utility", utility},
          {"observed_texels", observed},
          {"fallback", fallback},
          {"seconds", seconds},
          {"cpu_seconds", cpu_seconds},
          {"times", times.toJson()}};
}

std::vector<Eigen::Vector3d> sampleDirections(int count, double max_elevation) {
  std::vector<Eigen::Vector3d> out;
  const double band = std::sin(max_elevation);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = band * (1.0 - 2.0 * (i + 0.5) / count);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

Eigen::Isometry3d lookAlong(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d z = direction.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

}  // namespace hnav::nbv
