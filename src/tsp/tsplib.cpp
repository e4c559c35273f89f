#include "hnav/tsp/tsplib.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "tsp/number_text.hpp"
#include "tsp/tsplib_text.hpp"

namespace hnav::tsp {
namespace {

using detail::parseNumber;
using detail::tokens;
using detail::trim;
using detail::upper;

bool startsLikeKeyword(std::string_view token) {
  return !token.empty() && std::isalpha(static_cast<unsigned char>(token.front())) != 0;
}

/// TSPLIB's nint (round half up) in double precision: exact for every distance the coordinate limit allows, and
/// free of the int conversion that overflows beyond 2^31.
double nint(double x) { return std::floor(x + 0.5); }

double geoRadians(double v) {
  const double pi = 3.141592;
  const double deg = std::trunc(v);
  const double min = v - deg;
  return pi * (deg + 5.0 * min / 3.0) / 180.0;
}

/// Reads a TSPLIB document line by line.
class Parser {
 public:
  Parser(std::string_view text, std::string source, const TsplibOptions& options)
      : source_(std::move(source)), options_(options) {
    std::size_t i = 0;
    while (i <= text.size()) {
      std::size_t j = text.find('\n', i);
      if (j == std::string_view::npos) j = text.size();
      lines_.push_back(text.substr(i, j - i));
      i = j + 1;
    }
  }

  TspProblem parse();

 private:
  [[noreturn]] void fail(const std::string& detail, std::size_t line_index) const {
    throw InputError(source_, detail, static_cast<int>(line_index + 1));
  }
  void readHeader(const std::string& key, std::string_view value, std::size_t line);
  void requireDimension(const std::string& section, std::size_t line) const {
    if (dimension_ <= 0) fail("DIMENSION must be given before " + section, line);
  }
  /// Index of the first line after the data of a section that starts after `line`.
  std::size_t readCoordinates(std::size_t line);
  std::size_t readWeights(std::size_t line);
  std::size_t skipSection(std::size_t line);
  std::size_t expectedWeights() const;
  std::vector<double> buildMatrix() const;
  /// 0-based line of the k-th edge weight.
  std::size_t lineOfWeight(std::size_t k) const;

