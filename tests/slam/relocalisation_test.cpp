// Relocalisation after tracking is lost, and loops closed to the keyframes of a loaded map, on the synthetic
// room (rendered in the test).

#include <cmath>

#include <gtest/gtest.h>

#include "hnav/core/trajectory.hpp"
#include "hnav/features/descriptor.hpp"
#include "hnav/slam/sequence.hpp"
#include "hnav/slam/vocabulary.hpp"
#include "synthetic_room.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::TempDir;

features::CameraIntrinsics relocCamera() { return testing::roomCamera(320, 240); }

Eigen::Isometry3d turned(double degrees, const Eigen::Vector3d& position = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

void expectNear(const Eigen::Isometry3d& expected, const Eigen::Isometry3d& actual, double m, double deg,
                const std::string& what) {
  const Eigen::Isometry3d error = expected.inverse() * actual;
  EXPECT_LT(error.translation().norm(), m) << what;
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI, deg) << what;
}

TEST(Relocalisation, ALostTrackerIsPlacedAgainByItsOwnKeyframes) {
  // The camera pans 105° to the left in 15 frames, then is suddenly back looking ahead (3 cm aside, 2° turned):
  // none of the 5 kept frames (75–105° left) sees that view, but the first keyframe does.
  TempDir dir;
  std::vector<Eigen::Isometry3d> truth;
  for (int k = 0; k < 15; ++k) truth.push_back(turned(-7.5 * k));
  for (int k = 0; k < 5; ++k) truth.push_back(turned(2.0 - 0.5 * k, Eigen::Vector3d(0.03 + 0.01 * k, 0.0, 0.01 * k)));
  testing::writeRoomSequence(dir / "seq", truth, relocCamera());
  SequenceOptions options;
  options.relocalise_lost = false;
  const SequenceSummary lost = runSequence(dir / "seq", relocCamera(), options, {});
  EXPECT_EQ(lost.tracked, 15u) << "without relocalisation the last 5 frames are skipped";
  options.relocalise_lost = true;
  const SequenceSummary found = runSequence(dir / "seq", relocCamera(), options, {});
  ASSERT_EQ(found.tracked, 20u);
  ASSERT_EQ(found.relocalisations.size(), 1u) << found.relocalisations.dump();
  EXPECT_EQ(found.relocalisations[0]["keyframe"].get<int>(), 0) << "the keyframe looking ahead";
  EXPECT_NEAR(found.relocalisations[0]["time"].get<double>(), found.trajectory[15].time, 1e-9);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    expectNear(truth[i], found.trajectory[i].pose, 0.03, 1.5, "frame " + std::to_string(i));
  }
}

TEST(Relocalisation, ARunInALoadedMapClosesLoopsToTheMapsKeyframes) {
  // The room walk is mapped; a second walk over it, 4 cm aside and turned 2°, runs in that map with a
  // vocabulary trained on the room: its frames must close loops to the map's keyframes, each transform right.
  TempDir dir;
  std::vector<Eigen::Isometry3d> mapped, again;
  Eigen::Isometry3d offset = turned(2.0, Eigen::Vector3d(0.04, 0.01, -0.02));
  for (int k = 0; k < 16; ++k) mapped.push_back(testing::roomPose(k));
  for (int k = 2; k < 16; ++k) again.push_back(testing::roomPose(k) * offset);
  testing::writeRoomSequence(dir / "map", mapped, relocCamera());
  testing::writeRoomSequence(dir / "again", again, relocCamera(), 50.0);
  // A small vocabulary of the mapped walk's descriptors.
  const auto ours = features::makeDescriptor("ours");
  cv::Mat descriptors;
  TrackerOptions tracker;
  for (int k = 0; k < 16; k += 3) {
    descriptors.push_back(extractFeatures(testing::renderRoom(mapped[static_cast<std::size_t>(k)], relocCamera()), 0.0,
                                          *ours, tracker).descriptors);
  }
  BinaryVocabulary::train(descriptors, {.branching = 8, .depth = 3}, "ours").save(dir / "v.bin");
  SequenceOptions options;
  options.vocabulary = dir / "v.bin";
  options.recognizer = "bow";
  options.map_every = 2;
  options.save_map = dir / "room.map";
  runSequence(dir / "map", relocCamera(), options, {});
  options.save_map.clear();
  options.load_map = dir / "room.map";
  options.map_loops = false;
  const SequenceSummary without = runSequence(dir / "again", relocCamera(), options, {});
  EXPECT_EQ(without.map_loops_accepted, 0u);
  options.map_loops = true;
  const SequenceSummary run = runSequence(dir / "again", relocCamera(), options, {});
  ASSERT_TRUE(run.relocalisation["success"].get<bool>());
  ASSERT_EQ(run.tracked, again.size());
  EXPECT_GE(run.map_loops_accepted, 3u) << run.loops.dump();
  std::size_t map_loops = 0;
  for (const nlohmann::json& loop : run.loops["accepted"]) {
    if (!loop.contains("map_keyframe")) continue;
    ++map_loops;
    // Map keyframe k is mapped frame 2k; the query is the second walk's frame at its time.
    const int k = loop["map_keyframe"].get<int>();
    const int q = loop["query_frame"].get<int>();
    const Eigen::Isometry3d expected = mapped[static_cast<std::size_t>(2 * k)].inverse() * again[static_cast<std::size_t>(q)];
    const auto& m = loop["match_from_query"];
    Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
    measured.translation() = Eigen::Vector3d(m["translation"][0], m["translation"][1], m["translation"][2]);
    measured.linear() = Eigen::Quaterniond(m["quaternion_xyzw"][3], m["quaternion_xyzw"][0], m["quaternion_xyzw"][1],
                                           m["quaternion_xyzw"][2]).toRotationMatrix();
    expectNear(expected, measured, 0.02, 1.0, "loop to map keyframe " + std::to_string(k));
  }
  EXPECT_EQ(map_loops, run.map_loops_accepted);
  // The pose graph keeps the trajectory in the map's frame (the first mapped camera's).
  for (std::size_t i = 0; i < again.size(); ++i) {
    expectNear(mapped[0].inverse() * again[i], run.trajectory[i].pose, 0.03, 1.0, "frame " + std::to_string(i));
  }
}

}  // namespace
}  // namespace hnav::slam
