#include "hnav/directions/max_ent_irl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include "hnav/core/error.hpp"

namespace hnav::directions {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

void checkTheta(const FeatureMdp& mdp, std::span<const double> theta) {
  if (static_cast<int>(theta.size()) != mdp.num_features) {
    throw InputError("model", "theta has " + std::to_string(theta.size()) + " entries, the MDP " +
                                std::to_string(mdp.num_features) + " features");
  }
}

}  // namespace

std::vector<double> FeatureMdp::trajectoryFeatures(std::span<const int> actions) const {
  std::vector<double> f(num_features, 0.0);
  for (const int a : actions) {
    for (int k = feature_begin[a]; k < feature_begin[a + 1]; ++k) f[feature_index[k]] += feature_value[k];
  }
  return f;
}

double FeatureMdp::reward(int action, std::span<const double> theta) const {
  double r = 0.0;
  for (int k = feature_begin[action]; k < feature_begin[action + 1]; ++k) r += theta[feature_index[k]] * feature_value[k];
  return r;
}

bool FeatureMdp::isValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  const int a_count = numActions();
  if (num_states < 2) return fail("an MDP needs a start and a terminal state");
  if (static_cast<int>(action_to.size()) != a_count) return fail("action_from and action_to differ in size");
  if (static_cast<int>(state_begin.size()) != num_states + 1 || state_begin.front() != 0 ||
      state_begin.back() != a_count) {
    return fail("state_begin must have S+1 entries from 0 to the number of actions");
  }
  for (int s = 0; s < num_states; ++s) {
    if (state_begin[s] > state_begin[s + 1]) return fail("state_begin is not sorted");
    for (int a = state_begin[s]; a < state_begin[s + 1]; ++a) {
      if (action_from[a] != s) return fail("actions are not grouped by source state");
      if (action_to[a] <= s || action_to[a] >= num_states) return fail("an action does not lead to a later state");
    }
  }
  if (static_cast<int>(feature_begin.size()) != a_count + 1 || feature_begin.front() != 0 ||
      feature_begin.back() != static_cast<int>(feature_index.size()) || feature_index.size() != feature_value.size()) {
    return fail("feature arrays are inconsistent");
  }
  for (std::size_t k = 0; k < feature_index.size(); ++k) {
    if (feature_index[k] < 0 || feature_index[k] >= num_features) return fail("feature index out of range");
    if (!std::isfinite(feature_value[k])) return fail("non-finite feature value");
  }
  return true;
}

bool FeatureMdp::isTrajectory(std::span<const int> actions) const {
  int s = 0;
  for (const int a : actions) {
    if (a < 0 || a >= numActions() || action_from[a] != s) return false;
    s = action_to[a];
  }
  return s == num_states - 1;
}

Visitation computeVisitation(const FeatureMdp& mdp, std::span<const double> theta) {
  checkTheta(mdp, theta);
  const int S = mdp.num_states, A = mdp.numActions();
  Visitation v;
  v.log_z.assign(S, kNegInf);
  v.policy.assign(A, 0.0);
  // Backward pass (lines 2–5): ln Z_s = ln Σ_a exp(θᵀf(a) + ln Z_{s'}), terminal ln Z = 0.
  v.log_z[S - 1] = 0.0;
  for (int s = S - 2; s >= 0; --s) {
    double m = kNegInf;
    for (int a = mdp.state_begin[s]; a < mdp.state_begin[s + 1]; ++a) {
      const double q = mdp.reward(a, theta) + v.log_z[mdp.action_to[a]];
      v.policy[a] = q;
      m = std::max(m, q);
    }
    if (m == kNegInf) continue;
    double sum = 0.0;
    for (int a = mdp.state_begin[s]; a < mdp.state_begin[s + 1]; ++a) sum += std::exp(v.policy[a] - m);
    v.log_z[s] = m + std::log(sum);
  }
  if (v.log_z[0] == kNegInf) throw InputError("mdp", "the terminal state cannot be reached from the start");
  v.log_partition = v.log_z[0];
  // Local action probabilities (line 6).
  for (int s = 0; s + 1 < S; ++s) {
    for (int a = mdp.state_begin[s]; a < mdp.state_begin[s + 1]; ++a) {
      v.policy[a] = v.log_z[s] == kNegInf ? 0.0 : std::exp(v.policy[a] - v.log_z[s]);
    }
  }
  // Forward pass (lines 7–9) and state-action frequencies (line 10).
  v.state_frequency.assign(S, 0.0);
  v.action_frequency.assign(A, 0.0);
  v.expected_features.assign(mdp.num_features, 0.0);
  v.state_frequency[0] = 1.0;
  for (int s = 0; s + 1 < S; ++s) {
    const double d = v.state_frequency[s];
    if (d == 0.0) continue;
    for (int a = mdp.state_begin[s]; a < mdp.state_begin[s + 1]; ++a) {
      const double da = d * v.policy[a];
      v.action_frequency[a] = da;
      v.state_frequency[mdp.action_to[a]] += da;
      for (int k = mdp.feature_begin[a]; k < mdp.feature_begin[a + 1]; ++k) {
        v.expected_features[mdp.feature_index[k]] += da * mdp.feature_value[k];
      }
    }
  }
  return v;
}

