#include "hnav/directions/corpus_eval.hpp"

#include <cmath>
#include <set>

#include "hnav/core/error.hpp"
#include "hnav/directions/strict_follower.hpp"

namespace hnav::directions {

nlohmann::json CorpusModelEvaluation::toJson() const {
  return {{"model", model}, {"mean_nll", mean_nll}, {"base_feature_difference", base_feature_difference},
          {"expected", expected.toJson()},
          {"strict_follower", {{"routes", followed_routes}, {"reached", followed_reached}}},
          {"landmark_use", landmark_use.toJson()}};
}

LandmarkUse corpusLandmarkUse(const GroundedCorpus& corpus) {
  LandmarkUse out;
  for (const Demonstration& d : corpus.demonstrations) {
    if (d.mdp >= static_cast<int>(corpus.mdp_maps.size()) || !corpus.mdp_maps[d.mdp]) continue;  // map not held
    const InstructionMdp& mdp = corpus.mdps[d.mdp];
    std::vector<Instruction> told;
    for (const int a : d.actions) told.push_back(mdp.actions()[a].instruction);
    out.add(landmarkUse(*corpus.mdp_maps[d.mdp], mdp, told));
  }
  return out;
}

DirectionsModel uniformModel() {
  DirectionsModel m;
  m.name = "uniform";
  m.weights.assign(m.space.size(), 0.0);
  return m;
}

CorpusModelEvaluation evaluateModel(const GroundedCorpus& corpus, const DirectionsModel& model) {
  if (corpus.demonstrations.empty()) throw InputError("corpus", "no demonstrations to evaluate on");
  CorpusModelEvaluation out;
  out.model = model.name;
  std::vector<double> difference(feature::kCount, 0.0);
  double km = 0.0, landmarks = 0.0;
  for (const Demonstration& d : corpus.demonstrations) {
    const InstructionMdp& mdp = corpus.mdps[d.mdp];
    const FeatureMdp fm = model.space.featureMdp(mdp);
    const Visitation v = computeVisitation(fm, model.weights);
    out.mean_nll -= logLikelihood(fm, v, model.weights, d.actions);
    std::vector<double> expected(feature::kCount, 0.0);
    for (int a = 0; a < mdp.numActions(); ++a) {
      if (v.action_frequency[a] == 0.0) continue;
      for (const auto& [k, x] : mdp.baseFeatures(a)) expected[k] += v.action_frequency[a] * x;
    }
    for (const int a : d.actions) {
      for (const auto& [k, x] : mdp.baseFeatures(a)) difference[k] -= x;
    }
    for (int k = 0; k < feature::kCount; ++k) difference[k] += expected[k];
    km += mdp.route().length_m / 1000.0;
    landmarks += expected[feature::kLandmarkRefs] + expected[feature::kHeadTowardsRefs];
    out.expected.instructions_per_route += expected[feature::kInstructions];
    out.expected.counters_per_route += expected[feature::kAnchorCounter] + expected[feature::kAnchorSideCounter];
    out.expected.street_names_per_route += expected[feature::kStreetNameRefs] + expected[feature::kCrossStreetRefs];
    out.expected.metric_per_route += expected[feature::kAnchorMetric];
  }
  std::set<int> routes;
  for (const Demonstration& d : corpus.demonstrations) routes.insert(d.mdp);
  for (const int r : routes) {
    if (r >= static_cast<int>(corpus.mdp_maps.size()) || !corpus.mdp_maps[r]) continue;  // map not held
    const InstructionMdp& mdp = corpus.mdps[r];
    const WalkingMap& map = *corpus.mdp_maps[r];
    const Description told = describeRoute(map, mdp, model, DescribeMode::kSample, 1);
    ++out.followed_routes;
    if (followStrictly(map, mdp.route(), told.instructions).reached) ++out.followed_reached;
    out.landmark_use.add(landmarkUse(map, mdp, told.instructions));
  }
  const double n = static_cast<double>(corpus.demonstrations.size());
  out.mean_nll /= n;
  double norm = 0.0;
  for (const double x : difference) norm += (x / n) * (x / n);
  out.base_feature_difference = std::sqrt(norm);
  out.expected.landmarks_per_km = km > 0.0 ? landmarks / km : 0.0;
  out.expected.instructions_per_route /= n;
  out.expected.counters_per_route /= n;
  out.expected.street_names_per_route /= n;
  out.expected.metric_per_route /= n;
  return out;
}

std::pair<int, int> parseFeatureContext(const std::string& text, const std::string& source) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw InputError(source, "expected FEATURE:CONTEXT, got '" + text + "'");
  const std::string f = text.substr(0, colon), c = text.substr(colon + 1);
  int fi = -1, ci = -1;
  const std::span<const std::string_view> names = baseFeatureNames();
  for (int k = 0; k < feature::kCount; ++k) {
    if (names[k] == f) fi = k;
  }
  for (int k = 0; k < kNumContexts; ++k) {
    if (contextName(k) == c) ci = k;
  }
  if (fi < 0) throw InputError(source, "unknown feature '" + f + "'");
  if (ci < 0) throw InputError(source, "unknown context '" + c + "'");
  return {fi, ci};
}

std::vector<std::pair<int, int>> table23Pairs() {
  return {{feature::kStreetNameRefs, static_cast<int>(Context::kTurnAngle)},
          {feature::kStreetNameRefs, static_cast<int>(Context::kNavigationComplexity)},
          {feature::kStreetNameRefs, static_cast<int>(Context::kStreetCategoryDifference)}};
}

nlohmann::json weightsTable(const DirectionsModel& model) {
  nlohmann::json table = nlohmann::json::array();
  int index = feature::kCount;
  const std::span<const std::string_view> names = baseFeatureNames();
  for (const auto& [f, c] : model.space.pairs) {
    nlohmann::json rows = nlohmann::json::array();
    for (int value = 0; value < contextValueCount(c); ++value, ++index) {
      rows.push_back({{"value", contextValueLabel(c, value)}, {"weight", model.weights.at(index)}});
    }
    table.push_back({{"feature", names[f]}, {"context", contextName(c)}, {"rows", rows}});
  }
  return table;
}

}  // namespace hnav::directions
