// TourGuided's choice among given frontiers (ch. 3.3.4): the tour order dominates, and a frontier whose node the
// tour has already passed for the last time waits for the graph-nearest node still ahead.

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/strategy.hpp"
#include "u_graph_fixture.hpp"

namespace hnav::explore {
namespace {

using fixture::frontierAt;
using fixture::uGraph;

// Chooses twice among frontiers of nodes 1 and 2 (the robot takes node 1's, goes there, then takes node 2's), then, standing at
// `robot`, among node 2's frontier 2 m away, node 3's 6 m away and a newly found one of node 0 (at (1, 1.5),
// `overdue_m` away).
int thirdChoice(bool defer_overdue, Eigen::Vector2d robot, double overdue_m) {
  const LogOddsMap map = fixture::unknownMap();
  TourGuidedOptions options = fixture::openTourNoReplan();
  options.defer_overdue = defer_overdue;
  TourGuided strategy(uGraph(), options);
  DecisionInput input{map, {1.0, 1.0}, {10, 10}, 0.0, 0.0, nullptr};
  strategy.begin(input);
  EXPECT_EQ(strategy.tour().order, (std::vector<int>{0, 1, 2, 3}));
  std::vector<Frontier> first = {frontierAt(2, 3.0, {5, 5}), frontierAt(1, 9.0, {5, 1})};
  input.frontiers = &first;
  EXPECT_EQ(strategy.choose(input), 1);  // node 1 (d = 4) before node 2 (d = 8), though farther
  input.robot = {5.0, 1.0};  // the robot explored node 1 and has no frontier left there
  input.robot_cell = {50, 10};
  input.time_s = 1.0;
  strategy.prepare(input);
  first.erase(first.begin() + 1);
  EXPECT_EQ(strategy.choose(input), 0);  // node 2: the robot is now 8 m along the tour
  input.robot = robot;
  std::vector<Frontier> third = {frontierAt(2, 2.0, {5, 5}), frontierAt(3, 6.0, {1, 5}),
                                 frontierAt(0, overdue_m, {1, 1.5})};
  input.frontiers = &third;
  return strategy.choose(input);
}

TEST(TourGuided, OverdueFrontierIsInsertedWhereItIsCheapest) {
  // Node 0 was passed for the last time at d = 0. Read literally, eq. 3.3 sends the robot back at once.
  EXPECT_EQ(thirdChoice(false, {5.0, 4.0}, 6.0), 2);
  // Deferred: from node 3, the graph-nearest node ahead (5 m from node 0; node 2 is 8 m), the frontier is
  // ≈ 5.5 m away, nearer than the robot's 6 m, so it takes node 3's d = 12 and node 2's frontier (d = 8) goes
  // first.
  EXPECT_EQ(thirdChoice(true, {5.0, 4.0}, 6.0), 0);
  // When the robot stands next to it (1 m), it is explored with the current node's frontiers: nearest first.
  EXPECT_EQ(thirdChoice(true, {1.5, 2.0}, 1.0), 2);
}

// The U graph on a 6 × 6 m map with a wall along y = 3 from x = `wall_from_m` to the right edge, scanned from
// both sides (every wall cell observed); after the first edge check (5 s) returns the strategy's graph edge 1–2 (or nullopt when removed).
struct EdgeCheck {
  std::vector<std::pair<int, int>> blocked, lengthened;
  double length_12 = -1.0;  // length of edge 1–2 afterwards; -1 when it was removed
};
EdgeCheck checkAfterWall(double wall_from_m) {
  MapMetadata md;
  md.resolution = 0.1;
  OccupancyGrid truth(60, 60, md, OccupancyGrid::kFree);
  for (int x = static_cast<int>(wall_from_m / 0.1); x < 60; ++x) truth.cells()(x, 30) = OccupancyGrid::kOccupied;
  LogOddsMap map(truth);
  for (const double x : {0.5, 3.0, 5.5}) {
    for (const double y : {2.0, 4.0}) map.integrateScan(truth.obstacleMask(), {x, y}, LaserOptions{});
  }
  TourGuidedOptions options;
  options.tour.return_to_start = false;
  TourGuided strategy(uGraph(), options);
  DecisionInput input{map, {1.0, 1.0}, {10, 10}, 0.0, 0.0, nullptr};
  strategy.begin(input);
  input.time_s = options.blocked_check_period_s;
  strategy.prepare(input);
  EdgeCheck out{strategy.blockedEdges(), strategy.lengthenedEdges(), -1.0};
  for (const GraphEdge& e : strategy.graph().edges()) {
    if (std::min(e.a, e.b) == 1 && std::max(e.a, e.b) == 2) out.length_12 = e.length_m;
  }
  return out;
}

TEST(TourGuided, LongEdgesAreLengthenedAndBlockedOnesRemoved) {
  // A gap at the left end: the way from node 1 (5, 1) to node 2 (5, 5) leads round through x < 0.5, about
  // 2 · √(4.6² + 2²) ≈ 10 m > 2 · 4 + 1 m, so edge 1–2 takes the observed length; edge 0–3 (5 m drawn) is
  // about 4.3 m round the wall's end and stays as drawn.
  const EdgeCheck gap = checkAfterWall(0.5);
  EXPECT_TRUE(gap.blocked.empty());
  ASSERT_EQ(gap.lengthened.size(), 1u);
  const std::pair<int, int> edge = std::minmax(gap.lengthened[0].first, gap.lengthened[0].second);
  EXPECT_EQ(edge, std::make_pair(1, 2));
  EXPECT_GT(gap.length_12, 9.5);
  EXPECT_LT(gap.length_12, 11.5);
  // Wall across the whole map: no way at all, so both crossing edges are removed.
  const EdgeCheck closed = checkAfterWall(0.0);
  EXPECT_TRUE(closed.lengthened.empty());
  EXPECT_EQ(closed.blocked.size(), 2u);
  EXPECT_LT(closed.length_12, 0.0);
}

}  // namespace
}  // namespace hnav::explore

