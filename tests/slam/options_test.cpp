// Options validation of hnav::slam: every field out of range (NaN, negative, absurd) is rejected naming it.

#include <gtest/gtest.h>

#include <limits>

#include "hnav/slam/evaluation.hpp"
#include "hnav/slam/sequence.hpp"
#include "hnav/slam/tracker.hpp"
#include "hnav/slam/tum_benchmark.hpp"
#include "options_check.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::expectRejected;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SlamOptions, BenchmarkOptions) {
  expectRejected<AteOptions>([](AteOptions& o) { o.max_difference = 0.0; }, "max_difference");
  expectRejected<AteOptions>([](AteOptions& o) { o.max_difference = kNaN; }, "max_difference");
  expectRejected<AteOptions>([](AteOptions& o) { o.max_difference = 5.0; }, "max_difference");
  expectRejected<AteOptions>([](AteOptions& o) { o.offset = kNaN; }, "offset");
  expectRejected<AteOptions>([](AteOptions& o) { o.scale = -1.0; }, "scale");
  expectRejected<RpeOptions>([](RpeOptions& o) { o.delta = 0.0; }, "delta");
  expectRejected<RpeOptions>([](RpeOptions& o) { o.offset = 1e300; }, "offset");
  expectRejected<RpeOptions>([](RpeOptions& o) { o.scale = 0.0; }, "scale");
  expectRejected<TrajectoryEvalOptions>([](TrajectoryEvalOptions& o) { o.ate.scale = kNaN; }, "scale");
}

TEST(SlamOptions, TrackerAndSequenceOptions) {
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.min_inliers = 2; }, "min_inliers");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.history = 0; }, "history");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.max_depth_m = 0.0; }, "max_depth_m");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.huber_px = kNaN; }, "huber_px");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.baseline_m = -0.1; }, "baseline_m");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.refine_iterations = 0; }, "refine_iterations");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.window_px = 0.0; }, "window_px");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.local_map_frames = 0; }, "local_map_frames");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.keyframe_min_inliers = -1; }, "keyframe_min_inliers");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.matching.ratio = kNaN; }, "ratio");
  expectRejected<TrackerOptions>([](TrackerOptions& o) { o.detector.features = 0; }, "features");
  expectRejected<SequenceOptions>([](SequenceOptions& o) { o.descriptor = "sift"; }, "descriptor");
  expectRejected<SequenceOptions>([](SequenceOptions& o) { o.association_s = 0.0; }, "association_s");
  expectRejected<SequenceOptions>([](SequenceOptions& o) { o.tracker.history = 1000; }, "history");
}

}  // namespace
}  // namespace hnav::slam
