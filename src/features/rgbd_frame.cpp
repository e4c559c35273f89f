#include "hnav/features/rgbd_frame.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav::features {
namespace {

std::uint32_t readBigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

double cameraNumber(const YAML::Node& root, const char* key, const std::string& source, bool required) {
  const YAML::Node node = root[key];
  if (!node) {
    if (required) throw InputError(source, std::string("missing key '") + key + "'");
    return 0.0;
  }
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(source, std::string("'") + key + "' is not a number", node.Mark().line + 1);
  }
  if (!std::isfinite(value)) throw InputError(source, std::string("'") + key + "' is not finite", node.Mark().line + 1);
  return value;
}

}  // namespace

bool CameraIntrinsics::isValid(std::string* why) const {
  auto fail = [&](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!(fx > 0 && fx <= 1e6)) return fail("fx must be a positive focal length in pixels (at most 1e6)");
  if (!(fy > 0 && fy <= 1e6)) return fail("fy must be a positive focal length in pixels (at most 1e6)");
  if (!(std::abs(cx) <= 1e6) || !(std::abs(cy) <= 1e6)) return fail("cx and cy must be finite, within 1e6 pixels");
  if (!(depth_scale > 0 && depth_scale <= 1e6)) return fail("depth_scale must be positive (units per metre), at most 1e6");
  if (width < 0 || height < 0) return fail("width and height must not be negative");
  for (const double k : distortion) {
    if (!(std::abs(k) <= 1000.0)) return fail("distortion k1 k2 p1 p2 k3 must be finite, within ±1000");
  }
  return true;
}

bool CameraIntrinsics::hasDistortion() const {
  for (const double k : distortion) {
    if (k != 0.0) return true;
  }
  return false;
}

std::vector<cv::Point2f> undistortPixels(const CameraIntrinsics& camera, const std::vector<cv::Point2f>& pixels) {
  if (!camera.hasDistortion() || pixels.empty()) return pixels;
  const cv::Matx33d k(camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0);
  const cv::Mat coefficients(1, 5, CV_64F, const_cast<double*>(camera.distortion.data()));
  std::vector<cv::Point2f> out;
  cv::undistortPoints(pixels, out, k, coefficients, cv::noArray(), k);
  return out;
}

CameraIntrinsics loadCameraIntrinsics(const std::filesystem::path& path) {
  const YAML::Node root = readYamlFile(path);
  const std::string source = path.string();
  if (!root.IsMap()) throw InputError(source, "expected a mapping with fx, fy, cx, cy, depth_scale");
  CameraIntrinsics c;
  c.fx = cameraNumber(root, "fx", source, true);
  c.fy = cameraNumber(root, "fy", source, true);
  c.cx = cameraNumber(root, "cx", source, true);
  c.cy = cameraNumber(root, "cy", source, true);
  c.depth_scale = cameraNumber(root, "depth_scale", source, true);
  const double w = cameraNumber(root, "width", source, false);
  const double h = cameraNumber(root, "height", source, false);
  if (w != std::floor(w) || h != std::floor(h) || w < 0 || h < 0 || w > 1e5 || h > 1e5) {
    throw InputError(source, "width and height must be non-negative whole numbers of pixels");
  }
  c.width = static_cast<int>(w);
  c.height = static_cast<int>(h);
  const char* keys[5] = {"k1", "k2", "p1", "p2", "k3"};
  for (std::size_t i = 0; i < 5; ++i) c.distortion[i] = cameraNumber(root, keys[i], source, false);
  std::string why;
  if (!c.isValid(&why)) throw InputError(source, why);
  return c;
}

bool RgbdFrame::hasDepth() const { return !depth_m.empty() && cv::countNonZero(depth_m > 0.0f) > 0; }

