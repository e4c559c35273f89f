// The exact solver against Held–Karp on random real-valued instances: symmetric, asymmetric, open, fixed ends.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hnav/core/error.hpp"
#include "hnav/tsp/held_karp.hpp"
#include "hnav/tsp/lin_kernighan.hpp"
#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"

namespace hnav::tsp {
namespace {

TspProblem randomProblem(int n, bool symmetric, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> c(static_cast<std::size_t>(n) * n, 0.0);
  if (symmetric) {
    std::vector<Eigen::Vector2d> pts(n);
    for (auto& q : pts) q = Eigen::Vector2d(u(rng), u(rng));
    return TspProblem::fromPoints(pts, "random_sym_" + std::to_string(seed));
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) c[static_cast<std::size_t>(i) * n + j] = u(rng) * 10.0;
  return TspProblem::fromMatrix(n, std::move(c), "random_asym_" + std::to_string(seed));
}

void configure(TspProblem& p, int variant, std::uint64_t seed) {
  const int n = p.size();
  const int s = static_cast<int>(seed % n);
  if (variant == 0) p.setClosedTour(s);
  if (variant == 1) p.setOpenPath(s);
  if (variant == 2) p.setFixedEnds(s, (s + 1 + static_cast<int>(seed / 7) % (n - 1)) % n);
}

TEST(ExactSmall, MatchesHeldKarpOnRandomInstances) {
  int checked = 0;
  for (int n = 4; n <= 12; ++n) {
    for (int sym = 0; sym < 2; ++sym) {
      for (int variant = 0; variant < 3; ++variant) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
          TspProblem p = randomProblem(n, sym == 1, seed * 1000 + static_cast<std::uint64_t>(n));
          configure(p, variant, seed + static_cast<std::uint64_t>(n));
          const HeldKarpResult hk = heldKarp(p);
          TspSolverOptions o;
          o.method = SolveMethod::kExact;
          o.time_limit_s = 30;
          const TspSummary s = TspSolver::solve(p, o);
          const std::string label = p.name() + " " + toString(p.kind()) + " n=" + std::to_string(n);
          std::string why;
          ASSERT_TRUE(p.isValidRoute(s.tour, &why)) << label << ": " << why;
          EXPECT_TRUE(s.optimal) << label;
          EXPECT_NEAR(s.length, hk.length, 1e-9 * hk.length) << label;
          EXPECT_NEAR(s.length, p.routeLength(s.tour), 1e-12 * std::max(1.0, s.length)) << label;
          EXPECT_LE(s.lower_bound, hk.length * (1 + 1e-9)) << label;
          if (p.kind() == TourKind::kFixedEnds) {
            EXPECT_EQ(s.tour.back(), p.end()) << label;
          }
          EXPECT_EQ(s.tour.front(), p.start()) << label;
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 9 * 2 * 3 * 3);
}

TEST(ExactSmall, HeuristicGivesValidRoutes) {
  for (int variant = 0; variant < 3; ++variant) {
    TspProblem p = randomProblem(12, variant != 1, 77);
    configure(p, variant, 5);
    const LinKernighanResult r = linKernighan(p);
    std::string why;
    EXPECT_TRUE(p.isValidRoute(r.route, &why)) << why;
    EXPECT_GE(r.length, heldKarp(p).length - 1e-9);
  }
}

TEST(ExactSmall, TinyInstances) {
  for (int n = 1; n <= 4; ++n) {
    TspProblem p = randomProblem(n, n % 2 == 0, 3);
    const TspSummary s = TspSolver::solve(p);
    EXPECT_TRUE(s.optimal);
    EXPECT_EQ(static_cast<int>(s.tour.size()), n);
    EXPECT_NEAR(s.length, heldKarp(p).length, 1e-9);
  }
}

TEST(ExactSmall, InvalidInputs) {
  EXPECT_THROW(TspProblem::fromMatrix(0, {}), InputError);
  EXPECT_THROW(TspProblem::fromMatrix(2, {0, 1, 1}), InputError);
  EXPECT_THROW(TspProblem::fromMatrix(2, {0, std::nan(""), 1, 0}), InputError);
  EXPECT_THROW(TspProblem::fromMatrix(2, {0, -1, 1, 0}), InputError);
  TspProblem p = TspProblem::fromMatrix(3, {0, 1, 2, 1, 0, 3, 2, 3, 0});
  EXPECT_THROW(p.setOpenPath(3), InputError);
  EXPECT_THROW(p.setFixedEnds(1, 1), InputError);
  TspSolverOptions o;
  o.time_limit_s = -1;
  std::string why;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_THROW(TspSolver::solve(p, o), InputError);
  EXPECT_THROW(heldKarp(TspProblem::fromMatrix(17, std::vector<double>(17 * 17, 1.0))), InputError);
}

TEST(ExactSmall, EveryOptionsStructRejectsOutOfRangeValues) {
  const TspProblem p = randomProblem(6, true, 11);
  auto rejected = [](const auto& options) {
    std::string why;
    const bool valid = options.isValid(&why);
    return !valid && !why.empty();
  };
  LinKernighanOptions lk;
  EXPECT_TRUE(lk.isValid(nullptr));
  for (const double t : {0.0, -1.0, 2e7, std::nan(""), HUGE_VAL}) {
    lk.time_limit_s = t;
    EXPECT_TRUE(rejected(lk)) << t;
    EXPECT_THROW(linKernighan(p, lk), InputError) << t;
  }
  lk = {};
  lk.neighbours = 0;
  EXPECT_TRUE(rejected(lk));
  lk = {};
  lk.threads = kMaxThreads + 1;
  EXPECT_TRUE(rejected(lk));
  lk = {};
  lk.max_kicks = -2;
  EXPECT_TRUE(rejected(lk));

  TspSolverOptions solver;
  EXPECT_TRUE(solver.isValid(nullptr));
  solver.time_limit_s = 1e300;  // would overflow the deadline arithmetic
  EXPECT_TRUE(rejected(solver));
  EXPECT_THROW(TspSolver::solve(p, solver), InputError);
  solver = {};
  solver.lk_time_limit_s = std::nan("");
  EXPECT_TRUE(rejected(solver));
  solver = {};
  solver.threads = 0;
  EXPECT_TRUE(rejected(solver));
  solver = {};
  solver.method = static_cast<SolveMethod>(7);
  EXPECT_TRUE(rejected(solver));

  TsplibOptions tsplib;
  EXPECT_TRUE(tsplib.isValid(nullptr));
  tsplib.max_dimension = 0;
  EXPECT_TRUE(rejected(tsplib));
}

}  // namespace
}  // namespace hnav::tsp
