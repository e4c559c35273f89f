#pragma once
/// @file
/// Time to compute descriptors (ch. 4.5.4, Tables 4.3 and 4.4): every descriptor on the same keypoints of one
/// frame, including its per-image preparation (colour conversion, integral images, normals, pyramids), one
/// thread; the median of repeated runs (thread CPU time), scaled to 100 descriptors. The runs go in rounds:
/// each round times every descriptor for a block of runs after warm-up runs, so caches are warm within a block
/// and a shared machine's load changes hit all descriptors alike.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/features/descriptor.hpp"
#include "hnav/features/keypoints.hpp"
#include "hnav/features/rgbd_descriptor.hpp"

namespace hnav::features {

/// Settings of benchmarkDescriptors.
struct DescriptorBenchOptions {
  int keypoints = 100;       ///< keypoints described per run (all descriptors get the same ones)
  int repeats = 31;          ///< timed runs per descriptor (the median is reported)
  int warmup = 3;            ///< untimed runs before each block of timed runs
  int runs_per_round = 4;    ///< timed runs of one descriptor in a row (the rounds repeat until `repeats`)
  /// Also time each descriptor on all the detected keypoints that every descriptor describes (up to
  /// detector.features), so that the per-image work is amortised over many (a second per-100 figure).
  bool all_keypoints = true;
  DetectorOptions detector;  ///< keypoints are the first `keypoints` detected that every descriptor describes

  bool isValid(std::string* why) const;
};

/// Timing of one descriptor.
struct DescriptorTiming {
  std::string name;
  int keypoints = 0;                ///< described per run
  double median_ms_per_100 = 0.0;   ///< median time per run, scaled to 100 descriptors, milliseconds
  double min_ms_per_100 = 0.0;      ///< fastest run, scaled likewise
  int keypoints_all = 0;            ///< described per run in the all-keypoints timing (0: not run)
  double median_ms_per_100_all = 0.0;  ///< median time per run on all keypoints, scaled to 100 descriptors
  std::vector<double> runs_ms;      ///< every timed run, milliseconds (unscaled)
};

/// Result of benchmarkDescriptors.
struct DescriptorBenchSummary {
  std::vector<DescriptorTiming> timings;
  /// Our descriptor's steps (Table 4.4), median over the runs, milliseconds per descriptor; empty if "ours" was
  /// not benchmarked.
  nlohmann::json ours_breakdown_ms;
  nlohmann::json ours_breakdown_all_ms = nlohmann::json::object();  ///< the same on all keypoints (with "tiled" and "marked_tile_fraction")
  std::string hamming_kernel;       ///< CPU kernel used for Hamming distances
  double match_500_ms = 0.0;        ///< brute-force 2-NN + backward 1-NN of 500 × 500 random 256-bit rows

  nlohmann::json toJson() const;
};

/// Times each descriptor on the same keypoints of `frame` with OpenCV limited to one thread (restored after).
/// Throws InputError for invalid options and when the frame has too few keypoints that every
/// descriptor can describe.
DescriptorBenchSummary benchmarkDescriptors(const RgbdFrame& frame, const std::vector<const Descriptor*>& descriptors,
                                            const DescriptorBenchOptions& options = {});

}  // namespace hnav::features
