// Benchmarks for hnav/slam: the cost of each step of tracking one 640 × 480 frame (4.5.4's "cost per component")
// on two consecutive fr1_rpy frames when $HNAV_DATA_DIR has them, else a synthetic frame and a copy shifted by
// 10 px. One thread.
//   bench_slam --benchmark_filter='Track|Step'

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "hnav/core/io.hpp"
#include "hnav/features/evaluation.hpp"
#include "hnav/features/synthetic.hpp"
#include "hnav/slam/tracker.hpp"

namespace hnav::slam {
namespace {

struct Pair {
  std::filesystem::path rgb, depth;  // of the second frame, for the decoding step (empty: synthetic)
  features::CameraIntrinsics camera;
  features::RgbdFrame first, second;
};

const Pair& pair() {
  static const Pair p = [] {
    cv::setNumThreads(1);
    Pair out;
    const auto list = findDataFile("rgbd-seq/freiburg1_rpy/rgb.txt");
    if (list) {
      const auto frames = features::readTumSequence(list->parent_path());
      out.camera = features::loadCameraIntrinsics(std::filesystem::path(HNAV_BENCH_SOURCE_DIR) / "data" / "cameras" /
                                                  "tum-freiburg1.yaml");
      out.first = features::loadRgbdFrame(frames[10].rgb, frames[10].depth, out.camera);
      out.second = features::loadRgbdFrame(frames[11].rgb, frames[11].depth, out.camera);
      out.rgb = frames[11].rgb;
      out.depth = frames[11].depth;
    } else {
      out.first = features::makeSyntheticFrame(640, 480, 1);
      out.camera = out.first.camera;
      out.second = features::transformFrame(out.first, features::ImageTransform::parse("translate:10"));
    }
    return out;
  }();
  return p;
}

std::shared_ptr<const features::Descriptor> descriptorOf(const benchmark::State& state) {
  return std::shared_ptr<const features::Descriptor>(features::makeDescriptor(state.range(0) == 0 ? "ours" : "orb"));
}

// One frame tracked against the previous one, everything included but decoding.
void TrackFrame(benchmark::State& state) {
  const Pair& p = pair();
  const auto descriptor = descriptorOf(state);
  for (auto _ : state) {
    state.PauseTiming();
    RgbdTracker tracker(descriptor, TrackerOptions{});
    tracker.track(p.first, 0.0);
    state.ResumeTiming();
    benchmark::DoNotOptimize(tracker.track(p.second, 1.0 / 30.0));
  }
  state.SetLabel(state.range(0) == 0 ? "ours" : "orb");
}
BENCHMARK(TrackFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void StepDecode(benchmark::State& state) {
  const Pair& p = pair();
  if (p.rgb.empty()) {
    state.SkipWithError("no fr1_rpy frames under $HNAV_DATA_DIR");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(features::loadRgbdFrame(p.rgb, p.depth, p.camera));
}
BENCHMARK(StepDecode)->Unit(benchmark::kMillisecond);

void StepDetect(benchmark::State& state) {
  const Pair& p = pair();
  const TrackerOptions options;
  for (auto _ : state) benchmark::DoNotOptimize(features::detectKeypoints(p.second, options.detector));
}
BENCHMARK(StepDetect)->Unit(benchmark::kMillisecond);

// Detection, description, undistortion and back-projection of one frame.
void StepExtract(benchmark::State& state) {
  const Pair& p = pair();
  const auto descriptor = descriptorOf(state);
  const TrackerOptions options;
  for (auto _ : state) benchmark::DoNotOptimize(extractFeatures(p.second, 0.0, *descriptor, options));
  state.SetLabel(state.range(0) == 0 ? "ours" : "orb");
}
BENCHMARK(StepExtract)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void StepMatchRansacRefine(benchmark::State& state) {
  const Pair& p = pair();
  const auto descriptor = descriptorOf(state);
  const TrackerOptions options;
  const FrameFeatures a = extractFeatures(p.first, 0.0, *descriptor, options);
  const FrameFeatures b = extractFeatures(p.second, 0.0, *descriptor, options);
  std::vector<cv::DMatch> matches;
  std::vector<Eigen::Vector3d> from, to, observations;
  const int step = static_cast<int>(state.range(1));
  for (auto _ : state) {
    matches = features::matchDescriptors(b.descriptors, a.descriptors, options.matching);
    if (step == 0) continue;
    from.clear();
    to.clear();
    observations.clear();
    for (const cv::DMatch& m : matches) {
      const auto q = static_cast<std::size_t>(m.queryIdx), t = static_cast<std::size_t>(m.trainIdx);
      if (!b.has_depth[q] || !a.has_depth[t]) continue;
      from.push_back(a.points[t]);
      to.push_back(b.points[q]);
      observations.emplace_back(b.pixels[q].x(), b.pixels[q].y(), b.points[q].z());
    }
    const features::RansacSummary fit = features::ransacRigid(from, to, options.ransac);
    if (step == 1 || !fit.success) continue;
    std::vector<Eigen::Vector3d> points, seen;
    for (const int i : fit.inliers) {
      points.push_back(from[static_cast<std::size_t>(i)]);
      seen.push_back(observations[static_cast<std::size_t>(i)]);
    }
    benchmark::DoNotOptimize(refinePose(points, seen, p.camera, fit.transform, options.huber_px, options.refine_iterations));
  }
  state.SetLabel(std::string(state.range(0) == 0 ? "ours" : "orb") +
                 (step == 0 ? ", match" : step == 1 ? ", match + RANSAC" : ", match + RANSAC + refine"));
}
BENCHMARK(StepMatchRansacRefine)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hnav::slam
