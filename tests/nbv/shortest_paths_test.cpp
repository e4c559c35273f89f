// Alg. 6.2 and 6.3 on GLES against core's Dijkstra on the same 8-connected cost grid.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gl_fixture.hpp"
#include "hnav/core/error.hpp"
#include "hnav/nbv/cost_map.hpp"
#include "hnav/nbv/shortest_paths.hpp"
#include "options_check.hpp"

namespace hnav::nbv {
namespace {

using testing::GlSuite;
using testing::randomObstacles;

constexpr double kCellSize = 0.05;

// A blob map's inflation costs with a free start near the middle.
struct Instance {
  Grid2D<float> cost;
  ShortestPathOptions options;
};

Instance blobInstance(int width, int height, std::uint64_t seed) {
  Instance in;
  CostMapOptions cost_options;
  cost_options.cost_distance = 0.06;
  in.cost = costMapCpu(randomObstacles(width, height, width * height / 80, seed), kCellSize, cost_options).cost;
  in.options.resolution = kCellSize;
  for (int r = 0; r < width; ++r) {
    const Cell c{width / 2 + r % 5, height / 2 + r / 5};
    if (in.cost.inBounds(c) && std::isfinite(in.cost[c])) {
      in.options.start = c;
      return in;
    }
  }
  in.options.start = Cell{width / 2, height / 2};
  in.cost[in.options.start] = 0.0f;
  return in;
}

TEST(ShortestPathsCpu, EmptyGridGivesOctileDistances) {
  const Grid2D<float> cost(12, 7, 0.0f);
  ShortestPathOptions options;
  options.start = Cell{2, 3};
  const Grid2D<double> d = shortestPathsCpu(cost, options);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 12; ++x) {
      const int dx = std::abs(x - 2), dy = std::abs(y - 3);
      const double octile = std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy);
      EXPECT_NEAR(d(x, y), octile * options.resolution, 1e-12);
    }
  }
}

TEST(ShortestPathsCpu, CellCostsAndWallsCount) {
  Grid2D<float> cost(5, 3, 0.0f);
  cost(2, 0) = cost(2, 1) = INFINITY;  // a wall with a gap at the top row
  cost(1, 2) = 1.0f;
  ShortestPathOptions options;
  options.start = Cell{0, 0};
  options.resolution = 1.0;
  const Grid2D<double> d = shortestPathsCpu(cost, options);
  EXPECT_TRUE(std::isinf(d(2, 0)));
  // (1,2) costs 1 to enter: (0,0) → (1,1) → (1,2) = √2 + (1 + 1).
  EXPECT_NEAR(d(1, 2), std::numbers::sqrt2 + 2.0, 1e-12);
  // The gap (2,2) cannot be entered diagonally from (1,1): that would cut the wall's corner (2,1).
  EXPECT_NEAR(d(2, 2), d(1, 2) + 1.0, 1e-12);
  // Nor can (3,1) from (2,2), so the way round is (2,2) → (3,2) → (3,1).
  EXPECT_NEAR(d(3, 1), d(2, 2) + 2.0, 1e-12);
}

TEST(ShortestPathsCpu, RejectsBadInput) {
  Grid2D<float> cost(4, 4, 0.0f);
  ShortestPathOptions options;
  options.start = Cell{9, 0};
  EXPECT_THROW(shortestPathsCpu(cost, options), InputError);
  options.start = Cell{1, 1};
  cost(1, 1) = INFINITY;
  EXPECT_THROW(shortestPathsCpu(cost, options), InputError);
  cost(1, 1) = std::nanf("");
  EXPECT_THROW(shortestPathsCpu(cost, options), InputError);
  EXPECT_THROW(shortestPathsCpu(Grid2D<float>(), options), InputError);
  hnav::testing::expectRejected<ShortestPathOptions>([](auto& o) { o.resolution = 0.0; }, "resolution");
  hnav::testing::expectRejected<ShortestPathOptions>([](auto& o) { o.readback_delay = 0; }, "readback_delay");
  hnav::testing::expectRejected<ShortestPathOptions>([](auto& o) { o.max_passes = -1; }, "max_passes");
}

class ShortestPathsGl : public GlSuite {};

TEST_F(ShortestPathsGl, PingPongEqualsDijkstra) {
  GlShortestPaths paths(context());
  for (const auto& [w, h, seed] : {std::tuple{64, 64, 1}, std::tuple{50, 37, 2}}) {
    const Instance in = blobInstance(w, h, static_cast<std::uint64_t>(seed));
    const Grid2D<double> cpu = shortestPathsCpu(in.cost, in.options);
    paths.upload(in.cost);
    for (int delay : {1, 2, 3, 5}) {
      ShortestPathOptions options = in.options;
      options.readback_delay = delay;
      DistanceField field = paths.runPingPong(options);
      paths.download(field);
      EXPECT_TRUE(field.converged);
      EXPECT_GT(field.passes, std::max(w, h) / 4);
      EXPECT_LE(relativeDistanceError(field.distance, cpu, kCellSize), 1e-5) << w << "x" << h << " d" << delay;
      EXPECT_EQ(field.distance[in.options.start], 0.0f);
    }
  }
}

TEST_F(ShortestPathsGl, TransformFeedbackEqualsDijkstra) {
  GlShortestPaths paths(context());
  if (!paths.transformFeedbackSupport().empty()) {
    EXPECT_THROW(paths.runTransformFeedback(ShortestPathOptions{}), gl::GlUnavailable);
    GTEST_SKIP() << "skipped: Alg. 6.3 needs " << paths.transformFeedbackSupport();
  }
  for (const auto& [w, h, seed] : {std::tuple{64, 64, 3}, std::tuple{41, 70, 4}}) {
    const Instance in = blobInstance(w, h, static_cast<std::uint64_t>(seed));
    const Grid2D<double> cpu = shortestPathsCpu(in.cost, in.options);
    paths.upload(in.cost);
    DistanceField field = paths.runTransformFeedback(in.options);
    paths.download(field);
    EXPECT_TRUE(field.converged);
    EXPECT_GE(field.queued, static_cast<std::size_t>(w));
    EXPECT_LE(relativeDistanceError(field.distance, cpu, kCellSize), 1e-5) << w << "x" << h;
    // A second run on the same upload starts from scratch.
    DistanceField again = paths.runTransformFeedback(in.options);
    paths.download(again);
    EXPECT_EQ(again.distance.data(), field.distance.data());
  }
}

TEST_F(ShortestPathsGl, StopsAtMaxPassesAndRejectsBadInput) {
  GlShortestPaths paths(context());
  const Instance in = blobInstance(40, 40, 5);
  paths.upload(in.cost);
  ShortestPathOptions options = in.options;
  options.max_passes = 3;
  DistanceField field = paths.runPingPong(options);
  EXPECT_FALSE(field.converged);
  EXPECT_EQ(field.passes, 3);
  Grid2D<float> bad = in.cost;
  bad[0] = -1.0f;
  EXPECT_THROW(paths.upload(bad), InputError);
  options.start = Cell{-1, 0};
  EXPECT_THROW(paths.runPingPong(options), InputError);
}

}  // namespace
}  // namespace hnav::nbv
