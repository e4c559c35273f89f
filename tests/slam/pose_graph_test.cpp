// The SE(3) pose graph: a drifting odometry around a circle with one loop edge back to the start ends near the
// truth; odometry alone reproduces itself; bad edges are InputErrors.

#include <gtest/gtest.h>

#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/slam/pose_graph.hpp"

namespace hnav::slam {
namespace {

// Camera poses on a circle of radius 2 m, looking along the walk, with a gentle bob.
std::vector<Eigen::Isometry3d> circle(int n) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(2.0 * std::sin(a), 2.0 - 2.0 * std::cos(a), 0.02 * std::sin(5.0 * a));
    poses.push_back(pose);
  }
  return poses;
}

double rmsPositionError(const std::vector<Eigen::Isometry3d>& a, const std::vector<Eigen::Isometry3d>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i].translation() - b[i].translation()).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

TEST(PoseGraph, ALoopEdgeRemovesMostOfADriftingOdometrysError) {
  const int n = 120;
  const std::vector<Eigen::Isometry3d> truth = circle(n);
  // Odometry: the true steps with a yaw bias of 0.2° and a 1 % scale error per step, chained from the start.
  std::vector<Eigen::Isometry3d> drifted{truth[0]};
  for (int i = 1; i < n; ++i) {
    Eigen::Isometry3d step = truth[static_cast<std::size_t>(i) - 1].inverse() * truth[static_cast<std::size_t>(i)];
    step.translation() *= 1.01;
    step.linear() = step.linear() * Eigen::AngleAxisd(0.2 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    drifted.push_back(drifted.back() * step);
  }
  std::vector<PoseGraphEdge> edges = odometryEdges(drifted);
  // Loops: the last frames see the first ones again (true relative poses, as verification would measure).
  for (int k : {n - 1, n - 2, n - 3}) {
    edges.push_back({0, k, truth[0].inverse() * truth[static_cast<std::size_t>(k)], true});
  }
  const double before = rmsPositionError(drifted, truth);
  PoseGraphSummary summary;
  const std::vector<Eigen::Isometry3d> optimised = optimizePoseGraph(drifted, edges, {}, &summary);
  const double after = rmsPositionError(optimised, truth);
  EXPECT_GT(before, 0.2);            // the drift is substantial: about a metre at the end
  EXPECT_LT(after, before / 5.0);    // stated factor: the loop removes at least 80 % of the RMS error
  EXPECT_EQ(summary.loop_edges, 3);
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  EXPECT_TRUE(optimised[0].isApprox(drifted[0]));  // the first pose is fixed
}

TEST(PoseGraph, OdometryAloneIsAlreadyOptimalAndBadEdgesAreRejected) {
  const std::vector<Eigen::Isometry3d> poses = circle(20);
  const std::vector<Eigen::Isometry3d> same = optimizePoseGraph(poses, odometryEdges(poses));
  EXPECT_LT(rmsPositionError(same, poses), 1e-9);
  EXPECT_THROW(optimizePoseGraph(poses, {{0, 20, Eigen::Isometry3d::Identity(), true}}), InputError);
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_THROW(optimizePoseGraph(poses, {{0, 1, nan, true}}), InputError);
  PoseGraphOptions bad;
  bad.translation_sigma_m = 0.0;
  EXPECT_THROW(optimizePoseGraph(poses, odometryEdges(poses), bad), InputError);
}

}  // namespace
}  // namespace hnav::slam
