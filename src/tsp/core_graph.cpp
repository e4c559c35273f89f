#include "tsp/core_graph.hpp"

#include <algorithm>
#include <stdexcept>

namespace hnav::tsp::detail {

double CoreGraph::tourCost(const std::vector<int>& tour) const {
  double total = 0.0;
  for (std::size_t k = 0; k < tour.size(); ++k) total += c(tour[k], tour[(k + 1) % tour.size()]);
  return total;
}

void Reduction::addForced(int a, int b) {
  graph_.forced.emplace_back(std::min(a, b), std::max(a, b));
  auto put = [&](int u, int v) {
    auto& mates = graph_.forced_mates[u];
    if (mates[0] < 0) {
      mates[0] = v;
    } else {
      mates[1] = v;
    }
  };
  put(a, b);
  put(b, a);
}

Reduction::Reduction(const TspProblem& problem) : problem_(problem) {
  const int n = problem.size();
  const int s = problem.start();
  asymmetric_ = !problem.symmetric();
  dummy_ = problem.kind() == TourKind::kOpenFromStart && n > 1;
  m_ = n + (dummy_ ? 1 : 0);
  // Directed closed instance d(i, j) on m_ cities with forced arcs.
  std::vector<double> d(static_cast<std::size_t>(m_) * m_, kForbidden);
  auto at = [&](int i, int j) -> double& { return d[static_cast<std::size_t>(i) * m_ + j]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) at(i, j) = problem.cost(i, j);
  std::vector<std::pair<int, int>> forced_arcs;
  if (dummy_) {
    const int z = n;
    for (int j = 0; j < n; ++j) at(j, z) = 0.0;
    at(z, s) = 0.0;
    if (!asymmetric_) {
      for (int j = 0; j < n; ++j) at(z, j) = 0.0;  // symmetric: the dummy may follow any end city
    }
    forced_arcs.emplace_back(z, s);
  } else if (problem.kind() == TourKind::kFixedEnds && n > 1) {
    at(problem.end(), s) = 0.0;
    if (!asymmetric_) at(s, problem.end()) = 0.0;
    forced_arcs.emplace_back(problem.end(), s);
  }
  graph_.integral = problem.integerCosts();
  if (!asymmetric_) {
    graph_.n = m_;
    graph_.cost = std::move(d);
    graph_.forced_mates.assign(m_, {-1, -1});
    for (auto [a, b] : forced_arcs) addForced(a, b);
  } else {
    const int m = m_;
    graph_.n = 2 * m;
    graph_.cost.assign(static_cast<std::size_t>(2 * m) * (2 * m), kForbidden);
    graph_.forced_mates.assign(2 * m, {-1, -1});
    auto setEdge = [&](int a, int b, double v) {
      graph_.cost[static_cast<std::size_t>(a) * (2 * m) + b] = v;
      graph_.cost[static_cast<std::size_t>(b) * (2 * m) + a] = v;
    };
    for (int i = 0; i < m; ++i) {
      setEdge(i, m + i, 0.0);
      addForced(i, m + i);
      for (int j = 0; j < m; ++j)
        if (i != j && at(i, j) < kForbidden) setEdge(m + i, j, at(i, j));
    }
    for (auto [a, b] : forced_arcs) addForced(m + a, b);
  }
  for (int i = 0; i < graph_.n; ++i) graph_.cost[static_cast<std::size_t>(i) * graph_.n + i] = kForbidden;
}

std::vector<int> Reduction::toCore(const std::vector<int>& route) const {
  std::vector<int> cities = route;
  if (dummy_) cities.push_back(problem_.size());
  if (!asymmetric_) return cities;
  std::vector<int> tour;
  tour.reserve(2 * cities.size());
  for (int c : cities) {
    tour.push_back(c);
    tour.push_back(m_ + c);
  }
  return tour;
}

std::vector<int> Reduction::fromCore(const std::vector<int>& tour) const {
  const int len = static_cast<int>(tour.size());
  std::vector<int> cyc;  // directed cyclic order of the m_ cities
  if (!asymmetric_) {
    cyc = tour;
  } else {
    // Orient so that every in-node is followed by its out-node.
    int k0 = 0;
    while (tour[k0] >= m_) ++k0;
    const int step = tour[(k0 + 1) % len] == m_ + tour[k0] ? 1 : len - 1;
    for (int k = 0, pos = k0; k < len; ++k, pos = (pos + step) % len) {
      if (tour[pos] < m_) cyc.push_back(tour[pos]);
    }
  }
  const int m = static_cast<int>(cyc.size());
  if (m != m_) throw std::logic_error("core tour has the wrong size");
  const int s = problem_.start();
  const int ps = static_cast<int>(std::find(cyc.begin(), cyc.end(), s) - cyc.begin());
  int step = 1;
  if (!asymmetric_ && m > 2) {
    // Walk away from the forced neighbour (dummy or fixed end); closed tours keep the stored direction.
    int avoid = -1;
    if (dummy_) avoid = problem_.size();
    if (problem_.kind() == TourKind::kFixedEnds) avoid = problem_.end();
    if (avoid >= 0 && cyc[(ps + 1) % m] == avoid) step = m - 1;
  }
  std::vector<int> route;
  for (int k = 0, pos = ps; k < m; ++k, pos = (pos + step) % m) {
    if (dummy_ && cyc[pos] == problem_.size()) continue;
    route.push_back(cyc[pos]);
  }
  return route;
}

std::vector<int> nearestNeighbourRoute(const TspProblem& problem) {
  const int n = problem.size();
  std::vector<char> used(n, 0);
  std::vector<int> route{problem.start()};
  used[problem.start()] = 1;
  const bool fixed_end = problem.kind() == TourKind::kFixedEnds && n > 1;
  if (fixed_end) used[problem.end()] = 1;
  while (static_cast<int>(route.size()) < n - (fixed_end ? 1 : 0)) {
    const int a = route.back();
    int best = -1;
    for (int b = 0; b < n; ++b) {
      if (used[b] == 0 && (best < 0 || problem.cost(a, b) < problem.cost(a, best))) best = b;
    }
    used[best] = 1;
    route.push_back(best);
  }
  if (fixed_end) route.push_back(problem.end());
  return route;
}

}  // namespace hnav::tsp::detail
