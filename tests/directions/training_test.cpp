// The training pipeline of `hnav directions learn/eval/sample`: features chosen and forced, weights fitted to the
// demonstrations, the held-out report's per-feature gradient, and corpora sampled with one seed per description.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "hnav/core/error.hpp"
#include "hnav/directions/street_grid.hpp"
#include "hnav/directions/training.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

// Routes of a generated grid with `count` demonstrations sampled from `teacher`, in corpus form.
GroundedCorpus teacherCorpus(const DirectionsModel& teacher, int count, std::uint64_t seed) {
  StreetGridOptions o;
  o.columns = o.rows = 8;
  o.landmarks = 30;
  o.seed = seed;
  const WalkingMap grid = makeStreetGrid(o);
  GroundedCorpus g;
  for (const Route& r : randomRoutes(grid, 5, 300.0, 900.0, seed)) g.mdps.push_back(InstructionMdp::build(grid, r));
  std::mt19937_64 rng(seed);
  for (int k = 0; k < count; ++k) {
    const int m = k % static_cast<int>(g.mdps.size());
    const FeatureMdp fm = teacher.space.featureMdp(g.mdps[m]);
    g.demonstrations.push_back({m, sampleTrajectory(fm, computeVisitation(fm, teacher.weights), rng)});
  }
  return g;
}

int countPair(const FeatureSpace& space, const std::pair<int, int>& pair) {
  return static_cast<int>(std::count(space.pairs.begin(), space.pairs.end(), pair));
}

TEST(TrainDirectionsModel, ForcedPairsAreAddedOnceAndWeightsFitTheDemonstrations) {
  const GroundedCorpus g = teacherCorpus(DirectionsModel::landmarkTeacher(), 30, 5);
  TrainingOptions options;
  options.name = "grid";
  options.max_pairs = 3;
  const TrainedModel chosen = trainDirectionsModel(g, options);
  ASSERT_LE(chosen.model.space.pairs.size(), 3u);
  // Force one pair MI chose already and one Table 2.3 pair it did not: only the new one is appended, last.
  std::pair<int, int> fresh{-1, -1};
  for (const auto& p : table23Pairs()) {
    if (countPair(chosen.model.space, p) == 0) fresh = p;
  }
  ASSERT_GE(fresh.first, 0);
  if (!chosen.model.space.pairs.empty()) options.force_pairs.push_back(chosen.model.space.pairs.front());
  options.force_pairs.push_back(fresh);
  options.force_pairs.push_back(fresh);
  const TrainedModel forced = trainDirectionsModel(g, options);
  const FeatureSpace& space = forced.model.space;
  EXPECT_EQ(space.pairs.size(), chosen.model.space.pairs.size() + 1);
  EXPECT_EQ(space.pairs.back(), fresh);
  EXPECT_EQ(countPair(space, fresh), 1);
  for (const auto& p : chosen.model.space.pairs) EXPECT_EQ(countPair(space, p), 1);
  // One weight per feature, named as in the space; the fit beats the uniform model on its own demonstrations.
  EXPECT_EQ(forced.model.name, "grid");
  ASSERT_EQ(forced.model.weights.size(), static_cast<std::size_t>(space.size()));
  EXPECT_GT(space.size(), feature::kCount);
  EXPECT_EQ(forced.demonstrations, 30u);
  EXPECT_EQ(forced.routes, 5u);
  ASSERT_TRUE(std::isfinite(forced.summary.mean_nll));
  EXPECT_LT(forced.summary.mean_nll, evaluateModel(g, uniformModel()).mean_nll - 1.0);
  // The landmark teacher rewards landmark references: the learned weight has its sign.
  const DirectionsModel teacher = DirectionsModel::landmarkTeacher();
  EXPECT_GT(teacher.weights[feature::kLandmarkRefs], 0.0);
  EXPECT_GT(forced.model.weights[feature::kLandmarkRefs], 0.0);
  const nlohmann::json j = forced.toJson();
  EXPECT_EQ(j["features"], space.size());
  EXPECT_EQ(j["demonstrations"], 30);
  EXPECT_EQ(j["routes"], 5);
  EXPECT_DOUBLE_EQ(j["mean_nll"].get<double>(), forced.summary.mean_nll);
}

TEST(TrainDirectionsModel, NoDemonstrationsIsAnInputError) {
  GroundedCorpus g = teacherCorpus(DirectionsModel::landmarkTeacher(), 1, 2);
  g.demonstrations.clear();
  EXPECT_THROW(trainDirectionsModel(g, {}), InputError);
}

