#pragma once
/// @file
/// TSPLIB 95 reader (TSP and ATSP) and `.tour` writer. Distances follow the TSPLIB 95 specification exactly
/// (nint rounding, ATT pseudo-Euclidean, GEO with PI = 3.141592 and truncated degrees). Every malformed file
/// throws hnav::InputError naming the file and the line. Numeric limits (see problem.hpp): DIMENSION ≤ kMaxCities,
/// checked before anything of size DIMENSION² is allocated; |coordinate| ≤ kMaxCoordinate (1e9); every off-diagonal
/// EXPLICIT weight in 0..2^50 / DIMENSION; NaN and infinities are not numbers.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hnav/tsp/problem.hpp"

namespace hnav::tsp {

/// Limits of the reader.
struct TsplibOptions {
  /// Largest DIMENSION accepted (1..kMaxCities); the dense cost matrix holds DIMENSION² doubles.
  int max_dimension = kMaxCities;

  /// True when every field is in range; otherwise false with the reason in *why (when given).
  bool isValid(std::string* why) const;
};

/// Parses TSPLIB text; `source` names it in errors (usually the file path). Throws InputError for a malformed
/// document and for invalid options.
TspProblem parseTsplib(std::string_view text, const std::string& source, const TsplibOptions& options = {});

/// Reads and parses a TSPLIB file (.tsp or .atsp).
TspProblem readTsplib(const std::filesystem::path& path, const TsplibOptions& options = {});

/// The TSPLIB 95 distance functions on coordinates, exposed for tests. `type` is EUC_2D, CEIL_2D, MAN_2D,
/// MAX_2D, ATT or GEO; throws InputError("EDGE_WEIGHT_TYPE", …) for any other.
double tsplibDistance(std::string_view type, double xi, double yi, double xj, double yj);

/// Formats an instance as a TSPLIB EXPLICIT document that parseTsplib reads back to the same costs: TYPE TSP with
/// UPPER_ROW weights when symmetric, ATSP with a FULL_MATRIX (zero diagonal) otherwise; 17 significant digits.
std::string formatTsplib(const TspProblem& problem);

/// Formats a route (0-based cities) as a TSPLIB `.tour` document (1-based, -1 terminated, EOF).
std::string formatTour(const std::string& name, const std::vector<int>& route, double length);

/// Writes formatTour(...) atomically to path.
void writeTour(const std::filesystem::path& path, const std::string& name, const std::vector<int>& route,
               double length);

/// Reads a TSPLIB `.tour` file back as 0-based cities (for round trips and checking published optimal tours).
/// Entries must be integers 1..DIMENSION (1..kMaxCities without a DIMENSION header), ended by -1, EOF or the end
/// of the file, and as many as DIMENSION says; anything else throws InputError with the line. Whether the list
/// is a valid route of an instance is the caller's check (TspProblem::isValidRoute).
std::vector<int> readTour(const std::filesystem::path& path);

}  // namespace hnav::tsp
