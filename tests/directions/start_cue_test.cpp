// Starts a stranger sets off by without a compass (issue 16: "a starting direction by a landmark or street,
// cardinal only as a fallback"): the compass start of a description is said by the start street towards the next
// named street ahead, a landmark beside or behind the start; both followers execute it; the text rule counts a
// compass start where such a cue existed.

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

// Main Street runs north from (0, −100) to (0, 300); Ring Road crosses it at y = 200 and, with `ring_behind`, at
// y = 0 too (east and west, 150 m each way). With `kiosk`, a kiosk stands 10 m west of (0, 100), where the routes
// start, heading north.
WalkingMap ringMap(bool ring_behind, bool kiosk) {
  std::vector<Eigen::Vector2d> nodes = {{0.0, -100.0}, {0.0, 300.0}, {0.0, 200.0}, {-150.0, 200.0}, {150.0, 200.0}};
  std::vector<StreetEdge> edges = {test::edge(2, 1, 0), test::edge(2, 3, 1), test::edge(2, 4, 1)};
  if (ring_behind) {
    nodes.insert(nodes.end(), {{0.0, 0.0}, {-150.0, 0.0}, {150.0, 0.0}});
    edges.insert(edges.end(), {test::edge(0, 5, 0), test::edge(5, 2, 0), test::edge(5, 6, 1), test::edge(5, 7, 1)});
  } else {
    edges.push_back(test::edge(0, 2, 0));
  }
  const std::vector<Street> streets = {{"Main Street", 400.0, StreetCategory::kResidential, 0.6},
                                       {"Ring Road", 600.0, StreetCategory::kResidential, 0.5}};
  std::vector<Landmark> landmarks;
  if (kiosk) {
    Landmark k;
    k.name = "Kiosk Nord";
    k.category = "shop=kiosk";
    k.position = {-10.0, 100.0};
    k.saliency = 0.5;
    k.visibility_m = 40.0 + 160.0 * k.saliency;
    landmarks.push_back(k);
  }
  return WalkingMap::fromParts(nodes, edges, streets, landmarks);
}

Route ringRoute(const WalkingMap& map) { return planRoute(map, Eigen::Vector2d(0.0, 100.0), Eigen::Vector2d(100.0, 200.0)); }

// "Head north. Turn right at the next junction." and the goal.
std::vector<Instruction> compassStart() { return test::northThenTurn(TurnDirection::kRight); }

TEST(StartCue, TheStartStreetTowardsTheNextNamedStreetAheadReplacesTheCompass) {
  const WalkingMap map = ringMap(false, true);
  const Route route = ringRoute(map);
  ASSERT_EQ(route.points.size(), 3u);
  std::vector<Instruction> ins = compassStart();
  ASSERT_TRUE(followStrictly(map, route, ins).reached);
  ASSERT_TRUE(giveStartByCue(map, route, ins));
  // The street cue is preferred to the kiosk beside the start.
  EXPECT_EQ(ins[0].start_frame, StartFrame::kStreet);
  EXPECT_EQ(ins[0].start_cue_street, 1);
  EXPECT_EQ(ins[0].start_street, 0);
  EXPECT_EQ(startCrossStreetSide(map, route, 1), 1);
  EXPECT_TRUE(followStrictly(map, route, ins).reached) << followStrictly(map, route, ins).toJson().dump();
  EXPECT_TRUE(followDescription(map, route, ins).ok);
  Description d;
  d.instructions = ins;
  renderDescription(map, route, d, 3);
  EXPECT_NE(d.sentences[0].find("Ring Road"), std::string::npos) << d.sentences[0];
  EXPECT_NE(d.sentences[0].find("Main Street"), std::string::npos) << d.sentences[0];
}

TEST(StartCue, AStreetMetBothWaysIsNoCueAndALandmarkBesideIsOne) {
  const WalkingMap map = ringMap(true, true);
  const Route route = ringRoute(map);
  ASSERT_EQ(route.points.size(), 3u);
  EXPECT_EQ(startCrossStreetSide(map, route, 1), 0);  // Ring Road 100 m ahead and 100 m behind
  std::vector<Instruction> ins = compassStart();
  ASSERT_TRUE(giveStartByCue(map, route, ins));
  EXPECT_EQ(ins[0].start_frame, StartFrame::kLandmark);
  EXPECT_EQ(ins[0].start_landmark, 0);
  EXPECT_EQ(ins[0].start_side, StartSide::kLeft);
  EXPECT_TRUE(followStrictly(map, route, ins).reached) << followStrictly(map, route, ins).toJson().dump();
  EXPECT_TRUE(followDescription(map, route, ins).ok);
  // Both followers take the side said: on the wrong side they set off south and miss the goal.
  std::vector<Instruction> wrong = ins;
  wrong[0].start_side = StartSide::kRight;
  EXPECT_FALSE(followStrictly(map, route, wrong).reached);
  EXPECT_FALSE(followDescription(map, route, wrong).ok);
  // Behind: "away from the kiosk" is no way along a north-south street for a kiosk to the west.
  wrong[0].start_side = StartSide::kBehind;
  EXPECT_FALSE(followStrictly(map, route, wrong).reached);
}

