// The optimality proof does not depend on the cost scale: integer costs scaled by 1e6 (and up to the 2^50 / n
// limit), costs scaled by 1e-3 (no longer integers) and real-valued costs are certified at exactly the optimum
// times the scale — against Held–Karp for n ≤ 16 and against TSPLIB's published optima (skipped without data).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hnav/tsp/held_karp.hpp"
#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"
#include "test_support.hpp"

namespace hnav::tsp {
namespace {

/// `p` with every cost multiplied by `scale` (same kind, start and end).
TspProblem scaled(const TspProblem& p, double scale) {
  const int n = p.size();
  std::vector<double> c(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(i) * n + j] = p.cost(i, j) * scale;
  TspProblem q = TspProblem::fromMatrix(n, std::move(c), p.name());
  if (p.kind() == TourKind::kOpenFromStart) q.setOpenPath(p.start());
  if (p.kind() == TourKind::kFixedEnds) q.setFixedEnds(p.start(), p.end());
  return q;
}

/// A TSPLIB-like instance: nint Euclidean distances between random points of a 1000 × 1000 square, symmetric,
/// or asymmetric with a random integer surcharge per arc.
TspProblem integerInstance(int n, bool symmetric, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::uniform_int_distribution<int> surcharge(0, 40);
  std::vector<Eigen::Vector2d> pts(n);
  for (auto& q : pts) q = Eigen::Vector2d(u(rng), u(rng));
  std::vector<double> c(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) c[static_cast<std::size_t>(i) * n + j] = std::floor((pts[i] - pts[j]).norm() + 0.5);
  if (!symmetric) {
    for (auto& x : c) x += x > 0.0 ? surcharge(rng) : 0;
  }
  return TspProblem::fromMatrix(n, std::move(c), "integer_" + std::to_string(seed));
}

TspSummary solveExact(const TspProblem& p) {
  TspSolverOptions o;
  o.method = SolveMethod::kExact;
  o.time_limit_s = 60;
  return TspSolver::solve(p, o);
}

TEST(CertifiedScale, IntegerCostsScaledByAMillionAreCertifiedExactly) {
  for (int n = 8; n <= 16; n += 4) {
    for (int variant = 0; variant < 3; ++variant) {
      TspProblem p = integerInstance(n, variant != 2, 100 + static_cast<std::uint64_t>(n));
      if (variant == 1) p.setFixedEnds(0, n / 2);
      const double optimum = heldKarp(p).length;
      const TspProblem q = scaled(p, 1e6);
      ASSERT_TRUE(q.integerCosts());
      const TspSummary s = solveExact(q);
      const std::string label = "n=" + std::to_string(n) + " variant " + std::to_string(variant);
      EXPECT_TRUE(s.optimal) << label;
      EXPECT_EQ(s.length, optimum * 1e6) << label;  // integer sums below 2^53: exact
      EXPECT_EQ(s.lower_bound, optimum * 1e6) << label;
      EXPECT_EQ(p.routeLength(s.tour), optimum) << label;
    }
  }
}

TEST(CertifiedScale, CostsAtTheLimitOfTwoToTheFiftyAreCertifiedExactly) {
  const int n = 12;
  const TspProblem p = integerInstance(n, true, 9);
  double largest = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) largest = std::max(largest, p.cost(i, j));
  const double factor = std::floor(kMaxCostTimesCities / n / largest);  // integer factor: costs stay integers
  const TspProblem q = scaled(p, factor);
  const TspSummary s = solveExact(q);
  EXPECT_TRUE(s.optimal);
  EXPECT_EQ(s.length, heldKarp(p).length * factor);
  EXPECT_EQ(s.lower_bound, s.length);
}

TEST(CertifiedScale, CostsScaledByOneThousandthFindTheTrueOptimum) {
  for (int n = 8; n <= 16; n += 4) {
    for (int variant = 0; variant < 3; ++variant) {
      TspProblem p = integerInstance(n, variant != 2, 200 + static_cast<std::uint64_t>(n));
      if (variant == 1) p.setOpenPath(1);
      const double optimum = heldKarp(p).length;
      const TspProblem q = scaled(p, 1e-3);
      ASSERT_FALSE(q.integerCosts());
      const TspSummary s = solveExact(q);
      const std::string label = "n=" + std::to_string(n) + " variant " + std::to_string(variant);
      EXPECT_TRUE(s.optimal) << label;
      // The next-best tour is ≥ 1e-3 longer, far beyond the 1e-9 relative tolerance: the tour is the optimum.
      EXPECT_EQ(p.routeLength(s.tour), optimum) << label;
      EXPECT_NEAR(s.length, optimum * 1e-3, 1e-12 * optimum) << label;
      EXPECT_LE(s.lower_bound, s.length) << label;
      EXPECT_GE(s.lower_bound, s.length * (1 - 1e-9)) << label;
    }
  }
}

TEST(CertifiedScale, RealValuedCostsOverSixOrdersOfMagnitude) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-3.0, 3.0);
  for (int n = 10; n <= 16; n += 3) {
    for (const bool symmetric : {true, false}) {
      std::vector<double> c(static_cast<std::size_t>(n) * n, 0.0);
      for (int i = 0; i < n; ++i)
        for (int j = symmetric ? i + 1 : 0; j < n; ++j) {
          if (i == j) continue;
          c[static_cast<std::size_t>(i) * n + j] = std::pow(10.0, exponent(rng));
          if (symmetric) c[static_cast<std::size_t>(j) * n + i] = c[static_cast<std::size_t>(i) * n + j];
        }
      const TspProblem p = TspProblem::fromMatrix(n, std::move(c), "real");
      const double optimum = heldKarp(p).length;
      const TspSummary s = solveExact(p);
      EXPECT_TRUE(s.optimal) << n;
      EXPECT_NEAR(s.length, optimum, 1e-9 * optimum) << n;
      EXPECT_LE(s.lower_bound, optimum * (1 + 1e-12)) << n;
    }
  }
}

TEST(CertifiedScale, TsplibOptimaHoldAtEveryScale) {
  HNAV_REQUIRE_DATA(optima, "tsplib/optima.txt");
  // Symmetric and asymmetric instances the release build certifies in well under a second each.
  const std::pair<const char*, double> instances[] = {
      {"berlin52.tsp", 7542}, {"st70.tsp", 675}, {"kroA100.tsp", 21282}, {"ftv33.atsp", 1286}};
  for (const auto& [file, optimum] : instances) {
    const auto path = optima.parent_path() / file;
    if (!std::filesystem::exists(path)) continue;
    const TspProblem p = readTsplib(path);
    for (const double scale : {1e6, 1e-3}) {
      const TspSummary s = solveExact(scaled(p, scale));
      const std::string label = std::string(file) + " × " + std::to_string(scale);
      EXPECT_TRUE(s.optimal) << label;
      EXPECT_EQ(p.routeLength(s.tour), optimum) << label;
      if (scale > 1.0) {
        EXPECT_EQ(s.length, optimum * scale) << label;
        EXPECT_EQ(s.lower_bound, optimum * scale) << label;
      } else {
        EXPECT_NEAR(s.length, optimum * scale, 1e-12 * optimum) << label;
      }
    }
  }
}

}  // namespace
}  // namespace hnav::tsp
