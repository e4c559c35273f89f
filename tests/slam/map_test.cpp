// The SLAM map file (round trip, malformed files) and relocalisation in a loaded map on the synthetic room.

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/features/descriptor.hpp"
#include "hnav/slam/map.hpp"
#include "hnav/slam/sequence.hpp"
#include "synthetic_room.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::TempDir;
using testing::roomCamera;
using testing::roomPose;

// Half-size frames keep the tests quick; the room's blocks still give hundreds of keypoints.
features::CameraIntrinsics smallCamera() { return roomCamera(320, 240); }

// A map of two keyframes of the room with made-up place words.
SlamMap twoKeyframeMap() {
  const auto ours = features::makeDescriptor("ours");
  SlamMap map;
  map.descriptor = "ours";
  map.descriptor_bytes = 32;
  map.vocabulary_fingerprint = 0x1234567890ABCDEFull;
  map.vocabulary_words = 50;
  for (const int k : {0, 3}) {
    MapKeyframe keyframe;
    keyframe.features = extractFeatures(testing::renderRoom(roomPose(k), smallCamera()), k / 30.0, *ours, {});
    keyframe.features.pose = roomPose(k);
    for (int i = 0; i < keyframe.features.descriptors.rows; ++i) keyframe.words.push_back((i * 7 + k) % 50);
    map.keyframes.push_back(std::move(keyframe));
  }
  map.buildPoints();
  return map;
}

TEST(SlamMap, SaveLoadRoundTripsEveryFieldBitForBit) {
  TempDir dir;
  const SlamMap map = twoKeyframeMap();
  ASSERT_GT(map.keyframes[0].features.keypoints.size(), 100u);
  ASSERT_GT(map.points.size(), 100u);
  map.save(dir / "a.map");
  const SlamMap loaded = SlamMap::load(dir / "a.map");
  EXPECT_EQ(loaded.descriptor, "ours");
  EXPECT_EQ(loaded.vocabulary_fingerprint, map.vocabulary_fingerprint);
  ASSERT_EQ(loaded.keyframes.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const FrameFeatures& a = map.keyframes[k].features;
    const FrameFeatures& b = loaded.keyframes[k].features;
    EXPECT_EQ(a.time, b.time);
    EXPECT_TRUE(a.pose.matrix() == b.pose.matrix());
    ASSERT_EQ(a.keypoints.size(), b.keypoints.size());
    EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_HAMMING), 0.0);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_EQ(a.has_depth, b.has_depth);
    EXPECT_EQ(map.keyframes[k].words, loaded.keyframes[k].words);
    for (std::size_t i = 0; i < a.keypoints.size(); ++i) {
      EXPECT_EQ(a.keypoints[i].pt, b.keypoints[i].pt);
      EXPECT_EQ(a.keypoints[i].octave, b.keypoints[i].octave);
    }
  }
  ASSERT_EQ(loaded.points.size(), map.points.size());
  EXPECT_EQ(loaded.points[7].position, map.points[7].position);
  EXPECT_EQ(loaded.points[7].observations, map.points[7].observations);
  // A map point is its keyframe keypoint's 3D point in the world frame.
  const auto [k, i] = loaded.points.back().observations.front();
  EXPECT_LT((loaded.keyframes[k].features.pose * loaded.keyframes[k].features.points[i] - loaded.points.back().position).norm(),
            1e-12);
  loaded.save(dir / "b.map");
  EXPECT_EQ(readFile(dir / "a.map"), readFile(dir / "b.map"));
}

TEST(SlamMap, MalformedAndTruncatedFilesAreInputErrorsNamingTheFile) {
  TempDir dir;
  twoKeyframeMap().save(dir / "good.map");
  const std::string good = readFile(dir / "good.map");
  const auto expectRejected = [&](const std::string& bytes, const std::string& needle) {
    const std::filesystem::path path = dir / "bad.map";
    writeFileAtomic(path, bytes);
    try {
      SlamMap::load(path);
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string());
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  for (const std::size_t size : {std::size_t{0}, std::size_t{5}, std::size_t{20}, std::size_t{200}, good.size() / 2,
                                 good.size() - 1}) {
    expectRejected(good.substr(0, size), size < 8 ? "magic" : "");
  }
  expectRejected("HNAVVOC1" + good.substr(8), "magic");
  expectRejected(good + "x", "bytes after");
  // The descriptor name ("ours" at 12..15) and the first keypoint's depth flag (after the header, the time,
  // the pose and the count: 8 + 4 + 4 + 4 + 8 + 4 + 4 + 8 + 96 + 4 + 68 bytes).
  std::string bad = good;
  bad[12] = 'x';
  expectRejected(bad, "descriptor");
  bad = good;
  bad[8 + 4 + 4 + 4 + 8 + 4 + 4 + 8 + 96 + 4 + 68] = 3;
  expectRejected(bad, "depth flag");
  // A non-finite pose entry.
  bad = good;
  const double nan = std::nan("");
  std::memcpy(bad.data() + 8 + 4 + 4 + 4 + 8 + 4 + 4 + 8, &nan, 8);
  expectRejected(bad, "finite");
}

// Poses k = first … first + count − 1 of the room walk, each moved by `offset` (camera frame).
std::vector<Eigen::Isometry3d> walk(int first, int count, const Eigen::Isometry3d& offset = Eigen::Isometry3d::Identity()) {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = first; k < first + count; ++k) poses.push_back(roomPose(k) * offset);
  return poses;
}

