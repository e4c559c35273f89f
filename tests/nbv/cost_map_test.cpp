// Alg. 6.1: the JFA cost map on GLES against core's exact EDT, and the cost function.

#include <gtest/gtest.h>

#include <cmath>

#include "gl_fixture.hpp"
#include "hnav/core/error.hpp"
#include "hnav/nbv/cost_map.hpp"
#include "hnav/nbv/cost_map_job.hpp"
#include "options_check.hpp"

namespace hnav::nbv {
namespace {

using testing::GlSuite;
using testing::randomObstacles;

constexpr double kResolution = 0.05;

TEST(CostMapCpu, DistancesAndCostsFollowTheDefinition) {
  GridMask grid(20, 10, 0);
  grid(3, 4) = 1;
  CostMapOptions options;
  const CostMap map = costMapCpu(grid, kResolution, options);
  EXPECT_FLOAT_EQ(map.distance(3, 4), 0.0f);
  EXPECT_NEAR(map.distance(6, 8), 5 * kResolution, 1e-6);  // a 3-4-5 triangle
  EXPECT_TRUE(std::isinf(map.cost(3, 4)));                 // the obstacle itself
  EXPECT_TRUE(std::isinf(map.cost(4, 4)));                 // 0.05 m < cost_distance 0.1 m
  EXPECT_NEAR(map.cost(5, 4), options.edge_cost, 1e-6);    // exactly at the margin
  EXPECT_NEAR(map.cost(13, 4), options.edge_cost * std::exp(-options.decay * 0.4), 1e-6);
  EXPECT_GT(map.cost(6, 4), map.cost(7, 4));               // decays away from the obstacle
  // No obstacle at all: infinite distance, no cost.
  const CostMap empty = costMapCpu(GridMask(5, 5, 0), kResolution);
  EXPECT_TRUE(std::isinf(empty.distance(2, 2)));
  EXPECT_EQ(empty.cost(2, 2), 0.0f);
}

TEST(CostMapCpu, RejectsBadInput) {
  EXPECT_THROW(costMapCpu(GridMask(), kResolution), InputError);
  EXPECT_THROW(costMapCpu(GridMask(4, 4, 0), 0.0), InputError);
  EXPECT_THROW(costMapCpu(GridMask(4, 4, 0), std::nan("")), InputError);
  hnav::testing::expectRejected<CostMapOptions>([](auto& o) { o.cost_distance = std::nan(""); }, "cost_distance");
  hnav::testing::expectRejected<CostMapOptions>([](auto& o) { o.edge_cost = -1.0; }, "edge_cost");
  hnav::testing::expectRejected<CostMapOptions>([](auto& o) { o.decay = INFINITY; }, "decay");
  hnav::testing::expectRejected<CostMapOptions>([](auto& o) { o.refine_passes = 9; }, "refine_passes");
}

TEST(DistanceError, CountsWrongCellsAndInfinities) {
  Grid2D<float> exact(2, 2, 1.0f), approx(2, 2, 1.0f);
  approx(1, 0) = 1.5f;
  exact(0, 1) = approx(0, 1) = INFINITY;
  const DistanceError e = compareDistances(approx, exact, 1.0);
  EXPECT_EQ(e.compared, 3u);
  EXPECT_NEAR(e.max_error, 0.5, 1e-9);
  EXPECT_NEAR(e.wrong_fraction, 1.0 / 3.0, 1e-9);
  approx(1, 1) = INFINITY;
  EXPECT_TRUE(std::isinf(compareDistances(approx, exact, 1.0).max_error));
}

class CostMapGl : public GlSuite {};

// JFA is exact for a single seed: every cell's nearest obstacle is the seed itself.
TEST_F(CostMapGl, SingleObstacleIsExact) {
  GridMask grid(37, 21, 0);
  grid(30, 3) = 1;
  GlCostMapper mapper(context());
  const CostMap gl_map = mapper.compute(grid, kResolution);
  const CostMap cpu = costMapCpu(grid, kResolution);
  const DistanceError e = compareDistances(gl_map.distance, cpu.distance, kResolution);
  EXPECT_EQ(e.compared, grid.size());
  EXPECT_LT(e.max_error, 1e-6);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (std::isinf(cpu.cost[i])) {
      EXPECT_TRUE(std::isinf(gl_map.cost[i])) << i;
    } else {
      EXPECT_NEAR(gl_map.cost[i], cpu.cost[i], 1e-6 * cpu.cost[i] + 1e-9) << i;
    }
  }
  // Without obstacles every cell is +inf away and free of cost.
  const CostMap none = mapper.compute(GridMask(9, 9, 0), kResolution);
  EXPECT_TRUE(std::isinf(none.distance(4, 4)));
  EXPECT_EQ(none.cost(4, 4), 0.0f);
}

// The stated bound of JFA's known errors (docs/benchmarks.md): on seeded blob maps at most 0.5 % of the cells keep
// a near but not the nearest obstacle, by at most 3 cells, 0.002 cells on average. Measured on these tuning seeds
// 1–3: ≤ 0.13 %, ≤ 0.81 cells, ≤ 0.0005 cells. One extra step-1 pass (JFA+1) can only lower each cell's error.
TEST_F(CostMapGl, JumpFloodingErrorsStayWithinTheStatedBound) {
  GlCostMapper mapper(context());
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const GridMask grid = randomObstacles(96, 80, 60, seed);
    const CostMap cpu = costMapCpu(grid, kResolution);
    const CostMap jfa = mapper.compute(grid, kResolution);
    CostMapOptions plus_one;
    plus_one.refine_passes = 1;
    const CostMap jfa1 = mapper.compute(grid, kResolution, plus_one);
    const DistanceError e = compareDistances(jfa.distance, cpu.distance, kResolution);
    const DistanceError e1 = compareDistances(jfa1.distance, cpu.distance, kResolution);
    EXPECT_EQ(e.compared, grid.size());
    EXPECT_LE(e.wrong_fraction, 0.005) << "seed " << seed;
    EXPECT_LE(e.max_error, 3.0 * kResolution) << "seed " << seed;
    EXPECT_LE(e.mean_error, 0.002 * kResolution) << "seed " << seed;
    EXPECT_GT(e.wrong_fraction, 0.0) << "seed " << seed << ": blob maps show JFA's errors";
    EXPECT_LE(e1.wrong_fraction, e.wrong_fraction + 1e-12);
    EXPECT_LE(e1.max_error, e.max_error + 1e-7);
    for (std::size_t i = 0; i < grid.size(); ++i) {
      ASSERT_GE(jfa.distance[i], cpu.distance[i] - 1e-6f) << "JFA found a nearer obstacle than exists, cell " << i;
      if (std::abs(jfa.distance[i] - cpu.distance[i]) < 1e-6f && std::isfinite(cpu.cost[i])) {
        EXPECT_NEAR(jfa.cost[i], cpu.cost[i], 1e-5 * cpu.cost[i] + 1e-9);
      }
    }
  }
}

