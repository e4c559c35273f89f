// Re-anchoring sketched nodes (TourGuidedOptions::anchor_radius_m): a node drawn in the next room moves back to
// where its lines are walkable as drawn, and nodes whose lines hold stay where they are.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hnav/explore/node_anchor.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {
namespace {

constexpr double kCellM = 0.15;

// 120 × 60 cells of 0.15 m: a corridor below y = 30, rooms A (x < 60) and B (x > 60) above it, divided by a wall
// at x = 60. A's door is at x 52–56, B's at x 105–109, so from just inside B to the front of A's door is some
// 14 m, against 2.4 m straight through the dividing wall.
GridMask twoRooms(bool walls_seen) {
  GridMask open(120, 60, 1);
  if (!walls_seen) return open;
  for (int x = 0; x < 120; ++x) {
    if ((x < 52 || x > 56) && (x < 105 || x > 109)) open(x, 30) = 0;
  }
  for (int y = 30; y < 60; ++y) open(60, y) = 0;
  return open;
}

// Node 0: room A's node, drawn 3 cells inside room B; node 1: the corridor node in front of A's door; nodes 2
// and 3: corridor nodes to either side. Lines 0–1, 1–2, 1–3 with their drawn (Euclidean) lengths.
struct Sketch {
  std::vector<Cell> cells{{63, 38}, {54, 25}, {34, 25}, {74, 25}};
  std::vector<GraphEdge> edges;
  Sketch() {
    for (const auto& [a, b] : {std::pair{0, 1}, std::pair{1, 2}, std::pair{1, 3}}) {
      const double dx = cells[a].x - cells[b].x, dy = cells[a].y - cells[b].y;
      edges.push_back({a, b, std::hypot(dx, dy) * kCellM});
    }
  }
};

AnchorRule rule() { return AnchorRule{2.0, 2.0, 1.0, kCellM}; }

TEST(NodeAnchor, NodeDrawnInTheNextRoomMovesWhereItsLineHolds) {
  const Sketch s;
  const std::vector<Cell> out = anchorNodes(twoRooms(true), s.cells, s.cells, s.edges, rule());
  // Node 0 crosses the dividing wall into room A, the side its line to the door's node agrees with, and stays
  // within the radius of its drawn cell (nearest such cell: right behind the wall).
  EXPECT_LT(out[0].x, 60);
  EXPECT_GE(out[0].y, 31);
  EXPECT_LE(std::hypot(out[0].x - 63.0, out[0].y - 38.0) * kCellM, 2.0 + 1e-9);
  EXPECT_EQ(out[0].x, 59);
  // The corridor node has one contradicted line of three: it stays, as do the others.
  for (int v = 1; v < 4; ++v) EXPECT_EQ(out[v], s.cells[v]) << v;
}

TEST(NodeAnchor, NothingMovesWhileTheWallsAreUnseenOrOutOfReach) {
  const Sketch s;
  // Unknown space is traversable: every line holds as drawn.
  EXPECT_EQ(anchorNodes(twoRooms(false), s.cells, s.cells, s.edges, rule()), s.cells);
  // With a radius too small to cross the wall, no cell makes the line hold: node 0 stays put.
  AnchorRule small = rule();
  small.radius_m = 0.3;
  EXPECT_EQ(anchorNodes(twoRooms(true), s.cells, s.cells, s.edges, small), s.cells);
  // Off (radius 0).
  small.radius_m = 0.0;
  EXPECT_EQ(anchorNodes(twoRooms(true), s.cells, s.cells, s.edges, small), s.cells);
}

TEST(NodeAnchor, SearchesAroundTheDrawnCellNotTheCurrentOne) {
  const Sketch s;
  std::vector<Cell> current = s.cells;
  current[0] = {100, 50};  // the assigner moved it far off (e.g. out of a wall): still judged from its drawing
  const std::vector<Cell> out = anchorNodes(twoRooms(true), s.cells, current, s.edges, rule());
  EXPECT_EQ(out[0], (Cell{59, 38}));
}

// A corridor node drawn 3 cells inside room B breaks all three of its lines (to room A's node behind A's door
// and to two corridor nodes); the room node's one line fails only because of it. The corridor node moves back
// into the corridor, after which the room node's line holds and it stays.
TEST(NodeAnchor, TheMisplacedEndOfABrokenLineMovesNotTheOther) {
  const std::vector<Cell> cells{{57, 38}, {63, 33}, {34, 25}, {80, 25}};
  std::vector<GraphEdge> edges;
  for (const auto& [a, b] : {std::pair{1, 0}, std::pair{1, 2}, std::pair{1, 3}}) {
    edges.push_back({a, b, std::hypot(cells[a].x - cells[b].x, cells[a].y - cells[b].y) * kCellM});
  }
  const std::vector<Cell> out = anchorNodes(twoRooms(true), cells, cells, edges, rule());
  EXPECT_LT(out[1].y, 30);  // in the corridor
  EXPECT_EQ(out[1], (Cell{63, 29}));
  EXPECT_EQ(out[0], cells[0]);
  EXPECT_EQ(out[2], cells[2]);
  EXPECT_EQ(out[3], cells[3]);
}

TEST(NodeAnchor, RadiusIsAnOptionInRange) {
  TourGuidedOptions options;
  std::string why;
  EXPECT_EQ(options.anchor_radius_m, 0.0);
  options.anchor_radius_m = -0.5;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("anchor_radius_m"), std::string::npos);
  options.anchor_radius_m = 2.0;
  EXPECT_TRUE(options.isValid(&why));
}

}  // namespace
}  // namespace hnav::explore
