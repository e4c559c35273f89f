// Uses hnav::core and hnav::tsp from an installed hnav: solves a 4 × 5 grid of cities one metre apart, whose
// optimal closed tour is 20 m (a grid with an even number of points has a tour of unit steps only, and no tour
// is shorter than one unit step per city), and measures the grid's diagonal with core's geometry.
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/geometry.hpp"
#include "hnav/tsp/solver.hpp"

int main() {
  std::vector<Eigen::Vector2d> cities;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 5; ++x) cities.emplace_back(x, y);
  }
  const hnav::tsp::TspProblem problem = hnav::tsp::TspProblem::fromPoints(cities, "grid4x5");
  hnav::tsp::TspSolverOptions options;
  options.method = hnav::tsp::SolveMethod::kExact;
  options.seed = 1;
  const hnav::tsp::TspSummary summary = hnav::tsp::TspSolver::solve(problem, options);
  const double diagonal = hnav::distance(cities.front(), cities.back());
  const bool ok = summary.optimal && std::abs(summary.length - 20.0) < 1e-9 && problem.isValidRoute(summary.tour) &&
                  std::abs(diagonal - 5.0) < 1e-12;
  std::printf("hnav_consumer: %s: length %.6f (optimal: %s), expected 20\n", ok ? "ok" : "FAILED", summary.length,
              summary.optimal ? "yes" : "no");
  return ok ? 0 : 1;
}
