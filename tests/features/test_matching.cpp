// Hamming distance against a naive bit count, brute-force 2-NN against OpenCV's matcher, the three filters of
// 4.4.1, and the RANSAC + Umeyama rigid fit on noisy correspondences with outliers.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <opencv2/features2d.hpp>

#include "hnav/core/error.hpp"
#include "hnav/features/matching.hpp"
#include "hnav/features/rigid_fit.hpp"
#include "hnav/features/simd.hpp"

namespace hnav::features {
namespace {

cv::Mat randomBinary(int rows, int cols, std::mt19937_64& rng) {
  cv::Mat m(rows, cols, CV_8U);
  for (int i = 0; i < rows * cols; ++i) m.data[i] = static_cast<std::uint8_t>(rng());
  return m;
}

TEST(Hamming, EqualsANaiveBitCountForAnyLength) {
  std::mt19937_64 rng(1);
  for (const int bytes : {1, 7, 8, 31, 32, 33, 64, 100}) {
    const cv::Mat a = randomBinary(50, bytes, rng), b = randomBinary(50, bytes, rng);
    for (int r = 0; r < 50; ++r) {
      ASSERT_EQ(hammingDistance(a.ptr(r), b.ptr(r), bytes), hammingDistanceNaive(a.ptr(r), b.ptr(r), bytes)) << bytes;
    }
  }
  const std::uint8_t ones[32] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                                 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
  const std::uint8_t zeros[32] = {};
  EXPECT_EQ(hammingDistance(ones, zeros, 32), 256);
  EXPECT_FALSE(hammingKernel().empty());
}

TEST(Hamming, PortableBuildsRunOnlyThePortableCode) {
  // With HNAV_PORTABLE (or off x86-64) no intrinsic path may be picked: the tests above then check the fallback.
#if defined(HNAV_PORTABLE) || !defined(__x86_64__)
  EXPECT_EQ(hammingKernel(), "portable");
  EXPECT_EQ(usableSimd(SimdLevel::kAvx512), SimdLevel::kPortable);
#else
  EXPECT_GE(usableSimd(SimdLevel::kAvx512), SimdLevel::kSse2);  // every x86-64 processor has SSE2
#endif
}

TEST(BruteForce, AgreesWithOpenCvsMatcher) {
  std::mt19937_64 rng(2);
  const cv::Mat q = randomBinary(120, 32, rng), t = randomBinary(150, 32, rng);
  std::vector<std::vector<cv::DMatch>> reference;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(q, t, reference, 2);
  const auto ours = knnMatch2(q, t);
  ASSERT_EQ(ours.size(), reference.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(ours[i].best_distance, reference[i][0].distance);
    EXPECT_EQ(ours[i].second_distance, reference[i][1].distance);
  }
  cv::Mat fq(40, 128, CV_32F), ft(60, 128, CV_32F);
  cv::randu(fq, 0, 100);
  cv::randu(ft, 0, 100);
  std::vector<std::vector<cv::DMatch>> l2_reference;
  cv::BFMatcher(cv::NORM_L2).knnMatch(fq, ft, l2_reference, 2);
  const auto l2 = knnMatch2(fq, ft);
  for (std::size_t i = 0; i < l2.size(); ++i) {
    EXPECT_NEAR(l2[i].best_distance, l2_reference[i][0].distance, 1e-2);
    EXPECT_EQ(l2[i].best, l2_reference[i][0].trainIdx);
  }
  EXPECT_THROW(knnMatch2(q, fq), std::logic_error);
}

TEST(Filters, MutualRatioAndThreshold) {
  // Query 0: best 0 at 10, second at 40 (passes); query 1: best 0 too, but 0's nearest is query 0 (not mutual);
  // query 2: best 2 at 30, second 35 (fails the ratio 0.8); query 3: best 3 at 50, second 100 (fails T = 40).
  std::vector<NeighbourPair> forward = {{0, 0, 1, 10, 40}, {1, 0, 2, 12, 60}, {2, 2, 1, 30, 35}, {3, 3, 0, 50, 100}};
  const std::vector<int> backward = {0, 1, 2, 3};
  MatchFilterOptions o;
  o.max_distance = 40;
  auto m = filterMatches(forward, backward, o);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].queryIdx, 0);
  o.mutual = false;
  EXPECT_EQ(filterMatches(forward, backward, o).size(), 2u);  // query 1 joins
  o.ratio = 1.0;
  EXPECT_EQ(filterMatches(forward, backward, o).size(), 3u);  // query 2 joins
  o.max_distance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(filterMatches(forward, backward, o).size(), 4u);
  // Equation 4.5 is strict: equal distances are ambiguous.
  std::vector<NeighbourPair> tie = {{0, 0, 1, 20, 25}};
  MatchFilterOptions strict;
  strict.mutual = false;
  EXPECT_TRUE(filterMatches(tie, {}, strict).empty());
}

TEST(RigidFit, RecoversAKnownTransformFromNoisyCorrespondencesWithOutliers) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.004);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  std::vector<Eigen::Vector3d> src, dst;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), 2.0 + u(rng));
    src.push_back(p);
    if (i % 10 < 3) {
      dst.push_back(Eigen::Vector3d(u(rng), u(rng), 2.0 + u(rng)));  // 30 % outliers
    } else {
      dst.push_back(truth * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
  }
  RansacOptions options;
  options.seed = 9;
  const RansacSummary r = ransacRigid(src, dst, options);
  ASSERT_TRUE(r.success);
  const double angle = Eigen::AngleAxisd(r.transform.linear().transpose() * truth.linear()).angle();
  EXPECT_LT(angle * 180 / M_PI, 0.3);
  EXPECT_LT((r.transform.translation() - truth.translation()).norm(), 0.005);
  EXPECT_GE(r.inliers.size(), 135u);
  EXPECT_LE(r.inliers.size(), 142u);
  for (const int i : r.inliers) EXPECT_GE(i % 10, 3) << "outlier " << i << " accepted";
  EXPECT_LT(r.rms_m, 0.01);
  // Without noise and outliers the closed form is exact.
  std::vector<Eigen::Vector3d> a(src.begin(), src.begin() + 5), b;
  for (const auto& p : a) b.push_back(truth * p);
  EXPECT_LT((fitRigid(a, b).matrix() - truth.matrix()).norm(), 1e-9);
  EXPECT_THROW(fitRigid({a[0], a[1]}, {b[0], b[1]}), hnav::InputError);
}

}  // namespace
}  // namespace hnav::features
