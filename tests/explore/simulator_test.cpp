// The exploration simulator end to end on generated floor plans: both strategies explore everything, the tour
// guides the order, skip-nodes stay unexplored, re-planning after a blocked edge, determinism.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/graph.hpp"
#include "hnav/explore/path_smoothing.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr double kPlanWidth = 14.0, kPlanHeight = 10.0;
#else
constexpr double kPlanWidth = 20.0, kPlanHeight = 14.0;
#endif

FloorPlan testPlan(std::uint64_t seed, double width_m = kPlanWidth, double height_m = kPlanHeight) {
  FloorPlanOptions o;
  o.width_m = width_m;
  o.height_m = height_m;
  o.resolution = 0.1;
  o.seed = seed;
  return generateFloorPlan(o);
}

SimulatorOptions fastOptions() {
  SimulatorOptions o;
  o.speed_mps = 1.0;
  o.laser.beams = 180;
  return o;
}

TEST(Simulator, BothStrategiesExploreEverything) {
  for (const std::uint64_t seed : {1u, 2u}) {
    const FloorPlan plan = testPlan(seed);
    const Eigen::Vector2d start = plan.rooms.front().anchor();
    GreedyFrontier greedy;
    const SimulationSummary g = simulateExploration(plan.map, start, greedy, fastOptions());
    TourGuided tsp(graphFromFloorPlan(plan), {});
    const SimulationSummary t = simulateExploration(plan.map, start, tsp, fastOptions());
    EXPECT_TRUE(g.success) << g.toJson().dump();
    EXPECT_TRUE(t.success) << t.toJson().dump();
    EXPECT_GE(g.explored_fraction, 0.99);
    EXPECT_GE(t.explored_fraction, 0.99);
    EXPECT_EQ(g.bumper_stops, 0);
    EXPECT_EQ(t.bumper_stops, 0);
    std::printf("seed %d: greedy %.1f m (%.4f, %d decisions, %.2f s), tsp %.1f m (%.4f, %d decisions, %.2f s)\n",
                static_cast<int>(seed), g.travelled_m, g.explored_fraction, g.decisions, g.wall_s, t.travelled_m,
                t.explored_fraction, t.decisions, t.wall_s);
  }
}

// The room with one door that is farthest from room 0 (a leaf of the room graph), or -1.
int leafRoom(const FloorPlan& plan) {
  int best = -1;
  double far = -1.0;
  for (const FloorPlanRoom& r : plan.rooms) {
    int doors = 0;
    for (const FloorPlanDoor& d : plan.doors) doors += (d.room_a == r.id || d.room_b == r.id) ? 1 : 0;
    const double dist = (r.center() - plan.rooms.front().center()).norm();
    if (doors == 1 && r.id != plan.rooms.front().id && dist > far) far = dist, best = r.id;
  }
  return best;
}

// Known share of a room's interior cells in a map.
double knownShare(const OccupancyGrid& map, const FloorPlanRoom& room) {
  int known = 0, total = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!room.bounds.contains(map.cellToWorld({x, y}))) continue;
      ++total;
      known += map.isUnknown({x, y}) ? 0 : 1;
    }
  }
  return total > 0 ? static_cast<double>(known) / total : 0.0;
}

TEST(Simulator, SkipNodeFrontiersStayUnexplored) {
  const FloorPlan plan = testPlan(3, 20.0, 14.0);  // this plan has a leaf room away from the start
  const int leaf = leafRoom(plan);
  ASSERT_GE(leaf, 0);
  TopoMetricGraph graph;
  const TopoMetricGraph full = graphFromFloorPlan(plan);
  for (GraphNode n : full.nodes()) {
    if (n.id == leaf) n.label = NodeLabel::kSkip;
    graph.addNode(n);
  }
  for (const GraphEdge& e : full.edges()) graph.addEdge(e.a, e.b, e.length_m);
  TourGuided tsp(graph, {});
  const SimulationSummary run = simulateExploration(plan.map, plan.rooms.front().anchor(), tsp, fastOptions());
  EXPECT_TRUE(run.success) << run.toJson().dump();
  const FloorPlanRoom& room = plan.rooms[leaf];
  std::printf("skip room %d: %.3f known\n", leaf, knownShare(run.final_map, room));
  EXPECT_LT(knownShare(run.final_map, room), 0.9);
  // Without the skip label the same room is explored completely.
  TourGuided all(full, {});
  const SimulationSummary everything = simulateExploration(plan.map, plan.rooms.front().anchor(), all, fastOptions());
  EXPECT_GT(knownShare(everything.final_map, room), 0.97);
  EXPECT_LT(run.travelled_m, everything.travelled_m);
}

