// TUM RGB-D sequence lists (rgb.txt, depth.txt) and the association of colour and depth by timestamp.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/features/rgbd_frame.hpp"

namespace hnav::features {
namespace {

struct Stamped {
  double t;
  std::filesystem::path file;
  int line;
};

std::vector<Stamped> readList(const std::filesystem::path& dir, const char* name) {
  const std::filesystem::path path = dir / name;
  const std::string text = readFile(path);
  std::istringstream in(text);
  std::string line;
  std::vector<Stamped> out;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    Stamped s{0.0, {}, number};
    std::string stamp, file;
    fields >> stamp >> file;
    const char* end = stamp.data() + stamp.size();
    const auto parsed = std::from_chars(stamp.data(), end, s.t);
    if (file.empty() || parsed.ec != std::errc() || parsed.ptr != end || !std::isfinite(s.t)) {
      throw InputError(path.string(), "expected 'timestamp file' (a numeric timestamp, then the image file)", number);
    }
    s.file = dir / file;
    out.push_back(s);
  }
  if (out.empty()) throw InputError(path.string(), "lists no images");
  std::sort(out.begin(), out.end(), [](const Stamped& a, const Stamped& b) { return a.t < b.t; });
  return out;
}

}  // namespace

std::vector<FramePaths> readTumSequence(const std::filesystem::path& dir, double max_dt_s) {
  const std::vector<Stamped> rgb = readList(dir, "rgb.txt"), depth = readList(dir, "depth.txt");
  std::vector<FramePaths> frames;
  for (const Stamped& c : rgb) {
    auto it = std::lower_bound(depth.begin(), depth.end(), c.t, [](const Stamped& d, double t) { return d.t < t; });
    const Stamped* best = nullptr;
    if (it != depth.end()) best = &*it;
    if (it != depth.begin() && (best == nullptr || c.t - std::prev(it)->t < best->t - c.t)) best = &*std::prev(it);
    if (best != nullptr && std::abs(best->t - c.t) <= max_dt_s) frames.push_back({c.file, best->file, c.t, c.line, best->line});
  }
  if (frames.empty()) {
    throw InputError((dir / "depth.txt").string(), "no depth image within " + std::to_string(max_dt_s) +
                                                       " s of any colour image");
  }
  return frames;
}

}  // namespace hnav::features
