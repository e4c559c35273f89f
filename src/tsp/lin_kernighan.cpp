#include "hnav/tsp/lin_kernighan.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"
#include "tsp/core_graph.hpp"
#include "tsp/lk_core.hpp"

namespace hnav::tsp {

bool LinKernighanOptions::isValid(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (neighbours < 1 || neighbours > kMaxCities) return fail("neighbours must be in 1.." + std::to_string(kMaxCities));
  if (max_kicks < -1) return fail("max_kicks must be non-negative or -1");
  if (!(time_limit_s > 0.0 && time_limit_s <= kMaxTimeLimitSeconds)) {
    return fail("time_limit_s must be a number of seconds in (0, 1e7]");
  }
  if (threads < 1 || threads > kMaxThreads) return fail("threads must be in 1.." + std::to_string(kMaxThreads));
  return true;
}

LinKernighanResult linKernighan(const TspProblem& problem, const LinKernighanOptions& options) {
  std::string invalid;
  if (!options.isValid(&invalid)) throw InputError("LinKernighanOptions", invalid);
  Stopwatch watch;
  std::vector<int> route = options.initial_route;
  if (route.empty()) {
    route = detail::nearestNeighbourRoute(problem);
  } else {
    std::string why;
    if (!problem.isValidRoute(route, &why)) throw InputError("initial_route", why);
  }
  const detail::Reduction reduction(problem);
  detail::LkParams params;
  params.neighbours = options.neighbours;
  params.max_kicks = options.max_kicks;
  params.time_limit_s = options.time_limit_s;
  params.seed = options.seed;
  const detail::LkOutcome outcome =
      detail::improveTourParallel(reduction.graph(), reduction.toCore(route), params, options.threads);
  LinKernighanResult result;
  result.route = reduction.fromCore(outcome.tour);
  result.length = problem.routeLength(result.route);
  result.kicks = outcome.kicks;
  result.seconds = watch.wallSeconds();
  return result;
}

}  // namespace hnav::tsp
