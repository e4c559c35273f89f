#pragma once
/// @file
/// Local mapping of ch. 4.4.2: every tracked frame is a keyframe; every `every` keyframes the last `window` of
/// them are bundle-adjusted together. Map points are built from the tracker's RANSAC inlier pairs: observations
/// of the same scene point in different keyframes (a keypoint matched to the previous frame, which was matched to
/// the one before, …) are merged into one point (union–find over the pairs; a point seen twice in one keyframe is
/// dropped as ambiguous). Ceres then minimises the pixel and virtual-stereo disparity errors (as the tracker's
/// refinement, Huber loss) over the poses of the newest `every` keyframes and every point, the older keyframes of
/// the window held fixed so the map keeps its frame and its earlier adjustment.

#include <cstddef>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "hnav/features/rgbd_frame.hpp"
#include "hnav/slam/tracker.hpp"

namespace hnav::slam {

/// Settings of local bundle adjustment.
struct LocalMappingOptions {
  bool enabled = true;      ///< off: tracking alone (and loop closing)
  int every = 10;           ///< adjust after every N new keyframes
  int window = 20;          ///< keyframes in the adjustment (the newest `every` free, the rest fixed)
  int min_observations = 2; ///< a map point needs this many keyframes observing it
  double huber_px = 2.0;    ///< Huber loss scale, pixels
  /// Virtual stereo baseline of the depth term, metres. Larger than the tracker's 8 cm: with 8 cm a 1 cm depth
  /// error at 2 m costs 0.05 px, so over frames a few cm apart points slide along their rays and the window
  /// bends at almost no cost; 0.5 m makes the depth reading a constraint of about a pixel's weight.
  double baseline_m = 0.5;
  int iterations = 10;      ///< Levenberg–Marquardt iterations at most
  bool merge = true;        ///< merge duplicate points across non-consecutive keyframes
  double merge_radius_px = 3.0;  ///< a duplicate lies this close to the point's projection, pixels
  double merge_depth_m = 0.05;   ///< and its depth this close to the projected depth, metres
  int merge_max_bits = 50;       ///< and its descriptor at most this many bits from the point's
  bool cull = true;         ///< drop redundant keyframes
  double cull_fraction = 0.9;    ///< a keyframe is redundant when this share of its points …
  int cull_observers = 3;        ///< … is seen by at least this many other kept keyframes
  bool isValid(std::string* why) const;
};

/// What one adjustment did.
struct LocalAdjustment {
  int keyframes = 0;        ///< in the window
  int free_keyframes = 0;   ///< whose poses were optimised
  int points = 0;           ///< map points (merged observations)
  int observations = 0;     ///< residual blocks
  int merged = 0;           ///< joins of a point with a keypoint of a non-consecutive keyframe
  int culled = 0;           ///< keyframes dropped after this adjustment
  double initial_cost = 0.0, final_cost = 0.0;  ///< Ceres's cost, pixels²
  nlohmann::json toJson() const;
};

/// A keyframe of the window: the tracked frame, its tracker pairs, and whether culling dropped it.
struct WindowKeyframe {
  FrameFeatures frame;                     ///< frame.pose: world ← camera (adjusted)
  std::vector<std::pair<int, int>> pairs;  ///< RANSAC inlier pairs (this keypoint, reference keypoint)
  double reference_time = 0.0;             ///< the frame the pairs are to, seconds
  bool culled = false;                     ///< dropped as redundant
  Eigen::Isometry3d from_anchor = Eigen::Isometry3d::Identity();  ///< culled: anchor⁻¹ · pose
  double anchor_time = 0.0;                ///< culled: the kept keyframe its pose follows, seconds
};

/// A point of the last adjustment: its world position and the keypoints observing it.
struct LocalPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< world frame, metres (adjusted)
  std::vector<std::pair<double, int>> observations;            ///< (keyframe time, keypoint index)
};

/// Keeps the last keyframes with their inlier pairs and adjusts them.
class LocalMapper {
 public:
  /// Throws InputError for invalid options (window ≤ every or too small).
  explicit LocalMapper(const LocalMappingOptions& options);
  /// Adds a tracked keyframe (its pose set) and the tracker's result for it.
  void add(const FrameFeatures& keyframe, const TrackResult& result);
  /// An adjustment is due (every `every` keyframes since the last one).
  bool due() const { return since_ >= options_.every; }
  /// Bundle-adjusts the window and stores the new poses; returns what it did.
  LocalAdjustment adjust(const features::CameraIntrinsics& camera);
  /// The window, oldest first: the last tracked frames in order (kept and culled), with their (adjusted) poses.
  const std::deque<WindowKeyframe>& window() const { return frames_; }
  /// The map points of the last adjustment (those with ≥ min_observations kept keyframes).
  const std::vector<LocalPoint>& points() const { return points_; }
  /// Times of every keyframe culled so far (seconds), in culling order.
  const std::vector<double>& culledTimes() const { return culled_times_; }

 private:
  using Track = std::vector<std::pair<std::size_t, int>>;  ///< (window index, keypoint) observations of a point
  std::vector<Track> buildTracks() const;
  int mergeTracks(std::vector<Track>& tracks, const features::CameraIntrinsics& camera) const;
  int cullRedundant(std::vector<Track>& tracks, std::size_t free_from);
  LocalMappingOptions options_;
  std::deque<WindowKeyframe> frames_;
  std::vector<LocalPoint> points_;
  std::vector<double> culled_times_;
  int since_ = 0;
};

}  // namespace hnav::slam
