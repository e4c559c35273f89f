#pragma once
/// @file
/// The inverse reachability map (ch. 5.4–5.5, Fig. 5.4): sampled, statically stable, collision-free double-support
/// postures indexed by bins of the camera's roll, pitch and height above the floor. With the feet flat on the
/// floor these three numbers follow from a desired camera pose alone, so a query is a lookup; each entry holds the
/// feet's base frame relative to the camera, the whole-body joint values and the cost (eq. 5.4). Stored in SQLite.

#include "hnav/coverage/posture.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hnav::coverage {

/// How the map is sampled and binned. Ranges follow ch. 5.7.1 (torso heights 24–32 cm); angles in radians.
struct IrmOptions {
  std::size_t samples = 1000;  ///< postures drawn
  std::uint64_t seed = 1;      ///< seed of every random draw
  double roll_bin = 0.05, pitch_bin = 0.05;  ///< bin widths of the camera's roll and pitch (rad)
  double z_bin = 0.01;                       ///< bin width of the camera's height (m)
  double min_torso_height = 0.24, max_torso_height = 0.32;  ///< m
  double min_lean = -0.2, max_lean = 0.6;   ///< torso pitch range (rad; negative arches back)
  double max_torso_shift = 0.04;            ///< torso drawn within ±this (m) ahead/behind the feet's midpoint
  HumanoidSpec spec;
  PostureOptions posture;
  bool isValid(std::string* why = nullptr) const;
};

/// One stored configuration: where the feet's base frame is seen from the camera, the joints and the cost.
struct IrmEntry {
  Eigen::Isometry3d base_in_camera = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;  ///< one value per RobotModel::joints()
  PostureCost cost;
};

/// What a build did: draws, accepted postures, and the reasons draws were rejected.
struct IrmBuildSummary {
  std::size_t samples = 0, accepted = 0;
  std::map<std::string, std::size_t> rejected;  ///< reason → count
  double seconds = 0;
  nlohmann::json toJson() const;
};

/// Roll, pitch (ZYX Euler angles, rad) and height (m) of a camera pose given in a z-up frame on the floor.
std::array<double, 3> cameraRollPitchZ(const Eigen::Isometry3d& camera);

/// The map itself: bins → entries sorted by ascending cost.
class InverseReachabilityMap {
 public:
  using Bin = std::array<int, 3>;  ///< (roll, pitch, z) bin indices

  /// Samples postures of `model` (seeded, deterministic) and keeps the valid ones.
  static InverseReachabilityMap build(const RobotModel& model, const IrmOptions& options,
                                      IrmBuildSummary* summary = nullptr);
  /// Reads a map written by save(); throws InputError(path, …) when it is not one or is inconsistent.
  static InverseReachabilityMap load(const std::string& path);
  /// Writes the map as SQLite (tables meta and entries, indexed by bin), atomically.
  void save(const std::string& path) const;

  /// The bin of a camera pose in a z-up frame on the floor.
  Bin binOf(const Eigen::Isometry3d& camera) const;
  /// Entries of a bin (cheapest first); empty when the bin holds none.
  const std::vector<IrmEntry>& query(const Bin& bin) const;
  const std::map<Bin, std::vector<IrmEntry>>& bins() const { return bins_; }
  std::size_t entryCount() const;
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  /// Bin widths: roll and pitch (rad), height (m).
  std::array<double, 3> binWidths() const { return {roll_bin_, pitch_bin_, z_bin_}; }
  /// Centre of a bin: roll, pitch (rad) and camera height above the floor (m).
  std::array<double, 3> binCentre(const Bin& bin) const {
    return {(bin[0] + 0.5) * roll_bin_, (bin[1] + 0.5) * pitch_bin_, (bin[2] + 0.5) * z_bin_};
  }
  const std::string& cameraLink() const { return camera_link_; }
  /// Robot, camera link, bin widths, counts and the ranges of height and cost, for `irm info`.
  nlohmann::json info() const;

 private:
  std::string robot_, camera_link_;
  std::vector<std::string> joint_names_;
  double roll_bin_ = 0.05, pitch_bin_ = 0.05, z_bin_ = 0.01;
  std::map<Bin, std::vector<IrmEntry>> bins_;
};

}  // namespace hnav::coverage
