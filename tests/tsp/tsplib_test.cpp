// TSPLIB reader: distance functions, every explicit format, and rejection of malformed files with file and line.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <utility>

#include "hnav/core/error.hpp"
#include "hnav/tsp/tsplib.hpp"
#include "test_support.hpp"

namespace hnav::tsp {
namespace {

std::string header(const std::string& format, int n = 3) {
  return "NAME: t\nTYPE: TSP\nDIMENSION: " + std::to_string(n) + "\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: " +
         format + "\nEDGE_WEIGHT_SECTION\n";
}

// The 3-city matrix d(0,1)=1, d(0,2)=2, d(1,2)=3 in every explicit format.
void expectTriangle(const TspProblem& p) {
  ASSERT_EQ(p.size(), 3);
  EXPECT_TRUE(p.symmetric());
  EXPECT_EQ(p.cost(0, 1), 1);
  EXPECT_EQ(p.cost(0, 2), 2);
  EXPECT_EQ(p.cost(1, 2), 3);
  EXPECT_EQ(p.cost(2, 1), 3);
}

TEST(Tsplib, ExplicitFormats) {
  expectTriangle(parseTsplib(header("FULL_MATRIX") + "0 1 2\n1 0 3\n2 3 0\nEOF\n", "full"));
  expectTriangle(parseTsplib(header("UPPER_ROW") + "1 2\n3\n", "upper_row"));
  expectTriangle(parseTsplib(header("LOWER_ROW") + "1\n2 3\n", "lower_row"));
  expectTriangle(parseTsplib(header("UPPER_DIAG_ROW") + "0 1 2 0 3 0\n", "upper_diag_row"));
  expectTriangle(parseTsplib(header("LOWER_DIAG_ROW") + "0\n1 0\n2 3 0\n", "lower_diag_row"));
  // Column-wise formats: UPPER_COL lists column j's entries above the diagonal: (0,1); (0,2) (1,2).
  expectTriangle(parseTsplib(header("UPPER_COL") + "1 2 3\n", "upper_col"));
  expectTriangle(parseTsplib(header("LOWER_COL") + "1 2 3\n", "lower_col"));
  expectTriangle(parseTsplib(header("UPPER_DIAG_COL") + "0 1 0 2 3 0\n", "upper_diag_col"));
  expectTriangle(parseTsplib(header("LOWER_DIAG_COL") + "0 1 2 0 3 0\n", "lower_diag_col"));
}

TEST(Tsplib, AsymmetricFullMatrix) {
  const TspProblem p = parseTsplib(
      "NAME: a\nTYPE: ATSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n"
      "EDGE_WEIGHT_SECTION\n9999 1 2\n5 9999 3\n4 6 9999\n",
      "a");
  EXPECT_FALSE(p.symmetric());
  EXPECT_EQ(p.cost(1, 0), 5);
  EXPECT_EQ(p.cost(0, 0), 0);  // diagonal ignored
}

TEST(Tsplib, DistanceFunctions) {
  EXPECT_EQ(tsplibDistance("EUC_2D", 0, 0, 3, 4), 5);
  EXPECT_EQ(tsplibDistance("EUC_2D", 0, 0, 1, 1), 1);     // nint(1.414)
  EXPECT_EQ(tsplibDistance("CEIL_2D", 0, 0, 1, 1), 2);    // ceil(1.414)
  EXPECT_EQ(tsplibDistance("MAN_2D", 0, 0, 1.2, 2.4), 4); // nint(3.6)
  EXPECT_EQ(tsplibDistance("MAX_2D", 0, 0, 1.2, 2.6), 3);
  // ATT: r = sqrt(100/10) = 3.162..., nint 3 < r so 4.
  EXPECT_EQ(tsplibDistance("ATT", 0, 0, 6, 8), 4);
  EXPECT_THROW(tsplibDistance("EUC_3D", 0, 0, 1, 1), InputError);
}

TEST(Tsplib, GeoMatchesKnownOptimum) {
  HNAV_REQUIRE_DATA(path, "tsplib/ulysses16.tsp");
  const TspProblem p = readTsplib(path);
  EXPECT_EQ(p.size(), 16);
  // The published optimal tour of ulysses16 (TSPLIB ulysses16.opt.tour) has length 6859.
  const std::vector<int> opt{0, 13, 12, 11, 6, 5, 14, 4, 10, 8, 9, 15, 2, 1, 3, 7};
  EXPECT_EQ(p.routeLength(opt), 6859);
}

TEST(Tsplib, ReadsEveryInstance) {
  HNAV_REQUIRE_DATA(dir, "tsplib/optima.txt");
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.parent_path())) {
    const auto ext = entry.path().extension();
    if (ext != ".tsp" && ext != ".atsp") continue;
    const TspProblem p = readTsplib(entry.path());
    EXPECT_GT(p.size(), 0) << entry.path();
    EXPECT_EQ(p.symmetric(), ext == ".tsp") << entry.path();
    ++count;
  }
  EXPECT_GT(count, 0);
}