double logLikelihood(const FeatureMdp& mdp, const Visitation& visitation, std::span<const double> theta,
                     std::span<const int> actions) {
  checkTheta(mdp, theta);
  double r = 0.0;
  for (const int a : actions) r += mdp.reward(a, theta);
  return r - visitation.log_partition;
}

std::vector<int> sampleTrajectory(const FeatureMdp& mdp, const Visitation& visitation, std::mt19937_64& rng) {
  std::vector<int> out;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int s = 0;
  while (s != mdp.num_states - 1) {
    const int begin = mdp.state_begin[s], end = mdp.state_begin[s + 1];
    double u = uniform(rng);
    int chosen = -1;
    for (int a = begin; a < end; ++a) {
      if (visitation.policy[a] <= 0.0) continue;
      chosen = a;
      u -= visitation.policy[a];
      if (u <= 0.0) break;
    }
    if (chosen < 0) throw std::logic_error("sampleTrajectory: a state on the way has no usable action");
    out.push_back(chosen);
    s = mdp.action_to[chosen];
  }
  return out;
}

std::vector<int> mostLikelyTrajectory(const FeatureMdp& mdp, std::span<const double> theta) {
  checkTheta(mdp, theta);
  const int S = mdp.num_states;
  std::vector<double> best(S, kNegInf);
  std::vector<int> choice(S, -1);
  best[S - 1] = 0.0;
  for (int s = S - 2; s >= 0; --s) {
    for (int a = mdp.state_begin[s]; a < mdp.state_begin[s + 1]; ++a) {
      const double q = mdp.reward(a, theta) + best[mdp.action_to[a]];
      if (q > best[s]) best[s] = q, choice[s] = a;
    }
  }
  if (choice[0] < 0) throw InputError("mdp", "the terminal state cannot be reached from the start");
  std::vector<int> out;
  for (int s = 0; s != S - 1; s = mdp.action_to[out.back()]) out.push_back(choice[s]);
  return out;
}

bool MaxEntIrl::Options::isValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!(lambda >= 0.0) || !std::isfinite(lambda)) return fail("lambda must be a finite number >= 0");
  if (!(lambda <= 1e6)) return fail("lambda must be at most 1e6");
  if (max_iterations < 1 || max_iterations > 10000000) return fail("max_iterations must be in [1, 1e7]");
  if (!(gradient_tolerance > 0.0) || !(function_tolerance > 0.0) || !std::isfinite(gradient_tolerance) ||
      !std::isfinite(function_tolerance)) {
    return fail("tolerances must be finite and positive");
  }
  if (lbfgs_rank < 1 || lbfgs_rank > 1000) return fail("lbfgs_rank must be in [1, 1000]");
  return true;
}

nlohmann::json MaxEntIrl::Summary::toJson() const {
  return {{"iterations", iterations},         {"evaluations", evaluations},
          {"initial_objective", initial_objective}, {"final_objective", final_objective},
          {"mean_nll", mean_nll},             {"feature_difference", feature_difference},
          {"seconds", seconds},               {"termination", termination},
          {"converged", converged}};
}

