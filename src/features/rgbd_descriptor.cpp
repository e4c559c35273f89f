#include "hnav/features/rgbd_descriptor.hpp"

#include <ctime>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "features/haar_orientation.hpp"
#include "features/lab.hpp"
#include "hnav/features/tiled_integral_image.hpp"

namespace hnav::features {
namespace {

constexpr int kTile = TiledIntegralImage::kTile;

// Thread CPU time in seconds (the step timings of Table 4.4 stay meaningful on a shared machine).
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The descriptor's integer channels of n pixels: depth in mm, 100·L*, 100·(a* + 128), 100·(b* + 128).
void convertPixels(const std::uint8_t* bgr, const float* depth_m, int n, std::int32_t* out) {
  const LabFixedTables& t = labFixedTables();
  for (int x = 0; x < n; ++x) {
    const float mm = std::min(depth_m[x] * 1000.0f, 65535.0f);
    out[4 * x] = mm > 0.0f ? static_cast<std::int32_t>(mm + 0.5f) : 0;
    t.convert(bgr[3 * x], bgr[3 * x + 1], bgr[3 * x + 2], out + 4 * x + 1);
  }
}

// The channels of the tile with origin (x0, y0), kTile × kTile pixels, 0 outside the image.
void convertTile(const RgbdFrame& frame, int x0, int y0, std::int32_t* out) {
  const int n = std::min(kTile, frame.width() - x0);
  for (int r = 0; r < kTile; ++r) {
    std::int32_t* row = out + static_cast<std::size_t>(r) * kTile * 4u;
    if (y0 + r >= frame.height()) {
      std::fill_n(row, kTile * 4, 0);
      continue;
    }
    convertPixels(frame.bgr.ptr<std::uint8_t>(y0 + r) + 3 * x0, frame.depth_m.ptr<float>(y0 + r) + x0, n, row);
    std::fill(row + 4 * n, row + 4 * kTile, 0);
  }
}

// The four channel sums of the (2·half + 1)² window at (x, y), clipped to the image.
Lanes4 windowSums(const IntegralImage& s, int x, int y, int half) {
  const int x0 = std::clamp(x - half, 0, s.width()), x1 = std::clamp(x + half + 1, 0, s.width());
  const int y0 = std::clamp(y - half, 0, s.height()), y1 = std::clamp(y + half + 1, 0, s.height());
  Lanes4 a, b, d, e;
  __builtin_memcpy(&a, s.corners(x0, y0), sizeof a);
  __builtin_memcpy(&b, s.corners(x1, y0), sizeof b);
  __builtin_memcpy(&d, s.corners(x0, y1), sizeof d);
  __builtin_memcpy(&e, s.corners(x1, y1), sizeof e);
  return e - b - d + a;  // 0 when the clipped window is empty
}
Lanes4 windowSums(const TiledIntegralImage& s, int x, int y, int half) { return s.windowSums(x, y, half); }

// Corner readers of channel 1 (L*) for the orientation.
struct WholeL {
  const IntegralImage& s;
  std::uint32_t operator()(int x, int y, int, int) const { return s.corner(x, y, 1); }
};
struct TiledL {
  const TiledIntegralImage& s;
  std::uint32_t operator()(int x, int y, int, int py) const { return s.at(x, y, py)[1]; }
};
WholeL lReader(const IntegralImage& s) { return {s}; }
TiledL lReader(const TiledIntegralImage& s) { return {s}; }

// Scratch memory of one thread, kept between compute() calls so each frame does not page in fresh buffers.
struct Workspace {
  std::vector<std::uint8_t> marked;
  std::vector<std::int32_t> tile_values;
  TiledIntegralImage tiled;
  cv::Mat values;
  IntegralImage whole;
};
Workspace& workspace() {
  static thread_local Workspace w;
  return w;
}

}  // namespace

bool RgbdDescriptorOptions::isValid(std::string* why) const {
  auto fail = [&](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (window_px < 1 || window_px % 2 == 0 || window_px > 15) return fail("window_px must be odd, 1..15");
  if (!(min_patch_px >= 1 && min_patch_px <= max_patch_px && max_patch_px <= 64)) {
    return fail("patch sides must satisfy 1 <= min_patch_px <= max_patch_px <= 64");
  }
  if (!(pattern_sigma > 0 && pattern_sigma <= 1)) return fail("pattern_sigma must be in (0, 1]");
  if (!(min_pair_separation >= 0 && min_pair_separation < 0.5)) return fail("min_pair_separation must be in [0, 0.5)");
  if (!(orientation_radius > 0 && orientation_radius <= 1.5)) return fail("orientation_radius must be in (0, 1.5]");
  if (!orientation.isValid(why)) return false;
  if (depth_search_radius < 0 || depth_search_radius > 32) return fail("depth_search_radius must be 0..32");
  if (!(keypoint_reference_size > 0) || !std::isfinite(keypoint_reference_size)) {
    return fail("keypoint_reference_size must be positive");
  }
  if (!(max_tiled_fraction >= 0.0 && max_tiled_fraction <= 2.0)) return fail("max_tiled_fraction must be in [0, 2]");
  return true;
}

nlohmann::json RgbdDescriptorTimings::toJson() const {
  return {{"lab_s", lab_s}, {"integral_s", integral_s}, {"orientation_s", orientation_s}, {"tests_s", tests_s},
          {"descriptors", descriptors}, {"tiled_calls", tiled_calls}, {"whole_image_calls", whole_image_calls},
          {"marked_tile_fraction", marked_tile_fraction}};
}

RgbdDescriptor::RgbdDescriptor(RgbdDescriptorOptions options) : options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw std::invalid_argument("RgbdDescriptorOptions: " + why);
  const double patch = options_.max_patch_px;
  pattern_ = gaussianPattern(64, patch, options_.pattern_sigma * patch, options_.min_pair_separation * patch,
                             options_.seed);
  for (const PointPair& p : pattern_) {
    pattern_radius_ = std::max({pattern_radius_, std::hypot(static_cast<double>(p.x1), static_cast<double>(p.y1)),
                                std::hypot(static_cast<double>(p.x2), static_cast<double>(p.y2))});
  }
}

cv::Mat RgbdDescriptor::channels(const RgbdFrame& frame) {
  cv::Mat out(frame.bgr.size(), CV_32SC4);
  for (int y = 0; y < frame.bgr.rows; ++y) {
    convertPixels(frame.bgr.ptr<std::uint8_t>(y), frame.depth_m.ptr<float>(y), frame.bgr.cols, out.ptr<std::int32_t>(y));
  }
  return out;
}

double RgbdDescriptor::orientation(const IntegralImage& integral, double x, double y, double patch_px) const {
  return haarOrientation(integral, 1, x, y, options_.orientation_radius * patch_px, options_.orientation);
}

cv::Mat RgbdDescriptor::compute(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints) const {
  return computeTimed(frame, keypoints, nullptr);
}

int RgbdDescriptor::windowHalf(double level) const {
  return std::max(0, detail::roundToInt(options_.window_px / 2 * level));
}

RgbdDescriptor::Footprint RgbdDescriptor::footprint(float x, float y, double patch_px, double level) const {
  // Orientation: samples at round(x + i·s), |i| ≤ steps, each the centre of a square of side 2·half.
  const double s = std::max(options_.orientation_radius * patch_px / options_.orientation.steps, 0.5);
  const int h = std::max(1, detail::roundToInt(options_.orientation.wavelet * s / 2.0));
  const double reach = options_.orientation.steps * s;
  Footprint f{detail::roundToInt(x - reach) - h, detail::roundToInt(y - reach) - h,
              detail::roundToInt(x + reach) + h, detail::roundToInt(y + reach) + h};
  // Tests: window centres within the pattern's radius (scaled, any rotation, rounded) of the keypoint's pixel.
  const int cx = detail::roundToInt(x), cy = detail::roundToInt(y);
  const int t = static_cast<int>(std::ceil(pattern_radius_ * patch_px / options_.max_patch_px)) + 1 + windowHalf(level);
  f.x0 = std::min(f.x0, cx - t), f.y0 = std::min(f.y0, cy - t);
  f.x1 = std::max(f.x1, cx + t + 1), f.y1 = std::max(f.y1, cy + t + 1);
  return f;
}

template <class Integral>
void RgbdDescriptor::describe(const Integral& integral, const cv::KeyPoint& k, double side, double level,
                              double angle, std::uint8_t* row) const {
  const double scale = side / options_.max_patch_px;
  const double c = std::cos(angle) * scale, s = std::sin(angle) * scale;
  const int cx = detail::roundToInt(k.pt.x), cy = detail::roundToInt(k.pt.y);
  const int half = windowHalf(level);
  for (int j = 0; j < 64; ++j) {
    const PointPair& p = pattern_[static_cast<std::size_t>(j)];
    const Lanes4 w1 = windowSums(integral, cx + detail::roundToInt(c * p.x1 - s * p.y1),
                                 cy + detail::roundToInt(s * p.x1 + c * p.y1), half);
    const Lanes4 w2 = windowSums(integral, cx + detail::roundToInt(c * p.x2 - s * p.y2),
                                 cy + detail::roundToInt(s * p.x2 + c * p.y2), half);
    // Fig. 4.2: bits 0–63 depth, 64–127 L*, 128–191 a*, 192–255 b*; bit = 1 when window 1's sum is smaller.
    const auto smaller = w1 < w2;
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << (j % 8));
    for (int ch = 0; ch < 4; ++ch) {
      if (smaller[ch] != 0) row[ch * 8 + j / 8] |= bit;
    }
  }
}

