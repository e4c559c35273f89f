// Seeded mutation of TSPLIB instances and .tour files (bit flips, truncation, duplicated spans, dropped lines,
// numbers replaced by extremes such as 1e308, -1e308, nan, inf, 99999999999): every mutant either parses into a
// valid problem or throws InputError — never another exception, a crash, a hang or a huge allocation — and every
// mutant that parses is solved exactly without aborting, to Held–Karp's length whenever it claims optimality.

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/tsp/held_karp.hpp"
#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"
#include "test_support.hpp"

namespace hnav::tsp {
namespace {

const char* const kInstances[] = {
    "NAME: euc\nTYPE: TSP\nDIMENSION: 7\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 10 0\n"
    "3 20 5.5\n4 15 15\n5 5 12\n6 8 6\n7 -3 9\nEOF\n",
    "NAME: upper\nTYPE: TSP\nDIMENSION: 6\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
    "EDGE_WEIGHT_SECTION\n29 82 46 68 52\n55 46 42 43\n68 46 55\n82 15\n74\nEOF\n",
    "NAME: lower\nTYPE: TSP\nDIMENSION: 5\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: LOWER_DIAG_ROW\n"
    "EDGE_WEIGHT_SECTION\n0\n3 0\n9 7 0\n4 5 2 0\n8 6 7 3 0\nEOF\n",
    "NAME: full\nTYPE: ATSP\nDIMENSION: 5\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n"
    "EDGE_WEIGHT_SECTION\n9999 3 9 7 4\n5 9999 2 8 6\n7 4 9999 3 9\n2 8 6 9999 5\n6 3 7 4 9999\nEOF\n",
    "NAME: geo\nTYPE: TSP\nDIMENSION: 5\nEDGE_WEIGHT_TYPE: GEO\nNODE_COORD_SECTION\n1 38.24 20.42\n2 39.57 26.15\n"
    "3 40.56 25.32\n4 36.26 23.12\n5 33.48 10.54\nEOF\n",
    "NAME: att\nTYPE: TSP\nDIMENSION: 6\nEDGE_WEIGHT_TYPE: ATT\nNODE_COORD_SECTION\n1 6734 1453\n2 2233 10\n"
    "3 5530 1424\n4 401 841\n5 3082 1644\n6 7608 4458\nEOF\n",
};

const char* const kTour = "NAME: t.tour\nTYPE: TOUR\nDIMENSION: 6\nTOUR_SECTION\n1\n3\n2\n6\n4\n5\n-1\nEOF\n";

const char* const kExtremes[] = {"1e308", "-1e308", "nan", "inf", "-inf", "99999999999", "0", "-1",
                                 "1e-300", "2147483648", "4294967297", "1e15", "-0", "1e400", "0x10", "5001"};

/// Spans of digits (with sign, point and exponent) in text: the numbers a mutation may replace.
std::vector<std::pair<std::size_t, std::size_t>> numberSpans(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isdigit(static_cast<unsigned char>(text[i])) == 0) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) != 0 || text[j] == '.')) ++j;
    spans.emplace_back(i, j - i);
    i = j;
  }
  return spans;
}

/// One to three random mutations of text.
std::string mutate(std::string text, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  const std::size_t count = 1 + pick(3);
  for (std::size_t m = 0; m < count && !text.empty(); ++m) {
    switch (pick(6)) {
      case 0: {  // flip one bit
        text[pick(text.size())] ^= static_cast<char>(1 << pick(8));
        break;
      }
      case 1: {  // truncate
        text.resize(pick(text.size()));
        break;
      }
      case 2: {  // duplicate a span in place
        const std::size_t at = pick(text.size());
        const std::size_t len = 1 + pick(std::min<std::size_t>(80, text.size() - at));
        text.insert(at, text.substr(at, len));
        break;
      }
      case 3: {  // drop a line
        const std::size_t at = text.rfind('\n', pick(text.size()));
        const std::size_t from = at == std::string::npos ? 0 : at + 1;
        const std::size_t to = text.find('\n', from);
        text.erase(from, to == std::string::npos ? std::string::npos : to - from + 1);
        break;
      }
      default: {  // replace a number by an extreme one
        const auto spans = numberSpans(text);
        if (spans.empty()) break;
        const auto [at, len] = spans[pick(spans.size())];
        text.replace(at, len, kExtremes[pick(std::size(kExtremes))]);
        break;
      }
    }
  }
  return text;
}

long peakResidentKilobytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

TEST(TsplibMutation, EveryMutantParsesOrThrowsInputErrorAndSolvesWithoutAborting) {
  std::mt19937_64 rng(20261220);
  const long rss_before = peakResidentKilobytes();
  int parsed = 0;
  int rejected = 0;
  int proved = 0;
  for (int round = 0; round < 3000; ++round) {
    for (const char* original : kInstances) {
      const std::string text = mutate(original, rng);
      std::optional<TspProblem> problem;
      try {
        problem = parseTsplib(text, "mutant");
      } catch (const InputError& e) {
        ++rejected;
        EXPECT_EQ(e.source(), "mutant");
        continue;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << text;
        continue;
      }
      ++parsed;
      ASSERT_GE(problem->size(), 1) << text;
      ASSERT_LE(problem->size(), kMaxCities) << text;
      if (problem->size() > 12) continue;  // a duplicated span may add cities; Held–Karp stays cheap up to 12
      TspSolverOptions options;
      options.method = SolveMethod::kExact;
      options.time_limit_s = 10;
      TspSummary s;
      try {
        s = TspSolver::solve(*problem, options);
      } catch (const std::exception& e) {
        ADD_FAILURE() << "solve threw: " << e.what() << "\n" << text;
        continue;
      }
      std::string why;
      EXPECT_TRUE(problem->isValidRoute(s.tour, &why)) << why << "\n" << text;
      if (s.optimal) {
        ++proved;
        const double reference = heldKarp(*problem).length;
        EXPECT_NEAR(s.length, reference, 1e-9 * std::max(1.0, reference)) << text;
      }
    }
  }
  EXPECT_GT(parsed, 1000);  // the mutations leave many files valid …
  EXPECT_GT(rejected, 1000);  // … and break many
  EXPECT_GT(proved, 1000);
  EXPECT_LT(peakResidentKilobytes() - rss_before, 256 * 1024) << "a mutant made the reader allocate > 256 MB";
}

TEST(TsplibMutation, EveryMutatedTourParsesOrThrowsInputError) {
  testing::TempDir dir;
  std::mt19937_64 rng(7);
  const auto path = dir / "mutant.tour";
  int parsed = 0;
  for (int round = 0; round < 1000; ++round) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << mutate(kTour, rng);
    try {
      const std::vector<int> route = readTour(path);
      for (const int c : route) {
        EXPECT_GE(c, 0);
        EXPECT_LT(c, kMaxCities);
      }
      ++parsed;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
    }
  }
  EXPECT_GT(parsed, 50);
}

}  // namespace
}  // namespace hnav::tsp
