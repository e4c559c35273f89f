#pragma once
/// @file
/// The TSPLIB benchmark behind `hnav tsp bench`: every instance of a directory solved exactly, beside the
/// known optimum, a Lin–Kernighan run, optionally the user's own Concorde binary run right after ours on the same
/// instance (measured here), and Concorde's CPU times quoted in issue 3 (reference figures from another machine,
/// never measured by this code and kept apart from the measured ones).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/tsp/concorde.hpp"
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
  /// length == known optimum (within 1e-9 relative); nullopt when no optimum is known.
  std::optional<bool> matches_optimum;
  double seconds = 0.0;                    ///< exact solve, wall clock
  double cpu_seconds = 0.0;                ///< exact solve, process CPU
  long nodes = 0;
  long cuts = 0;
  double lk_length = 0.0;                  ///< stand-alone Lin–Kernighan length
  double lk_gap = 0.0;                     ///< (lk_length - optimum) / optimum, optimum = known or proved
  double lk_seconds = 0.0;
  std::optional<ConcordeRun> concorde;     ///< --concorde: the user's Concorde on this instance, measured here
  std::optional<bool> concorde_matches;    ///< Concorde's length == ours (to its printed 2 decimals)
  std::string concorde_skipped;            ///< why Concorde was not run on this instance (e.g. asymmetric), or ""
  /// Reference figure, not measured: Concorde 03.12.19's CPU seconds as quoted in issue 3 (kConcordeReferenceSource).
  std::optional<double> reference_concorde_cpu_seconds;
};

/// Where reference_concorde_cpu_seconds come from.
inline constexpr const char* kConcordeReferenceSource =
    "hnav issue 3: Concorde 03.12.19 with libqsopt-ex, CPU seconds measured on another machine; quoted, not "
    "measured in this run";

/// Settings of the benchmark.
struct BenchmarkOptions {
  TspSolverOptions solver;      ///< exact solve of each instance (method forced to exact)
  LinKernighanOptions lk;       ///< the stand-alone LK run
  std::filesystem::path optima; ///< "name value" per line; empty = DIR/optima.txt when present
  int max_cities = kMaxCities;  ///< skip larger instances (1..kMaxCities)
  /// A Concorde binary to run on every symmetric instance right after ours (empty = none). Its time limit is
  /// solver.time_limit_s.
  std::filesystem::path concorde;

  /// True when every field is in range (solver and lk included, and concorde, when given, an executable file);
  /// otherwise false with the reason in *why (when given).
  bool isValid(std::string* why) const;
};

/// Reads "name optimum" lines. Throws InputError with the line on a malformed one.
std::map<std::string, double> readOptima(const std::filesystem::path& file);

/// Concorde's CPU seconds for the instances issue 3 quotes (kroA100, ch130, a280, kroA200, d198, lin318, pcb442).
std::optional<double> concordeReferenceSeconds(const std::string& name);

/// Solves every .tsp/.atsp file in dir (sorted by size, then name). Throws InputError for a missing dir, invalid
/// options, a malformed instance or optima file, and a Concorde binary that fails (naming its path).
std::vector<BenchmarkRow> runTsplibBenchmark(const std::filesystem::path& dir, const BenchmarkOptions& options,
                                             Progress* progress = nullptr);

/// The failures of a benchmark's success criterion, one line each: a proved length that differs from the known
/// optimum, or from the length Concorde printed. Empty when every row passes (`hnav tsp bench` exits 4 otherwise).
std::vector<std::string> benchmarkFailures(const std::vector<BenchmarkRow>& rows);

/// The rows as a JSON array of objects: measured Concorde figures under "concorde", quoted ones under
/// "concorde_reference" (with their source); matches_optimum is null when no optimum is known.
nlohmann::json benchmarkToJson(const std::vector<BenchmarkRow>& rows);
/// The rows as a markdown table (also what the CLI prints).
std::string benchmarkToMarkdown(const std::vector<BenchmarkRow>& rows);

}  // namespace hnav::tsp
