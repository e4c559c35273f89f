// Set cover: greedy and exact (CBC) both cover every coverable element; the exact cover is minimal.
#include "hnav/coverage/set_cover.hpp"

#include "hnav/core/error.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace hnav::coverage {
namespace {

using Sets = std::vector<std::vector<std::uint32_t>>;

std::set<std::uint32_t> unionOf(const Sets& sets, const std::vector<int>& chosen) {
  std::set<std::uint32_t> out;
  for (int s : chosen) out.insert(sets[static_cast<std::size_t>(s)].begin(), sets[static_cast<std::size_t>(s)].end());
  return out;
}

/// The fewest sets covering everything coverable, by trying every subset (small instances only).
std::size_t bruteForceMinimum(const Sets& sets) {
  const std::set<std::uint32_t> all = unionOf(sets, [&] {
    std::vector<int> every;
    for (std::size_t i = 0; i < sets.size(); ++i) every.push_back(static_cast<int>(i));
    return every;
  }());
  std::size_t best = sets.size();
  for (std::uint32_t mask = 0; mask < (1U << sets.size()); ++mask) {
    std::vector<int> chosen;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if ((mask >> i) & 1U) chosen.push_back(static_cast<int>(i));
    }
    if (chosen.size() < best && unionOf(sets, chosen) == all) best = chosen.size();
  }
  return best;
}

TEST(SetCover, ExactBeatsGreedyWhereGreedyIsFooled) {
  // Greedy takes the 4-element set first and then needs two more; {0,1,2} + {3,4,5} is the optimum.
  const Sets sets = {{0, 1, 2}, {3, 4, 5}, {0, 1, 3, 4}};
  CoverOptions greedy_options;
  greedy_options.method = CoverMethod::kGreedy;
  const SetCover greedy = coverSets(sets, 6, {}, greedy_options);
  EXPECT_EQ(greedy.chosen.size(), 3U);
  EXPECT_EQ(greedy.chosen.front(), 2);
  EXPECT_EQ(greedy.newly_covered, (std::vector<std::size_t>{4, 1, 1}));
  CoverOptions exact_options;
  exact_options.method = CoverMethod::kExact;
  const SetCover exact = coverSets(sets, 6, {}, exact_options);
  EXPECT_EQ(exact.method, "exact");
  EXPECT_TRUE(exact.optimal);
  EXPECT_EQ(exact.chosen.size(), 2U);
  EXPECT_EQ(exact.covered, 6U);
}

TEST(SetCover, RandomInstancesAreCoveredAndExactIsMinimal) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 25; ++trial) {
    const std::uint32_t universe = 30;
    Sets sets(12);
    for (auto& s : sets) {
      std::set<std::uint32_t> pick;
      const int size = 2 + static_cast<int>(rng() % 8);
      while (static_cast<int>(pick.size()) < size) pick.insert(static_cast<std::uint32_t>(rng() % (universe - 3)));
      s.assign(pick.begin(), pick.end());
    }
    std::vector<int> every;
    for (std::size_t i = 0; i < sets.size(); ++i) every.push_back(static_cast<int>(i));
    const std::set<std::uint32_t> coverable = unionOf(sets, every);  // elements 27..29 are in no set
    CoverOptions options;
    options.method = CoverMethod::kGreedy;
    const SetCover greedy = coverSets(sets, universe, {}, options);
    options.method = CoverMethod::kExact;
    const SetCover exact = coverSets(sets, universe, {}, options);
    EXPECT_EQ(unionOf(sets, greedy.chosen), coverable);
    EXPECT_EQ(unionOf(sets, exact.chosen), coverable);
    EXPECT_EQ(greedy.covered, coverable.size());
    EXPECT_EQ(exact.covered, coverable.size());
    EXPECT_LE(exact.chosen.size(), greedy.chosen.size());
    EXPECT_EQ(exact.chosen.size(), bruteForceMinimum(sets)) << "trial " << trial;
    for (std::size_t k = 1; k < greedy.newly_covered.size(); ++k) {
      EXPECT_GE(greedy.newly_covered[k - 1], greedy.newly_covered[k]) << "greedy adds most first";
    }
  }
}

TEST(SetCover, TiesGoToTheCheaperSetAndBadMethodsAreRejected) {
  const Sets sets = {{0, 1}, {0, 1}, {2}};
  CoverOptions options;
  options.method = CoverMethod::kGreedy;
  const SetCover cover = coverSets(sets, 3, {2.0, 1.0, 5.0}, options);
  ASSERT_EQ(cover.chosen.size(), 2U);
  EXPECT_EQ(cover.chosen[0], 1);
  EXPECT_THROW(parseCoverMethod("fastest"), InputError);
  EXPECT_EQ(parseCoverMethod("exact"), CoverMethod::kExact);
  const SetCover none = coverSets({}, 4, {}, CoverOptions{});
  EXPECT_TRUE(none.chosen.empty());
  EXPECT_EQ(none.covered, 0U);
}

}  // namespace
}  // namespace hnav::coverage
