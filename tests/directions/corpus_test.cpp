// The written corpus (data/corpus/written.json): its size and routes, grounding it with annotate, and
// experiment 3 of issue 5 — on the held-out routes the model learned from the training routes finds the human
// descriptions more likely than the turn-by-turn baseline and the uniform model, and its expected feature
// statistics are closer to them. Skips without $HNAV_DATA_DIR.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "hnav/directions/annotate.hpp"
#include "hnav/directions/corpus_eval.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

const std::filesystem::path kSource = HNAV_SOURCE_DIR;

TEST(WrittenCorpus, GroundsAndBeatsTheBaselineOnHeldOutRoutes) {
  HNAV_REQUIRE_DATA(monaco, "osm/monaco.osm.gz");
  HNAV_REQUIRE_DATA(berlin, "osm/berlin-siegessaeule.osm.gz");
  const Corpus raw = Corpus::load(kSource / "data/corpus/written.json");
  std::set<std::string> routes, test_routes;
  for (const CorpusEntry& e : raw.entries) {
    routes.insert(e.route_id);
    if (e.split == "test") test_routes.insert(e.route_id);
    EXPECT_TRUE(e.actions.empty()) << e.id;  // raw text only
  }
  EXPECT_GE(raw.entries.size(), 30u);
  EXPECT_GE(routes.size(), 10u);
  EXPECT_GE(test_routes.size(), 3u);
  AnnotateSummary summary;
  const Corpus grounded = annotateCorpus(raw, {}, &summary);
  EXPECT_GE(summary.mean_confidence, 0.5);
  EXPECT_GT(summary.min_confidence, 0.1);
  // Every route is a walk of 0.5 - 3 km.
  const GroundedCorpus all = groundCorpus(grounded, "grounded");
  for (const InstructionMdp& m : all.mdps) {
    EXPECT_GE(m.route().length_m, 500.0);
    EXPECT_LE(m.route().length_m, 3000.0);
  }
  // Learn on the training routes, evaluate on the held-out ones.
  const GroundedCorpus train = groundCorpus(grounded.subset("train"), "train");
  const GroundedCorpus test = groundCorpus(grounded.subset("test"), "test");
  DirectionsModel model;
  model.space = FeatureSpace::select(train.mdps, train.demonstrations);
  std::vector<FeatureMdp> mdps;
  for (const InstructionMdp& m : train.mdps) mdps.push_back(model.space.featureMdp(m));
  model.weights = MaxEntIrl::learn(mdps, train.demonstrations, {});
  const CorpusModelEvaluation learned = evaluateModel(test, model);
  const CorpusModelEvaluation baseline = evaluateModel(test, DirectionsModel::turnByTurnBaseline());
  const CorpusModelEvaluation uniform = evaluateModel(test, uniformModel());
  std::printf("held-out NLL: learned %.2f, turn-by-turn %.2f, uniform %.2f; |E[f] - f~|: %.2f, %.2f, %.2f\n",
              learned.mean_nll, baseline.mean_nll, uniform.mean_nll, learned.base_feature_difference,
              baseline.base_feature_difference, uniform.base_feature_difference);
  EXPECT_LT(learned.mean_nll, baseline.mean_nll);
  EXPECT_LT(learned.mean_nll, uniform.mean_nll);
  EXPECT_LT(learned.base_feature_difference, baseline.base_feature_difference);
  EXPECT_LT(learned.base_feature_difference, uniform.base_feature_difference);
  // Experiment 3's strict-follower column: one description per held-out route, every one walked to the goal.
  for (const CorpusModelEvaluation* e : {&learned, &baseline}) {
    EXPECT_EQ(e->followed_routes, static_cast<int>(test.mdps.size())) << e->model;
    EXPECT_EQ(e->followed_reached, e->followed_routes) << e->model;
  }
}

TEST(WrittenCorpus, ShippedModelsLoad) {
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource / "data/models")) {
    if (entry.path().extension() != ".json") continue;
    const DirectionsModel m = DirectionsModel::load(entry.path());
    EXPECT_EQ(static_cast<int>(m.weights.size()), m.space.size()) << entry.path();
    ++models;
  }
  EXPECT_GE(models, 3);
}

}  // namespace
}  // namespace hnav::directions
