#pragma once
/// @file
/// Our binary RGB-D descriptor (ch. 4.3, Fig. 4.2): 256 bits in four fields of 64 — depth D, intensity L*, and
/// the colour components a*, b* of CIE L*a*b*. Each bit compares the sums over two 9×9 windows (integral images,
/// eq. 4.2–4.4, interpolated at subpixel centres) of one channel at a pair of points drawn once from a seeded
/// Gaussian pattern; the pattern is scaled with the keypoint's depth (patch 48 px at ≤ 2 m down to 9 px at 8 m)
/// and rotated to the dominant orientation of the Haar wavelet responses of L*.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/features/descriptor.hpp"
#include "hnav/features/integral_image.hpp"
#include "hnav/features/simd.hpp"

namespace hnav::features {

/// Settings of our descriptor; the defaults are the thesis's design (4.3), the rest is documented tuning.
struct RgbdDescriptorOptions {
  int window_px = 9;               ///< side of the summed windows (4.3: 9×9)
  double min_patch_px = 9.0;       ///< patch side at 8 m and beyond (4.3: 9×9)
  double max_patch_px = 48.0;      ///< patch side at 2 m and closer (4.3: 48×48)
  double pattern_sigma = 0.2;      ///< σ of the Gaussian pattern as a fraction of the patch side (BRIEF: 1/5)
  double min_pair_separation = 0.1;  ///< least distance between a pair's points, fraction of the patch side
  double orientation_radius = 0.55;  ///< radius of the Haar orientation window, fraction of the patch side
  /// Sampling of the Haar responses: 12 steps to the radius, wavelets of 8 steps, flat weights and the full
  /// circle as the sector (so the angle is that of the sum of all responses) — tuned on the TUM frames and the
  /// 100 fr1_rpy frames (docs/benchmarks.md): median error 1.3–1.5° under rotate:30, against 6.4° with SURF's
  /// 6 / 4 / 2 / π/3.
  HaarOrientationOptions orientation{12, 8.0, 0.0, 2.0 * M_PI};
  /// Also scale patch and windows by the keypoint's detector scale (size / keypoint_reference_size, i.e.
  /// 1.2^level for ORB keypoints, clamped to [1/4, 4]), so keypoints found at one place on several pyramid
  /// levels differ.
  bool keypoint_scale = true;
  double keypoint_reference_size = 31.0;  ///< keypoint size at pyramid level 0 (ORB: 31)
  /// When the keypoint pixel has no depth: the median reading within this many pixels (half the largest patch).
  int depth_search_radius = 24;
  /// The per-image work (L*a*b*, depth in mm, integral images) is done only on the 16 × 16 tiles that the
  /// keypoints' footprints (orientation samples and rotated test windows) touch while those are fewer than this
  /// fraction of the image's tiles, else on the whole image, which is then cheaper (no per-tile overhead).
  /// Both give the same sums, so the same descriptors. 0: always the whole image; > 1: always tiles.
  double max_tiled_fraction = 0.9;
  /// Window sums at the exact rotated and scaled pattern points (bilinear between the four integer-centred
  /// windows around each) instead of at points rounded to the pixel grid, so a keypoint found off its rotated
  /// twin's pixel still sums the same areas; its gain and cost: docs/benchmarks.md (features, decisions).
  bool subpixel_windows = true;
  /// Vector instructions for the L*a*b* channels (16 pixels per AVX-512 instruction) and the subpixel window
  /// sums (AVX2: two corners per load), up to this level where the processor has them: the same bits at every
  /// level (tested). kSse2: the SSE2 / generic kernels only.
  SimdLevel simd = SimdLevel::kAvx512;
  std::uint64_t seed = 20170601;   ///< seed of the pattern

  bool isValid(std::string* why) const;
};

/// Time spent in each step of one compute() call (Table 4.4), seconds of thread CPU time.
struct RgbdDescriptorTimings {
  double lab_s = 0.0;          ///< keypoint depths and footprints, L*a*b* conversion and depth in mm
  double integral_s = 0.0;     ///< integral images of D, L*, a*, b*
  double orientation_s = 0.0;  ///< canonical orientation (Haar wavelets)
  double tests_s = 0.0;        ///< depth, intensity and colour tests
  int descriptors = 0;         ///< descriptors made
  int tiled_calls = 0;         ///< calls that worked on the footprints' tiles only
  int whole_image_calls = 0;   ///< calls that worked on the whole image
  double marked_tile_fraction = 0.0;  ///< of the last call: tiles touched by footprints / all tiles

  nlohmann::json toJson() const;
};

/// Our descriptor ("ours"). Keypoints without a depth reading nearby are dropped.
class RgbdDescriptor final : public Descriptor {
 public:
  explicit RgbdDescriptor(RgbdDescriptorOptions options = {});

  std::string name() const override { return "ours"; }
  DescriptorNorm norm() const override { return DescriptorNorm::kHamming; }
  double maxDistance() const override { return 256.0; }
  bool needsDepth() const override { return true; }
  cv::Mat compute(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints) const override;

  /// compute() that also reports the time of each step.
  cv::Mat computeTimed(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints,
                       RgbdDescriptorTimings* timings) const;

  /// The 64 window pairs in canonical patch units (pixels of the 48 px patch).
  const std::vector<PointPair>& pattern() const noexcept { return pattern_; }
  const RgbdDescriptorOptions& options() const noexcept { return options_; }

  /// The integer channels the tests compare, CV_32SC4: depth in millimetres (0 = no reading), L*·2^20/116,
  /// (a* + 128)·2^20/500, (b* + 128)·2^20/200 (fixed point of the CIE f(t) differences; only sums of one channel
  /// are compared, so the scales do not matter).
  static cv::Mat channels(const RgbdFrame& frame, SimdLevel simd = SimdLevel::kAvx512);
  /// The canonical orientation (radians) of a keypoint at (x, y) with the given patch side.
  double orientation(const IntegralImage& integral, double x, double y, double patch_px) const;

 private:
  friend struct RgbdDescriptorWorkspace;
  // Pixel box [x0, x1) × [y0, y1) that a keypoint's orientation and tests read, and within it the two rounded
  // discs they really read: the pixels within L∞ distance orient_margin of the disc of radius orient_radius
  // about the keypoint (the orientation samples' squares) or tests_margin of the one of radius tests_radius
  // (the rotated test windows).
  struct Footprint {
    int x0, y0, x1, y1;
    double orient_radius, orient_margin, tests_radius, tests_margin;
    // Whether the tile [tx0, tx1) × [ty0, ty1) holds a pixel of either disc of the keypoint at (x, y).
    bool touches(double x, double y, int tx0, int ty0, int tx1, int ty1) const;
  };
  // One keypoint to describe.
  struct Planned {
    std::size_t index;   // in the caller's keypoints
    double side;         // patch side, pixels
    double level;        // keypoint scale (1 without keypoint_scale)
    double angle = 0.0;  // canonical orientation, radians
    bool inside = false; // the footprint lies inside the image
  };
  Footprint footprint(float x, float y, double patch_px, double level) const;
  int windowHalf(double level) const;

  RgbdDescriptorOptions options_;
  std::vector<PointPair> pattern_;
  double pattern_radius_ = 0.0;  // largest distance of a pattern point from the centre, canonical pixels
};

}  // namespace hnav::features
