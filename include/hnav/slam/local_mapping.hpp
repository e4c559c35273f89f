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
  bool enabled = false;     ///< off: tracking alone
  int every = 10;           ///< adjust after every N new keyframes
  int window = 20;          ///< keyframes in the adjustment (the newest `every` free, the rest fixed)
  int min_observations = 2; ///< a map point needs this many keyframes observing it
  double huber_px = 2.0;    ///< Huber loss scale, pixels
  /// Virtual stereo baseline of the depth term, metres. Larger than the tracker's 8 cm: with 8 cm a 1 cm depth
  /// error at 2 m costs 0.05 px, so over frames a few cm apart points slide along their rays and the window
  /// bends at almost no cost; 0.5 m makes the depth reading a constraint of about a pixel's weight.
  double baseline_m = 0.5;
  int iterations = 10;      ///< Levenberg–Marquardt iterations at most
  bool isValid(std::string* why) const;
};

/// What one adjustment did.
struct LocalAdjustment {
  int keyframes = 0;        ///< in the window
  int free_keyframes = 0;   ///< whose poses were optimised
  int points = 0;           ///< map points (merged observations)
  int observations = 0;     ///< residual blocks
  double initial_cost = 0.0, final_cost = 0.0;  ///< Ceres's cost, pixels²
  nlohmann::json toJson() const;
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
  /// The keyframes of the window, oldest first, with their (adjusted) poses.
  const std::deque<FrameFeatures>& window() const { return frames_; }

 private:
  LocalMappingOptions options_;
  std::deque<FrameFeatures> frames_;
  std::deque<std::vector<std::pair<int, int>>> pairs_;  ///< inlier pairs of frames_[i] to reference_time_[i]
  std::deque<double> reference_time_;
  int since_ = 0;
};

}  // namespace hnav::slam
