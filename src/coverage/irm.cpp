// Building the inverse reachability map: seeded posture draws, each kept under the bin of its camera pose.
#include "hnav/coverage/irm.hpp"

#include "hnav/core/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace hnav::coverage {

bool IrmOptions::isValid(std::string* why) const {
  if (samples < 1 || samples > 100'000'000) {
    if (why != nullptr) *why = "samples must be in [1, 100000000]";
    return false;
  }
  return checkRange(roll_bin, 0.0, M_PI, "roll_bin", why, true) &&
         checkRange(pitch_bin, 0.0, M_PI, "pitch_bin", why, true) && checkRange(z_bin, 0.0, 1.0, "z_bin", why, true) &&
         checkRange(min_torso_height, 0.0, 5.0, "min_torso_height", why, true) &&
         checkRange(max_torso_height, min_torso_height, 5.0, "max_torso_height", why) &&
         checkRange(min_lean, -M_PI / 2, M_PI / 2, "min_lean", why) &&
         checkRange(max_lean, min_lean, M_PI / 2, "max_lean", why) &&
         checkRange(max_torso_shift, 0.0, 1.0, "max_torso_shift", why) && spec.isValid(why) && posture.isValid(why);
}

nlohmann::json IrmBuildSummary::toJson() const {
  return {{"samples", samples}, {"accepted", accepted}, {"rejected", rejected}, {"seconds", seconds}};
}

std::array<double, 3> cameraRollPitchZ(const Eigen::Isometry3d& camera) {
  const Eigen::Matrix3d& r = camera.linear();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  return {roll, pitch, camera.translation().z()};
}

InverseReachabilityMap::Bin InverseReachabilityMap::binOf(const Eigen::Isometry3d& camera) const {
  const auto [roll, pitch, z] = cameraRollPitchZ(camera);
  return {static_cast<int>(std::floor(roll / roll_bin_)), static_cast<int>(std::floor(pitch / pitch_bin_)),
          static_cast<int>(std::floor(z / z_bin_))};
}

const std::vector<IrmEntry>& InverseReachabilityMap::query(const Bin& bin) const {
  static const std::vector<IrmEntry> kNone;
  const auto it = bins_.find(bin);
  return it == bins_.end() ? kNone : it->second;
}

std::size_t InverseReachabilityMap::entryCount() const {
  std::size_t count = 0;
  for (const auto& [bin, entries] : bins_) count += entries.size();
  return count;
}

InverseReachabilityMap InverseReachabilityMap::build(const RobotModel& model, const IrmOptions& options,
                                                     IrmBuildSummary* summary) {
  requireValid(options, "IRM options");
  const auto start = std::chrono::steady_clock::now();
  InverseReachabilityMap map;
  map.robot_ = model.name();
  map.camera_link_ = options.spec.camera_link;
  for (const JointInfo& joint : model.joints()) map.joint_names_.push_back(joint.name);
  map.roll_bin_ = options.roll_bin;
  map.pitch_bin_ = options.pitch_bin;
  map.z_bin_ = options.z_bin;
  std::string why;
  const std::optional<Posture> walking = walkingPosture(model, options.spec, options.posture, &why);
  if (!walking) throw InputError("IRM options", "the walking posture is not valid for this robot: " + why);
  const JointInfo& yaw = model.joints()[static_cast<std::size_t>(model.jointIndex(options.spec.head_yaw_joint))];
  const JointInfo& pitch = model.joints()[static_cast<std::size_t>(model.jointIndex(options.spec.head_pitch_joint))];
  auto bounded = [](double v, double fallback) { return std::isfinite(v) ? v : fallback; };
  std::mt19937_64 rng(options.seed);
  auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  IrmBuildSummary local;
  for (std::size_t i = 0; i < options.samples; ++i) {
    PostureParams params;
    params.head_yaw = uniform(bounded(yaw.lower, -M_PI), bounded(yaw.upper, M_PI));
    params.head_pitch = uniform(bounded(pitch.lower, -M_PI / 2), bounded(pitch.upper, M_PI / 2));
    params.torso_height = uniform(options.min_torso_height, options.max_torso_height);
    params.lean = uniform(options.min_lean, options.max_lean);
    params.torso_x = uniform(-options.max_torso_shift, options.max_torso_shift);
    ++local.samples;
    const std::optional<Posture> posture = makePosture(model, options.spec, params, walking->q, options.posture, &why);
    if (!posture) {
      ++local.rejected[why];
      continue;
    }
    ++local.accepted;
    IrmEntry entry;
    entry.base_in_camera = posture->camera.inverse();
    entry.q = posture->q;
    entry.cost = postureCost(model, options.spec, *posture, *walking, options.posture);
    map.bins_[map.binOf(posture->camera)].push_back(std::move(entry));
  }
  for (auto& [bin, entries] : map.bins_) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const IrmEntry& a, const IrmEntry& b) { return a.cost.total < b.cost.total; });
  }
  local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (summary != nullptr) *summary = local;
  return map;
}

nlohmann::json InverseReachabilityMap::info() const {
  nlohmann::json document = {{"robot", robot_},         {"camera_link", camera_link_},
                             {"joints", joint_names_.size()}, {"bins", bins_.size()},
                             {"entries", entryCount()}, {"roll_bin", roll_bin_},
                             {"pitch_bin", pitch_bin_}, {"z_bin", z_bin_}};
  if (bins_.empty()) return document;
  double z_lo = INFINITY, z_hi = -INFINITY, c_lo = INFINITY, c_hi = -INFINITY;
  std::map<int, std::size_t> per_z;  // entries per height bin: the map's vertical profile
  for (const auto& [bin, entries] : bins_) {
    for (const IrmEntry& entry : entries) {
      const double z = entry.base_in_camera.inverse().translation().z();  // camera above the floor
      z_lo = std::min(z_lo, z);
      z_hi = std::max(z_hi, z);
      c_lo = std::min(c_lo, entry.cost.total);
      c_hi = std::max(c_hi, entry.cost.total);
    }
    per_z[bin[2]] += entries.size();
  }
  nlohmann::json heights = nlohmann::json::array();
  for (const auto& [z, count] : per_z) heights.push_back({{"z_m", z * z_bin_}, {"entries", count}});
  document["camera_height_m"] = {z_lo, z_hi};
  document["cost"] = {c_lo, c_hi};
  document["entries_per_height"] = heights;
  return document;
}

}  // namespace hnav::coverage