TEST(Tsplib, TourRoundTrip) {
  testing::TempDir dir;
  const std::vector<int> route{0, 2, 1, 3};
  writeTour(dir / "t.tour", "t", route, 12.5);
  EXPECT_EQ(readTour(dir / "t.tour"), route);
}

struct Malformed {
  const char* label;
  const char* text;
  int line;  // expected line of the error
};

// One test per malformed file, registered by name (TsplibMalformed.ThrowsInputErrorWithFileAndLine/<label>)
// rather than with TEST_P: gtest lists every value-parameterised test with a "# GetParam() = ..." comment, which
// CMake's gtest_discover_tests keeps in the ctest name whenever the test has a custom (non-numeric) name.
class TsplibMalformed : public ::testing::Test {
 public:
  explicit TsplibMalformed(const Malformed& m) : m_(m) {}

  void TestBody() override {
    testing::TempDir dir;
    const auto path = dir / (std::string(m_.label) + ".tsp");
    {
      std::ofstream out(path);
      out << m_.text;
    }
    try {
      readTsplib(path);
      FAIL() << m_.label << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string()) << m_.label;
      EXPECT_EQ(e.line(), m_.line) << m_.label << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
    }
  }

 private:
  Malformed m_;
};

constexpr const char* kCoords = "NODE_COORD_SECTION\n1 0 0\n2 3 4\n3 6 8\nEOF\n";