TEST(Simulator, OpenTourEndsAwayClosedTourReturns) {
  const FloorPlan plan = testPlan(4);
  const Eigen::Vector2d start = plan.rooms.front().anchor();
  SimulatorOptions closed_options = fastOptions();
  TourGuided closed(graphFromFloorPlan(plan), {});
  const SimulationSummary c = simulateExploration(plan.map, start, closed, closed_options);
  SimulatorOptions open_options = fastOptions();
  open_options.return_to_start = false;
  TourGuidedOptions open_tour;
  open_tour.tour.return_to_start = false;
  TourGuided open(graphFromFloorPlan(plan), open_tour);
  const SimulationSummary o = simulateExploration(plan.map, start, open, open_options);
  ASSERT_TRUE(c.success);
  ASSERT_TRUE(o.success);
  EXPECT_LT((c.trajectory.back() - start).norm(), 0.1);
  EXPECT_GT((o.trajectory.back() - start).norm(), 1.0);
  EXPECT_LT(o.travelled_m, c.travelled_m);
  EXPECT_TRUE(closed.initialTour().closed);
  EXPECT_FALSE(open.initialTour().closed);
}

// Walls up the opening of `door` in the ground truth.
void blockDoor(OccupancyGrid& map, const FloorPlanDoor& door) {
  const double res = map.resolution();
  const auto occupied = [&](double dx, double dy) {
    const auto c = map.worldToCell(door.position + Eigen::Vector2d(dx, dy));
    return c && map.isOccupied(*c);
  };
  const bool wall_along_x = occupied(0.7, 0.0) && occupied(-0.7, 0.0);
  for (double a = -0.6; a <= 0.6; a += res / 2) {
    for (double b = -0.1; b <= 0.1; b += res / 2) {
      const Eigen::Vector2d offset = wall_along_x ? Eigen::Vector2d(a, b) : Eigen::Vector2d(b, a);
      if (const auto c = map.worldToCell(door.position + offset)) map.cells()[*c] = OccupancyGrid::kOccupied;
    }
  }
}

TEST(Simulator, ReplanningAfterABlockedEdgeStillExploresEverything) {
  FloorPlanOptions o;
  o.width_m = kPlanWidth;
  o.height_m = kPlanHeight;
  o.resolution = 0.1;
  o.extra_door_probability = 1.0;
  o.seed = 5;
  FloorPlan plan = generateFloorPlan(o);
  // Block the only door between two rooms that stay connected through the others.
  int blocked = -1;
  for (std::size_t k = 0; k < plan.doors.size() && blocked < 0; ++k) {
    int parallel = 0;
    for (const FloorPlanDoor& d : plan.doors) {
      parallel += (std::minmax(d.room_a, d.room_b) == std::minmax(plan.doors[k].room_a, plan.doors[k].room_b)) ? 1 : 0;
    }
    if (parallel > 1) continue;
    Graph rooms(static_cast<int>(plan.rooms.size()));
    for (std::size_t j = 0; j < plan.doors.size(); ++j) {
      if (j != k) rooms.addUndirectedEdge(plan.doors[j].room_a, plan.doors[j].room_b, 1.0);
    }
    if (countComponents(rooms) == 1) blocked = static_cast<int>(k);
  }
  ASSERT_GE(blocked, 0);
  // The user's graph still shows the door; with a node in each door the blocked passage is one short edge.
  const TopoMetricGraph graph = graphFromFloorPlan(plan, true);
  blockDoor(plan.map, plan.doors[blocked]);
  TourGuidedOptions options;
  options.tour.tsp.time_limit_s = 1.0;  // door nodes make the exact proof slow; the best tour is enough here
  TourGuided tsp(graph, options);
  const SimulationSummary run = simulateExploration(plan.map, plan.rooms.front().anchor(), tsp, fastOptions());
  EXPECT_TRUE(run.success) << run.toJson().dump();
  EXPECT_GE(run.explored_fraction, 0.99);
  EXPECT_GE(run.strategy_details["replans"].get<int>(), 1);
  const int door_node = static_cast<int>(plan.rooms.size()) + blocked;
  // The way round leads through other rooms, so the door's edge is either removed or lengthened to that way.
  bool found = false;
  for (const auto& [a, b] : tsp.blockedEdges()) found |= (a == door_node || b == door_node);
  for (const auto& [a, b] : tsp.lengthenedEdges()) found |= (a == door_node || b == door_node);
  EXPECT_TRUE(found);
}

