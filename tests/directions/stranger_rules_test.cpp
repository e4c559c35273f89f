// The stranger's rules read from the tuning texts (docs/benchmarks.md, issue 16), checked on the MDPs of tuning
// routes (seed 1 of `hnav directions follow`: map k with route seed 1 + k): no count of two or more over more than
// max_count_m, no cardinal turn after the first instruction, no count of junctions beside a way count, no street
// category said both as the anchor and as the way turned onto.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

// What the rules forbid, counted over one MDP's actions.
struct Broken {
  int long_counts = 0, cardinal_later = 0, double_counts = 0, category_twice = 0;
  int total() const { return long_counts + cardinal_later + double_counts + category_twice; }
};

Broken brokenRules(const InstructionMdp& mdp, const RecipientOptions& recipient) {
  Broken b;
  const Route& route = mdp.route();
  for (const MdpAction& a : mdp.actions()) {
    const Instruction& in = a.instruction;
    const bool counts = in.anchor == Anchor::kCounter || in.anchor == Anchor::kSideCounter;
    const double stretch = route.points[in.to].along_m - route.points[in.from].along_m;
    if (counts && in.counter >= 2 && stretch > recipient.max_count_m) ++b.long_counts;
    if (in.from > 0 && in.turn_frame == TurnFrame::kCardinal) ++b.cardinal_later;
    if ((counts || in.anchor == Anchor::kTimes) && in.ordinal != 0) ++b.double_counts;
    if (in.anchor == Anchor::kCrossCategory && in.category_out && in.anchor_category == in.out_category) {
      ++b.category_twice;
    }
  }
  return b;
}

TEST(StrangerRules, TuningRoutesOfferNoneOfTheHandReadStumbles) {
  HNAV_REQUIRE_DATA(monaco, "osm/monaco.osm.gz");
  HNAV_REQUIRE_DATA(berlin, "osm/berlin-siegessaeule.osm.gz");
  HNAV_REQUIRE_DATA(freiburg, "osm/freiburg-transit.osm.bz2");
  const std::vector<std::string> paths = {monaco, berlin, freiburg};
  int routes = 0, actions = 0;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const WalkingMap map = WalkingMap::load(paths[k]);
    for (const Route& route : randomRoutes(map, 12, 300.0, 2000.0, 1 + k)) {
      const InstructionMdp mdp = InstructionMdp::build(map, route);
      const Broken b = brokenRules(mdp, InstructionMdpOptions{}.recipient);
      EXPECT_EQ(b.total(), 0) << paths[k] << " route " << routes << ": counts over " << b.long_counts
                              << ", cardinal turns later " << b.cardinal_later << ", two counts " << b.double_counts
                              << ", category twice " << b.category_twice;
      ++routes;
      actions += mdp.numActions();
    }
  }
  EXPECT_EQ(routes, 36);
  EXPECT_GT(actions, 10000);
}

}  // namespace
}  // namespace hnav::directions
