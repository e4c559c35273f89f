#pragma once
// Shared by the cut tests of the exact solver (cut_separation_test.cpp, cut_schedule_test.cpp): the left-hand side
// of a row at an LP point and a hand-made fractional point with violated blossoms.

#include <utility>
#include <vector>

#include "tsp/cuts.hpp"

namespace hnav::tsp::detail::cut_test_support {

using Edges = std::vector<std::pair<int, int>>;

/// Σ_e a_e x_e of a row at the LP point x over edges.
inline double rowLhs(const CutRow& row, const Edges& edges, const std::vector<double>& x) {
  double lhs = 0.0;
  for (std::size_t j = 0; j < edges.size(); ++j) lhs += x[j] * coefficient(row, edges[j].first, edges[j].second);
  return lhs;
}

/// Two triangles {0,1,2}, {3,4,5} of x = 1/2 joined by the 1-edges 0–3, 1–4 and a 1-path 2–6–7–5.
inline std::pair<Edges, std::vector<double>> twoTriangles() {
  const Edges edges{{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}, {0, 3}, {1, 4}, {2, 6}, {6, 7}, {5, 7}};
  const std::vector<double> x{0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1, 1};
  return {edges, x};
}

}  // namespace hnav::tsp::detail::cut_test_support
