#pragma once
// CIE L*a*b* from 8-bit sRGB by table lookups: a 256-entry linearisation table and a linearly interpolated cube
// root table over [0, 1] (the same constants as OpenCV's float conversion: D65 white, 0.008856 / 7.787 knee).

#include <algorithm>
#include <array>
#include <cstdint>

namespace hnav::features {

struct LabTables {
  static constexpr int kCubeSteps = 4096;
  static constexpr double kEpsilon = 0.008856;
  std::array<float, 256> linear{};
  std::array<float, kCubeSteps + 2> cube{};

  LabTables();

  /// f(t) of CIE L*a*b* for t in [0, 1].
  float f(float t) const {
    const float u = std::clamp(t, 0.0f, 1.0f) * kCubeSteps;
    const int i = static_cast<int>(u);
    const float w = u - static_cast<float>(i);
    return cube[i] + w * (cube[i + 1] - cube[i]);
  }
  /// L*, a*, b* of one BGR pixel into out[0..2].
  void convert(std::uint8_t b8, std::uint8_t g8, std::uint8_t r8, float* out) const {
    const float r = linear[r8], g = linear[g8], b = linear[b8];
    const float x = (0.412453f * r + 0.357580f * g + 0.180423f * b) * (1.0f / 0.950456f);
    const float y = 0.212671f * r + 0.715160f * g + 0.072169f * b;
    const float z = (0.019334f * r + 0.119193f * g + 0.950227f * b) * (1.0f / 1.088754f);
    const float fx = f(x), fy = f(y), fz = f(z);
    out[0] = y > static_cast<float>(kEpsilon) ? 116.0f * fy - 16.0f : 903.3f * y;
    out[1] = 500.0f * (fx - fy);
    out[2] = 200.0f * (fy - fz);
  }
};

/// The shared tables (built once).
const LabTables& labTables();

/// The same conversion in fixed point, to the integer channels of our descriptor: f(Y) − 16/116, f(X) − f(Y) +
/// 128/500 and f(Y) − f(Z) + 128/200 in Q20, i.e. L*, a* + 128 and b* + 128 in units of 116, 500 and 200 · 2^-20
/// (the tests compare sums of one channel, so only the sign of a scale matters). Per input channel a table of
/// its (X/Xn, Y, Z/Zn) contribution in Q20, the three packed in one 64-bit word (21 bits each, so the three words
/// add without carries); the sums, rounded to Q16, index a table of f(t) in Q20. No float or multiply in the
/// pixel loop; within 0.013 of the exact CIE L*, 0.065 of a*, 0.03 of b* over all 2^24 colours
/// (tests/features/test_descriptor.cpp) — OpenCV's 8-bit conversion has steps of 1.
struct LabFixedTables {
  static constexpr int kOne = 1 << 20;    // 1.0 in Q20
  static constexpr int kSteps = 1 << 16;  // f table steps over [0, 1]
  static constexpr std::int32_t kL0 = 144631;     // 16/116 in Q20
  static constexpr std::int32_t kA0 = 268435;     // 128/500 in Q20
  static constexpr std::int32_t kB0 = 671089;     // 128/200 in Q20
  std::array<std::uint64_t, 256> from_b{}, from_g{}, from_r{};  // X/Xn << 42 | Y << 21 | Z/Zn, Q20
  std::array<std::int32_t, kSteps + 16> f{};  // f(i / kSteps) in Q20 (a little past 1 for rounding)

  LabFixedTables();

  /// L*·2^20/116, (a* + 128)·2^20/500, (b* + 128)·2^20/200 of one BGR pixel into out[0..2].
  void convert(std::uint8_t b8, std::uint8_t g8, std::uint8_t r8, std::int32_t* out) const { lab(xyz(b8, g8, r8), out); }
  /// The packed X/Xn, Y, Z/Zn of one BGR pixel (Q20, each plus 8 to round it to Q16).
  std::uint64_t xyz(std::uint8_t b8, std::uint8_t g8, std::uint8_t r8) const {
    // from_b carries the +8 that rounds each Q20 field to Q16.
    return from_b[b8] + from_g[g8] + from_r[r8];
  }
  /// convert() from the packed xyz().
  void lab(std::uint64_t t, std::int32_t* out) const {
    const std::int32_t fx = f[static_cast<std::size_t>(t >> 46)];
    const std::int32_t fy = f[static_cast<std::size_t>((t >> 25) & 0x1FFFFu)];
    const std::int32_t fz = f[static_cast<std::size_t>((t >> 4) & 0x1FFFFu)];
    out[0] = fy - kL0;
    out[1] = fx - fy + kA0;
    out[2] = fy - fz + kB0;
  }
};

/// The shared fixed-point tables (built once).
const LabFixedTables& labFixedTables();

}  // namespace hnav::features
