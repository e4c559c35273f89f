// Colour frames as JPEG: decoded like PNG colour, truncated or corrupt files refused with one InputError.

#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "test_support.hpp"

namespace hnav::features {
namespace {

using hnav::testing::TempDir;

TEST(JpegColour, LoadsBesideAPngDepthImage) {
  TempDir dir;
  cv::Mat bgr(24, 32, CV_8UC3, cv::Scalar(30, 120, 200));
  bgr(cv::Rect(4, 4, 10, 8)).setTo(cv::Scalar(250, 250, 250));
  ASSERT_TRUE(cv::imwrite((dir / "c.jpg").string(), bgr, {cv::IMWRITE_JPEG_QUALITY, 95}));
  ASSERT_TRUE(cv::imwrite((dir / "d.png").string(), cv::Mat(24, 32, CV_16UC1, cv::Scalar(5000))));
  CameraIntrinsics camera{30.0, 30.0, 15.5, 11.5, 5000.0, 0, 0};
  const RgbdFrame frame = loadRgbdFrame(dir / "c.jpg", dir / "d.png", camera);
  EXPECT_EQ(frame.width(), 32);
  EXPECT_EQ(frame.height(), 24);
  EXPECT_NEAR(frame.bgr.at<cv::Vec3b>(20, 28)[2], 200, 6);  // lossy, but close
  EXPECT_FLOAT_EQ(frame.depth_m.at<float>(3, 3), 1.0f);

  const std::string bytes = readFile(dir / "c.jpg");
  writeFileAtomic(dir / "cut.jpg", bytes.substr(0, bytes.size() / 2));
  try {
    loadRgbdFrame(dir / "cut.jpg", dir / "d.png", camera);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated JPEG"), std::string::npos) << e.what();
  }
  std::string broken = bytes;
  for (std::size_t i = 200; i < broken.size() - 2; ++i) broken[i] = static_cast<char>(0xFF);  // no image data left
  writeFileAtomic(dir / "broken.jpg", broken);
  EXPECT_THROW(loadRgbdFrame(dir / "broken.jpg", dir / "d.png", camera), InputError);
  // A JPEG as depth is refused: depth must be a 16-bit PNG.
  EXPECT_THROW(loadRgbdFrame(dir / "c.jpg", dir / "c.jpg", camera), InputError);
}

}  // namespace
}  // namespace hnav::features
