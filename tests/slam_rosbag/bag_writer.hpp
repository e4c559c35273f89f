#pragma once
// Writes small rosbags for the rosbag tests with rosbag's own C++ API. Compiled as C++17 (ROS 1's headers); this
// header names no ROS type, so the C++20 tests use it directly.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hnav::slam::testing {

/// A sensor_msgs/Image to write: `step` bytes per row.
struct TestImage {
  double stamp = 0.0;  ///< header stamp, seconds
  std::uint32_t width = 0, height = 0, step = 0;
  std::string encoding;
  std::vector<std::uint8_t> data;
};

/// A sensor_msgs/CameraInfo to write.
struct TestCameraInfo {
  double stamp = 0.0;
  std::uint32_t width = 0, height = 0;
  std::string distortion_model = "plumb_bob";
  std::vector<double> d = {0, 0, 0, 0, 0};
  std::array<double, 9> k{};
};

/// An open bag being written (closed by the destructor or close()).
class TestBagWriter {
 public:
  explicit TestBagWriter(const std::string& path);
  ~TestBagWriter();
  TestBagWriter(const TestBagWriter&) = delete;
  TestBagWriter& operator=(const TestBagWriter&) = delete;
  void image(const std::string& topic, const TestImage& image);
  void cameraInfo(const std::string& topic, const TestCameraInfo& info);
  /// A std_msgs/String message (a topic of the wrong type).
  void text(const std::string& topic, double stamp, const std::string& text);
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hnav::slam::testing
