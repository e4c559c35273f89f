// Every TSPLIB instance with a known optimum (optima.txt) is solved exactly to that length with optimal == true.
// The quick subset (what runs in about a minute on two cores) is the default; HNAV_TSP_FULL=1 runs all of them.
// Sanitizer (ASan) builds skip instances above 70 cities.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"
#include "test_support.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define HNAV_TSP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HNAV_TSP_SANITIZED 1
#endif
#endif
#ifndef HNAV_TSP_SANITIZED
#define HNAV_TSP_SANITIZED 0
#endif

namespace hnav::tsp {
namespace {

constexpr int kQuickMaxCities = HNAV_TSP_SANITIZED ? 70 : 280;

struct Known {
  std::string name;
  double optimum;
};

std::vector<Known> readKnown(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<Known> out;
  std::string name;
  double value = 0.0;
  while (in >> name >> value) out.push_back({name, value});
  return out;
}

TEST(TsplibOptima, ExactSolverReachesEveryKnownOptimum) {
  HNAV_REQUIRE_DATA(optima, "tsplib/optima.txt");
  const bool full = std::getenv("HNAV_TSP_FULL") != nullptr;
  int solved = 0;
  for (const Known& k : readKnown(optima)) {
    std::filesystem::path file = optima.parent_path() / (k.name + ".tsp");
    if (!std::filesystem::exists(file)) file = optima.parent_path() / (k.name + ".atsp");
    if (!std::filesystem::exists(file)) continue;
    const TspProblem p = readTsplib(file);
    if (!full && p.size() > kQuickMaxCities) continue;
    TspSolverOptions o;
    o.method = SolveMethod::kExact;
    o.time_limit_s = 120;
    const TspSummary s = TspSolver::solve(p, o);
    std::string why;
    EXPECT_TRUE(p.isValidRoute(s.tour, &why)) << k.name << ": " << why;
    EXPECT_EQ(s.length, k.optimum) << k.name;
    EXPECT_TRUE(s.optimal) << k.name;
    EXPECT_EQ(s.lower_bound, k.optimum) << k.name;
    // The profile's parts are disjoint pieces of the solve's CPU time (1 ms slack for the clock's granularity).
    EXPECT_GE(s.lp_seconds, 0.0) << k.name;
    EXPECT_GE(s.separation_seconds, 0.0) << k.name;
    EXPECT_GE(s.strong_seconds, 0.0) << k.name;
    EXPECT_LE(s.lp_seconds + s.separation_seconds + s.strong_seconds, s.cpu_seconds + 1e-3) << k.name;
    std::printf("  %-10s n=%4d length=%9.0f proved=%d nodes=%5ld cuts=%6ld %7.3f s (cpu %7.3f s) LK %.0f\n",
                k.name.c_str(), p.size(), s.length, s.optimal ? 1 : 0, s.nodes, s.cuts, s.seconds, s.cpu_seconds,
                s.lk_length);
    ++solved;
  }
  EXPECT_GT(solved, 0);
}

}  // namespace
}  // namespace hnav::tsp