  std::string source_;
  TsplibOptions options_;
  std::vector<std::string_view> lines_;
  std::string name_;
  std::string type_;
  std::string weight_type_;
  std::string weight_format_;
  int dimension_ = 0;
  std::vector<Eigen::Vector2d> coords_;
  bool have_coords_ = false;
  std::vector<double> weights_;
  bool have_weights_ = false;
  std::size_t weights_line_ = 0;
  std::vector<std::pair<std::size_t, std::size_t>> weight_lines_;  ///< (index of a line's first weight, line)
};

void Parser::readHeader(const std::string& key, std::string_view value, std::size_t line) {
  if (key == "NAME") {
    name_ = std::string(value);
  } else if (key == "TYPE") {
    type_ = upper(value);
    if (type_ == "TOUR") fail("this is a tour file (TYPE: TOUR), not a TSP instance", line);
    if (type_ != "TSP" && type_ != "ATSP") fail("unsupported TYPE '" + std::string(value) + "' (TSP or ATSP)", line);
  } else if (key == "COMMENT" || key == "DISPLAY_DATA_TYPE" || key == "CAPACITY") {
    // informational only
  } else if (key == "DIMENSION") {
    if (dimension_ != 0) fail("DIMENSION given twice", line);
    const auto v = parseNumber(value);
    if (!v || *v != std::floor(*v)) fail("DIMENSION '" + std::string(value) + "' is not an integer", line);
    if (*v < 1) fail("DIMENSION " + std::string(value) + " must be at least 1", line);
    if (*v > options_.max_dimension) {
      fail("DIMENSION " + std::string(value) + " exceeds the supported maximum " +
               std::to_string(options_.max_dimension) + " (the solvers keep dense n x n cost matrices)",
           line);
    }
    dimension_ = static_cast<int>(*v);
  } else if (key == "EDGE_WEIGHT_TYPE") {
    static const char* kTypes[] = {"EXPLICIT", "EUC_2D", "CEIL_2D", "MAN_2D", "MAX_2D", "ATT", "GEO"};
    weight_type_ = upper(value);
    if (std::none_of(std::begin(kTypes), std::end(kTypes), [&](const char* t) { return weight_type_ == t; })) {
      fail("unknown or unsupported EDGE_WEIGHT_TYPE '" + std::string(value) + "'", line);
    }
  } else if (key == "EDGE_WEIGHT_FORMAT") {
    static const char* kFormats[] = {"FUNCTION",  "FULL_MATRIX",    "UPPER_ROW",      "LOWER_ROW", "UPPER_DIAG_ROW",
                                     "LOWER_DIAG_ROW", "UPPER_COL", "LOWER_COL", "UPPER_DIAG_COL", "LOWER_DIAG_COL"};
    weight_format_ = upper(value);
    if (std::none_of(std::begin(kFormats), std::end(kFormats), [&](const char* t) { return weight_format_ == t; })) {
      fail("unknown EDGE_WEIGHT_FORMAT '" + std::string(value) + "'", line);
    }
  } else if (key == "NODE_COORD_TYPE") {
    const std::string t = upper(value);
    if (t != "TWOD_COORDS" && t != "NO_COORDS") fail("unsupported NODE_COORD_TYPE '" + std::string(value) + "'", line);
  } else {
    fail("unknown keyword '" + key + "'", line);
  }
}

std::size_t Parser::readCoordinates(std::size_t line) {
  requireDimension("NODE_COORD_SECTION", line);
  if (have_coords_) fail("NODE_COORD_SECTION given twice", line);
  have_coords_ = true;
  std::vector<char> seen;
  std::vector<Eigen::Vector2d> coords;
  int count = 0;
  std::size_t i = line + 1;
  for (; i < lines_.size(); ++i) {
    const auto tok = tokens(lines_[i]);
    if (tok.empty()) continue;
    if (startsLikeKeyword(tok[0])) break;
    if (count == dimension_) {
      fail("more node coordinates than DIMENSION " + std::to_string(dimension_), i);
    }
    if (tok.size() != 3) fail("a node coordinate line needs 3 values (index x y), found " + std::to_string(tok.size()), i);
    const auto idx = parseNumber(tok[0]);
    const auto x = parseNumber(tok[1]);
    const auto y = parseNumber(tok[2]);
    if (!idx || *idx != std::floor(*idx)) fail("node index '" + std::string(tok[0]) + "' is not an integer", i);
    if (!x) fail("coordinate '" + std::string(tok[1]) + "' is not a number", i);
    if (!y) fail("coordinate '" + std::string(tok[2]) + "' is not a number", i);
    if (std::abs(*x) > kMaxCoordinate || std::abs(*y) > kMaxCoordinate) {
      fail("coordinate '" + std::string(std::abs(*x) > kMaxCoordinate ? tok[1] : tok[2]) +
               "' is beyond the supported range ±1e9",
           i);
    }
    if (*idx < 1 || *idx > dimension_) {
      fail("node index " + std::string(tok[0]) + " is out of range 1.." + std::to_string(dimension_), i);
    }
    // Grows with the data: DIMENSION alone never allocates.
    if (coords.empty()) {
      coords.reserve(std::min(dimension_, 1024));
    }
    const int k = static_cast<int>(*idx) - 1;
    if (static_cast<int>(seen.size()) <= k) {
      seen.resize(static_cast<std::size_t>(k) + 1, 0);
      coords.resize(static_cast<std::size_t>(k) + 1, Eigen::Vector2d::Zero());
    }
    if (seen[k] != 0) fail("node " + std::string(tok[0]) + " appears twice", i);
    seen[k] = 1;
    coords[k] = Eigen::Vector2d(*x, *y);
    ++count;
  }
  if (count < dimension_) {
    fail("found " + std::to_string(count) + " node coordinates, DIMENSION says " + std::to_string(dimension_),
         std::min(i, lines_.size() - 1));
  }
  coords_ = std::move(coords);
  return i;
}

std::size_t Parser::expectedWeights() const {
  const std::size_t n = static_cast<std::size_t>(dimension_);
  if (weight_format_ == "FULL_MATRIX") return n * n;
  if (weight_format_ == "UPPER_ROW" || weight_format_ == "LOWER_ROW" || weight_format_ == "UPPER_COL" ||
      weight_format_ == "LOWER_COL") {
    return n * (n - 1) / 2;
  }
  return n * (n + 1) / 2;
}

std::size_t Parser::readWeights(std::size_t line) {
  requireDimension("EDGE_WEIGHT_SECTION", line);
  if (have_weights_) fail("EDGE_WEIGHT_SECTION given twice", line);
  if (weight_type_ != "EXPLICIT") fail("EDGE_WEIGHT_SECTION needs EDGE_WEIGHT_TYPE: EXPLICIT", line);
  if (weight_format_.empty() || weight_format_ == "FUNCTION") {
    fail("EDGE_WEIGHT_SECTION needs an explicit EDGE_WEIGHT_FORMAT", line);
  }
  have_weights_ = true;
  weights_line_ = line;
  const std::size_t expected = expectedWeights();
  std::size_t i = line + 1;
  for (; i < lines_.size(); ++i) {
    const auto tok = tokens(lines_[i]);
    if (tok.empty()) continue;
    if (startsLikeKeyword(tok[0])) break;
    weight_lines_.emplace_back(weights_.size(), i);
    for (const auto t : tok) {
      const auto v = parseNumber(t);
      if (!v) fail("edge weight '" + std::string(t) + "' is not a number", i);
      if (weights_.size() == expected) {
        fail("more edge weights than the " + std::to_string(expected) + " that DIMENSION " +
                 std::to_string(dimension_) + " and " + weight_format_ + " call for",
             i);
      }
      weights_.push_back(*v);
    }
  }
  if (weights_.size() < expected) {
    fail("found " + std::to_string(weights_.size()) + " edge weights, " + weight_format_ + " with DIMENSION " +
             std::to_string(dimension_) + " needs " + std::to_string(expected),
         std::min(i, lines_.size() - 1));
  }
  return i;
}

std::size_t Parser::skipSection(std::size_t line) {
  std::size_t i = line + 1;
  for (; i < lines_.size(); ++i) {
    const auto tok = tokens(lines_[i]);
    if (!tok.empty() && startsLikeKeyword(tok[0])) break;
  }
  return i;
}

std::size_t Parser::lineOfWeight(std::size_t k) const {
  const auto it = std::upper_bound(weight_lines_.begin(), weight_lines_.end(), k,
                                   [](std::size_t v, const auto& entry) { return v < entry.first; });
  return it == weight_lines_.begin() ? weights_line_ : std::prev(it)->second;
}

std::vector<double> Parser::buildMatrix() const {
  const int n = dimension_;
  std::vector<double> c(static_cast<std::size_t>(n) * n, 0.0);
  auto at = [&](int i, int j) -> double& { return c[static_cast<std::size_t>(i) * n + j]; };
  if (weight_type_ != "EXPLICIT") {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const double d = tsplibDistance(weight_type_, coords_[i].x(), coords_[i].y(), coords_[j].x(), coords_[j].y());
        at(i, j) = d;
        at(j, i) = d;
      }
    }
    return c;
  }
  // Off-diagonal weights: non-negative and at most 2^50 / DIMENSION (the diagonal is ignored, as in TSPLIB).
  const double max_weight = kMaxCostTimesCities / n;
  std::size_t k = 0;
  auto weight = [&](int i, int j) {
    const double w = weights_[k];
    if (i != j && w < 0.0) {
      fail("negative edge weight " + detail::numberText(w) + " between nodes " + std::to_string(i + 1) +
               " and " + std::to_string(j + 1),
           lineOfWeight(k));
    }
    if (i != j && w > max_weight) {
      fail("edge weight " + detail::numberText(w) + " between nodes " + std::to_string(i + 1) + " and " +
               std::to_string(j + 1) + " exceeds 2^50 / DIMENSION = " + detail::numberText(max_weight),
           lineOfWeight(k));
    }
    ++k;
    return w;
  };
  auto set = [&](int i, int j) {
    const double w = weight(i, j);
    at(i, j) = w;
    at(j, i) = w;
  };
  const std::string& f = weight_format_;
  if (f == "FULL_MATRIX") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) at(i, j) = weight(i, j);
  } else if (f == "UPPER_ROW" || f == "LOWER_COL") {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) set(i, j);
  } else if (f == "LOWER_ROW" || f == "UPPER_COL") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) set(i, j);
  } else if (f == "UPPER_DIAG_ROW" || f == "LOWER_DIAG_COL") {
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) set(i, j);
  } else {  // LOWER_DIAG_ROW, UPPER_DIAG_COL
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) set(i, j);
  }
  for (int i = 0; i < n; ++i) at(i, i) = 0.0;
  return c;
}

