#include "hnav/features/opencv_descriptors.hpp"

#include <stdexcept>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "hnav/core/error.hpp"
#include "hnav/features/brand.hpp"
#include "hnav/features/keypoints.hpp"
#include "hnav/features/rgbd_descriptor.hpp"

namespace hnav::features {

bool DetectorOptions::isValid(std::string* why) const {
  auto fail = [&](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (features < 1 || features > 100000) return fail("features must be 1..100000");
  if (!(scale_factor > 1.0f && scale_factor <= 4.0f)) return fail("scale_factor must be in (1, 4]");
  if (levels < 1 || levels > 16) return fail("levels must be 1..16");
  if (edge_threshold < 1 || edge_threshold > 256) return fail("edge_threshold must be 1..256");
  if (fast_threshold < 1 || fast_threshold > 255) return fail("fast_threshold must be 1..255");
  return true;
}

cv::Mat greyImage(const RgbdFrame& frame) {
  cv::Mat grey;
  cv::cvtColor(frame.bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

std::vector<cv::KeyPoint> detectKeypoints(const RgbdFrame& frame, const DetectorOptions& options) {
  std::string why;
  requireValid(options, "DetectorOptions");
  auto orb = cv::ORB::create(options.features, options.scale_factor, options.levels, options.edge_threshold, 0, 2,
                             cv::ORB::HARRIS_SCORE, 31, options.fast_threshold);
  std::vector<cv::KeyPoint> keypoints;
  orb->detect(greyImage(frame), keypoints);
  for (std::size_t i = 0; i < keypoints.size(); ++i) keypoints[i].class_id = static_cast<int>(i);
  return keypoints;
}

cv::Mat OrbDescriptor::compute(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints) const {
  cv::Mat descriptors;
  if (keypoints.empty()) return cv::Mat(0, 32, CV_8U);
  cv::ORB::create()->compute(greyImage(frame), keypoints, descriptors);
  if (descriptors.empty()) descriptors = cv::Mat(0, 32, CV_8U);
  return descriptors;
}

cv::Mat SiftDescriptor::compute(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints) const {
  if (keypoints.empty()) return cv::Mat(0, 128, CV_32F);
  std::vector<cv::KeyPoint> sift = keypoints;
  for (cv::KeyPoint& k : sift) {
    k.size = static_cast<float>(k.size / size_divisor_);
    k.octave = 1 << 8;  // octave 0, layer 1: the base image
  }
  cv::Mat descriptors;
  cv::SIFT::create()->compute(greyImage(frame), sift, descriptors);
  // compute() may drop keypoints; restore the caller's fields (size, octave) for those kept, which keep their
  // order and position.
  std::vector<cv::KeyPoint> kept;
  kept.reserve(sift.size());
  std::size_t next = 0;
  for (const cv::KeyPoint& k : sift) {
    while (next < keypoints.size() && keypoints[next].pt != k.pt) ++next;
    if (next == keypoints.size()) throw std::logic_error("SIFT reordered the keypoints");
    kept.push_back(keypoints[next++]);
  }
  keypoints = std::move(kept);
  if (descriptors.empty()) descriptors = cv::Mat(0, 128, CV_32F);
  return descriptors;
}

std::vector<std::string> descriptorNames() { return {"ours", "brand", "orb", "sift"}; }

std::unique_ptr<Descriptor> makeDescriptor(std::string_view name, const std::string& source) {
  if (name == "ours") return std::make_unique<RgbdDescriptor>();
  if (name == "brand") return std::make_unique<BrandDescriptor>();
  if (name == "orb") return std::make_unique<OrbDescriptor>();
  if (name == "sift") return std::make_unique<SiftDescriptor>();
  throw InputError(source, "unknown descriptor '" + std::string(name) + "' (known: ours, brand, orb, sift)");
}

}  // namespace hnav::features
