#include "hnav/features/rgbd_descriptor.hpp"

#include <ctime>
#include <algorithm>
#include <cmath>
#include <chrono>
#include <stdexcept>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

#include "features/haar_orientation.hpp"
#include "features/rgbd_kernels.hpp"
#include "hnav/core/error.hpp"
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

// Processor ticks, to split the fused per-tile work into its two steps for Table 4.4.
std::uint64_t ticks() {
#if defined(__x86_64__) || defined(__i386__)
  return __rdtsc();
#else
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

// Ticks when timed, else 0 without reading the counter.
std::uint64_t tick(bool timed) { return timed ? ticks() : std::uint64_t{0}; }

}  // namespace

// Scratch memory of one thread, kept between compute() calls so each frame does not page in fresh buffers, and
// the steps of RgbdDescriptor::computeTimed on it (a friend, so it may read the descriptor's private plan types).
struct RgbdDescriptorWorkspace {
  std::vector<RgbdDescriptor::Planned> plan;
  std::vector<RgbdDescriptor::Footprint> footprints;
  std::vector<std::uint32_t> band_first, band_next, band_order;  // keypoints bucketed by their last band
  std::vector<int> band_of;
  std::vector<std::uint8_t> marked;
  std::vector<std::int32_t> tile_values;
  TiledIntegralImage tiled;
  cv::Mat values;
  IntegralImage whole;
  detail::CornerGrid grid;  // the integral the orientation and tests read

  // Plans the keypoints with a depth reading nearby (patch side, scale, footprint) and marks the tiles they
  // touch; returns the number of marked tiles.
  int planKeypoints(const RgbdDescriptor& d, const RgbdFrame& frame, const std::vector<cv::KeyPoint>& keypoints);
  // Orientation (L* channel values are below 2^20, lab.hpp) and tests of planned keypoint i.
  void orient(const RgbdDescriptor& d, const std::vector<cv::KeyPoint>& keypoints, std::size_t i);
  void test(const RgbdDescriptor& d, const std::vector<cv::KeyPoint>& keypoints, std::size_t i, cv::Mat& descriptors);
  // Describes every planned keypoint on the marked tiles (tiled) or on the whole image; adds the ticks of the
  // conversion, the integration, the orientation and the tests to `step_ticks` (Table 4.4).
  void describeTiled(const RgbdDescriptor& d, const RgbdFrame& frame, const std::vector<cv::KeyPoint>& keypoints,
                     cv::Mat& descriptors, bool timed, std::uint64_t* step_ticks);
  void describeWholeImage(const RgbdDescriptor& d, const RgbdFrame& frame, const std::vector<cv::KeyPoint>& keypoints,
                          cv::Mat& descriptors, bool timed, std::uint64_t* step_ticks);
};

