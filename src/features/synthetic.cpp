#include "hnav/features/synthetic.hpp"

#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "hnav/core/error.hpp"

namespace hnav::features {

RgbdFrame makeSyntheticFrame(int width, int height, std::uint64_t seed) {
  if (width < 32 || height < 32) throw InputError("synthetic frame", "makeSyntheticFrame: at least 32 × 32 pixels");
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  cv::Mat bgr(height, width, CV_8UC3);
  cv::Mat depth(height, width, CV_32F);
  // Background: a plane tilted away towards the top (2.4 m at the bottom, 4 m at the top) with a colour ramp.
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      depth.at<float>(y, x) = static_cast<float>(4.0 - 1.6 * y / (height - 1.0));
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<std::uint8_t>(90 + 60 * x / width),
                                          static_cast<std::uint8_t>(110 + 40 * y / height), 120);
    }
  }
  const double area = static_cast<double>(width) * height;
  const int shapes = static_cast<int>(area / 900.0);
  for (int i = 0; i < shapes; ++i) {
    const cv::Scalar colour(uniform(0, 255), uniform(0, 255), uniform(0, 255));
    const cv::Point centre(static_cast<int>(uniform(0, width)), static_cast<int>(uniform(0, height)));
    const int size = static_cast<int>(uniform(3, std::max(6.0, width / 16.0)));
    if (rng() % 2 == 0) {
      cv::ellipse(bgr, centre, cv::Size(size, static_cast<int>(uniform(2, size + 1))), uniform(0, 180), 0, 360, colour,
                  cv::FILLED, cv::LINE_AA);
    } else {
      cv::rectangle(bgr, cv::Rect(centre.x, centre.y, size, static_cast<int>(uniform(2, size + 1))), colour, cv::FILLED);
    }
  }
  // Boxes nearer the camera, with their own texture edges.
  const int boxes = std::max(2, static_cast<int>(area / 20000.0));
  for (int i = 0; i < boxes; ++i) {
    const int bw = static_cast<int>(uniform(width / 10.0, width / 4.0)), bh = static_cast<int>(uniform(height / 10.0, height / 4.0));
    const cv::Rect box(static_cast<int>(uniform(0, width - bw)), static_cast<int>(uniform(0, height - bh)), bw, bh);
    const float z = static_cast<float>(uniform(0.8, 2.2));
    depth(box).setTo(z);
    cv::rectangle(bgr, box, cv::Scalar(uniform(0, 255), uniform(0, 255), uniform(0, 255)), 2);
  }
  // Fine texture: per-pixel noise, then a light blur so FAST finds corners but not noise.
  cv::Mat noise(height, width, CV_8UC3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(24));
  cv::add(bgr, noise, bgr);
  cv::GaussianBlur(bgr, bgr, cv::Size(3, 3), 0.8);
  // A few holes without depth readings.
  for (int i = 0; i < 3; ++i) {
    cv::circle(depth, cv::Point(static_cast<int>(uniform(0, width)), static_cast<int>(uniform(0, height))),
               static_cast<int>(uniform(3, width / 30.0 + 4)), cv::Scalar(0), cv::FILLED);
  }
  CameraIntrinsics camera;
  camera.fx = camera.fy = 525.0 * width / 640.0;
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  camera.depth_scale = 5000.0;
  return makeRgbdFrame(bgr, depth, camera, "synthetic(seed " + std::to_string(seed) + ")");
}

}  // namespace hnav::features
