#pragma once
/// @file
/// Lin–Kernighan style heuristic (ch. 5.6): LK flip chains over k-nearest candidate lists with don't-look bits,
/// or-opt segment moves, and segment double-bridge kicks; deterministic for a given seed. Handles every
/// TourKind and asymmetric costs (through the 2n-node symmetric transformation).

#include <cstdint>
#include <string>
#include <vector>

#include "hnav/tsp/problem.hpp"

namespace hnav::tsp {

/// Longest time limit any tsp option accepts, in seconds (about 116 days): beyond it the deadline arithmetic of
/// std::chrono would overflow.
inline constexpr double kMaxTimeLimitSeconds = 1e7;
/// Most parallel Lin–Kernighan restarts any tsp option accepts.
inline constexpr int kMaxThreads = 256;

/// Settings of the heuristic.
struct LinKernighanOptions {
  int neighbours = 10;        ///< candidate list length k (k nearest by cost), 1..kMaxCities
  long max_kicks = -1;        ///< kicks after the first local optimum (≥ 0); -1 = 10 n
  double time_limit_s = 1.0;  ///< wall-clock limit in seconds, in (0, kMaxTimeLimitSeconds]
  std::uint64_t seed = 1;     ///< seed of the kicks (same seed, same tour)
  int threads = 1;            ///< parallel restarts (1..kMaxThreads), best tour wins; see TspSolverOptions::threads
  /// Starting route (valid for the problem, checked by linKernighan); empty = nearest neighbour from the start.
  std::vector<int> initial_route;

  /// True when every field is in range; otherwise false with the reason in *why (when given).
  bool isValid(std::string* why) const;
};

/// What the heuristic found.
struct LinKernighanResult {
  std::vector<int> route;  ///< visiting order starting at problem.start()
  double length = 0.0;     ///< problem.routeLength(route)
  long kicks = 0;          ///< kicks tried
  double seconds = 0.0;    ///< wall-clock seconds
};

/// Runs the heuristic. Throws InputError when the options are invalid or options.initial_route is given but is not
/// a valid route of the problem.
LinKernighanResult linKernighan(const TspProblem& problem, const LinKernighanOptions& options = {});

}  // namespace hnav::tsp
