// Local mapping over the last keyframes (ch. 4.4.2): points chained from the tracker's inlier pairs and merged
// across non-consecutive keyframes by projection, Ceres over the newest keyframes' poses and every point, then
// redundant keyframes dropped.

#include "hnav/slam/local_mapping.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <numeric>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "hnav/core/error.hpp"
#include "hnav/features/matching.hpp"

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
        checkRange(iterations, 1, 1000, "iterations", why) &&
        checkRange(merge_radius_px, 0.0, 100.0, "merge_radius_px", why, true) &&
        checkRange(merge_depth_m, 0.0, 10.0, "merge_depth_m", why, true) &&
        checkRange(merge_max_bits, 0, 8192, "merge_max_bits", why) &&
        checkRange(cull_fraction, 0.0, 1.0, "cull_fraction", why, true) &&
        checkRange(cull_observers, 1, 1000, "cull_observers", why))) {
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
          {"observations", observations}, {"merged", merged}, {"culled", culled},
          {"initial_cost", initial_cost}, {"final_cost", final_cost}};
}

LocalMapper::LocalMapper(const LocalMappingOptions& options) : options_(options) {
  requireValid(options_, "local mapping options");
}

void LocalMapper::add(const FrameFeatures& keyframe, const TrackResult& result) {
  frames_.push_back({keyframe, result.inlier_pairs, result.reference_time, false, Eigen::Isometry3d::Identity(), 0.0});
  // The window holds `window` kept keyframes; culled ones older than the oldest kept one bridge nothing.
  const auto kept = [this] {
    return std::count_if(frames_.begin(), frames_.end(), [](const WindowKeyframe& k) { return !k.culled; });
  };
  while (kept() > options_.window) frames_.pop_front();
  while (!frames_.empty() && frames_.front().culled) frames_.pop_front();
  ++since_;
}

std::vector<LocalMapper::Track> LocalMapper::buildTracks() const {
  const std::size_t n = frames_.size();
  std::map<double, std::size_t> by_time;
  std::vector<int> offset(n + 1, 0);
  for (std::size_t f = 0; f < n; ++f) {
    by_time[frames_[f].frame.time] = f;
    offset[f + 1] = offset[f] + static_cast<int>(frames_[f].frame.keypoints.size());
  }
  // Every inlier pair joins its two keypoints (culled keyframes included: they chain their neighbours).
  DisjointSets sets(static_cast<std::size_t>(offset[n]));
  for (std::size_t f = 0; f < n; ++f) {
    const auto ref = by_time.find(frames_[f].reference_time);
    if (ref == by_time.end() || ref->second == f) continue;
    for (const auto& [a, b] : frames_[f].pairs) sets.unite(offset[f] + a, offset[ref->second] + b);
  }
  std::vector<Track> by_root(static_cast<std::size_t>(offset[n]));
  for (std::size_t f = 0; f < n; ++f) {
    for (int i = 0; i < offset[f + 1] - offset[f]; ++i) {
      if (frames_[f].frame.has_depth[static_cast<std::size_t>(i)]) {
        by_root[static_cast<std::size_t>(sets.find(offset[f] + i))].emplace_back(f, i);
      }
    }
  }
  // Kept keyframes' observations only; a point seen twice in one keyframe is ambiguous and dropped.
  std::vector<Track> tracks;
  for (Track& t : by_root) {
    if (t.empty()) continue;
    Track kept;
    std::vector<char> seen(n, 0);
    bool ambiguous = false;
    for (const auto& [f, i] : t) {
      ambiguous = ambiguous || seen[f];
      seen[f] = 1;
      if (!frames_[f].culled) kept.emplace_back(f, i);
    }
    if (!ambiguous && !kept.empty()) tracks.push_back(std::move(kept));
  }
  return tracks;
}

