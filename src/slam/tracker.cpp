// Frame-to-frame RGB-D tracking (ch. 4.4.1): brute-force filtered matching or constant-velocity window matching,
// RANSAC on 3D points, Ceres reprojection refinement, a history of good frames to fall back on.

#include "hnav/slam/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "hnav/core/error.hpp"

namespace hnav::slam {
namespace {

using features::CameraIntrinsics;

// Reprojection residual of one fixed reference point in the current frame, as ORB-SLAM2's RGB-D pose
// optimisation: the pixel (u, v) and the virtual stereo disparity b·fx / z (pixels) of the measured depth, so
// the depth of a match constrains the pose as well. Parameters: angle-axis, translation of current ← reference.
struct ReprojectionError {
  ReprojectionError(const Eigen::Vector3d& point, const Eigen::Vector3d& observed, const CameraIntrinsics& camera,
                    double baseline_m)
      : x(point), u(observed.head<2>()), disparity(baseline_m * camera.fx / observed.z()), bf(baseline_m * camera.fx),
        fx(camera.fx), fy(camera.fy), cx(camera.cx), cy(camera.cy) {}

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    const T point[3] = {T(x.x()), T(x.y()), T(x.z())};
    T p[3];
    ceres::AngleAxisRotatePoint(pose, point, p);
    p[0] += pose[3];
    p[1] += pose[4];
    p[2] += pose[5];
    if (!(p[2] > T(1e-6))) return false;  // behind the camera: this step is rejected
    residual[0] = T(fx) * p[0] / p[2] + T(cx) - T(u.x());
    residual[1] = T(fy) * p[1] / p[2] + T(cy) - T(u.y());
    residual[2] = T(bf) / p[2] - T(disparity);
    return true;
  }

  Eigen::Vector3d x;
  Eigen::Vector2d u;
  double disparity, bf, fx, fy, cx, cy;
};

// The reference keypoint whose projection lands within the window of a current keypoint with the smallest
// Hamming distance (ratio test against the second smallest) — ORB-SLAM's search by projection.
std::vector<cv::DMatch> matchInWindows(const FrameFeatures& current, const FrameFeatures& reference,
                                       const Eigen::Isometry3d& cur_ref, const CameraIntrinsics& camera,
                                       const TrackerOptions& options) {
  const double r2 = options.window_px * options.window_px;
  const int bytes = current.descriptors.cols;
  std::vector<Eigen::Vector2d> projected(reference.points.size());
  std::vector<char> visible(reference.points.size(), 0);
  for (std::size_t j = 0; j < reference.points.size(); ++j) {
    if (!reference.has_depth[j]) continue;
    const Eigen::Vector3d p = cur_ref * reference.points[j];
    if (p.z() <= 1e-6) continue;
    projected[j] = {camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy};
    visible[j] = 1;
  }
  std::vector<cv::DMatch> out;
  std::vector<int> taken(reference.points.size(), -1);
  for (std::size_t i = 0; i < current.pixels.size(); ++i) {
    if (!current.has_depth[i]) continue;
    int best = -1, best_d = std::numeric_limits<int>::max(), second_d = std::numeric_limits<int>::max();
    for (std::size_t j = 0; j < projected.size(); ++j) {
      if (!visible[j] || (projected[j] - current.pixels[i]).squaredNorm() > r2) continue;
      const int d = features::hammingDistance(current.descriptors.ptr<std::uint8_t>(static_cast<int>(i)),
                                              reference.descriptors.ptr<std::uint8_t>(static_cast<int>(j)), bytes);
      if (d < best_d) {
        second_d = best_d;
        best_d = d;
        best = static_cast<int>(j);
      } else if (d < second_d) {
        second_d = d;
      }
    }
    if (best < 0) continue;
    if (second_d != std::numeric_limits<int>::max() && !(best_d < options.matching.ratio * second_d)) continue;
    if (taken[static_cast<std::size_t>(best)] >= 0) continue;  // one current keypoint per reference keypoint
    taken[static_cast<std::size_t>(best)] = static_cast<int>(i);
    out.emplace_back(static_cast<int>(i), best, static_cast<float>(best_d));
  }
  return out;
}

}  // namespace

