// The DBoW2-style bag-of-words place recogniser (tf-idf, L1 score) behind the PlaceRecognizer interface.

#include "hnav/slam/place_recognition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hnav/core/error.hpp"

namespace hnav::slam {
namespace {

// Term frequencies: each word's share of the list.
std::map<int, double> termFrequencies(const std::vector<int>& words) {
  std::map<int, double> tf;
  for (const int w : words) tf[w] += 1.0;
  for (auto& [word, count] : tf) count /= static_cast<double>(words.size());
  return tf;
}

}  // namespace

void BowRecognizer::add(int place, const std::vector<int>& words) {
  if (places_.count(place) != 0) throw std::logic_error("BowRecognizer::add: place " + std::to_string(place) + " twice");
  std::map<int, double> tf = words.empty() ? std::map<int, double>{} : termFrequencies(words);
  for (const auto& [word, weight] : tf) inverted_[word].push_back(place);
  places_.emplace(place, std::move(tf));
}

std::vector<PlaceMatch> BowRecognizer::query(const std::vector<int>& words, std::size_t max_results) const {
  if (words.empty() || places_.empty() || max_results == 0) return {};
  const double n = static_cast<double>(places_.size());
  const auto idf = [&](int word) {
    const auto it = inverted_.find(word);
    return it == inverted_.end() ? 0.0 : std::log(n / static_cast<double>(it->second.size()));
  };
  // The query's tf-idf vector, L1-normalised; words no place holds get idf 0 and drop out.
  std::map<int, double> q;
  double q_norm = 0.0;
  for (const auto& [word, tf] : termFrequencies(words)) {
    const double v = tf * idf(word);
    if (v > 0.0) {
      q[word] = v;
      q_norm += v;
    }
  }
  if (q_norm <= 0.0) return {};
  std::map<int, char> candidates;
  for (const auto& [word, v] : q) {
    for (const int place : inverted_.at(word)) candidates[place] = 1;
  }
  std::vector<PlaceMatch> out;
  for (const auto& [place, unused] : candidates) {
    const std::map<int, double>& d = places_.at(place);
    double d_norm = 0.0;
    for (const auto& [word, tf] : d) d_norm += tf * idf(word);
    if (d_norm <= 0.0) continue;
    // ½ Σ over shared words of (|q_i| + |d_i| − |q_i − d_i|): the L1 score restricted to where both are non-zero.
    double score = 0.0;
    for (const auto& [word, v] : q) {
      const auto it = d.find(word);
      if (it == d.end()) continue;
      const double qi = v / q_norm, di = it->second * idf(word) / d_norm;
      score += qi + di - std::abs(qi - di);
    }
    out.push_back({place, 0.5 * score});
  }
  std::sort(out.begin(), out.end(), [](const PlaceMatch& a, const PlaceMatch& b) {
    return a.score != b.score ? a.score > b.score : a.place < b.place;
  });
  if (out.size() > max_results) out.resize(max_results);
  return out;
}

std::unique_ptr<PlaceRecognizer> makePlaceRecognizer(const std::string& name, const std::string& source) {
  if (name == "bow") return std::make_unique<BowRecognizer>();
  throw InputError(source, "unknown place recogniser '" + name + "' (bow; fabmap is not built yet)");
}

}  // namespace hnav::slam