int LocalMapper::mergeTracks(std::vector<Track>& tracks, const features::CameraIntrinsics& camera) const {
  const std::size_t n = frames_.size();
  const double cell = std::max(1.0, options_.merge_radius_px);
  const int cols = static_cast<int>(camera.width / cell) + 1, rows = static_cast<int>(camera.height / cell) + 1;
  // Per kept keyframe: its keypoints bucketed by pixel cell, and the track each keypoint belongs to.
  std::vector<std::vector<std::vector<int>>> grid(n);
  std::vector<std::vector<int>> owner(n);
  for (std::size_t f = 0; f < n; ++f) {
    if (frames_[f].culled) continue;
    const FrameFeatures& k = frames_[f].frame;
    grid[f].resize(static_cast<std::size_t>(cols * rows));
    owner[f].assign(k.keypoints.size(), -1);
    for (std::size_t i = 0; i < k.pixels.size(); ++i) {
      const int cx = static_cast<int>(k.pixels[i].x() / cell), cy = static_cast<int>(k.pixels[i].y() / cell);
      if (k.has_depth[i] && cx >= 0 && cy >= 0 && cx < cols && cy < rows) {
        grid[f][static_cast<std::size_t>(cy * cols + cx)].push_back(static_cast<int>(i));
      }
    }
  }
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    for (const auto& [f, i] : tracks[t]) owner[f][static_cast<std::size_t>(i)] = static_cast<int>(t);
  }
  DisjointSets joined(tracks.size());
  std::vector<Track> members = tracks;  // observations of each joined set, by its root
  const double r2 = options_.merge_radius_px * options_.merge_radius_px;
  int merges = 0;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (tracks[t].size() < 2) continue;
    Eigen::Vector3d world = Eigen::Vector3d::Zero();
    for (const auto& [f, i] : tracks[t]) world += frames_[f].frame.pose * frames_[f].frame.points[static_cast<std::size_t>(i)];
    world /= static_cast<double>(tracks[t].size());
    const auto& [rf, ri] = tracks[t].back();
    const std::uint8_t* descriptor = frames_[rf].frame.descriptors.ptr<std::uint8_t>(ri);
    const int bytes = frames_[rf].frame.descriptors.cols;
    for (std::size_t g = 0; g < n; ++g) {
      if (frames_[g].culled) continue;
      const auto root = static_cast<std::size_t>(joined.find(static_cast<int>(t)));
      const Track& mine = members[root];
      if (std::any_of(mine.begin(), mine.end(), [g](const auto& o) { return o.first == g; })) continue;
      const FrameFeatures& k = frames_[g].frame;
      const Eigen::Vector3d p = k.pose.inverse() * world;
      if (p.z() <= 1e-6) continue;
      const Eigen::Vector2d u(camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy);
      const int cx = static_cast<int>(std::floor(u.x() / cell)), cy = static_cast<int>(std::floor(u.y() / cell));
      int best = -1, best_bits = options_.merge_max_bits + 1;
      for (int y = cy - 1; y <= cy + 1; ++y) {
        for (int x = cx - 1; x <= cx + 1; ++x) {
          if (x < 0 || y < 0 || x >= cols || y >= rows) continue;
          for (const int j : grid[g][static_cast<std::size_t>(y * cols + x)]) {
            const auto sj = static_cast<std::size_t>(j);
            if ((k.pixels[sj] - u).squaredNorm() > r2 || std::abs(k.points[sj].z() - p.z()) > options_.merge_depth_m) continue;
            const int bits = features::hammingDistance(descriptor, k.descriptors.ptr<std::uint8_t>(j), bytes);
            if (bits < best_bits) {
              best_bits = bits;
              best = j;
            }
          }
        }
      }
      if (best < 0) continue;
      const int other = owner[g][static_cast<std::size_t>(best)];
      if (other < 0) continue;
      const auto other_root = static_cast<std::size_t>(joined.find(other));
      if (other_root == root) continue;
      // Never two observations in one keyframe: the two sets must see disjoint keyframes.
      const Track& theirs = members[other_root];
      const bool overlap = std::any_of(theirs.begin(), theirs.end(), [&mine](const auto& o) {
        return std::any_of(mine.begin(), mine.end(), [&o](const auto& m) { return m.first == o.first; });
      });
      if (overlap) continue;
      joined.unite(static_cast<int>(other_root), static_cast<int>(root));
      members[root].insert(members[root].end(), theirs.begin(), theirs.end());
      members[other_root].clear();
      ++merges;
    }
  }
  std::vector<Track> out;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (joined.find(static_cast<int>(t)) == static_cast<int>(t)) out.push_back(std::move(members[t]));
  }
  tracks = std::move(out);
  return merges;
}

