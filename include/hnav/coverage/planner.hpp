#pragma once
/// @file
/// The coverage planner of ch. 5.6: utility map → candidate camera poses (IRM roll/pitch, uniform yaw) → the
/// cheapest valid whole-body configuration of each (repeated for the ROI voxels still unseen) → a set cover of the ROI voxels they see → an open TSP tour
/// from the start over A* distances on the 2D floor map. Also the coverage curve (covered voxels after the k best
/// poses, the Fig. 5.7 trade-off), the exhaustive "observable" check the targets are measured against, and the
/// plan's JSON and PLY outputs.

#include "hnav/core/progress.hpp"
#include "hnav/coverage/set_cover.hpp"
#include "hnav/coverage/viewpoints.hpp"
#include "hnav/coverage/whole_body.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace hnav::coverage {

/// Every knob of the planner.
struct CoveragePlannerOptions {
  CameraModel camera;
  ViewpointOptions viewpoints;
  BodyCheckOptions body;
  CoverOptions cover;
  std::size_t min_utility = 1;   ///< candidate poses seeing fewer ROI voxels are not checked further
  /// Rounds of candidates: after the first, rays leave only the ROI voxels no valid candidate sees yet, so the
  /// next candidates look where the earlier ones could not (stops early when a round adds nothing).
  int rounds = 3;
  AimOptions aim;  ///< after the rounds: candidates aimed at each ROI voxel still unseen
  double tour_time_limit_s = 2;  ///< the TSP solver's limit (s)
  std::uint64_t seed = 1;        ///< seeds the candidate draws and the tour
  bool isValid(std::string* why = nullptr) const;
};

/// One viewing pose of the plan.
struct PlannedPose {
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();  ///< optical frame, world
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();    ///< feet's base frame on the floor, world
  Eigen::VectorXd q;                                         ///< joints (RobotModel::joints() order)
  PostureCost cost;
  std::vector<std::uint32_t> visible;  ///< ROI voxels seen (voxel indices)
  std::size_t newly_covered = 0;       ///< voxels it adds in the greedy order
  int rank = 0;                        ///< position in the greedy (utility) order, 0 = best
  std::uint32_t ray_count = 0;         ///< utility-map count of its voxel
};

/// What the planner did and found.
struct CoveragePlan {
  std::vector<PlannedPose> poses;    ///< in tour order
  std::vector<double> legs_m;        ///< A* length of each leg: start → poses[0], poses[0] → poses[1], …
  double tour_length_m = 0;
  std::vector<std::size_t> coverage_curve;  ///< covered ROI voxels after the k best poses, k = 1 … poses
  std::size_t roi_voxels = 0, covered = 0;
  std::vector<std::uint8_t> covered_flags;  ///< per voxel of the map: 1 when a chosen pose sees it
  std::size_t candidates = 0, valid_candidates = 0;
  std::size_t aimed_candidates = 0, aimed_valid = 0;  ///< of those: tried / valid aimed at unseen voxels
  BodyCheckStats body;
  std::string cover_method;
  bool cover_optimal = false;
  nlohmann::json seconds;  ///< wall seconds at the end of each stage, `total`, and `total_cpu` (process CPU)
  /// plan.json: poses (camera, base, joints by name, cost, visible, newly covered), tour, curve, counts, timings.
  nlohmann::json toJson(const RobotModel& model, const SceneMap& map) const;
};

/// Plans the coverage of `map`'s ROI with `model` standing on `map`'s floor.
CoveragePlan planCoverage(const SceneMap& map, const RobotModel& model, const InverseReachabilityMap& irm,
                          const CoveragePlannerOptions& options, Progress* progress = nullptr);

/// The observable ROI: voxels that some reachable, whole-body-valid pose sees, found exhaustively on a coarse
/// grid — camera positions every `stride` voxels in x and y at every voxel layer the IRM reaches, 16 yaws, and per
/// IRM pitch bin at that height its fullest bin. Per voxel of the map: 1 when observable.
std::vector<std::uint8_t> observableRoi(const SceneMap& map, const RobotModel& model,
                                        const InverseReachabilityMap& irm, const CoveragePlannerOptions& options,
                                        int stride = 2);

/// The ROI voxels as a coloured point cloud (green seen, red not) with the chosen camera positions (blue), ASCII
/// PLY, written atomically.
void writeCoveragePly(const SceneMap& map, const CoveragePlan& plan, const std::filesystem::path& path);

}  // namespace hnav::coverage
