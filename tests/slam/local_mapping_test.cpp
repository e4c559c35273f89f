// Local bundle adjustment (4.4.2) on the synthetic room: merged points, lower cost, and a trajectory closer to
// the truth than tracking alone.

#include <cmath>

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/slam/local_mapping.hpp"
#include "hnav/slam/sequence.hpp"
#include "synthetic_room.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::TempDir;

// RMS distance of the camera centres from the truth (both in the first camera's frame; no alignment).
double positionRms(const std::vector<StampedPose>& trajectory, const std::vector<Eigen::Isometry3d>& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    sum += ((truth[0].inverse() * truth[i]).translation() - trajectory[i].pose.translation()).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(trajectory.size()));
}

TEST(LocalMapping, OptionsAreChecked) {
  LocalMappingOptions options;
  EXPECT_TRUE(options.isValid(nullptr));
  options.window = 5;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("window"), std::string::npos);
  options = {};
  options.huber_px = std::nan("");
  EXPECT_FALSE(options.isValid(nullptr));
  EXPECT_THROW(LocalMapper{options}, InputError);
}

TEST(LocalMapping, BundleAdjustmentMergesPointsAndBringsTheWalkCloserToTheTruth) {
  TempDir dir;
  const features::CameraIntrinsics camera = testing::roomCamera(320, 240);
  std::vector<Eigen::Isometry3d> truth;
  for (int k = 0; k < 20; ++k) truth.push_back(testing::roomPose(k));
  testing::writeRoomSequence(dir / "seq", truth, camera);
  SequenceOptions options;
  const SequenceSummary tracked = runSequence(dir / "seq", camera, options, {});
  options.local_mapping.enabled = true;
  options.local_mapping.every = 5;
  options.local_mapping.window = 10;
  const SequenceSummary adjusted = runSequence(dir / "seq", camera, options, {});
  ASSERT_EQ(tracked.tracked, 20u);
  ASSERT_EQ(adjusted.tracked, 20u);
  const nlohmann::json& ba = adjusted.local_mapping;
  ASSERT_FALSE(ba.is_null());
  EXPECT_EQ(ba["adjustments"].get<int>(), 4);
  // Points are merged across keyframes: on average each is seen by more than two.
  EXPECT_GT(ba["observations"].get<double>(), 2.0 * ba["points"].get<double>());
  EXPECT_LT(ba["final_cost"].get<double>(), ba["initial_cost"].get<double>());
  // The first camera stays the world frame.
  EXPECT_TRUE(adjusted.trajectory[0].pose.isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  const double before = positionRms(tracked.trajectory, truth), after = positionRms(adjusted.trajectory, truth);
  std::printf("position rms: tracking %.4f m, with local bundle adjustment %.4f m\n", before, after);
  EXPECT_LT(after, before);
}

}  // namespace
}  // namespace hnav::slam
