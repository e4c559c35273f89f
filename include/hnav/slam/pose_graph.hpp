#pragma once
/// @file
/// The SE(3) pose graph of ch. 4.4.3: camera poses as nodes, relative poses between consecutive tracked frames
/// and verified loop closures as edges; optimised with Ceres (unit quaternion manifold, first pose fixed) so a
/// loop's error is spread along the trajectory.

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace hnav::slam {

/// A relative-pose constraint: measurement ≈ T_from⁻¹ T_to (poses world ← camera).
struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Eigen::Isometry3d measurement = Eigen::Isometry3d::Identity();
  bool loop = false;  ///< a loop closure (else odometry)
};

/// Settings of the optimisation: each edge's residual is (Δt / σ_t, 2 Δq_xyz / σ_r) of the error transform
/// measurement⁻¹ T_from⁻¹ T_to.
struct PoseGraphOptions {
  double translation_sigma_m = 0.01;    ///< σ_t of every edge, metres
  double rotation_sigma_rad = 0.01;     ///< σ_r of every edge, radians
  double loop_sigma_scale = 1.0;        ///< loop edges' σ are these times the odometry's
  int iterations = 100;                 ///< Levenberg–Marquardt iterations at most
  bool isValid(std::string* why) const;
};

/// What the optimisation did.
struct PoseGraphSummary {
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  int loop_edges = 0;
  nlohmann::json toJson() const;
};

/// The poses after optimising the graph (the first `fixed` poses stay where they are: the first alone for one
/// run, every node of a loaded map too when loops close to it). Throws InputError for an edge whose node index
/// is out of range or a non-finite measurement.
std::vector<Eigen::Isometry3d> optimizePoseGraph(const std::vector<Eigen::Isometry3d>& poses,
                                                 const std::vector<PoseGraphEdge>& edges,
                                                 const PoseGraphOptions& options = {},
                                                 PoseGraphSummary* summary = nullptr, std::size_t fixed = 1);

/// Odometry edges between consecutive poses (measurements taken from the poses themselves).
std::vector<PoseGraphEdge> odometryEdges(const std::vector<Eigen::Isometry3d>& poses);

}  // namespace hnav::slam
