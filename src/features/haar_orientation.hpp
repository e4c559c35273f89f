#pragma once
// SURF's Haar-wavelet dominant orientation on any integral image that can read corner values S(x, y): the
// whole-image IntegralImage and the TiledIntegralImage. Internal to hnav::features.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "hnav/features/integral_image.hpp"

namespace hnav::features::detail {

/// Rounds half away from zero, like std::lround, without the library call or a branch (|v| < 2^31).
inline int roundToInt(double v) { return static_cast<int>(v + std::copysign(0.5, v)); }

/// The difference of two rectangle sums each below 2^32 (computed modulo 2^32 from corner values).
inline std::int64_t haarDifference(std::uint32_t plus, std::uint32_t minus) {
  return static_cast<std::int64_t>(plus) - static_cast<std::int64_t>(minus);
}

/// Haar responses (right − left, bottom − top) of the 2h × 2h square centred on pixel corner (px, py), from 8
/// corner values; the square is clipped to the image like IntegralImage::rectSum. `corner(x, y, qx, qy)` returns
/// S(x, y) and may read it from the tile of pixel (qx, qy), a pixel of the clipped square next to the corner.
template <class Corner>
inline bool haarResponse(const Corner& corner, int width, int height, int px, int py, int h, std::int64_t* dx,
                         std::int64_t* dy) {
  const int x0 = std::clamp(px - h, 0, width), xm = std::clamp(px, 0, width), x2 = std::clamp(px + h, 0, width);
  const int y0 = std::clamp(py - h, 0, height), ym = std::clamp(py, 0, height), y2 = std::clamp(py + h, 0, height);
  if (x0 == x2 || y0 == y2) return false;
  const int qxm = std::min(xm, x2 - 1), qym = std::min(ym, y2 - 1), qx2 = x2 - 1, qy2 = y2 - 1;
  const std::uint32_t s00 = corner(x0, y0, x0, y0), sm0 = corner(xm, y0, qxm, y0), s20 = corner(x2, y0, qx2, y0);
  const std::uint32_t s0m = corner(x0, ym, x0, qym), s2m = corner(x2, ym, qx2, qym);
  const std::uint32_t s02 = corner(x0, y2, x0, qy2), sm2 = corner(xm, y2, qxm, qy2), s22 = corner(x2, y2, qx2, qy2);
  // right = S22 − Sm2 − S20 + Sm0, left = Sm2 − S02 − Sm0 + S00, bottom = S22 − S02 − S2m + S0m,
  // top = S2m − S0m − S20 + S00 (each modulo 2^32, exact below 2^32).
  *dx = haarDifference(s22 - sm2 - s20 + sm0, sm2 - s02 - sm0 + s00);
  *dy = haarDifference(s22 - s02 - s2m + s0m, s2m - s0m - s20 + s00);
  return true;
}

/// haarOrientation() (integral_image.hpp) on any corner reader. With the full circle as the sector the sliding
/// window is the sum of all responses, so the angle is that of the weighted sum, without bins.
template <class Corner>
double haarOrientationWith(const Corner& corner, int width, int height, double x, double y, double radius_px,
                           const HaarOrientationOptions& options) {
  constexpr int kBins = 72;  // 5° bins
  const double s = std::max(radius_px / options.steps, 0.5);
  const int half = std::max(1, roundToInt(options.wavelet * s / 2.0));
  const int sector_bins = std::clamp(roundToInt(options.sector / (2.0 * M_PI) * kBins), 1, kBins);
  const int n = options.steps;
  // Gaussian weight exp(−(i² + j²) / 2σ²) = e[|i|] · e[|j|].
  std::array<double, 33> e{};
  const double inv_two_sigma2 = options.sigma > 0 ? 1.0 / (2.0 * options.sigma * options.sigma) : 0.0;
  for (int k = 0; k <= n; ++k) e[static_cast<std::size_t>(k)] = std::exp(-k * k * inv_two_sigma2);
  const bool full_circle = sector_bins == kBins;
  double sum_x = 0.0, sum_y = 0.0;
  std::array<double, kBins> bx{}, by{};
  for (int j = -n; j <= n; ++j) {
    const int py = roundToInt(y + j * s);
    for (int i = -n; i <= n; ++i) {
      if (i * i + j * j > n * n) continue;
      const int px = roundToInt(x + i * s);
      std::int64_t rx = 0, ry = 0;
      if (!haarResponse(corner, width, height, px, py, half, &rx, &ry) || (rx == 0 && ry == 0)) continue;
      const double w = e[static_cast<std::size_t>(std::abs(i))] * e[static_cast<std::size_t>(std::abs(j))];
      const double dx = w * static_cast<double>(rx), dy = w * static_cast<double>(ry);
      if (full_circle) {
        sum_x += dx, sum_y += dy;
        continue;
      }
      double a = std::atan2(dy, dx);
      if (a < 0) a += 2.0 * M_PI;
      const int bin = std::min(kBins - 1, static_cast<int>(a * (kBins / (2.0 * M_PI))));
      bx[static_cast<std::size_t>(bin)] += dx;
      by[static_cast<std::size_t>(bin)] += dy;
    }
  }
  if (full_circle) return sum_x != 0.0 || sum_y != 0.0 ? std::atan2(sum_y, sum_x) : 0.0;
  double sx = 0, sy = 0;
  for (int k = 0; k < sector_bins; ++k) sx += bx[static_cast<std::size_t>(k)], sy += by[static_cast<std::size_t>(k)];
  double best = -1.0, best_x = 0.0, best_y = 0.0;
  for (int start = 0; start < kBins; ++start) {
    const double norm = sx * sx + sy * sy;
    if (norm > best) best = norm, best_x = sx, best_y = sy;
    const int out = start, in = (start + sector_bins) % kBins;
    sx += bx[static_cast<std::size_t>(in)] - bx[static_cast<std::size_t>(out)];
    sy += by[static_cast<std::size_t>(in)] - by[static_cast<std::size_t>(out)];
  }
  return best > 0.0 ? std::atan2(best_y, best_x) : 0.0;
}

}  // namespace hnav::features::detail