namespace {

RgbdDescriptorWorkspace& workspace() {
  static thread_local RgbdDescriptorWorkspace w;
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
  requireValid(options_, "RgbdDescriptorOptions");
  const double patch = options_.max_patch_px;
  pattern_ = gaussianPattern(64, patch, options_.pattern_sigma * patch, options_.min_pair_separation * patch,
                             options_.seed);
  for (const PointPair& p : pattern_) {
    pattern_radius_ = std::max({pattern_radius_, std::hypot(static_cast<double>(p.x1), static_cast<double>(p.y1)),
                                std::hypot(static_cast<double>(p.x2), static_cast<double>(p.y2))});
  }
}

cv::Mat RgbdDescriptor::channels(const RgbdFrame& frame, SimdLevel simd) {
  cv::Mat out(frame.bgr.size(), CV_32SC4);
  for (int y = 0; y < frame.bgr.rows; ++y) {
    detail::convertPixels(frame.bgr.ptr<std::uint8_t>(y), frame.depth_m.ptr<float>(y), frame.bgr.cols,
                          out.ptr<std::int32_t>(y), simd);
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
  // Tests: window centres within the pattern's radius (scaled, any rotation) of the keypoint, rounded (+1) or,
  // subpixel, the windows around the exact centre up to one pixel further (+2).
  const double tests_radius = pattern_radius_ * patch_px / options_.max_patch_px;
  Footprint f{detail::roundToInt(x - reach) - h, detail::roundToInt(y - reach) - h,
              detail::roundToInt(x + reach) + h, detail::roundToInt(y + reach) + h,
              // A sample's pixels lie within h + 1/2 of its unrounded centre, a window's within half + 2.
              reach + 0.5, h + 1.0, tests_radius + 0.5, windowHalf(level) + 2.0};
  const int cx = detail::roundToInt(x), cy = detail::roundToInt(y);
  const int t = static_cast<int>(std::ceil(tests_radius)) + 2 + windowHalf(level);
  f.x0 = std::min(f.x0, cx - t), f.y0 = std::min(f.y0, cy - t);
  f.x1 = std::max(f.x1, cx + t + 1), f.y1 = std::max(f.y1, cy + t + 1);
  return f;
}

bool RgbdDescriptor::Footprint::touches(double x, double y, int tx0, int ty0, int tx1, int ty1) const {
  // The distance from (x, y) to the tile's pixels [tx0, tx1 − 1] × [ty0, ty1 − 1] grown by the margin, against
  // the disc's radius.
  auto near = [&](double radius, double margin) {
    const double dx = std::max({0.0, tx0 - margin - x, x - (tx1 - 1 + margin)});
    const double dy = std::max({0.0, ty0 - margin - y, y - (ty1 - 1 + margin)});
    return dx * dx + dy * dy <= radius * radius;
  };
  return near(orient_radius, orient_margin) || near(tests_radius, tests_margin);
}

int RgbdDescriptorWorkspace::planKeypoints(const RgbdDescriptor& d, const RgbdFrame& frame,
                                           const std::vector<cv::KeyPoint>& keypoints) {
  const RgbdDescriptorOptions& options = d.options_;
  plan.clear(), footprints.clear();
  const int tiles_x = TiledIntegralImage::tilesAcross(frame.width());
  const int tiles_y = TiledIntegralImage::tilesDown(frame.height());
  marked.assign(static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y), 0);
  int count = 0;
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    const cv::KeyPoint& k = keypoints[i];
    if (!(std::abs(k.pt.x) < 1e6f && std::abs(k.pt.y) < 1e6f)) continue;
    const int cx = detail::roundToInt(k.pt.x), cy = detail::roundToInt(k.pt.y);
    if (cx < 0 || cy < 0 || cx >= frame.width() || cy >= frame.height()) continue;
    // Every depth up to 2 m gives the same patch (depthScaledPatch), so none nearer needs the exact median.
    const float z = keypointDepthAtLeast(frame.depth_m, k.pt.x, k.pt.y, options.depth_search_radius, 2.0f);
    if (!(z > 0.0f)) continue;
    // Clamped so that window and orientation sums stay below 2^31 (ORB's 8 levels reach 1.2^7 ≈ 3.6).
    const double level = options.keypoint_scale && k.size > 0
                             ? std::clamp(k.size / options.keypoint_reference_size, 0.25, 4.0)
                             : 1.0;
    const double side = depthScaledPatch(z, options.min_patch_px, options.max_patch_px) * level;
    const RgbdDescriptor::Footprint f = d.footprint(k.pt.x, k.pt.y, side, level);
    plan.push_back({i, side, level, 0.0, f.x0 >= 0 && f.y0 >= 0 && f.x1 <= frame.width() && f.y1 <= frame.height()});
    footprints.push_back(f);
    const int tx0 = std::max(0, f.x0) / kTile, ty0 = std::max(0, f.y0) / kTile;
    const int tx1 = (std::min(frame.width(), f.x1) - 1) / kTile, ty1 = (std::min(frame.height(), f.y1) - 1) / kTile;
    for (int ty = ty0; ty <= ty1; ++ty) {
      for (int tx = tx0; tx <= tx1; ++tx) {
        std::uint8_t& m = marked[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) + static_cast<std::size_t>(tx)];
        if (m != 0 || !f.touches(k.pt.x, k.pt.y, tx * kTile, ty * kTile, (tx + 1) * kTile, (ty + 1) * kTile)) continue;
        ++count;
        m = 1;
      }
    }
  }
  return count;
}

