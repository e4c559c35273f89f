// TopoMetricGraph: the graph YAML reader's rejections (file and line), clique completion by Johnson, and the
// closed, open and re-planned tours of ch. 3.3.2 / 3.3.5.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "hnav/core/error.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/topo_metric_graph.hpp"
#include "hnav/explore/tour.hpp"
#include "test_support.hpp"

namespace hnav::explore {
namespace {

std::filesystem::path writeGraph(const hnav::testing::TempDir& dir, const std::string& text) {
  const auto path = dir / "g.graph.yaml";
  std::ofstream(path) << text;
  return path;
}

// Expects loadTopoMetricGraph to reject `text` with a message containing `what`, naming the file and `line`.
void expectRejected(const std::string& text, const std::string& what, int line, const OccupancyGrid* map = nullptr) {
  hnav::testing::TempDir dir;
  const auto path = writeGraph(dir, text);
  try {
    loadTopoMetricGraph(path, map);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_EQ(e.source(), path.string());
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

const char* kGood =
    "nodes:\n"
    "  - {id: 0, x: 1.0, y: 1.0, label: explore, name: lab}\n"
    "  - {id: 5, x: 4.0, y: 1.0, label: explore}\n"
    "  - {id: 7, x: 4.0, y: 5.0, label: skip}\n"
    "edges:\n"
    "  - {a: 0, b: 5}\n"
    "  - {a: 5, b: 7, length: 10}\n";

TEST(GraphYaml, ReadsNodesEdgesAndDefaultLengths) {
  hnav::testing::TempDir dir;
  const TopoMetricGraph g = loadTopoMetricGraph(writeGraph(dir, kGood));
  ASSERT_EQ(g.numNodes(), 3);
  EXPECT_EQ(g.nodes()[0].name, "lab");
  EXPECT_EQ(g.nodes()[2].label, NodeLabel::kSkip);
  ASSERT_EQ(g.edges().size(), 2u);
  EXPECT_DOUBLE_EQ(g.edges()[0].length_m, 3.0);  // Euclidean default
  EXPECT_DOUBLE_EQ(g.edges()[1].length_m, 10.0);
  EXPECT_EQ(g.exploreNodes(), (std::vector<int>{0, 1}));
  // Round trip through the writer.
  saveTopoMetricGraph(g, dir / "copy.yaml");
  const TopoMetricGraph back = loadTopoMetricGraph(dir / "copy.yaml");
  ASSERT_EQ(back.numNodes(), 3);
  EXPECT_EQ(back.nodes()[1].id, 5);
  EXPECT_DOUBLE_EQ(back.edges()[1].length_m, 10.0);
}

TEST(GraphYaml, RejectsBadInputWithFileAndLine) {
  expectRejected("nodes: []\nedges: []\n", "non-empty", 1);
  expectRejected("edges: []\n", "missing 'nodes'", 1);
  expectRejected("nodes:\n  - {id: 0, x: 0, y: 0}\n  - {id: 0, x: 1, y: 0}\n", "duplicate node id 0", 3);
  expectRejected("nodes:\n  - {id: 0, x: .nan, y: 0}\n", "non-finite", 2);
  expectRejected("nodes:\n  - {id: 0, x: 1, y: .inf}\n", "non-finite", 2);
  expectRejected("nodes:\n  - {id: 0, x: abc, y: 0}\n", "not a number", 2);
  expectRejected("nodes:\n  - {id: 0, x: 0, y: 0, label: maybe}\n", "unknown label 'maybe'", 2);
  expectRejected("nodes:\n  - {id: 0, x: 0, y: 0}\nedges:\n  - {a: 0, b: 3}\n", "unknown node 3", 4);
  expectRejected("nodes:\n  - {id: 0, x: 0, y: 0}\n  - {id: 1, x: 1, y: 0}\nedges:\n  - {a: 0, b: 1, length: -2}\n",
                 "non-negative", 5);
  expectRejected("nodes:\n  - {id: 0, x: 0, y: 0}\n  - {id: 1, x: 1, y: 0}\nedges:\n  - {a: 0, b: 1, length: .nan}\n",
                 "non-negative", 5);
  expectRejected("nodes:\n  - {id: 0, x: 0, y: 0}\n  - {id: 1, x: 1, y: 0}\nedges: []\n", "not connected", 0);
  expectRejected("nodes:\n  - {x: 0, y: 0}\n", "missing 'id'", 2);
  // Skip-nodes may be cut off; only explore-nodes must be connected.
  hnav::testing::TempDir dir;
  EXPECT_NO_THROW(loadTopoMetricGraph(writeGraph(
      dir, "nodes:\n  - {id: 0, x: 0, y: 0}\n  - {id: 1, x: 1, y: 0, label: skip}\nedges: []\n")));
  // A node outside the map.
  MapMetadata md;
  md.resolution = 0.1;
  const OccupancyGrid map(50, 50, md, OccupancyGrid::kFree);  // 5 m × 5 m from the origin
  expectRejected("nodes:\n  - {id: 0, x: 1, y: 1}\n  - {id: 1, x: 6, y: 1}\nedges:\n  - {a: 0, b: 1}\n",
                 "outside the map", 3, &map);
}

// A corridor 0-1-2-3 with rooms hanging off it: 4 off 1, 5 off 2.
TopoMetricGraph corridor() {
  TopoMetricGraph g;
  const double xs[4] = {0, 4, 8, 12};
  for (int i = 0; i < 4; ++i) g.addNode({i, {xs[i], 0.0}, NodeLabel::kExplore, ""});
  g.addNode({4, {4.0, 3.0}, NodeLabel::kExplore, ""});
  g.addNode({5, {8.0, -3.0}, NodeLabel::kExplore, ""});
  g.addEdge(0, 1);
  g.addEdge(1, 2);
  g.addEdge(2, 3);
  g.addEdge(1, 4);
  g.addEdge(2, 5);
  return g;
}

TEST(Tour, CliqueCompletionIsShortestPaths) {
  const TopoMetricGraph g = corridor();
  const AllPairsShortestPaths p = g.completeToClique();
  EXPECT_DOUBLE_EQ(p.distance(0, 3), 12.0);
  EXPECT_DOUBLE_EQ(p.distance(4, 5), 3.0 + 4.0 + 3.0);
  EXPECT_EQ(p.path(4, 5), (std::vector<int>{4, 1, 2, 5}));
}

TEST(Tour, ClosedTourVisitsEveryExploreNodeAndReturns) {
  const TopoMetricGraph g = corridor();
  TourOptions o;
  const ExplorationTour t = planTour(g, 0, o);
  EXPECT_TRUE(t.optimal);
  EXPECT_EQ(t.order.front(), 0);
  EXPECT_EQ(t.walk.front(), 0);
  EXPECT_EQ(t.walk.back(), 0);
  const std::set<int> seen(t.walk.begin(), t.walk.end());
  EXPECT_EQ(seen.size(), 6u);
  // Every edge of this tree is driven twice: 2 · (4 + 4 + 4 + 3 + 3).
  EXPECT_NEAR(t.length_m, 36.0, 1e-9);
  for (std::size_t i = 1; i < t.walk.size(); ++i) {  // consecutive walk nodes are graph neighbours
    bool adjacent = false;
    for (const GraphEdge& e : g.edges()) {
      adjacent |= (e.a == t.walk[i - 1] && e.b == t.walk[i]) || (e.b == t.walk[i - 1] && e.a == t.walk[i]);
    }
    EXPECT_TRUE(adjacent) << t.walk[i - 1] << " " << t.walk[i];
  }
}

TEST(Tour, OpenTourEndsAnywhereAndIsShorter) {
  const TopoMetricGraph g = corridor();
  TourOptions o;
  o.return_to_start = false;
  const ExplorationTour t = planTour(g, 0, o);
  EXPECT_FALSE(t.closed);
  EXPECT_EQ(t.walk.front(), 0);
  EXPECT_NE(t.walk.back(), 0);
  EXPECT_EQ(t.walk.back(), 3);  // the far end of the corridor is best left for last
  // 0→1→4→1→2→5→2→3: 4 + 3 + 3 + 4 + 3 + 3 + 4.
  EXPECT_NEAR(t.length_m, 24.0, 1e-9);
  const std::vector<double> d = t.lastVisitDistances(g.completeToClique(), g.numNodes());
  EXPECT_NEAR(d[3], 24.0, 1e-9);
  EXPECT_NEAR(d[4], 7.0, 1e-9);
  EXPECT_LT(d[4], d[5]);
  EXPECT_LT(d[1], d[2]);
}

TEST(Tour, SkipNodesAreNotTourCities) {
  TopoMetricGraph g = corridor();
  TopoMetricGraph h;
  for (GraphNode n : g.nodes()) {
    if (n.id == 5) n.label = NodeLabel::kSkip;
    h.addNode(n);
  }
  for (const GraphEdge& e : g.edges()) h.addEdge(e.a, e.b, e.length_m);
  TourOptions o;
  o.return_to_start = false;
  const ExplorationTour t = planTour(h, 0, o);
  EXPECT_EQ(std::count(t.walk.begin(), t.walk.end(), 5), 0);
  EXPECT_NEAR(t.length_m, 4 + 3 + 3 + 4 + 4, 1e-9);
}

TEST(Tour, ReplanningVariants) {
  TopoMetricGraph g = corridor();
  g.addEdge(4, 5, 12.0);  // a second way round
  ASSERT_EQ(g.removeEdge(1, 2), 1);  // step 1: the corridor between 1 and 2 is blocked
  TourOptions o;
  // 4a: from node 4 over the remaining {2, 3, 5}, ending at the original start 0.
  const ExplorationTour back = replanTour(g, 4, 0, {2, 3, 5}, o);
  EXPECT_EQ(back.walk.front(), 4);
  EXPECT_EQ(back.walk.back(), 0);
  for (const int v : {2, 3, 5}) EXPECT_NE(std::find(back.walk.begin(), back.walk.end(), v), back.walk.end());
  // 4 →(12) 5 → 2 → 3 → 2 → 5 →(12) 4 → 1 → 0.
  EXPECT_NEAR(back.length_m, 12 + 3 + 4 + 4 + 3 + 12 + 3 + 4, 1e-9);
  // 4b: open, ends anywhere: 4 → 5 → 2 → 3.
  o.return_to_start = false;
  const ExplorationTour open = replanTour(g, 4, 0, {2, 3, 5}, o);
  EXPECT_EQ(open.walk.front(), 4);
  EXPECT_EQ(open.walk.back(), 3);
  EXPECT_NEAR(open.length_m, 12 + 3 + 4, 1e-9);
}

// The alternative to a re-plan (TourGuidedOptions::replan_margin): the previous order goes on from the current
// node over the remaining nodes, measured on the corrected graph, back to the start or open.
TEST(Tour, ContinueTourKeepsThePreviousOrder) {
  const TopoMetricGraph g = corridor();  // 0 - 1 - 2 - 3 on a line (4 m apart), 4 above 1, 5 below 2
  TourOptions o;
  const std::vector<int> previous = {0, 4, 1, 5, 2, 3};
  const ExplorationTour back = continueTour(g, 1, 0, previous, {3, 5, 2}, o);
  EXPECT_EQ(back.order, (std::vector<int>{1, 5, 2, 3, 0}));
  EXPECT_FALSE(back.closed);
  EXPECT_EQ(back.walk.back(), 0);
  // 1 → 2 → 5 (4 + 3), 5 → 2 (3), 2 → 3 (4), 3 → 0 (12).
  EXPECT_NEAR(back.length_m, 4 + 3 + 3 + 4 + 12, 1e-9);
  o.return_to_start = false;
  const ExplorationTour open = continueTour(g, 1, 0, previous, {3, 5, 2}, o);
  EXPECT_EQ(open.order, (std::vector<int>{1, 5, 2, 3}));
  EXPECT_NEAR(open.length_m, 4 + 3 + 3 + 4, 1e-9);
  // A remaining node the previous order lacks goes last.
  const ExplorationTour extra = continueTour(g, 1, 0, {0, 1, 2}, {3, 2}, o);
  EXPECT_EQ(extra.order, (std::vector<int>{1, 2, 3}));
  EXPECT_THROW(continueTour(g, 9, 0, previous, {2}, o), std::logic_error);
}

TEST(Tour, ReplanViaACommittedTargetGoesThereFirst) {
  const TopoMetricGraph g = corridor();  // 0 - 1 - 2 - 3 on a line (4 m apart), 4 above 1, 5 below 2
  TourOptions o;
  o.return_to_start = false;
  // Free, the open path from 2 takes 5 and 3 before turning back to 4; committed to 4 it goes there first.
  const ExplorationTour free = replanTour(g, 2, 0, {3, 4, 5}, o);
  EXPECT_NE(free.order.at(1), 4);
  const ExplorationTour via = replanTourVia(g, 2, 4, 0, {3, 4, 5}, o);
  EXPECT_EQ(via.order.front(), 2);
  EXPECT_EQ(via.order.at(1), 4);
  EXPECT_EQ(std::vector<int>(via.order.begin() + 2, via.order.end()), (std::vector<int>{5, 3}));
  EXPECT_FALSE(via.closed);
  // 2 → 1 → 4 (4 + 3), 4 → 1 → 2 → 5 (3 + 4 + 3), 5 → 2 → 3 (3 + 4).
  EXPECT_NEAR(via.length_m, 7 + 10 + 7, 1e-9);
  EXPECT_GT(via.length_m, free.length_m);
  // Returning: the path still ends at the original start 0.
  o.return_to_start = true;
  const ExplorationTour back = replanTourVia(g, 2, 4, 0, {3, 4, 5}, o);
  EXPECT_EQ(back.order.at(1), 4);
  EXPECT_EQ(back.order.back(), 0);
  // No target, the current node or the original start as target: the order is free.
  EXPECT_EQ(replanTourVia(g, 2, -1, 0, {3, 4, 5}, o).order, replanTour(g, 2, 0, {3, 4, 5}, o).order);
  EXPECT_EQ(replanTourVia(g, 2, 0, 0, {3, 4, 5}, o).order, replanTour(g, 2, 0, {3, 4, 5}, o).order);
  EXPECT_THROW(replanTourVia(g, 2, 9, 0, {3}, o), std::logic_error);
}

TEST(Tour, JumpAcrossADisconnectedGraphCountsItsStraightLine) {
  TopoMetricGraph g = corridor();
  ASSERT_EQ(g.removeEdge(1, 2), 1);  // {0, 1, 4} and {2, 3, 5} no longer meet in the graph
  TourOptions o;
  o.return_to_start = false;
  const ExplorationTour t = replanTour(g, 4, 0, {2, 3, 5}, o);
  // 4 → 1 (3 m) → jump to the nearest of the far part by straight line, then its cheapest walk; the penalty
  // only orders the TSP: the reported length is what the robot would drive, far below the 1e4 m penalty.
  EXPECT_EQ(t.walk.front(), 4);
  EXPECT_LT(t.length_m, 100.0);
  double expected = 0.0;
  const AllPairsShortestPaths paths = g.completeToClique();
  for (std::size_t i = 1; i < t.walk.size(); ++i) {
    const int a = t.walk[i - 1], b = t.walk[i];
    expected += paths.reachable(a, b) ? paths.distance(a, b) : (g.nodes()[a].position - g.nodes()[b].position).norm();
  }
  EXPECT_NEAR(t.length_m, expected, 1e-9);
}

// A ring 0-1-2-3-0 (1, 1, 1, 2 m) with a 5 m dead end 1-4: every closed tour is 15 m long, but which way round
// it is walked decides when each node is passed for the last time.
TopoMetricGraph ringWithDeadEnd() {
  TopoMetricGraph g;
  const Eigen::Vector2d at[5] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, -5}};
  for (int i = 0; i < 5; ++i) g.addNode({i, at[i], NodeLabel::kExplore, ""});
  g.addEdge(0, 1, 1.0);
  g.addEdge(1, 2, 1.0);
  g.addEdge(2, 3, 1.0);
  g.addEdge(3, 0, 2.0);
  g.addEdge(1, 4, 5.0);
  return g;
}

TEST(Tour, WalkingDirectionOfAClosedTour) {
  const TopoMetricGraph g = ringWithDeadEnd();
  const AllPairsShortestPaths paths = g.completeToClique();
  TourOptions o;
  for (const TourDirection dir : {TourDirection::kAsSolved, TourDirection::kNearerFirst,
                                  TourDirection::kEarlierCompletion}) {
    o.direction = dir;
    const ExplorationTour t = planTour(g, 0, o);
    EXPECT_NEAR(t.length_m, 15.0, 1e-9) << tourDirectionName(dir);  // both directions are equally short
    EXPECT_EQ(t.walk.front(), 0);
    EXPECT_EQ(t.walk.back(), 0);
    EXPECT_EQ(std::set<int>(t.walk.begin(), t.walk.end()).size(), 5u);
    if (dir == TourDirection::kNearerFirst) {  // the first leg is the cheaper of the start's two tour neighbours
      EXPECT_LE(paths.distance(0, t.order[1]), paths.distance(0, t.order.back()));
    }
    if (dir == TourDirection::kEarlierCompletion) {
      // 0 → 3 → 2 → 1 → 4 → 1 → 0: last visits 3 @ 2, 2 @ 3, 4 @ 9, 1 @ 14 (sum 28) beat the other way round,
      // 0 → 1 → 4 → 1 → 2 → 3 → 0: 4 @ 6, 1 @ 11, 2 @ 12, 3 @ 13 (sum 42).
      EXPECT_EQ(t.walk, (std::vector<int>{0, 3, 2, 1, 4, 1, 0}));
      const std::vector<double> d = t.lastVisitDistances(paths, g.numNodes());
      EXPECT_NEAR(d[1] + d[2] + d[3] + d[4], 28.0, 1e-9);
    }
  }
  EXPECT_EQ(parseTourDirection("nearer-first"), TourDirection::kNearerFirst);
  EXPECT_EQ(parseTourDirection(tourDirectionName(TourDirection::kEarlierCompletion)),
            TourDirection::kEarlierCompletion);
  EXPECT_THROW(parseTourDirection("clockwise"), hnav::InputError);
}

TEST(Tour, ExactOnTheShippedIntelGraph) {
  // The shortest-path metric of the hand-placed Intel graph (60 nodes, lengths in fractional metres) ran out of
  // a 5 s limit unproved while the solver saw raw metres; in whole millimetres it is proved in well under that.
  const auto file =
      std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "data/graphs/intel.graph.yaml";
  const TopoMetricGraph g = loadTopoMetricGraph(file);
  ASSERT_EQ(g.numNodes(), 60);
  TourOptions o;  // the default 5 s limit
  const ExplorationTour t = planTour(g, 0, o);
  EXPECT_TRUE(t.optimal);
  EXPECT_EQ(t.walk.front(), 0);  // closed: starts and ends at node 0
  EXPECT_EQ(t.walk.back(), 0);
  for (int v = 0; v < g.numNodes(); ++v) EXPECT_NE(std::find(t.walk.begin(), t.walk.end(), v), t.walk.end());
}

TEST(Tour, FloorPlanGraphIsConnected) {
  FloorPlanOptions fo;
  fo.resolution = 0.1;
  const FloorPlan plan = generateFloorPlan(fo);
  EXPECT_EQ(graphFromFloorPlan(plan, true).numNodes(), static_cast<int>(plan.rooms.size() + plan.doors.size()));
  const TopoMetricGraph g = graphFromFloorPlan(plan);
  EXPECT_EQ(g.numNodes(), static_cast<int>(plan.rooms.size()));
  EXPECT_TRUE(g.exploreNodesConnected());
  for (const GraphEdge& e : g.edges()) {  // through a door: at least the straight line between the rooms
    EXPECT_GE(e.length_m, (g.nodes()[e.a].position - g.nodes()[e.b].position).norm() - 1e-9);
  }
  const ExplorationTour t = planTour(g, 0, TourOptions{});
  const std::set<int> seen(t.walk.begin(), t.walk.end());
  EXPECT_EQ(static_cast<int>(seen.size()), g.numNodes());
}

}  // namespace
}  // namespace hnav::explore
