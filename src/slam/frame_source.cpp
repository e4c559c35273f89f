// The frames of a TUM sequence directory for runSequence, and the first / max frame selection every source shares.

#include "hnav/slam/frame_source.hpp"

#include "hnav/core/error.hpp"

namespace hnav::slam {

std::pair<std::size_t, std::size_t> selectFrames(std::size_t total, std::size_t first_frame, std::size_t max_frames,
                                                 const std::string& source) {
  if (first_frame >= total) {
    throw InputError(source, "the sequence has " + std::to_string(total) + " frames, none after skipping " +
                                 std::to_string(first_frame));
  }
  std::size_t count = total - first_frame;
  if (max_frames > 0 && count > max_frames) count = max_frames;
  return {first_frame, count};
}

TumDirectorySource::TumDirectorySource(std::filesystem::path dir, const features::CameraIntrinsics& camera,
                                       double association_s, std::size_t first_frame, std::size_t max_frames)
    : dir_(std::move(dir)), camera_(camera) {
  std::vector<features::FramePaths> all = features::readTumSequence(dir_, association_s);
  const auto [first, count] = selectFrames(all.size(), first_frame, max_frames, (dir_ / "rgb.txt").string());
  paths_.assign(all.begin() + static_cast<std::ptrdiff_t>(first),
                all.begin() + static_cast<std::ptrdiff_t>(first + count));
  for (const features::FramePaths& p : paths_) {
    if (!std::filesystem::is_regular_file(p.rgb)) {
      throw InputError((dir_ / "rgb.txt").string(), p.rgb.string() + ": image file not found", p.rgb_line);
    }
    if (!std::filesystem::is_regular_file(p.depth)) {
      throw InputError((dir_ / "depth.txt").string(), p.depth.string() + ": image file not found", p.depth_line);
    }
  }
}

features::RgbdFrame TumDirectorySource::load(std::size_t i) const {
  const features::FramePaths& p = paths_[i];
  try {
    return features::loadRgbdFrame(p.rgb, p.depth, camera_);
  } catch (const InputError& e) {
    // The list file and line that named the image the error is about.
    const bool depth = e.source() == p.depth.string();
    const std::filesystem::path list = dir_ / (depth ? "depth.txt" : "rgb.txt");
    const std::filesystem::path& image = depth ? p.depth : p.rgb;
    throw InputError(list.string(), image.filename().string() + ": " + e.detail(), depth ? p.depth_line : p.rgb_line);
  }
}

void TumDirectorySource::fail(std::size_t i, const std::string& what) const {
  const features::FramePaths& p = paths_[i];
  throw InputError((dir_ / "rgb.txt").string(), p.rgb.filename().string() + ": " + what, p.rgb_line);
}

}  // namespace hnav::slam
