// FAB-MAP: the Chow–Liu tree is a normalised distribution that captures a copied word, posteriors have the
// hand-computed value on a one-word case, the sparse evaluation equals the dense one, and the model file
// round-trips and rejects bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/slam/fabmap.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

// Frames over 3 words: word 1 occurs exactly when word 0 does, word 2 independently with probability 0.3.
std::vector<std::vector<int>> copiedWordFrames() {
  std::mt19937_64 rng(3);
  std::bernoulli_distribution half(0.5), some(0.3);
  std::vector<std::vector<int>> frames;
  for (int f = 0; f < 400; ++f) {
    std::vector<int> words;
    if (half(rng)) words = {0, 1};
    if (some(rng)) words.push_back(2);
    frames.push_back(words);
  }
  return frames;
}

TEST(ChowLiuTree, LinksTheCopiedWordAndIsANormalisedDistribution) {
  const ChowLiuTree tree = ChowLiuTree::learn(copiedWordFrames(), 3);
  // The copy pair shares about ln 2 nats, the independent word nothing: 0 and 1 are linked.
  EXPECT_TRUE(tree.parent[1] == 0 || tree.parent[0] == 1);
  const int child = tree.parent[1] == 0 ? 1 : 0;
  EXPECT_GT(tree.given_present[static_cast<std::size_t>(child)], 0.99);
  EXPECT_LT(tree.given_absent[static_cast<std::size_t>(child)], 0.01);
  double total = 0.0;
  for (int mask = 0; mask < 8; ++mask) {
    std::vector<int> present;
    for (int w = 0; w < 3; ++w) {
      if (mask & (1 << w)) present.push_back(w);
    }
    total += std::exp(tree.logProbability(present));
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
  EXPECT_GT(tree.logProbability({0, 1}), tree.logProbability({0}) + 3.0);  // a broken copy is unlikely
  EXPECT_THROW(ChowLiuTree::learn({{0}}, 3), InputError);
  EXPECT_THROW(ChowLiuTree::learn({{0}, {5}}, 3), InputError);
}

FabMapModel oneWordModel() {
  FabMapModel model;
  model.tree.parent = {-1};
  model.tree.marginal = model.tree.given_absent = model.tree.given_present = {0.5};
  model.tree.frames = 2;
  model.samples = {{}};  // one training frame without the word
  model.vocabulary_words = 1;
  model.descriptor = "ours";
  return model;
}

TEST(FabMap, PosteriorOfAOneWordCaseHasTheHandComputedValue) {
  FabMapOptions options;
  options.p_detect = 0.8;
  options.p_false = 0.1;
  options.p_new_place = 0.5;
  options.smoothing = 1.0;
  FabMapRecognizer fabmap(oneWordModel(), options);
  fabmap.add(7, {0});
  // Seen at place 7: p(e | L7) = 0.8·0.5 / (0.8·0.5 + 0.1·0.5) = 8/9, so p(z | L7) = 8/9·0.8 + 1/9·0.1 = 0.65/0.9.
  // The new-place sample saw nothing: p(e) = 0.2·0.5 / (0.2·0.5 + 0.9·0.5) = 2/11, p(z | new) = (2·0.8 + 9·0.1)/11.
  const double seen = (8.0 / 9.0) * 0.8 + (1.0 / 9.0) * 0.1;
  const double fresh = (2.0 * 0.8 + 9.0 * 0.1) / 11.0;
  const auto posterior = fabmap.posterior({0});
  ASSERT_EQ(posterior.places.size(), 1u);
  EXPECT_EQ(posterior.places[0].place, 7);
  EXPECT_NEAR(posterior.places[0].score, seen / (seen + fresh), 1e-12);
  EXPECT_NEAR(posterior.new_place, fresh / (seen + fresh), 1e-12);
  EXPECT_NEAR(fabmap.logLikelihood({0}, {0}), std::log(seen), 1e-12);
  // Not observing the word now favours the new place.
  const auto absent = fabmap.posterior({});
  EXPECT_NEAR(absent.new_place, (1.0 - fresh) / ((1.0 - seen) + (1.0 - fresh)), 1e-12);
  // Smoothing σ mixes in the uniform distribution over the place and the new place.
  options.smoothing = 0.9;
  FabMapRecognizer smoothed(oneWordModel(), options);
  smoothed.add(7, {0});
  EXPECT_NEAR(smoothed.posterior({0}).places[0].score, 0.9 * seen / (seen + fresh) + 0.05, 1e-12);
}

TEST(FabMap, SparsePosteriorEqualsTheDenseLikelihoodsAndFindsTheRevisitedPlace) {
  const auto frames = copiedWordFrames();
  std::vector<std::vector<int>> wide;  // 12 words: three copies of the 3-word pattern plus noise words
  for (std::size_t f = 0; f < frames.size(); ++f) {
    std::vector<int> words;
    for (int w : frames[f]) {
      words.push_back(w);
      words.push_back(w + 3 * static_cast<int>(f % 3));
    }
    words.push_back(9 + static_cast<int>(f % 3));
    wide.push_back(words);
  }
  FabMapOptions options;
  options.smoothing = 1.0;
  FabMapRecognizer fabmap(FabMapModel::learn(wide, 12, "ours", 50), options);
  const std::vector<std::vector<int>> places{{0, 1, 9}, {3, 4, 5, 10}, {6, 7, 8, 2, 11}};
  for (std::size_t p = 0; p < places.size(); ++p) fabmap.add(static_cast<int>(p) * 10, places[p]);
  const std::vector<int> query{3, 4, 5, 10};
  const auto posterior = fabmap.posterior(query);
  ASSERT_EQ(posterior.places.size(), 3u);
  EXPECT_EQ(posterior.places[0].place, 10);
  double total = posterior.new_place;
  for (const auto& m : posterior.places) total += m.score;
  EXPECT_NEAR(total, 1.0, 1e-9);
  // Ratios of posteriors are ratios of the dense likelihoods (equal priors).
  const double a = fabmap.logLikelihood(query, places[1]);
  const double b = fabmap.logLikelihood(query, places[0]);
  double p10 = 0.0, p0 = 0.0;
  for (const auto& m : posterior.places) (m.place == 10 ? p10 : m.place == 0 ? p0 : total) = m.score;
  EXPECT_NEAR(std::log(p10 / p0), a - b, 1e-9);
  EXPECT_EQ(fabmap.query(query, 1).size(), 1u);
  EXPECT_THROW(fabmap.add(10, {1}), std::logic_error);
  EXPECT_THROW(fabmap.posterior({12}), InputError);
}

TEST(FabMap, ModelFileRoundTripsAndBadFilesAreInputErrors) {
  hnav::testing::TempDir dir;
  const FabMapModel model = FabMapModel::learn(copiedWordFrames(), 3, "orb", 20);
  model.save(dir.path() / "fabmap.json");
  const FabMapModel back = FabMapModel::load(dir.path() / "fabmap.json");
  EXPECT_EQ(back.tree.parent, model.tree.parent);
  EXPECT_EQ(back.samples, model.samples);
  EXPECT_EQ(back.descriptor, "orb");
  for (const std::string& text : {std::string("{"), std::string("{\"format\": \"hnav-fabmap\", \"version\": 1}"),
                                 std::string("[1, 2]")}) {
    std::ofstream(dir.path() / "bad.json") << text;
    EXPECT_THROW(FabMapModel::load(dir.path() / "bad.json"), InputError) << text;
  }
  nlohmann::json j = nlohmann::json::parse(hnav::readFile(dir.path() / "fabmap.json"));
  j["marginal"][0] = 1.5;
  std::ofstream(dir.path() / "bad.json") << j.dump();
  EXPECT_THROW(FabMapModel::load(dir.path() / "bad.json"), InputError);
  FabMapOptions bad;
  bad.p_false = 0.5;
  bad.p_detect = 0.4;
  EXPECT_THROW(FabMapRecognizer(model, bad), InputError);
}

}  // namespace
}  // namespace hnav::slam
