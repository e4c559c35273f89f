// The descriptor's integer channels (depth in mm and fixed-point L*, a*, b*) from BGR bytes and depth in metres,
// 16, 8 or 4 pixels at a time (AVX-512, AVX2 or GCC's generic 4-lane vectors, chosen at run time; only the
// generic kernel outside x86-64 and with HNAV_PORTABLE).
//
// Per pixel: X/Xn, Y, Z/Zn in Q20 as the sum of three packed table entries (LabPackedTables, exact integers);
// then in float lanes f(t) = t^(1/3) above the CIE knee — an inverse cube root r ≈ t^(-1/3) from the bit pattern
// of t, two Newton steps r ← r·(4/3 − t·r³/3), and t·r² (relative error below 2.3e-5 over [0.008856, 1]) —
// else 7.787·t + 16/116; and the channels f(Y) − 16/116, f(X) − f(Y) + 128/500, f(Y) − f(Z) + 128/200 in Q20,
// rounded: within 0.0026 of the exact CIE L*, 0.011 of a* and 0.0046 of b* over all 2^24 colours. Every path
// does the same float operations in the same order, and this file is compiled without floating-point
// contraction (no FMA), so every path gives the same bits (tests/features/test_tiled.cpp).

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "features/lab.hpp"
#include "features/rgbd_kernels.hpp"
#include "features/simd_support.hpp"

