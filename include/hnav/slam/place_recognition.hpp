#pragma once
/// @file
/// Place recognition over vocabulary words (ch. 4.4.3): the `PlaceRecognizer` interface and its bag-of-words
/// baseline in the style of DBoW2 (tf-idf weights, L1 score). FAB-MAP, the thesis's choice, is to implement
/// the same interface.

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hnav::slam {

/// A database place similar to a query, with the recogniser's score (higher is more similar).
struct PlaceMatch {
  int place = -1;
  double score = 0.0;
};

/// A database of places, each described by the vocabulary words of its descriptors.
class PlaceRecognizer {
 public:
  virtual ~PlaceRecognizer() = default;
  /// "bow" or "fabmap".
  virtual std::string name() const = 0;
  /// Adds a place (ids need not be consecutive; an id given twice throws std::logic_error).
  virtual void add(int place, const std::vector<int>& words) = 0;
  /// The at most `max_results` places most similar to `words`, best first (ties: smaller id first).
  virtual std::vector<PlaceMatch> query(const std::vector<int>& words, std::size_t max_results) const = 0;
  /// Places in the database.
  virtual std::size_t size() const = 0;
};

/// DBoW2-style bag of words: each place a sparse vector of tf-idf weights (tf = the word's share of the place's
/// words, idf = ln(N / n_w) over the N places in the database, n_w of them holding word w, so the weights follow
/// the database as it grows), compared by the L1 score s = 1 − ½‖v/|v| − w/|w|‖₁ ∈ [0, 1] (1: same
/// distribution). Words are stored sparsely with an inverted index; a query only visits places that share a word.
class BowRecognizer final : public PlaceRecognizer {
 public:
  std::string name() const override { return "bow"; }
  void add(int place, const std::vector<int>& words) override;
  std::vector<PlaceMatch> query(const std::vector<int>& words, std::size_t max_results) const override;
  std::size_t size() const override { return places_.size(); }

 private:
  std::map<int, std::map<int, double>> places_;  ///< place → word → tf
  std::map<int, std::vector<int>> inverted_;     ///< word → places holding it
};

/// A recogniser by name ("bow"); throws InputError naming `source` for another name.
std::unique_ptr<PlaceRecognizer> makePlaceRecognizer(const std::string& name, const std::string& source = "--recognizer");

}  // namespace hnav::slam
