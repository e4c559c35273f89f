#include "hnav/tsp/problem.hpp"

#include <cmath>
#include <sstream>

#include "hnav/core/error.hpp"
#include "tsp/number_text.hpp"

namespace hnav::tsp {

std::string toString(TourKind kind) {
  switch (kind) {
    case TourKind::kClosed: return "closed";
    case TourKind::kOpenFromStart: return "open";
    case TourKind::kFixedEnds: return "fixed-ends";
  }
  return "unknown";
}

TspProblem TspProblem::fromMatrix(int n, std::vector<double> row_major_costs, std::string name) {
  if (n < 1) throw InputError(name, "a TSP needs at least one city, got n = " + std::to_string(n));
  if (n > kMaxCities) {
    throw InputError(name, std::to_string(n) + " cities exceed the supported maximum of " +
                               std::to_string(kMaxCities) + " (the solvers keep dense n x n cost matrices)");
  }
  const std::size_t nn = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  if (row_major_costs.size() != nn) {
    throw InputError(name, "cost matrix has " + std::to_string(row_major_costs.size()) + " entries, expected " +
                               std::to_string(n) + "x" + std::to_string(n));
  }
  TspProblem p;
  p.n_ = n;
  p.name_ = std::move(name);
  const double max_cost = kMaxCostTimesCities / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double& c = row_major_costs[static_cast<std::size_t>(i) * n + j];
      if (i == j) {
        c = 0.0;
        continue;
      }
      if (!std::isfinite(c)) {
        throw InputError(p.name_, "cost(" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite");
      }
      if (c < 0.0) {
        throw InputError(p.name_, "cost(" + std::to_string(i) + ", " + std::to_string(j) + ") is negative");
      }
      if (c > max_cost) {
        throw InputError(p.name_, "cost(" + std::to_string(i) + ", " + std::to_string(j) +
                                      ") = " + detail::numberText(c) + " exceeds 2^50 / n = " +
                                      detail::numberText(max_cost) +
                                      " (n times the largest cost must stay below 2^50 for exact tour lengths)");
      }
      if (c != std::floor(c)) p.integer_costs_ = false;
    }
  }
  for (int i = 0; i < n && p.symmetric_; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (row_major_costs[static_cast<std::size_t>(i) * n + j] != row_major_costs[static_cast<std::size_t>(j) * n + i]) {
        p.symmetric_ = false;
        break;
      }
    }
  }
  p.costs_ = std::move(row_major_costs);
  return p;
}

TspProblem TspProblem::fromPoints(const std::vector<Eigen::Vector2d>& points, std::string name) {
  if (points.size() > static_cast<std::size_t>(kMaxCities)) {
    throw InputError(name, std::to_string(points.size()) + " points exceed the supported maximum of " +
                               std::to_string(kMaxCities) + " cities (the solvers keep dense n x n cost matrices)");
  }
  const int n = static_cast<int>(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& q = points[k];
    if (!q.allFinite()) throw InputError(name, "point " + std::to_string(k) + " has a non-finite coordinate");
    if (q.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      throw InputError(name, "point " + std::to_string(k) + " has a coordinate beyond ±1e9");
    }
  }
  std::vector<double> c(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(i) * n + j] = (points[i] - points[j]).norm();
  }
  TspProblem p = fromMatrix(n, std::move(c), std::move(name));
  p.coordinates_ = points;
  return p;
}

void TspProblem::setCoordinates(std::vector<Eigen::Vector2d> coordinates) {
  if (static_cast<int>(coordinates.size()) != n_) {
    throw InputError(name_, "got " + std::to_string(coordinates.size()) + " coordinates for " +
                                std::to_string(n_) + " cities");
  }
  coordinates_ = std::move(coordinates);
}

namespace {
void checkCity(const std::string& source, int city, int n) {
  if (city < 0 || city >= n) {
    throw InputError(source, "city " + std::to_string(city) + " is out of range 0.." + std::to_string(n - 1));
  }
}
}  // namespace

void TspProblem::setClosedTour(int start) {
  checkCity("--start", start, n_);
  kind_ = TourKind::kClosed;
  start_ = start;
  end_ = start;
}

void TspProblem::setOpenPath(int start) {
  checkCity("--start", start, n_);
  kind_ = TourKind::kOpenFromStart;
  start_ = start;
  end_ = start;
}

void TspProblem::setFixedEnds(int start, int end) {
  checkCity("--start", start, n_);
  checkCity("--end", end, n_);
  if (start == end && n_ > 1) throw InputError("--end", "the end city must differ from the start city");
  kind_ = TourKind::kFixedEnds;
  start_ = start;
  end_ = end;
}

double TspProblem::routeLength(const std::vector<int>& route) const {
  double length = 0.0;
  for (std::size_t k = 1; k < route.size(); ++k) length += cost(route[k - 1], route[k]);
  if (kind_ == TourKind::kClosed && route.size() > 1) length += cost(route.back(), route.front());
  return length;
}

bool TspProblem::isValidRoute(const std::vector<int>& route, std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (static_cast<int>(route.size()) != n_) {
    return fail("route has " + std::to_string(route.size()) + " cities, expected " + std::to_string(n_));
  }
  std::vector<char> seen(n_, 0);
  for (int c : route) {
    if (c < 0 || c >= n_) return fail("route visits city " + std::to_string(c) + ", out of range");
    if (seen[c] != 0) return fail("route visits city " + std::to_string(c) + " twice");
    seen[c] = 1;
  }
  if (route.front() != start_) return fail("route does not begin at the start city " + std::to_string(start_));
  if (kind_ == TourKind::kFixedEnds && route.back() != end_) {
    return fail("route does not finish at the end city " + std::to_string(end_));
  }
  return true;
}

}  // namespace hnav::tsp
