// Start cues seen along the start street (issue 16, session 15): the street where a straight start street ends,
// a cross street further along it, a landmark at the first turn — each executed by both followers, none offered
// where the stranger could not resolve it; bad StartCueOptions are refused.

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"
#include "options_check.hpp"

namespace hnav::directions {
namespace {

// Long Street runs north from a dead end at (0, 0) to (0, 600) (through (`bend_x`, 300): 0 straight). With `end`,
// Cross Avenue meets it there (a T, 200 m east and west); else it ends in a dead end. With `mill`, Mill Lane crosses
// it at (0, 300) (straight streets only); an unnamed side street leaves it east at (0, 120), so the routes have a
// junction. `landmarks`: the map's.
WalkingMap longStreet(double bend_x, bool end, bool mill, std::vector<Landmark> landmarks = {}) {
  std::vector<Eigen::Vector2d> nodes = {{0.0, 0.0}, {0.0, 120.0}, {0.0, 600.0}, {80.0, 120.0}};
  std::vector<StreetEdge> edges = {test::edge(0, 1, 0), test::edge(1, 3, -1)};
  if (mill) {
    nodes.insert(nodes.end(), {{0.0, 300.0}, {-150.0, 300.0}, {150.0, 300.0}});
    edges.insert(edges.end(), {test::edge(1, 4, 0), test::edge(4, 2, 0), test::edge(4, 5, 2), test::edge(4, 6, 2)});
  } else {
    edges.push_back(test::edge(1, 2, 0, {{0.0, 120.0}, {bend_x, 300.0}, {0.0, 600.0}}));
  }
  if (end) {
    const int w = static_cast<int>(nodes.size());
    nodes.insert(nodes.end(), {{-200.0, 600.0}, {200.0, 600.0}});
    edges.insert(edges.end(), {test::edge(2, w, 1), test::edge(2, w + 1, 1)});
  }
  const std::vector<Street> streets = {{"Long Street", 600.0, StreetCategory::kResidential, 0.6},
                                       {"Cross Avenue", 400.0, StreetCategory::kResidential, 0.6},
                                       {"Mill Lane", 300.0, StreetCategory::kResidential, 0.5}};
  return WalkingMap::fromParts(nodes, edges, streets, landmarks);
}

// "Head north. Go straight on at the next junction." and the goal, 450 m north of the start at (0, 50).
std::vector<Instruction> northAlong() { return test::northThenTurn(TurnDirection::kStraight); }

Route northRoute(const WalkingMap& map) { return planRoute(map, Eigen::Vector2d(0.0, 50.0), Eigen::Vector2d(0.0, 500.0)); }

void expectBothFollow(const WalkingMap& map, const Route& route, const std::vector<Instruction>& ins,
                      const RecipientOptions& r = {}) {
  const StrictFollowResult s = followStrictly(map, route, ins, r);
  EXPECT_TRUE(s.reached) << s.toJson().dump();
  const FollowResult f = followDescription(map, route, ins, r);
  EXPECT_TRUE(f.ok) << f.reason;
}

TEST(StartCueSight, TheStreetWhereAStraightStartStreetEndsGivesTheDirection) {
  const WalkingMap map = longStreet(0.0, true, false);
  const Route route = northRoute(map);
  ASSERT_EQ(route.points.size(), 3u);
  std::vector<Instruction> ins = northAlong();
  ASSERT_TRUE(giveStartByCue(map, route, ins));
  EXPECT_EQ(ins[0].start_cue, StartCue::kStreetEnd);
  EXPECT_EQ(ins[0].start_cue_street, 1);
  EXPECT_EQ(startCrossStreetSide(map, route, 1), 1);  // 550 m ahead, seen along the straight street
  expectBothFollow(map, route, ins);
  Description d;
  d.instructions = ins;
  renderDescription(map, route, d, 2);
  EXPECT_NE(d.sentences[0].find("Cross Avenue"), std::string::npos) << d.sentences[0];
  EXPECT_NE(d.sentences[0].find("end"), std::string::npos) << d.sentences[0];
  // A recipient that sees only within visible_target_m gets no such cue, and cannot follow it.
  RecipientOptions near_sighted;
  near_sighted.street_sight_offset_m = 0.0;
  std::vector<Instruction> plain = northAlong();
  EXPECT_FALSE(startCue(map, route, plain, near_sighted).has_value());
  EXPECT_FALSE(followStrictly(map, route, ins, near_sighted).reached);
}

TEST(StartCueSight, ABentStreetHidesItsEnd) {
  const WalkingMap map = longStreet(40.0, true, false);  // 40 m out of line half-way: no line of sight
  const Route route = northRoute(map);
  std::vector<Instruction> ins = northAlong();
  EXPECT_FALSE(startCue(map, route, ins).has_value());
  EXPECT_EQ(startCrossStreetSide(map, route, 1), 0);
  // Told anyway, the strict follower (its own sight rule) cannot tell the way.
  ins[0].start_frame = StartFrame::kStreet;
  ins[0].start_cue_street = 1;
  ins[0].start_cue = StartCue::kStreetEnd;
  EXPECT_FALSE(followStrictly(map, route, ins).reached);
  // A slight bend (5 m) keeps it in sight.
  const WalkingMap slight = longStreet(5.0, true, false);
  const Route route2 = northRoute(slight);
  std::vector<Instruction> ins2 = northAlong();
  ASSERT_TRUE(giveStartByCue(slight, route2, ins2));
  EXPECT_EQ(ins2[0].start_cue, StartCue::kStreetEnd);
  expectBothFollow(slight, route2, ins2);
}

TEST(StartCueSight, ACrossStreetFurtherAlongTheRouteGivesTheDirection) {
  const WalkingMap map = longStreet(0.0, false, true);  // Mill Lane 250 m ahead, Long Street a dead end both ways
  const Route route = northRoute(map);
  std::vector<Instruction> ins = northAlong();
  ins[0].to = 2;  // "… go straight on through two junctions" to the goal stretch
  ins[0].anchor = Anchor::kCounter;
  ins[0].counter = 2;
  ins[1] = test::toGoal(2);
  ASSERT_EQ(route.points.size(), 4u);
  ASSERT_TRUE(giveStartByCue(map, route, ins));
  EXPECT_EQ(ins[0].start_cue, StartCue::kStreetFar);
  EXPECT_EQ(ins[0].start_cue_street, 2);
  expectBothFollow(map, route, ins);
  // Where the route leaves Long Street before Mill Lane (into the side street at (0, 120)), Mill Lane is no cue.
  const Route east = planRoute(map, Eigen::Vector2d(0.0, 50.0), Eigen::Vector2d(60.0, 120.0));
  std::vector<Instruction> turn = northAlong();
  turn[0].turn = TurnDirection::kRight;
  EXPECT_FALSE(startCue(map, east, turn).has_value());
}

TEST(StartCueSight, ALandmarkAtTheFirstTurnGivesTheDirection) {
  // Long Street with Mill Lane; a church 20 m east of the side-street junction at (0, 120): from the start at
  // (0, 90) 34 m away and 36° off the heading, outside the 20° cone of a landmark ahead, but at the first turn.
  Landmark church;
  church.name = "St. Anna";
  church.category = "amenity=place_of_worship";
  church.position = {20.0, 118.0};
  church.saliency = 0.8;
  church.visibility_m = 200.0;
  const WalkingMap map = longStreet(0.0, false, true, {church});
  const Route route = planRoute(map, Eigen::Vector2d(0.0, 90.0), Eigen::Vector2d(60.0, 120.0));
  ASSERT_EQ(route.points.size(), 3u);
  std::vector<Instruction> ins = northAlong();
  ins[0].turn = TurnDirection::kRight;
  ins[0].name_out = false;
  const std::optional<Instruction> cue = startCue(map, route, ins);
  ASSERT_TRUE(cue.has_value());
  EXPECT_EQ(cue->start_cue, StartCue::kTurnLandmark) << cue->toJson().dump();
  EXPECT_EQ(cue->start_landmark, 0);
  ins[0] = *cue;
  expectBothFollow(map, route, ins);
  // With no turn near it (the route goes straight on to Mill Lane), the church cues no turn: it is only the
  // landmark ahead to one side (session 16), and both followers set off by it.
  const Route north = planRoute(map, Eigen::Vector2d(0.0, 90.0), Eigen::Vector2d(0.0, 280.0));
  std::vector<Instruction> on = northAlong();
  const std::optional<Instruction> side = startCue(map, north, on);
  ASSERT_TRUE(side.has_value());
  EXPECT_EQ(side->start_cue, StartCue::kLandmarkAheadSide) << side->toJson().dump();
  on[0] = *side;
  expectBothFollow(map, north, on);
}

TEST(StartCueSight, BadStartCueOptionsAreRefusedWithTheirName) {
  using hnav::testing::expectRejected;
  expectRejected<StartCueOptions>([](auto& o) { o.beside_min_deg = 140.0; }, "beside_min_deg");
  expectRejected<StartCueOptions>([](auto& o) { o.landmark_cone_deg = -1.0; }, "landmark_cone_deg");
  expectRejected<StartCueOptions>([](auto& o) { o.min_saliency = 2.0; }, "min_saliency");
  expectRejected<StartCueOptions>([](auto& o) { o.sight_margin_m = std::numeric_limits<double>::quiet_NaN(); },
                                  "sight_margin_m");
  expectRejected<RecipientOptions>([](auto& o) { o.street_sight_offset_m = -1.0; }, "street_sight_offset_m");
  const WalkingMap map = longStreet(0.0, true, false);
  const Route route = northRoute(map);
  std::vector<Instruction> ins = northAlong();
  StartCueOptions bad;
  bad.turn_landmark_cone_deg = 100.0;
  EXPECT_THROW(giveStartByCue(map, route, ins, {}, bad), InputError);
}

}  // namespace
}  // namespace hnav::directions
