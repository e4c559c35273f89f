// TUM RGB-D rosbags as runSequence's frames: the C++20 side of bag_reader.hpp (which holds every ROS type).

#include "hnav/slam/rosbag_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "bag_reader.hpp"
#include "hnav/core/error.hpp"

namespace hnav::slam {
namespace {

constexpr std::uint32_t kMaxSide = 1u << 15;  // pixels; larger images are refused before any allocation

// Checks an image's size against its data and returns the bytes per pixel its encoding has.
void checkLayout(const bag::BagImage& image, std::uint32_t pixel_bytes, const std::string& where) {
  if (image.width == 0 || image.height == 0 || image.width > kMaxSide || image.height > kMaxSide) {
    throw InputError(where, "image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " is not 1..32768 pixels a side");
  }
  if (image.step < image.width * pixel_bytes) {
    throw InputError(where, "step " + std::to_string(image.step) + " is less than width x " +
                                std::to_string(pixel_bytes) + " bytes");
  }
  if (image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    throw InputError(where, "data holds " + std::to_string(image.data.size()) + " bytes, step x height is " +
                                std::to_string(static_cast<std::size_t>(image.step) * image.height));
  }
  if (image.big_endian && pixel_bytes > 1) throw InputError(where, "big-endian images are not read");
}

// A view of the message's rows as an OpenCV matrix of `type` (no copy).
cv::Mat wrap(bag::BagImage& image, int type) {
  return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), type, image.data.data(), image.step);
}

// Colour as CV_8UC3 BGR from rgb8, bgr8, rgba8, bgra8 or mono8.
cv::Mat colourOf(bag::BagImage& image, const std::string& where) {
  struct Layout {
    const char* encoding;
    int type, channels, conversion;  // conversion -1: copy
  };
  static constexpr Layout layouts[] = {{"rgb8", CV_8UC3, 3, cv::COLOR_RGB2BGR}, {"bgr8", CV_8UC3, 3, -1},
                                       {"rgba8", CV_8UC4, 4, cv::COLOR_RGBA2BGR}, {"bgra8", CV_8UC4, 4, cv::COLOR_BGRA2BGR},
                                       {"mono8", CV_8UC1, 1, cv::COLOR_GRAY2BGR}};
  for (const Layout& l : layouts) {
    if (image.encoding != l.encoding) continue;
    checkLayout(image, static_cast<std::uint32_t>(l.channels), where);
    cv::Mat bgr;
    if (l.conversion < 0) {
      wrap(image, l.type).copyTo(bgr);
    } else {
      cv::cvtColor(wrap(image, l.type), bgr, l.conversion);
    }
    return bgr;
  }
  throw InputError(where, "colour encoding '" + image.encoding + "' is not read (rgb8, bgr8, rgba8, bgra8, mono8)");
}

// Depth as CV_32FC1 metres, 0 where there is no reading: 32FC1 metres (non-finite or negative: none) or 16UC1
// millimetres.
cv::Mat depthOf(bag::BagImage& image, const std::string& where) {
  cv::Mat metres;
  if (image.encoding == "32FC1") {
    checkLayout(image, 4, where);
    wrap(image, CV_32FC1).copyTo(metres);
    metres.forEach<float>([](float& z, const int*) {
      if (!std::isfinite(z) || z < 0.0f) z = 0.0f;
    });
  } else if (image.encoding == "16UC1") {
    checkLayout(image, 2, where);
    wrap(image, CV_16UC1).convertTo(metres, CV_32FC1, 1e-3);
  } else {
    throw InputError(where, "depth encoding '" + image.encoding + "' is not read (32FC1 metres, 16UC1 millimetres)");
  }
  return metres;
}

// Indices of `stamps` in time order (a bag is ordered by receive time, headers may differ).
std::vector<std::size_t> timeOrder(const std::vector<double>& stamps) {
  std::vector<std::size_t> order(stamps.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&stamps](std::size_t a, std::size_t b) { return stamps[a] < stamps[b]; });
  return order;
}

// The frames of a TUM RGB-D bag: colour message i with the depth message nearest in time.
class TumBagSource final : public FrameSource {
 public:
  TumBagSource(const std::filesystem::path& path, const features::CameraIntrinsics* camera,
               const SequenceOptions& options, const TumBagTopics& topics)
      : path_(path), reader_(open(path, topics)) {
    camera_ = camera != nullptr ? *camera : infoCamera();
    pair(options.association_s);
    const auto [first, count] = selectFrames(frames_.size(), options.first_frame, options.max_frames, path_.string());
    frames_ = std::vector<Frame>(frames_.begin() + static_cast<std::ptrdiff_t>(first),
                                 frames_.begin() + static_cast<std::ptrdiff_t>(first + count));
  }

  std::size_t size() const override { return frames_.size(); }
  double timestamp(std::size_t i) const override { return frames_[i].time; }
  const std::filesystem::path& path() const override { return path_; }

