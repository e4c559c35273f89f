#pragma once
/// @file
/// Experiments 3 and 4 of issue 5 on a grounded corpus: how likely a model finds the human descriptions
/// (held-out negative log-likelihood) and how close its expected description statistics come to theirs, for
/// learned models against the turn-by-turn baseline and the uniform model (θ = 0); and the learned weights of
/// context-dependent features in the form of the thesis's Table 2.3.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/corpus.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower_report.hpp"

namespace hnav::directions {

/// One model on a corpus.
struct CorpusModelEvaluation {
  std::string model;
  double mean_nll = 0.0;                 ///< (1/N) Σ −ln p_θ(τ_d), nats per description
  double base_feature_difference = 0.0;  ///< ‖(1/N) Σ_d (E_θ[f_base] − f_base(τ_d))‖ over the 50 base features
  StyleStatistics expected;              ///< statistics of the model's expected description on the same routes
  /// The strict follower (issue 16) on the corpus routes whose map the corpus holds (mdp_maps): one description
  /// sampled per route (seed 1), walked by the stranger; routes walked and routes where it reached the goal.
  int followed_routes = 0;
  int followed_reached = 0;
  LandmarkUse landmark_use;  ///< landmarks named at the turns of those sampled descriptions (landmarkUse)
  nlohmann::json toJson() const;
};

/// NLL, base-feature expectations, expected statistics and strict-follower reach of `model` on the demonstrations
/// (and their routes) of `corpus`.
CorpusModelEvaluation evaluateModel(const GroundedCorpus& corpus, const DirectionsModel& model);

/// The landmark use (landmarkUse) of the corpus's own descriptions as grounded: a turn counts as named where the
/// instruction the grounder found there is anchored by a landmark. Demonstrations whose map the corpus does not
/// hold are left out.
LandmarkUse corpusLandmarkUse(const GroundedCorpus& corpus);

/// The uniform model: θ = 0 over the base features (every valid description equally likely).
DirectionsModel uniformModel();

/// A (base feature, context) pair from "feature:context" ("street_name_refs:turn_angle"). Throws
/// InputError(source, …) for unknown names.
std::pair<int, int> parseFeatureContext(const std::string& text, const std::string& source);

/// The Table 2.3 pairs: street name references in the contexts turn angle, navigation complexity and street
/// category difference.
std::vector<std::pair<int, int>> table23Pairs();

/// Context-dependent weights grouped like Table 2.3: [{"feature", "context", "rows": [{"value", "weight"}]}].
nlohmann::json weightsTable(const DirectionsModel& model);

}  // namespace hnav::directions
