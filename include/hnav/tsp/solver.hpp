#pragma once
/// @file
/// One entry point for exact and heuristic TSP solving (ch. 3.3 exact tours, ch. 5.6 Lin–Kernighan):
/// `TspSolver::solve(problem, options) -> TspSummary`. The exact method is branch-and-cut on the
/// subtour-elimination LP (COIN-OR CLP) with exact min-cut separation, blossom cuts, sparse pricing over the
/// complete graph and reduced-cost fixing against the LK upper bound; `optimal` is true only when proved.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/tsp/lin_kernighan.hpp"
#include "hnav/tsp/problem.hpp"

namespace hnav::tsp {

/// Which algorithm solve() runs.
enum class SolveMethod {
  kExact,      ///< branch-and-cut to a proof of optimality (or the time limit)
  kHeuristic,  ///< Lin–Kernighan only; the bound is the trivial one
  kAuto,       ///< exact up to Options::auto_exact_max_cities, heuristic beyond
};

/// Why solve() stopped.
enum class Termination {
  kOptimal,     ///< the tour is proved optimal: exactly for integer costs, within 1e-9 relative for real costs
  kTimeLimit,   ///< the time limit hit: best tour, bound and gap are reported
  kHeuristic,   ///< heuristic method: no proof was attempted
  /// The LP solver failed numerically, or one of its answers failed a check (an integral solution that is not a
  /// tour, an infeasibility without a valid certificate); the bound is still valid, optimality is not claimed.
  kLpFailure,
};

/// "optimal", "time_limit", "heuristic", "lp_failure".
std::string toString(Termination termination);
/// "exact", "heuristic", "auto".
std::string toString(SolveMethod method);

/// Every knob of TspSolver::solve, with its default.
struct TspSolverOptions {
  SolveMethod method = SolveMethod::kAuto;  ///< exact | heuristic | auto
  double time_limit_s = 600.0;              ///< wall-clock limit of the whole solve, seconds, (0, 1e7]
  std::uint64_t seed = 1;                   ///< seed of the heuristic's kicks (same seed, same result)
  /// Lin–Kernighan restarts run in parallel (≥ 1), in both methods: run t gets a seed derived from (seed, t) and
  /// the cheapest tour wins (ties to the lowest t), so the result is the same on every run whenever the kick budget
  /// (normally so in the exact method) rather than the time limit ends the runs. The branch-and-cut after LK is
  /// sequential. 1 = a single LK run; at most kMaxThreads.
  int threads = 1;
  /// LK wall-clock seconds; -1 = automatic: heuristic 0.05 s + 1 ms per city, exact 10 % of time_limit_s (the
  /// exact method's 2n kicks normally end LK first, so its upper bound does not depend on the machine's load).
  double lk_time_limit_s = -1.0;
  long lk_kicks = -1;                       ///< LK kicks; -1 = 10 n (heuristic) or 2 n (exact)
  int auto_exact_max_cities = 1000;         ///< kAuto runs the exact method up to this many cities
  bool blossom_cuts = true;                 ///< separate blossom combs (Padberg–Rao at the root, heuristics)
  /// glibc only: raise the malloc trim/mmap thresholds once per process so the LP solver's per-solve work areas
  /// are reused instead of returned to the kernel (about 1.5× faster exact solves; costs only retained memory).
  /// Off by default: mallopt is process-wide, so only the owner of the process (e.g. the hnav CLI) may opt in.
  bool tune_allocator = false;

  /// True when every field is in range; otherwise false with the reason in *why (when given).
  bool isValid(std::string* why) const;
};

/// What solve() did and found.
struct TspSummary {
  std::string name;                 ///< problem name
  int n = 0;                        ///< cities
  std::string kind;                 ///< "closed", "open" or "fixed-ends"
  std::vector<int> tour;            ///< visiting order (0-based), starting at the start city
  double length = 0.0;              ///< route length of tour
  double lower_bound = 0.0;         ///< proved lower bound on every route of the problem
  double gap = 0.0;                 ///< (length - lower_bound) / length, 0 when optimal
  /// True only when lower_bound proves length optimal (see Termination::kOptimal), and the tour passed the check
  /// that it is a Hamiltonian route of the problem whose length, recomputed from the costs, is `length`.
  bool optimal = false;
  long nodes = 0;                   ///< branch-and-bound nodes processed
  long cuts = 0;                    ///< cuts added to the LP
  double seconds = 0.0;             ///< wall-clock seconds
  double cpu_seconds = 0.0;         ///< process CPU seconds
  double lk_length = 0.0;           ///< length of the Lin–Kernighan tour (the first upper bound)
  double lk_seconds = 0.0;          ///< wall-clock seconds of Lin–Kernighan
  double root_bound = 0.0;          ///< bound of the root LP (exact method)
  double lp_seconds = 0.0;          ///< exact method: CPU seconds of the node LP solves (profile)
  double separation_seconds = 0.0;  ///< exact method: CPU seconds of cut separation (profile)
  double strong_seconds = 0.0;      ///< exact method: CPU seconds of strong branching, its LPs included (profile)
  double root_seconds = 0.0;        ///< exact method: CPU seconds of the search until the root's cutting ended (profile)
  long node_fixed = 0;              ///< exact method: columns fixed in subtrees by node reduced-cost fixing (profile)
  double root_lk_gain = 0.0;        ///< exact method: incumbent shortened by the LK run after the root (profile)
  long lp_rows_max = 0;             ///< exact method: most cut rows in one node LP (profile)
  double lp_rows_mean = 0.0;        ///< exact method: cut rows per node LP solve, on average (profile)
  std::string method;               ///< method actually run: "exact" or "heuristic"
  Termination termination = Termination::kHeuristic;

  /// The CLI's JSON: name, n, length, lower_bound, optimal, gap, tour, seconds, nodes, cuts, and the rest.
  nlohmann::json toJson() const;
  /// Two lines for people: length, bound, gap, proof, time.
  std::string briefReport() const;
};

/// Solves TSP instances exactly or heuristically behind one call.
class TspSolver {
 public:
  using Options = TspSolverOptions;
  using Summary = TspSummary;
  /// Solves `problem`. Throws InputError when options are invalid.
  static TspSummary solve(const TspProblem& problem, const TspSolverOptions& options = {},
                          Progress* progress = nullptr);
};

}  // namespace hnav::tsp
