// FAB-MAP on binary-vocabulary words: Chow–Liu tree, detector model, sparse places, new-place probability.

#include "hnav/slam/fabmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav::slam {
namespace {

constexpr double kMinProbability = 1e-4;

double clampProbability(double p) { return std::clamp(p, kMinProbability, 1.0 - kMinProbability); }

// Sorted distinct words of a list, checked against the vocabulary size.
std::vector<int> distinctWords(const std::vector<int>& words, int vocabulary, const std::string& what) {
  std::vector<int> out = words;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (!out.empty() && (out.front() < 0 || out.back() >= vocabulary)) {
    throw InputError(what, "word id out of range 0.." + std::to_string(vocabulary - 1));
  }
  return out;
}

// Mutual information (nats) of two binary variables from counts: n_a, n_b occurrences, n_ab together, of n.
double mutualInformation(double n_a, double n_b, double n_ab, double n) {
  const double cells[4] = {n_ab, n_a - n_ab, n_b - n_ab, n - n_a - n_b + n_ab};
  const double row[4] = {n_a, n_a, n - n_a, n - n_a};
  const double col[4] = {n_b, n - n_b, n_b, n - n_b};
  double mi = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (cells[k] > 0.0) mi += cells[k] / n * std::log(cells[k] * n / (row[k] * col[k]));
  }
  return mi;
}

double logSumExp(const std::vector<double>& values) {
  double top = -std::numeric_limits<double>::infinity();
  for (double v : values) top = std::max(top, v);
  if (!std::isfinite(top)) return top;
  double sum = 0.0;
  for (double v : values) sum += std::exp(v - top);
  return top + std::log(sum);
}

}  // namespace

ChowLiuTree ChowLiuTree::learn(const std::vector<std::vector<int>>& frames, int words) {
  if (frames.size() < 2) throw InputError("Chow-Liu training", "needs at least 2 training frames");
  if (words < 1) throw InputError("Chow-Liu training", "needs at least one word");
  std::vector<std::vector<int>> sets;
  std::vector<std::vector<int>> frames_of(static_cast<std::size_t>(words));  // inverted index
  std::vector<double> count(static_cast<std::size_t>(words), 0.0);
  for (const auto& frame : frames) {
    sets.push_back(distinctWords(frame, words, "Chow-Liu training"));
    for (int w : sets.back()) {
      count[static_cast<std::size_t>(w)] += 1.0;
      frames_of[static_cast<std::size_t>(w)].push_back(static_cast<int>(sets.size()) - 1);
    }
  }
  const double n = static_cast<double>(sets.size());
  // Prim's algorithm for the maximum spanning tree on the complete graph of words, with each new tree word's
  // co-occurrence counts gathered through the inverted index (no V × V table).
  const auto v = static_cast<std::size_t>(words);
  ChowLiuTree tree;
  tree.frames = sets.size();
  tree.parent.assign(v, -1);
  std::vector<double> best(v, -1.0);
  std::vector<char> in_tree(v, 0);
  std::vector<double> together(v, 0.0);
  std::vector<double> joint_with_parent(v, 0.0);  // n(z_i = 1, z_parent = 1)
  std::size_t current = 0;
  in_tree[0] = 1;
  for (std::size_t added = 1; added < v; ++added) {
    std::fill(together.begin(), together.end(), 0.0);
    for (int f : frames_of[current]) {
      for (int w : sets[static_cast<std::size_t>(f)]) together[static_cast<std::size_t>(w)] += 1.0;
    }
    for (std::size_t j = 0; j < v; ++j) {
      if (in_tree[j]) continue;
      const double mi = mutualInformation(count[current], count[j], together[j], n);
      if (mi > best[j]) {
        best[j] = mi;
        tree.parent[j] = static_cast<int>(current);
        joint_with_parent[j] = together[j];
      }
    }
    std::size_t next = v;
    for (std::size_t j = 0; j < v; ++j) {
      if (!in_tree[j] && (next == v || best[j] > best[next])) next = j;
    }
    in_tree[next] = 1;
    current = next;
  }
  tree.marginal.resize(v);
  tree.given_absent.resize(v);
  tree.given_present.resize(v);
  for (std::size_t i = 0; i < v; ++i) {
    tree.marginal[i] = clampProbability((count[i] + 1.0) / (n + 2.0));
    if (tree.parent[i] < 0) {
      tree.given_absent[i] = tree.given_present[i] = tree.marginal[i];
      continue;
    }
    const double np = count[static_cast<std::size_t>(tree.parent[i])];
    tree.given_present[i] = clampProbability((joint_with_parent[i] + 1.0) / (np + 2.0));
    tree.given_absent[i] = clampProbability((count[i] - joint_with_parent[i] + 1.0) / (n - np + 2.0));
  }
  return tree;
}

