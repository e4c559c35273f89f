#include "hnav/directions/training.hpp"

#include <algorithm>

namespace hnav::directions {
namespace {

std::vector<FeatureMdp> featureMdps(const FeatureSpace& space, const std::vector<InstructionMdp>& mdps) {
  std::vector<FeatureMdp> out;
  out.reserve(mdps.size());
  for (const InstructionMdp& m : mdps) out.push_back(space.featureMdp(m));
  return out;
}

}  // namespace

nlohmann::json TrainedModel::toJson() const {
  nlohmann::json result = summary.toJson();
  result["features"] = model.space.size();
  result["demonstrations"] = demonstrations;
  result["routes"] = routes;
  return result;
}

std::span<const int> turnByTurnFeatures() {
  using namespace feature;
  static constexpr int kFeatures[] = {kInstructions,   kTurnByTurn,      kSegmentLengthKm, kIntersections,
                                      kStreetNameRefs, kStreetNameSaliency, kAnchorNext,   kAnchorMetric,
                                      kAnchorGoal,     kAnchorCrossStreet, kMetricShort,   kMetricMedium,
                                      kMetricLong,     kTurnEgocentric,  kStartCardinal,   kStartStreet};
  return kFeatures;
}

TrainedModel trainDirectionsModel(const GroundedCorpus& corpus, const TrainingOptions& options, Progress* progress) {
  TrainedModel out;
  out.model.name = options.name;
  if (options.turn_by_turn_only) {
    out.model.space.pairs = {{feature::kInstructions, static_cast<int>(Context::kIsTurn)}};
  } else {
    out.model.space = FeatureSpace::select(corpus.mdps, corpus.demonstrations, options.max_pairs);
  }
  std::vector<std::pair<int, int>>& pairs = out.model.space.pairs;
  for (const auto& pair : options.force_pairs) {
    if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
  }
  std::vector<FeatureMdp> mdps = featureMdps(out.model.space, corpus.mdps);
  if (options.turn_by_turn_only) {
    // Only the turn-by-turn features (and the context copies of instructions) are seen: the rest read as 0.
    std::vector<bool> keep(out.model.space.size(), false);
    for (const int f : turnByTurnFeatures()) keep[f] = true;
    for (int k = feature::kCount; k < out.model.space.size(); ++k) keep[k] = true;
    for (FeatureMdp& m : mdps) {
      for (std::size_t k = 0; k < m.feature_index.size(); ++k) {
        if (!keep[m.feature_index[k]]) m.feature_value[k] = 0.0;
      }
    }
  }
  out.model.weights = MaxEntIrl::learn(mdps, corpus.demonstrations, options.irl, &out.summary, {}, progress);
  out.demonstrations = corpus.demonstrations.size();
  out.routes = corpus.mdps.size();
  return out;
}

nlohmann::json CorpusEvaluationReport::toJson() const {
  nlohmann::json table = nlohmann::json::array();
  for (const FeatureFit& f : features) {
    table.push_back({{"feature", f.feature}, {"weight", f.weight}, {"expected_minus_empirical", f.expected_minus_empirical}});
  }
  return {{"descriptions", descriptions}, {"routes", routes}, {"split", split}, {"human", human.toJson()},
          {"human_landmark_use", human_landmark_use.toJson()},
          {"learned", learned.toJson()}, {"turn_by_turn", turn_by_turn.toJson()}, {"uniform", uniform.toJson()},
          {"weights_table", weights_table}, {"features", table}};
}

CorpusEvaluationReport evaluateOnCorpus(const GroundedCorpus& corpus, const DirectionsModel& model,
                                        const std::string& split) {
  CorpusEvaluationReport out;
  out.learned = evaluateModel(corpus, model);
  out.turn_by_turn = evaluateModel(corpus, DirectionsModel::turnByTurnBaseline());
  out.uniform = evaluateModel(corpus, uniformModel());
  out.human = styleStatistics(corpus.mdps, corpus.demonstrations);
  out.human_landmark_use = corpusLandmarkUse(corpus);
  out.descriptions = corpus.demonstrations.size();
  out.routes = corpus.mdps.size();
  out.split = split;
  out.weights_table = weightsTable(model);
  // Per-feature differences E[f] − f̃ on the model's own features: the gradient of the unregularised objective.
  const std::vector<FeatureMdp> mdps = featureMdps(model.space, corpus.mdps);
  std::vector<double> diff(model.space.size());
  (void)MaxEntIrl::objective(mdps, corpus.demonstrations, model.weights, 0.0, diff.data());
  const std::vector<std::string> names = model.space.names();
  for (std::size_t k = 0; k < diff.size(); ++k) out.features.push_back({names[k], model.weights[k], diff[k]});
  return out;
}

Corpus sampleCorpus(const std::vector<RouteRequest>& routes, const DirectionsModel& model, int per_route,
                    std::uint64_t seed) {
  GroundedCorpus g;
  Corpus corpus;
  for (const RouteRequest& r : routes) {
    const int m = g.addRoute(r);
    for (int k = 0; k < per_route; ++k) {
      const Description d = describeRoute(*g.mdp_maps[m], g.mdps[m], model, DescribeMode::kSample, seed++, false);
      CorpusEntry e;
      e.route = r;
      e.text = d.text();
      e.origin = "sampled:" + model.name;
      for (const Instruction& in : d.instructions) e.actions.push_back(in.toJson());
      corpus.entries.push_back(std::move(e));
    }
  }
  return corpus;
}

}  // namespace hnav::directions