int LocalMapper::cullRedundant(std::vector<Track>& tracks, std::size_t free_from) {
  const std::size_t n = frames_.size();
  // Observers (kept keyframes) of each point, and the points of each keyframe.
  std::vector<int> observers(tracks.size());
  std::vector<std::vector<std::size_t>> points_of(n);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    observers[t] = static_cast<int>(tracks[t].size());
    if (observers[t] < options_.min_observations) continue;
    for (const auto& [f, i] : tracks[t]) points_of[f].push_back(t);
  }
  std::size_t newest = n;
  for (std::size_t f = n; f-- > 0;) {
    if (!frames_[f].culled) {
      newest = f;
      break;
    }
  }
  int culled = 0;
  std::size_t anchor = n;  // the kept keyframe before the one looked at
  for (std::size_t f = 0; f < n; ++f) {
    WindowKeyframe& k = frames_[f];
    if (k.culled) continue;
    if (f < free_from || f == newest || points_of[f].empty() || anchor == n) {
      anchor = f;
      continue;
    }
    const auto seen = std::count_if(points_of[f].begin(), points_of[f].end(), [&](std::size_t t) {
      return observers[t] - 1 >= options_.cull_observers;
    });
    if (static_cast<double>(seen) < options_.cull_fraction * static_cast<double>(points_of[f].size())) {
      anchor = f;
      continue;
    }
    k.culled = true;
    k.anchor_time = frames_[anchor].frame.time;
    k.from_anchor = frames_[anchor].frame.pose.inverse() * k.frame.pose;
    culled_times_.push_back(k.frame.time);
    for (const std::size_t t : points_of[f]) --observers[t];
    for (Track& t : tracks) std::erase_if(t, [f](const auto& o) { return o.first == f; });
    ++culled;
  }
  return culled;
}

LocalAdjustment LocalMapper::adjust(const features::CameraIntrinsics& camera) {
  since_ = 0;
  points_.clear();
  LocalAdjustment out;
  const std::size_t n = frames_.size();
  std::vector<std::size_t> kept;
  for (std::size_t f = 0; f < n; ++f) {
    if (!frames_[f].culled) kept.push_back(f);
  }
  out.keyframes = static_cast<int>(kept.size());
  if (kept.size() < 2) return out;
  std::vector<Track> tracks = buildTracks();
  if (options_.merge) out.merged = mergeTracks(tracks, camera);
  std::vector<std::array<double, 6>> poses;
  for (const WindowKeyframe& k : frames_) poses.push_back(toParameters(k.frame.pose.inverse()));
  std::vector<Eigen::Vector3d> positions(tracks.size(), Eigen::Vector3d::Zero());
  ceres::Problem problem;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (static_cast<int>(tracks[t].size()) < options_.min_observations) continue;
    for (const auto& [f, i] : tracks[t]) positions[t] += frames_[f].frame.pose * frames_[f].frame.points[static_cast<std::size_t>(i)];
    positions[t] /= static_cast<double>(tracks[t].size());
    ++out.points;
    for (const auto& [f, i] : tracks[t]) {
      const FrameFeatures& frame = frames_[f].frame;
      const auto si = static_cast<std::size_t>(i);
      const Eigen::Vector3d observed(frame.pixels[si].x(), frame.pixels[si].y(), frame.points[si].z());
      auto* cost = new ceres::AutoDiffCostFunction<BundleError, 3, 6, 3>(new BundleError(observed, camera, options_.baseline_m));
      problem.AddResidualBlock(cost, new ceres::HuberLoss(options_.huber_px), poses[f].data(), positions[t].data());
      ++out.observations;
    }
  }
  if (out.points == 0) return out;
  // The newest `every` kept keyframes move; the older ones of the window hold the frame (the first alone before
  // the window has filled beyond `every`).
  const std::size_t every = static_cast<std::size_t>(options_.every);
  const std::size_t free_from = kept.size() > every ? kept[kept.size() - every] : kept[1];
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
    if (frames_[f].culled || !problem.HasParameterBlock(poses[f].data())) continue;
    frames_[f].frame.pose = fromParameters(poses[f]).inverse();
    ++out.free_keyframes;
  }
  if (options_.cull) out.culled = cullRedundant(tracks, free_from);
  // Culled keyframes follow their anchors rigidly.
  std::map<double, const FrameFeatures*> by_time;
  for (const WindowKeyframe& k : frames_) by_time[k.frame.time] = &k.frame;
  for (WindowKeyframe& k : frames_) {
    const auto anchor = by_time.find(k.anchor_time);
    if (k.culled && anchor != by_time.end()) k.frame.pose = anchor->second->pose * k.from_anchor;
  }
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (static_cast<int>(tracks[t].size()) < options_.min_observations) continue;
    LocalPoint p{positions[t], {}};
    for (const auto& [f, i] : tracks[t]) p.observations.emplace_back(frames_[f].frame.time, i);
    points_.push_back(std::move(p));
  }
  return out;
}

}  // namespace hnav::slam