TspProblem Parser::parse() {
  std::size_t i = 0;
  std::size_t last_line = 0;
  while (i < lines_.size()) {
    const std::string_view line = trim(lines_[i]);
    if (line.empty()) {
      ++i;
      continue;
    }
    last_line = i;
    std::string key;
    std::string_view value;
    const std::size_t colon = line.find(':');
    if (colon != std::string_view::npos) {
      key = upper(trim(line.substr(0, colon)));
      value = trim(line.substr(colon + 1));
    } else {
      const auto tok = tokens(line);
      key = upper(tok[0]);
      value = trim(line.substr(tok[0].size()));
    }
    if (key.empty() || !startsLikeKeyword(key)) fail("expected a keyword, found '" + std::string(line) + "'", i);
    if (key == "EOF") break;
    if (key == "NODE_COORD_SECTION") {
      i = readCoordinates(i);
    } else if (key == "EDGE_WEIGHT_SECTION") {
      i = readWeights(i);
    } else if (key == "DISPLAY_DATA_SECTION") {
      requireDimension(key, i);
      i = skipSection(i);
    } else if (key == "FIXED_EDGES_SECTION" || key == "TOUR_SECTION" || key == "DEMAND_SECTION" ||
               key == "DEPOT_SECTION" || key == "EDGE_DATA_SECTION") {
      fail(key + " is not supported for TSP/ATSP instances", i);
    } else {
      readHeader(key, value, i);
      ++i;
    }
  }
  if (dimension_ <= 0) fail("DIMENSION is missing", last_line);
  if (weight_type_.empty()) fail("EDGE_WEIGHT_TYPE is missing", last_line);
  if (weight_type_ == "EXPLICIT") {
    if (!have_weights_) fail("EDGE_WEIGHT_TYPE is EXPLICIT but there is no EDGE_WEIGHT_SECTION", last_line);
  } else if (!have_coords_) {
    fail("EDGE_WEIGHT_TYPE " + weight_type_ + " needs a NODE_COORD_SECTION", last_line);
  }
  std::vector<double> matrix = buildMatrix();
  const int n = dimension_;
  TspProblem p = TspProblem::fromMatrix(n, std::move(matrix), name_.empty() ? source_ : name_);
  if (type_ == "TSP" && !p.symmetric()) {
    fail("TYPE is TSP but the edge weights are not symmetric (use TYPE: ATSP)", weights_line_);
  }
  if (have_coords_) {
    if (weight_type_ == "GEO") {
      for (auto& q : coords_) q = Eigen::Vector2d(q.y(), q.x());  // longitude east, latitude north
    }
    p.setCoordinates(std::move(coords_));
  }
  return p;
}

}  // namespace

