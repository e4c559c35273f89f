#pragma once
/// @file
/// Runs a user's own Concorde binary (https://www.math.uwaterloo.ca/tsp/concorde/) on an instance, so that
/// `hnav tsp bench --concorde PATH` can time it beside hnav's solver in the same run on the same machine. Concorde
/// is not shipped or linked (its licence forbids redistribution); it is an external program started with fork/exec.

#include <filesystem>
#include <string>
#include <string_view>

#include "hnav/tsp/problem.hpp"

namespace hnav::tsp {

/// What one Concorde run printed and cost.
struct ConcordeRun {
  double length = 0.0;            ///< the "Optimal Solution:" line (problem units)
  double reported_seconds = 0.0;  ///< the "Total Running Time:" line, Concorde's own figure
  double cpu_seconds = 0.0;       ///< user + system CPU seconds of the process and its children, from wait4
  double wall_seconds = 0.0;      ///< wall-clock seconds from start to exit
};

/// Reads Concorde's standard output: "Optimal Solution: <length>" and "Total Running Time: <s> (seconds)" (the
/// cpu_seconds and wall_seconds fields stay 0). Throws InputError(source, …) when either line is missing or bad.
ConcordeRun parseConcordeOutput(std::string_view text, const std::string& source);

/// Largest edge length Concorde takes: its lengths are 32-bit ints.
inline constexpr double kConcordeMaxCost = 2147483647.0;

/// The largest cost of the problem (0 for one city).
double largestCost(const TspProblem& problem);

/// True when `path` names an existing regular file this process may execute.
bool isExecutableFile(const std::filesystem::path& path);

/// Writes `problem` (symmetric, integer costs: what Concorde takes) as a TSPLIB EXPLICIT UPPER_ROW file in a fresh
/// temporary directory, runs `binary -x -o tour.sol instance.tsp` there with the directory as working directory,
/// waits at most time_limit_s (then kills it), measures its CPU time with wait4, parses its output and removes the
/// directory. Throws InputError naming `binary` when it is not executable, cannot start, exits with a failure
/// status or a signal, runs out of time, or prints no solution; InputError naming the problem when its costs are
/// asymmetric, not integers or above kConcordeMaxCost.
ConcordeRun runConcorde(const std::filesystem::path& binary, const TspProblem& problem, double time_limit_s);

}  // namespace hnav::tsp