double MaxEntIrl::objective(std::span<const FeatureMdp> mdps, std::span<const Demonstration> demonstrations,
                            std::span<const double> theta, double lambda, double* gradient) {
  if (demonstrations.empty()) throw InputError("demonstrations", "no demonstrations to learn from");
  const std::size_t n = theta.size();
  std::vector<int> count(mdps.size(), 0);
  for (const Demonstration& d : demonstrations) {
    if (d.mdp < 0 || d.mdp >= static_cast<int>(mdps.size())) throw InputError("demonstrations", "unknown route index");
    if (!mdps[d.mdp].isTrajectory(d.actions)) {
      throw InputError("demonstrations", "a demonstration is not a path from the start to the goal of its route");
    }
    ++count[d.mdp];
  }
  const double inv_n = 1.0 / static_cast<double>(demonstrations.size());
  double value = 0.0;
  if (gradient != nullptr) std::fill(gradient, gradient + n, 0.0);
  for (std::size_t m = 0; m < mdps.size(); ++m) {
    if (count[m] == 0) continue;
    const Visitation v = computeVisitation(mdps[m], theta);
    value += count[m] * v.log_partition * inv_n;
    if (gradient != nullptr) {
      for (std::size_t k = 0; k < n; ++k) gradient[k] += count[m] * v.expected_features[k] * inv_n;
    }
  }
  for (const Demonstration& d : demonstrations) {
    const FeatureMdp& mdp = mdps[d.mdp];
    for (const int a : d.actions) {
      for (int k = mdp.feature_begin[a]; k < mdp.feature_begin[a + 1]; ++k) {
        value -= theta[mdp.feature_index[k]] * mdp.feature_value[k] * inv_n;
        if (gradient != nullptr) gradient[mdp.feature_index[k]] -= mdp.feature_value[k] * inv_n;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    value += 0.5 * lambda * theta[k] * theta[k];
    if (gradient != nullptr) gradient[k] += lambda * theta[k];
  }
  return value;
}

namespace {

class IrlObjective final : public ceres::FirstOrderFunction {
 public:
  IrlObjective(std::span<const FeatureMdp> mdps, std::span<const Demonstration> demos, double lambda, int n,
               int* evaluations)
      : mdps_(mdps), demos_(demos), lambda_(lambda), n_(n), evaluations_(evaluations) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    ++*evaluations_;
    *cost = MaxEntIrl::objective(mdps_, demos_, std::span<const double>(parameters, n_), lambda_, gradient);
    return std::isfinite(*cost);
  }
  int NumParameters() const override { return n_; }

 private:
  std::span<const FeatureMdp> mdps_;
  std::span<const Demonstration> demos_;
  double lambda_;
  int n_;
  int* evaluations_;
};

class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(Progress* progress, int max_iterations) : progress_(progress), max_(max_iterations) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (progress_ != nullptr) progress_->update(static_cast<double>(s.iteration) / max_, "L-BFGS");
    return ceres::SOLVER_CONTINUE;
  }

 private:
  Progress* progress_;
  int max_;
};

}  // namespace

std::vector<double> MaxEntIrl::learn(std::span<const FeatureMdp> mdps, std::span<const Demonstration> demonstrations,
                                     const Options& options, Summary* summary, std::span<const double> initial,
                                     Progress* progress) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("MaxEntIrl options", why);
  if (mdps.empty()) throw InputError("demonstrations", "no routes");
  const int n = mdps.front().num_features;
  for (const FeatureMdp& m : mdps) {
    if (m.num_features != n) throw InputError("demonstrations", "routes have different feature sets");
    if (!m.isValid(&why)) throw InputError("mdp", why);
  }
  if (!initial.empty() && static_cast<int>(initial.size()) != n) {
    throw InputError("initial weights", "expected " + std::to_string(n) + " weights");
  }
  std::vector<double> theta(n, 0.0);
  if (!initial.empty()) theta.assign(initial.begin(), initial.end());
  Stopwatch watch;
  int evaluations = 0;
  const double initial_objective = objective(mdps, demonstrations, theta, options.lambda, nullptr);
  ceres::GradientProblem problem(new IrlObjective(mdps, demonstrations, options.lambda, n, &evaluations));
  ceres::GradientProblemSolver::Options solver;
  solver.line_search_direction_type = ceres::LBFGS;
  solver.max_lbfgs_rank = options.lbfgs_rank;
  solver.max_num_iterations = options.max_iterations;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.function_tolerance = options.function_tolerance;
  solver.parameter_tolerance = 1e-12;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  ProgressCallback callback(progress, options.max_iterations);
  solver.callbacks.push_back(&callback);
  ceres::GradientProblemSolver::Summary result;
  ceres::Solve(solver, problem, theta.data(), &result);
  if (summary != nullptr) {
    summary->iterations = static_cast<int>(result.iterations.size());
    summary->evaluations = evaluations;
    summary->initial_objective = initial_objective;
    summary->final_objective = objective(mdps, demonstrations, theta, options.lambda, nullptr);
    summary->mean_nll = objective(mdps, demonstrations, theta, 0.0, nullptr);
    std::vector<double> g(n, 0.0);
    (void)objective(mdps, demonstrations, theta, 0.0, g.data());
    double norm = 0.0;
    for (const double x : g) norm += x * x;
    summary->feature_difference = std::sqrt(norm);
    summary->seconds = watch.wallSeconds();
    summary->termination = result.message;
    summary->converged = result.termination_type == ceres::CONVERGENCE;
  }
  if (progress != nullptr) progress->finish();
  return theta;
}

}  // namespace hnav::directions
