// c(p_prev, p) of eq. 6.1 and the per-articulation candidate states with their own floor and cost maps.

#include <gtest/gtest.h>

#include <numeric>

#include "gl_fixture.hpp"
#include "hnav/core/error.hpp"
#include "hnav/nbv/articulation_states.hpp"
#include "hnav/scene/generator.hpp"
#include "options_check.hpp"

namespace hnav::nbv {
namespace {

TEST(ArticulationCost, ZeroWithoutMotionElseFixedPlusTravel) {
  ArticulationCostOptions o;
  o.fixed = 0.5;
  o.per_unit = 2.0;
  EXPECT_EQ(articulationCost(0.3, 0.3, o), 0.0);
  EXPECT_DOUBLE_EQ(articulationCost(0.0, 1.0, o), 2.5);
  EXPECT_DOUBLE_EQ(articulationCost(1.0, 0.25, o), 0.5 + 1.5);
  EXPECT_DOUBLE_EQ(articulationCost(0.0, 7.0, o), 2.5);  // clamped to [0, 1]
  scene::ArticulationState a{{0.0, 1.0, 0.5}}, b{{1.0, 1.0, 0.0}};
  EXPECT_DOUBLE_EQ(articulationCost(a, b, o), 2.5 + 1.5);
  EXPECT_THROW(articulationCost(a, scene::ArticulationState{{0.0}}, o), std::logic_error);
  hnav::testing::expectRejected<ArticulationCostOptions>([](auto& x) { x.fixed = -1.0; }, "fixed");
  hnav::testing::expectRejected<ArticulationCostOptions>([](auto& x) { x.per_unit = NAN; }, "per_unit");
  hnav::testing::expectRejected<CandidateOptions>([](auto& x) { x.positions = {1.5}; }, "positions");
}

scene::Scene kitchen() {
  scene::GeneratorOptions generator;
  generator.textures = false;
  generator.seed = 2;
  return scene::generateScene(generator);
}

std::size_t blocked(const FloorGrid& g) {
  return std::accumulate(g.obstacles.data().begin(), g.obstacles.data().end(), std::size_t{0});
}

TEST(ArticulationCandidates, OneObjectMovesPerCandidateAndOpenDoorsBlockFloor) {
  const scene::Scene s = kitchen();
  ASSERT_GE(s.articulations.size(), 3u);
  CandidateOptions options;
  options.obstacles.cells = 48;
  const auto current = scene::ArticulationState::uniform(s);
  const std::vector<ArticulationCandidate> c = articulationCandidates(s, current, options);
  ASSERT_EQ(c.size(), 1 + s.articulations.size());
  EXPECT_EQ(c[0].articulation, -1);
  EXPECT_EQ(c[0].articulation_cost, 0.0);
  bool some_door_blocks_more = false;
  for (std::size_t i = 1; i < c.size(); ++i) {
    EXPECT_EQ(c[i].articulation, static_cast<int>(i - 1));
    EXPECT_EQ(c[i].state.p[i - 1], 1.0);
    EXPECT_DOUBLE_EQ(c[i].articulation_cost, options.articulation.fixed + options.articulation.per_unit);
    EXPECT_EQ(c[i].floor.obstacles.width(), c[0].floor.obstacles.width());
    EXPECT_EQ(c[i].floor.origin, c[0].floor.origin);
    EXPECT_GE(blocked(c[i].floor), blocked(c[0].floor));
    some_door_blocks_more |= blocked(c[i].floor) > blocked(c[0].floor);
    const CostMap reference = costMapCpu(c[i].floor.obstacles, c[i].floor.resolution, options.cost);
    EXPECT_EQ(c[i].cost_map.cost.data(), reference.cost.data());
  }
  EXPECT_TRUE(some_door_blocks_more);
  EXPECT_THROW(articulationCandidates(s, scene::ArticulationState{{0.0}}, options), InputError);
}

class ArticulationCandidatesGl : public testing::GlSuite {};

TEST_F(ArticulationCandidatesGl, GlCostMapsMatchTheReference) {
  const scene::Scene s = kitchen();
  CandidateOptions options;
  options.obstacles.cells = 48;
  options.positions = {0.5, 1.0};
  GlCostMapper mapper(context());
  const auto c = articulationCandidates(s, scene::ArticulationState::uniform(s), options, &mapper);
  ASSERT_EQ(c.size(), 1 + 2 * s.articulations.size());
  for (const ArticulationCandidate& candidate : c) {
    const CostMap reference = costMapCpu(candidate.floor.obstacles, candidate.floor.resolution, options.cost);
    EXPECT_LE(compareDistances(candidate.cost_map.distance, reference.distance, candidate.floor.resolution)
                  .wrong_fraction,
              0.005);
  }
}

}  // namespace
}  // namespace hnav::nbv
