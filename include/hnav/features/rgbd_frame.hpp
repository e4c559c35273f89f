#pragma once
/// @file
/// RGB-D frames (ch. 4): an 8-bit colour image, a depth image in metres and the pinhole camera that took them.
/// Frames are read from an 8-bit colour PNG, a 16-bit depth PNG (value / depth_scale = metres, 0 = no reading) and
/// a camera YAML file (`fx fy cx cy depth_scale width height`, optionally the lens distortion `k1 k2 p1 p2 k3`,
/// docs/formats.md).

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace hnav::features {

/// Pinhole intrinsics of an RGB-D camera (colour and depth registered to the same pixels).
struct CameraIntrinsics {
  double fx = 0.0;             ///< focal length along x, pixels
  double fy = 0.0;             ///< focal length along y, pixels
  double cx = 0.0;             ///< principal point x, pixels
  double cy = 0.0;             ///< principal point y, pixels
  double depth_scale = 0.0;    ///< depth PNG units per metre (TUM: 5000)
  int width = 0;               ///< image width, pixels (0 in a file: take it from the images)
  int height = 0;              ///< image height, pixels
  /// Lens distortion k1 k2 p1 p2 k3 (OpenCV's radial-tangential model, its order); all 0: an ideal pinhole.
  std::array<double, 5> distortion{};

  /// True when fx, fy, depth_scale are in (0, 1e6], |cx|, |cy| ≤ 1e6, width, height ≥ 0 and every distortion
  /// coefficient is finite with magnitude ≤ 1000; else says why.
  bool isValid(std::string* why) const;
  /// Whether any distortion coefficient is non-zero.
  bool hasDistortion() const;
  /// The 3D point (metres, camera frame: x right, y down, z forward) seen at pixel (u, v) at depth z metres.
  Eigen::Vector3d backProject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
};

/// Reads camera intrinsics from YAML (k1 k2 p1 p2 k3 optional, 0 when absent). Throws InputError for a missing
/// file, a missing or non-numeric key, or zero / negative fx, fy, depth_scale.
CameraIntrinsics loadCameraIntrinsics(const std::filesystem::path& path);

/// The ideal pinhole pixel coordinates of distorted image pixels (cv::undistortPoints, iterative, projected
/// back with the same fx fy cx cy). Returned unchanged when the camera has no distortion.
std::vector<cv::Point2f> undistortPixels(const CameraIntrinsics& camera, const std::vector<cv::Point2f>& pixels);

/// One RGB-D frame: colour (CV_8UC3, OpenCV's BGR order) and depth (CV_32FC1, metres, 0 = no reading) of the
/// same size, with the camera.
struct RgbdFrame {
  cv::Mat bgr;                ///< colour, CV_8UC3 BGR
  cv::Mat depth_m;            ///< depth, CV_32FC1 metres, 0 where the sensor gave no reading
  CameraIntrinsics camera;    ///< intrinsics
  std::string name;           ///< where the frame came from (file name), for reports

  int width() const { return bgr.cols; }
  int height() const { return bgr.rows; }
  /// Whether any pixel has a depth reading.
  bool hasDepth() const;
};

/// Builds a frame from in-memory images: colour CV_8UC3 BGR, depth CV_16UC1 (raw units, / camera.depth_scale)
/// or CV_32FC1 (metres). Throws InputError naming `source` when the sizes differ or a type is wrong, or when the
/// camera's width/height (if non-zero) disagree with the images.
RgbdFrame makeRgbdFrame(const cv::Mat& bgr, const cv::Mat& depth, const CameraIntrinsics& camera,
                        const std::string& source);

/// Reads a frame: colour PNG (8-bit grey, RGB or RGBA) or JPEG, depth PNG (16-bit single channel), camera.
/// Throws InputError for a file that is neither, a truncated or corrupt PNG or JPEG, an 8-bit depth image, a
/// colour image that is not 8-bit, or images of different sizes. A depth image without any reading is valid.
RgbdFrame loadRgbdFrame(const std::filesystem::path& rgb_png, const std::filesystem::path& depth_png,
                        const CameraIntrinsics& camera);

/// Decodes a colour image: a JPEG (signature FF D8 FF; refused when it does not end with the EOI marker or does
/// not decode) or else a PNG as decodeFramePng. Throws InputError naming `source`.
cv::Mat decodeColourImage(std::string_view bytes, const std::string& source);

/// Decodes PNG bytes with OpenCV after checking the signature, the IHDR header and the IEND trailer (so a
/// truncated file is reported as such). `expect_16bit_grey` selects the depth checks. Throws InputError naming
/// `source`.
cv::Mat decodeFramePng(std::string_view bytes, const std::string& source, bool expect_16bit_grey);

}  // namespace hnav::features

namespace hnav::features {

/// The colour and depth files of one frame of a sequence.
struct FramePaths {
  std::filesystem::path rgb;
  std::filesystem::path depth;
  double timestamp = 0.0;  ///< of the colour image, seconds
  int rgb_line = 0;        ///< line of rgb.txt that lists the colour image (0: not from a list)
  int depth_line = 0;      ///< line of depth.txt that lists the depth image
};

/// The frames of a TUM RGB-D sequence directory (rgb.txt, depth.txt: `timestamp file` lines, '#' comments):
/// each colour image with the depth image nearest in time, if within max_dt_s. Throws InputError for missing or
/// malformed lists (a line without a numeric timestamp and a file name), or when no colour image has a depth
/// image close enough. Image files are not opened here.
std::vector<FramePaths> readTumSequence(const std::filesystem::path& dir, double max_dt_s = 0.02);

}  // namespace hnav::features
