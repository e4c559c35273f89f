#pragma once
/// @file
/// Whole-body configurations for a camera pose (ch. 5.6.2): the IRM's entries for the pose's bin, cheapest first,
/// each placed on the floor under the camera and checked in ascending cost — (1) the stance is reachable from the
/// start (region growing on the 2D floor map, obstacles grown by the robot's radius), (2) the feet rectangles (with
/// a margin) lie on free floor, (3) no link's collision shape touches an occupied voxel above the floor layer
/// (FCL against an OctoMap of the scene). The first entry that passes all three is the cheapest valid one.

#include "hnav/core/grid.hpp"
#include "hnav/coverage/irm.hpp"
#include "hnav/coverage/posture.hpp"
#include "hnav/coverage/robot_model.hpp"
#include "hnav/coverage/scene_map.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace hnav::coverage {

/// Knobs of the whole-body checks.
struct BodyCheckOptions {
  double robot_radius = 0.1;  ///< m: obstacles are grown by this for the reachability region (walking)
  double foot_margin = 0.01;  ///< m: the sole rectangles are grown by this (stepping safety margin)
  int max_entries = 64;       ///< IRM entries of a bin tried at most, cheapest first
  HumanoidSpec spec;          ///< soles and their separation
  bool isValid(std::string* why = nullptr) const;
};

/// A valid whole-body pose for a camera pose.
struct BodyPose {
  const IrmEntry* entry = nullptr;                         ///< the IRM entry used (joints, cost)
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< world pose of the feet's base frame (flat on the floor)
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity(); ///< where the camera really is with this entry
};

/// How many entries each check turned away (for the summary).
struct BodyCheckStats {
  std::size_t queries = 0, no_entries = 0, unreachable = 0, feet = 0, body = 0, valid = 0;
};

/// The three checks on one scene; the 2D reachability region and the FCL scene are built once.
class WholeBodyChecker {
 public:
  /// Throws InputError when the options are invalid or the camera link is missing from the robot.
  WholeBodyChecker(const SceneMap& map, const RobotModel& model, const InverseReachabilityMap& irm,
                   const BodyCheckOptions& options);
  ~WholeBodyChecker();
  WholeBodyChecker(const WholeBodyChecker&) = delete;
  WholeBodyChecker& operator=(const WholeBodyChecker&) = delete;

  /// The cheapest entry of the bin of `camera` (world pose of the optical frame) that passes the checks.
  std::optional<BodyPose> check(const Eigen::Isometry3d& camera, BodyCheckStats* stats = nullptr) const;
  /// Same, for an explicit bin (the candidate's).
  std::optional<BodyPose> check(const Eigen::Isometry3d& camera, const InverseReachabilityMap::Bin& bin,
                                BodyCheckStats* stats) const;

  /// 1 where the robot's centre can walk from the start (region growing on the inflated floor map).
  const GridMask& reachable() const { return reachable_; }
  /// 1 where the robot's centre may stand (free floor farther than robot_radius from obstacles and unknown).
  const GridMask& configurationSpace() const { return cspace_; }
  /// World poses of every link for an entry placed at `base`.
  std::vector<Eigen::Isometry3d> linkPoses(const IrmEntry& entry, const Eigen::Isometry3d& base) const;
  /// Check 2 alone: both sole rectangles (grown by the margin) on free floor cells.
  bool feetOnFreeFloor(const Eigen::Isometry3d& base) const;
  /// Check 3 alone: true when a link's shape intersects an occupied voxel above the floor layer.
  bool bodyCollides(const std::vector<Eigen::Isometry3d>& link_poses) const;

 private:
  const SceneMap& map_;
  const RobotModel& model_;
  const InverseReachabilityMap& irm_;
  BodyCheckOptions options_;
  int camera_link_ = -1;
  GridMask cspace_, reachable_;
  struct Collision;
  std::unique_ptr<Collision> collision_;
};

/// The base frame flattened onto the floor: position (x, y, floor z), yaw of the frame's x axis.
Eigen::Isometry3d flattenOnFloor(const Eigen::Isometry3d& base, double floor_z);

}  // namespace hnav::coverage
