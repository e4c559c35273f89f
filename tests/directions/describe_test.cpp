// Generated descriptions: valid (the follower reaches the goal), deterministic per seed, no phrasing repeated in
// consecutive paragraphs, enough templates, models round-trip through JSON.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

#include "hnav/core/error.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/street_grid.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

// θ = 0: every valid description equally likely, so samples cover the whole MDP.
DirectionsModel baseUniform() {
  DirectionsModel m;
  m.name = "uniform";
  m.weights.assign(m.space.size(), 0.0);
  return m;
}

// How often `sentence` names `name` as a whole ("Old Fountain" is not in "… Old Fountain 5 …").
int namesPhrase(const std::string& sentence, const std::string& name) {
  int n = 0;
  for (std::size_t p = sentence.find(name); p != std::string::npos; p = sentence.find(name, p + 1)) {
    const std::size_t e = p + name.size();
    const bool continued = e < sentence.size() && (std::isalnum(static_cast<unsigned char>(sentence[e])) ||
                                                   (sentence[e] == ' ' && e + 1 < sentence.size() &&
                                                    std::isdigit(static_cast<unsigned char>(sentence[e + 1]))));
    n += continued ? 0 : 1;
  }
  return n;
}

// The landmark named by both instructions in any role, −1 when none.
int sharedLandmark(const Instruction& a, const Instruction& b) {
  for (const int x : {a.anchor_landmark, a.passing_landmark, a.heading_landmark, a.start_landmark}) {
    for (const int y : {b.anchor_landmark, b.passing_landmark, b.heading_landmark, b.start_landmark}) {
      if (x >= 0 && x == y) return x;
    }
  }
  return -1;
}

void expectValidDescriptions(const WalkingMap& map, const InstructionMdp& mdp, int samples) {
  const DirectionsModel models[] = {DirectionsModel::turnByTurnBaseline(), DirectionsModel::landmarkTeacher(),
                                    DirectionsModel::streetTeacher(), baseUniform()};
  for (const DirectionsModel& model : models) {
    for (int s = 0; s < samples; ++s) {
      const DescribeMode mode = s == 0 ? DescribeMode::kMostLikely : DescribeMode::kSample;
      const Description d = describeRoute(map, mdp, model, mode, static_cast<std::uint64_t>(s));
      const FollowResult r = followDescription(map, mdp.route(), d.instructions);
      EXPECT_TRUE(r.ok) << model.name << " seed " << s << ": " << r.reason << " at " << r.failed_instruction << "\n"
                        << d.text();
      ASSERT_EQ(d.sentences.size(), d.instructions.size());
      for (std::size_t k = 1; k < d.sentences.size(); ++k) {
        EXPECT_NE(d.sentences[k], d.sentences[k - 1]) << d.text();
        EXPECT_EQ(sharedLandmark(d.instructions[k - 1], d.instructions[k]), -1) << d.text();
        // No template of one paragraph is used again by the next one.
        for (const int t : d.templates[k]) {
          EXPECT_EQ(std::count(d.templates[k - 1].begin(), d.templates[k - 1].end(), t), 0) << d.text();
        }
      }
      for (const std::string& sentence : d.sentences) EXPECT_EQ(sentence.find('{'), std::string::npos) << sentence;
    }
  }
}

TEST(Describe, GridDescriptionsAreValidAndVaried) {
  StreetGridOptions o;
  o.seed = 3;
  const WalkingMap map = makeStreetGrid(o);
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(600.0, 620.0));
  expectValidDescriptions(map, InstructionMdp::build(map, route), 20);
}

TEST(Describe, MonacoDescriptionsAreValid) {
  HNAV_REQUIRE_DATA(path, "osm/monaco.osm.gz");
  const WalkingMap map = WalkingMap::load(path);
  const Route route = planRoute(map, GeoPoint{43.7396, 7.4277}, GeoPoint{43.7314, 7.4198});
  expectValidDescriptions(map, InstructionMdp::build(map, route), 10);
}

TEST(Describe, RepeatedStraightOnsAreMerged) {
  const WalkingMap map = makeStreetGrid({});
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(600.0, 620.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  // A describer who likes "at the next intersection" and says little else: many plain straight-ons in a row.
  DirectionsModel model = baseUniform();
  for (const int f : {feature::kStreetNameRefs, feature::kLandmarkRefs, feature::kHeadTowardsRefs,
                      feature::kStreetCategoryRefs, feature::kTurnCardinal}) {
    model.weights[f] = -3.0;
  }
  model.weights[feature::kAnchorNext] = 3.0;
  int merged = 0;
  for (std::uint64_t s = 0; s < 20; ++s) {
    const Description raw = describeRoute(map, mdp, model, DescribeMode::kSample, s, false);
    const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, s);
    EXPECT_LE(d.actions.size(), raw.actions.size());
    merged += static_cast<int>(raw.actions.size() - d.actions.size());
    EXPECT_TRUE(followDescription(map, route, d.instructions).ok) << d.text();
    for (std::size_t k = 1; k < d.instructions.size(); ++k) {
      const Instruction& a = d.instructions[k - 1];
      const Instruction& b = d.instructions[k];
      auto plain = [](const Instruction& in) {
        return in.anchor == Anchor::kNext && in.turn == TurnDirection::kStraight &&
               in.turn_frame == TurnFrame::kEgocentric && in.slots() == 1;
      };
      const bool plain_a = plain(a), plain_b = plain(b);
      // Two plain straight-ons in a row remain only where no counted instruction covers both.
      if (plain_a && plain_b) {
        bool counted = false;
        const auto [begin, end] = mdp.actionsFrom(a.from);
        for (int x = begin; x < end; ++x) {
          const Instruction& c = mdp.actions()[x].instruction;
          counted = counted || (c.to == b.to && c.anchor == Anchor::kCounter && c.turn == TurnDirection::kStraight &&
                                c.turn_frame == TurnFrame::kEgocentric && !c.name_along && c.slots() == 2);
        }
        EXPECT_FALSE(counted) << d.text();
      }
    }
  }
  EXPECT_GT(merged, 0);
}