const Malformed kMalformedFiles[] = {
  Malformed{"no_dimension", "NAME: x\nTYPE: TSP\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n", 4},
  Malformed{"negative_dimension", "NAME: x\nTYPE: TSP\nDIMENSION: -5\n", 3},
  Malformed{"absurd_dimension", "NAME: x\nTYPE: TSP\nDIMENSION: 99999999999\nEDGE_WEIGHT_TYPE: EUC_2D\n", 3},
  Malformed{"fractional_dimension", "NAME: x\nDIMENSION: 2.5\n", 2},
  Malformed{"unknown_weight_type", "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: FOO_2D\n", 4},
  Malformed{"unknown_format",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: DIAGONAL\n", 5},
  Malformed{"unknown_type", "NAME: x\nTYPE: CVRP\n", 2},
  Malformed{"unknown_keyword", "NAME: x\nCOLOUR: blue\n", 2},
  Malformed{"too_few_coords",
            "NAME: x\nTYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n"
            "3 2 2\nEOF\n",
            9},
  Malformed{"too_many_coords",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n"
            "3 2 2\nEOF\n",
            8},
  Malformed{"bad_coordinate",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 y\n",
            7},
  Malformed{"coord_index_range",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n7 1 1\n",
            7},
  Malformed{"duplicate_node",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n1 1 1\n",
            7},
  Malformed{"missing_coords_section", "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nEOF\n", 5},
  Malformed{"too_few_weights",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
            "EDGE_WEIGHT_SECTION\n1 2\nEOF\n",
            8},
  Malformed{"too_many_weights",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
            "EDGE_WEIGHT_SECTION\n1 2\n3 4\n",
            8},
  Malformed{"non_numeric_weight",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
            "EDGE_WEIGHT_SECTION\n1 2\n3x\n",
            8},
  Malformed{"asymmetric_tsp",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n"
            "EDGE_WEIGHT_SECTION\n0 1\n2 0\n",
            6},
  Malformed{"negative_weight",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
            "EDGE_WEIGHT_SECTION\n-4\n",
            7},
  // Numeric limits: |coordinate| ≤ 1e9, off-diagonal weights ≤ 2^50 / DIMENSION, DIMENSION ≤ kMaxCities.
  Malformed{"huge_coordinate",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1e300 0\n"
            "3 1 1\nEOF\n",
            7},
  Malformed{"coordinate_beyond_1e9",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: MAN_2D\nNODE_COORD_SECTION\n1 0 0\n2 5 -1.5e9\n",
            7},
  Malformed{"infinite_coordinate",
            "NAME: x\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 inf 0\n2 5 5\n", 6},
  Malformed{"huge_weight",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
            "EDGE_WEIGHT_SECTION\n1 2\n1e308\nEOF\n",
            8},
  Malformed{"weight_beyond_limit",
            "NAME: x\nTYPE: ATSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n"
            "EDGE_WEIGHT_SECTION\n0 1\n\n600000000000000 0\nEOF\n",
            9},
  Malformed{"nan_weight",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
            "EDGE_WEIGHT_SECTION\n1 nan\n3\n",
            7},
  Malformed{"negative_huge_weight",
            "NAME: x\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: LOWER_DIAG_ROW\n"
            "EDGE_WEIGHT_SECTION\n0\n1 0\n-1e308 3 0\n",
            9},
  Malformed{"dimension_beyond_dense_limit", "NAME: x\nTYPE: TSP\nDIMENSION: 5001\nEDGE_WEIGHT_TYPE: EUC_2D\n", 3},
  Malformed{"section_before_dimension", "NAME: x\nTYPE: TSP\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n", 4},
  Malformed{"tour_file", "NAME: x\nTYPE: TOUR\n", 2},
  Malformed{"garbage_line", "NAME: x\n12 13\n", 2},
};

[[maybe_unused]] const bool kMalformedRegistered = [] {
  for (const Malformed& m : kMalformedFiles) {
    const std::string name = std::string("ThrowsInputErrorWithFileAndLine/") + m.label;
    ::testing::RegisterTest("TsplibMalformed", name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [m]() -> TsplibMalformed* { return new TsplibMalformed(m); });
  }
  return true;
}();

TEST(Tsplib, DiagonalOfAnAtspMatrixIsIgnoredWhateverItsSize) {
  // TSPLIB ATSP files put 9999 or 100000000 on the diagonal; only off-diagonal weights are limited.
  const TspProblem p = parseTsplib(
      "NAME: a\nTYPE: ATSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n"
      "EDGE_WEIGHT_SECTION\n1e300 4\n5 -7\n",
      "a");
  EXPECT_EQ(p.cost(0, 1), 4);
  EXPECT_EQ(p.cost(1, 0), 5);
}

TEST(Tsplib, DistancesOfLargeCoordinatesAreExact) {
  // Beyond 2^31, where an int conversion of nint overflowed.
  EXPECT_EQ(tsplibDistance("EUC_2D", -1e9, -1e9, 1e9, 1e9), 2828427125.0);  // nint(2√2 · 1e9)
  EXPECT_EQ(tsplibDistance("MAN_2D", -1e9, -1e9, 1e9, 1e9), 4e9);
  EXPECT_EQ(tsplibDistance("MAX_2D", -1e9, 0, 1e9, 1), 2e9);
  EXPECT_EQ(tsplibDistance("CEIL_2D", 0, 0, 3e8, 4e8), 5e8);
  EXPECT_EQ(tsplibDistance("ATT", 0, 0, 1e9, 0), 316227767.0);  // ceil(sqrt(1e17))
  const double geo = tsplibDistance("GEO", 12.3, 45.6, 12.3, 45.6);  // same point: acos(1) = 0, not NaN
  EXPECT_EQ(geo, 1.0);
}

TEST(Tsplib, LargestAllowedWeightsParse) {
  const double limit = kMaxCostTimesCities / 3;  // 375299968947541.33…: the largest integer below is accepted
  const std::string w = std::to_string(static_cast<long long>(limit));
  const TspProblem p = parseTsplib(header("UPPER_ROW") + w + " 1\n" + w + "\n", "big");
  EXPECT_EQ(p.cost(0, 1), std::floor(limit));
  EXPECT_TRUE(p.integerCosts());
}

TEST(Tsplib, FormatTsplibReadsBackTheSameCosts) {
  for (const bool symmetric : {true, false}) {
    const int n = 5;
    std::vector<double> c(n * n, 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j) c[i * n + j] = symmetric ? 0.1 * (i + j) + 1.0 / 3.0 : 7.25 * i + 0.001 * j + 1e9;
    const TspProblem p = TspProblem::fromMatrix(n, c, "round trip");
    const TspProblem q = parseTsplib(formatTsplib(p), "formatted");
    ASSERT_EQ(q.size(), n);
    EXPECT_EQ(q.symmetric(), symmetric);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) EXPECT_EQ(q.cost(i, j), p.cost(i, j)) << i << " " << j;
  }
}

