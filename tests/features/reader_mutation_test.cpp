// Seeded mutation of the features readers: camera YAML, TUM sequence lists (rgb.txt / depth.txt) and the colour
// and depth PNGs of a frame. Each mutant loads into a valid object or throws InputError (tests/support/mutation.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "hnav/features/rgbd_frame.hpp"
#include "hnav/features/synthetic.hpp"
#include "mutation.hpp"
#include "test_support.hpp"

namespace hnav::features {
namespace {

using hnav::testing::expectInputErrorOrValid;

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string pngOf(const cv::Mat& image) {
  std::vector<unsigned char> buffer;
  cv::imencode(".png", image, buffer);
  return std::string(buffer.begin(), buffer.end());
}

TEST(FeaturesReaderMutation, CameraYaml) {
  hnav::testing::TempDir dir;
  const std::string yaml = "# Kinect\nfx: 525.0\nfy: 525\ncx: 319.5\ncy: 239.5\ndepth_scale: 5000\nwidth: 640\nheight: 480\n";
  expectInputErrorOrValid(yaml, 400, 51, [&dir](const std::string& bytes) {
    writeBytes(dir / "cam.yaml", bytes);
    const CameraIntrinsics c = loadCameraIntrinsics(dir / "cam.yaml");
    std::string why;
    return c.isValid(&why) ? std::string() : why;
  });
}

TEST(FeaturesReaderMutation, TumSequenceLists) {
  hnav::testing::TempDir dir;
  const std::string rgb = "# color images\n# timestamp filename\n1305031102.175304 rgb/1305031102.175304.png\n"
                          "1305031102.211214 rgb/1305031102.211214.png\n1305031102.243211 rgb/1305031102.243211.png\n";
  const std::string depth = "# depth maps\n1305031102.160407 depth/1305031102.160407.png\n"
                            "1305031102.194330 depth/1305031102.194330.png\n1305031102.226738 depth/1305031102.226738.png\n";
  auto check = [&dir] {
    const std::vector<FramePaths> frames = readTumSequence(dir.path());
    for (const FramePaths& f : frames) {
      if (f.rgb.empty() || f.depth.empty() || !std::isfinite(f.timestamp)) return std::string("bad frame entry");
    }
    return frames.empty() ? std::string("no frames") : std::string();
  };
  writeBytes(dir / "depth.txt", depth);
  expectInputErrorOrValid(rgb, 300, 52, [&](const std::string& bytes) {
    writeBytes(dir / "rgb.txt", bytes);
    return check();
  });
  writeBytes(dir / "rgb.txt", rgb);
  expectInputErrorOrValid(depth, 300, 53, [&](const std::string& bytes) {
    writeBytes(dir / "depth.txt", bytes);
    return check();
  });
}

TEST(FeaturesReaderMutation, FramePngs) {
  const RgbdFrame frame = makeSyntheticFrame(48, 40, 5);
  cv::Mat depth16;
  frame.depth_m.convertTo(depth16, CV_16U, 5000.0);
  const std::string colour = pngOf(frame.bgr), depth = pngOf(depth16);
  for (const bool is_depth : {false, true}) {
    const int rejected = expectInputErrorOrValid(is_depth ? depth : colour, 250, is_depth ? 54 : 55,
                                                 [is_depth](const std::string& bytes) {
      const cv::Mat m = decodeFramePng(bytes, "frame.png", is_depth);
      if (m.empty() || m.cols != 48 || m.rows != 40) return std::string("unexpected size");
      return m.type() == (is_depth ? CV_16UC1 : CV_8UC3) ? std::string() : std::string("unexpected type");
    });
    EXPECT_GT(rejected, 100);
  }
}

}  // namespace
}  // namespace hnav::features
