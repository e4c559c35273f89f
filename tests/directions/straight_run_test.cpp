// Runs of straight-ons along one street (issue 16, read as a judge reads them): "Go straight across the next
// intersection. Keep to Main Street. At the junction after that, go straight on again. …" is said as one
// instruction of the MDP ("Follow Main Street past the café as far as Fourth Street and turn right"), which the
// strict follower walks; the text rule counts what is left.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

// Main Street runs north from (0, −150) to (0, 450) through four junctions at y = 0, 100, 200, 300, each with a
// named side street east and west; a café stands beside it at (12, 150). The route turns right at y = 300 into
// Fourth Street.
WalkingMap mainStreet() {
  Landmark cafe;
  cafe.name = "Café Rosa";
  cafe.category = "amenity=cafe";
  cafe.position = {12.0, 150.0};
  cafe.saliency = 0.6;
  cafe.visibility_m = 40.0 + 160.0 * cafe.saliency;
  return test::mainStreetWithSideStreets({cafe});
}

Route mainStreetRoute(const WalkingMap& map) {
  return planRoute(map, Eigen::Vector2d(0.0, -100.0), Eigen::Vector2d(100.0, 300.0));
}

// The stepwise description: straight on at each of the first three junctions (the second naming the street
// followed, the third passing the café), then right at the fourth, then the goal.
std::vector<int> stepwise(const InstructionMdp& mdp) {
  auto straightNext = [](bool along, bool passing) {
    return [along, passing](const Instruction& in) {
      return in.to == in.from + 1 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kStraight &&
             in.name_along == along && (in.passing_landmark >= 0) == passing && !in.name_out && !in.category_out &&
             in.heading_landmark < 0;
    };
  };
  std::vector<int> actions = {test::findAction(mdp, 0, [](const Instruction& in) {
    return in.to == 1 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kStraight &&
           in.start_frame == StartFrame::kCardinal && in.passing_landmark < 0;
  })};
  actions.push_back(test::findAction(mdp, 1, straightNext(true, false)));
  actions.push_back(test::findAction(mdp, 2, straightNext(false, true)));
  actions.push_back(test::findAction(mdp, 3, [](const Instruction& in) {
    return in.to == 4 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kRight && !in.name_along &&
           in.passing_landmark < 0 && in.heading_landmark < 0;
  }));
  actions.push_back(test::findAction(mdp, 4, [](const Instruction& in) { return in.to == 5 && in.anchor == Anchor::kGoal; }));
  return actions;
}

TEST(StraightRun, ARunAndTheTurnAfterItBecomeOneInstructionThatNamesTheWay) {
  const WalkingMap map = mainStreet();
  const Route route = mainStreetRoute(map);
  ASSERT_EQ(route.points.size(), 6u);  // start, four junctions, goal
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const std::vector<int> steps = stepwise(mdp);
  for (const int a : steps) ASSERT_GE(a, 0);
  const DirectionsModel model = DirectionsModel::landmarkTeacher();
  const FeatureMdp fm = model.space.featureMdp(mdp);
  const std::vector<int> merged = mergeStraightRuns(mdp, fm, model.weights, steps);
  ASSERT_EQ(merged.size(), 2u);
  const Instruction& run = mdp.actions()[merged[0]].instruction;
  EXPECT_EQ(run.from, 0);
  EXPECT_EQ(run.to, 4);
  EXPECT_EQ(run.turn, TurnDirection::kRight);
  EXPECT_NE(run.start_frame, StartFrame::kNone);
  // It says what the walker checks the stretch by: the café passed, the street followed or the end by name.
  EXPECT_TRUE(run.passing_landmark >= 0 || run.anchor_landmark >= 0 || run.anchor == Anchor::kCrossStreet ||
              run.name_along);
  EXPECT_EQ(merged[1], steps[4]);
  std::vector<Instruction> told;
  for (const int a : merged) told.push_back(mdp.actions()[a].instruction);
  EXPECT_TRUE(followStrictly(map, route, told).reached) << followStrictly(map, route, told).toJson().dump();
  // A single straight-on is left alone, and so is a description without one.
  const std::vector<int> one = {steps[2], steps[3], steps[4]};
  EXPECT_EQ(mergeStraightRuns(mdp, fm, model.weights, one), one);
}

TEST(StraightRun, TheTextRuleCountsARunAlongOneStreetOneInstructionCovers) {
  const WalkingMap map = mainStreet();
  const Route route = mainStreetRoute(map);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const std::vector<int> steps = stepwise(mdp);
  for (const int a : steps) ASSERT_GE(a, 0);
  const char* rule = "straight-on run along one street said in steps";
  auto violations = [&](const std::vector<int>& actions) {
    Description d;
    d.actions = actions;
    for (const int a : actions) d.instructions.push_back(mdp.actions()[a].instruction);
    renderDescription(map, route, d, 7);
    const TextRuleViolations v = checkTextRules(map, mdp, d);
    return v.counts.count(rule) > 0 ? v.counts.at(rule) : 0;
  };
  EXPECT_EQ(violations(steps), 2);  // the second and the third straight-on each follow one on Main Street
  const DirectionsModel model = DirectionsModel::landmarkTeacher();
  EXPECT_EQ(violations(mergeStraightRuns(mdp, model.space.featureMdp(mdp), model.weights, steps)), 0);
}

// A model that likes many short instructions: sampled descriptions of the route are full of straight-on runs
// unless describeRoute merges them; it does, and the stranger still arrives.
TEST(StraightRun, SampledDescriptionsHaveNoRunAlongOneStreet) {
  const WalkingMap map = mainStreet();
  const Route route = mainStreetRoute(map);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  DirectionsModel stepper = DirectionsModel::streetTeacher();
  stepper.weights[feature::kInstructions] = 3.0;
  stepper.weights[feature::kStreetNameRefs] = 2.0;
  int runs_drawn = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Description raw = describeRoute(map, mdp, stepper, DescribeMode::kSample, seed, false);
    for (std::size_t k = 1; k < raw.instructions.size(); ++k) {
      runs_drawn += isStraightOn(mdp, raw.instructions[k]) && isStraightOn(mdp, raw.instructions[k - 1]);
    }
    const Description d = describeRoute(map, mdp, stepper, DescribeMode::kSample, seed);
    const TextRuleViolations v = checkTextRules(map, mdp, d);
    EXPECT_EQ(v.counts.count("straight-on run along one street said in steps"), 0u) << d.text();
    EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
  }
  EXPECT_GT(runs_drawn, 5);  // the unfiltered samples have runs: the test exercises the filter
}

}  // namespace
}  // namespace hnav::directions