TEST(Tsplib, MalformedToursThrowInputErrorWithTheLine) {
  testing::TempDir dir;
  const std::pair<const char*, int> cases[] = {
      {"TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n1e308\n3\n-1\n", 5},
      {"TYPE: TOUR\nTOUR_SECTION\n1 99999999999\n-1\n", 3},
      {"TYPE: TOUR\nTOUR_SECTION\n1 2 nan\n", 3},
      {"TYPE: TOUR\nTOUR_SECTION\n-1e308\n", 3},
      {"TYPE: TOUR\nTOUR_SECTION\n1 2.5\n", 3},
      {"TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1 2 4\n-1\n", 4},
      {"TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1 2\n-1\n", 5},
      {"TYPE: TOUR\nDIMENSION: 2\nTOUR_SECTION\n1 2 1\n", 4},
      {"TYPE: TOUR\nDIMENSION: 1e308\nTOUR_SECTION\n1\n", 2},
      {"TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1 2\n", 4},  // truncated: no -1, too few nodes
  };
  int k = 0;
  for (const auto& [text, line] : cases) {
    const auto path = dir / ("t" + std::to_string(k++) + ".tour");
    std::ofstream(path) << text;
    try {
      readTour(path);
      ADD_FAILURE() << text << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << text << ": " << e.what();
      EXPECT_EQ(e.source(), path.string());
    }
  }
  std::ofstream(dir / "none.tour") << "TYPE: TOUR\n1 2 3\n";
  EXPECT_THROW(readTour(dir / "none.tour"), InputError);
  std::ofstream(dir / "eof.tour") << "DIMENSION : 3\nTOUR_SECTION\n3 1 2 EOF\n";
  EXPECT_EQ(readTour(dir / "eof.tour"), (std::vector<int>{2, 0, 1}));
}

TEST(TspProblem, SizeAndCostLimitsAreCheckedBeforeAnyAllocation) {
  try {
    TspProblem::fromMatrix(kMaxCities + 1, {});  // no 5001² matrix is needed to be refused
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("supported maximum of 5000"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TspProblem::fromPoints(std::vector<Eigen::Vector2d>(kMaxCities + 1, Eigen::Vector2d::Zero())),
               InputError);
  EXPECT_THROW(TspProblem::fromPoints({Eigen::Vector2d(0, 0), Eigen::Vector2d(2e9, 0)}), InputError);
  const double limit = kMaxCostTimesCities / 3;
  EXPECT_NO_THROW(TspProblem::fromMatrix(3, {0, limit, 1, limit, 0, 1, 1, 1, 0}));
  EXPECT_THROW(TspProblem::fromMatrix(3, {0, limit * 1.001, 1, limit, 0, 1, 1, 1, 0}), InputError);
  EXPECT_THROW(TspProblem::fromMatrix(2, {0, 1e308, 1, 0}), InputError);
  TsplibOptions options;
  options.max_dimension = kMaxCities + 1;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_THROW(parseTsplib(header("UPPER_ROW") + "1 2\n3\n", "x", options), InputError);
}

TEST(Tsplib, EmptyFileIsAnError) {
  EXPECT_THROW(parseTsplib("", "empty"), InputError);
  EXPECT_THROW(parseTsplib(std::string("NAME: x\n") + kCoords, "no_header"), InputError);
}

}  // namespace
}  // namespace hnav::tsp
