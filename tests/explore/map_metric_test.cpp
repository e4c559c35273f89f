// The tour's metric from the map as it becomes known (TourGuidedOptions::map_metric): unknown space costs its
// straight crossing, a wall once seen is walked round, and a person's zigzag across a hall no longer orders it.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/map_metric.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {
namespace {

// Three nodes on an open 40 × 20 grid of 0.25 m cells; a wall at x = 20 from the bottom up to y = 15 lies
// between nodes 0 and 1 once it is marked, node 2 is on the wall itself.
TEST(MapMetric, UnknownIsCrossedStraightAndAWallIsWalkedRound) {
  GridMask open(40, 20, 1);
  const std::vector<Cell> nodes = {{10, 5}, {30, 5}, {20, 10}};
  const Eigen::MatrixXd before = mapNodeDistances(open, nodes, {0}, 0.25);
  EXPECT_NEAR(before(0, 1), 5.0, 1e-9);  // 20 cells straight
  EXPECT_NEAR(before(1, 0), before(0, 1), 1e-12);
  EXPECT_FALSE(std::isfinite(before(1, 2)));  // neither end was searched from
  for (int y = 0; y < 16; ++y) open(20, y) = 0;
  const Eigen::MatrixXd after = mapNodeDistances(open, nodes, {0, 1, 2}, 0.25);
  // Round the wall's end at (20, 16): at least the two straight lines there, about two octile moves of 10 × 11.
  EXPECT_GT(after(0, 1), 2 * std::hypot(10.0, 11.0) * 0.25 - 1e-9);
  EXPECT_LT(after(0, 1), 2 * (10 * std::sqrt(2.0) + 1) * 0.25 + 0.5);
  EXPECT_FALSE(std::isfinite(after(2, 0)));  // a node on a blocked cell joins nothing
  EXPECT_THROW(mapNodeDistances(open, nodes, {3}, 0.25), std::logic_error);

  // The planning graph: a map edge wherever the distance is known, the sketch's edge only where it is not.
  TopoMetricGraph sketch;
  for (int i = 0; i < 3; ++i) sketch.addNode({i, {nodes[i].x * 0.25, nodes[i].y * 0.25}, NodeLabel::kExplore, ""});
  sketch.addEdge(0, 1);
  sketch.addEdge(1, 2);
  const TopoMetricGraph planning = mapMetricGraph(sketch, after);
  ASSERT_EQ(planning.edges().size(), 2u);
  EXPECT_NEAR(planning.edges()[0].length_m, after(0, 1), 1e-12);  // the walk round, not the 5 m line
  EXPECT_EQ(planning.edges()[1].a, 1);
  EXPECT_NEAR(planning.edges()[1].length_m, std::hypot(2.5, 1.25), 1e-9);
  EXPECT_THROW(mapMetricGraph(sketch, Eigen::MatrixXd::Zero(2, 2)), std::logic_error);
  EXPECT_THROW(mapMetricGraph(sketch, after, 0.5), std::logic_error);
  // Bounded by the map: the sketch's 5 m line through the seen wall still costs the walk round it.
  EXPECT_NEAR(mapMetricGraph(sketch, after, 2.0).edges()[0].length_m, after(0, 1), 1e-12);
}

// map_metric_sketch_factor: between two nodes the person joined only by a detour (0 → 3 → 1, 2 · 4.30 m) across
// space the map shows open (5 m straight), the cost is the sketch's way capped at factor times the map's.
TEST(MapMetric, SketchFactorCapsTheDrawnDetour) {
  const GridMask open(40, 20, 1);
  const std::vector<Cell> nodes = {{10, 5}, {30, 5}, {20, 10}, {20, 19}};
  const Eigen::MatrixXd d = mapNodeDistances(open, nodes, {0, 1, 2, 3}, 0.25);
  TopoMetricGraph sketch;
  for (int i = 0; i < 4; ++i) sketch.addNode({i, {nodes[i].x * 0.25, nodes[i].y * 0.25}, NodeLabel::kExplore, ""});
  sketch.addEdge(0, 3);
  sketch.addEdge(3, 1);
  sketch.addEdge(2, 3);
  const double drawn = 2 * std::hypot(2.5, 3.5);
  const auto cost01 = [&](double factor) {
    const TopoMetricGraph g = mapMetricGraph(sketch, d, factor);
    for (const GraphEdge& e : g.edges()) {
      if (e.a == 0 && e.b == 1) return e.length_m;
    }
    return -1.0;
  };
  EXPECT_NEAR(cost01(0.0), 5.0, 1e-9);       // the map alone
  EXPECT_NEAR(cost01(1.5), 7.5, 1e-9);       // capped at 1.5 · 5 m
  EXPECT_NEAR(cost01(2.0), drawn, 1e-9);     // the person's way, under the cap
  EXPECT_NEAR(cost01(1.0), 5.0, 1e-9);
}

// Two wings (x 0–6 m and 14–20 m) off a spine along the bottom, the 8 m gap between them never seen. The person
// joined the wings' top nodes only through the spine (≈ 30 m); unknown-as-free crosses the gap straight (14 m).
// map_metric_band_m closes unknown cells far from every line, so the map's way follows the spine too, while
// space the robot has seen free stays open whatever the sketch says.
TEST(MapMetric, BandKeepsTheTourOutOfTheUnseenGapBetweenWings) {
  MapMetadata md;
  md.resolution = 0.1;
  const OccupancyGrid truth(200, 100, md, OccupancyGrid::kFree);
  TopoMetricGraph sketch;
  const std::vector<Eigen::Vector2d> at = {{3.0, 9.0}, {3.0, 1.0}, {17.0, 1.0}, {17.0, 9.0}};
  for (int i = 0; i < 4; ++i) sketch.addNode({i, at[i], NodeLabel::kExplore, ""});
  for (int i = 1; i < 4; ++i) sketch.addEdge(i - 1, i);
  std::vector<Cell> cells;
  for (const Eigen::Vector2d& p : at) cells.push_back(*truth.worldToCell(p));
  const LogOddsMap unseen(truth);
  const GridMask band = sketchBand(sketch, truth, 1, 200, 100, 2.0);
  EXPECT_EQ(band(30, 50), 1);   // on the line of wing 0
  EXPECT_EQ(band(100, 20), 1);  // 1.05 m above the spine's line
  EXPECT_EQ(band(100, 90), 0);  // the gap between the wings' tops
  EXPECT_THROW(sketchBand(sketch, truth, 1, 200, 100, 0.0), std::logic_error);

  GridMask open(200, 100, 1);
  EXPECT_LT(mapNodeDistances(open, cells, {0}, 0.1)(0, 3), 14.5);  // straight across the gap
  closeUnknownOutsideBand(open, unseen, band, 1);
  EXPECT_EQ(open(100, 90), 0);
  // Down, along the spine and up, cutting the corners inside the band: at least 2 · hypot(2, 6) + 10 = 22.6 m.
  EXPECT_GT(mapNodeDistances(open, cells, {0}, 0.1)(0, 3), 22.6);

  // Seen from the gap's middle, the straight way is open again.
  LogOddsMap seen(truth);
  seen.integrateScan(truth.obstacleMask(), {10.0, 9.0}, LaserOptions{});
  GridMask reopened(200, 100, 1);
  closeUnknownOutsideBand(reopened, seen, band, 1);
  EXPECT_EQ(reopened(100, 90), 1);
  EXPECT_LT(mapNodeDistances(reopened, cells, {0}, 0.1)(0, 3), 14.5);
  EXPECT_THROW(closeUnknownOutsideBand(reopened, seen, GridMask(10, 10, 0), 1), std::logic_error);
}

// A 20 × 7 m hall with five doors on each long wall, 4 m apart, sketched as a person's zigzag (top and bottom
// door nodes joined alternately). Seen only round the start, the hall is unknown beyond 8 m. On the sketch the
// closed tour walks the zigzag there and back; with map_metric it goes along one wall, crosses, and comes back
// along the other, visiting the doors of each wall in order (the 40 m perimeter).
TEST(TourGuided, MapMetricVisitsWallRoomsInOrderAlongTheWall) {
  MapMetadata md;
  md.resolution = 0.1;
  OccupancyGrid truth(200, 70, md, OccupancyGrid::kFree);
  for (int x = 0; x < 200; ++x) truth.cells()(x, 0) = truth.cells()(x, 69) = OccupancyGrid::kOccupied;
  for (int y = 0; y < 70; ++y) truth.cells()(0, y) = truth.cells()(199, y) = OccupancyGrid::kOccupied;
  LogOddsMap map(truth);
  map.integrateScan(truth.obstacleMask(), {2.0, 1.5}, LaserOptions{});
  TopoMetricGraph zigzag;
  for (int i = 0; i < 5; ++i) {
    zigzag.addNode({2 * i, {2.0 + 4.0 * i, 5.5}, NodeLabel::kExplore, ""});
    zigzag.addNode({2 * i + 1, {2.0 + 4.0 * i, 1.5}, NodeLabel::kExplore, ""});
  }
  for (int v = 1; v < 10; ++v) zigzag.addEdge(v - 1, v);
  const DecisionInput input{map, {2.0, 1.5}, *truth.worldToCell({2.0, 1.5}), 0.0, 0.0, nullptr};
  TourGuidedOptions options;
  options.map_metric = false;
  TourGuided sketch_only(zigzag, options);
  sketch_only.begin(input);
  EXPECT_GT(sketch_only.initialTour().length_m, 70.0);  // 2 · (5 · 4 + 4 · 5.66) = 85 m
  options.map_metric = true;
  options.map_metric_sketch_factor = 0.0;
  TourGuided metric(zigzag, options);
  metric.begin(input);
  const ExplorationTour& tour = metric.initialTour();
  EXPECT_LT(tour.length_m, 41.5);
  EXPECT_GT(tour.length_m, 40.0 - 1e-6);
  // Capped at twice the map's way (the default factor), the same order is the cheapest: 8 steps of 8 m along
  // the walls and 2 of 4 m across, against the zigzag's 75.6 m.
  options.map_metric_sketch_factor = 2.0;
  TourGuided capped(zigzag, options);
  capped.begin(input);
  EXPECT_EQ(capped.initialTour().order, tour.order);
  ASSERT_EQ(tour.order.size(), 10u);
  for (std::size_t i = 0; i < tour.order.size(); ++i) {
    const Eigen::Vector2d a = zigzag.nodes()[tour.order[i]].position;
    const Eigen::Vector2d b = zigzag.nodes()[tour.order[(i + 1) % tour.order.size()]].position;
    const bool along_wall = std::abs(a.y() - b.y()) < 1e-9 && std::abs(std::abs(a.x() - b.x()) - 4.0) < 1e-9;
    const bool across_at_an_end = std::abs(a.x() - b.x()) < 1e-9 && (a.x() < 3.0 || a.x() > 17.0);
    EXPECT_TRUE(along_wall || across_at_an_end) << "step " << i << " from " << a.transpose() << " to "
                                                << b.transpose();
  }
  // Unknown space near the person's lines stays free (map_metric_band_m): the hall's doors along one wall are
  // 4 m apart, so a band of 3 m keeps the walk along the wall and the same order.
  options.map_metric_band_m = 3.0;
  TourGuided banded(zigzag, options);
  banded.begin(input);
  EXPECT_EQ(banded.initialTour().order, tour.order);
  options.map_metric_band_m = -1.0;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("map_metric_band_m"), std::string::npos);
  options.map_metric_band_m = 0.0;
  options.map_metric_sketch_factor = 0.5;
  EXPECT_FALSE(options.isValid(nullptr));
  options.map_metric_sketch_factor = 2.0;
  EXPECT_TRUE(options.isValid(nullptr));
  options.map_shortcuts = true;
  EXPECT_FALSE(options.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::explore
