// TUM rosbags as slam run's frames: a bag the test writes with rosbag's C++ API gives the same trajectory as the
// TUM directory of the same frames; intrinsics from camera_info unless given; frame selection; depth encodings.

#include <gtest/gtest.h>

#include "hnav/core/io.hpp"
#include "room_bag.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::TempDir;
using namespace hnav::slam::testing;

TEST(SlamRosbag, BagGivesTheTrajectoryOfTheDirectoryOfTheSameFrames) {
  TempDir dir;
  const std::vector<double> times = writeRoom(dir.path(), 8);
  SequenceOptions options;
  const SequenceSummary from_dir = runSequence(dir / "seq", smallCamera(), options, {});
  const std::unique_ptr<FrameSource> bag = openTumBag(dir / "room.bag", nullptr, options);
  ASSERT_EQ(bag->size(), times.size());
  const SequenceSummary from_bag = runSequence(*bag, options, dir / "out");
  ASSERT_GE(from_dir.tracked, 7u);  // the walk is trackable, so equal trajectories say something
  ASSERT_EQ(from_bag.tracked, from_dir.tracked);
  ASSERT_EQ(from_bag.trajectory.size(), from_dir.trajectory.size());
  for (std::size_t i = 0; i < from_dir.trajectory.size(); ++i) {
    EXPECT_NEAR(from_bag.trajectory[i].time, from_dir.trajectory[i].time, 1e-6);
    EXPECT_LT((from_bag.trajectory[i].pose.matrix() - from_dir.trajectory[i].pose.matrix()).norm(), 1e-12) << i;
  }
  // The camera moved 0.015 m sideways per frame: the poses are not trivially equal.
  EXPECT_GT(from_bag.trajectory.back().pose.translation().norm(), 0.05);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / "trajectory.txt"));
  EXPECT_EQ(readJsonFile(dir / "out" / "summary.json")["sequence"].get<std::string>(), (dir / "room.bag").string());
}

TEST(SlamRosbag, IntrinsicsFromCameraInfoUnlessGiven) {
  TempDir dir;
  writeRoom(dir.path(), 2);
  SequenceOptions options;
  const features::RgbdFrame from_info = openTumBag(dir / "room.bag", nullptr, options)->load(0);
  EXPECT_DOUBLE_EQ(from_info.camera.fx, smallCamera().fx);
  EXPECT_DOUBLE_EQ(from_info.camera.cy, smallCamera().cy);
  EXPECT_EQ(from_info.camera.width, 320);
  features::CameraIntrinsics given = smallCamera();
  given.fx = given.fy = 300.0;
  EXPECT_DOUBLE_EQ(openTumBag(dir / "room.bag", &given, options)->load(1).camera.fx, 300.0);
  // Without camera_info the camera must be given.
  TempDir bare;
  writeRoom(bare.path(), 2, false);
  expectInputError([&] { openTumBag(bare / "room.bag", nullptr, options); }, bare / "room.bag", "--camera");
  EXPECT_EQ(openTumBag(bare / "room.bag", &given, options)->size(), 2u);
}

TEST(SlamRosbag, FrameSelectionAndDepthInMillimetres) {
  TempDir dir;
  const std::vector<double> times = writeRoom(dir.path(), 6);
  SequenceOptions options;
  options.first_frame = 2;
  options.max_frames = 3;
  const std::unique_ptr<FrameSource> bag = openTumBag(dir / "room.bag", nullptr, options);
  ASSERT_EQ(bag->size(), 3u);
  EXPECT_NEAR(bag->timestamp(0), times[2], 1e-6);
  options.first_frame = 6;
  expectInputError([&] { openTumBag(dir / "room.bag", nullptr, options); }, dir / "room.bag", "none after skipping");
  // 16UC1 depth is millimetres; rgb8 and bgr8 colour give the same BGR image.
  testing::TestBagWriter writer((dir / "mm.bag").string());
  testing::TestImage depth{1.0, 2, 1, 4, "16UC1", {0xE8, 0x03, 0x00, 0x00}};  // 1000 mm, no reading
  writer.image(kTopics.depth, depth);
  writer.image(kTopics.colour, {1.0, 2, 1, 6, "bgr8", {1, 2, 3, 4, 5, 6}});
  writer.close();
  features::CameraIntrinsics any_size = smallCamera();
  any_size.width = any_size.height = 0;
  const features::RgbdFrame frame = openTumBag(dir / "mm.bag", &any_size, SequenceOptions{})->load(0);
  EXPECT_FLOAT_EQ(frame.depth_m.at<float>(0, 0), 1.0f);
  EXPECT_EQ(frame.depth_m.at<float>(0, 1), 0.0f);
  EXPECT_EQ(frame.bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(4, 5, 6));
}

}  // namespace
}  // namespace hnav::slam
