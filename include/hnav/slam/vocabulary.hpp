#pragma once
/// @file
/// The binary visual vocabulary of ch. 4.4.3: a tree built by hierarchical k-majority clustering of binary
/// descriptors under the Hamming distance (Grana et al.'s k-majority: assignment to the nearest centre, each
/// centre the bit-wise majority vote of its members), the leaves being the words. Saved as a small binary file
/// (docs/formats.md). FAB-MAP and the bag-of-words baseline are built on its words.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

namespace hnav::slam {

/// Settings of the vocabulary training.
struct VocabularyOptions {
  int branching = 10;       ///< k: children per node
  int depth = 4;            ///< levels below the root (at most branching^depth words)
  int iterations = 15;      ///< k-majority iterations per node at most (stops earlier when nothing moves)
  std::uint64_t seed = 1;   ///< the k-means++ style seeding of the centres
  bool isValid(std::string* why) const;
};

/// A vocabulary tree over binary descriptors of a fixed width.
class BinaryVocabulary {
 public:
  /// Trains on the rows of `descriptors` (CV_8U, one descriptor per row, at least `branching` rows). Throws
  /// InputError for invalid options or too few or non-binary descriptors.
  static BinaryVocabulary train(const cv::Mat& descriptors, const VocabularyOptions& options,
                                const std::string& descriptor_name);
  /// Reads a file written by save(); throws InputError naming the file for a wrong magic, version, size or a
  /// tree that is not consistent.
  static BinaryVocabulary load(const std::filesystem::path& path);
  /// Writes the vocabulary atomically.
  void save(const std::filesystem::path& path) const;

  /// The word (leaf index, 0 … words() − 1) of one descriptor of bytes() bytes: the path of nearest children.
  int wordOf(const std::uint8_t* descriptor) const;
  /// Words of every row of a CV_8U matrix of bytes() columns. Throws std::logic_error for another width.
  std::vector<int> wordsOf(const cv::Mat& descriptors) const;

  int words() const { return words_; }
  int bytes() const { return bytes_; }
  int branching() const { return branching_; }
  int depth() const { return depth_; }
  const std::string& descriptorName() const { return descriptor_name_; }
  /// Size, shape and training facts for `vocab info`.
  nlohmann::json info() const;
  /// A 64-bit FNV-1a hash of the tree (shape, words, centres), never 0: saved maps name the vocabulary their
  /// place words come from by it.
  std::uint64_t fingerprint() const;

  /// One tree node: its centre, its children (consecutive, first_child … first_child + child_count − 1) or,
  /// for a leaf, its word.
  struct Node {
    std::vector<std::uint8_t> centre;
    std::uint32_t first_child = 0;
    std::uint32_t child_count = 0;
    std::int32_t word = -1;
    std::uint32_t members = 0;  ///< training descriptors that reached this node
  };
  const std::vector<Node>& nodes() const { return nodes_; }

 private:
  std::vector<Node> nodes_;  ///< nodes_[0] is the root
  int words_ = 0, bytes_ = 0, branching_ = 0, depth_ = 0;
  std::string descriptor_name_;
  std::uint64_t trained_on_ = 0;
};

/// Settings of collectTrainingDescriptors.
struct VocabularyTrainingData {
  std::string descriptor = "ours";       ///< "ours" or "orb"
  int every = 5;                         ///< every N-th frame of each sequence
  int features = 1000;                   ///< keypoints per frame
  double max_depth_m = 8.0;              ///< depth beyond this is no reading, metres
  bool isValid(std::string* why) const;
};

/// The descriptors of every `every`-th frame of each TUM sequence directory (rgb.txt, depth.txt, camera.yaml),
/// stacked. Throws InputError naming the list file and line of a bad frame, or a sequence without camera.yaml.
cv::Mat collectTrainingDescriptors(const std::vector<std::filesystem::path>& sequences,
                                   const VocabularyTrainingData& data);

/// The same descriptors, one matrix per used frame (FAB-MAP learns word co-occurrence per frame).
std::vector<cv::Mat> collectTrainingFrames(const std::vector<std::filesystem::path>& sequences,
                                           const VocabularyTrainingData& data);

/// The bit-wise majority vote of the rows `members` of `descriptors` (a bit is 1 when more than half the members
/// have it; ties give 0).
std::vector<std::uint8_t> majorityCentre(const cv::Mat& descriptors, const std::vector<int>& members);

}  // namespace hnav::slam
