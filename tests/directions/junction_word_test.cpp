// A junction is called a junction (issue 16, session 17, second pass): "Take a right at the third crossing." reads
// to a stranger as counting the pedestrian crossings too. The renderer says junction / intersection / corner; the
// grounder reads each such sentence back as the instruction it was made from.

#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "hnav/directions/annotate.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

using test::atNextJunction;

// Whether `text` has the word "crossing" or "crossings" (any case).
bool junctionWordSaysCrossing(const std::string& text) {
  std::string low;
  for (const char c : text) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (std::size_t at = low.find("crossing"); at != std::string::npos; at = low.find("crossing", at + 1)) {
    const bool starts = at == 0 || !std::isalpha(static_cast<unsigned char>(low[at - 1]));
    std::size_t end = at + 8;
    if (end < low.size() && low[end] == 's') ++end;
    if (starts && (end == low.size() || !std::isalpha(static_cast<unsigned char>(low[end])))) return true;
  }
  return false;
}

// East along First Street, left into Main Street at y = 0, north past y = 100 and 200, right at y = 300 into
// Fourth Street, to the goal 100 m east: the turn at y = 300 said at the next junction (after two straight-ons),
// by counting (the third junction), after a counted straight-on (two junctions, then the next one) and at the
// cross street. Every template draw of 30 seeds: no "crossing", and the grounder reads the text back as the turns
// at the same decision points with the same anchors, but for a few draws of the count ("At the third junction,
// turn right." also reads as a straight-on to the street before it, then the next junction; main's "crossing" too).
TEST(JunctionWord, AJunctionIsNeverACrossingAndTheGrounderReadsItBack) {
  const WalkingMap map = test::mainStreetWithSideStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 300.0));
  ASSERT_EQ(route.points.size(), 6u);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  using T = TurnDirection;
  auto start = [](T turn) {
    Instruction in = atNextJunction(0, turn);
    in.start_frame = StartFrame::kCardinal;
    in.start_cardinal = 2;  // east
    return in;
  };
  auto counted = [](int from, int to, T turn) {
    Instruction in = atNextJunction(from, turn);
    in.to = to;
    in.anchor = Anchor::kCounter;
    in.counter = to - from;
    return in;
  };
  Instruction at_street = atNextJunction(3, T::kRight);
  at_street.anchor = Anchor::kCrossStreet;
  at_street.anchor_street = 4;  // Fourth Street
  const std::vector<std::vector<Instruction>> walks = {
      {start(T::kLeft), atNextJunction(1, T::kStraight), atNextJunction(2, T::kStraight),
       atNextJunction(3, T::kRight), test::toGoal(4)},
      {start(T::kLeft), counted(1, 4, T::kRight), test::toGoal(4)},
      {start(T::kLeft), counted(1, 3, T::kStraight), atNextJunction(3, T::kRight), test::toGoal(4)},
      {start(T::kLeft), atNextJunction(1, T::kStraight), atNextJunction(2, T::kStraight), at_street, test::toGoal(4)}};
  int read_back = 0, described = 0;
  for (const std::vector<Instruction>& ins : walks) {
    ASSERT_TRUE(followStrictly(map, route, ins).reached);
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      Description d;
      d.instructions = ins;
      renderDescription(map, route, d, seed);
      ++described;
      EXPECT_FALSE(junctionWordSaysCrossing(d.text())) << d.text();
      const Grounding g = groundText(map, mdp, d.text());
      bool same = g.actions.size() == ins.size();
      for (std::size_t k = 0; same && k < ins.size(); ++k) {
        const Instruction& got = mdp.actions()[g.actions[k]].instruction;
        same = got.to == ins[k].to && got.turn == ins[k].turn && got.anchor == ins[k].anchor;
      }
      read_back += same;
      if (!same && getenv("HNAV_DEBUG") != nullptr) std::printf("%s\n%s\n", d.text().c_str(), g.toJson(mdp).dump().c_str());
    }
  }
  // The check itself: it finds the word where a sentence says it.
  EXPECT_TRUE(junctionWordSaysCrossing("Take a right at the third crossing."));
  EXPECT_TRUE(junctionWordSaysCrossing("Continue straight ahead over two Crossings."));
  EXPECT_FALSE(junctionWordSaysCrossing("Cross the road at the junction."));
  EXPECT_GE(read_back, described * 85 / 100) << read_back << " of " << described;
}

}  // namespace
}  // namespace hnav::directions
