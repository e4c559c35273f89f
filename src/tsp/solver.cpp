#include "hnav/tsp/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "hnav/core/error.hpp"
#include "hnav/tsp/held_karp.hpp"
#include "tsp/branch_and_cut.hpp"
#include "tsp/core_graph.hpp"
#include "tsp/lk_core.hpp"

namespace hnav::tsp {

std::string toString(Termination termination) {
  switch (termination) {
    case Termination::kOptimal: return "optimal";
    case Termination::kTimeLimit: return "time_limit";
    case Termination::kHeuristic: return "heuristic";
    case Termination::kLpFailure: return "lp_failure";
  }
  return "unknown";
}

std::string toString(SolveMethod method) {
  switch (method) {
    case SolveMethod::kExact: return "exact";
    case SolveMethod::kHeuristic: return "heuristic";
    case SolveMethod::kAuto: return "auto";
  }
  return "unknown";
}

bool TspSolverOptions::isValid(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (method != SolveMethod::kExact && method != SolveMethod::kHeuristic && method != SolveMethod::kAuto) {
    return fail("method must be exact, heuristic or auto");
  }
  if (!(time_limit_s > 0.0 && time_limit_s <= kMaxTimeLimitSeconds)) {
    return fail("time_limit_s must be a number of seconds in (0, 1e7]");
  }
  if (threads < 1 || threads > kMaxThreads) return fail("threads must be in 1.." + std::to_string(kMaxThreads));
  if (lk_time_limit_s != -1.0 && !(lk_time_limit_s > 0.0 && lk_time_limit_s <= kMaxTimeLimitSeconds)) {
    return fail("lk_time_limit_s must be a number of seconds in (0, 1e7] or -1");
  }
  if (lk_kicks < -1) return fail("lk_kicks must be non-negative or -1");
  if (auto_exact_max_cities < 1) return fail("auto_exact_max_cities must be at least 1");
  return true;
}

nlohmann::json TspSummary::toJson() const {
  nlohmann::json j;
  j["name"] = name;
  j["n"] = n;
  j["kind"] = kind;
  j["length"] = length;
  j["lower_bound"] = lower_bound;
  j["optimal"] = optimal;
  j["gap"] = gap;
  j["tour"] = tour;
  j["seconds"] = seconds;
  j["cpu_seconds"] = cpu_seconds;
  j["nodes"] = nodes;
  j["cuts"] = cuts;
  j["lk_length"] = lk_length;
  j["lk_seconds"] = lk_seconds;
  j["root_bound"] = root_bound;
  j["lp_seconds"] = lp_seconds;
  j["separation_seconds"] = separation_seconds;
  j["strong_seconds"] = strong_seconds;
  j["root_seconds"] = root_seconds;
  j["node_fixed"] = node_fixed;
  j["root_lk_gain"] = root_lk_gain;
  j["lp_rows_max"] = lp_rows_max;
  j["lp_rows_mean"] = lp_rows_mean;
  j["method"] = method;
  j["termination"] = toString(termination);
  return j;
}

std::string TspSummary::briefReport() const {
  std::ostringstream out;
  out.precision(10);
  out << name << " (" << n << " cities, " << kind << "): length " << length << ", lower bound " << lower_bound
      << ", gap " << gap * 100.0 << " %, " << (optimal ? "proved optimal" : "not proved optimal") << "\n";
  out << "  " << method << ": " << toString(termination) << ", " << nodes << " nodes, " << cuts << " cuts, ";
  out.precision(3);
  out << seconds << " s; Lin-Kernighan ";
  out.precision(10);
  out << lk_length;
  out.precision(3);
  out << " in " << lk_seconds << " s";
  return out.str();
}

namespace {

/// The trivial bound of a heuristic run: every city is left by its cheapest edge (0 for paths' last city).
double trivialBound(const TspProblem& p) {
  if (p.size() == 1) return 0.0;
  double total = 0.0;
  double largest = 0.0;
  for (int i = 0; i < p.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < p.size(); ++j)
      if (i != j) best = std::min(best, p.cost(i, j));
    total += best;
    largest = std::max(largest, best);
  }
  return p.kind() == TourKind::kClosed ? total : total - largest;
}

void tuneAllocatorOnce() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TOP_PAD, 16 * 1024 * 1024);
    mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);
  });
