// `hnav slam eval` and `hnav slam run` end to end: outputs, and one-line errors with exit 1 for bad input.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/trajectory.hpp"
#include "synthetic_room.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::runCli;
using hnav::testing::TempDir;

void expectOneLineError(const hnav::testing::CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("hnav: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

// Ground truth on a curve and an estimate rotated, shifted and 2 ms late with a known 1 cm error on one axis.
void writePair(const TempDir& dir) {
  std::vector<StampedPose> gt, est;
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  move.translation() = Eigen::Vector3d(1, 2, 0.5);
  for (int i = 0; i < 90; ++i) {
    StampedPose p;
    p.time = 1000.0 + i / 30.0;
    p.pose.translation() = Eigen::Vector3d(std::cos(0.05 * i), std::sin(0.05 * i), 0.01 * i);
    gt.push_back(p);
    p.time += 0.002;
    p.pose = move * p.pose;
    est.push_back(p);
  }
  writeTumTrajectory(dir / "gt.txt", gt);
  writeTumTrajectory(dir / "est.txt", est);
}

TEST(SlamCli, EvalWritesJsonAndPictures) {
  TempDir dir;
  writePair(dir);
  const auto r = runCli("slam eval --groundtruth '" + (dir / "gt.txt").string() + "' --estimate '" +
                            (dir / "est.txt").string() + "' --rpe --out '" + (dir / "out").string() + "'",
                        dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("compared_pose_pairs 90 pairs"), std::string::npos) << r.out;
  const nlohmann::json result = readJsonFile(dir / "out" / "eval.json");
  EXPECT_EQ(result["ate"]["compared_pose_pairs"].get<int>(), 90);
  EXPECT_LT(result["ate"]["translation_m"]["rmse"].get<double>(), 1e-6);
  EXPECT_GT(result["rpe_per_frame"]["compared_pose_pairs"].get<int>(), 80);
  EXPECT_GT(result["rpe_per_second"]["compared_pose_pairs"].get<int>(), 50);
  for (const char* f : {"ate_top_view.png", "ate_top_view.svg", "error_over_time.png", "error_over_time.svg"}) {
    EXPECT_GT(std::filesystem::file_size(dir / "out" / f), 1000u) << f;
  }
}

TEST(SlamCli, EvalMalformedTrajectoryNamesFileAndLine) {
  TempDir dir;
  writePair(dir);
  std::ofstream(dir / "bad.txt") << "# header\n1000.0 0 0 0 0 0 0 1\n1000.03 0 0 zero 0 0 0 1\n";
  auto r = runCli("slam eval --groundtruth '" + (dir / "gt.txt").string() + "' --estimate '" +
                      (dir / "bad.txt").string() + "'",
                  dir / "run");
  expectOneLineError(r, "bad.txt:3:");
  std::ofstream(dir / "far.txt") << "5.0 0 0 0 0 0 0 1\n6.0 0 0 0 0 0 0 1\n7.0 0 0 0 0 0 0 1\n";
  r = runCli("slam eval --groundtruth '" + (dir / "gt.txt").string() + "' --estimate '" + (dir / "far.txt").string() +
                 "'",
             dir / "run");
  expectOneLineError(r, "far.txt");
  r = runCli("slam eval --groundtruth '" + (dir / "gt.txt").string() + "' --estimate '" + (dir / "est.txt").string() +
                 "' --max-difference nan",
             dir / "run");
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

// A 4-frame synthetic TUM sequence of the textured room.
void writeSequence(const std::filesystem::path& dir) {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 4; ++k) poses.push_back(testing::roomPose(k));
  testing::writeRoomSequence(dir, poses);
}

TEST(SlamCli, RunTracksASyntheticSequence) {
  TempDir dir;
  writeSequence(dir / "seq");
  const auto r = runCli("slam run '" + (dir / "seq").string() + "' --camera '" + (dir / "seq" / "camera.yaml").string() +
                            "' --out '" + (dir / "out").string() + "' --quiet",
                        dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = readJsonFile(dir / "out" / "summary.json");
  EXPECT_EQ(summary["frames"].get<int>(), 4);
  EXPECT_EQ(summary["tracked"].get<int>(), 4);
  EXPECT_GT(summary["fps"].get<double>(), 0.0);
  const auto trajectory = readTumTrajectory(dir / "out" / "trajectory.txt");
  ASSERT_EQ(trajectory.size(), 4u);
  EXPECT_NEAR(trajectory[3].time, 10.1, 1e-6);
  const Eigen::Isometry3d truth = testing::roomPose(0).inverse() * testing::roomPose(3);
  EXPECT_LT((trajectory[3].pose.translation() - truth.translation()).norm(), 0.01);
  EXPECT_GT(std::filesystem::file_size(dir / "out" / "trajectory_top_view.png"), 1000u);
  // The point cloud: a PLY header with the vertex count, then that many points, all inside the room.
  std::istringstream ply(readFile(dir / "out" / "points.ply"));
  std::string line;
  long vertices = -1;
  while (std::getline(ply, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stol(line.substr(15));
  }
  ASSERT_GT(vertices, 100);
  long read = 0;
  double x, y, z;
  int red, green, blue;
  while (ply >> x >> y >> z >> red >> green >> blue) {
    ++read;
    EXPECT_TRUE(std::abs(x) < 1.7 && y < 1.1 && z < 3.2 && z > 0.0) << x << " " << y << " " << z;
  }
  EXPECT_EQ(read, vertices);
}

TEST(SlamCli, RunMalformedSequencesNameFileAndLine) {
  TempDir dir;
  const auto seq = dir / "seq";
  writeSequence(seq);
  const std::string camera = " --camera '" + (seq / "camera.yaml").string() + "'";
  const auto run = [&] { return runCli("slam run '" + seq.string() + "'" + camera, dir / "run"); };
  const std::string rgb = readFile(seq / "rgb.txt"), depth = readFile(seq / "depth.txt");
  // A missing column.
  std::ofstream(seq / "rgb.txt") << rgb << "10.2\n";
  expectOneLineError(run(), "rgb.txt:7:");
  // A non-numeric timestamp.
  std::ofstream(seq / "rgb.txt") << rgb << "ten rgb/x.png\n";
  expectOneLineError(run(), "rgb.txt:7:");
  // A missing image file.
  std::ofstream(seq / "rgb.txt") << rgb << "10.2 rgb/missing.png\n";
  std::ofstream(seq / "depth.txt") << depth << "10.2 depth/10.000000.png\n";
  expectOneLineError(run(), "rgb.txt:7:");
  // A depth image of the wrong size.
  std::ofstream(seq / "rgb.txt") << rgb;
  cv::imwrite((seq / "depth" / "small.png").string(), cv::Mat(10, 10, CV_16UC1, cv::Scalar(5000)));
  std::ofstream(seq / "depth.txt") << "# depth\n10.000000 depth/small.png\n";
  expectOneLineError(run(), "depth.txt:2:");
  // Options out of range.
  std::ofstream(seq / "depth.txt") << depth;
  auto r = runCli("slam run '" + seq.string() + "'" + camera + " --max-depth -1", dir / "run");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = runCli("slam run '" + seq.string() + "'" + camera + " --motion-model linear", dir / "run");
  expectOneLineError(r, "--motion-model");
  r = runCli("slam run '" + seq.string() + "'" + camera + " --descriptor sift", dir / "run");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = runCli("slam run '" + seq.string() + "'" + camera + " --local-ba --no-local-ba", dir / "run");
  expectOneLineError(r, "--local-ba");
  r = runCli("slam run '" + seq.string() + "'" + camera + " --cull-fraction 1.5", dir / "run");
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

}  // namespace
}  // namespace hnav::slam
