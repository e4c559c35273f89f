#pragma once
/// @file
/// Experiments of ch. 2.4 that need no human corpus: reward recovery (a teacher reward → sampled demonstrations →
/// learned reward; held-out negative log-likelihood of fresh teacher samples under both, as a learning curve over
/// the number of demonstrations, Fig. 2.5) and style adaptation (two teachers → two learned models reproduce each
/// teacher's statistics on held-out routes).

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/directions/describe.hpp"

namespace hnav::directions {

/// Routes between random intersections of a map, seeded; each between min_m and max_m long with at least 5
/// decision points, planned with `route` (whose sidewalk reading should match the recipient's that judges them).
/// Throws InputError("map", …) when the map does not have enough such routes.
std::vector<Route> randomRoutes(const WalkingMap& map, int count, double min_m, double max_m, std::uint64_t seed,
                                const RouteOptions& route = {});

/// Settings of both experiments.
struct DirectionsBenchOptions {
  int train_routes = 10;
  int test_routes = 10;
  std::vector<int> curve = {1, 3, 5, 10, 20, 30};  ///< numbers of demonstrations (spread over the train routes)
  int test_samples_per_route = 10;                ///< fresh teacher samples per held-out route
  double min_route_m = 500.0, max_route_m = 3000.0;
  std::uint64_t seed = 1;
  MaxEntIrl::Options irl;
  bool isValid(std::string* why) const;
};

/// One point of the learning curve.
struct RecoveryPoint {
  int demonstrations = 0;
  double learned_nll = 0.0;      ///< mean −ln p_θ̂(τ) over held-out teacher samples
  double teacher_nll = 0.0;      ///< mean −ln p_θ*(τ) over the same samples
  double ratio = 0.0;            ///< learned / teacher
  double feature_difference = 0.0;  ///< ‖f̃ − E_θ̂[f]‖ on the training demonstrations (per demonstration)
  double seconds = 0.0;          ///< learning time
};

/// Description statistics compared in the style experiment.
struct StyleStatistics {
  double landmarks_per_km = 0.0;
  double instructions_per_route = 0.0;
  double counters_per_route = 0.0;
  double street_names_per_route = 0.0;
  double metric_per_route = 0.0;
  nlohmann::json toJson() const;
};

struct DirectionsBenchResult {
  std::string map_name;
  double mean_route_m = 0.0;
  double mean_decision_points = 0.0;
  double mean_actions = 0.0;
  std::vector<RecoveryPoint> curve;  ///< for the landmark teacher
  StyleStatistics landmark_teacher, landmark_learned, street_teacher, street_learned;
  double seconds = 0.0;
  bool passed = false;  ///< the last curve point's ratio ≤ 1.05
  nlohmann::json toJson() const;
};

/// Runs both experiments on routes of `map`.
DirectionsBenchResult runDirectionsBench(const WalkingMap& map, const std::string& map_name,
                                         const DirectionsBenchOptions& options, Progress* progress = nullptr);

/// Mean statistics of descriptions (action sequences) on their MDPs.
StyleStatistics styleStatistics(const std::vector<InstructionMdp>& mdps, const std::vector<Demonstration>& descriptions);

}  // namespace hnav::directions