double ChowLiuTree::logProbability(const std::vector<int>& present) const {
  std::vector<char> z(parent.size(), 0);
  for (int w : distinctWords(present, words(), "observation")) z[static_cast<std::size_t>(w)] = 1;
  double sum = 0.0;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    const double p1 = parent[i] < 0 ? marginal[i] : (z[static_cast<std::size_t>(parent[i])] ? given_present[i] : given_absent[i]);
    sum += std::log(z[i] ? p1 : 1.0 - p1);
  }
  return sum;
}

bool FabMapOptions::isValid(std::string* why) const {
  if (!(checkRange(p_detect, 0.0, 1.0, "p_detect", why, true) && checkRange(p_false, 0.0, 1.0, "p_false", why, true) &&
        checkRange(p_new_place, 0.0, 1.0, "p_new_place", why, true) && checkRange(smoothing, 0.0, 1.0, "smoothing", why))) {
    return false;
  }
  if (!(p_detect < 1.0 && p_false < 1.0 && p_new_place < 1.0 && p_false < p_detect)) {
    if (why != nullptr) *why = "need p_false < p_detect < 1 and p_new_place < 1";
    return false;
  }
  return true;
}

FabMapModel FabMapModel::learn(const std::vector<std::vector<int>>& frames, int words, const std::string& descriptor,
                               std::size_t max_samples) {
  FabMapModel model;
  model.tree = ChowLiuTree::learn(frames, words);
  model.descriptor = descriptor;
  model.vocabulary_words = words;
  const std::size_t keep = std::min(frames.size(), std::max<std::size_t>(max_samples, 1));
  for (std::size_t k = 0; k < keep; ++k) {
    model.samples.push_back(distinctWords(frames[k * frames.size() / keep], words, "FAB-MAP training"));
  }
  return model;
}

void FabMapModel::save(const std::filesystem::path& path) const {
  writeJsonAtomic(path, {{"format", "hnav-fabmap"},
                         {"version", 1},
                         {"descriptor", descriptor},
                         {"vocabulary_words", vocabulary_words},
                         {"training_frames", tree.frames},
                         {"parent", tree.parent},
                         {"marginal", tree.marginal},
                         {"given_absent", tree.given_absent},
                         {"given_present", tree.given_present},
                         {"samples", samples}});
}

FabMapModel FabMapModel::load(const std::filesystem::path& path) {
  const std::string file = path.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, std::string("not JSON: ") + e.what());
  }
  FabMapModel model;
  try {
    if (j.at("format").get<std::string>() != "hnav-fabmap" || j.at("version").get<int>() != 1) {
      throw InputError(file, "not an hnav-fabmap version 1 file");
    }
    model.descriptor = j.at("descriptor").get<std::string>();
    model.vocabulary_words = j.at("vocabulary_words").get<int>();
    model.tree.frames = j.at("training_frames").get<std::size_t>();
    model.tree.parent = j.at("parent").get<std::vector<int>>();
    model.tree.marginal = j.at("marginal").get<std::vector<double>>();
    model.tree.given_absent = j.at("given_absent").get<std::vector<double>>();
    model.tree.given_present = j.at("given_present").get<std::vector<double>>();
    model.samples = j.at("samples").get<std::vector<std::vector<int>>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, std::string("bad FAB-MAP model: ") + e.what());
  }
  const auto v = static_cast<std::size_t>(std::max(model.vocabulary_words, 0));
  if (v == 0 || model.tree.parent.size() != v || model.tree.marginal.size() != v || model.tree.given_absent.size() != v ||
      model.tree.given_present.size() != v || model.samples.empty()) {
    throw InputError(file, "sizes of the tree's arrays disagree with vocabulary_words, or no samples");
  }
  for (std::size_t i = 0; i < v; ++i) {
    const int p = model.tree.parent[i];
    const auto bad = [](double x) { return !(x > 0.0 && x < 1.0); };
    if (p < -1 || p >= static_cast<int>(v) || p == static_cast<int>(i) || bad(model.tree.marginal[i]) ||
        bad(model.tree.given_absent[i]) || bad(model.tree.given_present[i])) {
      throw InputError(file, "word " + std::to_string(i) + ": bad parent or probability outside (0, 1)");
    }
  }
  for (auto& sample : model.samples) sample = distinctWords(sample, model.vocabulary_words, file);
  return model;
}

FabMapRecognizer::FabMapRecognizer(FabMapModel model, const FabMapOptions& options)
    : model_(std::move(model)), options_(options) {
  requireValid(options_, "FAB-MAP options");
  const auto v = static_cast<std::size_t>(model_.tree.words());
  prior_exists_ = model_.tree.marginal;
  seen_exists_.resize(v);
  unseen_exists_.resize(v);
  const double pd = options_.p_detect;
  const double pf = options_.p_false;
  for (std::size_t i = 0; i < v; ++i) {  // Bayes with the detector model, from the training marginal as prior
    const double e = prior_exists_[i];
    seen_exists_[i] = pd * e / (pd * e + pf * (1.0 - e));
    unseen_exists_[i] = (1.0 - pd) * e / ((1.0 - pd) * e + (1.0 - pf) * (1.0 - e));
  }
}

