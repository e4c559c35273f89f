// The bag-of-words recogniser: identical places score 1, disjoint ones are not returned, the closest place
// ranks first, common words weigh less (idf), and end to end with the vocabulary on real frames.

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/slam/place_recognition.hpp"
#include "hnav/slam/tracker.hpp"
#include "hnav/slam/vocabulary.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

TEST(BowRecognizer, ScoresFollowTheL1ScoreOfTfIdfVectors) {
  BowRecognizer bow;
  bow.add(0, {1, 2, 3, 4, 99});
  bow.add(1, {5, 6, 7, 8, 99});
  bow.add(2, {1, 2, 3, 9, 99});
  EXPECT_EQ(bow.size(), 3u);
  // The same words as place 0: score 1 there, place 2 second, place 1 (only the ubiquitous word 99) absent.
  const auto same = bow.query({1, 2, 3, 4, 99}, 10);
  ASSERT_EQ(same.size(), 2u);
  EXPECT_EQ(same[0].place, 0);
  EXPECT_NEAR(same[0].score, 1.0, 1e-12);
  EXPECT_EQ(same[1].place, 2);
  EXPECT_GT(same[1].score, 0.0);
  EXPECT_LT(same[1].score, 1.0);
  // Word 99 is in every place: idf 0, so a query of it alone finds nothing.
  EXPECT_TRUE(bow.query({99, 99}, 10).empty());
  EXPECT_TRUE(bow.query({42}, 10).empty());
  EXPECT_EQ(bow.query({5, 6}, 1).size(), 1u);
  EXPECT_EQ(bow.query({5, 6}, 1)[0].place, 1);
  EXPECT_THROW(bow.add(1, {1}), std::logic_error);
}

TEST(BowRecognizer, RepeatedWordsWeighByTermFrequency) {
  BowRecognizer bow;
  bow.add(10, {1, 1, 1, 2});
  bow.add(20, {1, 2, 2, 2});
  bow.add(30, {7});
  const auto a = bow.query({1, 1, 1, 2}, 3);
  ASSERT_GE(a.size(), 2u);
  EXPECT_EQ(a[0].place, 10);
  EXPECT_NEAR(a[0].score, 1.0, 1e-12);
  EXPECT_EQ(a[1].place, 20);
  EXPECT_NEAR(a[1].score, 0.5, 1e-12);  // shares 1/4 + 1/4 of the normalised mass: ½ (2·¼ + 2·¼)
}

TEST(BowRecognizer, RecognisesTheSameViewAmongRealFrames) {
  HNAV_REQUIRE_DATA(list, "rgbd-seq/freiburg3_long_office_household_first16/rgb.txt");
  const auto dir = list.parent_path();
  const auto frames = features::readTumSequence(dir);
  const auto camera = features::loadCameraIntrinsics(dir / "camera.yaml");
  const auto orb = features::makeDescriptor("orb");
  const TrackerOptions options;
  std::vector<FrameFeatures> described;
  cv::Mat all;
  for (const std::size_t i : {std::size_t{0}, std::size_t{15}}) {
    described.push_back(extractFeatures(features::loadRgbdFrame(frames[i].rgb, frames[i].depth, camera), 0.0, *orb,
                                        options));
    all.push_back(described.back().descriptors);
  }
  VocabularyOptions vocabulary_options;
  vocabulary_options.branching = 8;
  vocabulary_options.depth = 3;
  const BinaryVocabulary vocabulary = BinaryVocabulary::train(all, vocabulary_options, "orb");
  // Two places: frame 0 and a different-looking one (frame 0 mirrored left-right: ORB is not mirror invariant).
  BowRecognizer bow;
  bow.add(0, vocabulary.wordsOf(described[0].descriptors));
  const auto mirrored_frame = [&] {
    features::RgbdFrame f = features::loadRgbdFrame(frames[0].rgb, frames[0].depth, camera);
    cv::flip(f.bgr, f.bgr, 1);
    cv::flip(f.depth_m, f.depth_m, 1);
    return f;
  }();
  bow.add(1, vocabulary.wordsOf(extractFeatures(mirrored_frame, 0.0, *orb, options).descriptors));
  // Frame 15 (0.5 s later, 2 cm away) is recognised as place 0.
  const auto matches = bow.query(vocabulary.wordsOf(described[1].descriptors), 2);
  ASSERT_FALSE(matches.empty());
  EXPECT_EQ(matches[0].place, 0);
  if (matches.size() > 1) {
    EXPECT_GT(matches[0].score, 2.0 * matches[1].score);  // 0.69 against 0.18 on these frames
  }
}

TEST(BowRecognizer, FactoryKnowsBow) {
  EXPECT_EQ(makePlaceRecognizer("bow")->name(), "bow");
  EXPECT_THROW(makePlaceRecognizer("fabmap"), InputError);
}

}  // namespace
}  // namespace hnav::slam