TEST_F(CostMapGl, RejectsBadInput) {
  GlCostMapper mapper(context());
  EXPECT_THROW(mapper.compute(GridMask(), kResolution), InputError);
  EXPECT_THROW(mapper.compute(GridMask(4, 4, 0), -1.0), InputError);
  CostMapOptions bad;
  bad.decay = -1.0;
  EXPECT_THROW(mapper.compute(GridMask(4, 4, 0), kResolution, bad), InputError);
}

}  // namespace
}  // namespace hnav::nbv

namespace hnav::nbv {
namespace {

TEST(CostMapJob, RejectsEmptyPathsAndBadOptions) {
  CostMapJob job;
  std::string why;
  EXPECT_FALSE(job.isValid(&why));
  EXPECT_NE(why.find("scene file"), std::string::npos) << why;
  job.scene_file = "scene.dae";
  EXPECT_FALSE(job.isValid(&why));
  EXPECT_NE(why.find("output"), std::string::npos) << why;
  job.out = "out";
  EXPECT_TRUE(job.isValid(&why)) << why;
  job.cost.cost_distance = -1.0;
  EXPECT_FALSE(job.isValid(&why));
  EXPECT_THROW(runCostMapJob(job, nullptr), InputError);
}

}  // namespace
}  // namespace hnav::nbv
