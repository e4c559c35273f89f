// Benchmarks for hnav/features: each descriptor on the same 100 keypoints of one frame (Table 4.3; the TUM fr2/desk
// frame when $HNAV_DATA_DIR has it, else a 640 × 480 synthetic frame), our descriptor's steps (Table 4.4) and
// the Hamming matcher against OpenCV's brute-force matcher.
//   bench_features --benchmark_filter='Describe|Step|Match'

#include <benchmark/benchmark.h>

#include <random>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "hnav/core/io.hpp"
#include "hnav/features/brand.hpp"
#include "hnav/features/keypoints.hpp"
#include "hnav/features/matching.hpp"
#include "hnav/features/opencv_descriptors.hpp"
#include "hnav/features/rgbd_descriptor.hpp"
#include "hnav/features/synthetic.hpp"

namespace hnav::features {
namespace {

struct Scene {
  RgbdFrame frame;
  std::vector<cv::KeyPoint> keypoints;  // 100 that every descriptor describes
};

const Scene& scene() {
  static const Scene s = [] {
    cv::setNumThreads(1);
    Scene out;
    const auto camera = findDataFile("rgbd/tum-fr2-desk/camera.yaml");
    if (camera) {
      const auto dir = camera->parent_path();
      out.frame = loadRgbdFrame(dir / "1.png", dir / "1_depth.png", loadCameraIntrinsics(*camera));
    } else {
      out.frame = makeSyntheticFrame(640, 480, 1);
    }
    // The first 100 detected keypoints that every descriptor describes, as detected (each descriptor rewrites
    // the size and angle of the keypoints it is given, so each runs on a copy).
    std::vector<cv::KeyPoint> detected = detectKeypoints(out.frame);
    for (std::size_t i = 0; i < detected.size(); ++i) detected[i].class_id = static_cast<int>(i);
    std::vector<int> described(detected.size(), 0);
    const std::vector<std::string> names = descriptorNames();
    for (const std::string& name : names) {
      std::vector<cv::KeyPoint> copy = detected;
      makeDescriptor(name)->compute(out.frame, copy);
      for (const cv::KeyPoint& k : copy) ++described[static_cast<std::size_t>(k.class_id)];
    }
    for (std::size_t i = 0; i < detected.size() && out.keypoints.size() < 100; ++i) {
      if (described[i] == static_cast<int>(names.size())) out.keypoints.push_back(detected[i]);
    }
    return out;
  }();
  return s;
}

template <typename D>
void BM_Describe100(benchmark::State& state) {
  const Scene& s = scene();
  const D descriptor;
  for (auto _ : state) {
    std::vector<cv::KeyPoint> k = s.keypoints;
    benchmark::DoNotOptimize(descriptor.compute(s.frame, k));
  }
  state.counters["keypoints"] = static_cast<double>(s.keypoints.size());
}
BENCHMARK(BM_Describe100<OrbDescriptor>)->Name("Describe100/orb")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Describe100<RgbdDescriptor>)->Name("Describe100/ours")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Describe100<BrandDescriptor>)->Name("Describe100/brand")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Describe100<SiftDescriptor>)->Name("Describe100/sift")->Unit(benchmark::kMillisecond);

// Ours at each vector level (the same bits): what a processor without AVX-512 (or AVX2) runs.
void BM_Describe100OursAt(benchmark::State& state) {
  const Scene& s = scene();
  RgbdDescriptorOptions options;
  options.simd = static_cast<SimdLevel>(state.range(0));
  const RgbdDescriptor descriptor(options);
  for (auto _ : state) {
    std::vector<cv::KeyPoint> k = s.keypoints;
    benchmark::DoNotOptimize(descriptor.compute(s.frame, k));
  }
}
BENCHMARK(BM_Describe100OursAt)->Name("Describe100/ours_avx2")->Arg(static_cast<int>(SimdLevel::kAvx2))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Describe100OursAt)->Name("Describe100/ours_sse2")->Arg(static_cast<int>(SimdLevel::kSse2))->Unit(benchmark::kMillisecond);

// Our channels of the whole frame at each vector level (the same values), against OpenCV's 8-bit and float
// BGR → L*a*b* conversions of the same frame (colour only, one thread).
void BM_StepChannels(benchmark::State& state) {
  const auto simd = static_cast<SimdLevel>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(RgbdDescriptor::channels(scene().frame, simd));
  state.counters["pixels"] = benchmark::Counter(static_cast<double>(scene().frame.bgr.total()),
                                                benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_StepChannels)->Name("Step/lab_and_depth_channels/avx512")->Arg(static_cast<int>(SimdLevel::kAvx512))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepChannels)->Name("Step/lab_and_depth_channels/avx2")->Arg(static_cast<int>(SimdLevel::kAvx2))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepChannels)->Name("Step/lab_and_depth_channels/sse2")->Arg(static_cast<int>(SimdLevel::kSse2))->Unit(benchmark::kMillisecond);

void BM_OpenCvLab(benchmark::State& state) {
  cv::Mat input = scene().frame.bgr, lab;
  if (state.range(0) != 0) scene().frame.bgr.convertTo(input, CV_32F, 1.0 / 255.0);
  for (auto _ : state) {
    cv::cvtColor(input, lab, cv::COLOR_BGR2Lab);
    benchmark::DoNotOptimize(lab.data);
  }
  state.counters["pixels"] = benchmark::Counter(static_cast<double>(input.total()),
                                                benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_OpenCvLab)->Name("Step/lab_opencv_cvtColor/8u")->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenCvLab)->Name("Step/lab_opencv_cvtColor/32f")->Arg(1)->Unit(benchmark::kMillisecond);

void BM_StepIntegral(benchmark::State& state) {
  const cv::Mat values = RgbdDescriptor::channels(scene().frame);
  for (auto _ : state) benchmark::DoNotOptimize(IntegralImage(values));
}
BENCHMARK(BM_StepIntegral)->Name("Step/integral_images")->Unit(benchmark::kMillisecond);

void BM_StepOrientation(benchmark::State& state) {
  const IntegralImage integral(RgbdDescriptor::channels(scene().frame));
  const RgbdDescriptor ours;
  for (auto _ : state) {
    for (const cv::KeyPoint& k : scene().keypoints) benchmark::DoNotOptimize(ours.orientation(integral, k.pt.x, k.pt.y, 48));
  }
}
BENCHMARK(BM_StepOrientation)->Name("Step/orientation_x100")->Unit(benchmark::kMillisecond);

cv::Mat randomRows(int rows, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  cv::Mat m(rows, 32, CV_8U);
  for (int i = 0; i < rows * 32; ++i) m.data[i] = static_cast<std::uint8_t>(rng());
  return m;
}

void BM_MatchOurs(benchmark::State& state) {
  const cv::Mat a = randomRows(500, 1), b = randomRows(500, 2);
  for (auto _ : state) benchmark::DoNotOptimize(knnMatch2(a, b));
}
BENCHMARK(BM_MatchOurs)->Name("Match/knn2_500x500/hnav")->Unit(benchmark::kMillisecond);

void BM_MatchOpenCv(benchmark::State& state) {
  const cv::Mat a = randomRows(500, 1), b = randomRows(500, 2);
  const cv::BFMatcher matcher(cv::NORM_HAMMING);
  for (auto _ : state) {
    std::vector<std::vector<cv::DMatch>> m;
    matcher.knnMatch(a, b, m, 2);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MatchOpenCv)->Name("Match/knn2_500x500/opencv")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hnav::features
