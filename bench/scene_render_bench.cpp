// Renders of the thesis's cupboard scene and of a generated kitchen: GLES 3.2 (llvmpipe on CPU-only machines)
// against the Embree ray caster, 640 × 480 colour + depth after warm-up.
//   bench_scene --benchmark_filter='Render|RayCast'
// GL times are wall-clock (llvmpipe renders on its own threads), so use real_time for both.

#include <benchmark/benchmark.h>

#include "gl_bench_support.hpp"

#include <algorithm>
#include <memory>
#include <optional>

#include "hnav/core/io.hpp"
#include "hnav/scene/generator.hpp"
#include "hnav/scene/load.hpp"
#include "hnav/scene/render.hpp"

namespace hnav::scene {
namespace {

struct View {
  Scene scene;
  PosedGeometry geometry;
  CameraModel camera;
};

// The cupboard seen from its NBVcam with a 640 × 480 image of the same horizontal field of view.
std::optional<View> cupboardView() {
  const auto path = findDataFile("scenes/cupboard.dae");
  if (!path) return std::nullopt;
  View v{loadScene(*path), {}, {}};
  const ArticulationState state = ArticulationState::uniform(v.scene, 0.0);
  v.geometry = poseScene(v.scene, state);
  v.camera = sceneCamera(v.scene, v.scene.findCamera("NBVcam"), state, 640);
  v.camera.height = 480;
  v.camera.cy = 239.5;
  return v;
}

View kitchenView() {
  View v{generateScene(GeneratorOptions{}), {}, {}};
  const ArticulationState state = ArticulationState::uniform(v.scene, 1.0);
  v.geometry = poseScene(v.scene, state);
  v.camera = sceneCamera(v.scene, v.scene.findCamera("Camera"), state, 640);
  return v;
}

gl::Context* context() { return bench::sharedGlContext(); }

void glRender(benchmark::State& state, const std::optional<View>& view) {
  if (!view) return state.SkipWithError("scenes/cupboard.dae not found");
  gl::Context* c = context();
  if (c == nullptr) return state.SkipWithError("no EGL device");
  GlRenderer renderer(*c);
  renderer.setGeometry(view->geometry);
  for (int i = 0; i < 5; ++i) renderer.render(view->camera);  // warm-up: shader JIT, FBO allocation
  std::size_t hits = 0;
  for (auto _ : state) {
    const RenderImages images = renderer.render(view->camera);
    hits = static_cast<std::size_t>(std::count_if(images.depth.begin(), images.depth.end(), [](float d) { return d > 0; }));
    benchmark::DoNotOptimize(images.colour.data());
  }
  state.counters["pixels_hit"] = static_cast<double>(hits);
  state.counters["triangles"] = static_cast<double>(view->geometry.triangles.size());
}

void rayCast(benchmark::State& state, const std::optional<View>& view) {
  if (!view) return state.SkipWithError("scenes/cupboard.dae not found");
  const RayCaster caster(view->geometry);
  caster.render(view->camera);
  for (auto _ : state) {
    const RenderImages images = caster.render(view->camera);
    benchmark::DoNotOptimize(images.colour.data());
  }
}

void BM_GlRenderCupboard640x480(benchmark::State& state) { glRender(state, cupboardView()); }
void BM_RayCastCupboard640x480(benchmark::State& state) { rayCast(state, cupboardView()); }
void BM_GlRenderKitchen640x480(benchmark::State& state) { glRender(state, kitchenView()); }
void BM_RayCastKitchen640x480(benchmark::State& state) { rayCast(state, kitchenView()); }

BENCHMARK(BM_GlRenderCupboard640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RayCastCupboard640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GlRenderKitchen640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RayCastKitchen640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hnav::scene
