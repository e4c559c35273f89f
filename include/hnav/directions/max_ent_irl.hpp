#pragma once
/// @file
/// Maximum-entropy inverse reinforcement learning on deterministic acyclic MDPs (thesis ch. 2.3.2): expected
/// visitation frequencies by one backward and one forward sweep in topological order (Algorithm 2.2), computed in
/// log space so long routes never overflow; the demonstrations' log-likelihood and its gradient (eq. 2.7) with L2
/// regularisation; L-BFGS through Ceres' GradientProblemSolver. Rewards are r(a) = θᵀ f(a) and a trajectory's
/// probability is p(τ) ∝ exp(Σ_{a∈τ} θᵀ f(a)) (eq. 2.6 with the sign folded into θ).

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"

namespace hnav::directions {

/// A deterministic acyclic MDP with sparse action features. States 0 … S−1 are in topological order: every
/// action leads from a lower to a higher state; 0 is the start, S−1 the terminal state. Actions are grouped by
/// their source state (state_begin, size S+1). Features of action a: feature_index/value[feature_begin[a] …
/// feature_begin[a+1]).
struct FeatureMdp {
  int num_states = 0;
  int num_features = 0;
  std::vector<int> action_from, action_to;
  std::vector<int> state_begin;
  std::vector<int> feature_begin;
  std::vector<int> feature_index;
  std::vector<double> feature_value;

  int numActions() const { return static_cast<int>(action_from.size()); }
  /// The feature vector f(τ) = Σ f(a) of an action sequence (dense, num_features).
  std::vector<double> trajectoryFeatures(std::span<const int> actions) const;
  /// θᵀ f(a).
  double reward(int action, std::span<const double> theta) const;
  /// True when the arrays are consistent (sizes, topological order, grouping, feature indices in range).
  bool isValid(std::string* why) const;
  /// True when `actions` is a path from state 0 to the terminal state.
  bool isTrajectory(std::span<const int> actions) const;
};

/// The outcome of Algorithm 2.2 for one reward vector.
struct Visitation {
  std::vector<double> log_z;            ///< ln Z_s per state (−inf where the terminal state cannot be reached)
  std::vector<double> policy;           ///< π(a | s) per action
  std::vector<double> state_frequency;  ///< D_s: expected visits of each state
  std::vector<double> action_frequency; ///< D(s, a) = D_s π(a | s)
  std::vector<double> expected_features;///< E_p[f(τ)] = Σ_a D(s, a) f(a)
  double log_partition = 0.0;           ///< ln Z_0 = ln Σ_τ exp(θᵀ f(τ))
};

/// Algorithm 2.2 in log space. Throws InputError("model", …) when θ has the wrong size, InputError("mdp", …)
/// when the terminal state cannot be reached from the start.
Visitation computeVisitation(const FeatureMdp& mdp, std::span<const double> theta);

/// One demonstrated description: the MDP (index into the set learned from) and its actions, start to goal.
struct Demonstration {
  int mdp = 0;
  std::vector<int> actions;
};

/// ln p_θ(τ) = θᵀ f(τ) − ln Z_0.
double logLikelihood(const FeatureMdp& mdp, const Visitation& visitation, std::span<const double> theta,
                     std::span<const int> actions);

/// A trajectory drawn from the policy π_θ (seeded), start to terminal state.
std::vector<int> sampleTrajectory(const FeatureMdp& mdp, const Visitation& visitation, std::mt19937_64& rng);
/// The most likely trajectory under θ (largest Σ θᵀ f(a)); ties go to the lower action index.
std::vector<int> mostLikelyTrajectory(const FeatureMdp& mdp, std::span<const double> theta);

/// MaxEnt IRL: θ* = argmin (1/N) Σ_d −ln p_θ(τ_d) + (λ/2)‖θ‖², by L-BFGS.
class MaxEntIrl {
 public:
  struct Options {
    double lambda = 0.01;          ///< λ: L2 weight on θ (per demonstration, the objective is an average)
    int max_iterations = 200;      ///< L-BFGS iterations
    double gradient_tolerance = 1e-8;
    double function_tolerance = 1e-10;
    int lbfgs_rank = 20;           ///< L-BFGS memory
    bool isValid(std::string* why) const;
  };

  struct Summary {
    int iterations = 0;
    int evaluations = 0;
    double initial_objective = 0.0;
    double final_objective = 0.0;
    double mean_nll = 0.0;                ///< (1/N) Σ −ln p_θ(τ_d) at θ*
    double feature_difference = 0.0;      ///< ‖f̃ − E_p[f]‖ (per demonstration) at θ*, Fig. 2.5
    double seconds = 0.0;
    std::string termination;              ///< Ceres' message
    bool converged = false;
    nlohmann::json toJson() const;
  };

  /// The regularised objective and (when gradient is not null) its gradient, eq. 2.7. Throws like
  /// computeVisitation, and InputError("demonstrations", …) for a demonstration that is not a trajectory.
  static double objective(std::span<const FeatureMdp> mdps, std::span<const Demonstration> demonstrations,
                          std::span<const double> theta, double lambda, double* gradient);

  /// Learns θ starting from `initial` (empty: zeros). Throws InputError for no demonstrations, an unknown
  /// MDP index, MDPs with different feature counts or an invalid trajectory.
  static std::vector<double> learn(std::span<const FeatureMdp> mdps, std::span<const Demonstration> demonstrations,
                                   const Options& options, Summary* summary = nullptr,
                                   std::span<const double> initial = {}, Progress* progress = nullptr);
};

}  // namespace hnav::directions