// Runs the first `count` frames of the room walk (written to dir/seq) and saves dir/room.map with a keyframe
// every `every` tracked frames.
SequenceSummary mapRoomWalk(const std::filesystem::path& dir, int count, int every, SequenceOptions& options) {
  testing::writeRoomSequence(dir / "seq", walk(0, count), smallCamera());
  options.save_map = dir / "room.map";
  options.map_every = every;
  return runSequence(dir / "seq", smallCamera(), options, {});
}

TEST(SlamMap, SavedMapReloadedOnTheSameSequenceGivesTheSameTrajectory) {
  TempDir dir;
  SequenceOptions options;
  const SequenceSummary first = mapRoomWalk(dir.path(), 6, 2, options);
  ASSERT_EQ(first.tracked, 6u);
  EXPECT_EQ(first.map_keyframes, 3u);
  const SlamMap map = SlamMap::load(dir / "room.map");
  ASSERT_EQ(map.keyframes.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(map.keyframes[k].features.pose.matrix() == first.trajectory[2 * k].pose.matrix());
    EXPECT_EQ(map.keyframes[k].features.time, first.trajectory[2 * k].time);
  }
  options.save_map.clear();
  options.load_map = dir / "room.map";
  const SequenceSummary again = runSequence(dir / "seq", smallCamera(), options, {});
  ASSERT_TRUE(again.relocalisation["success"].get<bool>()) << again.relocalisation.dump();
  EXPECT_EQ(again.relocalisation["keyframe"].get<int>(), 0);
  EXPECT_EQ(again.relocalisation["attempts"].get<int>(), 1);
  ASSERT_EQ(again.trajectory.size(), first.trajectory.size());
  for (std::size_t i = 0; i < first.trajectory.size(); ++i) {
    EXPECT_EQ(again.trajectory[i].time, first.trajectory[i].time);
    EXPECT_LT((again.trajectory[i].pose.translation() - first.trajectory[i].pose.translation()).norm(), 1e-9) << i;
    EXPECT_LT((again.trajectory[i].pose.linear() - first.trajectory[i].pose.linear()).norm(), 1e-9) << i;
  }
}

TEST(SlamMap, AnOverlappingSequenceRelocalisesAndTracksInTheMapsFrame) {
  TempDir dir;
  SequenceOptions options;
  const SequenceSummary mapped = mapRoomWalk(dir.path(), 8, 3, options);
  ASSERT_EQ(mapped.tracked, 8u);
  // A second walk over the same part of the room, 4 cm to the side and turned by 2°, frames 4 … 9 (the last
  // two beyond the mapped walk).
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.linear() = Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  offset.translation() = Eigen::Vector3d(0.04, 0.01, -0.02);
  const std::vector<Eigen::Isometry3d> truth = walk(4, 6, offset);
  testing::writeRoomSequence(dir / "again", truth, smallCamera(), 50.0);
  options.save_map = dir / "merged.map";
  options.load_map = dir / "room.map";
  const SequenceSummary run = runSequence(dir / "again", smallCamera(), options, {});
  ASSERT_TRUE(run.relocalisation["success"].get<bool>()) << run.relocalisation.dump();
  EXPECT_GE(run.relocalisation["inliers"].get<int>(), 40);
  ASSERT_EQ(run.tracked, truth.size());
  // The map's frame is the first mapped camera's: truth there is roomPose(0)⁻¹ · pose. The mapped walk's own
  // poses are off the truth by up to 2.1 cm at this resolution, so the relocalised run may be too.
  const auto expectNear = [](const Eigen::Isometry3d& expected, const Eigen::Isometry3d& actual, double m, double deg,
                             std::size_t i) {
    const Eigen::Isometry3d error = expected.inverse() * actual;
    EXPECT_LT(error.translation().norm(), m) << i;
    EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI, deg) << i;
  };
  for (std::size_t i = 0; i < truth.size(); ++i) {
    expectNear(roomPose(0).inverse() * truth[i], run.trajectory[i].pose, 0.03, 1.0, i);
  }
  // Relative to the keyframe it was recognised in, the relocalised pose is as exact as one RANSAC fit.
  const int keyframe = run.relocalisation["keyframe"].get<int>();
  const int mapped_frame = 3 * keyframe;
  expectNear(mapped.trajectory[static_cast<std::size_t>(mapped_frame)].pose * roomPose(mapped_frame).inverse() * truth[0],
             run.trajectory[0].pose, 0.005, 0.3, 0);
  // The saved map holds the loaded keyframes, then the new run's.
  const SlamMap merged = SlamMap::load(dir / "merged.map");
  EXPECT_EQ(merged.keyframes.size(), 3u + 2u);
  EXPECT_EQ(merged.keyframes[3].features.time, run.trajectory[0].time);
}

TEST(SlamMap, CliRejectsABadMapFileWithOneLine) {
  TempDir dir;
  testing::writeRoomSequence(dir / "seq", walk(0, 2), smallCamera());
  std::ofstream(dir / "bad.map") << "HNAVMAP1 and then nothing useful";
  const auto r = hnav::testing::runCli("slam run '" + (dir / "seq").string() + "' --camera '" +
                                           (dir / "seq" / "camera.yaml").string() + "' --load-map '" +
                                           (dir / "bad.map").string() + "'",
                                       dir / "run");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("hnav: error: " + (dir / "bad.map").string() + ":", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace hnav::slam
