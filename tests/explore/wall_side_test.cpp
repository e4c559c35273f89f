// The wall-side rule (TourGuidedOptions::wall_side_radius_m): a hall's door node drawn just across the room's
// wall moves back to the hall side its lines come from; nodes whose lines arrive unobstructed, nodes with one
// line, and walls farther than the radius leave every node where it is.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hnav/explore/node_anchor.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {
namespace {

constexpr double kWallSideCellM = 0.15;

// 120 × 60 cells of 0.15 m, 1 = seen wall: a hall below y = 30 and a room above it, the wall at y = 30 with a
// door at x 52–56.
GridMask hallAndRoom(bool wall_seen) {
  GridMask blocked(120, 60, 0);
  for (int x = 0; wall_seen && x < 120; ++x) blocked(x, 30) = (x >= 52 && x <= 56) ? 0 : 1;
  return blocked;
}

// Node 0: the door node of the hall, drawn 3 cells into the room; nodes 1 and 2: its neighbours along the hall;
// node 3: the room's node; node 4: a second room node, its one line to node 1 crossing the wall 3 cells from it.
struct WallSideSketch {
  std::vector<Cell> cells{{70, 33}, {40, 25}, {100, 25}, {70, 45}, {44, 33}};
  std::vector<GraphEdge> edges{{0, 1, 4.8}, {0, 2, 4.8}, {0, 3, 1.8}, {1, 4, 1.4}};
};

TEST(WallSide, DoorNodeDrawnIntoTheRoomMovesToTheHallSide) {
  const WallSideSketch s;
  const std::vector<Cell> out = wallSideCells(hallAndRoom(true), s.cells, s.edges, 2.0, kWallSideCellM);
  // Two of its three lines reach it through the wall 1.75 m from it: it moves to the mean of the first hall
  // cells on them, right across the wall.
  EXPECT_EQ(out[0], (Cell{70, 29}));
  // The others stay: the hall nodes meet the wall far along their lines, the room nodes have one line each.
  for (int v = 1; v < 5; ++v) EXPECT_EQ(out[v], s.cells[v]) << v;
}

TEST(WallSide, NothingMovesWithoutASeenWallWithinTheRadius) {
  const WallSideSketch s;
  EXPECT_EQ(wallSideCells(hallAndRoom(false), s.cells, s.edges, 2.0, kWallSideCellM), s.cells);
  EXPECT_EQ(wallSideCells(hallAndRoom(true), s.cells, s.edges, 1.5, kWallSideCellM), s.cells);
  EXPECT_EQ(wallSideCells(hallAndRoom(true), s.cells, s.edges, 0.0, kWallSideCellM), s.cells);
}

TEST(WallSide, AWallThatGoesOnPastTheRadiusMovesNothing) {
  // The wall below the room is 11 cells thick (y 20–30, no door) and the hall nodes lie beyond it: both lines
  // enter it 0.7 m from node 0 but the wall goes on past the radius (2 m), so neither line lands.
  GridMask blocked(120, 60, 0);
  for (int y = 20; y <= 30; ++y) {
    for (int x = 0; x < 120; ++x) blocked(x, y) = 1;
  }
  const std::vector<Cell> cells{{70, 33}, {40, 10}, {100, 10}, {70, 45}};
  const std::vector<GraphEdge> edges{{0, 1, 5.7}, {0, 2, 5.7}, {0, 3, 1.8}};
  EXPECT_EQ(wallSideCells(blocked, cells, edges, 2.0, kWallSideCellM), cells);
  // With a thin wall (y = 30 only) the same lines land just past it and the node moves across.
  GridMask thin(120, 60, 0);
  for (int x = 0; x < 120; ++x) thin(x, 30) = 1;
  EXPECT_NE(wallSideCells(thin, cells, edges, 2.0, kWallSideCellM)[0], cells[0]);
}

TEST(WallSide, RadiusIsAnOptionThatAddsTheDeclaredNoise) {
  TourGuidedOptions options;
  std::string why;
  EXPECT_EQ(options.wall_side_radius_m, 0.0);
  EXPECT_EQ(options.effectiveWallSideRadius(), 0.0);
  options.declared_noise_m = 1.0;
  EXPECT_EQ(options.effectiveWallSideRadius(), 0.0);  // off stays off whatever the noise
  options.wall_side_radius_m = 1.0;
  EXPECT_DOUBLE_EQ(options.effectiveWallSideRadius(), 2.0);
  options.wall_side_radius_m = -0.5;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("wall_side_radius_m"), std::string::npos);
}

}  // namespace
}  // namespace hnav::explore