#endif
}

}  // namespace

TspSummary TspSolver::solve(const TspProblem& problem, const TspSolverOptions& options, Progress* progress) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("TspSolverOptions", why);
  Stopwatch watch;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                             std::chrono::duration<double>(options.time_limit_s));
  const int n = problem.size();
  TspSummary s;
  s.name = problem.name();
  s.n = n;
  s.kind = toString(problem.kind());
  const bool exact = options.method == SolveMethod::kExact ||
                     (options.method == SolveMethod::kAuto && n <= options.auto_exact_max_cities);
  s.method = exact ? "exact" : "heuristic";
  auto finish = [&]() {
    // Every reported route is checked (a permutation from the start, ending at the end city for fixed ends) and
    // its length recomputed from the problem's costs; a failure here is a bug, not bad input.
    std::string invalid;
    if (!problem.isValidRoute(s.tour, &invalid)) {
      throw std::logic_error("tsp solver produced an invalid route: " + invalid);
    }
    s.length = problem.routeLength(s.tour);
    s.gap = s.length > 0.0 ? std::max(0.0, (s.length - s.lower_bound) / s.length) : 0.0;
    if (s.optimal) s.gap = std::max(0.0, s.gap);
    s.seconds = watch.wallSeconds();
    s.cpu_seconds = watch.cpuSeconds();
    if (progress != nullptr) progress->finish();
    return s;
  };
  if (n <= 3) {  // every route is enumerated
    const HeldKarpResult hk = heldKarp(problem);
    s.tour = hk.route;
    s.lower_bound = hk.length;
    s.lk_length = hk.length;
    s.optimal = true;
    s.termination = Termination::kOptimal;
    return finish();
  }
  const detail::Reduction reduction(problem);
  const detail::CoreGraph& graph = reduction.graph();
  detail::LkParams lk;
  lk.seed = options.seed;
  lk.max_kicks = options.lk_kicks;
  // Exact: the 2n kicks end LK long before its cap of 10 % of the limit, so the upper bound (and with it the whole
  // search) does not depend on the machine's load. Heuristic: 0.05 s + 1 ms per city.
  lk.time_limit_s = options.lk_time_limit_s > 0.0 ? options.lk_time_limit_s
                    : exact                      ? 0.1 * options.time_limit_s
                                                 : std::min(0.05 + 0.001 * graph.n, options.time_limit_s);
  if (exact && options.lk_kicks < 0) lk.max_kicks = 2L * graph.n;
  if (progress != nullptr) progress->update(0.0, "lin-kernighan");
  Stopwatch lk_watch;
  const detail::LkOutcome heuristic =
      detail::improveTourParallel(graph, reduction.toCore(detail::nearestNeighbourRoute(problem)), lk, options.threads);
  s.lk_seconds = lk_watch.wallSeconds();
  s.tour = reduction.fromCore(heuristic.tour);
  s.lk_length = problem.routeLength(s.tour);
  if (!exact) {
    s.lower_bound = std::min(trivialBound(problem), s.lk_length);
    s.termination = Termination::kHeuristic;
    return finish();
  }
  if (options.tune_allocator) tuneAllocatorOnce();
  detail::BranchCutParams bc;
  bc.deadline = deadline;
  bc.blossoms = options.blossom_cuts;
  bc.progress = progress;
  if (graph.forced.empty()) {
    // Strong branching pays on plain symmetric instances but not on the 2n-node ATSP transformation, whose forced
    // edges make short dual solves poor guides (p43 needs 327 nodes with it, 117 without). Candidates are subtour
    // sets x(δ(S)) = 2 or ≥ 4 as well as edges, as Concorde branches on cuts (node counts: docs/benchmarks.md).
    bc.strong_candidates = 5;
    bc.strong_sets = 10;
    bc.strong_iterations = 15;
    bc.strong_max_depth = 30;
    // Padberg–Rao and path-tooth combs at every depth make the trees smaller; below the root each cutting round
    // adds at most the 10 most violated combs, none violated by less than 0.1, and a node drops its slack rows at
    // once when it branches or ends, the LP keeping at most 100 unpinned combs; what leaves goes to the cut pool,
    // searched below the root before the separators (a violated pooled row spares that round's blossom
    // separation). Strong branching's edge children use CLP's hot start (the default of BranchCutParams). The
    // product rule (`strong_product`) stays off, and so do the filtered pool take (`pool_take_filtered`) and the
    // exact-separation stop (`exact_stop_fraction`): on report seeds 56–60 they took 166.2 → 194.5 s CPU
    // (docs/benchmarks.md, "Strong branching's hot start and capped rows", "The cut pool below the root" and
    // "Stopping exact separation below the root", issue 20). Below the root a node whose violated pooled rows are
    // all combs violated by less than 0.2 branches at once and drops them from the pool (`pool_weak_violation`;
    // main's pool did this by accident with 0.1): tuning seeds 1–5 210.8 → 181.0 s CPU ("Cheap branching on a
    // weak pool").
    bc.exact_blossom_max_depth = 1000000;
    bc.deep_comb_limit = 10;
    bc.deep_comb_min_violation = 0.1;
    bc.deep_purge = true;
    bc.purge_on_exit = true;
    bc.deep_row_limit = 100;
    bc.cut_pool = true;
    bc.pool_min_depth = 1;
    bc.pool_weak_violation = 0.2;
    // Once the root is cut, LK from the incumbent with 3 n kicks on the root's least reduced-cost edges
    // (`root_lk_kicks`): the start's 2 n kicks end up to 1 % above the optimum, above the root gap on 14 of the 25
    // generated tuning instances, and a depth-first search prunes little until its incumbent is near the optimum.
    // Tuning seeds 1–5 + pr76, ch130, a280: 88.5 → 81.1 and 90.1 → 82.0 s CPU in two runs; report seeds 66–70
    // 133.8 → 133.0 s, over target 3 → 2 of 25 (docs/benchmarks.md, "A second upper bound after the root").
    // Node reduced-cost fixing (`node_fixing`) stays off: its slow LPs came from infeasible children growing the LP
    // to every edge, which Farkas pricing (`farkas_pricing`, on for every search) now prevents, but on the tuning set
    // it still took drill/200/4 from 2.9 to 4.3 s (trees larger, 93 → 125 nodes), and fixing to 0 only
    // (`node_fix_ones` false) uniform/300/4 from 21.6 to 31.1 s (docs/benchmarks.md, "Why node fixing saved no CPU").
    bc.root_lk_kicks = 3;
  }
  const detail::BranchCutOutcome outcome = detail::branchAndCut(graph, heuristic.tour, bc);
  s.tour = reduction.fromCore(outcome.tour);
  s.nodes = outcome.nodes;
  s.cuts = outcome.cuts;
  s.root_bound = outcome.root_bound;
  s.lp_seconds = outcome.lp_seconds;
  s.separation_seconds = outcome.separation_seconds;
  s.strong_seconds = outcome.strong_seconds;
  s.root_seconds = outcome.root_seconds;
  s.node_fixed = outcome.node_fixed;
  s.root_lk_gain = outcome.root_lk_gain;
  s.lp_rows_max = outcome.lp_rows_max;
  s.lp_rows_mean = outcome.lp_rows_mean;
  s.optimal = outcome.optimal;
  const double length = problem.routeLength(s.tour);
  s.lower_bound = std::min(length, outcome.lower_bound);
  s.termination = outcome.optimal      ? Termination::kOptimal
                  : outcome.lp_failure ? Termination::kLpFailure
                                       : Termination::kTimeLimit;
  return finish();
}

}  // namespace hnav::tsp
