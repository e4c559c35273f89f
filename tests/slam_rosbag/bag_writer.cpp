// TestBagWriter on rosbag::Bag (C++17, ROS 1's headers).

#include "bag_writer.hpp"

#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>

#include <algorithm>

namespace hnav::slam::testing {
namespace {

// A bag's receive time: the stamp, or the earliest a bag holds for a message without one.
ros::Time bagTime(double stamp) { return stamp > 0.0 ? ros::Time(stamp) : ros::TIME_MIN; }

}  // namespace

struct TestBagWriter::Impl {
  rosbag::Bag bag;
};

TestBagWriter::TestBagWriter(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->bag.open(path, rosbag::bagmode::Write);
}

TestBagWriter::~TestBagWriter() { close(); }

void TestBagWriter::image(const std::string& topic, const TestImage& image) {
  sensor_msgs::Image message;
  message.header.stamp = ros::Time(image.stamp);
  message.header.frame_id = "openni_rgb_optical_frame";
  message.width = image.width;
  message.height = image.height;
  message.step = image.step;
  message.encoding = image.encoding;
  message.data = image.data;
  impl_->bag.write(topic, bagTime(image.stamp), message);
}

void TestBagWriter::cameraInfo(const std::string& topic, const TestCameraInfo& info) {
  sensor_msgs::CameraInfo message;
  message.header.stamp = ros::Time(info.stamp);
  message.width = info.width;
  message.height = info.height;
  message.distortion_model = info.distortion_model;
  message.D = info.d;
  std::copy(info.k.begin(), info.k.end(), message.K.begin());
  impl_->bag.write(topic, bagTime(info.stamp), message);
}

void TestBagWriter::text(const std::string& topic, double stamp, const std::string& text) {
  std_msgs::String message;
  message.data = text;
  impl_->bag.write(topic, bagTime(stamp), message);
}

void TestBagWriter::close() {
  if (impl_->bag.isOpen()) impl_->bag.close();
}

}  // namespace hnav::slam::testing
