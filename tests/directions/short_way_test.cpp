// Short ways. One that hooks back to a junction beside the one it leaves (the Monaco failure of the tuning routes):
// its first metres point one way, the junction it leads to lies the other way. With RouteOptions /
// RecipientOptions::short_way_m the route's decision points and the strict follower both give it the direction of
// that junction, so "turn left" takes it; without the rule no instruction singles it out. One that comes back to
// the junction it leaves (a stub drawn there and back, the development-seed failure) is no way at all.

#include <gtest/gtest.h>

#include <cmath>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

StreetEdge way(int from, int to, std::vector<Eigen::Vector2d> polyline = {}) {
  StreetEdge e;
  e.from = from, e.to = to, e.street = -1;
  e.category = StreetCategory::kResidential;
  e.polyline = std::move(polyline);
  return e;
}

// Arriving westwards at junction A (node 1, the origin): a road on to the north-west (node 2), one south-west
// (node 3), and the route's way (edges 3 and 4): 5 m north-west to a bend (node 4), then hooking back round to
// junction J (node 5) 3.6 m south-east of A, 17 m of walking in all; from J a way south (node 6, the goal's) and
// one east (node 7).
WalkingMap hookBack() {
  std::vector<Eigen::Vector2d> nodes = {{150.0, 0.0}, {0.0, 0.0},  {-100.0, 110.0}, {-100.0, -100.0},
                                        {-3.0, 4.0},  {2.0, -3.0}, {2.0, -150.0},   {150.0, -3.0}};
  std::vector<StreetEdge> edges = {way(0, 1),
                                   way(1, 2),
                                   way(1, 3),
                                   way(1, 4),
                                   way(4, 5, {{-3.0, 4.0}, {-5.0, 1.0}, {-3.0, -2.0}, {2.0, -3.0}}),
                                   way(5, 6),
                                   way(5, 7)};
  return WalkingMap::fromParts(nodes, edges, {}, {});
}

TEST(ShortWay, HookBackPointsToTheJunctionItLeadsTo) {
  const WalkingMap map = hookBack();
  const double to_j = std::atan2(-3.0, 2.0), first_metres = std::atan2(4.0, -3.0);
  EXPECT_NEAR(wayHeadingFrom(map, 3, 1, 15.0, 20.0), to_j, 1e-9);
  // Longer than the threshold, or not hooking back: the heading of the edge itself.
  EXPECT_NEAR(wayHeadingFrom(map, 3, 1, 15.0, 10.0), first_metres, 1e-9);
  EXPECT_NEAR(wayHeadingFrom(map, 1, 1, 15.0, 20.0), edgeHeadingFrom(map, 1, 1), 1e-9);
  EXPECT_NEAR(wayHeadingFrom(map, 4, 5, 15.0, 20.0), edgeHeadingFrom(map, 4, 5), 1e-9);
  EXPECT_THROW(wayHeadingFrom(map, 4, 1, 15.0, 20.0), std::logic_error);
}

