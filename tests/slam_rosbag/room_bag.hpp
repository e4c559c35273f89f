#pragma once
// The synthetic room walk (tests/slam/synthetic_room.hpp) written both as a TUM directory and as a TUM rosbag,
// and checks shared by the rosbag tests.

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "bag_writer.hpp"
#include "hnav/core/error.hpp"
#include "hnav/slam/rosbag_source.hpp"
#include "synthetic_room.hpp"

namespace hnav::slam::testing {

inline const TumBagTopics kTopics;

inline features::CameraIntrinsics smallCamera() { return roomCamera(320, 240); }

/// The colour of a frame as an rgb8 message.
inline TestImage colourMessage(const features::RgbdFrame& frame, double stamp) {
  cv::Mat rgb;
  cv::cvtColor(frame.bgr, rgb, cv::COLOR_BGR2RGB);
  TestImage m{stamp, static_cast<std::uint32_t>(rgb.cols), static_cast<std::uint32_t>(rgb.rows),
                       static_cast<std::uint32_t>(rgb.cols * 3), "rgb8", {}};
  m.data.assign(rgb.data, rgb.data + rgb.total() * 3);
  return m;
}

/// The depth of a frame as TUM's 32FC1 message: metres, NaN where there is no reading.
inline TestImage depthMessage(const features::RgbdFrame& frame, double stamp) {
  cv::Mat metres = frame.depth_m.clone();
  metres.forEach<float>([](float& z, const int*) {
    if (z == 0.0f) z = std::numeric_limits<float>::quiet_NaN();
  });
  TestImage m{stamp, static_cast<std::uint32_t>(metres.cols), static_cast<std::uint32_t>(metres.rows),
                       static_cast<std::uint32_t>(metres.cols * 4), "32FC1", {}};
  m.data.resize(metres.total() * 4);
  std::memcpy(m.data.data(), metres.data, m.data.size());
  return m;
}

inline TestCameraInfo infoOf(const features::CameraIntrinsics& c) {
  TestCameraInfo info;
  info.width = static_cast<std::uint32_t>(c.width);
  info.height = static_cast<std::uint32_t>(c.height);
  info.k = {c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0};
  return info;
}

/// The room walk written as a TUM directory (dir/seq) and, frame for frame as decoded from it, as a TUM bag
// (dir/room.bag; depth 5 ms after each colour image, like the Kinect's streams). Returns the colour stamps.
inline std::vector<double> writeRoom(const std::filesystem::path& dir, int count, bool with_info = true) {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < count; ++k) poses.push_back(roomPose(k));
  const std::vector<double> times = writeRoomSequence(dir / "seq", poses, smallCamera());
  const std::vector<features::FramePaths> paths = features::readTumSequence(dir / "seq");
  TestBagWriter bag((dir / "room.bag").string());
  if (with_info) bag.cameraInfo(kTopics.camera_info, infoOf(smallCamera()));
  for (const features::FramePaths& p : paths) {
    const features::RgbdFrame frame = features::loadRgbdFrame(p.rgb, p.depth, smallCamera());
    bag.image(kTopics.depth, depthMessage(frame, p.timestamp + 0.005));
    bag.image(kTopics.colour, colourMessage(frame, p.timestamp));
  }
  return times;
}

/// Expects `what` to throw an InputError whose source names `file` and whose detail contains `needle`.
template <class F>
inline void expectInputError(F&& what, const std::filesystem::path& file, const std::string& needle) {
  try {
    what();
    ADD_FAILURE() << "no InputError for " << file;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source().rfind(file.string(), 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace hnav::slam::testing