  features::RgbdFrame load(std::size_t i) const override {
    const Frame& f = frames_[i];
    bag::BagImage colour = read(bag::Stream::colour, f.colour), depth = read(bag::Stream::depth, f.depth);
    const cv::Mat bgr = colourOf(colour, where(bag::Stream::colour, f.colour));
    const cv::Mat metres = depthOf(depth, where(bag::Stream::depth, f.depth));
    if (bgr.size() != metres.size()) {
      fail(i, "depth is " + std::to_string(metres.cols) + "x" + std::to_string(metres.rows) + ", colour " +
                  std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
    }
    try {
      features::RgbdFrame frame = features::makeRgbdFrame(bgr, metres, camera_, path_.string());
      frame.name = reader_->topic(bag::Stream::colour) + " " + std::to_string(f.colour);
      return frame;
    } catch (const InputError& e) {
      fail(i, e.detail());
    }
  }

  [[noreturn]] void fail(std::size_t i, const std::string& what) const override {
    throw InputError(where(bag::Stream::colour, frames_[i].colour), what);
  }

 private:
  struct Frame {
    double time;
    std::size_t colour, depth;  // message indices
  };

  static std::unique_ptr<bag::BagReader> open(const std::filesystem::path& path, const TumBagTopics& topics) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path.string(), "file not found");
    try {
      return std::make_unique<bag::BagReader>(path.string(), bag::BagTopics{topics.colour, topics.depth, topics.camera_info});
    } catch (const bag::BagReadError& e) {
      throw InputError(path.string(), e.what());
    }
  }

  // "<bag>" with the topic and message in the detail's place: the file name stays InputError's source.
  std::string where(bag::Stream stream, std::size_t message) const {
    return path_.string() + ": " + reader_->topic(stream) + " message " + std::to_string(message);
  }

  bag::BagImage read(bag::Stream stream, std::size_t message) const {
    try {
      return reader_->image(stream, message);
    } catch (const bag::BagReadError& e) {
      throw InputError(path_.string(), e.what());
    }
  }

  features::CameraIntrinsics infoCamera() const {
    const std::optional<bag::BagCameraInfo>& info = reader_->cameraInfo();
    if (!info) {
      throw InputError(path_.string(), "no camera_info message on the camera_info topic; give the camera with --camera");
    }
    return cameraFromInfo(info->k[0], info->k[4], info->k[2], info->k[5], static_cast<int>(info->width),
                          static_cast<int>(info->height), info->distortion_model, info->d,
                          path_.string() + ": camera_info");
  }

  // Each colour message with the depth message nearest in time, within max_dt_s (as readTumSequence pairs lists).
  void pair(double max_dt_s) {
    const std::vector<double>& colour = reader_->stamps(bag::Stream::colour);
    const std::vector<double>& depth = reader_->stamps(bag::Stream::depth);
    const std::vector<std::size_t> depth_order = timeOrder(depth);
    for (const std::size_t c : timeOrder(colour)) {
      const double t = colour[c];
      const auto it = std::lower_bound(depth_order.begin(), depth_order.end(), t,
                                       [&depth](std::size_t d, double time) { return depth[d] < time; });
      std::size_t best = depth.size();
      if (it != depth_order.end()) best = *it;
      if (it != depth_order.begin() && (best == depth.size() || t - depth[*std::prev(it)] < depth[best] - t)) {
        best = *std::prev(it);
      }
      if (best != depth.size() && std::abs(depth[best] - t) <= max_dt_s) frames_.push_back({t, c, best});
    }
    if (frames_.empty()) {
      throw InputError(path_.string(), "no message on " + reader_->topic(bag::Stream::depth) + " within " +
                                           std::to_string(max_dt_s) + " s of any on " + reader_->topic(bag::Stream::colour));
    }
  }

  std::filesystem::path path_;
  std::unique_ptr<bag::BagReader> reader_;
  features::CameraIntrinsics camera_;
  std::vector<Frame> frames_;
};

}  // namespace

features::CameraIntrinsics cameraFromInfo(double fx, double fy, double cx, double cy, int width, int height,
                                          const std::string& distortion_model, const std::vector<double>& d,
                                          const std::string& source) {
  features::CameraIntrinsics camera;
  camera.fx = fx;
  camera.fy = fy;
  camera.cx = cx;
  camera.cy = cy;
  camera.width = width;
  camera.height = height;
  camera.depth_scale = 5000.0;
  const bool any = std::any_of(d.begin(), d.end(), [](double v) { return v != 0.0; });
  const bool plumb_bob = distortion_model == "plumb_bob" && d.size() <= 5;
  const bool rational = distortion_model == "rational_polynomial" && d.size() <= 8 &&
                        std::all_of(d.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(5, d.size())),
                                    d.end(), [](double v) { return v == 0.0; });
  if (any && !plumb_bob && !rational) {
    throw InputError(source, "distortion model '" + distortion_model + "' with " + std::to_string(d.size()) +
                                 " coefficients is not read (plumb_bob); give the camera with --camera");
  }
  for (std::size_t i = 0; i < std::min<std::size_t>(5, d.size()); ++i) camera.distortion[i] = d[i];
  std::string why;
  if (!camera.isValid(&why)) throw InputError(source, why);
  return camera;
}

std::unique_ptr<FrameSource> openTumBag(const std::filesystem::path& bag, const features::CameraIntrinsics* camera,
                                        const SequenceOptions& options, const TumBagTopics& topics) {
  requireValid(options, "slam options");
  return std::make_unique<TumBagSource>(bag, camera, options, topics);
}

std::unique_ptr<FrameSource> openSequenceOrBag(const std::filesystem::path& sequence,
                                               const std::filesystem::path& camera_file, const SequenceOptions& options) {
  if (!std::filesystem::is_regular_file(sequence)) return openSequenceDirectory(sequence, camera_file, options);
  if (camera_file.empty()) return openTumBag(sequence, nullptr, options);
  const features::CameraIntrinsics camera = features::loadCameraIntrinsics(camera_file);
  return openTumBag(sequence, &camera, options);
}

}  // namespace hnav::slam