TEST(EvaluateOnCorpus, FeatureDifferencesAreTheRegularisedOptimumsGradient) {
  const GroundedCorpus g = teacherCorpus(DirectionsModel::streetTeacher(), 24, 9);
  TrainingOptions options;
  options.max_pairs = 2;
  options.irl.lambda = 0.05;
  options.irl.max_iterations = 500;
  const TrainedModel trained = trainDirectionsModel(g, options);
  const CorpusEvaluationReport report = evaluateOnCorpus(g, trained.model, "train");
  EXPECT_EQ(report.descriptions, 24u);
  EXPECT_EQ(report.routes, 5u);
  EXPECT_EQ(report.split, "train");
  const std::vector<std::string> names = trained.model.space.names();
  ASSERT_EQ(report.features.size(), names.size());
  // At θ* the L2-regularised objective is flat: E[f] − f̃ = −λ θ for every feature.
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(report.features[k].feature, names[k]);
    EXPECT_DOUBLE_EQ(report.features[k].weight, trained.model.weights[k]);
    EXPECT_NEAR(report.features[k].expected_minus_empirical, -options.irl.lambda * trained.model.weights[k], 2e-3)
        << names[k];
  }
  // The learned model explains the demonstrations better than both references.
  EXPECT_NEAR(report.learned.mean_nll, trained.summary.mean_nll, 1e-6);
  EXPECT_LT(report.learned.mean_nll, report.uniform.mean_nll);
  EXPECT_LT(report.learned.mean_nll, report.turn_by_turn.mean_nll);
  EXPECT_GT(report.human.instructions_per_route, 0.0);
  const nlohmann::json j = report.toJson();
  EXPECT_EQ(j["features"].size(), names.size());
  EXPECT_EQ(j["weights_table"], weightsTable(trained.model));
  EXPECT_EQ(j["descriptions"], 24);
}

// A 4 × 4 grid of named residential streets, ~110 m blocks, as an OSM extract.
std::string gridOsm() {
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<osm version=\"0.6\" generator=\"test\">\n";
  auto id = [](int c, int r) { return 1 + r * 4 + c; };
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      xml += " <node id=\"" + std::to_string(id(c, r)) + "\" lat=\"" + std::to_string(48.0 + 0.001 * r) + "\" lon=\"" +
             std::to_string(7.8 + 0.0015 * c) + "\"/>\n";
    }
  }
  const char* names[] = {"Oak", "Elm", "Pine", "Ash"};
  for (int r = 0; r < 4; ++r) {
    xml += " <way id=\"" + std::to_string(100 + r) + "\">";
    for (int c = 0; c < 4; ++c) xml += "<nd ref=\"" + std::to_string(id(c, r)) + "\"/>";
    xml += "<tag k=\"highway\" v=\"residential\"/><tag k=\"name\" v=\"" + std::string(names[r]) + " Street\"/></way>\n";
  }
  for (int c = 0; c < 4; ++c) {
    xml += " <way id=\"" + std::to_string(200 + c) + "\">";
    for (int r = 0; r < 4; ++r) xml += "<nd ref=\"" + std::to_string(id(c, r)) + "\"/>";
    xml += "<tag k=\"highway\" v=\"residential\"/><tag k=\"name\" v=\"" + std::to_string(c + 1) + "st Avenue\"/></way>\n";
  }
  return xml + "</osm>\n";
}

TEST(SampleCorpus, OneSeedPerDescriptionAndTheSamplesGroundInTheirRoutes) {
  testing::TempDir dir;
  const auto osm = dir / "grid.osm";
  std::ofstream(osm) << gridOsm();
  const std::vector<RouteRequest> routes = {{osm.string(), {48.0, 7.8001}, {48.003, 7.8045}},
                                            {osm.string(), {48.0029, 7.8}, {48.0, 7.803}}};
  const DirectionsModel model = DirectionsModel::streetTeacher();
  const Corpus corpus = sampleCorpus(routes, model, 3, 11);
  ASSERT_EQ(corpus.entries.size(), 6u);
  for (std::size_t k = 0; k < corpus.entries.size(); ++k) {
    const CorpusEntry& e = corpus.entries[k];
    EXPECT_EQ(e.route.map, routes[k / 3].map);
    EXPECT_EQ(e.origin, "sampled:" + model.name);
    EXPECT_FALSE(e.actions.empty());
    EXPECT_FALSE(e.text.empty());
  }
  // Description k uses seed 11 + k: the second route's first sample is a one-sample corpus at seed 14.
  const Corpus later = sampleCorpus({routes[1]}, model, 1, 14);
  ASSERT_EQ(later.entries.size(), 1u);
  EXPECT_EQ(later.entries[0].text, corpus.entries[3].text);
  EXPECT_EQ(sampleCorpus(routes, model, 3, 11).toJson(), corpus.toJson());
  // Every sampled instruction is an action of its route's MDP, so the corpus grounds.
  const GroundedCorpus g = groundCorpus(corpus, "sampled");
  EXPECT_EQ(g.demonstrations.size(), 6u);
  EXPECT_EQ(g.mdps.size(), 2u);
}

}  // namespace
}  // namespace hnav::directions