TEST(StartCue, ACompassStartStaysOnlyWhereNoCueExists) {
  const WalkingMap bare = ringMap(true, false);
  const Route route = ringRoute(bare);
  std::vector<Instruction> ins = compassStart();
  EXPECT_FALSE(startCue(bare, route, ins).has_value());
  EXPECT_FALSE(giveStartByCue(bare, route, ins));
  EXPECT_EQ(ins[0].start_frame, StartFrame::kCardinal);
  // A street cue named by the first two sentences anyway is not used ("towards Ring Road … onto Ring Road").
  const WalkingMap ahead = ringMap(false, false);
  const Route route2 = ringRoute(ahead);
  std::vector<Instruction> named = compassStart();
  named[0].name_out = true;
  named[0].out_street = 1;
  EXPECT_FALSE(startCue(ahead, route2, named).has_value());
}

TEST(StartCue, TheTextRuleCountsACompassStartWhereACueExisted) {
  const WalkingMap map = ringMap(false, true);
  const Route route = ringRoute(map);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const char* rule = "cardinal start where a street/landmark cue existed";
  auto count = [&](const std::vector<Instruction>& ins) {
    Description d;
    d.instructions = ins;
    renderDescription(map, route, d, 5);
    const TextRuleViolations v = checkTextRules(map, mdp, d);
    return v.counts.count(rule) > 0 ? v.counts.at(rule) : 0;
  };
  std::vector<Instruction> ins = compassStart();
  EXPECT_EQ(count(ins), 1);
  giveStartByCue(map, route, ins);
  EXPECT_EQ(count(ins), 0);
  // Where no cue exists, a compass start is no violation.
  const WalkingMap bare = ringMap(true, false);
  const Route route_bare = ringRoute(bare);
  const InstructionMdp mdp_bare = InstructionMdp::build(bare, route_bare);
  Description d;
  d.instructions = compassStart();
  renderDescription(bare, route_bare, d, 5);
  EXPECT_EQ(checkTextRules(bare, mdp_bare, d).counts.count(rule), 0u);
}

// Sampled descriptions: none starts by the compass where a cue exists, and the stranger arrives.
TEST(StartCue, SampledDescriptionsStartByTheCue) {
  for (const bool behind : {false, true}) {
    const WalkingMap map = ringMap(behind, true);
    const Route route = ringRoute(map);
    const InstructionMdp mdp = InstructionMdp::build(map, route);
    for (const DirectionsModel& model : {DirectionsModel::landmarkTeacher(), DirectionsModel::streetTeacher()}) {
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, seed);
        ASSERT_FALSE(d.instructions.empty());
        EXPECT_NE(d.instructions[0].start_frame, StartFrame::kCardinal) << d.text();
        EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("cardinal start where a street/landmark cue existed"), 0u);
        EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
      }
    }
  }
}

// describeRoute's start cues are those of the MDP's recipient (session 15): with a shorter sight or a nearer
// landmark distance than the defaults, every sampled description is still one that recipient follows — on main the
// cues used the default distances ("towards Ring Road" 100 m on for a stranger who sees 80 m; "with the kiosk on
// your left" 10 m away for one who starts by landmarks within 8 m), which that stranger cannot execute.
TEST(StartCue, DescriptionsStartByCuesTheirRecipientExecutes) {
  RecipientOptions short_sight;
  short_sight.visible_target_m = 80.0;
  RecipientOptions close_only;
  close_only.landmark_cue_m = 8.0;
  for (const auto& [behind, r] : {std::pair{false, short_sight}, std::pair{true, close_only}}) {
    const WalkingMap map = ringMap(behind, true);
    const Route route = ringRoute(map);
    InstructionMdpOptions mo;
    mo.recipient = r;
    const InstructionMdp mdp = InstructionMdp::build(map, route, mo);
    int cues = 0;
    for (const DirectionsModel& model : {DirectionsModel::landmarkTeacher(), DirectionsModel::streetTeacher()}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, seed);
        ASSERT_FALSE(d.instructions.empty());
        cues += d.instructions[0].start_frame != StartFrame::kCardinal ? 1 : 0;
        const StrictFollowResult s = followStrictly(map, route, d.instructions, r);
        EXPECT_TRUE(s.reached) << d.text() << "\n" << s.toJson().dump();
        EXPECT_TRUE(followDescription(map, route, d.instructions, r).ok) << d.text();
        EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("cardinal start where a street/landmark cue existed"), 0u);
      }
    }
    if (!behind) {
      EXPECT_GT(cues, 0);  // the kiosk beside is still a cue for the short-sighted stranger
    }
  }
}

}  // namespace
}  // namespace hnav::directions
