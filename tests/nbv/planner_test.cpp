// The greedy next-best-view loop (ch. 6.4.6): coverage of the observable texels on the cupboard and a generated
// kitchen, monotone coverage, GL against the CPU loop, the ground-truth utility map, bad options.

#include <algorithm>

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

// The shared GL context, or null (the CPU references) where there is none.
gl::Context* contextOrNull() {
  std::string why;
  return scene::testing::sharedContext(&why);
}

struct LoopResult {
  std::vector<NbvStep> steps;
  double coverage = 0.0;  // of the observable texels
  std::vector<std::size_t> observed;
  std::vector<double> coverages;  // of the observable texels after each step (with `observable`)
  ObservableTexels observable;
  std::string implementation;
};

LoopResult runLoop(const scene::Scene& scene, const NbvOptions& options, gl::Context* context, bool observable) {
  NbvPlanner planner(scene, options, context);
  LoopResult r;
  r.implementation = planner.implementation();
  if (observable) {
    r.observable = observableTexels(planner);
    planner.setObservable(r.observable);
  }
  r.steps = planner.run([&](const NbvStep& s) {
    r.observed.push_back(s.observed);
    if (observable) r.coverages.push_back(r.observable.coverage(planner.observations()));
  });
  r.coverage = r.observable.coverage(planner.observations());
  return r;
}

// Every step sees new texels, so the observed count rises strictly.
void expectMonotone(const LoopResult& r) {
  for (std::size_t i = 1; i < r.observed.size(); ++i) EXPECT_GT(r.observed[i], r.observed[i - 1]) << "step " << i;
  for (const NbvStep& s : r.steps) EXPECT_GE(s.gain, 1u);
}

// The loop on the GPU where there is one, else on the CPU references: ≥ 95 % of the observable texels, the door
// opened on the way, and about half the target not observable at all (its bottom and back). With a state margin
// of 0.3 the door moves twice at most (open, close); without the margin rule it moves 4 times at these sizes.
TEST(NbvPlanner, CoversTheCupboardsObservableTexelsAfterOpeningTheDoor) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  gl::Context* context = contextOrNull();
  const scene::Scene scene = scene::loadScene(path);
  NbvOptions options = testOptions();
  options.state_margin = 0.3;
  const LoopResult r = runLoop(scene, options, context, true);
  ASSERT_FALSE(r.steps.empty());
  bool opened = false;
  for (const NbvStep& s : r.steps) opened = opened || (s.articulation == 0 && s.p == 1.0);
  EXPECT_TRUE(opened) << "the target is inside the cupboard: some view opens the door";
  int moves = r.steps[0].articulation >= 0 ? 1 : 0;
  for (std::size_t i = 1; i < r.steps.size(); ++i) moves += r.steps[i].state.p != r.steps[i - 1].state.p ? 1 : 0;
  EXPECT_LE(moves, 2) << "door moves";
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_GT(r.observable.fraction(), 0.35);
  EXPECT_LT(r.observable.fraction(), 0.75);
  expectMonotone(r);
}

// A generated kitchen (seed 3: two counter cupboards and a wall cupboard, hinged doors): the same coverage of what
// is observable, and 95 % of it within 10 steps: the gain floor (NbvOptions::gain_floor) makes a step prefer views
// that see a share of what is left; with the plain U (gain_floor 0) the nearest small views come first and 95 %
// takes more than 10 steps.
TEST(NbvPlanner, CoversAGeneratedKitchensObservableTexels) {
  gl::Context* context = contextOrNull();
  scene::GeneratorOptions g;
  g.seed = 3;
  g.min_cupboards = 2;
  g.max_cupboards = 2;
  g.textures = false;
  const scene::Scene kitchen = scene::generateScene(g);
  NbvOptions options = testOptions();
  options.texels.texel_size = 0.015;  // its regions are small: 2.5 cm texels leave a few hundred
  const LoopResult r = runLoop(kitchen, options, context, true);
  bool opened = false;
  for (const NbvStep& s : r.steps) opened = opened || s.articulation >= 0;
  EXPECT_TRUE(opened);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_GE(r.coverage, 0.95);
  const auto to95 = std::find_if(r.coverages.begin(), r.coverages.end(), [](double c) { return c >= 0.95; });
  RecordProperty("steps_to_95", std::to_string(to95 - r.coverages.begin() + 1));
  EXPECT_LE(to95 - r.coverages.begin() + 1, 10) << "steps to 95 % of the observable texels";
  expectMonotone(r);
}

