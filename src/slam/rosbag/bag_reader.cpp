// TUM RGB-D rosbags read with librosbag (C++17: ROS 1's headers). Every ROS or rosbag exception becomes a
// BagReadError, so the C++20 side sees plain types and one error type.

#include "bag_reader.hpp"

#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <exception>

namespace hnav::slam::bag {

struct BagReader::Impl {
  rosbag::Bag bag;
  BagTopics topics;
  std::vector<rosbag::MessageInstance> messages[2];  // colour, depth, in bag order
  std::vector<double> stamps[2];
  std::optional<BagCameraInfo> camera_info;
};

namespace {

std::size_t index(Stream stream) { return stream == Stream::colour ? 0 : 1; }

// A name read from the bag, fit for a one-line message: bytes outside printable ASCII become '?'.
std::string printable(std::string text) {
  for (char& c : text) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  return text;
}

// The message as `Message`, or a BagReadError naming the topic when it holds another type or does not deserialise.
template <class Message>
boost::shared_ptr<Message> instantiate(const rosbag::MessageInstance& m) {
  const std::string expected = ros::message_traits::DataType<Message>::value();
  if (m.getDataType() != expected) {
    throw BagReadError("topic " + printable(m.getTopic()) + " holds " + printable(m.getDataType()) +
                       " messages, not " + expected);
  }
  boost::shared_ptr<Message> message;
  try {
    message = m.instantiate<Message>();
  } catch (const std::exception& e) {
    throw BagReadError("a message on " + printable(m.getTopic()) + " does not deserialise (" + printable(e.what()) +
                       ")");
  }
  if (!message) throw BagReadError("topic " + printable(m.getTopic()) + " holds another definition of " + expected);
  return message;
}

// Seconds of a header stamp; the bag's receive time when the header carries none.
double stampOf(const ros::Time& header, const rosbag::MessageInstance& m) {
  return header.isZero() ? m.getTime().toSec() : header.toSec();
}

BagCameraInfo cameraInfoOf(const sensor_msgs::CameraInfo& info) {
  BagCameraInfo out;
  out.width = info.width;
  out.height = info.height;
  out.distortion_model = printable(info.distortion_model);
  out.d = info.D;
  std::copy(info.K.begin(), info.K.end(), out.k.begin());
  return out;
}

}  // namespace

BagReader::BagReader(const std::string& path, const BagTopics& topics) : impl_(std::make_unique<Impl>()) {
  // ROS's header parser also logs what it throws; the exception alone becomes the one error line.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  impl_->topics = topics;
  try {
    impl_->bag.open(path, rosbag::bagmode::Read);
    rosbag::View view(impl_->bag, rosbag::TopicQuery({topics.colour, topics.depth, topics.camera_info}));
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == topics.camera_info) {
        if (!impl_->camera_info) impl_->camera_info = cameraInfoOf(*instantiate<sensor_msgs::CameraInfo>(m));
        continue;
      }
      const std::size_t s = m.getTopic() == topics.colour ? 0 : 1;
      const boost::shared_ptr<sensor_msgs::Image> image = instantiate<sensor_msgs::Image>(m);
      impl_->messages[s].push_back(m);
      impl_->stamps[s].push_back(stampOf(image->header.stamp, m));
    }
  } catch (const BagReadError&) {
    throw;
  } catch (const std::exception& e) {
    throw BagReadError("not a readable rosbag (" + printable(e.what()) + ")");
  }
  for (const Stream stream : {Stream::colour, Stream::depth}) {
    if (impl_->messages[index(stream)].empty()) throw BagReadError("no messages on topic " + topic(stream));
  }
}

BagReader::~BagReader() = default;

const std::vector<double>& BagReader::stamps(Stream stream) const { return impl_->stamps[index(stream)]; }

const std::optional<BagCameraInfo>& BagReader::cameraInfo() const { return impl_->camera_info; }

const std::string& BagReader::topic(Stream stream) const {
  return stream == Stream::colour ? impl_->topics.colour : impl_->topics.depth;
}

BagImage BagReader::image(Stream stream, std::size_t i) const {
  const rosbag::MessageInstance& m = impl_->messages[index(stream)].at(i);
  boost::shared_ptr<sensor_msgs::Image> message;
  try {
    message = instantiate<sensor_msgs::Image>(m);
  } catch (const BagReadError&) {
    throw;
  } catch (const std::exception& e) {
    throw BagReadError("message " + std::to_string(i) + " on " + printable(m.getTopic()) + " does not read (" +
                       printable(e.what()) + ")");
  }
  BagImage out;
  out.stamp = impl_->stamps[index(stream)][i];
  out.width = message->width;
  out.height = message->height;
  out.step = message->step;
  out.encoding = printable(message->encoding);  // only names it in messages: a real encoding is ASCII
  out.big_endian = message->is_bigendian != 0;
  out.data = std::move(message->data);
  return out;
}

}  // namespace hnav::slam::bag
