#include "hnav/features/matching.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "features/simd_support.hpp"

#ifdef HNAV_FEATURES_X86_64
#include <immintrin.h>
#endif

#include "hnav/core/error.hpp"

namespace hnav::features {
namespace {

std::uint64_t load64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

int hammingPortable(const std::uint8_t* a, const std::uint8_t* b, int bytes) {
  int d = 0, i = 0;
  for (; i + 8 <= bytes; i += 8) d += std::popcount(load64(a + i) ^ load64(b + i));
  for (; i < bytes; ++i) d += std::popcount(static_cast<unsigned>(a[i] ^ b[i]));
  return d;
}

using HammingFn = int (*)(const std::uint8_t*, const std::uint8_t*, int);

#ifdef HNAV_FEATURES_X86_64
__attribute__((target("popcnt"))) int hammingPopcnt(const std::uint8_t* a, const std::uint8_t* b, int bytes) {
  int d = 0, i = 0;
  for (; i + 8 <= bytes; i += 8) d += static_cast<int>(_mm_popcnt_u64(load64(a + i) ^ load64(b + i)));
  for (; i < bytes; ++i) d += std::popcount(static_cast<unsigned>(a[i] ^ b[i]));
  return d;
}

// 32 bytes at a time: XOR, per-nibble popcount by table lookup (vpshufb), horizontal byte sums (vpsadbw).
__attribute__((target("avx2,popcnt"))) int hammingAvx2(const std::uint8_t* a, const std::uint8_t* b, int bytes) {
  const __m256i table = _mm256_setr_epi8(0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 0, 1, 1, 2, 1, 2, 2, 3, 1,
                                         2, 2, 3, 2, 3, 3, 4);
  const __m256i low = _mm256_set1_epi8(0x0f);
  __m256i acc = _mm256_setzero_si256();
  int i = 0;
  for (; i + 32 <= bytes; i += 32) {
    const __m256i x = _mm256_xor_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + i)),
                                       _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + i)));
    const __m256i counts = _mm256_add_epi8(_mm256_shuffle_epi8(table, _mm256_and_si256(x, low)),
                                           _mm256_shuffle_epi8(table, _mm256_and_si256(_mm256_srli_epi16(x, 4), low)));
    acc = _mm256_add_epi64(acc, _mm256_sad_epu8(counts, _mm256_setzero_si256()));
  }
  int d = static_cast<int>(_mm256_extract_epi64(acc, 0) + _mm256_extract_epi64(acc, 1) +
                           _mm256_extract_epi64(acc, 2) + _mm256_extract_epi64(acc, 3));
  for (; i + 8 <= bytes; i += 8) d += static_cast<int>(_mm_popcnt_u64(load64(a + i) ^ load64(b + i)));
  for (; i < bytes; ++i) d += std::popcount(static_cast<unsigned>(a[i] ^ b[i]));
  return d;
}

HammingFn chooseKernel() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt")) return hammingAvx2;
  if (__builtin_cpu_supports("popcnt")) return hammingPopcnt;
  return hammingPortable;
}
#else
HammingFn chooseKernel() { return hammingPortable; }
#endif

const HammingFn kHamming = chooseKernel();

float l2(const float* a, const float* b, int n) {
  float s = 0.0f;
  for (int i = 0; i < n; ++i) {
    const float d = a[i] - b[i];
    s += d * d;
  }
  return std::sqrt(s);
}

void checkPair(const cv::Mat& query, const cv::Mat& train) {
  if (query.empty() || train.empty()) return;
  if (query.type() != train.type() || query.cols != train.cols) {
    throw std::logic_error("matching: query and train descriptors differ in type or width");
  }
  if (query.type() != CV_8UC1 && query.type() != CV_32FC1) {
    throw std::logic_error("matching: descriptors must be CV_8U (Hamming) or CV_32F (L2) rows");
  }
}

