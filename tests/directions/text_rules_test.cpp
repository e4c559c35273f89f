// The automatic text-rule check (text_rules.hpp) on a small named junction: a generated description passes, and
// each rule fires on a sentence that breaks it.

#include <gtest/gtest.h>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/text_rules.hpp"

namespace hnav::directions {
namespace {

// Main Street runs north through (0, 0); Oak Street leaves it there to the east. A bakery stands by the goal.
struct OakCorner {
  WalkingMap map;
  InstructionMdp mdp;
  OakCorner() : map(build()), mdp(InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(0.0, -200.0),
                                                                        Eigen::Vector2d(120.0, 0.0)))) {}
  static WalkingMap build() {
    std::vector<Eigen::Vector2d> nodes = {{0.0, -300.0}, {0.0, 0.0}, {0.0, 300.0}, {300.0, 0.0}};
    std::vector<Street> streets(2);
    streets[0].name = "Main Street";
    streets[1].name = "Oak Street";
    auto edge = [](int from, int to, int street) {
      StreetEdge e;
      e.from = from, e.to = to, e.street = street, e.category = StreetCategory::kResidential;
      return e;
    };
    Landmark bakery;
    bakery.name = "Corner Bakery";
    bakery.category = "shop=bakery";
    bakery.visibility_m = 120.0;
    bakery.position = {125.0, 8.0};
    bakery.saliency = 0.5;
    return WalkingMap::fromParts(nodes, {edge(0, 1, 0), edge(1, 2, 0), edge(1, 3, 1)}, streets, {bakery});
  }
};

TEST(TextRules, GeneratedDescriptionPassesAndEachRuleFires) {
  const OakCorner c;
  const Description d = describeRoute(c.map, c.mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  ASSERT_EQ(d.sentences.size(), d.instructions.size());
  ASSERT_GE(d.sentences.size(), 2u);
  const TextRuleViolations ok = checkTextRules(c.map, c.mdp, d);
  EXPECT_EQ(ok.total(), 0) << d.text() << ok.toJson().dump();

  auto broken = [&](std::size_t k, const std::string& sentence) {
    Description b = d;
    b.sentences[k] = sentence;
    return checkTextRules(c.map, c.mdp, b).counts;
  };
  const std::size_t last = d.sentences.size() - 1;
  EXPECT_EQ(broken(0, "Walk 230 m along Main Street and turn right.")["distance not rounded"], 1);
  EXPECT_EQ(broken(0, "Walk 250 m along Main Street and turn right.").count("distance not rounded"), 0u);
  EXPECT_EQ(broken(0, "Walk 350 m along Main Street and turn right.")["distance not rounded"], 1);
  // The first stretch is 200 m long: not "a little".
  EXPECT_EQ(broken(0, "Walk on a little and turn right.")["'a little' for 100 m or more"], 1);
  EXPECT_EQ(broken(last, "Go on until you reach your destination.")["closing sentence neither names nor places the goal"], 1);
  EXPECT_EQ(broken(last, "Your destination is by Corner Bakery.").count("closing sentence neither names nor places the goal"), 0u);
  Description twice = d;
  twice.sentences[0] = "Walk along Main Street and turn right.";
  twice.sentences[1] = "Leave Main Street behind; your destination is 100 m ahead on the left.";
  EXPECT_EQ(checkTextRules(c.map, c.mdp, twice).counts["street named in consecutive sentences"], 1);
}

}  // namespace
}  // namespace hnav::directions