void RgbdDescriptorWorkspace::orient(const RgbdDescriptor& d, const std::vector<cv::KeyPoint>& keypoints,
                                     std::size_t i) {
  RgbdDescriptor::Planned& p = plan[i];
  const cv::KeyPoint& k = keypoints[p.index];
  p.angle = detail::gridOrientation(grid, k.pt.x, k.pt.y, d.options_.orientation_radius * p.side,
                                    d.options_.orientation, 1u << 20);
}

void RgbdDescriptorWorkspace::test(const RgbdDescriptor& d, const std::vector<cv::KeyPoint>& keypoints, std::size_t i,
                                   cv::Mat& descriptors) {
  const RgbdDescriptor::Planned& p = plan[i];
  const double scale = p.side / d.options_.max_patch_px;
  detail::gridTests(grid, d.pattern_, keypoints[p.index].pt.x, keypoints[p.index].pt.y, std::cos(p.angle) * scale,
                    std::sin(p.angle) * scale, d.windowHalf(p.level), d.options_.subpixel_windows, p.inside,
                    descriptors.ptr<std::uint8_t>(static_cast<int>(i)), d.options_.simd);
}

void RgbdDescriptorWorkspace::describeTiled(const RgbdDescriptor& d, const RgbdFrame& frame,
                                            const std::vector<cv::KeyPoint>& keypoints, cv::Mat& descriptors,
                                            bool timed, std::uint64_t* step_ticks) {
  // L*a*b* and depth in mm on the marked tiles only, each tile integrated right after its conversion (while it
  // is in the cache), and each keypoint described as soon as the last band of 16 rows its footprint reads is
  // integrated (while its corners are in the cache: the whole tiled integral of a frame is larger than the
  // L2 cache). Processor ticks split the common time between the four steps.
  const int bands = TiledIntegralImage::tilesDown(frame.height());
  band_first.assign(static_cast<std::size_t>(bands) + 1u, 0u);
  band_order.resize(plan.size());
  band_of.resize(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    band_of[i] = std::clamp((std::min(frame.height(), footprints[i].y1) - 1) / kTile, 0, bands - 1);
    ++band_first[static_cast<std::size_t>(band_of[i]) + 1u];
  }
  for (int b = 0; b < bands; ++b) band_first[static_cast<std::size_t>(b) + 1u] += band_first[static_cast<std::size_t>(b)];
  band_next.assign(band_first.begin(), band_first.end() - 1);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    band_order[band_next[static_cast<std::size_t>(band_of[i])]++] = static_cast<std::uint32_t>(i);
  }
  tile_values.resize(static_cast<std::size_t>(kTile) * kTile * 4u);
  bool have_grid = false;
  const std::uint64_t start = tick(timed);
  tiled.build(
      frame.width(), frame.height(), marked,
      [&](int x0, int y0) {
        const std::uint64_t before = tick(timed);
        detail::convertTile(frame, x0, y0, tile_values.data(), d.options_.simd);
        step_ticks[0] += tick(timed) - before;
        return tile_values.data();
      },
      [&](int ty) {
        const std::size_t b = static_cast<std::size_t>(ty);
        if (band_first[b] == band_first[b + 1]) return;
        if (!have_grid) grid = detail::CornerGrid::of(tiled), have_grid = true;
        for (std::uint32_t j = band_first[b]; j < band_first[b + 1]; ++j) {
          const std::uint64_t a = tick(timed);
          orient(d, keypoints, band_order[j]);
          const std::uint64_t m = tick(timed);
          test(d, keypoints, band_order[j], descriptors);
          step_ticks[2] += m - a, step_ticks[3] += tick(timed) - m;
        }
      });
  const std::uint64_t build = tick(timed) - start;
  step_ticks[1] = build - std::min(build, step_ticks[0] + step_ticks[2] + step_ticks[3]);
}

