// The view kernels of hnav::nbv at the sizes on the thesis's cupboard (door open): Algorithm 6.4
// (1280 × 960 render into a 1024² texel grid, an uncommitted candidate evaluation), 6.5 (six 1024² cube faces →
// 1024 × 512 panorama, layered and six passes) and 6.6 (a 256² utility map from one panorama), GL against the
// CPU references. GL times are wall-clock to a finished pipeline (glFinish or a read-back), so use real time;
// the CPU column is the whole process's CPU time (llvmpipe's and Embree's threads included).
//   bench_nbv --benchmark_filter='Gain|Panorama|Utility'

#include <benchmark/benchmark.h>

#include "gl_bench_support.hpp"

#include <memory>
#include <optional>

#include "hnav/core/io.hpp"
#include "hnav/nbv/information_gain.hpp"
#include "hnav/nbv/panorama.hpp"
#include "hnav/nbv/utility_map.hpp"
#include "hnav/scene/load.hpp"

namespace hnav::nbv {
namespace {

struct Setup {
  scene::Scene scene;
  scene::PosedGeometry geometry;
  RoiTexels roi;
  scene::CameraModel camera;
  Eigen::Vector3d centre;
};

const Setup* setup() {
  static const std::optional<Setup> shared = []() -> std::optional<Setup> {
    const auto path = findDataFile("scenes/cupboard.dae");
    if (!path) return std::nullopt;
    Setup s;
    s.scene = scene::loadScene(*path);
    const scene::ArticulationState open = scene::ArticulationState::uniform(s.scene, 1.0);
    s.geometry = scene::poseScene(s.scene, open);
    TexelGridOptions grid;
    grid.size = 1024;
    s.roi = buildRoiTexels(s.scene, s.geometry, grid);
    // NBVcam's pose and field of view at 1280 × 960.
    s.camera = scene::sceneCamera(s.scene, s.scene.findCamera("NBVcam"), open, 1280);
    s.camera.height = 960;
    s.camera.cy = 479.5;
    s.centre = scene::sceneCamera(s.scene, s.scene.findCamera("Camera_002"), open).pose.translation();
    return s;
  }();
  return shared ? &*shared : nullptr;
}

gl::Context* context() { return bench::sharedGlContext(); }

void GlInformationGainBench(benchmark::State& state) {
  const Setup* s = setup();
  gl::Context* c = context();
  if (s == nullptr || c == nullptr) return state.SkipWithError("no cupboard scene or no EGL");
  GlInformationGain gain(*c, s->scene, s->geometry, s->roi);
  std::size_t texels = gain.gain(s->camera, false);  // warm-up (shader compilation)
  for (auto _ : state) benchmark::DoNotOptimize(texels = gain.gain(s->camera, false));
  state.counters["texels"] = static_cast<double>(texels);
}
BENCHMARK(GlInformationGainBench)->Name("InformationGain/gl/1280x960")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// 16 orientations around NBVcam's axis drawn back to back with one read-back (GlInformationGain::gains); time per
// batch, so per view it is a sixteenth.
void GlInformationGainBatchBench(benchmark::State& state) {
  const Setup* s = setup();
  gl::Context* c = context();
  if (s == nullptr || c == nullptr) return state.SkipWithError("no cupboard scene or no EGL");
  GlInformationGain gain(*c, s->scene, s->geometry, s->roi);
  std::vector<scene::CameraModel> views(16, s->camera);
  for (std::size_t k = 0; k < views.size(); ++k) {
    const double yaw = (static_cast<double>(k) - 7.5) * 0.02;
    views[k].pose.linear() = views[k].pose.linear() * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  gain.gains(views);
  for (auto _ : state) benchmark::DoNotOptimize(gain.gains(views));
  state.counters["views"] = static_cast<double>(views.size());
}
BENCHMARK(GlInformationGainBatchBench)->Name("InformationGain/gl-batch-of-16/1280x960")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void CpuInformationGainBench(benchmark::State& state) {
  const Setup* s = setup();
  if (s == nullptr) return state.SkipWithError("no cupboard scene");
  const CpuInformationGain gain(s->scene, s->geometry, s->roi);
  TexelObservations observations = TexelObservations::none(s->roi);
  std::size_t texels = 0;
  for (auto _ : state) benchmark::DoNotOptimize(texels = gain.gain(s->camera, observations, false));
  state.counters["texels"] = static_cast<double>(texels);
}
BENCHMARK(CpuInformationGainBench)->Name("InformationGain/cpu/1280x960")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

PanoramaOptions panoramaOptions(bool layered, int face_size = 1024, int width = 1024) {
  PanoramaOptions o;
  o.face_size = face_size;
  o.width = width;
  o.layered = layered;
  return o;
}

void GlPanoramaBench(benchmark::State& state, bool layered, int face_size, int width) {
  const Setup* s = setup();
  gl::Context* c = context();
  if (s == nullptr || c == nullptr) return state.SkipWithError("no cupboard scene or no EGL");
  GlInformationGain gain(*c, s->scene, s->geometry, s->roi);
  GlPanorama panorama(*c, s->scene, s->geometry, s->roi, panoramaOptions(layered, face_size, width));
  panorama.render(s->centre, gain);
  glFinish();
  for (auto _ : state) {
    panorama.render(s->centre, gain);
    glFinish();
  }
  state.SetLabel(panorama.layered() ? "one layered pass" : "six passes");
}
BENCHMARK_CAPTURE(GlPanoramaBench, layered, true, 1024, 1024)->Name("Panorama/gl-layered/6x1024^2->1024x512")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(GlPanoramaBench, six, false, 1024, 1024)->Name("Panorama/gl-six-passes/6x1024^2->1024x512")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
// The two stages apart: the cube map alone (a tiny panorama) and the projection alone (tiny faces).
BENCHMARK_CAPTURE(GlPanoramaBench, cube, true, 1024, 16)->Name("Panorama/gl-layered/6x1024^2->16x8")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(GlPanoramaBench, projection, true, 16, 1024)->Name("Panorama/gl-layered/6x16^2->1024x512")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void CpuPanoramaBench(benchmark::State& state) {
  const Setup* s = setup();
  if (s == nullptr) return state.SkipWithError("no cupboard scene");
  const CpuPanorama panorama(s->scene, s->geometry, s->roi, panoramaOptions(true));
  const TexelObservations observations = TexelObservations::none(s->roi);
  for (auto _ : state) benchmark::DoNotOptimize(panorama.render(s->centre, observations));
}
BENCHMARK(CpuPanoramaBench)->Name("Panorama/cpu/6x1024^2->1024x512")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(3);

// The layered panorama of the setup's centre, rendered once.
std::unique_ptr<GlPanorama> renderedPanorama(gl::Context& c, const Setup& s) {
  GlInformationGain gain(c, s.scene, s.geometry, s.roi);
  auto panorama = std::make_unique<GlPanorama>(c, s.scene, s.geometry, s.roi, panoramaOptions(true));
  panorama->render(s.centre, gain);
  return panorama;
}

MapFrame frame256() {
  MapFrame f;
  f.origin = {-1.9, -2.2};
  f.resolution = 3.8 / 256.0;
  f.width = 256;
  f.height = 256;
  return f;
}

void GlUtilityMapBench(benchmark::State& state) {
  const Setup* s = setup();
  gl::Context* c = context();
  if (s == nullptr || c == nullptr) return state.SkipWithError("no cupboard scene or no EGL");
  const auto panorama = renderedPanorama(*c, *s);
  GlUtilityMap map(*c, frame256());
  map.setCost(Grid2D<float>(256, 256, 0.0f));
  map.add(*panorama);
  map.read();
  for (auto _ : state) {
    map.clear();
    map.add(*panorama);
    benchmark::DoNotOptimize(map.read());
  }
}
BENCHMARK(GlUtilityMapBench)->Name("UtilityMap/gl/1024x512->256^2")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void CpuUtilityMapBench(benchmark::State& state) {
  const Setup* s = setup();
  gl::Context* c = context();
  if (s == nullptr || c == nullptr) return state.SkipWithError("no cupboard scene or no EGL");
  const auto panorama = renderedPanorama(*c, *s);
  const std::vector<Panorama> panoramas = {panorama->read()};
  const Grid2D<float> cost(256, 256, 0.0f);
  for (auto _ : state) benchmark::DoNotOptimize(cpuUtilityMap(panoramas, cost, frame256()));
}
BENCHMARK(CpuUtilityMapBench)->Name("UtilityMap/cpu/1024x512->256^2")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace hnav::nbv
