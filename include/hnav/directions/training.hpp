#pragma once
/// @file
/// The training and evaluation pipeline of `hnav directions learn/eval/sample` (ch. 2): a model learned by
/// MaxEnt IRL from a grounded corpus over (feature, context) pairs chosen by mutual information plus pairs the
/// caller insists on; a model's held-out report on a corpus against the turn-by-turn baseline and the uniform
/// model; and a corpus sampled from a known reward.

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/corpus.hpp"
#include "hnav/directions/corpus_eval.hpp"
#include "hnav/directions/describe.hpp"

namespace hnav::directions {

/// Settings of trainDirectionsModel.
struct TrainingOptions {
  std::string name = "model";                     ///< the learned model's name
  int max_pairs = 24;                             ///< most (feature, context) pairs chosen by MI (eq. 2.8/2.9)
  std::vector<std::pair<int, int>> force_pairs;   ///< (base feature, context) pairs learned whether chosen or not
  MaxEntIrl::Options irl;                         ///< the L-BFGS fit
  /// Fit only the turn-by-turn features (turnByTurnFeatures(), plus instructions | is_turn) and no MI pairs: the
  /// baseline "fitted on the same data" next to the fixed turnByTurnBaseline(); every other weight stays 0.
  bool turn_by_turn_only = false;
};

/// The base features a web routing service uses: instructions, turn-by-turn level, length and intersections,
/// street names, next/metric/goal/cross-street anchors, distance classes, egocentric turns, cardinal and street
/// starts.
std::span<const int> turnByTurnFeatures();

/// A learned model with how the fit went and what it was learned from.
struct TrainedModel {
  DirectionsModel model;
  MaxEntIrl::Summary summary;
  std::size_t demonstrations = 0;  ///< descriptions learned from
  std::size_t routes = 0;          ///< distinct routes (MDPs) they describe
  /// The summary's JSON plus "features", "demonstrations" and "routes".
  nlohmann::json toJson() const;
};

/// Learns a model from the demonstrations of `corpus`: FeatureSpace::select picks up to `max_pairs` pairs, the
/// forced pairs not already chosen are appended in their order, then MaxEnt IRL fits the weights. Throws
/// InputError like MaxEntIrl::learn (no demonstrations, invalid trajectories).
TrainedModel trainDirectionsModel(const GroundedCorpus& corpus, const TrainingOptions& options,
                                  Progress* progress = nullptr);

/// A model's weight and E_θ[f] − f̃ (mean over the demonstrations) for one of its features.
struct FeatureFit {
  std::string feature;
  double weight = 0.0;
  double expected_minus_empirical = 0.0;
};

/// `hnav directions eval`: how a model fits a corpus next to the human statistics and two reference models.
struct CorpusEvaluationReport {
  std::size_t descriptions = 0, routes = 0;
  std::string split;                       ///< the corpus subset evaluated on ("" = all)
  StyleStatistics human;                   ///< statistics of the corpus's own descriptions
  LandmarkUse human_landmark_use;          ///< corpusLandmarkUse: landmarks named at their turns, as grounded
  CorpusModelEvaluation learned, turn_by_turn, uniform;
  nlohmann::json weights_table;            ///< weightsTable(model), Table 2.3's form
  std::vector<FeatureFit> features;        ///< one per model feature, in the model's order
  nlohmann::json toJson() const;
};

/// Evaluates `model` on `corpus` (the demonstrations of split `split`, recorded in the report). Throws
/// InputError("corpus", …) when the corpus has no demonstrations.
CorpusEvaluationReport evaluateOnCorpus(const GroundedCorpus& corpus, const DirectionsModel& model,
                                        const std::string& split = "");

/// `per_route` descriptions of every route sampled from `model` (seeds seed, seed + 1, … in route order), as a
/// corpus whose entries carry the instructions and origin "sampled:<model name>".
Corpus sampleCorpus(const std::vector<RouteRequest>& routes, const DirectionsModel& model, int per_route,
                    std::uint64_t seed);

}  // namespace hnav::directions
