#pragma once
/// @file
/// TSPLIB 95 reader (TSP and ATSP) and `.tour` writer. Distances follow the TSPLIB 95 specification exactly
/// (nint rounding, ATT pseudo-Euclidean, GEO with PI = 3.141592 and truncated degrees). Every malformed file
/// throws hnav::InputError naming the file and the line.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hnav/tsp/problem.hpp"

namespace hnav::tsp {

/// Limits of the reader.
struct TsplibOptions {
  /// Largest DIMENSION accepted; the dense cost matrix holds DIMENSION² doubles.
  int max_dimension = 20000;
};

/// Parses TSPLIB text; `source` names it in errors (usually the file path).
TspProblem parseTsplib(std::string_view text, const std::string& source, const TsplibOptions& options = {});

/// Reads and parses a TSPLIB file (.tsp or .atsp).
TspProblem readTsplib(const std::filesystem::path& path, const TsplibOptions& options = {});

/// The TSPLIB 95 distance functions on coordinates, exposed for tests. `type` is EUC_2D, CEIL_2D, MAN_2D,
/// MAX_2D, ATT or GEO; throws InputError("EDGE_WEIGHT_TYPE", …) for any other.
double tsplibDistance(std::string_view type, double xi, double yi, double xj, double yj);

/// Formats a route (0-based cities) as a TSPLIB `.tour` document (1-based, -1 terminated, EOF).
std::string formatTour(const std::string& name, const std::vector<int>& route, double length);

/// Writes formatTour(...) atomically to path.
void writeTour(const std::filesystem::path& path, const std::string& name, const std::vector<int>& route,
               double length);

/// Reads a TSPLIB `.tour` file back as 0-based cities (for round trips and checking published optimal tours).
std::vector<int> readTour(const std::filesystem::path& path);

}  // namespace hnav::tsp
