// Tracking (4.4.1) on a synthetic textured room with known poses: frame-to-frame accuracy, the fallback to
// earlier frames, skipping, the constant-velocity model, and the Ceres refinement on its own.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/slam/tracker.hpp"
#include "synthetic_room.hpp"

namespace hnav::slam {
namespace {

using testing::renderRoom;
using testing::roomCamera;
using testing::roomPose;

double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd((a.linear().transpose() * b.linear()).eval()).angle() * 180.0 / M_PI;
}

std::shared_ptr<const features::Descriptor> descriptor(const char* name) {
  return std::shared_ptr<const features::Descriptor>(features::makeDescriptor(name));
}

TEST(Tracker, RefinePoseRecoversAPerturbedPose) {
  const auto camera = roomCamera();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> spread(-1.0, 1.0);
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.05, -0.02, 0.1);
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> observations;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d x(spread(random), 0.7 * spread(random), 2.5 + spread(random));
    const Eigen::Vector3d p = truth * x;
    points.push_back(x);
    observations.emplace_back(camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy, p.z());
  }
  observations[5] += Eigen::Vector3d(40, -30, 0.5);  // an outlier the Huber loss must tolerate
  Eigen::Isometry3d start = truth;
  start.translation() += Eigen::Vector3d(0.03, 0.02, -0.04);
  start.linear() = start.linear() * Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d refined = refinePose(points, observations, camera, start, 2.0, 50);
  EXPECT_LT((refined.translation() - truth.translation()).norm(), 3e-3);
  EXPECT_LT(rotationErrorDeg(refined, truth), 0.1);
  EXPECT_GT((start.translation() - truth.translation()).norm(), 0.05);
}

TEST(Tracker, FollowsASyntheticRoomWithOurDescriptor) {
  RgbdTracker tracker(descriptor("ours"), TrackerOptions{});
  for (int k = 0; k < 5; ++k) {
    const TrackResult r = tracker.track(renderRoom(roomPose(k)), k / 30.0);
    ASSERT_TRUE(r.tracked) << "frame " << k << ": " << r.reason;
    // World = first camera: compare with the true pose relative to frame 0.
    const Eigen::Isometry3d truth = roomPose(0).inverse() * roomPose(k);
    EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.01) << "frame " << k;
    EXPECT_LT(rotationErrorDeg(r.pose, truth), 0.5) << "frame " << k;
    if (k > 0) {
      EXPECT_EQ(r.reference_age, 0);
      EXPECT_GE(r.inliers, 15);
    }
  }
  EXPECT_EQ(tracker.history().size(), 5u);
}

TEST(Tracker, LocalMapRefinementUsesEveryKeptFrame) {
  TrackerOptions options;
  options.local_map_frames = 5;
  RgbdTracker tracker(descriptor("ours"), options);
  for (int k = 0; k < 4; ++k) {
    const TrackResult r = tracker.track(renderRoom(roomPose(k)), k / 30.0);
    ASSERT_TRUE(r.tracked) << r.reason;
    const Eigen::Isometry3d truth = roomPose(0).inverse() * roomPose(k);
    EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.01) << "frame " << k;
    // From the third frame on, points of more than one kept frame enter the refinement.
    if (k >= 2) {
      EXPECT_GT(r.local_map_points, r.inliers);
    }
  }
}

TEST(Tracker, ReferenceKeyframeIsKeptWhileItHasEnoughInliers) {
  TrackerOptions options;
  options.keyframe_min_inliers = 40;
  RgbdTracker tracker(descriptor("ours"), options);
  int from_keyframe = 0;
  for (int k = 0; k < 4; ++k) {
    const TrackResult r = tracker.track(renderRoom(roomPose(k)), k / 30.0);
    ASSERT_TRUE(r.tracked) << r.reason;
    from_keyframe += r.keyframe_reference ? 1 : 0;
    const Eigen::Isometry3d truth = roomPose(0).inverse() * roomPose(k);
    EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.01) << "frame " << k;
  }
  EXPECT_GE(from_keyframe, 2);  // the small motion keeps frame 0 (or 1) as the reference
}

