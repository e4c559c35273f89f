#include "features/rgbd_kernels.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "features/haar_orientation.hpp"
#include "features/simd_support.hpp"

#ifdef HNAV_FEATURES_SSE2
#include <emmintrin.h>
#endif

namespace hnav::features::detail {
namespace {

using Ints4 = std::int32_t __attribute__((vector_size(16)));
using Floats4 = float __attribute__((vector_size(16)));

Lanes4 load(const std::uint32_t* p) {
  Lanes4 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

// The four channel sums over [x0, x1) × [y0, y1), clipped to the image (0 when that is empty).
Lanes4 windowSum(const CornerGrid& g, int x0, int y0, int x1, int y1) {
  x0 = std::clamp(x0, 0, g.width), x1 = std::clamp(x1, 0, g.width);
  y0 = std::clamp(y0, 0, g.height), y1 = std::clamp(y1, 0, g.height);
  if (x1 <= x0 || y1 <= y0) return Lanes4{0u, 0u, 0u, 0u};
  const std::uint32_t* top = g.row(y0, y0);
  const std::uint32_t* bottom = g.row(y1, y1 - 1);
  return load(bottom + 4 * x1) - load(bottom + 4 * x0) - load(top + 4 * x1) + load(top + 4 * x0);
}

// Largest integer ≤ v (|v| < 2^31), without the library call.
int floorToInt(double v) {
  const int t = static_cast<int>(v);
  return t - (v < t ? 1 : 0);
}

// The sums are below 2^31, so signed lanes hold them.
Ints4 toInts(Lanes4 v) { return __builtin_convertvector(v, Ints4); }
Floats4 toFloats(Lanes4 v) { return __builtin_convertvector(toInts(v), Floats4); }

// A window centre (ix + fx, iy + fy), 0 ≤ fx, fy < 1.
struct WindowPlace {
  int ix, iy;
  float fx, fy;
};

// The places of the 2·pairs windows of gridTests(): window 2j + k at the pattern's point k of pair j rotated and
// scaled by (c, s) about (x, y). In arrays of each coordinate first, so the loop vectorises; the same double
// operations in the same order in every build (no multiply-add: AVX2 without FMA), so the same places.
__attribute__((always_inline)) inline void placeWindowsBody(const std::vector<PointPair>& pattern, std::size_t pairs,
                                                            double x, double y, double c, double s,
                                                            WindowPlace* places) {
  alignas(32) double px[128], py[128];
  alignas(32) int ix[128], iy[128];
  alignas(32) float fx[128], fy[128];
  const std::size_t n = 2 * pairs;
  for (std::size_t j = 0; j < pairs; ++j) {
    px[2 * j] = pattern[j].x1, py[2 * j] = pattern[j].y1;
    px[2 * j + 1] = pattern[j].x2, py[2 * j + 1] = pattern[j].y2;
  }
  for (std::size_t w = 0; w < n; ++w) {
    const double ux = x + c * px[w] - s * py[w], vy = y + s * px[w] + c * py[w];
    const int jx = floorToInt(ux), jy = floorToInt(vy);
    ix[w] = jx, iy[w] = jy;
    fx[w] = static_cast<float>(ux - jx), fy[w] = static_cast<float>(vy - jy);
  }
  for (std::size_t w = 0; w < n; ++w) places[w] = {ix[w], iy[w], fx[w], fy[w]};
}

void placeWindows(const std::vector<PointPair>& pattern, std::size_t pairs, double x, double y, double c, double s,
                  WindowPlace* places) {
  placeWindowsBody(pattern, pairs, x, y, c, s, places);
}

#ifdef HNAV_FEATURES_X86_64
__attribute__((target("avx2"))) void placeWindowsAvx2(const std::vector<PointPair>& pattern, std::size_t pairs,
                                                      double x, double y, double c, double s, WindowPlace* places) {
  placeWindowsBody(pattern, pairs, x, y, c, s, places);
}
#else
void placeWindowsAvx2(const std::vector<PointPair>& pattern, std::size_t pairs, double x, double y, double c,
                      double s, WindowPlace* places);
#endif

// The corner rows of the windows at (ix, iy) and one row lower (ra … rb and ra1 … rb1), each read through a
// pixel row of its window, and the entry offsets xa, xb of its left and right edge (+4: the window at ix + 1).
struct WindowCorners {
  const std::uint32_t *ra, *ra1, *rb, *rb1;
  int xa, xb;
  static WindowCorners of(const CornerGrid& grid, const WindowPlace& q, int half) {
    const int ya = q.iy - half, yb = q.iy + half + 1;
    return {grid.row(ya, ya), grid.row(ya + 1, ya + 1), grid.row(yb, yb - 1), grid.row(yb + 1, yb),
            4 * (q.ix - half), 4 * (q.ix + half + 1)};
  }
};

// The bilinearly blended sums of the (2·half + 1)² windows at `places` (all inside the image), 16 corners each.
void windowSumsInside(const CornerGrid& grid, const WindowPlace* places, std::size_t n, int half, Floats4* out) {
  for (std::size_t w = 0; w < n; ++w) {
    const WindowPlace& q = places[w];
    const WindowCorners k = WindowCorners::of(grid, q, half);
    const std::uint32_t *ra = k.ra, *ra1 = k.ra1, *rb = k.rb, *rb1 = k.rb1;
    const int xa = k.xa, xb = k.xb;
    const Floats4 a = toFloats(load(rb + xb) - load(rb + xa) - load(ra + xb) + load(ra + xa));
    const Floats4 b = toFloats(load(rb + xb + 4) - load(rb + xa + 4) - load(ra + xb + 4) + load(ra + xa + 4));
    const Floats4 d = toFloats(load(rb1 + xb) - load(rb1 + xa) - load(ra1 + xb) + load(ra1 + xa));
    const Floats4 e = toFloats(load(rb1 + xb + 4) - load(rb1 + xa + 4) - load(ra1 + xb + 4) + load(ra1 + xa + 4));
    const Floats4 top = a + (b - a) * q.fx, bottom = d + (e - d) * q.fx;
    out[w] = top + (bottom - top) * q.fy;
  }
}

#ifdef HNAV_FEATURES_X86_64
// windowSumsInside() with AVX2: the two corners next to each other (windows at ix and ix + 1) in one 256-bit
// load, so 8 loads instead of 16 per window; each lane does the same float operations in the same order, so
// the sums are the same bits.
using Lanes8 = std::uint32_t __attribute__((vector_size(32)));
using Ints8 = std::int32_t __attribute__((vector_size(32)));
using Floats8 = float __attribute__((vector_size(32)));

__attribute__((target("avx2"), always_inline)) inline Lanes8 load8(const std::uint32_t* p) {
  Lanes8 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

__attribute__((target("avx2"))) void windowSumsInsideAvx2(const CornerGrid& grid, const WindowPlace* places,
                                                          std::size_t n, int half, Floats4* out) {
  for (std::size_t w = 0; w < n; ++w) {
    const WindowPlace& q = places[w];
    const WindowCorners k = WindowCorners::of(grid, q, half);
    const std::uint32_t *ra = k.ra, *ra1 = k.ra1, *rb = k.rb, *rb1 = k.rb1;
    const int xa = k.xa, xb = k.xb;
    // Lanes 0–3: the window at ix, 4–7: at ix + 1 (a | b on rows ya…yb, d | e one row lower).
    const Lanes8 ab = load8(rb + xb) - load8(rb + xa) - load8(ra + xb) + load8(ra + xa);
    const Lanes8 de = load8(rb1 + xb) - load8(rb1 + xa) - load8(ra1 + xb) + load8(ra1 + xa);
    const Floats8 fab = __builtin_convertvector(__builtin_convertvector(ab, Ints8), Floats8);
    const Floats8 fde = __builtin_convertvector(__builtin_convertvector(de, Ints8), Floats8);
    const Floats8 ad = __builtin_shufflevector(fab, fde, 0, 1, 2, 3, 8, 9, 10, 11);
    const Floats8 be = __builtin_shufflevector(fab, fde, 4, 5, 6, 7, 12, 13, 14, 15);
    const Floats8 top_bottom = ad + (be - ad) * q.fx;  // top | bottom
    const Floats4 top = __builtin_shufflevector(top_bottom, top_bottom, 0, 1, 2, 3);
    const Floats4 bottom = __builtin_shufflevector(top_bottom, top_bottom, 4, 5, 6, 7);
    out[w] = top + (bottom - top) * q.fy;
  }
}

bool haveAvx2() {
  static const bool yes = __builtin_cpu_supports("avx2") != 0;
  return yes;
}
#else
void placeWindowsAvx2(const std::vector<PointPair>& pattern, std::size_t pairs, double x, double y, double c,
                      double s, WindowPlace* places) {
  placeWindows(pattern, pairs, x, y, c, s, places);
}
void windowSumsInsideAvx2(const CornerGrid& grid, const WindowPlace* places, std::size_t n, int half, Floats4* out) {
  windowSumsInside(grid, places, n, half, out);
}
bool haveAvx2() { return false; }
#endif

// Fig. 4.2 from the 64 nibbles of gridTests(): bits 0–63 depth, 64–127 L*, 128–191 a*, 192–255 b*; bit j of a
// field is bit j % 8 of byte j / 8. `sse2`: 16 nibbles per instruction where compiled (the same bytes).
void spreadNibbles(const std::uint8_t* nibbles, std::uint8_t* row, bool sse2) {
#ifdef HNAV_FEATURES_SSE2
  // Bit ch of 16 nibbles at once: shifted to each byte's top bit, collected by movemask.
  for (int q = 0; sse2 && q < 4; ++q) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(nibbles + 16 * q));
    const int m[4] = {_mm_movemask_epi8(_mm_slli_epi16(v, 7)), _mm_movemask_epi8(_mm_slli_epi16(v, 6)),
                      _mm_movemask_epi8(_mm_slli_epi16(v, 5)), _mm_movemask_epi8(_mm_slli_epi16(v, 4))};
    for (int ch = 0; ch < 4; ++ch) {
      row[ch * 8 + 2 * q] = static_cast<std::uint8_t>(m[ch]);
      row[ch * 8 + 2 * q + 1] = static_cast<std::uint8_t>(m[ch] >> 8);
    }
  }
  if (sse2) return;
#else
  (void)sse2;
#endif
  for (int ch = 0; ch < 4; ++ch) {
    for (int b = 0; b < 8; ++b) {
      std::uint8_t byte = 0;
      for (int k = 0; k < 8; ++k) byte = static_cast<std::uint8_t>(byte | (((nibbles[8 * b + k] >> ch) & 1) << k));
      row[ch * 8 + b] = byte;
    }
  }
}

}  // namespace

CornerGrid CornerGrid::of(const IntegralImage& s) {
  CornerGrid g;
  g.base = s.corners(0, 0);
  g.stride = static_cast<std::size_t>(s.width() + 1) * 4u;
  g.band_shift = 30;
  g.width = s.width(), g.height = s.height();
  return g;
}

CornerGrid CornerGrid::of(const TiledIntegralImage& s) {
  CornerGrid g;
  g.base = s.rowOf(0, 0);
  g.stride = static_cast<std::size_t>(s.rowOf(1, 0) - s.rowOf(0, 0));
  g.band_shift = 4;
  static_assert(TiledIntegralImage::kTile == 16, "band_shift is log2 of the tile side");
  g.width = s.width(), g.height = s.height();
  return g;
}

double gridOrientation(const CornerGrid& grid, double x, double y, double radius_px,
                       const HaarOrientationOptions& options, std::uint32_t max_value) {
  constexpr int kBins = 72;
  if (std::clamp(roundToInt(options.sector / (2.0 * M_PI) * kBins), 1, kBins) != kBins) {
    const auto corner = [&grid](int cx, int cy, int, int py) { return grid.row(cy, py)[4 * cx + 1]; };
    return haarOrientationWith(corner, grid.width, grid.height, x, y, radius_px, options);
  }
  const double s = std::max(radius_px / options.steps, 0.5);
  const int h = std::max(1, roundToInt(options.wavelet * s / 2.0));
  const int n = options.steps;
  std::array<double, 33> e{};
  const bool flat = !(options.sigma > 0);
  const double inv_two_sigma2 = flat ? 0.0 : 1.0 / (2.0 * options.sigma * options.sigma);
  for (int k = 0; k <= n; ++k) e[static_cast<std::size_t>(k)] = std::exp(-k * k * inv_two_sigma2);
  // Per sample column: the clipped x of the square's left edge, centre and right edge (entry offsets of L*).
  std::array<int, 65> c0{}, cm{}, c2{};
  std::array<bool, 65> column_ok{};
  for (int i = -n; i <= n; ++i) {
    const int px = roundToInt(x + i * s), k = i + n;
    const int x0 = std::clamp(px - h, 0, grid.width), xm = std::clamp(px, 0, grid.width);
    const int x2 = std::clamp(px + h, 0, grid.width);
    column_ok[static_cast<std::size_t>(k)] = x0 != x2;
    c0[static_cast<std::size_t>(k)] = 4 * x0 + 1, cm[static_cast<std::size_t>(k)] = 4 * xm + 1;
    c2[static_cast<std::size_t>(k)] = 4 * x2 + 1;
  }
  // Flat weights: exact integer sums, in any order. A sample whose square is clipped to nothing (x0 = x2, so
  // also xm = x0) reads equal corners and adds 0, so no flat sample needs a test. When a half square (h × 2h
  // pixels of values ≤ max_value) sums below 2^31, each response fits 32 bits: two sums of 32-bit responses;
  // else the four half-square sums, each below 2^32, accumulate in 64 bits.
  const bool small = 2.0 * h * h * static_cast<double>(max_value) < 2147483648.0;
  std::int64_t fast_x = 0, fast_y = 0;
  std::uint64_t right = 0, left = 0, bottom = 0, top = 0;
  double sum_x = 0.0, sum_y = 0.0;
  for (int j = -n; j <= n; ++j) {
    const int py = roundToInt(y + j * s);
    const int y0 = std::clamp(py - h, 0, grid.height), ym = std::clamp(py, 0, grid.height);
    const int y2 = std::clamp(py + h, 0, grid.height);
    if (y0 == y2) continue;
    const std::uint32_t* r0 = grid.row(y0, y0);
    const std::uint32_t* rm = grid.row(ym, std::min(ym, y2 - 1));
    const std::uint32_t* r2 = grid.row(y2, y2 - 1);
    const int reach = static_cast<int>(std::sqrt(static_cast<double>(n * n - j * j)) + 1e-9);  // i² + j² ≤ n²
    const std::size_t k0 = static_cast<std::size_t>(n - reach), k1 = static_cast<std::size_t>(n + reach);
    if (flat && small) {
      std::int64_t ax = 0, ay = 0;
      for (std::size_t k = k0; k <= k1; ++k) {
        const int a = c0[k], m = cm[k], b = c2[k];
        const std::uint32_t a0 = r0[a], am = r0[m], a2 = r0[b], b0 = rm[a], b2 = rm[b];
        const std::uint32_t d0 = r2[a], dm = r2[m], d2 = r2[b];
        ax += static_cast<std::int32_t>(d2 - 2u * dm + d0 - a2 + 2u * am - a0);
        ay += static_cast<std::int32_t>(d2 - d0 - 2u * (b2 - b0) + a2 - a0);
      }
      fast_x += ax, fast_y += ay;
    } else if (flat) {
      for (std::size_t k = k0; k <= k1; ++k) {
        const int a = c0[k], m = cm[k], b = c2[k];
        const std::uint32_t a0 = r0[a], am = r0[m], a2 = r0[b], b0 = rm[a], b2 = rm[b];
        const std::uint32_t d0 = r2[a], dm = r2[m], d2 = r2[b];
        right += d2 - dm - a2 + am, left += dm - d0 - am + a0;
        bottom += d2 - d0 - b2 + b0, top += b2 - b0 - a2 + a0;
      }
    } else {
      const double ej = e[static_cast<std::size_t>(std::abs(j))];
      for (std::size_t k = k0; k <= k1; ++k) {
        if (!column_ok[k]) continue;
        const std::uint32_t s00 = r0[c0[k]], sm0 = r0[cm[k]], s20 = r0[c2[k]];
        const std::uint32_t s0m = rm[c0[k]], s2m = rm[c2[k]];
        const std::uint32_t s02 = r2[c0[k]], sm2 = r2[cm[k]], s22 = r2[c2[k]];
        // As haarResponse(): right − left and bottom − top from the 8 corners (a zero response adds nothing).
        const std::int64_t rx = haarDifference(s22 - sm2 - s20 + sm0, sm2 - s02 - sm0 + s00);
        const std::int64_t ry = haarDifference(s22 - s02 - s2m + s0m, s2m - s0m - s20 + s00);
        const double w = e[k > static_cast<std::size_t>(n) ? k - n : n - k] * ej;
        sum_x += w * static_cast<double>(rx), sum_y += w * static_cast<double>(ry);
      }
    }
  }
  if (flat) {
    sum_x = static_cast<double>(static_cast<std::int64_t>(right - left) + fast_x);
    sum_y = static_cast<double>(static_cast<std::int64_t>(bottom - top) + fast_y);
  }
  return sum_x != 0.0 || sum_y != 0.0 ? std::atan2(sum_y, sum_x) : 0.0;
}

void gridTests(const CornerGrid& grid, const std::vector<PointPair>& pattern, double x, double y, double c,
               double s, int half, bool subpixel, bool inside, std::uint8_t* row, SimdLevel simd) {
  const SimdLevel level = usableSimd(simd);
  const std::size_t pairs = std::min<std::size_t>(pattern.size(), 64);
  // Nibble j: bit ch set when window 1's sum of channel ch is the smaller (the comparison gives lanes of −1
  // there); spread into the four 64-bit fields at the end.
  std::array<std::uint8_t, 64> nibbles{};
  auto nibble = [](const Ints4& smaller) {
    return static_cast<std::uint8_t>((smaller[0] & 1) | (smaller[1] & 2) | (smaller[2] & 4) | (smaller[3] & 8));
  };
  auto compare = [&](const auto& sums) {
    for (std::size_t j = 0; j < pairs; ++j) {
      const PointPair& p = pattern[j];
      nibbles[j] = nibble(sums(p.x1, p.y1) < sums(p.x2, p.y2));
    }
  };
  if (!subpixel) {
    // Integer sums of the windows at the rounded rotated points around the rounded keypoint.
    const int cx = roundToInt(x), cy = roundToInt(y);
    auto sums = [&](float px, float py) {
      const int wx = cx + roundToInt(c * px - s * py), wy = cy + roundToInt(s * px + c * py);
      return toInts(windowSum(grid, wx - half, wy - half, wx + half + 1, wy + half + 1));
    };
    compare(sums);
  } else if (!inside) {
    // The sum of the window centred at the exact point: the four integer-centred windows around it, blended
    // bilinearly (the same as the area-weighted sum over the fractionally placed window).
    auto sums = [&](float px, float py) {
      const double ux = x + c * px - s * py, vy = y + s * px + c * py;
      const int ix = floorToInt(ux), iy = floorToInt(vy);
      const auto fx = static_cast<float>(ux - ix), fy = static_cast<float>(vy - iy);
      const int x0 = ix - half, x1 = ix + half + 1, y0 = iy - half, y1 = iy + half + 1;
      const Floats4 a = toFloats(windowSum(grid, x0, y0, x1, y1));
      const Floats4 b = toFloats(windowSum(grid, x0 + 1, y0, x1 + 1, y1));
      const Floats4 d = toFloats(windowSum(grid, x0, y0 + 1, x1, y1 + 1));
      const Floats4 e = toFloats(windowSum(grid, x0 + 1, y0 + 1, x1 + 1, y1 + 1));
      const Floats4 top = a + (b - a) * fx, bottom = d + (e - d) * fx;
      return top + (bottom - top) * fy;
    };
    compare(sums);
  } else {
    // As above for windows that all lie inside the image (no clipping): first every window's place, then its
    // sum from 16 corners read directly, then the comparisons.
    const std::size_t windows = 2 * pairs;
    std::array<WindowPlace, 128> places;
    std::array<Floats4, 128> sums;
    if (level >= SimdLevel::kAvx2 && haveAvx2()) {
      placeWindowsAvx2(pattern, pairs, x, y, c, s, places.data());
      windowSumsInsideAvx2(grid, places.data(), windows, half, sums.data());
    } else {
      placeWindows(pattern, pairs, x, y, c, s, places.data());
      windowSumsInside(grid, places.data(), windows, half, sums.data());
    }
    for (std::size_t j = 0; j < pairs; ++j) nibbles[j] = nibble(sums[2 * j] < sums[2 * j + 1]);
  }
  spreadNibbles(nibbles.data(), row, level >= SimdLevel::kSse2);
}

}  // namespace hnav::features::detail