TEST(Simulator, DeterministicAndValidatesStart) {
  const FloorPlan plan = testPlan(6);
  const Eigen::Vector2d start = plan.rooms.back().anchor();
  TourGuided a(graphFromFloorPlan(plan), {}), b(graphFromFloorPlan(plan), {});
  const SimulationSummary ra = simulateExploration(plan.map, start, a, fastOptions());
  const SimulationSummary rb = simulateExploration(plan.map, start, b, fastOptions());
  EXPECT_EQ(ra.travelled_m, rb.travelled_m);
  EXPECT_EQ(ra.trajectory.size(), rb.trajectory.size());
  EXPECT_EQ(ra.decisions, rb.decisions);
  GreedyFrontier greedy;
  EXPECT_THROW(simulateExploration(plan.map, {-100.0, 0.0}, greedy, fastOptions()), InputError);
  EXPECT_THROW(simulateExploration(plan.map, plan.map.cellToWorld({0, 0}), greedy, fastOptions()), InputError);
  SimulatorOptions bad = fastOptions();
  bad.speed_mps = 0.0;
  EXPECT_THROW(simulateExploration(plan.map, start, greedy, bad), InputError);
}

}  // namespace
}  // namespace hnav::explore

namespace hnav::explore {
namespace {

TEST(Simulator, FrontiersReachedThroughObservedSpaceComeFirst) {
  // Rooms A (x 5..44) and B (x 50..94) of a 100 × 120 cell map, split by a wall (x 45..49) that ends at y = 100,
  // where they meet. Scans from a point in A (the robot) and one in B, both with a 1.5 m range, leave the meeting
  // area unknown: B's frontiers are reachable only across unknown space, A's through observed space.
  MapMetadata md;
  md.resolution = 0.05;
  OccupancyGrid truth(100, 120, md, OccupancyGrid::kOccupied);
  for (int y = 5; y < 115; ++y) {
    for (int x = 5; x < 95; ++x) {
      if (x < 45 || x > 49 || y >= 100) truth.cells()(x, y) = OccupancyGrid::kFree;
    }
  }
  const GridMask walls = truth.obstacleMask();
  LogOddsMap map(truth);
  const Cell robot{20, 30};
  LaserOptions laser;
  laser.max_range_m = 1.5;
  std::vector<Cell> occupied;
  map.integrateScan(walls, truth.cellToWorld(robot), laser, &occupied);
  map.integrateScan(walls, truth.cellToWorld({70, 30}), laser, &occupied);
  RobotPlanner planner(truth.width(), truth.height(), md.resolution, 3);
  for (const Cell& c : occupied) planner.block(c);
  const GreedyFrontier greedy;
  const GridMask blacklist(truth.width(), truth.height(), 0);
  auto inB = [](const Frontier& f) { return f.goal.x >= 50; };
  const std::vector<Frontier> all = reachableFrontiers(map, greedy, planner, robot, blacklist, 1, -1);
  ASSERT_TRUE(std::any_of(all.begin(), all.end(), inB));  // without the preference both rooms compete
  ASSERT_FALSE(std::all_of(all.begin(), all.end(), inB));
  const std::vector<Frontier> observed = reachableFrontiers(map, greedy, planner, robot, blacklist, 1, 3);
  ASSERT_FALSE(observed.empty());
  EXPECT_FALSE(std::any_of(observed.begin(), observed.end(), inB));
  // Once A has no frontier left (blacklisted here), B's are offered again: no run stops early.
  GridMask done(truth.width(), truth.height(), 0);
  for (const Frontier& f : observed) {
    for (const Cell& c : f.cells) done[c] = 1;
  }
  const std::vector<Frontier> rest = reachableFrontiers(map, greedy, planner, robot, done, 1, 3);
  ASSERT_FALSE(rest.empty());
  EXPECT_TRUE(std::all_of(rest.begin(), rest.end(), inB));
}

TEST(Simulator, ProgressTimeoutAndObservedShareAreValidated) {
  SimulatorOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why));
  EXPECT_EQ(o.observedMaxUnknownCells(9), 3);  // a third of a 3 × 3 coarse cell
  o.progress_timeout_s = -1.0;
  EXPECT_FALSE(o.isValid(&why));
  o.progress_timeout_s = 0.0;  // off
  o.observed_max_unknown_share = 1.5;
  EXPECT_FALSE(o.isValid(&why));
  o.observed_max_unknown_share = -1.0;  // off
  EXPECT_TRUE(o.isValid(&why));
  EXPECT_EQ(o.observedMaxUnknownCells(9), -1);
}

}  // namespace
}  // namespace hnav::explore

