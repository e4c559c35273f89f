// The binary vocabulary: majority centres, clusters that separate well-separated groups, determinism, the file
// round trip and every kind of damaged file.

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "cli_runner.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/slam/vocabulary.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

// `groups` random 32-byte prototypes, `per_group` noisy copies of each (about 8 of 256 bits flipped).
cv::Mat clusteredDescriptors(int groups, int per_group, std::vector<int>& label, std::uint64_t seed = 5) {
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> byte(0, 255), bit(0, 255);
  cv::Mat prototypes(groups, 32, CV_8UC1);
  for (int g = 0; g < groups; ++g) {
    for (int b = 0; b < 32; ++b) prototypes.at<std::uint8_t>(g, b) = static_cast<std::uint8_t>(byte(random));
  }
  cv::Mat out(groups * per_group, 32, CV_8UC1);
  label.clear();
  for (int i = 0; i < out.rows; ++i) {
    const int g = i % groups;
    prototypes.row(g).copyTo(out.row(i));
    for (int f = 0; f < 8; ++f) {
      const int b = bit(random);
      out.at<std::uint8_t>(i, b / 8) ^= static_cast<std::uint8_t>(1u << (b % 8));
    }
    label.push_back(g);
  }
  return out;
}

TEST(Vocabulary, MajorityCentreVotesEachBit) {
  cv::Mat rows = (cv::Mat_<std::uint8_t>(3, 2) << 0b00000111, 0xFF, 0b00000011, 0x00, 0b00000001, 0x0F);
  const auto centre = majorityCentre(rows, {0, 1, 2});
  EXPECT_EQ(centre[0], 0b00000011);
  EXPECT_EQ(centre[1], 0x0F);
  EXPECT_EQ(majorityCentre(rows, {0, 1})[1], 0x00);  // a tie gives 0
}

TEST(Vocabulary, OneLevelSeparatesSeparatedGroups) {
  std::vector<int> label;
  const cv::Mat d = clusteredDescriptors(6, 40, label);
  VocabularyOptions options;
  options.branching = 6;
  options.depth = 1;
  const BinaryVocabulary v = BinaryVocabulary::train(d, options, "test");
  EXPECT_EQ(v.words(), 6);
  // Every group maps to one word and different groups to different words.
  std::vector<int> word_of_group(6, -1);
  std::vector<char> used(6, 0);
  const std::vector<int> words = v.wordsOf(d);
  for (int i = 0; i < d.rows; ++i) {
    const int g = label[static_cast<std::size_t>(i)];
    if (word_of_group[static_cast<std::size_t>(g)] < 0) {
      word_of_group[static_cast<std::size_t>(g)] = words[static_cast<std::size_t>(i)];
      EXPECT_FALSE(used[static_cast<std::size_t>(words[static_cast<std::size_t>(i)])]);
      used[static_cast<std::size_t>(words[static_cast<std::size_t>(i)])] = 1;
    }
    EXPECT_EQ(words[static_cast<std::size_t>(i)], word_of_group[static_cast<std::size_t>(g)]) << i;
  }
}

TEST(Vocabulary, DeepTreeIsDeterministicAndRoundTrips) {
  std::vector<int> label;
  const cv::Mat d = clusteredDescriptors(20, 30, label);
  VocabularyOptions options;
  options.branching = 4;
  options.depth = 3;
  const BinaryVocabulary a = BinaryVocabulary::train(d, options, "ours");
  const BinaryVocabulary b = BinaryVocabulary::train(d, options, "ours");
  EXPECT_EQ(a.wordsOf(d), b.wordsOf(d));
  EXPECT_GT(a.words(), 16);
  EXPECT_LE(a.words(), 64);
  hnav::testing::TempDir dir;
  a.save(dir / "v.bin");
  const BinaryVocabulary c = BinaryVocabulary::load(dir / "v.bin");
  EXPECT_EQ(c.wordsOf(d), a.wordsOf(d));
  EXPECT_EQ(c.info(), a.info());
  EXPECT_EQ(c.descriptorName(), "ours");
}

TEST(Vocabulary, DamagedFilesAreInputErrors) {
  std::vector<int> label;
  const cv::Mat d = clusteredDescriptors(8, 20, label);
  VocabularyOptions options;
  options.branching = 3;
  options.depth = 2;
  hnav::testing::TempDir dir;
  BinaryVocabulary::train(d, options, "ours").save(dir / "v.bin");
  const std::string good = readFile(dir / "v.bin");
  const auto expectBad = [&](const std::string& bytes, const char* what) {
    writeFileAtomic(dir / "bad.bin", bytes);
    EXPECT_THROW(BinaryVocabulary::load(dir / "bad.bin"), InputError) << what;
  };
  expectBad("", "empty");
  expectBad("HNAVVOC2" + good.substr(8), "magic");
  expectBad(good.substr(0, good.size() - 5), "truncated");
  expectBad(good + "x", "trailing byte");
  std::string wrong_child = good;
  const std::size_t first_node = 8 + 7 * 4 + 4 + 4;  // header, name "ours", node count
  wrong_child[first_node] = static_cast<char>(0);      // the root's first child becomes itself
  expectBad(wrong_child, "cycle");
  std::string huge_words = good;
  huge_words[8 + 12 + 3] = static_cast<char>(0x7F);   // words ≈ 2^31
  expectBad(huge_words, "words");
  std::mt19937 random(11);
  for (int trial = 0; trial < 300; ++trial) {  // random byte damage: an InputError or a consistent tree, never a crash
    std::string bytes = good;
    bytes[random() % bytes.size()] = static_cast<char>(random() & 0xFF);
    writeFileAtomic(dir / "m.bin", bytes);
    try {
      const BinaryVocabulary v = BinaryVocabulary::load(dir / "m.bin");
      for (int i = 0; i < d.rows; ++i) {
        const int w = v.wordOf(d.ptr<std::uint8_t>(i));
        ASSERT_TRUE(w >= 0 && w < v.words());
      }
    } catch (const InputError&) {
    }
  }
  EXPECT_THROW(BinaryVocabulary::train(d.rowRange(0, 2), options, "ours"), InputError);
  cv::Mat floats(10, 4, CV_32FC1, cv::Scalar(0));
  EXPECT_THROW(BinaryVocabulary::train(floats, options, "sift"), InputError);
}

TEST(Vocabulary, CliTrainsOnASequenceAndReportsInfo) {
  HNAV_REQUIRE_DATA(seq, "rgbd-seq/freiburg3_long_office_household_first16/rgb.txt");
  hnav::testing::TempDir dir;
  auto r = hnav::testing::runCli("slam vocab train '" + seq.parent_path().string() +
                                     "' --every 8 --branching 4 --depth 3 --quiet --out '" + (dir / "v.bin").string() + "'",
                                 dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = hnav::testing::runCli("slam vocab info '" + (dir / "v.bin").string() + "' --json", dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["descriptor"], "ours");
  EXPECT_GT(info["words"].get<int>(), 20);
  EXPECT_GT(info["trained_on"].get<int>(), 500);
  writeFileAtomic(dir / "junk.bin", "junk");
  r = hnav::testing::runCli("slam vocab info '" + (dir / "junk.bin").string() + "'", dir / "run");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("junk.bin"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hnav::slam
