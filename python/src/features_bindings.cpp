// hnav.features: RGB-D descriptors (ours, BRAND, ORB, SIFT) on numpy images, with the keypoint detector, the
// camera model and frame loading that `hnav features eval|bench` use.

#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "bindings.hpp"
#include "convert.hpp"
#include "hnav/core/error.hpp"
#include "hnav/features/descriptor.hpp"
#include "hnav/features/keypoints.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "hnav/features/synthetic.hpp"

namespace hnav::python {
namespace {

using features::CameraIntrinsics;
using features::RgbdFrame;

/// Keypoints and their descriptor rows, with the index of each kept keypoint among those given (or detected).
struct FeatureSet {
  std::string descriptor;
  std::vector<cv::KeyPoint> keypoints;
  std::vector<int> indices;
  cv::Mat rows;  ///< CV_8U (binary, Hamming) or CV_32F (SIFT, L2), one row per keypoint
  features::DescriptorNorm norm = features::DescriptorNorm::kHamming;

  nlohmann::json toJson() const {
    return {{"descriptor", descriptor},
            {"count", keypoints.size()},
            {"norm", norm == features::DescriptorNorm::kHamming ? "hamming" : "l2"},
            {"bytes_per_row", rows.cols * static_cast<int>(rows.elemSize())}};
  }
};

/// A camera argument: an hnav.features.Camera (validated here) or the path of a camera YAML file.
CameraIntrinsics cameraArgument(const py::handle& camera) {
  if (!py::isinstance<CameraIntrinsics>(camera)) return features::loadCameraIntrinsics(pathString(camera));
  const auto intrinsics = camera.cast<CameraIntrinsics>();
  requireValid(intrinsics, "camera");
  return intrinsics;
}

/// An RGB (h, w, 3) uint8 array as OpenCV's BGR image (copied).
cv::Mat bgrFromArray(const py::handle& rgb) {
  const auto a = py::array_t<std::uint8_t, py::array::c_style>::ensure(rgb);
  if (!a || a.ndim() != 3 || a.shape(2) != 3 || a.shape(0) < 1 || a.shape(1) < 1) {
    throw InputError("rgb", "must be a (height, width, 3) uint8 array of red, green, blue");
  }
  const cv::Mat view(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC3,
                     const_cast<std::uint8_t*>(a.data()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

/// A depth array as OpenCV's: uint16 raw units (÷ depth_scale) or float metres (0 = no reading), copied.
cv::Mat depthFromArray(const py::handle& depth) {
  const py::array generic = py::array::ensure(depth);
  if (!generic || generic.ndim() != 2 || generic.shape(0) < 1 || generic.shape(1) < 1 ||
      (generic.dtype().kind() != 'f' && !generic.dtype().is(py::dtype::of<std::uint16_t>()))) {
    throw InputError("depth", "must be a (height, width) array: uint16 in the camera's depth units or float metres");
  }
  const int rows = static_cast<int>(generic.shape(0)), cols = static_cast<int>(generic.shape(1));
  if (generic.dtype().kind() == 'u') {
    const auto raw = py::array_t<std::uint16_t, py::array::c_style>::ensure(generic);
    return cv::Mat(rows, cols, CV_16UC1, const_cast<std::uint16_t*>(raw.data())).clone();
  }
  const auto metres = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(generic);
  cv::Mat out = cv::Mat(rows, cols, CV_32FC1, const_cast<float*>(metres.data())).clone();
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const float v = out.at<float>(y, x);
      if (!(std::isfinite(v) && v >= 0.0f)) {
        throw InputError("depth", "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                      ") is negative or not finite (use 0 for no reading)");
      }
    }
  }
  return out;
}

/// The frame's images as numpy: RGB (h, w, 3) uint8 and depth (h, w) float32 metres.
py::tuple frameArrays(const RgbdFrame& frame) {
  cv::Mat rgb;
  cv::cvtColor(frame.bgr, rgb, cv::COLOR_BGR2RGB);
  py::array_t<std::uint8_t> colour({rgb.rows, rgb.cols, 3});
  std::memcpy(colour.mutable_data(), rgb.data, rgb.total() * rgb.elemSize());
  py::array_t<float> depth({frame.depth_m.rows, frame.depth_m.cols});
  cv::Mat depth32;
  frame.depth_m.convertTo(depth32, CV_32F);
  std::memcpy(depth.mutable_data(), depth32.data, depth32.total() * depth32.elemSize());
  return py::make_tuple(colour, depth, frame.camera);
}

/// Keypoints from an (n, 2..4) array of x, y[, size[, angle degrees]] (size 31 px and angle -1 when absent).
std::vector<cv::KeyPoint> keypointsFromArray(const py::handle& keypoints) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(keypoints);
  if (!a || a.ndim() != 2 || a.shape(1) < 2 || a.shape(1) > 4) {
    throw InputError("keypoints", "must be an (n, 2..4) array of x, y[, size[, angle]] in pixels and degrees");
  }
  std::vector<cv::KeyPoint> out;
  auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    for (py::ssize_t j = 0; j < a.shape(1); ++j) {
      if (!std::isfinite(v(i, j))) throw InputError("keypoints", "row " + std::to_string(i) + " is not finite");
    }
    const float size = a.shape(1) > 2 ? static_cast<float>(v(i, 2)) : 31.0f;
    const float angle = a.shape(1) > 3 ? static_cast<float>(v(i, 3)) : -1.0f;
    out.emplace_back(static_cast<float>(v(i, 0)), static_cast<float>(v(i, 1)), size, angle, 0.0f, 0,
                     static_cast<int>(i));
  }
  return out;
}

FeatureSet describe(const py::object& rgb, const py::object& depth, const py::object& camera,
                    const py::object& keypoints, const std::string& descriptor, int features) {
  const RgbdFrame frame =
      features::makeRgbdFrame(bgrFromArray(rgb), depthFromArray(depth), cameraArgument(camera), "frame");
  const auto made = features::makeDescriptor(descriptor, "descriptor");
  FeatureSet set;
  set.descriptor = made->name();
  set.norm = made->norm();
  features::DetectorOptions detector;
  detector.features = features;
  requireValid(detector, "features");
  if (!keypoints.is_none()) set.keypoints = keypointsFromArray(keypoints);
  py::gil_scoped_release release;
  if (keypoints.is_none()) {
    set.keypoints = features::detectKeypoints(frame, detector);
    for (std::size_t i = 0; i < set.keypoints.size(); ++i) set.keypoints[i].class_id = static_cast<int>(i);
  }
  set.rows = made->compute(frame, set.keypoints);
  for (const cv::KeyPoint& k : set.keypoints) set.indices.push_back(k.class_id);
  return set;
}

py::array rowsToArray(const cv::Mat& rows) {
  const cv::Mat m = rows.isContinuous() ? rows : rows.clone();
  if (m.depth() == CV_32F) {
    py::array_t<float> out({m.rows, m.cols});
    if (m.total() > 0) std::memcpy(out.mutable_data(), m.data, m.total() * m.elemSize());
    return out;
  }
  py::array_t<std::uint8_t> out({m.rows, m.cols});
  if (m.total() > 0) std::memcpy(out.mutable_data(), m.data, m.total() * m.elemSize());
  return out;
}

void bindCamera(py::module_& m) {
  using C = CameraIntrinsics;
  Record<C>(m, "Camera", "Pinhole intrinsics of an RGB-D camera (pixels; depth_scale: depth units per metre).")
      .field("fx", &C::fx, "Focal length along x, pixels")
      .field("fy", &C::fy, "Focal length along y, pixels")
      .field("cx", &C::cx, "Principal point x, pixels")
      .field("cy", &C::cy, "Principal point y, pixels")
      .field("depth_scale", &C::depth_scale, "Depth units per metre (TUM: 5000)")
      .field("width", &C::width, "Image width, pixels (0: from the images)")
      .field("height", &C::height, "Image height, pixels (0: from the images)")
      .field("distortion", &C::distortion, "k1 k2 p1 p2 k3 (OpenCV's order); all 0: ideal pinhole")
      .finish();
  m.def("load_camera", [](const py::object& path) { return features::loadCameraIntrinsics(pathString(path)); },
        py::arg("path"), "Reads a camera YAML file (fx fy cx cy depth_scale [width height] [k1 k2 p1 p2 k3]).");
}

}  // namespace

