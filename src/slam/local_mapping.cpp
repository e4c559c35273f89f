// Local bundle adjustment over the last keyframes (ch. 4.4.2): points merged from the tracker's inlier pairs,
// Ceres over the newest keyframes' poses and every point.

#include "hnav/slam/local_mapping.hpp"

#include <array>
#include <map>
#include <numeric>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "hnav/core/error.hpp"

namespace hnav::slam {
namespace {

// Pixel and virtual-stereo disparity error of a free point in a keyframe whose camera ← world pose (angle-axis,
// translation) is a parameter too.
struct BundleError {
  BundleError(const Eigen::Vector3d& observed, const features::CameraIntrinsics& camera, double baseline_m)
      : u(observed.x()), v(observed.y()), disparity(baseline_m * camera.fx / observed.z()),
        bf(baseline_m * camera.fx), fx(camera.fx), fy(camera.fy), cx(camera.cx), cy(camera.cy) {}

  template <typename T>
  bool operator()(const T* const pose, const T* const point, T* residual) const {
    T p[3];
    ceres::AngleAxisRotatePoint(pose, point, p);
    p[0] += pose[3];
    p[1] += pose[4];
    p[2] += pose[5];
    if (!(p[2] > T(1e-6))) return false;
    residual[0] = T(fx) * p[0] / p[2] + T(cx) - T(u);
    residual[1] = T(fy) * p[1] / p[2] + T(cy) - T(v);
    residual[2] = T(bf) / p[2] - T(disparity);
    return true;
  }

  double u, v, disparity, bf, fx, fy, cx, cy;
};

// Union–find over keyframe keypoints.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

std::array<double, 6> toParameters(const Eigen::Isometry3d& camera_world) {
  std::array<double, 6> out{};
  const Eigen::Matrix3d r = camera_world.linear();
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(r.data()), out.data());
  for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(3 + k)] = camera_world.translation()[k];
  return out;
}

Eigen::Isometry3d fromParameters(const std::array<double, 6>& p) {
  Eigen::Matrix3d r;
  ceres::AngleAxisToRotationMatrix(p.data(), ceres::ColumnMajorAdapter3x3(r.data()));
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r;
  out.translation() = Eigen::Vector3d(p[3], p[4], p[5]);
  return out;
}

}  // namespace

bool LocalMappingOptions::isValid(std::string* why) const {
  if (!(checkRange(every, 1, 1000, "every", why) && checkRange(window, 2, 1000, "window", why) &&
        checkRange(min_observations, 2, 1000, "min_observations", why) &&
        checkRange(huber_px, 0.0, 1e3, "huber_px", why, true) && checkRange(baseline_m, 0.0, 10.0, "baseline_m", why, true) &&
        checkRange(iterations, 1, 1000, "iterations", why))) {
    return false;
  }
  if (window < every) {
    if (why != nullptr) *why = "window must hold at least `every` keyframes";
    return false;
  }
  return true;
}

nlohmann::json LocalAdjustment::toJson() const {
  return {{"keyframes", keyframes}, {"free_keyframes", free_keyframes}, {"points", points},
          {"observations", observations}, {"initial_cost", initial_cost}, {"final_cost", final_cost}};
}

LocalMapper::LocalMapper(const LocalMappingOptions& options) : options_(options) {
  requireValid(options_, "local mapping options");
}

void LocalMapper::add(const FrameFeatures& keyframe, const TrackResult& result) {
  frames_.push_back(keyframe);
  pairs_.push_back(result.inlier_pairs);
  reference_time_.push_back(result.reference_time);
  while (static_cast<int>(frames_.size()) > options_.window) {
    frames_.pop_front();
    pairs_.pop_front();
    reference_time_.pop_front();
  }
  ++since_;
}

LocalAdjustment LocalMapper::adjust(const features::CameraIntrinsics& camera) {
  since_ = 0;
  LocalAdjustment out;
  const std::size_t n = frames_.size();
  out.keyframes = static_cast<int>(n);
  if (n < 2) return out;
  std::map<double, std::size_t> by_time;
  std::vector<int> offset(n + 1, 0);
  for (std::size_t f = 0; f < n; ++f) {
    by_time[frames_[f].time] = f;
    offset[f + 1] = offset[f] + static_cast<int>(frames_[f].keypoints.size());
  }
  // Merge observations of one scene point: every inlier pair joins its two keypoints.
  DisjointSets sets(static_cast<std::size_t>(offset[n]));
  for (std::size_t f = 0; f < n; ++f) {
    const auto ref = by_time.find(reference_time_[f]);
    if (ref == by_time.end() || ref->second == f) continue;
    for (const auto& [a, b] : pairs_[f]) sets.unite(offset[f] + a, offset[ref->second] + b);
  }
  std::vector<std::vector<std::pair<std::size_t, int>>> tracks(static_cast<std::size_t>(offset[n]));  // by root
  for (std::size_t f = 0; f < n; ++f) {
    for (int i = 0; i < offset[f + 1] - offset[f]; ++i) tracks[static_cast<std::size_t>(sets.find(offset[f] + i))].emplace_back(f, i);
  }
  std::vector<std::array<double, 6>> poses;
  for (const FrameFeatures& f : frames_) poses.push_back(toParameters(f.pose.inverse()));
  std::vector<Eigen::Vector3d> points;
  points.reserve(tracks.size());
  ceres::Problem problem;
  for (const auto& observations : tracks) {
    if (observations.size() < 2) continue;
    std::vector<char> seen(n, 0);
    bool ambiguous = false;
    for (const auto& [f, i] : observations) {
      ambiguous = ambiguous || seen[f];
      seen[f] = 1;
    }
    if (ambiguous || static_cast<int>(observations.size()) < options_.min_observations) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& [f, i] : observations) mean += frames_[f].pose * frames_[f].points[static_cast<std::size_t>(i)];
    points.push_back(mean / static_cast<double>(observations.size()));
    for (const auto& [f, i] : observations) {
      const FrameFeatures& frame = frames_[f];
      const Eigen::Vector3d observed(frame.pixels[static_cast<std::size_t>(i)].x(), frame.pixels[static_cast<std::size_t>(i)].y(),
                                     frame.points[static_cast<std::size_t>(i)].z());
      auto* cost = new ceres::AutoDiffCostFunction<BundleError, 3, 6, 3>(new BundleError(observed, camera, options_.baseline_m));
      problem.AddResidualBlock(cost, new ceres::HuberLoss(options_.huber_px), poses[f].data(), points.back().data());
      ++out.observations;
    }
  }
  out.points = static_cast<int>(points.size());
  if (out.points == 0) return out;
  // The newest `every` keyframes move; the older ones of the window hold the frame (the first alone before the
  // window has filled beyond `every`).
  const std::size_t free_from = n > static_cast<std::size_t>(options_.every) ? n - static_cast<std::size_t>(options_.every) : 1;
  for (std::size_t f = 0; f < free_from; ++f) {
    if (problem.HasParameterBlock(poses[f].data())) problem.SetParameterBlockConstant(poses[f].data());
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_SCHUR;
  solver.max_num_iterations = options_.iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  if (!summary.IsSolutionUsable()) return out;
  for (std::size_t f = free_from; f < n; ++f) {
    if (!problem.HasParameterBlock(poses[f].data())) continue;
    frames_[f].pose = fromParameters(poses[f]).inverse();
    ++out.free_keyframes;
  }
  return out;
}

}  // namespace hnav::slam