namespace hnav::explore {
namespace {

// String pulling: on an open grid the driven length is the straight line, never more than the grid path, and no
// driven cell is one the clear-test refuses (a wall in the way keeps the path around it).
TEST(PathSmoothing, StraightWhereClearAndNeverThroughWalls) {
  std::vector<Cell> grid_path;
  Cell c{2, 3};
  grid_path.push_back(c);
  const Cell goal{102, 40};
  while (!(c == goal)) {  // an 8-connected path: diagonal first, then straight (the octile zigzag)
    c.x += c.x < goal.x ? 1 : 0;
    c.y += c.y < goal.y ? 1 : 0;
    grid_path.push_back(c);
  }
  const double grid_length = gridDrivePath(grid_path).lengthCells();
  const DrivePath open = smoothPath(grid_path, [](Cell) { return true; }, 100000);
  EXPECT_NEAR(open.lengthCells(), std::hypot(100.0, 37.0), 1e-6);
  EXPECT_LT(open.lengthCells(), grid_length - 8.0);
  EXPECT_EQ(open.cells.back(), goal);
  for (std::size_t i = 1; i < open.cells.size(); ++i) {  // 8-connected steps
    EXPECT_LE(std::abs(open.cells[i].x - open.cells[i - 1].x), 1);
    EXPECT_LE(std::abs(open.cells[i].y - open.cells[i - 1].y), 1);
  }
  // A wall across the straight line (cells with x = 60 and y < 30) is not cut through; the grid path passes it
  // above (its diagonal part reaches y = 37 by x = 39).
  auto clear = [](Cell q) { return !(q.x == 60 && q.y < 30); };
  const DrivePath walled = smoothPath(grid_path, clear, 100000);
  for (const Cell& q : walled.cells) EXPECT_TRUE(clear(q)) << q.x << "," << q.y;
  EXPECT_LE(walled.lengthCells(), grid_length + 1e-9);
  EXPECT_GE(walled.lengthCells(), open.lengthCells() - 1e-9);
  // The budget stops the work early; the lookahead bounds each straight line.
  EXPECT_LT(smoothPath(grid_path, clear, 100000, 5.0).cells.size(), walled.cells.size());
  const double windowed = smoothPath(grid_path, [](Cell) { return true; }, 50).lengthCells();
  EXPECT_GT(windowed, open.lengthCells() + 1.0);
  EXPECT_LT(windowed, grid_length - 1.0);
}

// The odometer counts the string-pulled length: with smoothing, less than the trajectory's cells taken as grid
// steps (1 or √2 cells); without, exactly that. Every driven cell is free in the ground truth.
TEST(PathSmoothing, SimulatorOdometerCountsTheSmoothedPath) {
  OccupancyGrid truth(300, 300, MapMetadata{}, OccupancyGrid::kOccupied);  // a 14 × 14 m hall with a pillar
  for (int y = 10; y < 290; ++y) {
    for (int x = 10; x < 290; ++x) truth.cells()(x, y) = (x / 40 == 3 && y / 40 == 3) ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  }
  SimulatorOptions o;
  o.return_to_start = true;
  GreedyFrontier greedy;
  const SimulationSummary smooth = simulateExploration(truth, truth.cellToWorld({20, 20}), greedy, o);
  o.smoothing_lookahead_m = 0.0;
  const SimulationSummary grid = simulateExploration(truth, truth.cellToWorld({20, 20}), greedy, o);
  ASSERT_TRUE(smooth.success && grid.success);
  auto grid_steps_m = [&](const SimulationSummary& s) {
    std::vector<Cell> cells;
    for (const Eigen::Vector2d& p : s.trajectory) cells.push_back(*truth.worldToCell(p));
    return gridDrivePath(cells).lengthCells() * truth.resolution();
  };
  EXPECT_LT(smooth.travelled_m, grid_steps_m(smooth) - 0.5);
  EXPECT_NEAR(grid.travelled_m, grid_steps_m(grid), 1e-6);
  for (const Eigen::Vector2d& p : smooth.trajectory) EXPECT_TRUE(truth.isFree(*truth.worldToCell(p)));
  SimulatorOptions bad;
  bad.smoothing_lookahead_m = -1.0;
  EXPECT_FALSE(bad.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::explore
