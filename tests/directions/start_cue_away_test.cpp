// Start cues for ways that meet no named street ahead (issue 16, session 16): away from a named street seen behind
// along the start way, and a landmark in sight ahead or behind to one side — each executed by both followers, none
// offered where the stranger could not resolve it, and told the wrong way both followers miss the goal.

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"
#include "options_check.hpp"

namespace hnav::directions {
namespace {

// An unnamed park path runs north from (0, 0) to a T of two unnamed paths at (0, 100) (100 m west and east). With
// `road`, Park Road runs east–west through (0, 0) (200 m); with `road_ahead` too, Park Road also goes on north from
// the T (so it is in sight both ways). `landmarks`: the map's.
WalkingMap parkPath(bool road, bool road_ahead, std::vector<Landmark> landmarks = {}) {
  std::vector<Eigen::Vector2d> nodes = {{0.0, 0.0}, {0.0, 100.0}, {-100.0, 100.0}, {100.0, 100.0}};
  std::vector<StreetEdge> edges = {test::edge(0, 1, -1), test::edge(1, 2, -1), test::edge(1, 3, -1)};
  if (road) {
    nodes.insert(nodes.end(), {{-100.0, 0.0}, {100.0, 0.0}});
    edges.insert(edges.end(), {test::edge(0, 4, 0), test::edge(0, 5, 0)});
  }
  if (road_ahead) {
    nodes.push_back({0.0, 200.0});
    edges.push_back(test::edge(1, static_cast<int>(nodes.size()) - 1, 0));
  }
  for (StreetEdge& e : edges) {
    if (e.street < 0) e.category = StreetCategory::kFootway;
  }
  const std::vector<Street> streets = {{"Park Road", 300.0, StreetCategory::kResidential, 0.6}};
  return WalkingMap::fromParts(nodes, edges, streets, landmarks);
}

// From (0, 40) north along the path, right at the T, to (80, 100).
Route parkRoute(const WalkingMap& map) { return planRoute(map, Eigen::Vector2d(0.0, 40.0), Eigen::Vector2d(80.0, 100.0)); }

bool strictReaches(const WalkingMap& map, const Route& route, const std::vector<Instruction>& ins) {
  return followStrictly(map, route, ins).reached;
}

bool sharedReaches(const WalkingMap& map, const Route& route, const std::vector<Instruction>& ins) {
  return followDescription(map, route, ins).ok;
}

std::string firstSentence(const WalkingMap& map, const Route& route, const std::vector<Instruction>& ins) {
  Description d;
  d.instructions = ins;
  renderDescription(map, route, d, 3);
  return d.sentences.empty() ? "" : d.sentences[0];
}

Landmark fountainAt(Eigen::Vector2d at, double saliency = 0.8) {
  Landmark l;
  l.name = "Neptune Fountain";
  l.category = "amenity=fountain";
  l.position = at;
  l.saliency = saliency;
  return l;
}

TEST(StartCueAway, APathMeetingNoStreetAheadStartsAwayFromTheStreetBehind) {
  const WalkingMap map = parkPath(true, false);
  const Route route = parkRoute(map);
  ASSERT_EQ(route.points.size(), 3u);
  std::vector<Instruction> ins = test::northThenTurn(TurnDirection::kRight);
  EXPECT_EQ(startCrossStreetSide(map, route, 0), -1);  // seen 40 m behind, not ahead (the T hides nothing named)
  ASSERT_TRUE(giveStartByCue(map, route, ins));
  EXPECT_EQ(ins[0].start_cue, StartCue::kStreetBehind) << ins[0].toJson().dump();
  EXPECT_EQ(ins[0].start_side, StartSide::kBehind);
  EXPECT_EQ(ins[0].start_cue_street, 0);
  EXPECT_TRUE(strictReaches(map, route, ins));
  EXPECT_TRUE(sharedReaches(map, route, ins));
  const std::string s = firstSentence(map, route, ins);
  EXPECT_NE(s.find("away from Park Road"), std::string::npos) << s;
  // Told "towards Park Road" instead, both followers set off the wrong way.
  std::vector<Instruction> towards = ins;
  towards[0].start_side = StartSide::kAhead;
  EXPECT_FALSE(strictReaches(map, route, towards));
  EXPECT_FALSE(sharedReaches(map, route, towards));
}

TEST(StartCueAway, AStreetSeenBothWaysIsNoCue) {
  const WalkingMap map = parkPath(true, true);  // Park Road behind and at the T ahead
  const Route route = parkRoute(map);
  std::vector<Instruction> ins = test::northThenTurn(TurnDirection::kRight);
  EXPECT_EQ(startCrossStreetSide(map, route, 0), 0);
  EXPECT_FALSE(startCue(map, route, ins).has_value());
  ins[0].start_frame = StartFrame::kStreet;
  ins[0].start_cue_street = 0;
  ins[0].start_side = StartSide::kBehind;
  EXPECT_FALSE(strictReaches(map, route, ins));  // its own sight rule: in sight both ways
  EXPECT_FALSE(sharedReaches(map, route, ins));
}

// The fountain at `at` (start at (0, 40), heading north) gives the start cue `cue` with `side`, said with `phrase`;
// both followers set off by it, and told `wrong` instead neither gets there. The sentence names `side_word`.
void expectSideCue(Eigen::Vector2d at, StartCue cue, StartSide side, const std::string& phrase, StartSide wrong,
                   const std::string& side_word = "right") {
  const WalkingMap map = parkPath(false, false, {fountainAt(at)});
  const Route route = parkRoute(map);
  std::vector<Instruction> ins = test::northThenTurn(TurnDirection::kRight);
  ASSERT_TRUE(giveStartByCue(map, route, ins));
  EXPECT_EQ(ins[0].start_cue, cue) << ins[0].toJson().dump();
  EXPECT_EQ(ins[0].start_side, side);
  EXPECT_TRUE(strictReaches(map, route, ins));
  EXPECT_TRUE(sharedReaches(map, route, ins));
  const std::string s = firstSentence(map, route, ins);
  EXPECT_NE(s.find(phrase), std::string::npos) << s;
  EXPECT_NE(s.find(side_word), std::string::npos) << s;
  std::vector<Instruction> told = ins;
  told[0].start_side = wrong;
  EXPECT_FALSE(strictReaches(map, route, told));
  EXPECT_FALSE(sharedReaches(map, route, told));
}

TEST(StartCueAway, ALandmarkAheadToOneSideGivesTheDirection) {
  // The fountain at (50, 90) is 71 m off, 45° to the right of the heading; told it is on the left, the stranger
  // turns 90° off the path.
  expectSideCue({50.0, 90.0}, StartCue::kLandmarkAheadSide, StartSide::kAheadRight, "Neptune Fountain ahead",
                StartSide::kAheadLeft);
}

TEST(StartCueAway, ALandmarkBehindToOneSideGivesTheDirection) {
  // The fountain at (50, −10) is 71 m off, 135° to the right of the heading; told it is ahead on the right, the
  // stranger sets off south, the wrong way.
  expectSideCue({50.0, -10.0}, StartCue::kLandmarkBehindSide, StartSide::kBehindRight, "Neptune Fountain behind you",
                StartSide::kAheadRight);
}

TEST(StartCueAway, ALandmarkToTheLeftIsSaidOnTheLeftAndMissedWhenToldTheRight) {
  // The mirror images of the two tests above: 45° and 135° to the left of the heading.
  expectSideCue({-50.0, 90.0}, StartCue::kLandmarkAheadSide, StartSide::kAheadLeft, "Neptune Fountain ahead",
                StartSide::kAheadRight, "left");
  expectSideCue({-50.0, -10.0}, StartCue::kLandmarkBehindSide, StartSide::kBehindLeft, "Neptune Fountain behind you",
                StartSide::kBehindRight, "left");
}

TEST(StartCueAway, ALandmarkNearThePerpendicularOrOutOfItsOwnSightIsNoCue) {
  // 80° off the heading (60 m east, 10 m north): too close to across the path to tell the two ways apart.
  const WalkingMap across = parkPath(false, false, {fountainAt({60.0, 50.0})});
  EXPECT_FALSE(startCue(across, parkRoute(across), test::northThenTurn(TurnDirection::kRight)).has_value());
  // 45° off and 141 m away: in sight for a salient fountain (saliency 0.8: seen 168 m), not for a plain one
  // (0.3: seen 88 m; the map sets Landmark::visibility_m from the saliency).
  const WalkingMap seen = parkPath(false, false, {fountainAt({100.0, 140.0}, 0.8)});
  EXPECT_TRUE(startCue(seen, parkRoute(seen), test::northThenTurn(TurnDirection::kRight)).has_value());
  const WalkingMap hidden = parkPath(false, false, {fountainAt({100.0, 140.0}, 0.3)});
  const std::optional<Instruction> h = startCue(hidden, parkRoute(hidden), test::northThenTurn(TurnDirection::kRight));
  EXPECT_FALSE(h.has_value()) << h->toJson().dump();
  // A wider cone lets the first one through; a bad one is refused by its name.
  StartCueOptions wide;
  wide.ahead_side_max_deg = 75.0;
  const WalkingMap at70 = parkPath(false, false, {fountainAt({60.0, 62.0})});  // 70° off
  EXPECT_FALSE(startCue(at70, parkRoute(at70), test::northThenTurn(TurnDirection::kRight)).has_value());
  EXPECT_TRUE(startCue(at70, parkRoute(at70), test::northThenTurn(TurnDirection::kRight), {}, wide).has_value());
  hnav::testing::expectRejected<StartCueOptions>([](auto& o) { o.ahead_side_max_deg = 89.0; }, "ahead_side_max_deg");
}

}  // namespace
}  // namespace hnav::directions