template <typename Visit>
void forEachDistance(const cv::Mat& query, int q, const cv::Mat& train, Visit&& visit) {
  if (query.type() == CV_8UC1) {
    const std::uint8_t* a = query.ptr<std::uint8_t>(q);
    for (int t = 0; t < train.rows; ++t) visit(t, static_cast<float>(kHamming(a, train.ptr<std::uint8_t>(t), query.cols)));
  } else {
    const float* a = query.ptr<float>(q);
    for (int t = 0; t < train.rows; ++t) visit(t, l2(a, train.ptr<float>(t), query.cols));
  }
}

}  // namespace

int hammingDistance(const std::uint8_t* a, const std::uint8_t* b, int bytes) { return kHamming(a, b, bytes); }

int hammingDistanceNaive(const std::uint8_t* a, const std::uint8_t* b, int bytes) {
  int d = 0;
  for (int i = 0; i < bytes; ++i)
    for (int k = 0; k < 8; ++k) d += ((a[i] >> k) & 1) != ((b[i] >> k) & 1);
  return d;
}

std::string hammingKernel() {
#ifdef HNAV_FEATURES_X86_64
  if (kHamming == hammingAvx2) return "avx2";
  if (kHamming == hammingPopcnt) return "popcnt";
#endif
  return "portable";
}

std::vector<NeighbourPair> knnMatch2(const cv::Mat& query, const cv::Mat& train) {
  checkPair(query, train);
  std::vector<NeighbourPair> out(static_cast<std::size_t>(query.rows));
  for (int q = 0; q < query.rows; ++q) {
    NeighbourPair& n = out[static_cast<std::size_t>(q)];
    n.query = q;
    if (train.empty()) continue;
    forEachDistance(query, q, train, [&n](int t, float d) {
      if (d < n.best_distance) {
        n.second = n.best, n.second_distance = n.best_distance;
        n.best = t, n.best_distance = d;
      } else if (d < n.second_distance) {
        n.second = t, n.second_distance = d;
      }
    });
  }
  return out;
}

std::vector<int> nearestNeighbour(const cv::Mat& query, const cv::Mat& train) {
  checkPair(query, train);
  std::vector<int> out(static_cast<std::size_t>(query.rows), -1);
  if (train.empty()) return out;
  for (int q = 0; q < query.rows; ++q) {
    float best = std::numeric_limits<float>::infinity();
    forEachDistance(query, q, train, [&](int t, float d) {
      if (d < best) best = d, out[static_cast<std::size_t>(q)] = t;
    });
  }
  return out;
}

bool MatchFilterOptions::isValid(std::string* why) const {
  if (!(ratio > 0) || std::isnan(ratio)) {
    if (why != nullptr) *why = "ratio must be positive";
    return false;
  }
  if (std::isnan(max_distance) || max_distance < 0) {
    if (why != nullptr) *why = "max_distance must be ≥ 0";
    return false;
  }
  return true;
}

std::vector<cv::DMatch> filterMatches(const std::vector<NeighbourPair>& forward, const std::vector<int>& backward,
                                      const MatchFilterOptions& options) {
  std::string why;
  requireValid(options, "MatchFilterOptions");
  std::vector<cv::DMatch> out;
  for (const NeighbourPair& n : forward) {
    if (n.best < 0) continue;
    if (options.mutual) {
      if (static_cast<std::size_t>(n.best) >= backward.size()) throw std::logic_error("filterMatches: backward too short");
      if (backward[static_cast<std::size_t>(n.best)] != n.query) continue;
    }
    if (options.ratio < 1.0 && !(n.best_distance < options.ratio * n.second_distance)) continue;
    if (!(n.best_distance <= options.max_distance)) continue;
    out.emplace_back(n.query, n.best, n.best_distance);
  }
  return out;
}

std::vector<cv::DMatch> matchDescriptors(const cv::Mat& query, const cv::Mat& train, const MatchFilterOptions& options) {
  const auto forward = knnMatch2(query, train);
  const auto backward = options.mutual ? nearestNeighbour(train, query) : std::vector<int>{};
  return filterMatches(forward, backward, options);
}

}  // namespace hnav::features
