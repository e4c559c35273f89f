// The simulated laser against a brute-force ray march, the log-odds map, frontier detection and the
// FrontierAssigner against brute-force Dijkstra on small grids.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "hnav/core/graph.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/explore/frontier.hpp"
#include "hnav/explore/laser.hpp"

namespace hnav::explore {
namespace {

GridMask randomWalls(int w, int h, double density, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GridMask walls(w, h, 0);
  for (std::size_t i = 0; i < walls.size(); ++i) walls[i] = u(rng) < density ? 1 : 0;
  return walls;
}

// Marches along the ray in tiny steps; returns the distance (metres) where it first enters a wall cell or
// leaves the grid, capped at max range, and whether a wall was hit.
std::pair<double, bool> bruteForceRay(const GridMask& walls, double res, const Eigen::Vector2d& origin,
                                      double angle, double max_range) {
  const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
  for (double t = 0.0; t <= max_range; t += 1e-4) {
    const Eigen::Vector2d p = origin + t * dir;
    const int x = static_cast<int>(std::floor(p.x() / res)), y = static_cast<int>(std::floor(p.y() / res));
    if (!walls.inBounds(x, y)) return {t, false};
    if (walls(x, y)) return {t, true};
  }
  return {max_range, false};
}

TEST(Laser, AgreesWithBruteForceRayMarch) {
  const double res = 0.1;
  const GridMask walls = randomWalls(60, 50, 0.04, 7);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.5, 5.5), uy(0.5, 4.5), ua(0.0, 2.0 * std::numbers::pi);
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d origin(ux(rng), uy(rng));
    if (walls(static_cast<int>(origin.x() / res), static_cast<int>(origin.y() / res))) continue;
    const double angle = ua(rng);
    const RayHit ray = castRay(walls, res, Eigen::Vector2d::Zero(), origin, angle, 3.0);
    const auto [range, hit] = bruteForceRay(walls, res, origin, angle, 3.0);
    if (hit) {
      ASSERT_TRUE(ray.hit) << k;
      EXPECT_NEAR(ray.range_m, range, 2e-4) << k;
      EXPECT_TRUE(walls[ray.wall]);
    } else {
      EXPECT_FALSE(ray.hit) << k;
    }
    for (const Cell& c : ray.free_cells) EXPECT_FALSE(walls[c]);
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

TEST(Laser, ScanMarksFreeAndOccupiedCells) {
  MapMetadata md;
  md.resolution = 0.1;
  OccupancyGrid truth(40, 40, md, OccupancyGrid::kFree);
  for (int i = 0; i < 40; ++i) {  // a closed box
    truth.cells()(i, 0) = truth.cells()(i, 39) = truth.cells()(0, i) = truth.cells()(39, i) = OccupancyGrid::kOccupied;
  }
  LogOddsMap map(truth);
  std::vector<Cell> occupied;
  map.integrateScan(truth.obstacleMask(), {2.0, 2.0}, LaserOptions{}, &occupied);
  EXPECT_TRUE(map.isFree({20, 20}));
  EXPECT_TRUE(map.isOccupied({0, 20}));
  EXPECT_TRUE(map.isOccupied({39, 20}));
  EXPECT_GT(occupied.size(), 100u);
  // With 360 beams and 2 m to the walls every interior cell is seen: no frontier is left.
  EXPECT_TRUE(detectFrontiers(map, {}, 1).empty());
  // A short range leaves a ring of frontier cells around the robot.
  LogOddsMap near(truth);
  near.integrateScan(truth.obstacleMask(), {2.0, 2.0}, LaserOptions{360, 0.8}, nullptr);
  const auto frontiers = detectFrontiers(near, {}, 3);
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_NEAR(frontiers[0].centroid.x(), 2.0, 0.1);
  EXPECT_NEAR(frontiers[0].centroid.y(), 2.0, 0.1);
}

TEST(FrontierCost, Equation31PlusTourTerm) {
  FrontierCostWeights w;
  w.alpha1 = 2.0;
  w.alpha2 = 0.5;
  w.alpha3 = 0.1;
  w.alpha4 = 100.0;
  EXPECT_DOUBLE_EQ(frontierCost(w, 3.0, 1.0, 10.0, 0.5), 6.0 + 0.5 - 1.0 + 50.0);
  EXPECT_NEAR(orientationDifference({0, 0}, 0.0, {0, 1}), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(orientationDifference({0, 0}, 3.0, {-1, 0}), std::numbers::pi - 3.0, 1e-12);
  EXPECT_NEAR(orientationDifference({0, 0}, -3.0, {-1, 0}), std::numbers::pi - 3.0, 1e-12);
}

// Brute force: one single-source Dijkstra per node on the same 8-connected coarse grid as a core Graph.
TEST(FrontierAssigner, MatchesBruteForceDijkstra) {
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const int cw = 14, ch = 11;
    const GridMask open = [&] {
      GridMask m = randomWalls(cw, ch, 0.2, seed);
      for (std::size_t i = 0; i < m.size(); ++i) m[i] = m[i] ? 0 : 1;
      return m;
    }();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0.0, cw * 0.15), uy(0.0, ch * 0.15);
    std::vector<Eigen::Vector2d> nodes;
    for (int k = 0; k < 4; ++k) nodes.push_back({ux(rng), uy(rng)});
    // Fine grid at 0.05 m: three fine cells per coarse cell.
    FrontierAssigner assigner(cw * 3, ch * 3, 0.05, Eigen::Vector2d::Zero(), 0.15, nodes);
    ASSERT_EQ(assigner.coarseWidth(), cw);
    assigner.update(open);
    Graph g(cw * ch);
    auto id = [&](int x, int y) { return y * cw + x; };
    for (int y = 0; y < ch; ++y) {
      for (int x = 0; x < cw; ++x) {
        if (!open(x, y)) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if ((dx == 0 && dy == 0) || !open.inBounds(x + dx, y + dy) || !open(x + dx, y + dy)) continue;
            if (dx != 0 && dy != 0 && (!open(x + dx, y) || !open(x, y + dy))) continue;  // no corner cutting
            g.addEdge(id(x, y), id(x + dx, y + dy), (dx != 0 && dy != 0) ? std::numbers::sqrt2 * 0.15 : 0.15);
          }
        }
      }
    }
    std::vector<ShortestPaths> per_node;
    for (const Cell& c : assigner.nodeCells()) per_node.push_back(dijkstra(g, id(c.x, c.y)));
    for (int y = 0; y < ch; ++y) {
      for (int x = 0; x < cw; ++x) {
        if (!open(x, y)) continue;
        double best = std::numeric_limits<double>::infinity();
        for (const ShortestPaths& sp : per_node) best = std::min(best, sp.distance[id(x, y)]);
        const Cell fine{3 * x + 1, 3 * y + 2};
        const int node = assigner.nodeOf(fine);
        if (std::isfinite(best)) {
          EXPECT_NEAR(assigner.distanceOf(fine), best, 1e-9) << x << "," << y;
          ASSERT_GE(node, 0);
          EXPECT_NEAR(per_node[node].distance[id(x, y)], best, 1e-9);  // its node is a nearest one
        } else {
          EXPECT_FALSE(std::isfinite(assigner.distanceOf(fine)));
          EXPECT_EQ(node, -1);
        }
      }
    }
  }
}

}  // namespace
}  // namespace hnav::explore
