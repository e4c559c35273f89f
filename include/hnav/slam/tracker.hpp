#pragma once
/// @file
/// Pose tracking of ch. 4.4.1: every frame's keypoints (ORB's extended FAST) are described (our RGB-D descriptor
/// or ORB) and matched to the previous good frame by brute force — mutual best match, then the ratio test of
/// eq. 4.5 — with no motion model; RANSAC on the back-projected 3D points rejects inconsistent pairs; the pose is
/// refined on the inliers by minimising their reprojection error with the reference frame's points fixed (Ceres,
/// Huber loss). When no transform is found, earlier good frames (up to 5) are tried, newest first; failing that
/// the frame is skipped with a reason. A constant-velocity model (ORB-SLAM's, predicting the pose and matching
/// in a window around each predicted keypoint) is available for comparison.

#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "hnav/features/descriptor.hpp"
#include "hnav/features/keypoints.hpp"
#include "hnav/features/matching.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "hnav/features/rigid_fit.hpp"

namespace hnav::slam {

/// How the tracker predicts the pose of a new frame.
enum class MotionModel {
  kNone,      ///< no prediction: brute-force matching to the previous good frame (the thesis's choice)
  kConstant,  ///< constant velocity: the last motion repeated, matching in a window around the prediction
};

/// "none" or "constant"; throws InputError naming `source` otherwise.
MotionModel parseMotionModel(std::string_view name, const std::string& source = "--motion-model");
/// The name parseMotionModel accepts.
std::string motionModelName(MotionModel model);

/// Settings of the tracker.
struct TrackerOptions {
  features::DetectorOptions detector{.features = 1000};  ///< keypoints per frame (OpenCV's ORB detector)
  features::MatchFilterOptions matching;     ///< mutual + ratio r = 0.8 (eq. 4.5)
  features::RansacOptions ransac;            ///< 3-point SVD hypotheses, inlier threshold 3 cm
  int min_inliers = 15;                      ///< fewer RANSAC inliers: no transform to that reference
  int history = 5;                           ///< good frames kept to fall back on
  MotionModel motion_model = MotionModel::kNone;
  double max_depth_m = 8.0;                  ///< depth readings beyond this are invalid, metres
  bool refine = true;                        ///< Ceres pose refinement on the inliers
  double huber_px = 2.0;                     ///< Huber loss scale of the reprojection error, pixels
  double baseline_m = 0.08;                  ///< virtual stereo baseline of the depth term (Kinect ≈ 8 cm), metres
  /// With refine: the pose is refined again on the matching points of this many kept frames (the local map,
  /// points fixed in world coordinates); 1 = the reference frame's inliers only.
  int local_map_frames = 1;
  /// > 0: each frame is first matched to the reference keyframe and keeps that transform when it has at least
  /// this many RANSAC inliers; otherwise it is tracked frame to frame as above and becomes the new reference
  /// keyframe (ORB-SLAM's reference keyframe; less drift while the camera stays near a place). 0: frame to frame
  /// only (the thesis's 4.4.1).
  int keyframe_min_inliers = 0;
  int refine_iterations = 20;                ///< Levenberg–Marquardt iterations at most
  double window_px = 24.0;                   ///< kConstant: search radius around a predicted keypoint, pixels
  /// kConstant's gate: the transform found in the prediction windows is kept only when the motion it gives
  /// differs from the last tracked motion (the prediction) by at most motion_gate_m and motion_gate_deg, and when
  /// its RANSAC inliers are at least motion_min_inlier_share of the last tracked frame's; otherwise the frame is
  /// matched by brute force as without a motion model. Repeated textures (floor tiles, wallpaper) can make the
  /// windows agree with a wrong step, which, taken as the next velocity, would carry every later frame along.
  double motion_gate_m = 0.05;               ///< metres
  double motion_gate_deg = 3.0;              ///< degrees
  double motion_min_inlier_share = 0.5;      ///< of the last tracked frame's inliers, 0…1 (0: no inlier check)
  bool isValid(std::string* why) const;
};

/// The reprojection-error refinement of a relative pose with the points fixed: T (current ← reference)
/// minimising Σ ρ(‖r_i‖²) over the reference points X_i (metres) and the current frame's observations
/// o_i = (u, v, depth) (ideal pixels, metres), r_i = (π(T·X_i) − (u, v), b·fx / (T·X_i).z − b·fx / depth) — the
/// pixel error and ORB-SLAM2's RGB-D virtual-stereo disparity error, both in pixels, with baseline b — and ρ the
/// Huber loss with scale huber_px. Returns `initial` when fewer than 3 points are given.
Eigen::Isometry3d refinePose(const std::vector<Eigen::Vector3d>& reference_points,
                             const std::vector<Eigen::Vector3d>& observations, const features::CameraIntrinsics& camera,
                             const Eigen::Isometry3d& initial, double huber_px, int iterations, double baseline_m = 0.08);

/// A frame as the tracker keeps it: keypoints, their descriptors, ideal (undistorted) pixels and 3D points.
struct FrameFeatures {
  double time = 0.0;                          ///< seconds
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;                        ///< one row per keypoint
  std::vector<Eigen::Vector2d> pixels;        ///< undistorted keypoint positions, pixels
  std::vector<Eigen::Vector3d> points;        ///< camera frame, metres (meaningful where has_depth)
  std::vector<char> has_depth;                ///< a depth reading in (0, max_depth] at the keypoint
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world ← camera (set once tracked)
};

/// Keypoints, descriptors and 3D points of a frame (depth beyond max_depth_m counts as no reading).
FrameFeatures extractFeatures(const features::RgbdFrame& frame, double time, const features::Descriptor& descriptor,
                              const TrackerOptions& options);

/// The matches of a query frame to a train frame whose keypoints have a depth reading in both: their 3D points
/// (camera frames, metres) and the query keypoint's observation (undistorted pixel x, y and depth).
struct MatchedPoints {
  std::vector<Eigen::Vector3d> query;
  std::vector<Eigen::Vector3d> train;
  std::vector<Eigen::Vector3d> query_observations;
};

/// The matched points of `matches` (queryIdx into `query`, trainIdx into `train`), in match order.
MatchedPoints matchedPoints(const FrameFeatures& query, const FrameFeatures& train,
                            const std::vector<cv::DMatch>& matches);

/// What happened to one frame.
struct TrackResult {
  bool tracked = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world ← camera when tracked
  int reference_age = -1;       ///< 0: matched to the previous good frame, k: to the k-th before it
  bool predicted = false;       ///< the constant-velocity window matching gave the transform
  /// kConstant, when the window matching found a transform: how far the motion it gives lies from the
  /// prediction (metres, degrees), and whether the gate turned it down for brute-force matching.
  double prediction_error_m = -1.0;
  double prediction_error_deg = -1.0;
  bool prediction_rejected = false;
  int keypoints = 0;            ///< described keypoints of the frame
  int matches = 0;              ///< pairs after the filters (with depth at both ends)
  int inliers = 0;              ///< RANSAC inliers
  double rms_m = 0.0;           ///< RANSAC inlier RMS, metres
  int local_map_points = 0;     ///< points of the local map the final refinement used (0: none)
  bool keyframe_reference = false;  ///< the transform is to the reference keyframe
  std::string reason;           ///< why the frame was skipped (empty when tracked)
  double reference_time = 0.0;  ///< time of the frame the transform is to (seconds; when tracked)
  /// The RANSAC inliers as (keypoint of this frame, keypoint of the reference frame) pairs — the data
  /// association local bundle adjustment builds its points from.
  std::vector<std::pair<int, int>> inlier_pairs;
  nlohmann::json toJson() const;
};

/// The tracker: feed frames in time order. The first frame with enough described keypoints defines the world
/// frame (its camera pose is the identity).
class RgbdTracker {
 public:
  /// Throws InputError for invalid options or a descriptor that is not binary (Hamming).
  RgbdTracker(std::shared_ptr<const features::Descriptor> descriptor, const TrackerOptions& options);
  /// Tracks one frame taken at `time` seconds.
  TrackResult track(const features::RgbdFrame& frame, double time);
  /// The pose (world ← camera) the first tracked frame gets instead of the identity — relocalisation in a loaded
  /// map sets it so that tracking continues in the map's frame. Throws std::logic_error once a frame is tracked.
  void setStartPose(const Eigen::Isometry3d& world_camera);
  /// Forgets every kept frame (after tracking was lost and the frame was relocalised elsewhere): the next frame
  /// starts tracking afresh at `world_camera`.
  void restart(const Eigen::Isometry3d& world_camera);
  /// Replaces the pose of every kept frame (and the reference keyframe) for which `corrected` returns one, by
  /// the frame's time — after local bundle adjustment moved them, tracking goes on from the adjusted poses.
  void correctPoses(const std::function<std::optional<Eigen::Isometry3d>(double time)>& corrected);
  /// The good frames kept to match against, newest first.
  const std::deque<FrameFeatures>& history() const { return history_; }

