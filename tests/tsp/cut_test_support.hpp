#pragma once
// Shared by the tests of the exact solver (cut_separation_test.cpp, cut_schedule_test.cpp, incumbent_rules_test.cpp):
// the left-hand side of a row at an LP point, a hand-made fractional point with violated blossoms, and EUC_2D
// instances (rattled grids).

#include <cmath>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "hnav/tsp/problem.hpp"
#include "tsp/core_graph.hpp"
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

/// TSPLIB EUC_2D costs (nint of the distance) between integer points.
inline TspProblem euclideanProblem(const std::vector<std::pair<int, int>>& pts, const char* name) {
  const int n = static_cast<int>(pts.size());
  std::vector<double> costs(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j)
        costs[static_cast<std::size_t>(i) * n + j] =
            std::floor(std::hypot(pts[i].first - pts[j].first, pts[i].second - pts[j].second) + 0.5);
  return TspProblem::fromMatrix(n, std::move(costs), name);
}

/// A side × side lattice of spacing 10, each point moved by up to ±4 per coordinate (many equal costs).
inline TspProblem rattledGridProblem(int side, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> jitter(-4, 4);
  std::vector<std::pair<int, int>> pts;
  for (int i = 0; i < side * side; ++i)
    pts.emplace_back(10 * (i % side) + jitter(rng), 10 * (i / side) + jitter(rng));
  return euclideanProblem(pts, "rattled_grid");
}

/// The tour 0, 1, …, n − 1 of the core graph, a poor start the searches of these tests begin from.
inline std::vector<int> identityTour(const CoreGraph& graph) {
  std::vector<int> tour(static_cast<std::size_t>(graph.n));
  std::iota(tour.begin(), tour.end(), 0);
  return tour;
}

}  // namespace hnav::tsp::detail::cut_test_support
