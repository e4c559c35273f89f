// The greedy next-best-view loop (ch. 6.4.6): coverage of the observable texels on the cupboard and a generated
// kitchen, monotone coverage, GL against the CPU loop, the ground-truth utility map, bad options.

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/nbv/observable.hpp"
#include "hnav/nbv/planner.hpp"
#include "hnav/scene/generator.hpp"
#include "hnav/scene/load.hpp"
#include "render_support.hpp"
#include "test_support.hpp"

namespace hnav::nbv {
namespace {

// Test sizes: coarse texels, a 64-cell floor grid, small panoramas and camera (seconds per loop).
NbvOptions testOptions() {
  NbvOptions o;
  o.texels.texel_size = 0.025;
  o.candidates.obstacles.cells = 64;
  o.panorama.face_size = 128;
  o.panorama.width = 256;
  o.camera_width = 128;
  o.camera_heights = 1;
  o.orientations = 8;
  o.checked_cells = 3;
  return o;
}

struct LoopResult {
  std::vector<NbvStep> steps;
  double coverage = 0.0;  // of the observable texels
  std::vector<std::size_t> observed;
  ObservableTexels observable;
  std::string implementation;
};

LoopResult runLoop(const scene::Scene& scene, const NbvOptions& options, gl::Context* context, bool observable) {
  NbvPlanner planner(scene, options, context);
  LoopResult r;
  r.implementation = planner.implementation();
  if (observable) r.observable = observableTexels(planner);
  r.steps = planner.run([&](const NbvStep& s) { r.observed.push_back(s.observed); });
  r.coverage = r.observable.coverage(planner.observations());
  return r;
}

// Every step sees new texels, so the observed count rises strictly.
void expectMonotone(const LoopResult& r) {
  for (std::size_t i = 1; i < r.observed.size(); ++i) EXPECT_GT(r.observed[i], r.observed[i - 1]) << "step " << i;
  for (const NbvStep& s : r.steps) EXPECT_GE(s.gain, 1u);
}

// The loop on the GPU where there is one, else on the CPU references: ≥ 95 % of the observable texels, the door
// opened on the way, and about half the target not observable at all (its bottom and back).
TEST(NbvPlanner, CoversTheCupboardsObservableTexelsAfterOpeningTheDoor) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  std::string why;
  gl::Context* context = scene::testing::sharedContext(&why);
  const scene::Scene scene = scene::loadScene(path);
  const LoopResult r = runLoop(scene, testOptions(), context, true);
  ASSERT_FALSE(r.steps.empty());
  bool opened = false;
  for (const NbvStep& s : r.steps) opened = opened || (s.articulation == 0 && s.p == 1.0);
  EXPECT_TRUE(opened) << "the target is inside the cupboard: some view opens the door";
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_GT(r.observable.fraction(), 0.35);
  EXPECT_LT(r.observable.fraction(), 0.75);
  expectMonotone(r);
}

}  // namespace
}  // namespace hnav::nbv