 private:
  TrackResult trackAgainst(const FrameFeatures& current, const FrameFeatures& reference,
                           const Eigen::Isometry3d* predicted_cur_ref) const;
  /// kConstant: the frame tracked in the windows around the constant-velocity prediction from the newest kept
  /// frame, with the gate applied (result.tracked false when turned down; `reasons` says why).
  TrackResult trackPredicted(const FrameFeatures& current, std::string& reasons) const;
  /// Refines result.pose on the kept frames' matching points; returns how many were used.
  int refineOnLocalMap(const FrameFeatures& current, TrackResult& result) const;
  std::shared_ptr<const features::Descriptor> descriptor_;
  TrackerOptions options_;
  std::deque<FrameFeatures> history_;
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  ///< previous ← current of the last two tracked
  bool has_velocity_ = false;
  int last_inliers_ = 0;                 ///< RANSAC inliers of the last tracked frame (0: the first frame)
  int skipped_ = 0;                      ///< frames skipped since the last tracked one
  std::optional<FrameFeatures> keyframe_;  ///< the reference keyframe (keyframe_min_inliers > 0)
  features::CameraIntrinsics camera_;    ///< of the frame being tracked
  Eigen::Isometry3d start_pose_ = Eigen::Isometry3d::Identity();  ///< the first tracked frame's pose
};

}  // namespace hnav::slam
