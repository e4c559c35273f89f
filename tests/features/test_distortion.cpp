// Lens distortion in the camera YAML (k1 k2 p1 p2 k3) and the undistortion of keypoints before back-projection.

#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/calib3d.hpp>

#include "hnav/core/error.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "hnav/features/rigid_fit.hpp"
#include "test_support.hpp"

namespace hnav::features {
namespace {

using hnav::testing::TempDir;

// The TUM fr1 camera with the benchmark's published distortion (camera.yaml of rgbd-seq/freiburg1_rpy).
const char* kFr1 =
    "fx: 517.3\nfy: 516.5\ncx: 318.6\ncy: 255.3\ndepth_scale: 5000\nwidth: 640\nheight: 480\n"
    "k1: 0.2624\nk2: -0.9531\np1: -0.0054\np2: 0.0026\nk3: 1.1633\n";

CameraIntrinsics fr1(const TempDir& dir) {
  std::ofstream(dir / "cam.yaml") << kFr1;
  return loadCameraIntrinsics(dir / "cam.yaml");
}

// Where the distorted camera sees the camera-frame point p (OpenCV's projection with the same model).
cv::Point2f distortedPixel(const CameraIntrinsics& c, const Eigen::Vector3d& p) {
  const cv::Matx33d k(c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  std::vector<cv::Point3d> object{{p.x(), p.y(), p.z()}};
  std::vector<cv::Point2d> image;
  const std::vector<double> coefficients(c.distortion.begin(), c.distortion.end());
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, coefficients, image);
  return cv::Point2f(static_cast<float>(image[0].x), static_cast<float>(image[0].y));
}

TEST(Distortion, ReadsTheOptionalCoefficients) {
  TempDir dir;
  const CameraIntrinsics c = fr1(dir);
  EXPECT_TRUE(c.hasDistortion());
  EXPECT_DOUBLE_EQ(c.distortion[0], 0.2624);
  EXPECT_DOUBLE_EQ(c.distortion[2], -0.0054);
  EXPECT_DOUBLE_EQ(c.distortion[4], 1.1633);
  std::ofstream(dir / "plain.yaml") << "fx: 500\nfy: 500\ncx: 320\ncy: 240\ndepth_scale: 5000\n";
  EXPECT_FALSE(loadCameraIntrinsics(dir / "plain.yaml").hasDistortion());
  std::ofstream(dir / "bad.yaml") << "fx: 500\nfy: 500\ncx: 320\ncy: 240\ndepth_scale: 5000\nk2: strong\n";
  try {
    loadCameraIntrinsics(dir / "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("k2"), std::string::npos);
  }
  std::ofstream(dir / "huge.yaml") << "fx: 500\nfy: 500\ncx: 320\ncy: 240\ndepth_scale: 5000\nk1: 1e9\n";
  EXPECT_THROW(loadCameraIntrinsics(dir / "huge.yaml"), InputError);
}

TEST(Distortion, UndistortedPixelsAreTheIdealProjection) {
  TempDir dir;
  const CameraIntrinsics c = fr1(dir);
  std::vector<cv::Point2f> distorted;
  std::vector<Eigen::Vector3d> points;
  points = {Eigen::Vector3d(0.5, 0.35, 1.0), Eigen::Vector3d(-0.4, 0.1, 1.2), Eigen::Vector3d(0, 0, 2)};
  for (const Eigen::Vector3d& p : points) distorted.push_back(distortedPixel(c, p));
  const std::vector<cv::Point2f> ideal = undistortPixels(c, distorted);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    EXPECT_NEAR(ideal[i].x, c.fx * p.x() / p.z() + c.cx, 0.05);
    EXPECT_NEAR(ideal[i].y, c.fy * p.y() / p.z() + c.cy, 0.05);
  }
  // The corner point moves by pixels: distortion matters there.
  EXPECT_GT(std::abs(distorted[0].x - ideal[0].x), 2.0f);
  CameraIntrinsics pinhole = c;
  pinhole.distortion = {};
  EXPECT_EQ(undistortPixels(pinhole, distorted)[0], distorted[0]);
}

TEST(Distortion, BackProjectionUsesTheUndistortedKeypoints) {
  TempDir dir;
  const CameraIntrinsics c = fr1(dir);
  const Eigen::Vector3d p(0.45, 0.3, 1.0);
  const cv::Point2f seen = distortedPixel(c, p);
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(static_cast<float>(p.z())));
  const RgbdFrame frame = makeRgbdFrame(cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90)), depth, c, "frame");
  const std::vector<cv::KeyPoint> keypoints{cv::KeyPoint(seen, 7.0f)};
  std::vector<Eigen::Vector3d> a, b;
  std::vector<int> kept;
  backProjectMatches(frame, keypoints, frame, keypoints, {cv::DMatch(0, 0, 0.0f)}, a, b, kept);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_LT((a[0] - p).norm(), 2e-3);
}

}  // namespace
}  // namespace hnav::features