MotionModel parseMotionModel(std::string_view name, const std::string& source) {
  if (name == "none") return MotionModel::kNone;
  if (name == "constant") return MotionModel::kConstant;
  throw InputError(source, "unknown motion model '" + std::string(name) + "' (none, constant)");
}

std::string motionModelName(MotionModel model) { return model == MotionModel::kNone ? "none" : "constant"; }

bool TrackerOptions::isValid(std::string* why) const {
  if (!detector.isValid(why) || !matching.isValid(why) || !ransac.isValid(why)) return false;
  return checkRange(min_inliers, 3, 1e6, "min_inliers", why) && checkRange(history, 1, 100, "history", why) &&
         checkRange(max_depth_m, 0.0, 1e3, "max_depth_m", why, true) &&
         checkRange(huber_px, 0.0, 1e3, "huber_px", why, true) &&
         checkRange(baseline_m, 0.0, 10.0, "baseline_m", why, true) &&
         checkRange(local_map_frames, 1, 100, "local_map_frames", why) &&
         checkRange(keyframe_min_inliers, 0, 1e6, "keyframe_min_inliers", why) &&
         checkRange(refine_iterations, 1, 1000, "refine_iterations", why) &&
         checkRange(window_px, 0.0, 1e4, "window_px", why, true) &&
         checkRange(motion_gate_m, 0.0, 1e3, "motion_gate_m", why, true) &&
         checkRange(motion_gate_deg, 0.0, 180.0, "motion_gate_deg", why, true) &&
         checkRange(motion_min_inlier_share, 0.0, 1.0, "motion_min_inlier_share", why);
}

Eigen::Isometry3d refinePose(const std::vector<Eigen::Vector3d>& reference_points,
                             const std::vector<Eigen::Vector3d>& observations, const CameraIntrinsics& camera,
                             const Eigen::Isometry3d& initial, double huber_px, int iterations, double baseline_m) {
  if (reference_points.size() != observations.size()) throw std::logic_error("refinePose: different counts");
  if (reference_points.size() < 3) return initial;
  for (const Eigen::Vector3d& o : observations) {
    if (!(o.z() > 0.0)) throw std::logic_error("refinePose: observation without depth");
  }
  double pose[6];
  const Eigen::Matrix3d rotation = initial.linear();
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(rotation.data()), pose);
  for (int k = 0; k < 3; ++k) pose[3 + k] = initial.translation()[k];
  ceres::Problem problem;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    auto* cost = new ceres::AutoDiffCostFunction<ReprojectionError, 3, 6>(
        new ReprojectionError(reference_points[i], observations[i], camera, baseline_m));
    problem.AddResidualBlock(cost, new ceres::HuberLoss(huber_px), pose);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) return initial;
  Eigen::Matrix3d refined;
  ceres::AngleAxisToRotationMatrix(pose, ceres::ColumnMajorAdapter3x3(refined.data()));
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = refined;
  out.translation() = Eigen::Vector3d(pose[3], pose[4], pose[5]);
  return out;
}

MatchedPoints matchedPoints(const FrameFeatures& query, const FrameFeatures& train,
                            const std::vector<cv::DMatch>& matches) {
  MatchedPoints out;
  for (const cv::DMatch& m : matches) {
    const auto q = static_cast<std::size_t>(m.queryIdx), t = static_cast<std::size_t>(m.trainIdx);
    if (!query.has_depth[q] || !train.has_depth[t]) continue;
    out.query.push_back(query.points[q]);
    out.train.push_back(train.points[t]);
    out.query_observations.emplace_back(query.pixels[q].x(), query.pixels[q].y(), query.points[q].z());
  }
  return out;
}

