#pragma once
/// @file
/// Geometric validation of matches (4.4.1): matched keypoints back-projected to 3D with their depth, a
/// closed-form least-squares rigid fit (Umeyama's SVD solution, no scale) and RANSAC over 3-point samples.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "hnav/features/rgbd_frame.hpp"

namespace hnav::features {

/// The rigid transform T (rotation + translation) minimising Σ‖T·src_i − dst_i‖² (Umeyama 1991 without
/// scale; reflections excluded). Throws InputError for fewer than 3 pairs, std::logic_error for different counts.
Eigen::Isometry3d fitRigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst);

/// Settings of RANSAC.
struct RansacOptions {
  int iterations = 500;                ///< hypotheses drawn (3-point samples)
  double inlier_threshold_m = 0.03;    ///< a pair is an inlier when ‖T·src − dst‖ is below this, metres
  int min_inliers = 6;                 ///< fewer inliers than this: no transform
  std::uint64_t seed = 1;              ///< seed of the sampling

  bool isValid(std::string* why) const;
};

/// Result of ransacRigid.
struct RansacSummary {
  bool success = false;                     ///< a hypothesis with ≥ min_inliers inliers was found
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  ///< refitted on all inliers (src → dst)
  std::vector<int> inliers;                 ///< indices of the inlier pairs
  double rms_m = 0.0;                       ///< RMS residual of the inliers after refitting, metres
  int iterations = 0;                       ///< hypotheses evaluated

  nlohmann::json toJson() const;
};

/// RANSAC: the hypothesis (from 3 random distinct pairs) with the most inliers, refitted on its inliers.
/// Throws InputError for invalid options, std::logic_error for different counts.
RansacSummary ransacRigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                          const RansacOptions& options = {});

/// 3D points of matched keypoints (frame 1 query → frame 2 train) with a depth reading at both ends; `kept`
/// receives the index into `matches` of each returned pair.
void backProjectMatches(const RgbdFrame& frame1, const std::vector<cv::KeyPoint>& keypoints1,
                        const RgbdFrame& frame2, const std::vector<cv::KeyPoint>& keypoints2,
                        const std::vector<cv::DMatch>& matches, std::vector<Eigen::Vector3d>& points1,
                        std::vector<Eigen::Vector3d>& points2, std::vector<int>& kept);

}  // namespace hnav::features