RgbdFrame makeRgbdFrame(const cv::Mat& bgr, const cv::Mat& depth, const CameraIntrinsics& camera,
                        const std::string& source) {
  std::string why;
  if (!camera.isValid(&why)) throw InputError(source, "camera: " + why);
  if (bgr.empty() || bgr.type() != CV_8UC3) throw InputError(source, "colour image must be 8-bit with 3 channels");
  if (depth.type() != CV_16UC1 && depth.type() != CV_32FC1) {
    throw InputError(source, "depth image must be 16-bit (or float metres) with one channel");
  }
  if (depth.size() != bgr.size()) {
    throw InputError(source, "colour is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                 " but depth is " + std::to_string(depth.cols) + "x" + std::to_string(depth.rows));
  }
  if ((camera.width != 0 && camera.width != bgr.cols) || (camera.height != 0 && camera.height != bgr.rows)) {
    throw InputError(source, "images are " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                 " but the camera says " + std::to_string(camera.width) + "x" +
                                 std::to_string(camera.height));
  }
  RgbdFrame frame;
  frame.bgr = bgr.clone();
  if (depth.type() == CV_16UC1) {
    depth.convertTo(frame.depth_m, CV_32F, 1.0 / camera.depth_scale);
  } else {
    frame.depth_m = depth.clone();
    cv::patchNaNs(frame.depth_m, 0.0);
    frame.depth_m.setTo(0.0f, frame.depth_m < 0.0f);
  }
  frame.camera = camera;
  frame.camera.width = bgr.cols;
  frame.camera.height = bgr.rows;
  frame.name = source;
  return frame;
}

cv::Mat decodeFramePng(std::string_view bytes, const std::string& source, bool expect_16bit_grey) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static constexpr unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) {
    throw InputError(source, "not a PNG file (bad signature)" + std::string(expect_16bit_grey ? "" : " nor a JPEG"));
  }
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 33 || std::memcmp(u + 12, "IHDR", 4) != 0 || readBigEndian32(u + 8) != 13) {
    throw InputError(source, "truncated PNG (no complete IHDR header)");
  }
  const std::uint32_t width = readBigEndian32(u + 16), height = readBigEndian32(u + 20);
  const int bit_depth = u[24], colour_type = u[25];
  if (width == 0 || height == 0 || std::uint64_t{width} * height > (std::uint64_t{1} << 28)) {
    throw InputError(source, "PNG dimensions " + std::to_string(width) + "x" + std::to_string(height) +
                                 " are out of range");
  }
  // Deflate expands at most 1032:1: a file far too small for the dimensions it claims is refused before decoding.
  const int channels = colour_type == 2 ? 3 : colour_type == 4 ? 2 : colour_type == 6 ? 4 : 1;
  const double raw_bytes = (std::ceil(static_cast<double>(width) * channels * bit_depth / 8.0) + 1.0) * height;
  if (raw_bytes > 1100.0 * static_cast<double>(bytes.size()) + 65536.0) {
    throw InputError(source, "PNG of " + std::to_string(width) + "x" + std::to_string(height) +
                                 " pixels in only " + std::to_string(bytes.size()) + " bytes (corrupt header)");
  }
  if (bytes.size() < 57 || std::memcmp(u + bytes.size() - 12, kIend, 12) != 0) {
    throw InputError(source, "truncated PNG (the file does not end with an IEND chunk)");
  }
  if (expect_16bit_grey) {
    if (colour_type != 0 || bit_depth != 16) {
      throw InputError(source, "depth image must be a 16-bit single-channel PNG, this one is " +
                                   std::to_string(bit_depth) + "-bit" + (colour_type == 0 ? "" : " colour"));
    }
  } else if (bit_depth != 8 || colour_type == 3) {
    throw InputError(source, "colour image must be an 8-bit grey, RGB or RGBA PNG (this one is " +
                                 std::to_string(bit_depth) + "-bit" + (colour_type == 3 ? ", palette)" : ")"));
  }
  const std::vector<unsigned char> buffer(u, u + bytes.size());
  cv::Mat image;
  try {
    image = cv::imdecode(buffer, expect_16bit_grey ? cv::IMREAD_UNCHANGED : cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(source, std::string("corrupt PNG: ") + e.what());
  }
  if (image.empty() || image.cols != static_cast<int>(width) || image.rows != static_cast<int>(height)) {
    throw InputError(source, "corrupt PNG (image data could not be decoded)");
  }
  if (expect_16bit_grey && image.type() != CV_16UC1) throw InputError(source, "depth PNG did not decode to 16-bit grey");
  return image;
}

cv::Mat decodeColourImage(std::string_view bytes, const std::string& source) {
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 3 || u[0] != 0xFF || u[1] != 0xD8 || u[2] != 0xFF) return decodeFramePng(bytes, source, false);
  // JPEG: a complete file ends with the EOI marker (some writers pad it with zero bytes).
  std::size_t end = bytes.size();
  while (end > 0 && u[end - 1] == 0) --end;
  if (end < 4 || u[end - 2] != 0xFF || u[end - 1] != 0xD9) {
    throw InputError(source, "truncated JPEG (the file does not end with an EOI marker)");
  }
  const std::vector<unsigned char> buffer(u, u + bytes.size());
  cv::Mat image;
  try {
    image = cv::imdecode(buffer, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(source, std::string("corrupt JPEG: ") + e.what());
  }
  if (image.empty() || image.type() != CV_8UC3) throw InputError(source, "corrupt JPEG (image data could not be decoded)");
  return image;
}

RgbdFrame loadRgbdFrame(const std::filesystem::path& rgb_png, const std::filesystem::path& depth_png,
                        const CameraIntrinsics& camera) {
  const cv::Mat bgr = decodeColourImage(readFile(rgb_png, std::uint64_t{1} << 30), rgb_png.string());
  const cv::Mat depth = decodeFramePng(readFile(depth_png, std::uint64_t{1} << 30), depth_png.string(), true);
  if (depth.size() != bgr.size()) {
    throw InputError(depth_png.string(), "depth is " + std::to_string(depth.cols) + "x" + std::to_string(depth.rows) +
                                             " but the colour image " + rgb_png.filename().string() + " is " +
                                             std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
  }
  return makeRgbdFrame(bgr, depth, camera, rgb_png.string());
}

}  // namespace hnav::features
