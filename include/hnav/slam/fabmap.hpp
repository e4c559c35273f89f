#pragma once
/// @file
/// FAB-MAP (Cummins and Newman 2008) on the words of the binary vocabulary, the place recogniser of ch. 4.4.3:
/// a Chow–Liu tree over word co-occurrence learnt from training frames approximates p(Z) of an observation
/// Z = (z_1 … z_V) (z_i = 1 when word i occurs in the frame); a place L holds, for each word, the probability
/// that the scene element behind it exists there, p(e_i | L), learnt from the frame that created the place
/// through the detector model p(z | e); a query gives every place's posterior p(L | Z) and the probability
/// that Z comes from a new place, whose likelihood is the mean over the training frames taken as places.
/// Places are stored sparsely (only the words seen there), so a query costs O(V + Σ |L|).

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/slam/place_recognition.hpp"

namespace hnav::slam {

/// The Chow–Liu tree of word occurrences: the maximum spanning tree of pairwise mutual information, each
/// word's occurrence conditioned on its parent's.
struct ChowLiuTree {
  std::vector<int> parent;          ///< parent word, -1 for the root
  std::vector<double> marginal;     ///< p(z_i = 1)
  std::vector<double> given_absent; ///< p(z_i = 1 | z_parent = 0) (the root: the marginal)
  std::vector<double> given_present;///< p(z_i = 1 | z_parent = 1) (the root: the marginal)
  std::size_t frames = 0;           ///< training frames

  int words() const { return static_cast<int>(parent.size()); }
  /// Learns the tree from training frames, each the set of words it holds (ids in [0, words)); probabilities
  /// are Laplace-smoothed counts clamped to [1e-4, 1 − 1e-4]. Throws InputError for fewer than 2 frames or a
  /// word id out of range.
  static ChowLiuTree learn(const std::vector<std::vector<int>>& frames, int words);
  /// log p(Z) under the tree for the observation with the given present words (sorted or not).
  double logProbability(const std::vector<int>& present) const;
};

/// The detector model and the decision settings of FAB-MAP.
struct FabMapOptions {
  double p_detect = 0.39;        ///< p(z = 1 | e = 1): a present element's word is detected
  double p_false = 0.005;        ///< p(z = 1 | e = 0): a word seen without its element
  double p_new_place = 0.9;      ///< prior probability that an observation comes from a place not in the map
  double smoothing = 0.99;       ///< σ: posteriors become σ p + (1 − σ) / n (Cummins and Newman's smoothing)
  bool isValid(std::string* why) const;
};

/// A FAB-MAP model: the tree and the training frames (the new-place samples); saved as JSON (docs/formats.md).
struct FabMapModel {
  ChowLiuTree tree;
  std::vector<std::vector<int>> samples;  ///< training frames' words, sampled places of the new-place term
  std::string descriptor;                  ///< the vocabulary's descriptor ("ours", "orb")
  int vocabulary_words = 0;

  /// Learns the tree from `frames` (word sets) and keeps at most `max_samples` of them, evenly spread.
  static FabMapModel learn(const std::vector<std::vector<int>>& frames, int words, const std::string& descriptor,
                           std::size_t max_samples = 500);
  void save(const std::filesystem::path& path) const;
  /// Throws InputError naming the file for malformed JSON, sizes that disagree or probabilities outside (0, 1).
  static FabMapModel load(const std::filesystem::path& path);
};

/// FAB-MAP behind the PlaceRecognizer interface: query()'s scores are the places' posteriors p(L | Z).
class FabMapRecognizer final : public PlaceRecognizer {
 public:
  FabMapRecognizer(FabMapModel model, const FabMapOptions& options = {});
  std::string name() const override { return "fabmap"; }
  void add(int place, const std::vector<int>& words) override;
  std::vector<PlaceMatch> query(const std::vector<int>& words, std::size_t max_results) const override;
  std::size_t size() const override { return places_.size(); }

  /// The posterior of every place and of a new place for the observation `words`.
  struct Posterior {
    std::vector<PlaceMatch> places;  ///< every place in the database, best first
    double new_place = 1.0;          ///< p(new place | Z)
  };
  Posterior posterior(const std::vector<int>& words) const;
  /// log p(Z | L) of a place holding `place_words` (the sparse evaluation used by posterior()).
  double logLikelihood(const std::vector<int>& words, const std::vector<int>& place_words) const;

 private:
  // log p(z_i | z_parent, e_i) for the four (z_i, z_parent) cases and e_i present / absent.
  double termLog(int word, bool z, bool z_parent, double p_exists) const;
  FabMapModel model_;
  FabMapOptions options_;
  std::vector<double> prior_exists_;   ///< p(e_i = 1) before any observation (the word's training marginal)
  std::vector<double> seen_exists_;    ///< p(e_i = 1 | L) for a word seen at the place that created L
  std::vector<double> unseen_exists_;  ///< p(e_i = 1 | L) for a word not seen there
  std::map<int, std::vector<int>> places_;  ///< place → its sorted, distinct words
};

}  // namespace hnav::slam
