// The TUM benchmark measures: reading as evaluate_ate.py, association as associate.py, ATE against the official
// tool's printed numbers, and synthetic trajectories whose ATE / RPE is known in closed form.

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/slam/tum_benchmark.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

// A helix with a turning camera: 3D motion on every axis, so alignment and RPE are not degenerate.
std::vector<StampedPose> helix(int n, double dt = 0.1) {
  std::vector<StampedPose> out;
  for (int i = 0; i < n; ++i) {
    StampedPose p;
    p.time = 100.0 + dt * i;
    const double a = 0.2 * i;
    p.pose.translation() = Eigen::Vector3d(std::cos(a), std::sin(a), 0.05 * i);
    p.pose.linear() = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.1 * std::sin(a), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

TEST(TumBenchmark, ReproducesTheOfficialAteOfEveryReferencePair) {
  HNAV_REQUIRE_DATA(reference, "tum/reference-ate.txt");
  std::istringstream in(readFile(reference));
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string sequence;
    std::size_t pairs = 0;
    double rmse, mean, median, std_dev, min, max;
    ASSERT_TRUE(static_cast<bool>(fields >> sequence >> pairs >> rmse >> mean >> median >> std_dev >> min >> max)) << line;
    const auto dir = reference.parent_path();
    const auto gt = readTumTrajectory(dir / (sequence + "-groundtruth.txt"), TumReadMode::kBenchmark);
    const auto est = readTumTrajectory(dir / (sequence + "-rgbdslam.txt"), TumReadMode::kBenchmark);
    const AteResult ate = computeAte(gt, est);
    EXPECT_EQ(ate.pairs.size(), pairs) << sequence;
    EXPECT_NEAR(ate.translation.rmse, rmse, 1e-4) << sequence;
    EXPECT_NEAR(ate.translation.mean, mean, 1e-4) << sequence;
    EXPECT_NEAR(ate.translation.median, median, 1e-4) << sequence;
    EXPECT_NEAR(ate.translation.std, std_dev, 1e-4) << sequence;
    EXPECT_NEAR(ate.translation.min, min, 1e-4) << sequence;
    EXPECT_NEAR(ate.translation.max, max, 1e-4) << sequence;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

TEST(TumBenchmark, DuplicateTimestampKeepsTheLastLineAsTheScriptsDo) {
  HNAV_REQUIRE_DATA(gt_path, "tum/freiburg2_desk-groundtruth.txt");
  // The file has a repeated timestamp: the reader keeps one pose per time (the later line).
  const std::string text = readFile(gt_path);
  std::istringstream in(text);
  std::string line;
  std::size_t lines = 0;
  while (std::getline(in, line)) lines += !line.empty() && line[0] != '#';
  const auto gt = readTumTrajectory(gt_path, TumReadMode::kBenchmark);
  EXPECT_LT(gt.size(), lines);
  EXPECT_THROW(readTumTrajectory(gt_path, TumReadMode::kStrict), InputError);
}

TEST(TumBenchmark, LenientReadingSortsMergesAndSplitsOnCommas) {
  const std::string text =
      "# comment\n"
      "2.0 1 0 0 0 0 0 1\n"
      "1.0,0,0,0,0,0,0,1\n"
      "\n"
      "2.0\t5 0 0 0 0 0 2\n"  // same time as line 2: replaces it (quaternion normalised)
      "1.5 3 0 0 0 0 1 0\r\n";
  const auto poses = parseTumTrajectory(text, "t.txt", TumReadMode::kBenchmark);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_DOUBLE_EQ(poses[0].time, 1.0);
  EXPECT_DOUBLE_EQ(poses[1].time, 1.5);
  EXPECT_DOUBLE_EQ(poses[2].time, 2.0);
  EXPECT_DOUBLE_EQ(poses[2].pose.translation().x(), 5.0);
  EXPECT_NEAR((poses[1].pose.linear() * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(TumBenchmark, MalformedLinesNameFileAndLine) {
  const auto expectLine = [](const std::string& text, int line) {
    try {
      parseTumTrajectory(text, "bad.txt", TumReadMode::kBenchmark);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "bad.txt");
      EXPECT_EQ(e.line(), line) << e.what();
    }
  };
  expectLine("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n", 2);      // seven fields
  expectLine("# c\n1 0 0 0 0 0 0 1\n2 0 x 0 0 0 0 1\n", 3);  // not a number
  expectLine("1 nan 0 0 0 0 0 1\n", 1);
  expectLine("1 0 0 0 0 0 0 0\n", 1);                         // zero quaternion
  expectLine("1 0 0 0 0 0 0 1 7\n", 1);                       // nine fields
  EXPECT_THROW(parseTumTrajectory("# only a comment\n", "empty.txt", TumReadMode::kBenchmark), InputError);
}

TEST(TumBenchmark, AssociationIsGreedyOneToOneAndStrict) {
  // 0.0 and 0.011 both have 0.010 nearest; the closer pair wins, 0.0 stays unmatched (nearest-neighbour pairing
  // would pair both).
  auto m = associateTimestamps({0.0, 0.011}, {0.010}, 0.0, 0.02);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], std::make_pair(std::size_t{1}, std::size_t{0}));
  // Strictly below max_difference.
  EXPECT_TRUE(associateTimestamps({0.0}, {0.02}, 0.0, 0.02).empty());
  EXPECT_EQ(associateTimestamps({0.0}, {0.0199}, 0.0, 0.02).size(), 1u);
  // The offset is added to the second list's stamps.
  EXPECT_EQ(associateTimestamps({5.0}, {4.0}, 1.0, 0.02).size(), 1u);
  // A chain where greedy order matters: (1.000, 1.005) first, then 1.012 takes 1.020.
  m = associateTimestamps({1.000, 1.012}, {1.005, 1.020}, 0.0, 0.02);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], std::make_pair(std::size_t{0}, std::size_t{0}));
  EXPECT_EQ(m[1], std::make_pair(std::size_t{1}, std::size_t{1}));
}

TEST(TumBenchmark, RigidlyMovedCopyHasZeroErrors) {
  const auto gt = helix(60);
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  move.translation() = Eigen::Vector3d(4, -2, 7);
  auto est = gt;
  for (auto& p : est) {
    p.pose = move * p.pose;
    p.time += 0.005;  // within the association threshold
  }
  const AteResult ate = computeAte(gt, est);
  EXPECT_EQ(ate.pairs.size(), gt.size());
  EXPECT_LT(ate.translation.max, 1e-9);
  EXPECT_TRUE((ate.alignment * move).matrix().isIdentity(1e-9));
  for (RpeUnit unit : {RpeUnit::kFrames, RpeUnit::kSeconds}) {
    RpeOptions options;
    options.unit = unit;
    const RpeResult rpe = computeRpe(gt, est, options);
    EXPECT_GT(rpe.pairs.size(), 10u);
    EXPECT_LT(rpe.translation.max, 1e-9);
    EXPECT_LT(rpe.rotation_deg.max, 1e-5);
  }
}

TEST(TumBenchmark, KnownOffsetsGiveKnownAte) {
  // Ground truth on a circle of 8 poses; the estimate is lifted ±d alternately: these offsets are uncorrelated
  // with the circle, so the best alignment is the identity and every error is d.
  const double d = 0.03;
  std::vector<StampedPose> gt, est;
  for (int i = 0; i < 8; ++i) {
    StampedPose p;
    p.time = i;
    p.pose.translation() = Eigen::Vector3d(std::cos(M_PI * i / 4), std::sin(M_PI * i / 4), 0.0);
    gt.push_back(p);
    p.pose.translation().z() = (i % 2 == 0 ? d : -d);
    est.push_back(p);
  }
  const AteResult ate = computeAte(gt, est);
  EXPECT_NEAR(ate.translation.rmse, d, 1e-12);
  EXPECT_NEAR(ate.translation.mean, d, 1e-12);
  EXPECT_NEAR(ate.translation.std, 0.0, 1e-9);
  EXPECT_TRUE(ate.alignment.matrix().isIdentity(1e-9));
}

TEST(TumBenchmark, RpeOfAConstantDriftFollowsTheScriptsPairs) {
  // The estimate moves 0.11 m per frame where the truth moves 0.10 m: per frame the error is 0.01 m, per second
  // (10 frames) 0.1 m. The script drops every pair ending at the last pose.
  std::vector<StampedPose> gt, est;
  for (int i = 0; i < 40; ++i) {
    StampedPose p;
    p.time = 10.0 + 0.1 * i;
    p.pose.translation() = Eigen::Vector3d(0.1 * i, 0, 0);
    gt.push_back(p);
    p.pose.translation() = Eigen::Vector3d(0.11 * i, 0, 0);
    est.push_back(p);
  }
  RpeOptions frames;
  const RpeResult per_frame = computeRpe(gt, est, frames);
  EXPECT_EQ(per_frame.pairs.size(), 38u);  // i = 0 … 37 (j = 39 is the last pose, and i = 39 maps to itself)
  EXPECT_NEAR(per_frame.translation.rmse, 0.01, 1e-9);
  EXPECT_NEAR(per_frame.rotation_deg.max, 0.0, 1e-9);
  RpeOptions seconds;
  seconds.unit = RpeUnit::kSeconds;
  const RpeResult per_second = computeRpe(gt, est, seconds);
  EXPECT_EQ(per_second.pairs.size(), 29u);  // i = 0 … 28 pair with i + 10 < 39
  EXPECT_NEAR(per_second.translation.mean, 0.1, 1e-9);
}

TEST(TumBenchmark, StatisticsFollowNumpy) {
  const ErrorStatistics s = errorStatistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
}

TEST(TumBenchmark, TooFewAssociatedPosesIsAnInputError) {
  const auto gt = helix(10);
  auto est = gt;
  for (auto& p : est) p.time += 5.0;
  EXPECT_THROW(computeAte(gt, est), InputError);
}

TEST(TumBenchmark, FindClosestIndexBehavesLikeTheScript) {
  const std::vector<double> v{0.0, 1.0, 2.0, 3.0};
  EXPECT_EQ(findClosestIndex(v, 2.2), 2u);
  EXPECT_EQ(findClosestIndex(v, -5.0), 0u);
  EXPECT_EQ(findClosestIndex(v, 9.0), 3u);
  EXPECT_EQ(findClosestIndex(v, 1.0), 1u);
}

}  // namespace
}  // namespace hnav::slam