FrameFeatures extractFeatures(const features::RgbdFrame& frame, double time, const features::Descriptor& descriptor,
                              const TrackerOptions& options) {
  features::RgbdFrame clipped = frame;
  clipped.depth_m = frame.depth_m.clone();
  clipped.depth_m.setTo(0.0f, frame.depth_m > static_cast<float>(options.max_depth_m));
  FrameFeatures out;
  out.time = time;
  out.keypoints = features::detectKeypoints(clipped, options.detector);
  out.descriptors = descriptor.compute(clipped, out.keypoints);
  std::vector<cv::Point2f> raw;
  for (const cv::KeyPoint& k : out.keypoints) raw.push_back(k.pt);
  const std::vector<cv::Point2f> ideal = features::undistortPixels(clipped.camera, raw);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const int x = static_cast<int>(std::lround(raw[i].x)), y = static_cast<int>(std::lround(raw[i].y));
    float z = 0.0f;
    if (x >= 0 && y >= 0 && x < clipped.width() && y < clipped.height()) z = clipped.depth_m.at<float>(y, x);
    out.pixels.emplace_back(ideal[i].x, ideal[i].y);
    out.has_depth.push_back(z > 0.0f ? 1 : 0);
    out.points.push_back(clipped.camera.backProject(ideal[i].x, ideal[i].y, z));
  }
  return out;
}

nlohmann::json TrackResult::toJson() const {
  nlohmann::json out = {{"tracked", tracked}, {"keypoints", keypoints}, {"matches", matches}, {"inliers", inliers}};
  if (tracked) {
    out["reference_age"] = reference_age;
    out["predicted"] = predicted;
    out["rms_m"] = rms_m;
    out["local_map_points"] = local_map_points;
    out["keyframe_reference"] = keyframe_reference;
  } else {
    out["reason"] = reason;
  }
  if (prediction_error_m >= 0.0) {
    out["prediction_error_m"] = prediction_error_m;
    out["prediction_error_deg"] = prediction_error_deg;
    out["prediction_rejected"] = prediction_rejected;
  }
  return out;
}

RgbdTracker::RgbdTracker(std::shared_ptr<const features::Descriptor> descriptor, const TrackerOptions& options)
    : descriptor_(std::move(descriptor)), options_(options) {
  requireValid(options_, "tracker options");
  if (descriptor_ == nullptr || descriptor_->norm() != features::DescriptorNorm::kHamming) {
    throw InputError("--descriptor", "tracking needs a binary descriptor compared by Hamming distance (ours, orb)");
  }
}

TrackResult RgbdTracker::trackAgainst(const FrameFeatures& current, const FrameFeatures& reference,
                                      const Eigen::Isometry3d* predicted_cur_ref) const {
  TrackResult result;
  std::vector<cv::DMatch> matches;
  if (predicted_cur_ref != nullptr) {
    matches = matchInWindows(current, reference, *predicted_cur_ref, camera_, options_);
  } else if (!current.descriptors.empty() && !reference.descriptors.empty()) {
    matches = features::matchDescriptors(current.descriptors, reference.descriptors, options_.matching);
  }
  const MatchedPoints matched = matchedPoints(current, reference, matches);
  std::vector<std::pair<int, int>> pairs;  // matched's order: the matches with depth at both ends
  for (const cv::DMatch& m : matches) {
    const auto q = static_cast<std::size_t>(m.queryIdx), t = static_cast<std::size_t>(m.trainIdx);
    if (current.has_depth[q] && reference.has_depth[t]) pairs.emplace_back(m.queryIdx, m.trainIdx);
  }
  const std::vector<Eigen::Vector3d>& cur_points = matched.query;
  const std::vector<Eigen::Vector3d>& ref_points = matched.train;
  const std::vector<Eigen::Vector3d>& cur_observations = matched.query_observations;
  result.matches = static_cast<int>(cur_points.size());
  if (result.matches < options_.min_inliers) {
    result.reason = std::to_string(result.matches) + " matches with depth, fewer than " +
                    std::to_string(options_.min_inliers);
    return result;
  }
  features::RansacOptions ransac = options_.ransac;
  ransac.min_inliers = options_.min_inliers;
  // RANSAC on the reference points mapped into the current frame: transform = current ← reference.
  const features::RansacSummary fit = features::ransacRigid(ref_points, cur_points, ransac);
  result.inliers = static_cast<int>(fit.inliers.size());
  if (!fit.success) {
    result.reason = "RANSAC found " + std::to_string(result.inliers) + " inliers among " +
                    std::to_string(result.matches) + " matches, fewer than " + std::to_string(options_.min_inliers);
    return result;
  }
  Eigen::Isometry3d cur_ref = fit.transform;
  if (options_.refine) {
    std::vector<Eigen::Vector3d> points, observations;
    for (const int i : fit.inliers) {
      points.push_back(ref_points[static_cast<std::size_t>(i)]);
      observations.push_back(cur_observations[static_cast<std::size_t>(i)]);
    }
    cur_ref = refinePose(points, observations, camera_, cur_ref, options_.huber_px, options_.refine_iterations,
                         options_.baseline_m);
  }
  result.tracked = true;
  result.rms_m = fit.rms_m;
  result.reference_time = reference.time;
  for (const int i : fit.inliers) result.inlier_pairs.push_back(pairs[static_cast<std::size_t>(i)]);
  result.pose = reference.pose * cur_ref.inverse();
  return result;
}

