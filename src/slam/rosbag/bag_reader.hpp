#pragma once
// The rosbag side of `hnav slam run BAG`: reads a TUM RGB-D bag's colour, depth and camera_info messages into plain
// types. Compiled as C++17 (ROS 1's message headers do not build as C++20), so this header names no ROS type and
// the C++20 frame source (rosbag_source.cpp) reaches the bag only through it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hnav::slam::bag {

/// A bag that cannot be read as asked: not a bag, truncated, a topic missing or of another type. The message
/// says what, without the file name (the caller adds it).
struct BagReadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A sensor_msgs/Image as stored: `step` bytes per row, rows top to bottom.
struct BagImage {
  double stamp = 0.0;            ///< header stamp, seconds (the bag's receive time when the header has none)
  std::uint32_t width = 0, height = 0, step = 0;
  std::string encoding;          ///< e.g. rgb8, bgr8, 32FC1, 16UC1
  bool big_endian = false;
  std::vector<std::uint8_t> data;
};

/// The fields of a sensor_msgs/CameraInfo that intrinsics need.
struct BagCameraInfo {
  std::uint32_t width = 0, height = 0;
  std::string distortion_model;  ///< plumb_bob, rational_polynomial, … ("" when D is empty)
  std::vector<double> d;         ///< distortion coefficients in the model's order
  std::array<double, 9> k{};     ///< row-major 3 × 3 camera matrix
};

/// The topics read; TUM's RGB-D benchmark bags use these names.
struct BagTopics {
  std::string colour = "/camera/rgb/image_color";
  std::string depth = "/camera/depth/image";
  std::string camera_info = "/camera/rgb/camera_info";
};

/// Which image stream of the bag.
enum class Stream { colour, depth };

/// An open bag with the timestamps of every colour and depth message (read once when opening) and the first
/// camera_info message. Images are read again, one at a time, by image().
class BagReader {
 public:
  /// Opens `path` and indexes the topics. Throws BagReadError when the file is not a readable bag, a message does
  /// not deserialise, the colour or depth topic has no sensor_msgs/Image messages, or a topic has another type.
  BagReader(const std::string& path, const BagTopics& topics);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  /// Header stamps of the stream's messages in bag order, seconds.
  const std::vector<double>& stamps(Stream stream) const;
  /// Message i of the stream (its index in stamps()). Throws BagReadError when it no longer deserialises.
  BagImage image(Stream stream, std::size_t i) const;
  /// The first camera_info message, if the topic has one.
  const std::optional<BagCameraInfo>& cameraInfo() const;
  /// The topic a stream reads.
  const std::string& topic(Stream stream) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hnav::slam::bag