double FabMapRecognizer::termLog(int word, bool z, bool z_parent, double p_exists) const {
  const auto i = static_cast<std::size_t>(word);
  const ChowLiuTree& t = model_.tree;
  const double tree1 = t.parent[i] < 0 ? t.marginal[i] : (z_parent ? t.given_present[i] : t.given_absent[i]);
  // p(z | e, z_parent) ∝ p(z | e) p(z | z_parent) / p(z), normalised over z (Cummins and Newman's eq. for the
  // detector combined with the tree), then summed over e with p(e | L).
  const auto combine = [&](double detect1) {
    const double one = detect1 * tree1 / t.marginal[i];
    const double zero = (1.0 - detect1) * (1.0 - tree1) / (1.0 - t.marginal[i]);
    return z ? one / (one + zero) : zero / (one + zero);
  };
  return std::log(p_exists * combine(options_.p_detect) + (1.0 - p_exists) * combine(options_.p_false));
}

double FabMapRecognizer::logLikelihood(const std::vector<int>& words, const std::vector<int>& place_words) const {
  const int v = model_.tree.words();
  std::vector<char> z(static_cast<std::size_t>(v), 0);
  for (int w : distinctWords(words, v, "observation")) z[static_cast<std::size_t>(w)] = 1;
  std::vector<char> seen(static_cast<std::size_t>(v), 0);
  for (int w : distinctWords(place_words, v, "place")) seen[static_cast<std::size_t>(w)] = 1;
  double sum = 0.0;
  for (int i = 0; i < v; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model_.tree.parent[k];
    sum += termLog(i, z[k], p >= 0 && z[static_cast<std::size_t>(p)], seen[k] ? seen_exists_[k] : unseen_exists_[k]);
  }
  return sum;
}

void FabMapRecognizer::add(int place, const std::vector<int>& words) {
  if (places_.count(place) != 0) throw std::logic_error("FabMapRecognizer::add: place " + std::to_string(place) + " twice");
  places_.emplace(place, distinctWords(words, model_.tree.words(), "place"));
}

FabMapRecognizer::Posterior FabMapRecognizer::posterior(const std::vector<int>& words) const {
  const int v = model_.tree.words();
  std::vector<char> z(static_cast<std::size_t>(v), 0);
  for (int w : distinctWords(words, v, "observation")) z[static_cast<std::size_t>(w)] = 1;
  // log p(Z | L) = base (every word unseen at L) + Σ over L's words of the change their being seen makes.
  std::vector<double> delta(static_cast<std::size_t>(v));
  double base = 0.0;
  for (int i = 0; i < v; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model_.tree.parent[k];
    const bool zp = p >= 0 && z[static_cast<std::size_t>(p)];
    const double unseen = termLog(i, z[k], zp, unseen_exists_[k]);
    base += unseen;
    delta[k] = termLog(i, z[k], zp, seen_exists_[k]) - unseen;
  }
  const auto place_log = [&](const std::vector<int>& place_words) {
    double sum = base;
    for (int w : place_words) sum += delta[static_cast<std::size_t>(w)];
    return sum;
  };
  std::vector<double> samples;
  for (const auto& sample : model_.samples) samples.push_back(place_log(sample));
  const double log_new = logSumExp(samples) - std::log(static_cast<double>(samples.size()));
  const double n = static_cast<double>(places_.size());
  std::vector<double> logs{log_new + std::log(places_.empty() ? 1.0 : options_.p_new_place)};
  for (const auto& [id, place_words] : places_) logs.push_back(place_log(place_words) + std::log((1.0 - options_.p_new_place) / n));
  const double total = logSumExp(logs);
  const double uniform = (1.0 - options_.smoothing) / static_cast<double>(logs.size());
  Posterior out;
  out.new_place = options_.smoothing * std::exp(logs[0] - total) + uniform;
  std::size_t k = 1;
  for (const auto& [id, place_words] : places_) out.places.push_back({id, options_.smoothing * std::exp(logs[k++] - total) + uniform});
  std::sort(out.places.begin(), out.places.end(), [](const PlaceMatch& a, const PlaceMatch& b) {
    return a.score != b.score ? a.score > b.score : a.place < b.place;
  });
  return out;
}

std::vector<PlaceMatch> FabMapRecognizer::query(const std::vector<int>& words, std::size_t max_results) const {
  if (places_.empty() || max_results == 0) return {};
  std::vector<PlaceMatch> out = posterior(words).places;
  if (out.size() > max_results) out.resize(max_results);
  return out;
}

}  // namespace hnav::slam
