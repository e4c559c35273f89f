// A stranger walking along a street on its sidewalk walks that street (RecipientOptions::sidewalk_offset_m), and
// crossing a street on a crossing is no junction (crossings_not_junctions) — in the route's decision points, the
// MDP's rules and the strict follower alike. With both off a sidewalk is an unnamed footway whose every footpath
// branch is a junction, and the middle of a crossed street is one too.

#include <vector>

#include <gtest/gtest.h>

#include "hnav/directions/follower.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

StreetEdge footway(int from, int to, FootwayKind kind = FootwayKind::kPlain) {
  StreetEdge e = test::edge(from, to, -1);
  e.category = StreetCategory::kFootway;
  e.footway = kind;
  return e;
}

// Main Street runs east along y = 0 through node 1. Its south sidewalk (footway=sidewalk, 6 m off) runs from
// x = −120 to 120 with a park path leaving south at x = −40 (node 4) and, at x = 0 (node 6), a path south and a
// crossing north over Main Street (nodes 6 → 1 → 7) to a path that meets an east–west path at node 8, 60 m north.
WalkingMap street(FootwayKind sidewalk = FootwayKind::kSidewalk) {
  std::vector<Eigen::Vector2d> nodes = {{-150.0, 0.0}, {0.0, 0.0},     {150.0, 0.0},  {-120.0, -6.0},
                                        {-40.0, -6.0}, {-40.0, -100.0}, {0.0, -6.0},  {0.0, 6.0},
                                        {0.0, 60.0},   {-80.0, 60.0},  {80.0, 60.0},  {0.0, 150.0},
                                        {120.0, -6.0}, {0.0, -80.0}};
  std::vector<StreetEdge> edges = {
      test::edge(0, 1, 0),   test::edge(1, 2, 0),   footway(3, 4, sidewalk), footway(4, 6, sidewalk),
      footway(6, 12, sidewalk), footway(4, 5),      footway(6, 1, FootwayKind::kCrossing),
      footway(1, 7, FootwayKind::kCrossing),        footway(7, 8),           footway(8, 9),
      footway(8, 10),        footway(8, 11),        footway(6, 13)};
  std::vector<Street> streets = {{"Main Street", 300.0, StreetCategory::kSecondary, 0.7}};
  edges[0].category = edges[1].category = StreetCategory::kSecondary;
  return WalkingMap::fromParts(nodes, edges, streets, {});
}

RecipientOptions oldRules() {
  RecipientOptions r;
  r.sidewalk_offset_m = 0.0;
  r.crossings_not_junctions = false;
  return r;
}

TEST(Sidewalks, ASidewalkIsTheStreetItRunsBeside) {
  const WalkingMap map = street();
  ASSERT_EQ(map.edges()[3].beside_street, 0);
  EXPECT_NEAR(map.edges()[3].beside_offset_m, 6.0, 0.5);
  EXPECT_EQ(map.edges()[5].beside_street, -1);  // the park path runs across, not beside
  EXPECT_EQ(map.edges()[6].beside_street, -1);  // so does the crossing
  const Route route = planRoute(map, Eigen::Vector2d(-110.0, -6.0), Eigen::Vector2d(110.0, -6.0));
  ASSERT_EQ(route.points.size(), 4u);  // start, node 4, node 6, goal
  for (const DecisionPoint& d : route.points) {
    EXPECT_EQ(d.street_in, 0);
    EXPECT_EQ(d.category_in, StreetCategory::kSecondary);
  }
  // The park path and the crossing leave the street: not junctions to someone walking along it.
  EXPECT_FALSE(perceivedJunction(map, 4, 2));
  EXPECT_FALSE(perceivedJunction(map, 6, 3));
  EXPECT_TRUE(perceivedJunction(map, 4, 2, 5, {}));  // unless the route takes one
  EXPECT_TRUE(perceivedJunction(map, 4, 2, -1, oldRules()));
  RouteOptions old_route;
  old_route.sidewalk_offset_m = 0.0;
  EXPECT_EQ(planRoute(map, Eigen::Vector2d(-110.0, -6.0), Eigen::Vector2d(110.0, -6.0), old_route).points[1].street_in,
            -1);
  // One sentence takes the stranger to the goal; every follower walks each such one.
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  int to_goal = 0;
  const auto [begin, end] = mdp.actionsFrom(0);
  for (int a = begin; a < end; ++a) {
    const Instruction& in = mdp.actions()[a].instruction;
    if (in.to != 3) continue;
    ++to_goal;
    const std::vector<Instruction> told = {in};
    const StrictFollowResult strict = followStrictly(map, route, told);
    EXPECT_TRUE(strict.reached) << strict.reason << " " << in.toJson().dump();
    EXPECT_TRUE(followDescription(map, route, told).ok) << in.toJson().dump();
  }
  EXPECT_GT(to_goal, 0);
  // An untagged footway 6 m off counts only within sidewalk_offset_m.
  const WalkingMap plain = street(FootwayKind::kPlain);
  EXPECT_EQ(perceivedStreet(plain, 3, 10.0), 0);
  EXPECT_EQ(perceivedStreet(plain, 3, 5.0), -1);
  EXPECT_EQ(perceivedStreet(map, 3, 5.0), 0);  // mapped as a sidewalk: at any offset within the link
}

// North from the path at node 13, over the crossing, left at the second junction (node 8) onto the west path.
std::vector<Instruction> leftAtSecond() {
  Instruction in;
  in.from = 0, in.to = 3;
  in.anchor = Anchor::kCounter;
  in.counter = 2;
  in.turn_frame = TurnFrame::kEgocentric;
  in.turn = TurnDirection::kLeft;
  in.start_frame = StartFrame::kCardinal, in.start_cardinal = 0;  // north
  return {in, test::toGoal(3)};
}

TEST(Sidewalks, TheMiddleOfACrossedStreetIsNoJunction) {
  const WalkingMap map = street();
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -70.0), Eigen::Vector2d(-70.0, 60.0));
  ASSERT_EQ(route.points.size(), 5u);  // start, node 6 (the sidewalk), node 1 (mid-street), node 8, goal
  ASSERT_EQ(route.points[2].node, 1);
  EXPECT_FALSE(perceivedJunction(map, 1, 6));
  EXPECT_TRUE(perceivedJunction(map, 1, 6, 1, {}));  // turning into Main Street there: a junction
  EXPECT_TRUE(perceivedJunction(map, 1, 6, -1, oldRules()));
  const std::vector<Instruction> told = leftAtSecond();
  const StrictFollowResult strict = followStrictly(map, route, told);
  EXPECT_TRUE(strict.reached) << strict.reason;
  EXPECT_TRUE(followDescription(map, route, told).ok);
  // Counting the middle of Main Street as a junction, the stranger turns left into Main Street there.
  EXPECT_FALSE(followStrictly(map, route, told, oldRules()).reached);
}

TEST(Sidewalks, OptionsAreValidated) {
  RecipientOptions r;
  r.sidewalk_offset_m = -1.0;
  EXPECT_FALSE(r.isValid(nullptr));
  r.sidewalk_offset_m = 25.0;
  EXPECT_FALSE(r.isValid(nullptr));
  RouteOptions o;
  o.sidewalk_offset_m = 21.0;
  EXPECT_FALSE(o.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::directions