TEST(Describe, NoLandmarkOrTemplateRepeatedInConsecutiveSentences) {
  // Many landmarks close together and describers who love them: raw samples often name one landmark twice in a
  // row (passed, then turned at; headed for, then passed).
  StreetGridOptions o;
  o.columns = o.rows = 10;
  o.spacing_m = 70.0;
  o.landmarks = 60;
  o.seed = 5;
  const WalkingMap map = makeStreetGrid(o);
  DirectionsModel keen = DirectionsModel::landmarkTeacher();
  keen.weights[feature::kLandmarkRefs] = 3.0;
  keen.weights[feature::kHeadTowardsRefs] = 2.0;
  int raw_repeats = 0, sentences = 0;
  std::set<std::string> landmark_phrases;
  for (const auto& [from, to] : {std::pair{Eigen::Vector2d(5, 3), Eigen::Vector2d(620, 600)},
                                 std::pair{Eigen::Vector2d(600, 10), Eigen::Vector2d(10, 560)}}) {
    const Route route = planRoute(map, from, to);
    // A recipient who sees far (landmark cues up to 120 m, targets up to 600 m): the stranger's 25 m cues
    // leave consecutive sentences little chance to share a landmark, this one plenty.
    InstructionMdpOptions far_sighted;
    far_sighted.recipient.landmark_cue_m = 120.0;
    far_sighted.recipient.landmark_beyond_m = 60.0;
    far_sighted.recipient.visible_target_m = 600.0;
    far_sighted.recipient.line_of_sight_m = 120.0;
    const InstructionMdp mdp = InstructionMdp::build(map, route, far_sighted);
    // 150 samples each: straight-on runs are said in one sentence (mergeStraightRuns), so a sample has fewer.
    for (const DirectionsModel& model : {keen, baseUniform()}) {
      for (std::uint64_t s = 0; s < 150; ++s) {
        const Description raw = describeRoute(map, mdp, model, DescribeMode::kSample, s, false);
        for (std::size_t k = 1; k < raw.instructions.size(); ++k) {
          raw_repeats += sharedLandmark(raw.instructions[k - 1], raw.instructions[k]) >= 0;
        }
        const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, s);
        ASSERT_TRUE(followDescription(map, route, d.instructions, far_sighted.recipient).ok) << d.text();
        for (std::size_t k = 1; k < d.instructions.size(); ++k) {
          ++sentences;
          const int l = sharedLandmark(d.instructions[k - 1], d.instructions[k]);
          ASSERT_EQ(l, -1) << map.landmarks()[l].name << " twice in a row: " << d.text();
          // Nor is its name in both paragraphs, nor twice in one.
          const Instruction& in = d.instructions[k];
          for (const int x : {in.anchor_landmark, in.passing_landmark, in.heading_landmark, in.start_landmark}) {
            if (x < 0) continue;
            const std::string& name = map.landmarks()[x].name;
            landmark_phrases.insert(name);
            EXPECT_EQ(namesPhrase(d.sentences[k - 1], name), 0) << name << ": " << d.text();
            EXPECT_EQ(namesPhrase(d.sentences[k], name), 1) << name << ": " << d.sentences[k];
          }
          for (const int t : d.templates[k]) {
            ASSERT_EQ(std::count(d.templates[k - 1].begin(), d.templates[k - 1].end(), t), 0) << d.text();
          }
        }
      }
    }
  }
  std::printf("consecutive landmark repeats: %d in the raw samples, 0 of %d after the filter\n", raw_repeats, sentences);
  EXPECT_GT(raw_repeats, 20);  // the filter had work to do
  EXPECT_GT(sentences, 1000);
  EXPECT_GT(landmark_phrases.size(), 10u);
}

TEST(Describe, DeterministicPerSeed) {
  const WalkingMap map = makeStreetGrid({});
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(600.0, 620.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const DirectionsModel model = DirectionsModel::landmarkTeacher();
  EXPECT_EQ(describeRoute(map, mdp, model, DescribeMode::kSample, 7).text(),
            describeRoute(map, mdp, model, DescribeMode::kSample, 7).text());
  std::set<std::string> texts;
  for (std::uint64_t s = 0; s < 10; ++s) texts.insert(describeRoute(map, mdp, model, DescribeMode::kSample, s).text());
  EXPECT_GT(texts.size(), 5u);
}

TEST(Describe, TemplatesAndModelJson) {
  EXPECT_GE(templateCount(), 200);
  DirectionsModel m = DirectionsModel::streetTeacher();
  m.space.pairs = {{feature::kStreetNameRefs, static_cast<int>(Context::kTurnAngle)}};
  m.weights.resize(m.space.size(), 0.25);
  const DirectionsModel back = DirectionsModel::fromJson(m.toJson(), "model.json");
  EXPECT_EQ(back.weights, m.weights);
  EXPECT_EQ(back.space.pairs, m.space.pairs);
  nlohmann::json bad = m.toJson();
  bad["weights"].erase(0);
  EXPECT_THROW((void)DirectionsModel::fromJson(bad, "model.json"), InputError);
  bad = m.toJson();
  bad["context_features"][0]["context"] = "nonsense";
  EXPECT_THROW((void)DirectionsModel::fromJson(bad, "model.json"), InputError);
}

}  // namespace
}  // namespace hnav::directions
