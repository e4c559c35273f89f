#pragma once
// CIE L*a*b* from 8-bit sRGB: a 256-entry linearisation table and a linearly interpolated cube root table over
// [0, 1] (the same constants as OpenCV's float conversion: D65 white, 0.008856 / 7.787 knee), and the packed
// X, Y, Z tables of the descriptor's channels.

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

/// X/Xn, Y and Z/Zn of 8-bit sRGB in Q20 from table sums: per input channel a table of its contribution to the
/// three (the same constants as LabTables), packed in one 64-bit word (21 bits each: X << 42 | Y << 21 | Z), so
/// the three words of a pixel add without carries. The descriptor's channels follow from them in float lanes
/// (lab_channels.cpp): f(Y) − 16/116, f(X) − f(Y) + 128/500 and f(Y) − f(Z) + 128/200 in Q20, i.e. L*,
/// a* + 128 and b* + 128 in units of 116, 500 and 200 · 2^-20.
struct LabPackedTables {
  static constexpr int kOne = 1 << 20;         // 1.0 in Q20
  static constexpr std::int32_t kL0 = 144631;  // 16/116 in Q20
  static constexpr std::int32_t kA0 = 268435;  // 128/500 in Q20
  static constexpr std::int32_t kB0 = 671089;  // 128/200 in Q20
  std::array<std::uint64_t, 256> from_b{}, from_g{}, from_r{};

  LabPackedTables();
};

/// The shared packed tables (built once).
const LabPackedTables& labPackedTables();

}  // namespace hnav::features
