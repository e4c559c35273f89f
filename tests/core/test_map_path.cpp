// Robot paths on occupancy grids: inflation by the robot radius, A* lengths, bad ends, and the Intel map.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/core/map_path.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

OccupancyGrid corridorMap() {
  // 40 x 20 cells at 0.1 m, walls on the border and a wall at x = 20 with a 6-cell gap at the top.
  MapMetadata meta;
  meta.resolution = 0.1;
  OccupancyGrid grid(40, 20, meta, OccupancyGrid::kFree);
  for (int x = 0; x < 40; ++x) grid.cells()(x, 0) = grid.cells()(x, 19) = OccupancyGrid::kOccupied;
  for (int y = 0; y < 20; ++y) grid.cells()(0, y) = grid.cells()(39, y) = OccupancyGrid::kOccupied;
  for (int y = 0; y < 12; ++y) grid.cells()(20, y) = OccupancyGrid::kOccupied;
  return grid;
}

TEST(MapPath, DetoursThroughTheGapAndRespectsTheRadius) {
  const OccupancyGrid grid = corridorMap();
  MapPathOptions options;
  options.robot_radius_m = 0.15;
  const MapPathPlanner planner(grid, options);
  const auto path = planner.plan({0.55, 0.35}, {3.45, 0.35});
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(path->length_m, path->straight_line_m + 0.5);  // must go up to the gap and back
  double highest = 0.0;
  for (const auto& p : path->waypoints) {
    highest = std::max(highest, p.y());
    const Cell c = *grid.worldToCell(p);
    EXPECT_GT(planner.clearance()[c], 0.15f);
  }
  EXPECT_GT(highest, 1.2);  // through the gap above the wall's end at y = 1.2 m
  // The same map with a robot too wide for the 0.7 m gap (clearance 0.4 m at its centre): no path.
  options.robot_radius_m = 0.45;
  const MapPathPlanner wide(grid, options);
  EXPECT_THROW(wide.plan({0.55, 0.35}, {3.45, 0.35}), InputError);  // the ends themselves are too tight
  EXPECT_FALSE(wide.plan({1.0, 1.0}, {3.0, 1.0}).has_value());
}

TEST(MapPath, RejectsEndsOutsideOrInObstacles) {
  const OccupancyGrid grid = corridorMap();
  const MapPathPlanner planner(grid, MapPathOptions{});
  EXPECT_THROW(planner.plan({-1.0, 0.5}, {1.0, 0.5}), InputError);
  EXPECT_THROW(planner.plan({1.0, 0.5}, {2.05, 0.5}), InputError);  // on the wall
  EXPECT_THROW(planner.plan({std::nan(""), 0.5}, {1.0, 0.5}), InputError);
  MapPathOptions bad;
  bad.robot_radius_m = -1.0;
  EXPECT_THROW(MapPathPlanner(grid, bad), hnav::InputError);
}

TEST(MapPath, FloorPlanRoomsAreAllConnected) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    FloorPlanOptions options;
    options.seed = seed;
    const FloorPlan plan = generateFloorPlan(options);
    ASSERT_GE(plan.rooms.size(), 4u);
    ASSERT_GE(plan.doors.size(), plan.rooms.size() - 1);
    const MapPathPlanner planner(plan.map, MapPathOptions{});
    for (std::size_t i = 1; i < plan.rooms.size(); ++i) {
      // Room centres may hold furniture; anchors never do.
      EXPECT_TRUE(planner.plan(plan.rooms[0].anchor(), plan.rooms[i].anchor()).has_value())
          << "seed " << seed << " room " << i;
    }
  }
}

TEST(MapPath, FloorPlanIsDeterministic) {
  FloorPlanOptions options;
  options.seed = 42;
  const FloorPlan a = generateFloorPlan(options);
  const FloorPlan b = generateFloorPlan(options);
  EXPECT_EQ(a.map.cells().data(), b.map.cells().data());
  options.seed = 43;
  const FloorPlan c = generateFloorPlan(options);
  EXPECT_NE(a.map.cells().data(), c.map.cells().data());
  FloorPlanOptions bad;
  bad.resolution = 0.0;
  std::string error;
  EXPECT_FALSE(bad.isValid(&error));
  EXPECT_NE(error.find("resolution"), std::string::npos);
}

TEST(MapPath, IntelShortestPathIsFiniteAndNoShorterThanTheStraightLine) {
  HNAV_REQUIRE_DATA(yaml, "maps/intel.yaml");
  const OccupancyGrid grid = loadMap(yaml);
  const MapPathPlanner planner(grid, MapPathOptions{});
  // Two free cells far apart: the first and last configuration-space cells in scan order.
  const GridMask& space = planner.configurationSpace();
  std::optional<Cell> first, last;
  for (std::size_t i = 0; i < space.size(); ++i) {
    if (!space[i]) continue;
    if (!first) first = space.cellOf(i);
    last = space.cellOf(i);
  }
  ASSERT_TRUE(first && last);
  // Both must be in the same connected free region for a path: use the largest region's far ends instead.
  const Grid2D<double> reach = gridDijkstra(space, std::vector<Cell>{*first});
  Cell far = *first;
  for (std::size_t i = 0; i < reach.size(); ++i) {
    if (std::isfinite(reach[i]) && reach[i] > reach[far]) far = reach.cellOf(i);
  }
  const auto path = planner.plan(grid.cellToWorld(*first), grid.cellToWorld(far));
  ASSERT_TRUE(path.has_value());
  EXPECT_TRUE(std::isfinite(path->length_m));
  EXPECT_GE(path->length_m, path->straight_line_m);
  EXPECT_NEAR(path->length_m, reach[far] * grid.resolution(), 1e-9);  // A* = Dijkstra
  EXPECT_GT(path->length_m, 5.0);
}

}  // namespace
}  // namespace hnav
