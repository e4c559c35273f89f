// TourGuided as a guide, not a timetable: a later node's frontier is taken on the way to the tour's pick within a
// detour budget per leg (passing_detour_m, ch. 3.3.4 "the robot may explore the frontier at any time when passing
// by that node"), and a re-plan does not hold on to a target whose edge was just found obstructed.

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/strategy.hpp"
#include "u_graph_fixture.hpp"

namespace hnav::explore {
namespace {

using fixture::frontierAt;
using fixture::uGraph;

Cell cellAt(Eigen::Vector2d p) { return {static_cast<int>(p.x() / 0.1), static_cast<int>(p.y() / 0.1)}; }

// Two decisions on an unknown 6 × 6 m map. First at node 0: node 1's frontier at (5, 1), 4 m (the tour's pick),
// and node 3's at (1, 2.5), 1.5 m (d = 12, but 1.5 + 4.6 ≈ 6.1 m to node 1 by it, ≈ 2.1 m more than straight).
// Then from (1, 2.5): node 1's frontier 4.6 m away and node 3's next one at (1, 3.5), 1 m away — a step of only
// ≈ 1.4 m detour, but 1.5 + 1 + 5.0 m since the leg began, ≈ 3.5 m over the straight 4 m.
std::vector<int> twoChoices(double passing_detour_m) {
  const LogOddsMap map = fixture::unknownMap();
  TourGuidedOptions options = fixture::openTourNoReplan();
  options.passing_detour_m = passing_detour_m;
  TourGuided strategy(uGraph(), options);
  DecisionInput input{map, {1.0, 1.0}, {10, 10}, 0.0, 0.0, nullptr};
  strategy.begin(input);  // the tour 0 → 1 → 2 → 3 (checked in strategy_test.cpp)
  std::vector<int> chosen;
  std::vector<Frontier> first = {frontierAt(1, 4.0, {5, 1}), frontierAt(3, 1.5, {1, 2.5})};
  input.frontiers = &first;
  chosen.push_back(strategy.choose(input));
  input.robot = {1.0, 2.5};
  input.robot_cell = cellAt(input.robot);
  input.time_s = 3.0;
  std::vector<Frontier> second = {frontierAt(1, 4.6, {5, 1}), frontierAt(3, 1.0, {1, 3.5})};
  input.frontiers = &second;
  chosen.push_back(strategy.choose(input));
  return chosen;
}

TEST(Passing, LaterNodesFrontierIsTakenOnTheWayWithinOneBudgetPerLeg) {
  // The tour's order strictly: node 1 first both times.
  EXPECT_EQ(twoChoices(0.0), (std::vector<int>{0, 0}));
  // A 1 m budget is less than the first detour.
  EXPECT_EQ(twoChoices(1.0), (std::vector<int>{0, 0}));
  // 2.6 m: node 3's near frontier on the way first; the next one would overdraw the leg, so then node 1.
  EXPECT_EQ(twoChoices(2.6), (std::vector<int>{1, 0}));
  // A budget of 4 m covers both.
  EXPECT_EQ(twoChoices(4.0), (std::vector<int>{1, 1}));
}

// greedy_fallback_ratio: at node 0 the tour picks node 1's frontier 4 m away over node 3's at 1.5 m (d = 12). The
// fallback takes greedy's pick when the tour's is more than ratio · max(1.5 m, floor) away.
TEST(Passing, GreedyFallbackBoundsHowMuchFartherTheTourMayLead) {
  const auto first = [](double ratio, double floor_m) {
    const LogOddsMap map = fixture::unknownMap();
    TourGuidedOptions options = fixture::openTourNoReplan();
    options.greedy_fallback_ratio = ratio;
    options.greedy_fallback_floor_m = floor_m;
    TourGuided strategy(uGraph(), options);
    DecisionInput input{map, {1.0, 1.0}, {10, 10}, 0.0, 0.0, nullptr};
    strategy.begin(input);
    const std::vector<Frontier> frontiers = {frontierAt(1, 4.0, {5, 1}), frontierAt(3, 1.5, {1, 2.5})};
    input.frontiers = &frontiers;
    return strategy.choose(input);
  };
  EXPECT_EQ(first(0.0, 2.0), 0);  // off: the tour's order
  EXPECT_EQ(first(2.0, 1.0), 1);  // 4 m > 2 · 1.5 m
  EXPECT_EQ(first(3.0, 1.0), 0);  // 4 m ≤ 3 · 1.5 m
  EXPECT_EQ(first(2.0, 2.5), 0);  // 4 m ≤ 2 · 2.5 m (the floor)
  TourGuidedOptions options;
  options.greedy_fallback_ratio = 0.5;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("greedy_fallback_ratio"), std::string::npos);
}

// The fallback is on by default at 3 × (floor 2 m): from node 0 the tour's pick, node 1's frontier, is taken at
// 5 m (≤ 3 · 2 m) but greedy's, node 3's at 1.5 m, once the tour's lies 7 m away. With the fallback off the tour's
// order holds at any distance.
TEST(Passing, GreedyFallbackIsOnByDefault) {
  const auto first = [](double tour_pick_m, bool off) {
    const LogOddsMap map = fixture::unknownMap();
    TourGuidedOptions options = fixture::openTourNoReplan();
    if (off) options.greedy_fallback_ratio = 0.0;
    TourGuided strategy(uGraph(), options);
    DecisionInput input{map, {1.0, 1.0}, {10, 10}, 0.0, 0.0, nullptr};
    strategy.begin(input);
    const std::vector<Frontier> frontiers = {frontierAt(1, tour_pick_m, {5, 1}), frontierAt(3, 1.5, {1, 2.5})};
    input.frontiers = &frontiers;
    return strategy.choose(input);
  };
  EXPECT_EQ(TourGuidedOptions{}.greedy_fallback_ratio, 3.0);
  EXPECT_EQ(TourGuidedOptions{}.greedy_fallback_floor_m, 2.0);
  EXPECT_EQ(first(5.0, false), 0);
  EXPECT_EQ(first(7.0, false), 1);
  EXPECT_EQ(first(7.0, true), 0);
}

TEST(Passing, DetourIsAnOptionInRange) {
  TourGuidedOptions options;
  std::string why;
  EXPECT_TRUE(options.isValid(&why));
  options.passing_detour_m = -1.0;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("passing_detour_m"), std::string::npos);
  options.passing_detour_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(options.isValid(&why));
  options.passing_detour_m = 0.0;
  options.correction_batch_s = -1.0;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("correction_batch_s"), std::string::npos);
}

