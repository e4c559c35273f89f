#pragma once
/// @file
/// Descriptor matching of ch. 4.4.1: brute-force nearest neighbours by Hamming distance (XOR + hardware
/// popcount, AVX2 when the CPU has it) or L2, and the three filters — mutual best match, the distance ratio of
/// eq. 4.5 (d_qa < r · d_qb) and a distance threshold.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "hnav/features/descriptor.hpp"

namespace hnav::features {

/// Number of differing bits of two byte strings (popcount of the XOR, 8 bytes at a time).
int hammingDistance(const std::uint8_t* a, const std::uint8_t* b, int bytes);
/// The same, one bit at a time (reference for tests).
int hammingDistanceNaive(const std::uint8_t* a, const std::uint8_t* b, int bytes);
/// Which Hamming kernel this CPU uses: "avx2", "popcnt" or "portable".
std::string hammingKernel();

/// The two nearest train rows of one query row.
struct NeighbourPair {
  int query = -1;
  int best = -1;          ///< index of the nearest train row (−1 when train is empty)
  int second = -1;        ///< index of the second nearest (−1 when train has one row)
  float best_distance = std::numeric_limits<float>::infinity();
  float second_distance = std::numeric_limits<float>::infinity();
};

/// Brute-force 2-NN of every query row among the train rows: Hamming for CV_8U rows, L2 for CV_32F rows (same
/// width in both). Ties keep the lower index. Throws std::logic_error for mismatched types or widths.
std::vector<NeighbourPair> knnMatch2(const cv::Mat& query, const cv::Mat& train);

/// Brute-force 1-NN (index per query row, −1 when train is empty).
std::vector<int> nearestNeighbour(const cv::Mat& query, const cv::Mat& train);

/// The filters of 4.4.1.
struct MatchFilterOptions {
  bool mutual = true;      ///< keep (q, a) only when q is also a's nearest neighbour
  double ratio = 0.8;      ///< r of eq. 4.5: keep when d_qa < r · d_qb (≥ 1 turns the test off)
  double max_distance = std::numeric_limits<double>::infinity();  ///< threshold T: keep when d_qa ≤ T

  bool isValid(std::string* why) const;
};

/// The matches that pass the filters, as cv::DMatch (queryIdx, trainIdx, distance), in query order.
/// `backward[a]` is the nearest query row of train row a (needed when options.mutual).
std::vector<cv::DMatch> filterMatches(const std::vector<NeighbourPair>& forward, const std::vector<int>& backward,
                                      const MatchFilterOptions& options);

/// knnMatch2 forward, nearestNeighbour backward, then filterMatches.
std::vector<cv::DMatch> matchDescriptors(const cv::Mat& query, const cv::Mat& train,
                                         const MatchFilterOptions& options = {});

}  // namespace hnav::features