TrackResult RgbdTracker::trackPredicted(const FrameFeatures& current, std::string& reasons) const {
  const FrameFeatures& reference = history_.front();
  const Eigen::Isometry3d predicted_world_cur = reference.pose * velocity_;
  const Eigen::Isometry3d predicted_cur_ref = predicted_world_cur.inverse() * reference.pose;
  TrackResult result = trackAgainst(current, reference, &predicted_cur_ref);
  if (!result.tracked) {
    reasons += "motion model: " + result.reason + "; ";
    return result;
  }
  result.predicted = true;
  result.reference_age = 0;
  // The step the windows gave against the step predicted (the last tracked motion).
  const Eigen::Isometry3d deviation = predicted_world_cur.inverse() * result.pose;
  result.prediction_error_m = deviation.translation().norm();
  result.prediction_error_deg = Eigen::AngleAxisd(deviation.linear()).angle() * 180.0 / M_PI;
  const bool agrees = result.prediction_error_m <= options_.motion_gate_m &&
                      result.prediction_error_deg <= options_.motion_gate_deg;
  const bool enough = static_cast<double>(result.inliers) >= options_.motion_min_inlier_share * last_inliers_;
  if (agrees && enough) return result;
  char why[160];
  std::snprintf(why, sizeof why, "motion model: %s (%.3f m, %.2f deg from the prediction; %d inliers, last %d); ",
                agrees ? "inliers collapsed" : "disagrees with the last motion", result.prediction_error_m,
                result.prediction_error_deg, result.inliers, last_inliers_);
  reasons += why;
  TrackResult rejected;
  rejected.prediction_error_m = result.prediction_error_m;
  rejected.prediction_error_deg = result.prediction_error_deg;
  rejected.prediction_rejected = true;
  return rejected;
}

int RgbdTracker::refineOnLocalMap(const FrameFeatures& current, TrackResult& result) const {
  // Points of every kept frame that match the current frame and agree with its tracked pose, in world
  // coordinates; the current pose is then refined on all of them at once.
  const Eigen::Isometry3d cur_world = result.pose.inverse();
  const double gate = options_.ransac.inlier_threshold_m;
  std::vector<Eigen::Vector3d> points, observations;
  const std::size_t frames = std::min(history_.size(), static_cast<std::size_t>(options_.local_map_frames));
  for (std::size_t h = 0; h < frames; ++h) {
    const FrameFeatures& other = history_[h];
    if (other.descriptors.empty() || current.descriptors.empty()) continue;
    for (const cv::DMatch& m : features::matchDescriptors(current.descriptors, other.descriptors, options_.matching)) {
      const auto q = static_cast<std::size_t>(m.queryIdx), t = static_cast<std::size_t>(m.trainIdx);
      if (!current.has_depth[q] || !other.has_depth[t]) continue;
      const Eigen::Vector3d world = other.pose * other.points[t];
      if ((cur_world * world - current.points[q]).norm() > gate) continue;
      points.push_back(world);
      observations.emplace_back(current.pixels[q].x(), current.pixels[q].y(), current.points[q].z());
    }
  }
  if (static_cast<int>(points.size()) < options_.min_inliers) return static_cast<int>(points.size());
  result.pose = refinePose(points, observations, camera_, cur_world, options_.huber_px, options_.refine_iterations,
                           options_.baseline_m)
                    .inverse();
  return static_cast<int>(points.size());
}