namespace hnav::features::detail {
namespace {

constexpr int kT = TiledIntegralImage::kTile;
constexpr std::uint64_t kField = 0x1FFFFF;  // one 21-bit field of a packed X, Y, Z word

// The packed X, Y, Z words of n pixels.
void packedXyz(const LabPackedTables& t, const std::uint8_t* bgr, int n, std::uint64_t* xyz) {
  for (int x = 0; x < n; ++x) xyz[x] = t.from_b[bgr[3 * x]] + t.from_g[bgr[3 * x + 1]] + t.from_r[bgr[3 * x + 2]];
}

// HNAV_LAB_KERNELS(NS, N, ATTR) defines, in namespace NS, the kernels for N lanes compiled with attribute ATTR:
// lanes() converts N pixels from their packed words and depths, tile() a tile inside the image, run() n pixels.
// (GCC's vector extensions do not take a lane count as a template parameter in __builtin_convertvector.)
#define HNAV_LAB_KERNELS(NS, N, ATTR, INTERLEAVE)                                                                \
  namespace NS {                                                                                                \
  using F = float __attribute__((vector_size(4 * (N))));                                                       \
  using I = std::int32_t __attribute__((vector_size(4 * (N))));                                                \
  using U = std::uint64_t __attribute__((vector_size(8 * (N))));                                               \
  ATTR __attribute__((always_inline)) inline F cieF(F t) {                                                      \
    I bits;                                                                                                     \
    std::memcpy(&bits, &t, sizeof bits);                                                                        \
    /* r0: the bit pattern of t^(-1/3) from that of t (within 3.5 % over the range), then two Newton steps. */  \
    const F third_of_bits = __builtin_convertvector(bits, F) * (1.0f / 3.0f);                                  \
    const I r_bits = 0x54a21d2a - __builtin_convertvector(third_of_bits, I);                                   \
    F r;                                                                                                        \
    std::memcpy(&r, &r_bits, sizeof r);                                                                         \
    const F t3 = t * (1.0f / 3.0f);                                                                             \
    r = r * ((4.0f / 3.0f) - t3 * (r * r * r));                                                                 \
    r = r * ((4.0f / 3.0f) - t3 * (r * r * r));                                                                 \
    const F root = t * r * r;                                                                                   \
    const F linear = t * 7.787f + (16.0f / 116.0f);                                                             \
    return t > static_cast<float>(LabTables::kEpsilon) ? root : linear;                                         \
  }                                                                                                             \
  ATTR __attribute__((always_inline)) inline void lanes(const std::uint64_t* xyz, const float* depth,          \
                                                        std::int32_t* out) {                                    \
    U w;                                                                                                        \
    std::memcpy(&w, xyz, sizeof w);                                                                             \
    constexpr float kToUnit = 1.0f / LabPackedTables::kOne, kToQ20 = LabPackedTables::kOne;                    \
    const U wx = w >> 42, wy = (w >> 21) & kField, wz = w & kField;                                            \
    const I ix = __builtin_convertvector(wx, I), iy = __builtin_convertvector(wy, I);                           \
    const I iz = __builtin_convertvector(wz, I);                                                                \
    const F fx = cieF(__builtin_convertvector(ix, F) * kToUnit);                                                \
    const F fy = cieF(__builtin_convertvector(iy, F) * kToUnit);                                                \
    const F fz = cieF(__builtin_convertvector(iz, F) * kToUnit);                                                \
    F d;                                                                                                        \
    std::memcpy(&d, depth, sizeof d);                                                                           \
    /* Millimetres, rounded, at most 65535; 0 (no reading) and NaN stay 0. */                                   \
    d = d > 0.0f ? d : 0.0f;                                                                                    \
    d = d * 1000.0f;                                                                                            \
    d = d < 65535.0f ? d : 65535.0f;                                                                            \
    const F dr = d + 0.5f;                                                                                      \
    const F lr = fy * kToQ20 - (static_cast<float>(LabPackedTables::kL0) - 0.5f);                              \
    const F ar = (fx - fy) * kToQ20 + (static_cast<float>(LabPackedTables::kA0) + 0.5f);                       \
    const F br = (fy - fz) * kToQ20 + (static_cast<float>(LabPackedTables::kB0) + 0.5f);                       \
    const I D = __builtin_convertvector(dr, I), L = __builtin_convertvector(lr, I);                             \
    const I A = __builtin_convertvector(ar, I), B = __builtin_convertvector(br, I);                             \
    INTERLEAVE(D, L, A, B, out);                                                                                \
  }                                                                                                             \
  ATTR void tile(const LabPackedTables& t, const RgbdFrame& frame, int x0, int y0, std::int32_t* out) {         \
    /* All packed words of the tile first: loading them right after their scalar stores would stall. */         \
    alignas(64) std::uint64_t xyz[kT * kT];                                                                     \
    for (int r = 0; r < kT; ++r) packedXyz(t, frame.bgr.ptr<std::uint8_t>(y0 + r) + 3 * x0, kT, xyz + r * kT); \
    for (int r = 0; r < kT; ++r) {                                                                              \
      const float* depth = frame.depth_m.ptr<float>(y0 + r) + x0;                                               \
      for (int x = 0; x < kT; x += (N)) lanes(xyz + r * kT + x, depth + x, out + (r * kT + x) * 4);             \
    }                                                                                                           \
  }                                                                                                             \
  ATTR void run(const LabPackedTables& t, const std::uint8_t* bgr, const float* depth, int n, std::int32_t* out) { \
    constexpr int kChunk = 256;                                                                                 \
    alignas(64) std::uint64_t xyz[kChunk];                                                                      \
    for (int start = 0; start < n; start += kChunk) {                                                           \
      const int m = std::min(kChunk, n - start);                                                                \
      packedXyz(t, bgr + 3 * start, m, xyz);                                                                    \
      int x = 0;                                                                                                \
      for (; x + (N) <= m; x += (N)) lanes(xyz + x, depth + start + x, out + 4 * (start + x));                 \
      if (x < m) {                                                                                              \
        /* The last partial group through padded copies. */                                                     \
        alignas(64) std::uint64_t w[N] = {};                                                                    \
        alignas(64) float d[N] = {};                                                                            \
        alignas(64) std::int32_t o[4 * (N)];                                                                    \
        std::copy(xyz + x, xyz + m, w);                                                                         \
        std::copy(depth + start + x, depth + start + m, d);                                                     \
        lanes(w, d, o);                                                                                         \
        std::copy(o, o + 4 * (m - x), out + 4 * (start + x));                                                   \
      }                                                                                                         \
    }                                                                                                           \
  }                                                                                                             \
  }

// The four channel vectors D, L, A, B of N pixels stored interleaved (pixel k at out[4k … 4k + 3]): unpack within
// 128-bit lanes (lane j of the k-th result holds pixel 4j + k), then gather the lanes in pixel order.
#define HNAV_INTERLEAVE4(D, L, A, B, out)                                                     \
  do {                                                                                        \
    const I t0 = __builtin_shufflevector(D, L, 0, 4, 1, 5);                                   \
    const I t1 = __builtin_shufflevector(A, B, 0, 4, 1, 5);                                   \
    const I t2 = __builtin_shufflevector(D, L, 2, 6, 3, 7);                                   \
    const I t3 = __builtin_shufflevector(A, B, 2, 6, 3, 7);                                   \
    const I p0 = __builtin_shufflevector(t0, t1, 0, 1, 4, 5);                                 \
    const I p1 = __builtin_shufflevector(t0, t1, 2, 3, 6, 7);                                 \
    const I p2 = __builtin_shufflevector(t2, t3, 0, 1, 4, 5);                                 \
    const I p3 = __builtin_shufflevector(t2, t3, 2, 3, 6, 7);                                 \
    std::memcpy(out, &p0, 16), std::memcpy(out + 4, &p1, 16);                                 \
    std::memcpy(out + 8, &p2, 16), std::memcpy(out + 12, &p3, 16);                            \
  } while (0)

#define HNAV_INTERLEAVE8(D, L, A, B, out)                                                     \
  do {                                                                                        \
    const I t0 = __builtin_shufflevector(D, L, 0, 8, 1, 9, 4, 12, 5, 13);                     \
    const I t1 = __builtin_shufflevector(A, B, 0, 8, 1, 9, 4, 12, 5, 13);                     \
    const I t2 = __builtin_shufflevector(D, L, 2, 10, 3, 11, 6, 14, 7, 15);                   \
    const I t3 = __builtin_shufflevector(A, B, 2, 10, 3, 11, 6, 14, 7, 15);                   \
    const I o0 = __builtin_shufflevector(t0, t1, 0, 1, 8, 9, 4, 5, 12, 13);                   \
    const I o1 = __builtin_shufflevector(t0, t1, 2, 3, 10, 11, 6, 7, 14, 15);                 \
    const I o2 = __builtin_shufflevector(t2, t3, 0, 1, 8, 9, 4, 5, 12, 13);                   \
    const I o3 = __builtin_shufflevector(t2, t3, 2, 3, 10, 11, 6, 7, 14, 15);                 \
    const I r0 = __builtin_shufflevector(o0, o1, 0, 1, 2, 3, 8, 9, 10, 11);                   \
    const I r1 = __builtin_shufflevector(o2, o3, 0, 1, 2, 3, 8, 9, 10, 11);                   \
    const I r2 = __builtin_shufflevector(o0, o1, 4, 5, 6, 7, 12, 13, 14, 15);                 \
    const I r3 = __builtin_shufflevector(o2, o3, 4, 5, 6, 7, 12, 13, 14, 15);                 \
    std::memcpy(out, &r0, 32), std::memcpy(out + 8, &r1, 32);                                 \
    std::memcpy(out + 16, &r2, 32), std::memcpy(out + 24, &r3, 32);                           \
  } while (0)

#define HNAV_INTERLEAVE16(D, L, A, B, out)                                                                        \
  do {                                                                                                            \
    const I t0 = __builtin_shufflevector(D, L, 0, 16, 1, 17, 4, 20, 5, 21, 8, 24, 9, 25, 12, 28, 13, 29);        \
    const I t1 = __builtin_shufflevector(A, B, 0, 16, 1, 17, 4, 20, 5, 21, 8, 24, 9, 25, 12, 28, 13, 29);        \
    const I t2 = __builtin_shufflevector(D, L, 2, 18, 3, 19, 6, 22, 7, 23, 10, 26, 11, 27, 14, 30, 15, 31);      \
    const I t3 = __builtin_shufflevector(A, B, 2, 18, 3, 19, 6, 22, 7, 23, 10, 26, 11, 27, 14, 30, 15, 31);      \
    const I o0 = __builtin_shufflevector(t0, t1, 0, 1, 16, 17, 4, 5, 20, 21, 8, 9, 24, 25, 12, 13, 28, 29);      \
    const I o1 = __builtin_shufflevector(t0, t1, 2, 3, 18, 19, 6, 7, 22, 23, 10, 11, 26, 27, 14, 15, 30, 31);    \
    const I o2 = __builtin_shufflevector(t2, t3, 0, 1, 16, 17, 4, 5, 20, 21, 8, 9, 24, 25, 12, 13, 28, 29);      \
    const I o3 = __builtin_shufflevector(t2, t3, 2, 3, 18, 19, 6, 7, 22, 23, 10, 11, 26, 27, 14, 15, 30, 31);    \
    const I u0 = __builtin_shufflevector(o0, o1, 0, 1, 2, 3, 16, 17, 18, 19, 4, 5, 6, 7, 20, 21, 22, 23);        \
    const I u1 = __builtin_shufflevector(o2, o3, 0, 1, 2, 3, 16, 17, 18, 19, 4, 5, 6, 7, 20, 21, 22, 23);        \
    const I u2 = __builtin_shufflevector(o0, o1, 8, 9, 10, 11, 24, 25, 26, 27, 12, 13, 14, 15, 28, 29, 30, 31);  \
    const I u3 = __builtin_shufflevector(o2, o3, 8, 9, 10, 11, 24, 25, 26, 27, 12, 13, 14, 15, 28, 29, 30, 31);  \
    const I r0 = __builtin_shufflevector(u0, u1, 0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23);        \
    const I r1 = __builtin_shufflevector(u0, u1, 8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31);  \
    const I r2 = __builtin_shufflevector(u2, u3, 0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23);        \
    const I r3 = __builtin_shufflevector(u2, u3, 8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31);  \
    std::memcpy(out, &r0, 64), std::memcpy(out + 16, &r1, 64);                                                    \
    std::memcpy(out + 32, &r2, 64), std::memcpy(out + 48, &r3, 64);                                               \
  } while (0)

HNAV_LAB_KERNELS(generic, 4, , HNAV_INTERLEAVE4)
#ifdef HNAV_FEATURES_X86_64
HNAV_LAB_KERNELS(avx2, 8, __attribute__((target("avx2"))), HNAV_INTERLEAVE8)
HNAV_LAB_KERNELS(avx512, 16, __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq"))), HNAV_INTERLEAVE16)

SimdLevel supported() {
  static const SimdLevel level = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq")) {
      return SimdLevel::kAvx512;
    }
    return __builtin_cpu_supports("avx2") ? SimdLevel::kAvx2 : SimdLevel::kSse2;
  }();
  return level;
}
#else
SimdLevel supported() { return SimdLevel::kPortable; }
#endif

#undef HNAV_LAB_KERNELS
#undef HNAV_INTERLEAVE4
#undef HNAV_INTERLEAVE8
#undef HNAV_INTERLEAVE16

}  // namespace
}  // namespace hnav::features::detail

