#pragma once
/// @file
/// The TUM RGB-D benchmark's error measures (Sturm et al. 2012, used in ch. 4.5.3), computed exactly as the
/// benchmark's own scripts do: associate.py's one-to-one greedy association of timestamps, evaluate_ate.py's
/// absolute trajectory error after a least-squares rigid alignment without scale (Horn / Umeyama), and
/// evaluate_rpe.py's relative pose error over a fixed interval (frames or seconds). Trajectories are read with
/// TumReadMode::kBenchmark (core/trajectory.hpp): comments, unsorted lines, duplicate timestamps (last line wins).

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "hnav/core/trajectory.hpp"

namespace hnav::slam {

/// Index pairs (into `first`, into `second`) of associated timestamps, as associate.py: every pair with
/// |a − (b + offset)| < max_difference is a candidate; candidates are taken greedily by smallest difference
/// (ties: smaller a, then smaller b), each timestamp used at most once; the result is sorted by a. Both inputs
/// must be sorted ascending without repeats (as read by kBenchmark).
std::vector<std::pair<std::size_t, std::size_t>> associateTimestamps(const std::vector<double>& first,
                                                                     const std::vector<double>& second,
                                                                     double offset, double max_difference);

/// The summary statistics the benchmark scripts print for a list of errors (numpy semantics: median of an even
/// count is the mean of the two middle values, std is the population standard deviation).
struct ErrorStatistics {
  std::size_t count = 0;
  double rmse = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double std = 0.0;
  double min = 0.0;
  double max = 0.0;
  nlohmann::json toJson() const;
};

/// Statistics of `values`; all zero for an empty list.
ErrorStatistics errorStatistics(std::vector<double> values);

/// Options of evaluate_ate.py (its defaults).
struct AteOptions {
  double max_difference = 0.02;  ///< seconds: association threshold (strict: |Δt| < max_difference)
  double offset = 0.0;           ///< seconds added to the estimate's timestamps
  double scale = 1.0;            ///< factor on the estimate's positions before alignment
  bool isValid(std::string* why) const;
};

/// One associated pose pair after alignment.
struct AtePair {
  double time_groundtruth = 0.0;      ///< seconds
  double time_estimate = 0.0;         ///< seconds
  Eigen::Vector3d groundtruth;        ///< metres
  Eigen::Vector3d estimate_aligned;   ///< the estimate's position after scale and alignment, metres
  double error = 0.0;                 ///< ‖estimate_aligned − groundtruth‖, metres
};

/// The absolute trajectory error.
struct AteResult {
  Eigen::Isometry3d alignment = Eigen::Isometry3d::Identity();  ///< ground-truth frame ← estimate frame
  std::vector<AtePair> pairs;                                    ///< in ground-truth time order
  ErrorStatistics translation;                                   ///< of pairs[i].error, metres
  nlohmann::json toJson() const;                                 ///< statistics and alignment (no pairs)
};

/// The rotation R and translation t minimising Σ‖R·model_i + t − data_i‖² (no scale, R a proper rotation), as
/// evaluate_ate.py's align(). Throws InputError naming `source` for fewer than 3 points or different counts.
Eigen::Isometry3d alignRigid(const std::vector<Eigen::Vector3d>& model, const std::vector<Eigen::Vector3d>& data,
                             const std::string& source = "alignment");

/// ATE of `estimate` against `groundtruth` (both sorted by time, as kBenchmark reads them). Throws InputError
/// naming `estimate_source` when fewer than 3 poses associate, or for invalid options.
AteResult computeAte(const std::vector<StampedPose>& groundtruth, const std::vector<StampedPose>& estimate,
                     const AteOptions& options = {}, const std::string& estimate_source = "estimate");

/// What the RPE interval is measured in (evaluate_rpe.py's --delta_unit f or s).
enum class RpeUnit { kFrames, kSeconds };

/// Options of evaluate_rpe.py with --fixed_delta and --max_pairs 0 (every pair, deterministic; the script's
/// random subsampling of pairs, its default above 10000 pairs, is not reproduced).
struct RpeOptions {
  double delta = 1.0;              ///< interval between the two poses of a pair, in `unit`
  RpeUnit unit = RpeUnit::kFrames;
  double offset = 0.0;             ///< seconds added to the estimate's timestamps
  double scale = 1.0;              ///< factor on the estimate's relative translations
  bool isValid(std::string* why) const;
};

/// One compared pose pair of the estimate (i, j) and the ground-truth poses nearest in time to them.
struct RpePair {
  double time_estimate_0 = 0.0, time_estimate_1 = 0.0;    ///< seconds
  double time_groundtruth_0 = 0.0, time_groundtruth_1 = 0.0;
  double translation = 0.0;   ///< metres, ‖t‖ of E = ΔT_est⁻¹·ΔT_gt with ΔT = T_j⁻¹·T_i (the script's order)
  double rotation = 0.0;      ///< radians, rotation angle of E
};

/// The relative pose error.
struct RpeResult {
  std::vector<RpePair> pairs;
  ErrorStatistics translation;   ///< metres
  ErrorStatistics rotation_deg;  ///< degrees (the script prints degrees)
  nlohmann::json toJson() const;
};

/// RPE as evaluate_rpe.py --fixed_delta: for each estimate pose i, j is the pose whose index (frames) or time
/// (seconds) is nearest to i's plus delta, found by the script's binary search; a pair is dropped when j is the
/// last pose (as the script does), or when either pose has no ground-truth pose within twice the median
/// ground-truth interval. Throws InputError naming `estimate_source` when fewer than 2 pairs remain.
RpeResult computeRpe(const std::vector<StampedPose>& groundtruth, const std::vector<StampedPose>& estimate,
                     const RpeOptions& options = {}, const std::string& estimate_source = "estimate");

/// The index evaluate_rpe.py's find_closest_index returns for t in the sorted list (a binary search keeping the
/// best element it visits; the first visited wins a tie). `sorted` must not be empty.
std::size_t findClosestIndex(const std::vector<double>& sorted, double t);

}  // namespace hnav::slam