template <class Integral>
double RgbdDescriptor::describeAll(const Integral& integral, std::vector<cv::KeyPoint>& keypoints,
                                   std::vector<Planned>& plan, cv::Mat& descriptors) const {
  const auto reader = lReader(integral);
  for (Planned& p : plan) {
    const cv::KeyPoint& k = keypoints[p.index];
    p.angle = detail::haarOrientationWith(reader, integral.width(), integral.height(), k.pt.x, k.pt.y,
                                          options_.orientation_radius * p.side, options_.orientation);
  }
  const double t = threadSeconds();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    describe(integral, keypoints[plan[i].index], plan[i].side, plan[i].level, plan[i].angle,
             descriptors.ptr<std::uint8_t>(static_cast<int>(i)));
  }
  return t;
}

cv::Mat RgbdDescriptor::computeTimed(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints,
                                     RgbdDescriptorTimings* timings) const {
  const double t0 = threadSeconds();
  if (keypoints.empty()) {
    keypoints.clear();
    return cv::Mat(0, 32, CV_8U);
  }
  Workspace& w = workspace();
  // The keypoints with a depth reading nearby, their patch sides and scales, and the tiles they touch.
  std::vector<Planned> plan;
  plan.reserve(keypoints.size());
  const int tiles_x = TiledIntegralImage::tilesAcross(frame.width());
  const int tiles_y = TiledIntegralImage::tilesDown(frame.height());
  w.marked.assign(static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y), 0);
  int marked = 0;
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    const cv::KeyPoint& k = keypoints[i];
    if (!(std::abs(k.pt.x) < 1e6f && std::abs(k.pt.y) < 1e6f)) continue;
    const int cx = detail::roundToInt(k.pt.x), cy = detail::roundToInt(k.pt.y);
    if (cx < 0 || cy < 0 || cx >= frame.width() || cy >= frame.height()) continue;
    const float z = keypointDepth(frame.depth_m, k.pt.x, k.pt.y, options_.depth_search_radius);
    if (!(z > 0.0f)) continue;
    const double level = options_.keypoint_scale && k.size > 0 ? k.size / options_.keypoint_reference_size : 1.0;
    const double side = depthScaledPatch(z, options_.min_patch_px, options_.max_patch_px) * level;
    plan.push_back({i, side, level});
    const Footprint f = footprint(k.pt.x, k.pt.y, side, level);
    const int tx0 = std::max(0, f.x0) / kTile, ty0 = std::max(0, f.y0) / kTile;
    const int tx1 = (std::min(frame.width(), f.x1) - 1) / kTile, ty1 = (std::min(frame.height(), f.y1) - 1) / kTile;
    for (int ty = ty0; ty <= ty1; ++ty) {
      for (int tx = tx0; tx <= tx1; ++tx) {
        std::uint8_t& m = w.marked[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) + static_cast<std::size_t>(tx)];
        marked += m == 0 ? 1 : 0;
        m = 1;
      }
    }
  }
  const bool tiled = marked < options_.max_tiled_fraction * tiles_x * tiles_y;
  cv::Mat descriptors = cv::Mat::zeros(static_cast<int>(plan.size()), 32, CV_8U);
  double t1 = 0.0, t2 = 0.0, t3 = 0.0;
  if (tiled) {
    // L*a*b* and depth in mm on the marked tiles only, then the integral images of those tiles.
    const std::size_t per_tile = static_cast<std::size_t>(kTile) * kTile * 4u;
    if (w.tile_values.size() < per_tile * static_cast<std::size_t>(marked)) {
      w.tile_values.resize(per_tile * static_cast<std::size_t>(marked));
    }
    std::size_t next = 0;
    for (int ty = 0; ty < tiles_y; ++ty) {
      for (int tx = 0; tx < tiles_x; ++tx) {
        if (w.marked[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) + static_cast<std::size_t>(tx)] == 0) continue;
        convertTile(frame, tx * kTile, ty * kTile, w.tile_values.data() + per_tile * next++);
      }
    }
    t1 = threadSeconds();
    next = 0;
    w.tiled.build(frame.width(), frame.height(), w.marked,
                  [&](int, int) { return w.tile_values.data() + per_tile * next++; });
    t2 = threadSeconds();
    t3 = describeAll(w.tiled, keypoints, plan, descriptors);
  } else {
    w.values.create(frame.bgr.size(), CV_32SC4);
    for (int y = 0; y < frame.height(); ++y) {
      convertPixels(frame.bgr.ptr<std::uint8_t>(y), frame.depth_m.ptr<float>(y), frame.width(),
                    w.values.ptr<std::int32_t>(y));
    }
    t1 = threadSeconds();
    w.whole.assign(w.values);
    t2 = threadSeconds();
    t3 = describeAll(w.whole, keypoints, plan, descriptors);
  }
  std::vector<cv::KeyPoint> kept;
  kept.reserve(plan.size());
  for (const Planned& p : plan) {
    cv::KeyPoint k = keypoints[p.index];
    k.angle = static_cast<float>(p.angle * 180.0 / M_PI);
    if (k.angle < 0) k.angle += 360.0f;
    k.size = static_cast<float>(p.side);
    kept.push_back(k);
  }
  const double t4 = threadSeconds();
  keypoints = std::move(kept);
  if (timings != nullptr) {
    // The keypoint planning (depth lookup, footprints) counts with the colour conversion.
    timings->lab_s += (t1 - t0);
    timings->integral_s += (t2 - t1);
    timings->orientation_s += (t3 - t2);
    timings->tests_s += (t4 - t3);
    timings->descriptors += descriptors.rows;
    (tiled ? timings->tiled_calls : timings->whole_image_calls) += 1;
    timings->marked_tile_fraction = static_cast<double>(marked) / (static_cast<double>(tiles_x) * tiles_y);
  }
  return descriptors;
}

}  // namespace hnav::features