namespace hnav::features {
SimdLevel usableSimd(SimdLevel wanted) { return std::min(wanted, detail::supported()); }
}  // namespace hnav::features

namespace hnav::features::detail {

void convertPixels(const std::uint8_t* bgr, const float* depth_m, int n, std::int32_t* out, SimdLevel simd) {
  const LabPackedTables& t = labPackedTables();
  switch (usableSimd(simd)) {
#ifdef HNAV_FEATURES_X86_64
    case SimdLevel::kAvx512: return avx512::run(t, bgr, depth_m, n, out);
    case SimdLevel::kAvx2: return avx2::run(t, bgr, depth_m, n, out);
#endif
    default: return generic::run(t, bgr, depth_m, n, out);
  }
}

void convertTile(const RgbdFrame& frame, int x0, int y0, std::int32_t* out, SimdLevel simd) {
  if (x0 + kT <= frame.width() && y0 + kT <= frame.height()) {
    const LabPackedTables& t = labPackedTables();
    switch (usableSimd(simd)) {
#ifdef HNAV_FEATURES_X86_64
      case SimdLevel::kAvx512: return avx512::tile(t, frame, x0, y0, out);
      case SimdLevel::kAvx2: return avx2::tile(t, frame, x0, y0, out);
#endif
      default: return generic::tile(t, frame, x0, y0, out);
    }
  }
  // A tile over the image's right or bottom edge: its pixels in the image row by row, 0 outside.
  const int n = std::min(kT, frame.width() - x0);
  for (int r = 0; r < kT; ++r) {
    std::int32_t* row = out + static_cast<std::size_t>(r) * kT * 4u;
    if (y0 + r >= frame.height()) {
      std::fill_n(row, kT * 4, 0);
      continue;
    }
    convertPixels(frame.bgr.ptr<std::uint8_t>(y0 + r) + 3 * x0, frame.depth_m.ptr<float>(y0 + r) + x0, n, row, simd);
    std::fill(row + 4 * n, row + 4 * kT, 0);
  }
}

}  // namespace hnav::features::detail
