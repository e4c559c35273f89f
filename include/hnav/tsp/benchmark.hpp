#pragma once
/// @file
/// The TSPLIB benchmark behind `hnav tsp bench`: every instance of a directory solved exactly, beside the
/// known optimum, a Lin–Kernighan run, and Concorde's reference CPU times from issue 3.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/tsp/lin_kernighan.hpp"
#include "hnav/tsp/solver.hpp"

namespace hnav::tsp {

/// One instance's row of the table.
struct BenchmarkRow {
  std::string name;
  int n = 0;
  std::optional<double> known_optimum;     ///< from the optima file
  double length = 0.0;                     ///< exact solver's length
  double lower_bound = 0.0;
  bool proved = false;                     ///< exact solver proved optimality
  bool matches_optimum = false;            ///< length == known optimum (within 1e-9 relative)
  double seconds = 0.0;                    ///< exact solve, wall clock
  double cpu_seconds = 0.0;                ///< exact solve, process CPU
  long nodes = 0;
  long cuts = 0;
  double lk_length = 0.0;                  ///< stand-alone Lin–Kernighan length
  double lk_gap = 0.0;                     ///< (lk_length - optimum) / optimum, optimum = known or proved
  double lk_seconds = 0.0;
  std::optional<double> concorde_seconds;  ///< Concorde 03.12.19 CPU seconds quoted in issue 3
};

/// Settings of the benchmark.
struct BenchmarkOptions {
  TspSolverOptions solver;      ///< exact solve of each instance (method forced to exact)
  LinKernighanOptions lk;       ///< the stand-alone LK run
  std::filesystem::path optima; ///< "name value" per line; empty = DIR/optima.txt when present
  int max_cities = 1000000;     ///< skip larger instances
};

/// Reads "name optimum" lines. Throws InputError with the line on a malformed one.
std::map<std::string, double> readOptima(const std::filesystem::path& file);

/// Concorde's CPU seconds for the instances issue 3 quotes (kroA100, ch130, a280, kroA200, d198, lin318, pcb442).
std::optional<double> concordeReferenceSeconds(const std::string& name);

/// Solves every .tsp/.atsp file in dir (sorted by size, then name). Throws InputError for a missing dir.
std::vector<BenchmarkRow> runTsplibBenchmark(const std::filesystem::path& dir, const BenchmarkOptions& options,
                                             Progress* progress = nullptr);

/// The rows as a JSON array of objects.
nlohmann::json benchmarkToJson(const std::vector<BenchmarkRow>& rows);
/// The rows as a markdown table (also what the CLI prints).
std::string benchmarkToMarkdown(const std::vector<BenchmarkRow>& rows);

}  // namespace hnav::tsp
