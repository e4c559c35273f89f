// The TUM RGB-D benchmark's association, ATE and RPE, following associate.py, evaluate_ate.py and
// evaluate_rpe.py step by step (including their tie-breaking), so the numbers agree with the official tools.

#include "hnav/slam/tum_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <tuple>

#include <Eigen/SVD>

#include "hnav/core/error.hpp"

namespace hnav::slam {
namespace {

std::vector<double> stampsOf(const std::vector<StampedPose>& poses) {
  std::vector<double> out;
  out.reserve(poses.size());
  for (const StampedPose& p : poses) out.push_back(p.time);
  return out;
}

void requireSorted(const std::vector<double>& stamps, const char* what) {
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    if (!(stamps[i] > stamps[i - 1])) {
      throw std::logic_error(std::string(what) + " timestamps must be sorted without repeats");
    }
  }
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> associateTimestamps(const std::vector<double>& first,
                                                                     const std::vector<double>& second,
                                                                     double offset, double max_difference) {
  requireSorted(first, "first");
  requireSorted(second, "second");
  // Candidates (difference, a, b); a window on the sorted second list keeps this near-linear, the exact test is
  // the script's |a − (b + offset)| < max_difference.
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  const double slack = 2.0 * max_difference + 1e-9 * (1.0 + std::abs(offset));
  for (std::size_t i = 0; i < first.size(); ++i) {
    const double a = first[i];
    auto j = static_cast<std::size_t>(std::lower_bound(second.begin(), second.end(), a - offset - slack) - second.begin());
    for (; j < second.size() && second[j] <= a - offset + slack; ++j) {
      const double difference = std::abs(a - (second[j] + offset));
      if (difference < max_difference) candidates.emplace_back(difference, i, j);
    }
  }
  // Indices order like the timestamps (both lists are sorted), so this is the script's tuple sort.
  std::sort(candidates.begin(), candidates.end());
  std::vector<char> used_first(first.size(), 0), used_second(second.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const auto& [difference, i, j] : candidates) {
    if (used_first[i] || used_second[j]) continue;
    used_first[i] = used_second[j] = 1;
    matches.emplace_back(i, j);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

nlohmann::json ErrorStatistics::toJson() const {
  return {{"count", count}, {"rmse", rmse}, {"mean", mean}, {"median", median},
          {"std", std},     {"min", min},   {"max", max}};
}

ErrorStatistics errorStatistics(std::vector<double> values) {
  ErrorStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  const double n = static_cast<double>(values.size());
  double sum = 0.0, squares = 0.0;
  for (const double v : values) {
    sum += v;
    squares += v * v;
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(squares / n);
  double centred = 0.0;
  for (const double v : values) centred += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(centred / n);
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  s.median = median(std::move(values));
  return s;
}

bool AteOptions::isValid(std::string* why) const {
  return checkRange(max_difference, 0.0, 1.0, "max_difference", why, true) &&
         checkRange(offset, -1e6, 1e6, "offset", why) && checkRange(scale, 0.0, 1e6, "scale", why, true);
}

Eigen::Isometry3d alignRigid(const std::vector<Eigen::Vector3d>& model, const std::vector<Eigen::Vector3d>& data,
                             const std::string& source) {
  if (model.size() != data.size()) throw InputError(source, "different numbers of points to align");
  if (model.size() < 3) throw InputError(source, "at least 3 point pairs are needed for an alignment");
  Eigen::Vector3d model_mean = Eigen::Vector3d::Zero(), data_mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.size(); ++i) {
    model_mean += model[i];
    data_mean += data[i];
  }
  model_mean /= static_cast<double>(model.size());
  data_mean /= static_cast<double>(data.size());
  Eigen::Matrix3d w = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < model.size(); ++i) w += (model[i] - model_mean) * (data[i] - data_mean).transpose();
  // svd(Wᵀ) = U·diag(d)·Vh; R = U·S·Vh with S flipping the last axis when U·Vh would be a reflection.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(w.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d vh = svd.matrixV().transpose();
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  if (u.determinant() * vh.determinant() < 0.0) s(2, 2) = -1.0;
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = u * s * vh;
  out.translation() = data_mean - out.linear() * model_mean;
  return out;
}

nlohmann::json AteResult::toJson() const {
  const Eigen::Quaterniond q(alignment.linear());
  const Eigen::Vector3d t = alignment.translation();
  return {{"compared_pose_pairs", pairs.size()},
          {"translation_m", translation.toJson()},
          {"alignment", {{"translation", {t.x(), t.y(), t.z()}}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}}}};
}

AteResult computeAte(const std::vector<StampedPose>& groundtruth, const std::vector<StampedPose>& estimate,
                     const AteOptions& options, const std::string& estimate_source) {
  requireValid(options, "ATE options");
  const auto matches =
      associateTimestamps(stampsOf(groundtruth), stampsOf(estimate), options.offset, options.max_difference);
  if (matches.size() < 3) {
    throw InputError(estimate_source, std::to_string(matches.size()) +
                                          " poses associate with the ground truth within the time difference; at "
                                          "least 3 are needed (are these the right files?)");
  }
  std::vector<Eigen::Vector3d> model, data;
  for (const auto& [g, e] : matches) {
    data.push_back(groundtruth[g].pose.translation());
    model.push_back(options.scale * estimate[e].pose.translation());
  }
  AteResult result;
  result.alignment = alignRigid(model, data, estimate_source);
  std::vector<double> errors;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    AtePair pair;
    pair.time_groundtruth = groundtruth[matches[k].first].time;
    pair.time_estimate = estimate[matches[k].second].time;
    pair.groundtruth = data[k];
    pair.estimate_aligned = result.alignment * model[k];
    pair.error = (pair.estimate_aligned - pair.groundtruth).norm();
    errors.push_back(pair.error);
    result.pairs.push_back(pair);
  }
  result.translation = errorStatistics(std::move(errors));
  return result;
}

bool RpeOptions::isValid(std::string* why) const {
  return checkRange(delta, 0.0, 1e6, "delta", why, true) && checkRange(offset, -1e6, 1e6, "offset", why) &&
         checkRange(scale, 0.0, 1e6, "scale", why, true);
}

nlohmann::json RpeResult::toJson() const {
  return {{"compared_pose_pairs", pairs.size()},
          {"translation_m", translation.toJson()},
          {"rotation_deg", rotation_deg.toJson()}};
}

std::size_t findClosestIndex(const std::vector<double>& sorted, double t) {
  std::size_t beginning = 0, end = sorted.size(), best = 0;
  double difference = std::abs(sorted.front() - t);
  while (beginning < end) {
    const std::size_t middle = (end + beginning) / 2;
    if (std::abs(sorted[middle] - t) < difference) {
      difference = std::abs(sorted[middle] - t);
      best = middle;
    }
    if (t == sorted[middle]) return middle;
    if (sorted[middle] > t) {
      end = middle;
    } else {
      beginning = middle + 1;
    }
  }
  return best;
}

namespace {

// The script's overlap check: distinct estimate stamps reached by estimate → nearest ground truth → nearest estimate.
std::size_t overlap(const std::vector<double>& gt, const std::vector<double>& est, double offset) {
  std::set<std::size_t> reached;
  for (const double t : est) reached.insert(findClosestIndex(est, gt[findClosestIndex(gt, t + offset)] - offset));
  return reached.size();
}

}  // namespace

RpeResult computeRpe(const std::vector<StampedPose>& groundtruth, const std::vector<StampedPose>& estimate,
                     const RpeOptions& options, const std::string& estimate_source) {
  requireValid(options, "RPE options");
  const std::vector<double> stamps_gt = stampsOf(groundtruth), stamps_est = stampsOf(estimate);
  requireSorted(stamps_gt, "ground-truth");
  requireSorted(stamps_est, "estimate");
  if (stamps_gt.size() < 2 || overlap(stamps_gt, stamps_est, options.offset) < 2) {
    throw InputError(estimate_source, "too little overlap in time with the ground truth (are these the right files?)");
  }
  std::vector<double> index(stamps_est.size());
  if (options.unit == RpeUnit::kSeconds) {
    index = stamps_est;
  } else {
    std::iota(index.begin(), index.end(), 0.0);
  }
  std::vector<double> intervals;
  for (std::size_t i = 1; i < stamps_gt.size(); ++i) intervals.push_back(stamps_gt[i] - stamps_gt[i - 1]);
  const double max_gap = 2.0 * median(intervals);
  RpeResult result;
  std::vector<double> translations, rotations_deg;
  const std::size_t last = stamps_est.size() - 1;
  for (std::size_t i = 0; i < stamps_est.size(); ++i) {
    const std::size_t j = findClosestIndex(index, index[i] + options.delta);
    if (j == last) continue;  // the script never pairs with the last pose
    const std::size_t g0 = findClosestIndex(stamps_gt, stamps_est[i] + options.offset);
    const std::size_t g1 = findClosestIndex(stamps_gt, stamps_est[j] + options.offset);
    if (std::abs(stamps_gt[g0] - (stamps_est[i] + options.offset)) > max_gap ||
        std::abs(stamps_gt[g1] - (stamps_est[j] + options.offset)) > max_gap) {
      continue;
    }
    // The script's ominus(scale(ominus(E1, E0)), ominus(G1, G0)) with ominus(a, b) = a⁻¹·b.
    Eigen::Isometry3d motion_est = estimate[j].pose.inverse() * estimate[i].pose;
    motion_est.translation() *= options.scale;
    const Eigen::Isometry3d motion_gt = groundtruth[g1].pose.inverse() * groundtruth[g0].pose;
    const Eigen::Isometry3d error = motion_est.inverse() * motion_gt;
    RpePair pair;
    pair.time_estimate_0 = stamps_est[i];
    pair.time_estimate_1 = stamps_est[j];
    pair.time_groundtruth_0 = stamps_gt[g0];
    pair.time_groundtruth_1 = stamps_gt[g1];
    pair.translation = error.translation().norm();
    pair.rotation = std::acos(std::clamp((error.linear().trace() - 1.0) / 2.0, -1.0, 1.0));
    translations.push_back(pair.translation);
    rotations_deg.push_back(pair.rotation * 180.0 / M_PI);
    result.pairs.push_back(pair);
  }
  if (result.pairs.size() < 2) {
    throw InputError(estimate_source, "fewer than 2 pose pairs " + std::to_string(options.delta) +
                                          (options.unit == RpeUnit::kSeconds ? " s" : " frames") +
                                          " apart match the ground truth in time");
  }
  result.translation = errorStatistics(std::move(translations));
  result.rotation_deg = errorStatistics(std::move(rotations_deg));
  return result;
}

}  // namespace hnav::slam
