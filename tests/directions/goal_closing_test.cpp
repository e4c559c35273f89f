// The closing sentence places the goal (issue 16: "named when a landmark or a named building is within 30 m, else
// side and distance"): by its distance from where the closing starts once that is RecipientOptions::goal_distance_m
// or more, by its side where the goal lies off the street; the grounder reads that distance as the goal's ("about
// 50 m further on"), not as a distance anchor, and the text rules count a closing that does neither.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hnav/directions/annotate.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/recipient.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

constexpr const char* kNoDistance = "closing says no distance to a goal that far on";
constexpr const char* kNoSide = "closing says no side of a goal off the street";

// East along First Street, left into Main Street at y = 0, then the goal `goal_y` metres north on Main Street,
// `off_x` metres east of it (0: on the street).
struct NorthToGoal {
  WalkingMap map = test::mainStreetWithSideStreets();
  Route route;
  NorthToGoal(double goal_y, double off_x) { route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(off_x, goal_y)); }
  Description render(Anchor closing, std::uint64_t seed) const {
    Description d;
    d.instructions = {test::atNextJunction(0, TurnDirection::kLeft), test::toGoal(1)};
    d.instructions[0].start_frame = StartFrame::kCardinal;
    d.instructions[0].start_cardinal = 2;  // east
    d.instructions[1].anchor = closing;
    d.instructions[1].metric_m = 50.0;
    renderDescription(map, route, d, seed);
    return d;
  }
};

bool saysDistance(const std::string& s) { return s.find(" m ") != std::string::npos || s.find(" m.") != std::string::npos; }

TEST(GoalClosing, PlacesTheGoalByItsDistanceFromFortyMetresOn) {
  const NorthToGoal far(60.0, 0.0), near(30.0, 0.0);
  ASSERT_EQ(far.route.points.size(), 3u);
  ASSERT_EQ(near.route.points.size(), 3u);
  const InstructionMdp mdp = InstructionMdp::build(far.map, far.route);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Description d = far.render(Anchor::kGoal, seed);
    const std::string& closing = d.sentences.back();
    EXPECT_NE(closing.find("50 m further"), std::string::npos) << closing;
    EXPECT_EQ(checkTextRules(far.map, mdp, d).counts.count(kNoDistance), 0u) << d.text();
    // 30 m on: "just ahead", no distance.
    const std::string short_closing = near.render(Anchor::kGoal, seed).sentences.back();
    EXPECT_FALSE(saysDistance(short_closing)) << short_closing;
  }
  Description d = far.render(Anchor::kGoal, 1);
  d.sentences.back() = "Your destination is just ahead.";
  EXPECT_EQ(checkTextRules(far.map, mdp, d).counts[kNoDistance], 1);
  // The recipient's goal_distance_m decides: from 100 m on only, the 60 m closing is "just ahead".
  RecipientOptions later;
  later.goal_distance_m = 100.0;
  Description l = far.render(Anchor::kGoal, 1);
  renderDescription(far.map, far.route, l, 1, later);
  EXPECT_FALSE(saysDistance(l.sentences.back())) << l.sentences.back();
  EXPECT_EQ(checkTextRules(far.map, mdp, l, later.goal_landmark_m, later.goal_distance_m).counts.count(kNoDistance), 0u);
  const InstructionMdp near_mdp = InstructionMdp::build(near.map, near.route);
  Description n = near.render(Anchor::kGoal, 1);
  n.sentences.back() = "Your destination is just ahead.";
  EXPECT_EQ(checkTextRules(near.map, near_mdp, n).counts.count(kNoDistance), 0u);
}

TEST(GoalClosing, PlacesAGoalOffTheStreetByItsSide) {
  const NorthToGoal off(60.0, 12.0);  // east of Main Street: on the right, walking north
  ASSERT_GE(off.route.goal_snap_m, 3.0);
  const InstructionMdp mdp = InstructionMdp::build(off.map, off.route);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    for (const Anchor closing : {Anchor::kGoal, Anchor::kMetric}) {
      const Description d = off.render(closing, seed);
      EXPECT_NE(d.sentences.back().find("right"), std::string::npos) << d.sentences.back();
      EXPECT_EQ(d.sentences.back().find("left"), std::string::npos) << d.sentences.back();
      const auto counts = checkTextRules(off.map, mdp, d).counts;
      EXPECT_EQ(counts.count(kNoSide) + counts.count(kNoDistance), 0u) << d.text();
    }
  }
  Description d = off.render(Anchor::kMetric, 1);
  d.sentences.back() = "After 50 m you reach your destination.";
  EXPECT_EQ(checkTextRules(off.map, mdp, d).counts[kNoSide], 1);
}

// "About 50 m further on" in a sentence about the goal is the closing's own distance: the grounder takes the goal
// action (Anchor::kGoal), where "After 50 m you reach your destination" is the distance anchor; "further on" in a
// turn sentence stays a distance anchor.
TEST(GoalClosing, TheGrounderReadsTheDistanceFurtherOnAsTheGoals) {
  const NorthToGoal far(60.0, 0.0);
  const InstructionMdp mdp = InstructionMdp::build(far.map, far.route);
  auto lastAnchor = [&](const std::string& text) {
    const Grounding g = groundText(far.map, mdp, text);
    return g.actions.empty() ? Anchor::kNext : mdp.actions()[g.actions.back()].instruction.anchor;
  };
  EXPECT_EQ(lastAnchor("Head east. Turn left at the next junction. Your destination is about 50 m further on."), Anchor::kGoal);
  EXPECT_EQ(lastAnchor("Head east. Turn left at the next junction. About 50 m further on, you reach your destination."),
            Anchor::kGoal);
  EXPECT_EQ(lastAnchor("Head east. Turn left at the next junction. After 50 m you reach your destination."), Anchor::kMetric);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const std::string text = far.render(Anchor::kGoal, seed).text();
    EXPECT_EQ(lastAnchor(text), Anchor::kGoal) << text;
  }
  for (const auto& [text, to_goal] : std::vector<std::pair<std::string, bool>>{
           {"Your destination is about 50 m further on.", true},
           {"Walk about 50 m further: your destination is on your right.", true},
           {"Some 200 m further on, turn left.", false},
           {"Walk 200 m further, then turn left, and your destination is on your right.", false},
           {"Your destination is about 50 m ahead.", false}}) {
    int distances = 0;
    for (const Mention& m : analyseText(far.map, mdp, text).mentions) {
      if (m.kind == MentionKind::kDistance) {
        EXPECT_EQ(m.to_goal, to_goal) << text;
        ++distances;
      }
    }
    EXPECT_EQ(distances, 1) << text;
  }
}

TEST(GoalClosing, RejectsABadGoalDistance) {
  RecipientOptions o;
  std::string why;
  o.goal_distance_m = -1.0;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("goal_distance_m"), std::string::npos);
  o.goal_distance_m = std::nan("");
  why.clear();
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("goal_distance_m"), std::string::npos);
}

}  // namespace
}  // namespace hnav::directions