// When no ranked view gains (or none reaches the gain floor), the loop looks from where unseen observable texels
// were found visible instead of stopping. On the kitchen of `hnav scene generate --kind kitchen --no-textures --seed
// 3` (tuning set) the fallback first steps in below 90 % of the observable texels (at these sizes) and takes the
// loop to ≥ 95 %.
TEST(NbvPlanner, FallsBackToViewsOfUnseenObservableTexels) {
  gl::Context* context = contextOrNull();
  scene::GeneratorOptions g;
  g.seed = 3;
  g.textures = false;
  const scene::Scene scene = scene::generateScene(g);
  NbvOptions options = testOptions();
  options.orientations = 2;
  options.checked_cells = 1;
  options.candidates.obstacles.cells = 48;
  options.camera_width = 96;
  options.panorama.face_size = 64;
  options.panorama.width = 128;
  const LoopResult r = runLoop(scene, options, context, true);
  std::size_t fallbacks = 0;
  double before = 0.0;  // coverage when the ranked views first found nothing
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    if (r.steps[i].fallback && fallbacks++ == 0 && i > 0) before = r.coverages[i - 1];
  }
  ASSERT_GT(fallbacks, 0u) << "the ranked views alone reach " << r.coverage;
  RecordProperty("coverage_ranked_only", std::to_string(before));
  EXPECT_LT(before, 0.9);
  EXPECT_GE(r.coverage, 0.95);
  expectMonotone(r);
}

// GL and CPU loops take the same decisions on the first steps: the same articulation state at every step and
// gains within Alg. 6.4's stated bound (1 % + 5 texels per view), the observed totals within 2 %.
TEST(NbvPlanner, GlAndCpuLoopsAgreeOnTheCupboard) {
  HNAV_REQUIRE_GL(context);
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  const scene::Scene scene = scene::loadScene(path);
  NbvOptions options = testOptions();
  options.max_steps = 6;
  const LoopResult gl = runLoop(scene, options, context, false);
  const LoopResult cpu = runLoop(scene, options, nullptr, false);
  ASSERT_EQ(gl.implementation, "gl");
  ASSERT_EQ(cpu.implementation, "cpu");
  ASSERT_EQ(gl.steps.size(), cpu.steps.size());
  for (std::size_t i = 0; i < gl.steps.size(); ++i) {
    EXPECT_EQ(gl.steps[i].state.p, cpu.steps[i].state.p) << "step " << i;
    const double bound = 0.01 * static_cast<double>(cpu.steps[i].gain) + 5.0;
    EXPECT_LE(std::abs(static_cast<double>(gl.steps[i].gain) - static_cast<double>(cpu.steps[i].gain)), bound);
  }
  const double g = static_cast<double>(gl.observed.back()), c = static_cast<double>(cpu.observed.back());
  EXPECT_LE(std::abs(g - c), 0.02 * c);
}

// The estimated utility map of the open cupboard against the exhaustive one (Fig. 6.5): positively rank
// correlated over the camera-surface cells, and its best cells among the truly best.
TEST(NbvPlanner, EstimatedUtilityMapFollowsTheExhaustiveOne) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  gl::Context* context = contextOrNull();
  const scene::Scene scene = scene::loadScene(path);
  NbvPlanner planner(scene, testOptions(), context);
  ASSERT_TRUE(planner.step().has_value());
  const CandidateUtility* open = nullptr;
  for (const CandidateUtility& c : planner.lastUtilities()) {
    if (c.articulation == 0 && c.p == 1.0) open = &c;
  }
  ASSERT_NE(open, nullptr);
  const UtilityComparison cmp = compareWithGroundTruth(planner, *open, 4, 10);
  EXPECT_GT(cmp.cells, 30u);
  EXPECT_GT(cmp.rank_correlation, 0.3);
  EXPECT_GE(cmp.top_k_overlap, 0.2);
  EXPECT_GT(cmp.gaining, 0u);
  EXPECT_LE(cmp.gaining, cmp.cells);
  EXPECT_LE(cmp.unestimated, cmp.gaining);
  RecordProperty("rank_correlation", std::to_string(cmp.rank_correlation));
  RecordProperty("top_k_overlap", std::to_string(cmp.top_k_overlap));
  EXPECT_THROW(compareWithGroundTruth(planner, *open, 0, 10), InputError);
}

// Culling (NbvOptions::cull_views) leaves out only views that gain nothing: at every camera-surface cell of the
// cupboard, closed and open, a camera it would not render gains 0 texels; it leaves out a good share of them;
// and a loop with it takes the same views as one without, rendering the others exactly.
TEST(NbvPlanner, CulledViewsGainNothingAndLeaveThePlanAsItIs) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  gl::Context* context = contextOrNull();
  const scene::Scene scene = scene::loadScene(path);
  NbvOptions options = testOptions();
  options.max_steps = 3;
  NbvPlanner planner(scene, options, context);
  ASSERT_TRUE(planner.step().has_value());
  std::size_t culled = 0, cameras = 0;
  for (double p : {0.0, 1.0}) {
    scene::ArticulationState state = planner.state();
    state.p[0] = p;
    const GridMask cells = planner.cameraCells(state);
    for (std::size_t i = 0; i < cells.size(); i += 7) {
      if (!cells[i]) continue;
      const Cell cell{static_cast<int>(i % static_cast<std::size_t>(cells.width())),
                      static_cast<int>(i / static_cast<std::size_t>(cells.width()))};
      const std::vector<scene::CameraModel> views = planner.camerasAt(state, cell);
      const std::vector<std::size_t> gains = planner.gains(state, views);
      const std::vector<std::uint8_t> may = planner.mayGain(state, views);
      for (std::size_t c = 0; c < views.size(); ++c) {
        if (may[c]) continue;
        EXPECT_EQ(gains[c], 0u) << "cell " << i << " camera " << c << " state " << p;
        ++culled;
      }
      cameras += views.size();
    }
  }
  ASSERT_GT(cameras, 0u);
  EXPECT_GT(static_cast<double>(culled), 0.2 * static_cast<double>(cameras)) << culled << " of " << cameras;
  EXPECT_LT(culled, cameras);

  const LoopResult with = runLoop(scene, options, context, false);
  options.cull_views = false;
  const LoopResult without = runLoop(scene, options, context, false);
  ASSERT_EQ(with.steps.size(), without.steps.size());
  for (std::size_t i = 0; i < with.steps.size(); ++i) {
    const NbvStep& a = with.steps[i];
    const NbvStep& b = without.steps[i];
    EXPECT_EQ(a.gain, b.gain) << "step " << i;
    EXPECT_TRUE(a.camera.pose.isApprox(b.camera.pose)) << "step " << i;
    EXPECT_EQ(b.times.culled, 0u);
    EXPECT_EQ(a.times.views + a.times.culled, b.times.views) << "step " << i;
    EXPECT_GT(a.times.culled, 0u) << "step " << i;
  }
}