TEST(ShortWay, StrangerTakesTheHookWhenToldToTurnLeft) {
  const WalkingMap map = hookBack();
  const Eigen::Vector2d start(100.0, 0.0), goal(2.0, -100.0);
  const Route route = planRoute(map, start, goal);
  ASSERT_EQ(route.points.size(), 4u);  // start, A, J, goal
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(mdp.summary().fallback_actions, 0);
  const Description d = describeRoute(map, mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();

  // "Turn left" at A, then "bear right" at J: the stranger takes the hook only under the short-way rule.
  Instruction left;
  left.from = 0, left.to = 1, left.turn = TurnDirection::kLeft;
  left.start_frame = StartFrame::kCardinal, left.start_cardinal = 6;  // west
  Instruction right;
  right.from = 1, right.to = 2, right.turn = TurnDirection::kSlightRight;
  const std::vector<Instruction> told = {left, right, test::toGoal(2)};
  const StrictFollowResult ok = followStrictly(map, route, told);
  EXPECT_TRUE(ok.reached) << ok.reason;
  RecipientOptions off;
  off.short_way_m = 0.0;
  EXPECT_FALSE(followStrictly(map, route, told, off).reached);

  // Without the rule the route's decision point sees the hook as a slight right beside the road north-west, and
  // only an ambiguous fallback instruction leaves A.
  RouteOptions route_off;
  route_off.short_way_m = 0.0;
  InstructionMdpOptions mdp_off;
  mdp_off.recipient = off;
  const Route plain = planRoute(map, start, goal, route_off);
  EXPECT_GE(InstructionMdp::build(map, plain, mdp_off).summary().fallback_actions, 1);
}

// The development-seed Monaco failure: a footpath (street 0) arriving westwards at A (node 1, the origin) has a
// 4 m stub drawn there and back as two edges (A → B → A, B of degree 2) and goes on 18 m west to C (node 3),
// where a road (street 1) runs north and south. The stub leads nowhere: a stranger does not see A as a junction.
WalkingMap stubDrawnTwice() {
  std::vector<Eigen::Vector2d> nodes = {{150.0, 0.0}, {0.0, 0.0}, {-3.0, 3.0}, {-18.0, 0.0}, {-18.0, 100.0},
                                        {-18.0, -100.0}};
  std::vector<StreetEdge> edges = {way(0, 1), way(1, 2), way(2, 1), way(1, 3), way(3, 4), way(3, 5)};
  for (int e = 0; e < 4; ++e) edges[e].street = 0, edges[e].category = StreetCategory::kFootway;
  for (int e = 4; e < 6; ++e) edges[e].street = 1, edges[e].category = StreetCategory::kTertiary;
  std::vector<Street> streets(2);
  streets[0].name = "Passage Test";
  streets[1].name = "Avenue Test";
  return WalkingMap::fromParts(nodes, edges, streets, {});
}

TEST(ShortWay, LoopBackToTheJunctionIsNoWay) {
  const WalkingMap map = stubDrawnTwice();
  EXPECT_TRUE(shortLoop(map, 1, 1, 20.0));
  EXPECT_TRUE(shortLoop(map, 1, 2, 20.0));
  EXPECT_FALSE(shortLoop(map, 1, 1, 5.0));  // 8.5 m there and back
  EXPECT_FALSE(shortLoop(map, 1, 3, 20.0));
  EXPECT_FALSE(perceivedJunction(map, 1, 0));
  EXPECT_EQ(straightContinuation(map, 1, 0), 3);

  const Route route = planRoute(map, Eigen::Vector2d(100.0, 0.0), Eigen::Vector2d(-18.0, -60.0));
  ASSERT_EQ(route.points.size(), 4u);  // start, A, C, goal
  for (const Branch& b : route.points[1].branches) EXPECT_EQ(b.twin, !b.on_route) << "edge " << b.edge;
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(mdp.summary().fallback_actions, 0);
  for (const DirectionsModel& model : {DirectionsModel::turnByTurnBaseline(), DirectionsModel::landmarkTeacher()}) {
    const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, 1);
    EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
  }

  // "Turn left at the next junction" is C to the stranger; counting A (the rule off) it finds no way left there.
  Instruction left;
  left.from = 0, left.to = 2, left.abstraction = Abstraction::kChunked, left.turn = TurnDirection::kLeft;
  left.start_frame = StartFrame::kCardinal, left.start_cardinal = 6;  // west
  const std::vector<Instruction> told = {left, test::toGoal(2)};
  const StrictFollowResult ok = followStrictly(map, route, told);
  EXPECT_TRUE(ok.reached) << ok.reason;
  RecipientOptions off;
  off.short_way_m = 0.0;
  EXPECT_FALSE(followStrictly(map, route, told, off).reached);

  // A goal on the stub (a random route's end there) is moved to the nearest way a stranger can be sent along.
  const Route to_stub = planRoute(map, Eigen::Vector2d(100.0, 0.0), Eigen::Vector2d(-3.0, 3.0));
  EXPECT_LT((to_stub.goal - Eigen::Vector2d(-3.0, 0.0)).norm(), 1e-9);
  EXPECT_TRUE(to_stub.points.back().edge_in == 0 || to_stub.points.back().edge_in == 3);
  const InstructionMdp stub_mdp = InstructionMdp::build(map, to_stub);
  const Description d = describeRoute(map, stub_mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  EXPECT_TRUE(followStrictly(map, to_stub, d.instructions).reached) << d.text();
  RouteOptions keep_loops;
  keep_loops.short_way_m = 0.0;
  const Route onto_stub = planRoute(map, Eigen::Vector2d(100.0, 0.0), Eigen::Vector2d(-3.0, 3.0), keep_loops);
  EXPECT_LT((onto_stub.goal - map.nodes()[2]).norm(), 1e-9);
}

TEST(ShortWay, OptionIsValidated) {
  RecipientOptions r;
  r.short_way_m = -1.0;
  EXPECT_FALSE(r.isValid(nullptr));
  r.short_way_m = std::nan("");
  EXPECT_FALSE(r.isValid(nullptr));
  RouteOptions o;
  o.short_way_m = 200.0;
  EXPECT_FALSE(o.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::directions
