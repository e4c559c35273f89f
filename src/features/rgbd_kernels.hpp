#pragma once
// The per-pixel and per-keypoint kernels of our descriptor (internal to hnav::features): the integer channels
// (depth in mm and L*, a* + 128, b* + 128 in Q20, lab_channels.cpp), and the orientation and the tests read from
// the corner values of either kind of integral image through one view.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hnav/features/integral_image.hpp"
#include "hnav/features/rgbd_descriptor.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "hnav/features/tiled_integral_image.hpp"

namespace hnav::features::detail {

/// Corner values S(x, y) of four interleaved channels, row y read through pixel row py (see
/// TiledIntegralImage::rowOf): row address base + (y + (py >> band_shift)) · stride. A whole-image integral has
/// one band (band_shift 30).
struct CornerGrid {
  const std::uint32_t* base = nullptr;
  std::size_t stride = 0;  // entries per stored row
  int band_shift = 30;
  int width = 0, height = 0;

  static CornerGrid of(const IntegralImage& s);
  static CornerGrid of(const TiledIntegralImage& s);
  const std::uint32_t* row(int y, int py) const {
    return base + static_cast<std::size_t>(y + (py >> band_shift)) * stride;
  }
};

/// The descriptor's channels of n pixels (4 entries each) from BGR bytes and depth in metres (lab_channels.cpp;
/// the same values with every SimdLevel).
void convertPixels(const std::uint8_t* bgr, const float* depth_m, int n, std::int32_t* out,
                   SimdLevel simd = SimdLevel::kAvx512);
/// The channels of the tile with origin (x0, y0), TiledIntegralImage::kTile pixels square, 0 outside the image.
void convertTile(const RgbdFrame& frame, int x0, int y0, std::int32_t* out, SimdLevel simd = SimdLevel::kAvx512);

/// haarOrientation() on channel 1 (L*) of the grid, with the same samples and sums in the same order (so the
/// same result), the sample coordinates clipped once per row and column instead of once per response.
/// `max_value`: a bound on the channel's values (for the choice of 32-bit sums).
double gridOrientation(const CornerGrid& grid, double x, double y, double radius_px,
                       const HaarOrientationOptions& options, std::uint32_t max_value = 0xFFFFFFFFu);

/// Sets the 256 bits (Fig. 4.2) of a keypoint at (x, y) into `row` (32 zeroed bytes): pair j compares the sums
/// of the (2·half + 1)² windows at (x, y) + R·p1 and (x, y) + R·p2, R = [c −s; s c]. `subpixel`: the window
/// sums at the exact (fractional) centres, bilinearly interpolated between the four integer-centred windows;
/// else at the rounded centres around the rounded keypoint. `inside`: every window lies inside the image (the
/// caller checked the footprint), so none needs clipping. `simd`: the widest vector code allowed (AVX2 window
/// sums, SSE2 bit spreading) where the processor has it (the same bits; RgbdDescriptorOptions::simd).
void gridTests(const CornerGrid& grid, const std::vector<PointPair>& pattern, double x, double y, double c,
               double s, int half, bool subpixel, bool inside, std::uint8_t* row,
               SimdLevel simd = SimdLevel::kAvx512);

}  // namespace hnav::features::detail
