#include "hnav/features/integral_image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "features/haar_orientation.hpp"
#include "features/lab.hpp"

#include "hnav/core/error.hpp"

namespace hnav::features {

cv::Mat bgrToLab(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw std::logic_error("bgrToLab: expected CV_8UC3");
  const LabTables& t = labTables();
  cv::Mat lab(bgr.size(), CV_32FC3);
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* in = bgr.ptr<std::uint8_t>(y);
    auto* out = lab.ptr<float>(y);
    for (int x = 0; x < bgr.cols; ++x) t.convert(in[3 * x], in[3 * x + 1], in[3 * x + 2], out + 3 * x);
  }
  return lab;
}

const LabTables& labTables() {
  static const LabTables tables;
  return tables;
}

LabTables::LabTables() {
  for (int i = 0; i < 256; ++i) {
    const double v = i / 255.0;
    linear[i] = static_cast<float>(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
  }
  for (int i = 0; i <= kCubeSteps + 1; ++i) {
    const double t = static_cast<double>(i) / kCubeSteps;
    cube[i] = static_cast<float>(t > kEpsilon ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0);
  }
}

const LabPackedTables& labPackedTables() {
  static const LabPackedTables tables;
  return tables;
}

LabPackedTables::LabPackedTables() {
  // sRGB → XYZ (D65) with X and Z divided by the white point, as in LabTables::convert.
  const double m[3][3] = {{0.412453 / 0.950456, 0.357580 / 0.950456, 0.180423 / 0.950456},
                          {0.212671, 0.715160, 0.072169},
                          {0.019334 / 1.088754, 0.119193 / 1.088754, 0.950227 / 1.088754}};
  for (int i = 0; i < 256; ++i) {
    const double v = i / 255.0;
    const double lin = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    auto pack = [&](int column) {
      std::uint64_t word = 0;
      for (int row = 0; row < 3; ++row) {
        word = (word << 21) | static_cast<std::uint64_t>(std::lround(m[row][column] * lin * kOne));
      }
      return word;
    };
    from_r[static_cast<std::size_t>(i)] = pack(0);
    from_g[static_cast<std::size_t>(i)] = pack(1);
    from_b[static_cast<std::size_t>(i)] = pack(2);
  }
}

void IntegralImage::assign(const cv::Mat& values) {
  if (values.depth() != CV_32S || values.channels() < 1 || values.channels() > 4) {
    throw std::logic_error("IntegralImage: expected CV_32S with 1 to 4 channels");
  }
  width_ = values.cols, height_ = values.rows, channels_ = values.channels();
  // Eq. 4.2: S(x, y) = v + S(x−1, y) + S(x, y−1) − S(x−1, y−1), with S = 0 on the first row and column; here as
  // the row above plus a running row sum.
  const std::size_t stride = static_cast<std::size_t>(width_ + 1) * static_cast<std::size_t>(channels_);
  s_.resize(static_cast<std::size_t>(height_ + 1) * stride);
  std::fill_n(s_.begin(), stride, 0u);  // S = 0 on the first row; the first column is set per row below
  if (channels_ == 4) {
    // Four channels at once in one 128-bit lane group (GCC/Clang vector extension).
    using Lanes = std::uint32_t __attribute__((vector_size(16)));
    for (int y = 0; y < height_; ++y) {
      const std::int32_t* src = values.ptr<std::int32_t>(y);
      const std::uint32_t* above = s_.data() + index(0, y);
      std::uint32_t* dst = s_.data() + index(0, y + 1);
      std::fill_n(dst, 4, 0u);
      Lanes row{0u, 0u, 0u, 0u};
      for (int x = 0; x < width_; ++x) {
        Lanes v, a;
        __builtin_memcpy(&v, src + 4 * x, sizeof v);
        __builtin_memcpy(&a, above + 4 * (x + 1), sizeof a);
        row += v;
        a += row;
        __builtin_memcpy(dst + 4 * (x + 1), &a, sizeof a);
      }
    }
    return;
  }
  std::array<std::uint32_t, 4> row{};
  for (int y = 0; y < height_; ++y) {
    row.fill(0u);
    const std::int32_t* src = values.ptr<std::int32_t>(y);
    const std::uint32_t* above = s_.data() + index(0, y);
    std::uint32_t* dst = s_.data() + index(0, y + 1);
    std::fill_n(dst, channels_, 0u);
    for (int x = 0; x < width_; ++x) {
      const std::size_t k = static_cast<std::size_t>(x + 1) * channels_;
      for (int c = 0; c < channels_; ++c) {
        row[c] += static_cast<std::uint32_t>(src[x * channels_ + c]);
        dst[k + c] = above[k + c] + row[c];
      }
    }
  }
}

bool HaarOrientationOptions::isValid(std::string* why) const {
  auto fail = [&](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (steps < 1 || steps > 32) return fail("orientation steps must be 1..32");
  if (!(wavelet > 0 && wavelet <= 16)) return fail("orientation wavelet must be in (0, 16] sample steps");
  if (!(sigma >= 0 && sigma <= 64)) return fail("orientation sigma must be 0 (flat) or in (0, 64] sample steps");
  if (!(sector > 0 && sector <= 2.0 * M_PI)) return fail("orientation sector must be in (0, 2π]");
  return true;
}

double haarOrientation(const IntegralImage& integral, int c, double x, double y, double radius_px,
                       const HaarOrientationOptions& options) {
  const auto corner = [&integral, c](int cx, int cy, int, int) { return integral.corner(cx, cy, c); };
  return detail::haarOrientationWith(corner, integral.width(), integral.height(), x, y, radius_px, options);
}

std::vector<PointPair> gaussianPattern(int pairs, double patch_px, double sigma_px, double min_separation_px,
                                       std::uint64_t seed) {
  if (pairs < 0 || !(patch_px > 0) || !(sigma_px > 0) || !(min_separation_px >= 0)) {
    throw InputError("gaussian pattern", "gaussianPattern: invalid arguments");
  }
  std::mt19937_64 rng(seed);
  // Box–Muller on 53-bit uniforms, so the pattern does not depend on the standard library's distributions.
  auto uniform = [&rng] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  auto gauss = [&] { return sigma_px * std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform()); };
  const double limit = patch_px / 2.0;
  auto point = [&](float& px, float& py) {
    do {
      px = static_cast<float>(gauss());
      py = static_cast<float>(gauss());
    } while (std::abs(px) > limit || std::abs(py) > limit);
  };
  std::vector<PointPair> pattern(static_cast<std::size_t>(pairs));
  for (PointPair& p : pattern) {
    do {
      point(p.x1, p.y1);
      point(p.x2, p.y2);
    } while (std::hypot(p.x1 - p.x2, p.y1 - p.y2) < min_separation_px);
  }
  return pattern;
}

double depthScaledPatch(double z_m, double min_patch_px, double max_patch_px) {
  const double s = std::max(0.2, (3.8 - 0.4 * std::max(2.0, z_m)) / 3.0);
  return std::clamp(s * max_patch_px, min_patch_px, max_patch_px);
}

float keypointDepth(const cv::Mat& depth_m, double x, double y, int radius) {
  return keypointDepthAtLeast(depth_m, x, y, radius, 0.0f);
}

float keypointDepthAtLeast(const cv::Mat& depth_m, double x, double y, int radius, float floor) {
  const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
  if (cx < 0 || cy < 0 || cx >= depth_m.cols || cy >= depth_m.rows) return 0.0f;
  const float centre = depth_m.at<float>(cy, cx);
  if (centre > 0.0f) return std::max(centre, floor);
  const int u0 = std::max(0, cx - radius), u1 = std::min(depth_m.cols - 1, cx + radius);
  const int v0 = std::max(0, cy - radius), v1 = std::min(depth_m.rows - 1, cy + radius);
  if (floor > 0.0f) {
    // First only count (a loop that vectorises): the median is entry n / 2 of the sorted readings, so it is at
    // most the floor when more than n / 2 readings are.
    int n = 0, at_most_floor = 0;
    for (int v = v0; v <= v1; ++v) {
      const auto* row = depth_m.ptr<float>(v);
      for (int u = u0; u <= u1; ++u) {
        const int valid = row[u] > 0.0f ? 1 : 0;
        n += valid;
        at_most_floor += valid & (row[u] <= floor ? 1 : 0);
      }
    }
    if (n == 0) return 0.0f;
    if (at_most_floor > n / 2) return floor;
  }
  // Kept per thread: a keypoint on a depth edge scans up to (2·radius + 1)² pixels, for every frame. Readings
  // are positive floats, which order like their bit patterns, so they are collected as those without a branch.
  static thread_local std::vector<std::uint32_t> readings;
  readings.resize(static_cast<std::size_t>(u1 - u0 + 1) * static_cast<std::size_t>(v1 - v0 + 1));
  std::size_t n = 0;
  for (int v = v0; v <= v1; ++v) {
    const auto* row = depth_m.ptr<float>(v);
    for (int u = u0; u <= u1; ++u) {
      std::uint32_t bits = 0;
      std::memcpy(&bits, &row[u], sizeof bits);
      readings[n] = bits;
      n += row[u] > 0.0f ? 1u : 0u;
    }
  }
  if (n == 0) return 0.0f;
  const auto mid = readings.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(readings.begin(), mid, readings.begin() + static_cast<std::ptrdiff_t>(n));
  float median = 0.0f;
  std::memcpy(&median, &*mid, sizeof median);
  return std::max(median, floor);
}

}  // namespace hnav::features