// A budget of first panoramas per step (NbvOptions::new_panoramas) puts some off to later steps on the cupboard,
// yet the loop still covers 95 % of the observable texels; without a budget nothing is put off.
TEST(NbvPlanner, PanoramaBudgetDefersFirstPanoramasWithoutLosingCoverage) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  gl::Context* context = contextOrNull();
  const scene::Scene scene = scene::loadScene(path);
  NbvOptions options = testOptions();
  options.new_panoramas = 1;
  options.max_steps = 40;
  const LoopResult r = runLoop(scene, options, context, true);
  int deferred = 0;
  for (const NbvStep& s : r.steps) deferred += s.times.deferred;
  EXPECT_GT(deferred, 0);
  EXPECT_GE(r.coverage, 0.95);
  expectMonotone(r);
  options.new_panoramas = 0;
  options.max_steps = 2;
  for (const NbvStep& s : runLoop(scene, options, context, false).steps) EXPECT_EQ(s.times.deferred, 0);
}

TEST(NbvPlanner, RankCorrelationOfKnownSamples) {
  EXPECT_NEAR(rankCorrelation({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0, 1e-12);
  EXPECT_NEAR(rankCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0, 1e-12);
  EXPECT_NEAR(rankCorrelation({1, 1, 1}, {1, 2, 3}), 0.0, 1e-12);
  EXPECT_NEAR(rankCorrelation({1, 2, 2, 3}, {1, 2, 2, 3}), 1.0, 1e-12);
}

// Bad options and scenes without what the loop needs are InputErrors naming the part.
TEST(NbvPlanner, RejectsBadOptionsAndScenes) {
  scene::GeneratorOptions g;
  g.min_cupboards = g.max_cupboards = 1;
  g.textures = false;
  const scene::Scene kitchen = scene::generateScene(g);
  NbvOptions o = testOptions();
  o.camera_height_max = 0.4;  // below the minimum
  EXPECT_THROW(NbvPlanner(kitchen, o, nullptr), InputError);
  o = testOptions();
  o.utility.gain_factor = std::nan("");
  EXPECT_THROW(NbvPlanner(kitchen, o, nullptr), InputError);
  o = testOptions();
  o.candidates.positions = {1.5};
  EXPECT_THROW(NbvPlanner(kitchen, o, nullptr), InputError);
  o = testOptions();
  o.gain_floor = 1.5;
  EXPECT_THROW(NbvPlanner(kitchen, o, nullptr), InputError);
  o = testOptions();
  o.state_margin = std::nan("");
  EXPECT_THROW(NbvPlanner(kitchen, o, nullptr), InputError);
  scene::Scene bare = kitchen;
  bare.semantic.regions_of_interest.clear();
  EXPECT_THROW(NbvPlanner(bare, testOptions(), nullptr), InputError);
  bare = kitchen;
  bare.semantic.camera_surfaces.clear();
  EXPECT_THROW(NbvPlanner(bare, testOptions(), nullptr), InputError);
  ObservableOptions bad;
  bad.stride = 0;
  NbvPlanner planner(kitchen, testOptions(), nullptr);
  EXPECT_THROW(observableTexels(planner, bad), InputError);
}

TEST(NbvPlanner, SampledDirectionsStayInTheElevationBand) {
  const std::vector<Eigen::Vector3d> d = sampleDirections(50, 0.5);
  ASSERT_EQ(d.size(), 50u);
  for (const Eigen::Vector3d& v : d) {
    EXPECT_NEAR(v.norm(), 1.0, 1e-9);
    EXPECT_LE(std::abs(v.z()), std::sin(0.5) + 1e-9);
  }
  const Eigen::Isometry3d pose = lookAlong({1, 2, 3}, {0, 1, 0});
  EXPECT_TRUE(pose.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(pose.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1)));  // image down = world down
}

}  // namespace
}  // namespace hnav::nbv
