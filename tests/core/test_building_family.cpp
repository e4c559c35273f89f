// The seeded building family: every kind builds, the same seed gives the same map, every room is reachable from
// the corridors through its doors, and corridors are marked.

#include <gtest/gtest.h>

#include <cmath>
#include <queue>

#include "hnav/core/building_family.hpp"
#include "hnav/core/error.hpp"
#include "options_check.hpp"

namespace hnav {
namespace {

// Free cells 4-connected to `from` (walls and unknown block).
Grid2D<std::uint8_t> floodFree(const OccupancyGrid& map, Cell from) {
  Grid2D<std::uint8_t> seen(map.width(), map.height(), 0);
  std::queue<Cell> queue;
  queue.push(from);
  seen[from] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop();
    for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
      const Cell n{c.x + d.x, c.y + d.y};
      if (map.inBounds(n) && !seen[n] && map.isFree(n)) seen[n] = 1, queue.push(n);
    }
  }
  return seen;
}

TEST(BuildingFamily, EveryKindIsConnectedAndHasCorridors) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    BuildingOptions o;
    o.seed = seed;
    o.kind = buildingKindOfSeed(seed);
    const FloorPlan plan = generateBuilding(o);
    int corridors = 0, rooms = 0;
    const FloorPlanRoom* corridor = nullptr;
    for (const FloorPlanRoom& r : plan.rooms) {
      corridors += r.corridor ? 1 : 0;
      rooms += r.corridor ? 0 : 1;
      if (r.corridor && corridor == nullptr) corridor = &r;
    }
    ASSERT_NE(corridor, nullptr) << toString(o.kind);
    EXPECT_GE(rooms, 8) << toString(o.kind);
    EXPECT_GE(plan.doors.size(), static_cast<std::size_t>(rooms)) << "every room has a door";
    const auto from = plan.map.worldToCell(corridor->bounds.center());
    ASSERT_TRUE(from && plan.map.isFree(*from));
    const Grid2D<std::uint8_t> reach = floodFree(plan.map, *from);
    for (const FloorPlanRoom& r : plan.rooms) {
      const auto c = plan.map.worldToCell(r.anchor());
      ASSERT_TRUE(c.has_value());
      EXPECT_TRUE(reach[*c]) << toString(o.kind) << " seed " << seed << ": " << r.name << " is not reachable";
    }
    const auto counts = plan.map.counts();
    EXPECT_GT(counts.occupied, 0u);
    EXPECT_GT(counts.unknown, 0u) << "unknown margin outside";
  }
  EXPECT_EQ(buildingKindOfSeed(1), BuildingKind::kCorridor);
  EXPECT_EQ(buildingKindOfSeed(2), BuildingKind::kRing);
  EXPECT_EQ(buildingKindOfSeed(3), BuildingKind::kHall);
  EXPECT_EQ(buildingKindOfSeed(4), BuildingKind::kWings);
}

bool sameMap(const OccupancyGrid& a, const OccupancyGrid& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (std::size_t i = 0; i < a.cells().size(); ++i) {
    if (a.cells()[i] != b.cells()[i]) return false;
  }
  return true;
}

TEST(BuildingFamily, SeededAndValidated) {
  BuildingOptions o;
  o.kind = BuildingKind::kRing;
  o.seed = 5;
  const FloorPlan a = generateBuilding(o), b = generateBuilding(o);
  EXPECT_TRUE(sameMap(a.map, b.map));
  o.seed = 6;
  const FloorPlan c = generateBuilding(o);
  EXPECT_FALSE(sameMap(a.map, c.map));
  EXPECT_EQ(parseBuildingKind("wings"), BuildingKind::kWings);
  EXPECT_THROW(parseBuildingKind("castle"), InputError);
  using hnav::testing::expectRejected;
  expectRejected<BuildingOptions>([](auto& x) { x.resolution = 0.5; }, "resolution");
  expectRejected<BuildingOptions>([](auto& x) { x.door_width_m = std::nan(""); }, "door_width_m");
  expectRejected<BuildingOptions>([](auto& x) { x.extra_door_probability = 2; }, "extra_door_probability");
  o.resolution = -1;
  EXPECT_THROW(generateBuilding(o), InputError);
}

}  // namespace
}  // namespace hnav
