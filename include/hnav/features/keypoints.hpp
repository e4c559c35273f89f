#pragma once
/// @file
/// Interest points (ch. 4.4.1): the extended FAST detector of ORB (OpenCV's ORB detector: FAST on an image
/// pyramid, ranked by the Harris score, with the intensity-centroid angle), 500 per image by default.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "hnav/features/rgbd_frame.hpp"

namespace hnav::features {

/// Settings of the ORB/FAST detector (OpenCV's ORB defaults apart from the count).
struct DetectorOptions {
  int features = 500;          ///< keypoints per image (the best by Harris score)
  float scale_factor = 1.2f;   ///< pyramid decimation ratio (> 1)
  int levels = 8;              ///< pyramid levels
  int edge_threshold = 31;     ///< border without keypoints, pixels
  int fast_threshold = 20;     ///< FAST intensity threshold

  bool isValid(std::string* why) const;
};

/// Detects keypoints on the frame's grey image. Each keypoint's class_id is set to its index in the result, so
/// descriptors that drop keypoints can be traced back. Throws InputError for invalid options.
std::vector<cv::KeyPoint> detectKeypoints(const RgbdFrame& frame, const DetectorOptions& options = {});

/// The frame's colour image as 8-bit grey (OpenCV's BGR→grey weights).
cv::Mat greyImage(const RgbdFrame& frame);

}  // namespace hnav::features