namespace hnav::explore {
namespace {

// A person's zigzag of lines across an open hall (top and bottom nodes joined alternately): on the sketch alone
// the closed tour walks the zigzag there and back (50 m); with map_shortcuts, once the hall is seen, the tour
// crosses the observed free space straight (20 m round the six nodes). A periodic re-plan counts as a re-plan.
TEST(TourGuided, MapShortcutsCrossObservedFreeSpace) {
  MapMetadata md;
  md.resolution = 0.1;
  OccupancyGrid truth(90, 70, md, OccupancyGrid::kFree);
  for (int x = 0; x < 90; ++x) truth.cells()(x, 0) = truth.cells()(x, 69) = OccupancyGrid::kOccupied;
  for (int y = 0; y < 70; ++y) truth.cells()(0, y) = truth.cells()(89, y) = OccupancyGrid::kOccupied;
  LogOddsMap map(truth);
  for (const double x : {2.0, 4.5, 7.0}) map.integrateScan(truth.obstacleMask(), {x, 3.5}, LaserOptions{});
  TopoMetricGraph zigzag;
  const double xs[3] = {1.5, 4.5, 7.5};
  for (int i = 0; i < 3; ++i) {
    zigzag.addNode({2 * i, {xs[i], 5.5}, NodeLabel::kExplore, ""});
    zigzag.addNode({2 * i + 1, {xs[i], 1.5}, NodeLabel::kExplore, ""});
  }
  for (int v = 1; v < 6; ++v) zigzag.addEdge(v - 1, v);  // T0 B0 T1 B1 T2 B2: each line 4 or 5 m
  const DecisionInput input{map, {1.5, 1.5}, *truth.worldToCell({1.5, 1.5}), 0.0, 0.0, nullptr};
  TourGuidedOptions options;
  options.map_shortcuts = false;
  options.map_metric = false;
  options.replan_period_s = 0.0;
  TourGuided sketch_only(zigzag, options);
  sketch_only.begin(input);
  EXPECT_NEAR(sketch_only.initialTour().length_m, 2 * (4 + 5 + 4 + 5 + 4), 1e-6);
  options.map_metric = false;
  options.map_shortcuts = true;
  options.replan_period_s = 10.0;
  TourGuided shortcuts(zigzag, options);
  shortcuts.begin(input);
  EXPECT_LT(shortcuts.initialTour().length_m, 21.5);  // 3 + 3 + 4 + 3 + 3 + 4 = 20 m, on a 0.15 m grid
  EXPECT_GE(shortcuts.initialTour().length_m, 20.0 - 1e-6);
  DecisionInput later = input;
  later.time_s = 10.0;
  shortcuts.prepare(later);
  EXPECT_EQ(shortcuts.toJson().at("replans"), 0);  // solved in the background (replan_in_background) …
  later.time_s = 11.0;
  shortcuts.prepare(later);
  EXPECT_EQ(shortcuts.toJson().at("replans"), 1);  // … and taken at the next decision
  options.replan_in_background = false;
  TourGuided at_once(zigzag, options);
  at_once.begin(input);
  later.time_s = 10.0;
  at_once.prepare(later);
  EXPECT_EQ(at_once.toJson().at("replans"), 1);
  EXPECT_EQ(at_once.tour().order, shortcuts.tour().order);
  options.replan_period_s = -1.0;
  EXPECT_FALSE(options.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::explore
