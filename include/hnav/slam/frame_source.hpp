#pragma once
/// @file
/// Where `hnav slam run` takes its RGB-D frames from: a TUM sequence directory (here) or a TUM rosbag
/// (hnav/slam/rosbag_source.hpp, built with ROS). runSequence reads every source the same way, so the same frames
/// give the same trajectory whichever container they came in.

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hnav/features/rgbd_frame.hpp"

namespace hnav::slam {

/// A sequence of timestamped RGB-D frames, each colour image paired with the depth image nearest in time.
/// load() may run on a second thread while the caller reads timestamps (never two loads at once).
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Frames in the source (after the first / max frame selection it was opened with); at least one.
  virtual std::size_t size() const = 0;
  /// Colour timestamp of frame i, seconds.
  virtual double timestamp(std::size_t i) const = 0;
  /// Decodes frame i (colour BGR, depth metres, the camera). Throws InputError naming where the frame is stored.
  virtual features::RgbdFrame load(std::size_t i) const = 0;
  /// Throws InputError about frame i, naming where it is stored (list file and line, or bag and topic).
  [[noreturn]] virtual void fail(std::size_t i, const std::string& what) const = 0;
  /// The directory or file, for reports.
  virtual const std::filesystem::path& path() const = 0;
};

/// The indices [first, first + count) of `total` frames that a run with `first_frame` and `max_frames` (0: all)
/// uses. Throws InputError naming `source` when nothing is left after skipping.
std::pair<std::size_t, std::size_t> selectFrames(std::size_t total, std::size_t first_frame, std::size_t max_frames,
                                                 const std::string& source);

/// A TUM RGB-D sequence directory (rgb.txt, depth.txt, the images they list) with the camera given.
class TumDirectorySource final : public FrameSource {
 public:
  /// Reads the lists, pairs colour and depth within `association_s` seconds, keeps the selected frames and checks
  /// that each of their images exists (InputError naming the list file and line otherwise).
  TumDirectorySource(std::filesystem::path dir, const features::CameraIntrinsics& camera, double association_s,
                     std::size_t first_frame, std::size_t max_frames);
  std::size_t size() const override { return paths_.size(); }
  double timestamp(std::size_t i) const override { return paths_[i].timestamp; }
  features::RgbdFrame load(std::size_t i) const override;
  [[noreturn]] void fail(std::size_t i, const std::string& what) const override;
  const std::filesystem::path& path() const override { return dir_; }

 private:
  std::filesystem::path dir_;
  features::CameraIntrinsics camera_;
  std::vector<features::FramePaths> paths_;
};

}  // namespace hnav::slam