TEST(Tracker, SkipsABlankFrameAndFallsBackToEarlierFrames) {
  TrackerOptions options;
  options.motion_model = MotionModel::kConstant;
  RgbdTracker tracker(descriptor("orb"), options);
  ASSERT_TRUE(tracker.track(renderRoom(roomPose(0)), 0.0).tracked);
  const TrackResult second = tracker.track(renderRoom(roomPose(1)), 1 / 30.0);
  ASSERT_TRUE(second.tracked) << second.reason;
  // A black frame (nothing to detect): skipped with a reason, nothing kept.
  features::RgbdFrame blank = renderRoom(roomPose(2));
  blank.bgr.setTo(cv::Scalar(0, 0, 0));
  const TrackResult skipped = tracker.track(blank, 2 / 30.0);
  EXPECT_FALSE(skipped.tracked);
  EXPECT_FALSE(skipped.reason.empty());
  EXPECT_EQ(tracker.history().size(), 2u);
  // The next frame matches the previous good frame again.
  const TrackResult after = tracker.track(renderRoom(roomPose(3)), 3 / 30.0);
  ASSERT_TRUE(after.tracked) << after.reason;
  const Eigen::Isometry3d truth = roomPose(0).inverse() * roomPose(3);
  EXPECT_LT((after.pose.translation() - truth.translation()).norm(), 0.01);
  EXPECT_FALSE(after.predicted);  // no velocity across a skipped frame
}

TEST(Tracker, ConstantVelocityModelPredictsTheWindow) {
  TrackerOptions options;
  options.motion_model = MotionModel::kConstant;
  RgbdTracker tracker(descriptor("ours"), options);
  int predicted = 0;
  for (int k = 0; k < 4; ++k) {
    const TrackResult r = tracker.track(renderRoom(roomPose(k)), k / 30.0);
    ASSERT_TRUE(r.tracked) << r.reason;
    predicted += r.predicted ? 1 : 0;
    const Eigen::Isometry3d truth = roomPose(0).inverse() * roomPose(k);
    EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.01) << "frame " << k;
  }
  EXPECT_EQ(predicted, 2);  // frames 2 and 3 have a velocity
}

// Frames 0–3 of the room walk, then a frame where the camera has stopped (frame 3 again): the prediction (one
// more step, ≈ 1.9 cm) is then off by a step.
std::vector<TrackResult> trackThenStop(const TrackerOptions& options, const std::vector<features::RgbdFrame>& frames) {
  RgbdTracker tracker(descriptor("ours"), options);
  std::vector<TrackResult> results;
  for (int k = 0; k < 4; ++k) results.push_back(tracker.track(frames[static_cast<std::size_t>(k)], k / 30.0));
  results.push_back(tracker.track(frames[3], 4 / 30.0));
  return results;
}

TEST(Tracker, MotionModelStepThatDisagreesWithTheLastMotionFallsBackToBruteForce) {
  std::vector<features::RgbdFrame> frames;
  for (int k = 0; k < 4; ++k) frames.push_back(renderRoom(roomPose(k)));
  TrackerOptions options;
  options.motion_model = MotionModel::kConstant;
  options.motion_gate_m = 0.01;  // less than one step of the walk
  const std::vector<TrackResult> gated = trackThenStop(options, frames);
  for (const TrackResult& r : gated) ASSERT_TRUE(r.tracked) << r.reason;
  EXPECT_TRUE(gated[3].predicted);  // a steady step agrees with the prediction
  EXPECT_LT(gated[3].prediction_error_m, 0.01);
  const TrackResult& stop = gated[4];
  EXPECT_FALSE(stop.predicted);  // turned down: brute-force matching placed the frame
  EXPECT_TRUE(stop.prediction_rejected);
  EXPECT_GT(stop.prediction_error_m, 0.012);
  EXPECT_LT(stop.prediction_error_m, 0.03);
  const Eigen::Isometry3d truth = roomPose(0).inverse() * roomPose(3);
  EXPECT_LT((stop.pose.translation() - truth.translation()).norm(), 0.01);
  // With the default gate (5 cm, 3°) the same stop is within it and the window's transform is kept.
  options.motion_gate_m = 0.05;
  const TrackResult kept = trackThenStop(options, frames)[4];
  EXPECT_TRUE(kept.predicted);
  EXPECT_FALSE(kept.prediction_rejected);
  EXPECT_NEAR(kept.prediction_error_m, stop.prediction_error_m, 0.005);
}