void RgbdDescriptorWorkspace::describeWholeImage(const RgbdDescriptor& d, const RgbdFrame& frame,
                                                 const std::vector<cv::KeyPoint>& keypoints, cv::Mat& descriptors,
                                                 bool timed, std::uint64_t* step_ticks) {
  const std::uint64_t k0 = tick(timed);
  values.create(frame.bgr.size(), CV_32SC4);
  for (int y = 0; y < frame.height(); ++y) {
    detail::convertPixels(frame.bgr.ptr<std::uint8_t>(y), frame.depth_m.ptr<float>(y), frame.width(),
                          values.ptr<std::int32_t>(y), d.options_.simd);
  }
  const std::uint64_t k1 = tick(timed);
  whole.assign(values);
  const std::uint64_t k2 = tick(timed);
  grid = detail::CornerGrid::of(whole);
  for (std::size_t i = 0; i < plan.size(); ++i) orient(d, keypoints, i);
  const std::uint64_t k3 = tick(timed);
  for (std::size_t i = 0; i < plan.size(); ++i) test(d, keypoints, i, descriptors);
  step_ticks[0] = k1 - k0, step_ticks[1] = k2 - k1, step_ticks[2] = k3 - k2, step_ticks[3] = tick(timed) - k3;
}

cv::Mat RgbdDescriptor::computeTimed(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints,
                                     RgbdDescriptorTimings* timings) const {
  // Timed calls read the thread CPU clock (a system call on some virtual machines) only at the start and the
  // end, and split that time between the steps by processor ticks; untimed calls read no clock at all.
  const bool timed = timings != nullptr;
  const double t0 = timed ? threadSeconds() : 0.0;
  const std::uint64_t k0 = tick(timed);
  if (keypoints.empty()) {
    keypoints.clear();
    return cv::Mat(0, 32, CV_8U);
  }
  RgbdDescriptorWorkspace& w = workspace();
  const int marked = w.planKeypoints(*this, frame, keypoints);
  const int tiles_x = TiledIntegralImage::tilesAcross(frame.width());
  const int tiles_y = TiledIntegralImage::tilesDown(frame.height());
  const bool tiled = marked < options_.max_tiled_fraction * tiles_x * tiles_y;
  cv::Mat descriptors = cv::Mat::zeros(static_cast<int>(w.plan.size()), 32, CV_8U);
  // Ticks of the conversion, the integration, the orientation and the tests (Table 4.4).
  std::uint64_t step_ticks[4] = {0, 0, 0, 0};
  if (tiled) {
    w.describeTiled(*this, frame, keypoints, descriptors, timed, step_ticks);
  } else {
    w.describeWholeImage(*this, frame, keypoints, descriptors, timed, step_ticks);
  }
  // The described keypoints, in place (plan[j].index ≥ j, increasing).
  const std::vector<Planned>& plan = w.plan;
  for (std::size_t j = 0; j < plan.size(); ++j) {
    cv::KeyPoint k = keypoints[plan[j].index];
    k.angle = static_cast<float>(plan[j].angle * 180.0 / M_PI);
    if (k.angle < 0) k.angle += 360.0f;
    k.size = static_cast<float>(plan[j].side);
    keypoints[j] = k;
  }
  keypoints.resize(plan.size());
  if (timed) {
    // The keypoint planning (depth lookup, footprints) and the rest count with the colour conversion.
    const double seconds = threadSeconds() - t0;
    const double all = static_cast<double>(std::max<std::uint64_t>(1, tick(timed) - k0));
    const double lab = all - static_cast<double>(step_ticks[1] + step_ticks[2] + step_ticks[3]);
    timings->lab_s += seconds * std::max(0.0, lab) / all;
    timings->integral_s += seconds * static_cast<double>(step_ticks[1]) / all;
    timings->orientation_s += seconds * static_cast<double>(step_ticks[2]) / all;
    timings->tests_s += seconds * static_cast<double>(step_ticks[3]) / all;
    timings->descriptors += descriptors.rows;
    (tiled ? timings->tiled_calls : timings->whole_image_calls) += 1;
    timings->marked_tile_fraction = static_cast<double>(marked) / (static_cast<double>(tiles_x) * tiles_y);
  }
  return descriptors;
}

}  // namespace hnav::features
