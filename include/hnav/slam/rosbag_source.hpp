#pragma once
/// @file
/// TUM RGB-D rosbags as a frame source of `hnav slam run` (library hnav_slam_rosbag, built with ROS 1's rosbag;
/// the slam module itself knows no ROS). Colour from sensor_msgs/Image rgb8 / bgr8 (also rgba8, bgra8, mono8),
/// depth 32FC1 in metres (TUM's; NaN, infinities and negatives are no reading) or 16UC1 in millimetres, each
/// colour message paired with the depth message nearest in header time, intrinsics from the first camera_info.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hnav/slam/frame_source.hpp"
#include "hnav/slam/sequence.hpp"

namespace hnav::slam {

/// The topics of a TUM RGB-D benchmark bag.
struct TumBagTopics {
  std::string colour = "/camera/rgb/image_color";   ///< sensor_msgs/Image, rgb8
  std::string depth = "/camera/depth/image";        ///< sensor_msgs/Image, 32FC1 metres
  std::string camera_info = "/camera/rgb/camera_info";  ///< sensor_msgs/CameraInfo of the colour camera
};

/// Intrinsics from a camera_info message: fx fy cx cy of K, plumb_bob (or rational_polynomial with k4..k6 = 0)
/// distortion k1 k2 p1 p2 k3, the image size; depth_scale is TUM's 5000 (only 16-bit PNG depth uses it).
/// Throws InputError naming `source` for another distortion model or intrinsics that are not valid.
features::CameraIntrinsics cameraFromInfo(double fx, double fy, double cx, double cy, int width, int height,
                                          const std::string& distortion_model, const std::vector<double>& d,
                                          const std::string& source);

/// Opens a TUM RGB-D bag: indexes its colour and depth messages (reading each once), pairs them within
/// `options.association_s` and keeps the first_frame / max_frames selection. `camera`: the intrinsics to use;
/// nullptr: the bag's camera_info. Throws InputError naming the bag for a file that is not a readable bag, a
/// missing topic, no camera_info without `camera`, or no colour message with a depth message close enough;
/// load() throws InputError naming the bag, topic and message for an encoding it does not read, a data array
/// shorter than step × height, or colour and depth of different sizes.
std::unique_ptr<FrameSource> openTumBag(const std::filesystem::path& bag, const features::CameraIntrinsics* camera,
                                        const SequenceOptions& options, const TumBagTopics& topics = {});

/// `hnav slam run SEQ`'s source: a rosbag when SEQ is a file (camera_file optional), else a TUM sequence
/// directory (openSequenceDirectory).
std::unique_ptr<FrameSource> openSequenceOrBag(const std::filesystem::path& sequence,
                                               const std::filesystem::path& camera_file, const SequenceOptions& options);

}  // namespace hnav::slam
