// RobotPlanner (coarse distance field, exact fine paths) and the touched-box shortcut of frontier detection.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "hnav/core/grid_search.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/frontier.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/robot_planner.hpp"

namespace hnav::explore {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RobotPlanner, CoarseDistancesStayWithinOneCoarseCellOfTheFineOnes) {
  const int w = 61, h = 47, factor = 3;
  const double res = 0.05;
  RobotPlanner planner(w, h, res, factor);
  GridMask open(w, h, 1);
  std::mt19937 rng(3);
  // A few wall segments, blocked in both.
  for (int k = 0; k < 6; ++k) {
    const int x0 = static_cast<int>(rng() % (w - 10)), y0 = static_cast<int>(rng() % (h - 10));
    for (int i = 0; i < 9; ++i) {
      for (int t = 0; t < 4; ++t) {
        const Cell c = (k % 2 == 0) ? Cell{x0 + i, y0 + t} : Cell{x0 + t, y0 + i};
        open[c] = 0;
        planner.block(c);
      }
    }
  }
  const Cell robot{1, 1};
  open[robot] = 1;
  ASSERT_TRUE(planner.traversable(robot));
  planner.computeField(robot);
  const Cell sources[1] = {robot};
  const Grid2D<double> fine = gridDijkstra(open, sources);
  const double tolerance = 2.0 * std::sqrt(2.0) * factor * res;  // both ends may sit anywhere in their cells
  int compared = 0;
  for (std::size_t i = 0; i < open.size(); ++i) {
    const Cell c = open.cellOf(i);
    if (!open[c]) {
      EXPECT_EQ(planner.distance(c), kInf);
      continue;
    }
    if (!std::isfinite(fine[i])) continue;
    EXPECT_NEAR(planner.distance(c), fine[i] * res, tolerance) << c.x << "," << c.y;
    ++compared;
    if (i % 97 == 0) {  // the fine path is exact
      const auto path = planner.path(robot, c);
      ASSERT_TRUE(path.has_value());
      EXPECT_NEAR(path->length_cells, fine[i], 1e-9);
    }
  }
  EXPECT_GT(compared, 2000);
}

TEST(RobotPlanner, ObservedReachNeedsObservedCells) {
  // 30 × 12 fine cells, coarse 3 × 3. Everything left of x = 12 is observed; right of it only a one-cell
  // streak along y = 6 (a laser ray into otherwise unknown space), and an observed room at x ≥ 21.
  const int w = 30, h = 12;
  Grid2D<std::uint8_t> unknown(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (x < 12 || x >= 21 || y == 6) unknown(x, y) = 0;
    }
  }
  RobotPlanner planner(w, h, 0.05, 3);
  auto is_unknown = [&](Cell c) { return unknown(c.x, c.y) != 0; };
  planner.computeObservedReach({1, 1}, 3, is_unknown);
  EXPECT_TRUE(planner.observedReachable({5, 5}));
  EXPECT_TRUE(planner.observedReachable({12, 4}));   // next to the reached part, joined by open cells
  EXPECT_FALSE(planner.observedReachable({16, 6}));  // the streak: every coarse cell of it is 2/3 unknown
  EXPECT_FALSE(planner.observedReachable({25, 6}));  // the room behind it is seen, but not reached
  // Allowing six unknown cells of nine lets the fill run along the streak into the room.
  planner.computeObservedReach({1, 1}, 6, is_unknown);
  EXPECT_TRUE(planner.observedReachable({25, 6}));
  // A wall (blocked fine cells) across x = 9..11 with a one-cell gap on the streak row: the fill passes it as the coarse
  // distance field does; once the gap closes, nothing beyond is reached, and no fine cell next to the wall
  // counts from across it.
  for (int y = 0; y < h; ++y) {
    for (int x = 9; x <= 11; ++x) {
      if (y != 6) planner.block({x, y});
    }
  }
  planner.computeObservedReach({1, 1}, 6, is_unknown);
  EXPECT_TRUE(planner.observedReachable({25, 6}));
  for (int x = 9; x <= 11; ++x) planner.block({x, 6});
  planner.computeObservedReach({1, 1}, 6, is_unknown);
  planner.computeField({1, 1});
  EXPECT_EQ(planner.distance({25, 6}), kInf);
  EXPECT_FALSE(planner.observedReachable({25, 6}));
  EXPECT_FALSE(planner.observedReachable({12, 4}));
  EXPECT_TRUE(planner.observedReachable({7, 4}));
}

TEST(RobotPlanner, ACoarseCellClosesOnlyWhenAllItsFineCellsAreBlocked) {
  RobotPlanner planner(30, 9, 0.05, 3);
  // A wall across x = 12..14 (one coarse column) with a one-cell gap along y = 4.
  for (int y = 0; y < 9; ++y) {
    for (int x = 12; x <= 14; ++x) {
      if (y != 4) planner.block({x, y});
    }
  }
  planner.computeField({1, 1});
  EXPECT_TRUE(std::isfinite(planner.distance({25, 7})));  // the coarse grid keeps the one-cell gap open
  EXPECT_TRUE(planner.path({1, 1}, {25, 7}).has_value());
  planner.block({13, 4});  // the fine gap closes, the coarse cell still holds two open cells
  EXPECT_FALSE(planner.path({1, 1}, {25, 7}).has_value());
  planner.block({12, 4});
  planner.block({14, 4});
  planner.computeField({1, 1});
  EXPECT_EQ(planner.distance({25, 7}), kInf);
  EXPECT_FALSE(planner.path({1, 1}, {25, 7}).has_value());
}

TEST(Frontiers, TouchedBoxShortcutFindsEveryFrontierCell) {
  OccupancyGrid truth(80, 60, MapMetadata{}, OccupancyGrid::kFree);
  for (int x = 10; x < 70; ++x) truth.cells()(x, 30) = OccupancyGrid::kOccupied;
  LogOddsMap map(truth);
  const GridMask walls = truth.obstacleMask();
  EXPECT_TRUE(frontierCells(map).data() == GridMask(80, 60, 0).data());
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(3.0, 2.5)}) {
    map.integrateScan(walls, p, LaserOptions{180, 1.2});
  }
  const auto [lo, hi] = map.touchedBounds();
  EXPECT_LE(lo.x, hi.x);
  const GridMask cells = frontierCells(map);
  std::size_t count = 0;
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      bool expected = false;
      if (map.isFree({x, y})) {
        for (const Cell& n : {Cell{x + 1, y}, Cell{x - 1, y}, Cell{x, y + 1}, Cell{x, y - 1}}) {
          if (n.x >= 0 && n.y >= 0 && n.x < 80 && n.y < 60 && map.isUnknown(n)) expected = true;
        }
      }
      EXPECT_EQ(cells(x, y) != 0, expected) << x << "," << y;
      count += expected ? 1 : 0;
    }
  }
  EXPECT_GT(count, 50u);
}

}  // namespace
}  // namespace hnav::explore