TEST(Tracker, MotionModelWhoseInliersCollapseFallsBackToBruteForce) {
  std::vector<features::RgbdFrame> frames;
  for (int k = 0; k < 4; ++k) frames.push_back(renderRoom(roomPose(k)));
  // Frame 3 with three quarters of the picture black: its window inliers fall far below the last frame's.
  frames[3].bgr(cv::Rect(0, 0, frames[3].width() * 3 / 4, frames[3].height())).setTo(cv::Scalar(0, 0, 0));
  const auto track = [&frames](double min_share) {
    TrackerOptions options;
    options.motion_model = MotionModel::kConstant;
    options.motion_min_inlier_share = min_share;
    RgbdTracker tracker(descriptor("ours"), options);
    std::vector<TrackResult> results;
    for (int k = 0; k < 4; ++k) results.push_back(tracker.track(frames[static_cast<std::size_t>(k)], k / 30.0));
    return results;
  };
  const std::vector<TrackResult> gated = track(0.5);
  for (const TrackResult& r : gated) ASSERT_TRUE(r.tracked) << r.reason;
  ASSERT_TRUE(gated[2].predicted);
  const TrackResult& dark = gated[3];
  EXPECT_TRUE(dark.prediction_rejected);
  EXPECT_FALSE(dark.predicted);
  EXPECT_LT(dark.inliers, gated[2].inliers / 2);
  const Eigen::Isometry3d truth = roomPose(0).inverse() * roomPose(3);
  EXPECT_LT((dark.pose.translation() - truth.translation()).norm(), 0.05);
  // Without the inlier check the window's transform of the dark frame is kept.
  const TrackResult unchecked = track(0.0)[3];
  EXPECT_TRUE(unchecked.predicted);
  EXPECT_FALSE(unchecked.prediction_rejected);
}

TEST(Tracker, DepthBeyondMaxDepthIsNoReading) {
  TrackerOptions options;
  options.max_depth_m = 2.0;  // the back wall (3 m) is then invisible to the 3D points
  const auto ours = descriptor("orb");
  const FrameFeatures near = extractFeatures(renderRoom(roomPose(0)), 0.0, *ours, options);
  options.max_depth_m = 8.0;
  const FrameFeatures far = extractFeatures(renderRoom(roomPose(0)), 0.0, *ours, options);
  int with_near = 0, with_far = 0;
  for (std::size_t i = 0; i < near.has_depth.size(); ++i) {
    with_near += near.has_depth[i];
    if (near.has_depth[i]) {
      EXPECT_LE(near.points[i].z(), 2.0 + 1e-6);
    }
  }
  for (const char d : far.has_depth) with_far += d;
  EXPECT_LT(with_near, with_far);
}

TEST(Tracker, RejectsBadOptionsAndNonBinaryDescriptors) {
  TrackerOptions options;
  options.history = 0;
  EXPECT_THROW(RgbdTracker(descriptor("ours"), options), InputError);
  options = {};
  options.max_depth_m = std::nan("");
  EXPECT_THROW(RgbdTracker(descriptor("ours"), options), InputError);
  EXPECT_THROW(RgbdTracker(descriptor("sift"), TrackerOptions{}), InputError);
  EXPECT_THROW(parseMotionModel("linear"), InputError);
  EXPECT_EQ(parseMotionModel("constant"), MotionModel::kConstant);
  options = {};
  options.motion_min_inlier_share = 1.5;
  EXPECT_THROW(RgbdTracker(descriptor("ours"), options), InputError);
  options = {};
  options.motion_gate_m = std::nan("");
  EXPECT_THROW(RgbdTracker(descriptor("ours"), options), InputError);
}

}  // namespace
}  // namespace hnav::slam
