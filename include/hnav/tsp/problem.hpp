#pragma once
/// @file
/// A travelling-salesman instance: a dense matrix of real-valued costs (symmetric or not), optional planar
/// coordinates for pictures, and the kind of tour wanted (closed tour, open path from a start, path with fixed ends).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hnav::tsp {

/// Largest number of cities of a TspProblem: the solvers keep dense n×n cost matrices (at 5000 cities one is
/// 200 MB of doubles, and the exact solver holds several such arrays), so larger instances are refused up front.
inline constexpr int kMaxCities = 5000;

/// Bound on n · (largest off-diagonal cost): 2^50, i.e. 2^53 / 8. Below it every sum of integer costs along a
/// route is exact in double precision, and the exact solver's rounding margins on its bounds stay far below one
/// cost unit, so integer optima are proved exactly. Costs beyond it are refused (InputError).
inline constexpr double kMaxCostTimesCities = 0x1p50;

/// Largest |coordinate| fromPoints and the TSPLIB reader accept: 1e9, so that any coordinate distance (at most
/// 4e9 for MAN_2D) times kMaxCities stays below kMaxCostTimesCities.
inline constexpr double kMaxCoordinate = 1e9;

/// What kind of route a solution is: the ch. 3.3.2 / 3.3.5 variants of the plain tour.
enum class TourKind {
  kClosed,         ///< a Hamiltonian cycle; the reported order starts at start()
  kOpenFromStart,  ///< a Hamiltonian path from start() to any end (no return edge)
  kFixedEnds,      ///< a Hamiltonian path from start() to end()
};

/// Human-readable name of a tour kind ("closed", "open", "fixed-ends").
std::string toString(TourKind kind);

/// A TSP instance: n cities, cost(i, j) of going from i to j (diagonal ignored), and the wanted tour kind.
/// Costs must be finite, non-negative and at most kMaxCostTimesCities / n off the diagonal, and n at most
/// kMaxCities; every violation throws hnav::InputError.
class TspProblem {
 public:
  /// Builds an instance from a row-major n×n cost matrix. `symmetric` is detected (exact equality).
  /// Throws InputError for n < 1 or n > kMaxCities, a matrix that is not n×n, and NaN, infinite, negative or too
  /// large (n · cost > kMaxCostTimesCities) off-diagonal costs.
  static TspProblem fromMatrix(int n, std::vector<double> row_major_costs, std::string name = "problem");

  /// Builds a symmetric instance with rounded-free Euclidean costs between planar points (metres). Throws
  /// InputError for more than kMaxCities points (before allocating the matrix) and for a coordinate that is not
  /// finite or exceeds kMaxCoordinate in magnitude.
  static TspProblem fromPoints(const std::vector<Eigen::Vector2d>& points, std::string name = "points");

  /// Number of cities.
  int size() const { return n_; }
  /// Cost of travelling from city i to city j (0-based); cost(i, i) is 0.
  double cost(int i, int j) const { return i == j ? 0.0 : costs_[static_cast<std::size_t>(i) * n_ + j]; }
  /// True when cost(i, j) == cost(j, i) for all pairs.
  bool symmetric() const { return symmetric_; }
  /// True when every off-diagonal cost is an integer (TSPLIB): bounds may then be rounded up.
  bool integerCosts() const { return integer_costs_; }
  /// Instance name (from the file or the caller).
  const std::string& name() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }

  /// Planar coordinates for pictures (empty when the instance has none).
  const std::vector<Eigen::Vector2d>& coordinates() const { return coordinates_; }
  /// Attaches coordinates (one per city) for pictures; throws InputError on a size mismatch.
  void setCoordinates(std::vector<Eigen::Vector2d> coordinates);

  /// Closed tour reported from `start` (default 0). Throws InputError for an out-of-range start.
  void setClosedTour(int start = 0);
  /// Open path from `start` to any city (the return edge costs nothing, as in ch. 3.3.2).
  void setOpenPath(int start);
  /// Path from `start` to `end` (start != end unless n == 1).
  void setFixedEnds(int start, int end);

  TourKind kind() const { return kind_; }
  int start() const { return start_; }
  /// The fixed end city (only meaningful for TourKind::kFixedEnds).
  int end() const { return end_; }

  /// Length of a route in visiting order: with the return edge for closed tours, without it for paths.
  double routeLength(const std::vector<int>& route) const;
  /// True when `route` is a permutation of 0..n-1 that starts at start() (and ends at end() for fixed ends);
  /// otherwise false with the reason in *why (when given).
  bool isValidRoute(const std::vector<int>& route, std::string* why = nullptr) const;

 private:
  int n_ = 0;
  std::vector<double> costs_;
  bool symmetric_ = true;
  bool integer_costs_ = true;
  std::string name_;
  std::vector<Eigen::Vector2d> coordinates_;
  TourKind kind_ = TourKind::kClosed;
  int start_ = 0;
  int end_ = 0;
};

}  // namespace hnav::tsp
