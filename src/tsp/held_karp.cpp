#include "hnav/tsp/held_karp.hpp"

#include <limits>

#include "hnav/core/error.hpp"

namespace hnav::tsp {

HeldKarpResult heldKarp(const TspProblem& problem) {
  const int n = problem.size();
  if (n > kHeldKarpMaxCities) {
    throw InputError(problem.name(), "Held-Karp handles at most " + std::to_string(kHeldKarpMaxCities) +
                                         " cities, got " + std::to_string(n));
  }
  const int s = problem.start();
  HeldKarpResult result;
  if (n == 1) {
    result.route = {s};
    return result;
  }
  // Cities other than the start, indexed 0..m-1.
  std::vector<int> others;
  for (int c = 0; c < n; ++c) {
    if (c != s) others.push_back(c);
  }
  const int m = n - 1;
  const std::size_t full = (std::size_t{1} << m) - 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dp((full + 1) * m, inf);
  std::vector<signed char> parent((full + 1) * m, -1);
  for (int j = 0; j < m; ++j) dp[(std::size_t{1} << j) * m + j] = problem.cost(s, others[j]);
  for (std::size_t mask = 1; mask <= full; ++mask) {
    for (int j = 0; j < m; ++j) {
      if ((mask & (std::size_t{1} << j)) == 0) continue;
      const double base = dp[mask * m + j];
      if (base == inf) continue;
      for (int k = 0; k < m; ++k) {
        if ((mask & (std::size_t{1} << k)) != 0) continue;
        const std::size_t next = mask | (std::size_t{1} << k);
        const double v = base + problem.cost(others[j], others[k]);
        if (v < dp[next * m + k]) {
          dp[next * m + k] = v;
          parent[next * m + k] = static_cast<signed char>(j);
        }
      }
    }
  }
  int last = -1;
  double best = inf;
  for (int j = 0; j < m; ++j) {
    if (problem.kind() == TourKind::kFixedEnds && others[j] != problem.end()) continue;
    double v = dp[full * m + j];
    if (problem.kind() == TourKind::kClosed) v += problem.cost(others[j], s);
    if (v < best) {
      best = v;
      last = j;
    }
  }
  std::vector<int> reversed;
  std::size_t mask = full;
  for (int j = last; j >= 0;) {
    reversed.push_back(others[j]);
    const int p = parent[mask * m + j];
    mask &= ~(std::size_t{1} << j);
    j = p;
  }
  result.route.push_back(s);
  result.route.insert(result.route.end(), reversed.rbegin(), reversed.rend());
  result.length = problem.routeLength(result.route);
  return result;
}

}  // namespace hnav::tsp