void bindFeatures(py::module_& parent) {
  py::module_ m = parent.def_submodule("features", "RGB-D feature descriptors and their keypoints (ch. 4.3).");
  bindCamera(m);
  Record<FeatureSet>(m, "Features", "Keypoints of one frame and their descriptor rows.")
      .readonly("descriptor", &FeatureSet::descriptor, "'ours', 'brand', 'orb' or 'sift'")
      .computed(
          "keypoints",
          [](const FeatureSet& s) {
            std::vector<Eigen::Vector2d> xy;
            for (const cv::KeyPoint& k : s.keypoints) xy.push_back({k.pt.x, k.pt.y});
            return pointsToArray(xy);
          },
          "(k, 2) pixel positions x, y of the described keypoints")
      .computed(
          "angles",
          [](const FeatureSet& s) {
            py::array_t<double> out(static_cast<py::ssize_t>(s.keypoints.size()));
            for (std::size_t i = 0; i < s.keypoints.size(); ++i) out.mutable_at(i) = s.keypoints[i].angle;
            return out;
          },
          "(k,) keypoint orientations, degrees (as the descriptor measured them)")
      .computed("indices", [](const FeatureSet& s) { return indicesToArray(s.indices); },
                "(k,) index of each described keypoint among those given or detected (undescribable ones are "
                "dropped: no depth near them, too close to the border)")
      .computed("descriptors", [](const FeatureSet& s) { return rowsToArray(s.rows); },
                "(k, 32) uint8 rows (binary, compare by Hamming distance) or (k, 128) float32 (SIFT, L2)")
      .computed("norm", [](const FeatureSet& s) {
        return s.norm == features::DescriptorNorm::kHamming ? "hamming" : "l2";
      }, "'hamming' or 'l2'")
      .finish([](const FeatureSet& s) { return s.toJson(); });

  m.def("describe", &describe, py::arg("rgb"), py::arg("depth"), py::arg("camera"), py::kw_only(),
        py::arg("keypoints") = py::none(), py::arg("descriptor") = "ours", py::arg("features") = 500,
        "Describes keypoints of an RGB-D frame: rgb (h, w, 3) uint8, depth (h, w) uint16 in the camera's units or "
        "float metres (0: no reading), camera an hnav.features.Camera or a camera YAML path. keypoints: an (n, "
        "2..4) array of x, y[, size, angle], or None to detect `features` keypoints (ORB's FAST + Harris). "
        "descriptor: 'ours', 'brand', 'orb' or 'sift'. Returns hnav.features.Features.");
  m.def("descriptor_names", &features::descriptorNames, "The descriptors describe() knows.");
  m.def(
      "load_frame",
      [](const py::object& rgb, const py::object& depth, const py::object& camera) {
        return frameArrays(features::loadRgbdFrame(pathString(rgb), pathString(depth), cameraArgument(camera)));
      },
      py::arg("rgb"), py::arg("depth"), py::arg("camera"),
      "Reads a colour PNG/JPEG and a 16-bit depth PNG as (rgb uint8 (h, w, 3), depth float32 metres, Camera).");
  m.def(
      "synthetic_frame",
      [](int width, int height, std::uint64_t seed) {
        if (width < 64 || height < 64 || width > 4096 || height > 4096) {
          throw InputError("synthetic_frame", "width and height must be in 64..4096 pixels");
        }
        return frameArrays(features::makeSyntheticFrame(width, height, seed));
      },
      py::arg("width") = 320, py::arg("height") = 240, py::arg("seed") = 1,
      "A seeded synthetic desk-like RGB-D frame as (rgb, depth metres, Camera), for trying things out.");
}

}  // namespace hnav::python
