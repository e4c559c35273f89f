// The rules that scale with the node noise the user declares (TourGuidedOptions::declared_noise_m): a line is
// only corrected when the map contradicts it by more than the declared noise explains, and a correction's
// re-plan must beat the current order by a margin that grows with it; with nothing declared both are off.

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "hnav/explore/strategy.hpp"
#include "ladder_fixture.hpp"

namespace hnav::explore {
namespace {

TEST(DeclaredNoise, MarginAndSlackGrowWithTheDeclaredNoiseOnly) {
  TourGuidedOptions o;
  o.replan_margin = 0.02;
  o.replan_margin_per_noise = 0.1;
  o.blocked_detour_slack_m = 1.0;
  o.detour_slack_per_noise = 2.0;
  EXPECT_DOUBLE_EQ(o.effectiveReplanMargin(), 0.02);  // nothing declared: the plain fields
  EXPECT_DOUBLE_EQ(o.effectiveDetourSlack(), 1.0);
  o.declared_noise_m = 1.5;
  EXPECT_DOUBLE_EQ(o.effectiveReplanMargin(), 0.17);
  EXPECT_DOUBLE_EQ(o.effectiveDetourSlack(), 4.0);
  o.declared_noise_m = 100.0;
  EXPECT_DOUBLE_EQ(o.effectiveReplanMargin(), 0.5);  // capped
  std::string why;
  o.replan_margin_per_noise = 1.5;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("replan_margin_per_noise"), std::string::npos) << why;
  o.replan_margin_per_noise = 0.1;
  o.declared_noise_m = -1.0;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("declared_noise_m"), std::string::npos) << why;
}

// The ladder (ladder_fixture.hpp). A wall along y = 3 from x = 1.5 to the map's edge makes rung 1–4 ≈ 8.6 m on
// the assignment grid (over the 7 m limit of 2 · 3 m + 1 m) and rung 2–5 ≈ 16.6 m. Returns the lengthened rungs
// and the re-plans (and how many of them kept the current order) after one check.
struct LadderCheck {
  std::vector<std::pair<int, int>> lengthened;
  std::vector<double> lengths_m;  // their corrected lengths
  int replans = 0, kept = 0;
};

LadderCheck checkLadder(const TourGuidedOptions& options) {
  const OccupancyGrid truth = fixture::ladderTruth();
  LogOddsMap map(truth);
  TourGuided guided(fixture::ladderGraph(), options);
  DecisionInput input{map, {1.0, 1.5}, {10, 15}, 0.0, 0.0, nullptr};
  guided.begin(input);
  fixture::ladderWall(map, 15, 120);
  input.time_s = options.blocked_check_period_s;
  guided.prepare(input);
  LadderCheck out;
  for (auto [a, b] : guided.lengthenedEdges()) {
    out.lengthened.emplace_back(std::min(a, b), std::max(a, b));
    for (const GraphEdge& e : guided.graph().edges()) {
      if (std::minmax(e.a, e.b) == std::minmax(a, b)) out.lengths_m.push_back(e.length_m);
    }
  }
  out.replans = guided.toJson().at("replans").get<int>();
  out.kept = guided.toJson().at("replans_kept_order").get<int>();
  return out;
}

TourGuidedOptions ladderOptions(double declared_m) {
  TourGuidedOptions o;
  o.map_metric = false;  // the sketch's edges, re-planned at once
  o.replan_margin = 0.0;  // no margin of its own: only the declared noise's
  o.detour_slack_per_noise = 2.0;
  o.replan_margin_per_noise = 0.5;
  o.declared_noise_m = declared_m;
  return o;
}

TEST(DeclaredNoise, ALineOffByWhatTheNoiseExplainsIsNotCorrected) {
  const LadderCheck plain = checkLadder(ladderOptions(0.0));
  ASSERT_EQ(plain.lengthened, (std::vector<std::pair<int, int>>{{1, 4}, {2, 5}}));
  EXPECT_NEAR(plain.lengths_m[0], 8.6, 0.2);  // a metre and a half over the 7 m limit
  EXPECT_GT(plain.lengths_m[1], 15.0);
  // 1 m declared: the limit is 9 m, so rung 1–4 stands as drawn; 2–5, 7.6 m over that, is still corrected.
  const LadderCheck noisy = checkLadder(ladderOptions(1.0));
  EXPECT_EQ(noisy.lengthened, (std::vector<std::pair<int, int>>{{2, 5}}));
}

TEST(DeclaredNoise, AReplanMustBeatTheCurrentOrderByTheNoiseMargin) {
  TourGuidedOptions o = ladderOptions(0.0);
  o.detour_slack_per_noise = 0.0;
  const LadderCheck plain = checkLadder(o);
  ASSERT_EQ(plain.replans, 1);
  EXPECT_EQ(plain.kept, 0);  // no margin: the new tour is taken
  o.declared_noise_m = 1.0;  // margin 0.5: no new tour is that much shorter here, the order goes on
  const LadderCheck noisy = checkLadder(o);
  ASSERT_EQ(noisy.replans, 1);
  EXPECT_EQ(noisy.kept, 1);
}

}  // namespace
}  // namespace hnav::explore