void RgbdTracker::correctPoses(const std::function<std::optional<Eigen::Isometry3d>(double time)>& corrected) {
  for (FrameFeatures& f : history_) {
    if (const auto pose = corrected(f.time)) f.pose = *pose;
  }
  if (keyframe_) {
    if (const auto pose = corrected(keyframe_->time)) keyframe_->pose = *pose;
  }
}

void RgbdTracker::setStartPose(const Eigen::Isometry3d& world_camera) {
  if (!history_.empty()) throw std::logic_error("RgbdTracker::setStartPose after the first tracked frame");
  start_pose_ = world_camera;
}

void RgbdTracker::restart(const Eigen::Isometry3d& world_camera) {
  history_.clear();
  keyframe_.reset();
  has_velocity_ = false;
  last_inliers_ = 0;
  skipped_ = 0;
  start_pose_ = world_camera;
}

TrackResult RgbdTracker::track(const features::RgbdFrame& frame, double time) {
  camera_ = frame.camera;
  FrameFeatures current = extractFeatures(frame, time, *descriptor_, options_);
  const int keypoints = static_cast<int>(current.keypoints.size());
  TrackResult result;
  if (history_.empty()) {
    if (keypoints < options_.min_inliers) {
      result.keypoints = keypoints;
      result.reason = "first frame: " + std::to_string(keypoints) + " described keypoints, too few to start";
      return result;
    }
    result.tracked = true;
    result.reference_age = 0;
    result.keypoints = keypoints;
    result.pose = start_pose_;
    current.pose = start_pose_;
    if (options_.keyframe_min_inliers > 0) keyframe_ = current;
    history_.push_front(std::move(current));
    return result;
  }
  std::string reasons;
  const bool consecutive = skipped_ == 0;
  bool from_keyframe = false;
  if (options_.keyframe_min_inliers > 0 && keyframe_) {
    result = trackAgainst(current, *keyframe_, nullptr);
    from_keyframe = result.tracked && result.inliers >= options_.keyframe_min_inliers;
    if (from_keyframe) {
      result.keyframe_reference = true;
      result.reference_age = 0;
    }
  }
  TrackResult gated;  // what the motion model's gate said, kept in the result whatever decides the frame
  for (std::size_t age = 0; age < history_.size() && !from_keyframe; ++age) {
    const FrameFeatures& reference = history_[age];
    if (age == 0 && options_.motion_model == MotionModel::kConstant && has_velocity_ && consecutive) {
      gated = trackPredicted(current, reasons);
      if (gated.tracked) {
        result = gated;
        break;
      }
    }
    result = trackAgainst(current, reference, nullptr);
    if (result.tracked) {
      result.reference_age = static_cast<int>(age);
      break;
    }
    reasons += "frame -" + std::to_string(age + 1) + ": " + result.reason + "; ";
  }
  result.prediction_error_m = gated.prediction_error_m;
  result.prediction_error_deg = gated.prediction_error_deg;
  result.prediction_rejected = gated.prediction_rejected;
  result.keypoints = keypoints;
  if (!result.tracked) {
    result.reason = reasons.substr(0, reasons.size() - 2);
    ++skipped_;
    return result;
  }
  if (options_.refine && options_.local_map_frames > 1) result.local_map_points = refineOnLocalMap(current, result);
  current.pose = result.pose;
  if (options_.keyframe_min_inliers > 0 && !from_keyframe) keyframe_ = current;  // the reference keyframe moves on
  // The velocity is one frame's motion only when no frame was skipped in between.
  velocity_ = history_.front().pose.inverse() * current.pose;
  has_velocity_ = consecutive;
  last_inliers_ = result.inliers;
  skipped_ = 0;
  history_.push_front(std::move(current));
  while (history_.size() > static_cast<std::size_t>(options_.history)) history_.pop_back();
  return result;
}

}  // namespace hnav::slam
