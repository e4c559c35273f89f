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

/// The same conversion in fixed point, to the integer channels of our descriptor: 100·L*, 100·(a* + 128),
/// 100·(b* + 128), rounded. Per input channel a table of its (X/Xn, Y, Z/Zn) contribution in Q20, summed, rounded
/// to Q16 and looked up in a table of f(t) (Q20). No float in the pixel loop; within 0.1 of the exact CIE L*, 0.06
/// of a*, b* (tests/features/test_descriptor.cpp) — finer than OpenCV's 8-bit conversion's steps of 1.
struct LabFixedTables {
  static constexpr int kOne = 1 << 20;    // 1.0 in Q20
  static constexpr int kSteps = 1 << 16;  // f table steps over [0, 1]
  using Xyz = std::int32_t __attribute__((vector_size(16)));  // X/Xn, Y, Z/Zn, 0 in Q20
  std::array<Xyz, 256> from_b{}, from_g{}, from_r{};
  std::array<std::int32_t, kSteps + 1> f{};  // f(i / kSteps) in Q20

  LabFixedTables();

  /// f(t) in Q20 for t in Q20.
  std::int32_t fq(std::int32_t t) const {
    return f[static_cast<std::size_t>(std::clamp((t + 8) >> 4, 0, kSteps))];
  }
  /// 100·L*, 100·(a* + 128), 100·(b* + 128) of one BGR pixel into out[0..2].
  void convert(std::uint8_t b8, std::uint8_t g8, std::uint8_t r8, std::int32_t* out) const {
    const Xyz t = from_b[b8] + from_g[g8] + from_r[r8];
    const std::int64_t fx = fq(t[0]), fy = fq(t[1]), fz = fq(t[2]);
    // 100·(116 f − 16) = f·725/2^16 − 1600 (f in Q20); 100·500 (fx − fy) = (fx − fy)·3125/2^16; 100·200 → 1250.
    out[0] = static_cast<std::int32_t>(((fy * 725 + (1 << 15)) >> 16) - 1600);
    out[1] = static_cast<std::int32_t>(12800 + (((fx - fy) * 3125 + (1 << 15)) >> 16));
    out[2] = static_cast<std::int32_t>(12800 + (((fy - fz) * 1250 + (1 << 15)) >> 16));
  }
};

/// The shared fixed-point tables (built once).
const LabFixedTables& labFixedTables();

}  // namespace hnav::features
