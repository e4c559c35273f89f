#pragma once
/// @file
/// Held–Karp dynamic programming: the exact optimum of small instances (n ≤ 16) in O(2^n n²), independent of
/// the LP machinery, so tests can check the branch-and-cut solver against it.

#include <vector>

#include "hnav/tsp/problem.hpp"

namespace hnav::tsp {

/// An optimal route and its length.
struct HeldKarpResult {
  std::vector<int> route;  ///< visiting order, starting at problem.start()
  double length = 0.0;     ///< problem.routeLength(route)
};

/// Largest n heldKarp accepts.
inline constexpr int kHeldKarpMaxCities = 16;

/// Solves any TourKind of `problem` exactly. Throws InputError when n > kHeldKarpMaxCities.
HeldKarpResult heldKarp(const TspProblem& problem);

}  // namespace hnav::tsp