double tsplibDistance(std::string_view type, double xi, double yi, double xj, double yj) {
  const double dx = xi - xj;
  const double dy = yi - yj;
  if (type == "EUC_2D") return nint(std::sqrt(dx * dx + dy * dy));
  if (type == "CEIL_2D") return std::ceil(std::sqrt(dx * dx + dy * dy));
  if (type == "MAN_2D") return nint(std::abs(dx) + std::abs(dy));
  if (type == "MAX_2D") return std::max(nint(std::abs(dx)), nint(std::abs(dy)));
  if (type == "ATT") {
    const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
    const double t = nint(r);
    return t < r ? t + 1.0 : t;
  }
  if (type == "GEO") {
    const double rrr = 6378.388;
    const double lat_i = geoRadians(xi);
    const double lon_i = geoRadians(yi);
    const double lat_j = geoRadians(xj);
    const double lon_j = geoRadians(yj);
    const double q1 = std::cos(lon_i - lon_j);
    const double q2 = std::cos(lat_i - lat_j);
    const double q3 = std::cos(lat_i + lat_j);
    // Rounding may push the cosine a hair outside [-1, 1], where acos is NaN.
    const double cosine = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
    return std::trunc(rrr * std::acos(cosine) + 1.0);
  }
  throw InputError("EDGE_WEIGHT_TYPE", "no distance function for '" + std::string(type) + "'");
}

bool TsplibOptions::isValid(std::string* why) const {
  if (max_dimension >= 1 && max_dimension <= kMaxCities) return true;
  if (why != nullptr) *why = "max_dimension must be in 1.." + std::to_string(kMaxCities);
  return false;
}

TspProblem parseTsplib(std::string_view text, const std::string& source, const TsplibOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("TsplibOptions", why);
  Parser parser(text, source, options);
  return parser.parse();
}

TspProblem readTsplib(const std::filesystem::path& path, const TsplibOptions& options) {
  const std::string text = readFile(path);
  return parseTsplib(text, path.string(), options);
}

}  // namespace hnav::tsp
