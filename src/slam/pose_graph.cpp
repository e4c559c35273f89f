// SE(3) pose-graph optimisation with Ceres: quaternion + translation per node, relative-pose residuals.

#include "hnav/slam/pose_graph.hpp"

#include <ceres/ceres.h>

#include "hnav/core/error.hpp"

namespace hnav::slam {
namespace {

// Residual of one edge: error transform E = M⁻¹ T_a⁻¹ T_b, as (t_E / σ_t, 2 q_E.xyz / σ_r).
struct RelativePoseError {
  Eigen::Quaterniond measured_q;
  Eigen::Vector3d measured_t;
  double inv_sigma_t;
  double inv_sigma_r;

  template <typename T>
  bool operator()(const T* qa_raw, const T* ta_raw, const T* qb_raw, const T* tb_raw, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> qa(qa_raw);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> ta(ta_raw);
    const Eigen::Map<const Eigen::Quaternion<T>> qb(qb_raw);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> tb(tb_raw);
    const Eigen::Quaternion<T> qa_inv = qa.conjugate();
    const Eigen::Quaternion<T> q_ab = qa_inv * qb;                 // T_a⁻¹ T_b
    const Eigen::Matrix<T, 3, 1> t_ab = qa_inv * (tb - ta);
    const Eigen::Quaternion<T> m_inv = measured_q.conjugate().template cast<T>();
    const Eigen::Quaternion<T> q_err = m_inv * q_ab;               // M⁻¹ (T_a⁻¹ T_b)
    const Eigen::Matrix<T, 3, 1> t_err = m_inv * (t_ab - measured_t.template cast<T>());
    for (int k = 0; k < 3; ++k) {
      residual[k] = t_err[k] * T(inv_sigma_t);
      residual[3 + k] = T(2.0) * q_err.vec()[k] * T(inv_sigma_r);
    }
    return true;
  }
};

}  // namespace

bool PoseGraphOptions::isValid(std::string* why) const {
  return checkRange(translation_sigma_m, 0.0, 1e3, "translation_sigma_m", why, true) &&
         checkRange(rotation_sigma_rad, 0.0, 10.0, "rotation_sigma_rad", why, true) &&
         checkRange(loop_sigma_scale, 0.0, 1e3, "loop_sigma_scale", why, true) &&
         checkRange(iterations, 1, 10000, "iterations", why);
}

nlohmann::json PoseGraphSummary::toJson() const {
  return {{"initial_cost", initial_cost}, {"final_cost", final_cost}, {"iterations", iterations}, {"loop_edges", loop_edges}};
}

std::vector<PoseGraphEdge> odometryEdges(const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<PoseGraphEdge> edges;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    edges.push_back({static_cast<int>(i) - 1, static_cast<int>(i), poses[i - 1].inverse() * poses[i], false});
  }
  return edges;
}

std::vector<Eigen::Isometry3d> optimizePoseGraph(const std::vector<Eigen::Isometry3d>& poses,
                                                 const std::vector<PoseGraphEdge>& edges,
                                                 const PoseGraphOptions& options, PoseGraphSummary* summary,
                                                 std::size_t fixed) {
  requireValid(options, "pose graph options");
  const int n = static_cast<int>(poses.size());
  std::vector<Eigen::Quaterniond> q(poses.size());
  std::vector<Eigen::Vector3d> t(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    q[i] = Eigen::Quaterniond(poses[i].linear()).normalized();
    t[i] = poses[i].translation();
  }
  ceres::Problem problem;
  int loops = 0;
  for (const PoseGraphEdge& e : edges) {
    if (e.from < 0 || e.from >= n || e.to < 0 || e.to >= n || e.from == e.to) {
      throw InputError("pose graph", "edge " + std::to_string(e.from) + " → " + std::to_string(e.to) + " names a missing node");
    }
    if (!e.measurement.matrix().allFinite()) throw InputError("pose graph", "edge with a non-finite measurement");
    const double scale = e.loop ? options.loop_sigma_scale : 1.0;
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 6, 4, 3, 4, 3>(new RelativePoseError{
        Eigen::Quaterniond(e.measurement.linear()).normalized(), e.measurement.translation(),
        1.0 / (scale * options.translation_sigma_m), 1.0 / (scale * options.rotation_sigma_rad)});
    const auto a = static_cast<std::size_t>(e.from);
    const auto b = static_cast<std::size_t>(e.to);
    problem.AddResidualBlock(cost, nullptr, q[a].coeffs().data(), t[a].data(), q[b].coeffs().data(), t[b].data());
    loops += e.loop ? 1 : 0;
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!problem.HasParameterBlock(q[i].coeffs().data())) continue;
    problem.SetManifold(q[i].coeffs().data(), new ceres::EigenQuaternionManifold);
  }
  for (std::size_t i = 0; i < std::min(fixed, poses.size()); ++i) {
    if (!problem.HasParameterBlock(q[i].coeffs().data())) continue;
    problem.SetParameterBlockConstant(q[i].coeffs().data());
    problem.SetParameterBlockConstant(t[i].data());
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
                                      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)
                                  ? ceres::SPARSE_NORMAL_CHOLESKY
                                  : ceres::DENSE_QR;
  solver.max_num_iterations = options.iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary result;
  if (problem.NumResidualBlocks() > 0) ceres::Solve(solver, &problem, &result);
  if (summary != nullptr) {
    summary->initial_cost = result.initial_cost;
    summary->final_cost = result.final_cost;
    summary->iterations = static_cast<int>(result.iterations.size());
    summary->loop_edges = loops;
  }
  std::vector<Eigen::Isometry3d> out(poses.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    out[i].linear() = q[i].normalized().toRotationMatrix();
    out[i].translation() = t[i];
  }
  return out;
}

}  // namespace hnav::slam
