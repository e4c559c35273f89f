// Judging loops.json against the ground truth: same place by distance and angle, false loops by the transform.

#include <fstream>

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/core/trajectory.hpp"
#include "hnav/slam/evaluation.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

nlohmann::json loop(double query, double match, const Eigen::Isometry3d& match_from_query) {
  const Eigen::Quaterniond q(match_from_query.linear());
  const Eigen::Vector3d t = match_from_query.translation();
  return {{"query_time", query}, {"match_time", match}, {"inliers", 50}, {"probability", 0.99},
          {"match_from_query", {{"translation", {t.x(), t.y(), t.z()}}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}}}};
}

TEST(LoopEvaluation, CountsSamePlaceCandidatesAndFalseLoops) {
  hnav::testing::TempDir dir;
  // Ground truth: t = 1 at the origin, t = 2 one metre ahead, t = 3 five metres away, all facing the same way.
  std::vector<StampedPose> truth(3);
  for (int i = 0; i < 3; ++i) truth[static_cast<std::size_t>(i)].time = 1.0 + i;
  truth[1].pose.translation() = Eigen::Vector3d(1, 0, 0);
  truth[2].pose.translation() = Eigen::Vector3d(5, 0, 0);
  writeTumTrajectory(dir / "gt.txt", truth);
  Eigen::Isometry3d right = Eigen::Isometry3d::Identity();  // match (t = 1) ← query (t = 2): one metre along x
  right.translation() = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d wrong = right;
  wrong.translation().y() = 0.3;
  nlohmann::json far = loop(3.0, 1.0, right);
  far.erase("match_from_query");
  far["reason"] = "RANSAC found 0 inliers";
  std::ofstream(dir / "loops.json") << nlohmann::json{{"recognizer", "fabmap"},
                                                      {"accepted", {loop(2.0, 1.0, right), loop(2.0, 1.0, wrong)}},
                                                      {"rejected", {far}}}.dump();
  const nlohmann::json r = evaluateLoops(dir / "gt.txt", dir / "loops.json");
  EXPECT_EQ(r["candidates"], 3);
  EXPECT_EQ(r["candidates_correct"], 2);  // the 5 m pair is another place
  EXPECT_EQ(r["accepted"], 2);
  EXPECT_EQ(r["accepted_correct"], 1);
  EXPECT_EQ(r["false_loops"], 1);         // 0.3 m off the truth
  EXPECT_NEAR(r["max_error_m"].get<double>(), 0.3, 1e-9);
  std::ofstream(dir / "bad.json") << R"({"accepted": [{"query_time": 2.0}], "rejected": []})";
  EXPECT_THROW(evaluateLoops(dir / "gt.txt", dir / "bad.json"), InputError);
  std::ofstream(dir / "late.json") << nlohmann::json{{"accepted", {loop(9.0, 1.0, right)}}, {"rejected", nlohmann::json::array()}}.dump();
  EXPECT_THROW(evaluateLoops(dir / "gt.txt", dir / "late.json"), InputError);
}

}  // namespace
}  // namespace hnav::slam