// The U graph on a 6 × 6 m map with a wall along y = 3 from x = 0.5 to the right edge, scanned from both sides:
// edge 1–2 turns out ≈ 10 m round the wall's end. The robot did node 0, stands at node 1 and was heading for
// node 2 (the tour's next). Committed to node 2 the re-plan goes 1 → 2 → 3 (≈ 10 + 4 m); released it goes
// 1 → 0 → 3 → 2 (9 + 4 m).
std::vector<int> replanAfterObstruction(bool release) {
  MapMetadata md;
  md.resolution = 0.1;
  OccupancyGrid truth(60, 60, md, OccupancyGrid::kFree);
  for (int x = 5; x < 60; ++x) truth.cells()(x, 30) = OccupancyGrid::kOccupied;
  LogOddsMap map(truth);
  for (const double x : {0.5, 3.0, 5.5}) {
    for (const double y : {2.0, 4.0}) map.integrateScan(truth.obstacleMask(), {x, y}, LaserOptions{});
  }
  TourGuidedOptions options;
  options.tour.return_to_start = false;
  options.release_blocked_target = release;
  options.map_metric = false;  // the sketch's edges, corrected and re-planned at once
  TourGuided strategy(uGraph(), options);
  DecisionInput input{map, {1.0, 1.0}, {10, 10}, 0.0, 0.0, nullptr};
  strategy.begin(input);
  std::vector<Frontier> frontiers = {frontierAt(1, 4.0, {5, 1.5}), frontierAt(2, 8.0, {5, 4.5}),
                                     frontierAt(3, 4.5, {1, 4.5})};
  input.frontiers = &frontiers;
  EXPECT_EQ(strategy.choose(input), 0);
  input.robot = {5.0, 1.0};
  input.robot_cell = cellAt(input.robot);
  input.time_s = options.blocked_check_period_s;
  strategy.prepare(input);
  EXPECT_EQ(strategy.lengthenedEdges().size(), 1u);
  return strategy.tour().order;
}

TEST(Passing, ObstructedEdgeReleasesTheCommittedTarget) {
  const std::vector<int> kept = replanAfterObstruction(false);
  ASSERT_GE(kept.size(), 2u);
  EXPECT_EQ(kept[0], 1);
  EXPECT_EQ(kept[1], 2);
  const std::vector<int> released = replanAfterObstruction(true);
  ASSERT_GE(released.size(), 2u);
  EXPECT_EQ(released.front(), 1);
  EXPECT_EQ(released.back(), 2);
}

}  // namespace
}  // namespace hnav::explore
