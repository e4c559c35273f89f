#pragma once
/// @file
/// Building blocks of the binary RGB-D descriptors (ch. 4.3): CIE L*a*b* conversion, multi-channel integral
/// images with O(1) window sums (eq. 4.2–4.4), the Haar-wavelet dominant orientation of SURF, and the seeded
/// Gaussian test pattern of BRIEF/BRAND.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace hnav::features {

/// CIE L*a*b* of an 8-bit BGR image (sRGB primaries, D65 white, as OpenCV's float conversion): CV_32FC3 with
/// L* in [0, 100] and a*, b* roughly in [−128, 128]. Same values as cv::cvtColor(bgr/255, COLOR_BGR2Lab) up to
/// float rounding.
cv::Mat bgrToLab(const cv::Mat& bgr);

/// Integral images S of several non-negative integer channels (eq. 4.2), interleaved. Window sums clamp the
/// window to the image, so pixels outside count as 0 (the protocol's zero borders). Sums are kept modulo 2^32,
/// which keeps every window sum exact while it is below 2^32.
class IntegralImage {
 public:
  IntegralImage() = default;
  /// Integral images of the channels of `values` (CV_32SC1..CV_32SC4, values ≥ 0).
  explicit IntegralImage(const cv::Mat& values) { assign(values); }
  /// Recomputes for `values` (as the constructor), reusing the memory.
  void assign(const cv::Mat& values);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  int channels() const noexcept { return channels_; }

  /// Sum of channel c over pixels [x0, x1) × [y0, y1) (any integers; the part outside the image counts 0).
  std::uint32_t rectSum(int x0, int y0, int x1, int y1, int c) const {
    clampX(x0), clampX(x1), clampY(y0), clampY(y1);
    if (x1 <= x0 || y1 <= y0) return 0u;
    return s_[index(x1, y1) + c] - s_[index(x1, y0) + c] - s_[index(x0, y1) + c] + s_[index(x0, y0) + c];
  }
  /// Sums of every channel over the (2·half + 1)² window centred on (x, y), eq. 4.3/4.4; `out` has channels()
  /// entries.
  void windowSums(int x, int y, int half, std::uint32_t* out) const {
    int x0 = x - half, x1 = x + half + 1, y0 = y - half, y1 = y + half + 1;
    clampX(x0), clampX(x1), clampY(y0), clampY(y1);
    const std::size_t a = index(x0, y0), b = index(x1, y0), d = index(x0, y1), e = index(x1, y1);
    for (int c = 0; c < channels_; ++c) out[c] = s_[e + c] - s_[b + c] - s_[d + c] + s_[a + c];
  }
  /// S(x, y) of channel c, the sum over [0, x) × [0, y), for 0 ≤ x ≤ width, 0 ≤ y ≤ height.
  std::uint32_t corner(int x, int y, int c) const { return s_[index(x, y) + static_cast<std::size_t>(c)]; }
  /// The first channel's S(x, y) and the next three's, as corner() (needs 4 channels).
  const std::uint32_t* corners(int x, int y) const { return s_.data() + index(x, y); }

 private:
  void clampX(int& x) const { x = x < 0 ? 0 : (x > width_ ? width_ : x); }
  void clampY(int& y) const { y = y < 0 ? 0 : (y > height_ ? height_ : y); }
  // Offset of S(x, y) = sum over [0, x) × [0, y).
  std::size_t index(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_ + 1) + static_cast<std::size_t>(x)) *
           static_cast<std::size_t>(channels_);
  }
  int width_ = 0, height_ = 0, channels_ = 0;
  std::vector<std::uint32_t> s_;
};

/// Sampling of the Haar-wavelet orientation. The defaults are SURF's: samples spaced s = radius / 6 within the
/// radius, wavelets of side 4s, Gaussian weights σ = 2s, a sliding sector of π/3.
struct HaarOrientationOptions {
  int steps = 6;              ///< samples from the centre to the radius
  double wavelet = 4.0;       ///< wavelet side, in sample steps
  double sigma = 2.0;         ///< Gaussian weight σ, in sample steps; 0 = flat weights (all 1)
  double sector = M_PI / 3;   ///< width of the sliding sector, radians

  bool isValid(std::string* why) const;
};

/// Dominant orientation (radians, image coordinates: x right, y down, angle from +x towards +y) of the
/// neighbourhood of (x, y) within radius_px by SURF's method: Haar wavelet responses dx, dy at a grid of
/// samples, Gaussian-weighted, summed in a sliding sector; the sector with the longest sum vector gives the
/// angle of that vector. Uses channel c of the integral image. Returns 0 for a flat neighbourhood.
double haarOrientation(const IntegralImage& integral, int c, double x, double y, double radius_px,
                       const HaarOrientationOptions& options = {});

/// One test of a binary descriptor: two points (pixels, in the canonical unrotated patch, centred on the
/// keypoint).
struct PointPair {
  float x1 = 0, y1 = 0, x2 = 0, y2 = 0;
};

/// The fixed random pattern of BRIEF's "G II" layout as BRAND uses it: both points of each pair drawn i.i.d. from
/// an isotropic Gaussian (σ = sigma_px) centred on the keypoint, redrawn when outside the square patch of side
/// patch_px or when the two are closer than min_separation_px. Deterministic for a seed.
std::vector<PointPair> gaussianPattern(int pairs, double patch_px, double sigma_px, double min_separation_px,
                                       std::uint64_t seed);

/// The patch side (pixels) for a keypoint at depth z metres: BRAND's scale s = max(0.2, (3.8 − 0.4 max(2, z))/3)
/// applied to `max_patch_px`, clamped to [min_patch_px, max_patch_px] — 48 px up to 2 m, linear down to 9 px
/// at 8 m and beyond.
double depthScaledPatch(double z_m, double min_patch_px = 9.0, double max_patch_px = 48.0);

/// The depth (metres) to use at keypoint (x, y): the reading at the nearest pixel if there is one, else the
/// median of the readings within `radius` pixels; 0 when there is none.
float keypointDepth(const cv::Mat& depth_m, double x, double y, int radius);
/// max(keypointDepth(), floor) where there is a reading (else 0), without selecting the median when more than
/// half the readings are at most `floor` — for a caller to whom all depths up to the floor are alike (the patch
/// side is the largest up to 2 m).
float keypointDepthAtLeast(const cv::Mat& depth_m, double x, double y, int radius, float floor);

}  // namespace hnav::features
