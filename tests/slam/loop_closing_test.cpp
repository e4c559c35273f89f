// Loop closing end to end on a synthetic loop: a textured apartment walked twice round (hnav scene), vocabulary
// and FAB-MAP trained on another apartment, `slam run` finds the second lap's revisits, accepts no false loop
// (each accepted transform agrees with the ground truth), and the pose graph lowers the ATE.

#include <cmath>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/trajectory.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::runCli;
using hnav::testing::TempDir;

double ate(const TempDir& dir, const std::string& groundtruth, const std::string& estimate) {
  const auto r = runCli("slam eval --groundtruth '" + groundtruth + "' --estimate '" + estimate + "' --out '" +
                            (dir / "eval").string() + "' --json",
                        dir / "eval-run");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["ate"]["translation_m"]["rmse"].get<double>();
}

// The ground-truth pose at a timestamp of the synthetic sequence (written at the frames' own stamps).
Eigen::Isometry3d truthAt(const std::vector<StampedPose>& truth, double time) {
  for (const StampedPose& p : truth) {
    if (std::abs(p.time - time) < 1e-4) return p.pose;
  }
  ADD_FAILURE() << "no ground truth at " << time;
  return Eigen::Isometry3d::Identity();
}

TEST(LoopClosing, SyntheticLoopFindsTheRevisitsAcceptsNoFalseLoopAndLowersTheAte) {
  TempDir dir;
  const auto path = [&](const char* name) { return "'" + (dir / name).string() + "'"; };
  const auto run = [&](const std::string& args) {
    const auto r = runCli(args, dir / "run");
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  };
  if (runCli("scene --help", dir / "probe").exit_code != 0) GTEST_SKIP() << "skipped: hnav built without scene";
  const std::string intrinsics = " --intrinsics 262.5,262.5,159.5,119.5,320,240 --renderer raycast --quiet";
  const std::string walk = " --walk '0.6,0.6;2.0,0.6;2.0,2.4;0.6,2.4' --speed 0.4";
  // Training apartment (seed 31, one lap at 1 Hz) and the loop apartment (seed 32, two laps at 5 Hz).
  run("scene generate --kind apartment --rooms 1 --closed --seed 31 --quiet --out " + path("train.glb"));
  run("scene generate --kind apartment --rooms 1 --closed --seed 32 --quiet --out " + path("loop.glb"));
  run("scene synth-rgbd " + path("train.glb") + walk + " --rate 1" + intrinsics + " --out " + path("train"));
  run("scene synth-rgbd " + path("loop.glb") + walk + " --laps 2 --rate 5" + intrinsics + " --out " + path("loop"));
  run("slam vocab train " + path("train") + " --every 1 --branching 8 --depth 3 --features 500 --quiet --out " + path("v.bin"));
  run("slam fabmap train " + path("train") + " --every 1 --features 500 --quiet --vocab " + path("v.bin") +
      " --out " + path("f.json"));
  const std::string common = "slam run " + path("loop") + " --camera " + path("loop/camera.yaml") +
                             " --features 500 --loop-min-age 25 --quiet --vocab " + path("v.bin");
  run(common + " --fabmap " + path("f.json") + " --out " + path("fabmap"));
  run(common + " --recognizer bow --out " + path("bow"));

  const std::vector<StampedPose> truth = readTumTrajectory(dir / "loop" / "groundtruth.txt");
  const double lap_s = 0.5 * (truth.back().time - truth.front().time);
  for (const char* recogniser : {"fabmap", "bow"}) {
    const nlohmann::json loops = readJsonFile(dir / recogniser / "loops.json");
    const nlohmann::json summary = readJsonFile(dir / recogniser / "summary.json");
    EXPECT_EQ(summary["loops_accepted"].get<std::size_t>(), loops["accepted"].size());
    int revisits = 0;
    for (const nlohmann::json& loop : loops["accepted"]) {
      const Eigen::Isometry3d query = truthAt(truth, loop["query_time"].get<double>());
      const Eigen::Isometry3d match = truthAt(truth, loop["match_time"].get<double>());
      const auto& m = loop["match_from_query"];
      Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();
      measured.translation() = Eigen::Vector3d(m["translation"][0], m["translation"][1], m["translation"][2]);
      measured.linear() = Eigen::Quaterniond(m["quaternion_xyzw"][3], m["quaternion_xyzw"][0], m["quaternion_xyzw"][1],
                                             m["quaternion_xyzw"][2]).toRotationMatrix();
      const Eigen::Isometry3d error = (match.inverse() * query).inverse() * measured;
      EXPECT_LT(error.translation().norm(), 0.05) << recogniser << " false loop at " << loop["query_time"];
      EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle(), 3.0 * M_PI / 180.0) << recogniser;
      if (loop["query_time"].get<double>() - truth.front().time > lap_s &&
          loop["match_time"].get<double>() - truth.front().time < lap_s) {
        ++revisits;
      }
    }
    if (std::string(recogniser) == "fabmap") {
      EXPECT_GE(revisits, 5) << "the second lap revisits the first one's places";
      const double before = ate(dir, (dir / "loop" / "groundtruth.txt").string(), (dir / "fabmap" / "trajectory_odometry.txt").string());
      const double after = ate(dir, (dir / "loop" / "groundtruth.txt").string(), (dir / "fabmap" / "trajectory.txt").string());
      EXPECT_LT(after, 0.8 * before) << "loop closing lowers the ATE: " << before << " -> " << after;
    }
  }
}

}  // namespace
}  // namespace hnav::slam
