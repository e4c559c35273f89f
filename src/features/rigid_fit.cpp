#include "hnav/features/rigid_fit.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/SVD>

#include "hnav/core/error.hpp"

namespace hnav::features {

Eigen::Isometry3d fitRigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst) {
  if (src.size() != dst.size()) throw std::logic_error("fitRigid: point counts differ");
  if (src.size() < 3) throw InputError("fitRigid", "fitRigid: at least 3 pairs are needed");
  const double n = static_cast<double>(src.size());
  Eigen::Vector3d ms = Eigen::Vector3d::Zero(), md = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < src.size(); ++i) ms += src[i], md += dst[i];
  ms /= n;
  md /= n;
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  // cross-covariance of the centred sets
  for (std::size_t i = 0; i < src.size(); ++i) sigma += (dst[i] - md) * (src[i] - ms).transpose();
  sigma /= n;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) s(2, 2) = -1.0;  // no reflection
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = svd.matrixU() * s * svd.matrixV().transpose();
  t.translation() = md - t.linear() * ms;
  return t;
}

bool RansacOptions::isValid(std::string* why) const {
  auto fail = [&](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (iterations < 1) return fail("iterations must be ≥ 1");
  if (!(inlier_threshold_m > 0) || !std::isfinite(inlier_threshold_m)) return fail("inlier_threshold_m must be positive");
  if (min_inliers < 3) return fail("min_inliers must be ≥ 3");
  return true;
}

nlohmann::json RansacSummary::toJson() const {
  const Eigen::Matrix4d m = transform.matrix();
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return {{"success", success}, {"inliers", inliers.size()}, {"rms_m", rms_m}, {"iterations", iterations},
          {"transform", rows}};
}

RansacSummary ransacRigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                          const RansacOptions& options) {
  std::string why;
  requireValid(options, "RansacOptions");
  if (src.size() != dst.size()) throw std::logic_error("ransacRigid: point counts differ");
  RansacSummary summary;
  const int n = static_cast<int>(src.size());
  if (n < 3 || n < options.min_inliers) return summary;
  std::mt19937_64 rng(options.seed);
  const double threshold2 = options.inlier_threshold_m * options.inlier_threshold_m;
  auto inliersOf = [&](const Eigen::Isometry3d& t) {
    std::vector<int> in;
    for (int i = 0; i < n; ++i) {
      if ((t * src[static_cast<std::size_t>(i)] - dst[static_cast<std::size_t>(i)]).squaredNorm() < threshold2) in.push_back(i);
    }
    return in;
  };
  std::vector<int> best;
  std::vector<Eigen::Vector3d> a(3), b(3);
  for (int it = 0; it < options.iterations; ++it) {
    int idx[3];
    idx[0] = static_cast<int>(rng() % static_cast<std::uint64_t>(n));
    do idx[1] = static_cast<int>(rng() % static_cast<std::uint64_t>(n)); while (idx[1] == idx[0]);
    do idx[2] = static_cast<int>(rng() % static_cast<std::uint64_t>(n)); while (idx[2] == idx[0] || idx[2] == idx[1]);
    for (int k = 0; k < 3; ++k) a[k] = src[static_cast<std::size_t>(idx[k])], b[k] = dst[static_cast<std::size_t>(idx[k])];
    // Degenerate (nearly collinear) samples cannot fix a rotation.
    if ((a[1] - a[0]).cross(a[2] - a[0]).norm() < 1e-9) continue;
    std::vector<int> in = inliersOf(fitRigid(a, b));
    if (in.size() > best.size()) best = std::move(in);
    ++summary.iterations;
  }
  if (static_cast<int>(best.size()) < options.min_inliers) return summary;
  // Refit on the inliers, then once more on the inliers of the refit.
  for (int round = 0; round < 2; ++round) {
    std::vector<Eigen::Vector3d> s, d;
    for (const int i : best) s.push_back(src[static_cast<std::size_t>(i)]), d.push_back(dst[static_cast<std::size_t>(i)]);
    summary.transform = fitRigid(s, d);
    std::vector<int> in = inliersOf(summary.transform);
    if (static_cast<int>(in.size()) < options.min_inliers) break;
    best = std::move(in);
  }
  summary.inliers = best;
  summary.success = true;
  double sum = 0.0;
  for (const int i : best) sum += (summary.transform * src[static_cast<std::size_t>(i)] - dst[static_cast<std::size_t>(i)]).squaredNorm();
  summary.rms_m = std::sqrt(sum / static_cast<double>(best.size()));
  return summary;
}

void backProjectMatches(const RgbdFrame& frame1, const std::vector<cv::KeyPoint>& keypoints1,
                        const RgbdFrame& frame2, const std::vector<cv::KeyPoint>& keypoints2,
                        const std::vector<cv::DMatch>& matches, std::vector<Eigen::Vector3d>& points1,
                        std::vector<Eigen::Vector3d>& points2, std::vector<int>& kept) {
  points1.clear();
  points2.clear();
  kept.clear();
  auto depthAt = [](const RgbdFrame& f, const cv::Point2f& p) {
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x < 0 || y < 0 || x >= f.width() || y >= f.height()) return 0.0f;
    return f.depth_m.at<float>(y, x);
  };
  std::vector<cv::Point2f> pixels1, pixels2;
  std::vector<float> depths1, depths2;
  for (std::size_t m = 0; m < matches.size(); ++m) {
    const cv::DMatch& match = matches[m];
    if (match.queryIdx < 0 || match.trainIdx < 0 || static_cast<std::size_t>(match.queryIdx) >= keypoints1.size() ||
        static_cast<std::size_t>(match.trainIdx) >= keypoints2.size()) {
      throw std::logic_error("backProjectMatches: match index out of range");
    }
    const cv::Point2f p1 = keypoints1[static_cast<std::size_t>(match.queryIdx)].pt;
    const cv::Point2f p2 = keypoints2[static_cast<std::size_t>(match.trainIdx)].pt;
    // Depth is read where the (distorted) image saw the keypoint; the ray through it needs the ideal pixel.
    const float z1 = depthAt(frame1, p1), z2 = depthAt(frame2, p2);
    if (!(z1 > 0.0f) || !(z2 > 0.0f)) continue;
    pixels1.push_back(p1);
    pixels2.push_back(p2);
    depths1.push_back(z1);
    depths2.push_back(z2);
    kept.push_back(static_cast<int>(m));
  }
  pixels1 = undistortPixels(frame1.camera, pixels1);
  pixels2 = undistortPixels(frame2.camera, pixels2);
  for (std::size_t i = 0; i < pixels1.size(); ++i) {
    points1.push_back(frame1.camera.backProject(pixels1[i].x, pixels1[i].y, depths1[i]));
    points2.push_back(frame2.camera.backProject(pixels2[i].x, pixels2[i].y, depths2[i]));
  }
}

}  // namespace hnav::features
