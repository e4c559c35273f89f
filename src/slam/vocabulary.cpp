// Hierarchical k-majority clustering of binary descriptors (the vocabulary of ch. 4.4.3) and its file format.

#include "hnav/slam/vocabulary.hpp"

#include <algorithm>
#include <cstring>
#include <deque>
#include <limits>
#include <random>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/features/matching.hpp"
#include "binary_io.hpp"

namespace hnav::slam {
namespace {

constexpr char kVocabularyMagic[8] = {'H', 'N', 'A', 'V', 'V', 'O', 'C', '1'};

int distance(const std::vector<std::uint8_t>& centre, const std::uint8_t* row) {
  return features::hammingDistance(centre.data(), row, static_cast<int>(centre.size()));
}

// k-majority on the member rows: k-means++ seeding under Hamming, then nearest-centre assignment and majority
// centres until no assignment changes. Returns the non-empty clusters' centres and members.
void kMajority(const cv::Mat& rows, const std::vector<int>& members, int k, int iterations, std::mt19937_64& random,
               std::vector<std::vector<std::uint8_t>>& centres, std::vector<std::vector<int>>& clusters) {
  const auto row = [&](int i) { return rows.ptr<std::uint8_t>(i); };
  const auto bytes = static_cast<std::size_t>(rows.cols);
  centres.clear();
  std::uniform_int_distribution<std::size_t> first(0, members.size() - 1);
  const std::uint8_t* seed_row = row(members[first(random)]);
  centres.emplace_back(seed_row, seed_row + bytes);
  std::vector<double> nearest(members.size(), std::numeric_limits<double>::infinity());
  while (static_cast<int>(centres.size()) < k) {
    double total = 0.0;
    for (std::size_t m = 0; m < members.size(); ++m) {
      const double d = distance(centres.back(), row(members[m]));
      nearest[m] = std::min(nearest[m], d * d);
      total += nearest[m];
    }
    if (total <= 0.0) break;  // every member equals a centre already
    std::uniform_real_distribution<double> pick(0.0, total);
    double target = pick(random);
    std::size_t chosen = members.size() - 1;
    for (std::size_t m = 0; m < members.size(); ++m) {
      target -= nearest[m];
      if (target <= 0.0 && nearest[m] > 0.0) {
        chosen = m;
        break;
      }
    }
    const std::uint8_t* r = row(members[chosen]);
    centres.emplace_back(r, r + bytes);
  }
  std::vector<int> assignment(members.size(), -1);
  for (int iteration = 0; iteration < iterations; ++iteration) {
    bool changed = false;
    for (std::size_t m = 0; m < members.size(); ++m) {
      int best = 0, best_d = std::numeric_limits<int>::max();
      for (std::size_t c = 0; c < centres.size(); ++c) {
        const int d = distance(centres[c], row(members[m]));
        if (d < best_d) {
          best_d = d;
          best = static_cast<int>(c);
        }
      }
      changed = changed || assignment[m] != best;
      assignment[m] = best;
    }
    clusters.assign(centres.size(), {});
    for (std::size_t m = 0; m < members.size(); ++m) clusters[static_cast<std::size_t>(assignment[m])].push_back(members[m]);
    if (!changed && iteration > 0) break;
    for (std::size_t c = 0; c < centres.size(); ++c) {
      if (!clusters[c].empty()) centres[c] = majorityCentre(rows, clusters[c]);
    }
  }
  std::vector<std::vector<std::uint8_t>> kept_centres;
  std::vector<std::vector<int>> kept_clusters;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (clusters[c].empty()) continue;
    kept_centres.push_back(centres[c]);
    kept_clusters.push_back(std::move(clusters[c]));
  }
  centres = std::move(kept_centres);
  clusters = std::move(kept_clusters);
}

using binary::put32;
using binary::Reader;

}  // namespace

bool VocabularyOptions::isValid(std::string* why) const {
  return checkRange(branching, 2, 1000, "branching", why) && checkRange(depth, 1, 20, "depth", why) &&
         checkRange(iterations, 1, 1000, "iterations", why);
}

std::vector<std::uint8_t> majorityCentre(const cv::Mat& descriptors, const std::vector<int>& members) {
  const int bytes = descriptors.cols;
  std::vector<int> ones(static_cast<std::size_t>(bytes) * 8, 0);
  for (const int m : members) {
    const std::uint8_t* r = descriptors.ptr<std::uint8_t>(m);
    for (int b = 0; b < bytes * 8; ++b) ones[static_cast<std::size_t>(b)] += (r[b / 8] >> (b % 8)) & 1;
  }
  std::vector<std::uint8_t> centre(static_cast<std::size_t>(bytes), 0);
  for (int b = 0; b < bytes * 8; ++b) {
    if (2 * ones[static_cast<std::size_t>(b)] > static_cast<int>(members.size())) {
      centre[static_cast<std::size_t>(b / 8)] |= static_cast<std::uint8_t>(1u << (b % 8));
    }
  }
  return centre;
}

BinaryVocabulary BinaryVocabulary::train(const cv::Mat& descriptors, const VocabularyOptions& options,
                                         const std::string& descriptor_name) {
  requireValid(options, "vocabulary options");
  if (descriptors.type() != CV_8UC1 || descriptors.cols < 1) {
    throw InputError(descriptor_name, "a vocabulary needs binary descriptors (CV_8U rows)");
  }
  if (descriptors.rows < options.branching) {
    throw InputError(descriptor_name, std::to_string(descriptors.rows) + " descriptors, fewer than the branching " +
                                          std::to_string(options.branching));
  }
  BinaryVocabulary v;
  v.bytes_ = descriptors.cols;
  v.branching_ = options.branching;
  v.depth_ = options.depth;
  v.descriptor_name_ = descriptor_name;
  v.trained_on_ = static_cast<std::uint64_t>(descriptors.rows);
  std::vector<int> all(static_cast<std::size_t>(descriptors.rows));
  for (int i = 0; i < descriptors.rows; ++i) all[static_cast<std::size_t>(i)] = i;
  v.nodes_.push_back({majorityCentre(descriptors, all), 0, 0, -1, static_cast<std::uint32_t>(all.size())});
  struct Pending {
    std::size_t node;
    std::vector<int> members;
    int level;
  };
  std::deque<Pending> queue;
  queue.push_back({0, std::move(all), 0});
  std::mt19937_64 random(options.seed);
  std::vector<std::vector<std::uint8_t>> centres;
  std::vector<std::vector<int>> clusters;
  while (!queue.empty()) {
    Pending p = std::move(queue.front());
    queue.pop_front();
    if (p.level < options.depth && static_cast<int>(p.members.size()) > options.branching) {
      kMajority(descriptors, p.members, options.branching, options.iterations, random, centres, clusters);
    } else {
      clusters.clear();
    }
    if (clusters.size() < 2) {  // a leaf: too few members, the last level, or members all alike
      v.nodes_[p.node].word = v.words_++;
      continue;
    }
    v.nodes_[p.node].first_child = static_cast<std::uint32_t>(v.nodes_.size());
    v.nodes_[p.node].child_count = static_cast<std::uint32_t>(clusters.size());
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      v.nodes_.push_back({centres[c], 0, 0, -1, static_cast<std::uint32_t>(clusters[c].size())});
      queue.push_back({v.nodes_.size() - 1, std::move(clusters[c]), p.level + 1});
    }
  }
  return v;
}

int BinaryVocabulary::wordOf(const std::uint8_t* descriptor) const {
  std::size_t node = 0;
  while (nodes_[node].child_count > 0) {
    std::size_t best = nodes_[node].first_child;
    int best_d = std::numeric_limits<int>::max();
    for (std::uint32_t c = 0; c < nodes_[node].child_count; ++c) {
      const std::size_t child = nodes_[node].first_child + c;
      const int d = distance(nodes_[child].centre, descriptor);
      if (d < best_d) {
        best_d = d;
        best = child;
      }
    }
    node = best;
  }
  return nodes_[node].word;
}

std::vector<int> BinaryVocabulary::wordsOf(const cv::Mat& descriptors) const {
  if (descriptors.empty()) return {};
  if (descriptors.type() != CV_8UC1 || descriptors.cols != bytes_) {
    throw std::logic_error("BinaryVocabulary::wordsOf: descriptors of another type or width");
  }
  std::vector<int> out;
  for (int i = 0; i < descriptors.rows; ++i) out.push_back(wordOf(descriptors.ptr<std::uint8_t>(i)));
  return out;
}

nlohmann::json BinaryVocabulary::info() const {
  int leaves_at_depth = 0;
  std::vector<int> level(nodes_.size(), 0);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (std::uint32_t c = 0; c < nodes_[i].child_count; ++c) level[nodes_[i].first_child + c] = level[i] + 1;
    if (nodes_[i].child_count == 0 && level[i] == depth_) ++leaves_at_depth;
  }
  return {{"descriptor", descriptor_name_}, {"bytes", bytes_},          {"branching", branching_},
          {"depth", depth_},                {"words", words_},          {"nodes", nodes_.size()},
          {"trained_on", trained_on_},      {"words_at_full_depth", leaves_at_depth}};
}

std::uint64_t BinaryVocabulary::fingerprint() const {
  std::uint64_t h = 14695981039346656037ull;
  const auto mix = [&h](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xFF;
      h *= 1099511628211ull;
    }
  };
  mix(static_cast<std::uint64_t>(bytes_));
  mix(static_cast<std::uint64_t>(words_));
  for (const Node& n : nodes_) {
    mix(n.first_child);
    mix(n.child_count);
    mix(static_cast<std::uint32_t>(n.word));
    for (const std::uint8_t b : n.centre) mix(b);
  }
  return h == 0 ? 1 : h;
}

void BinaryVocabulary::save(const std::filesystem::path& path) const {
  std::string out(kVocabularyMagic, sizeof kVocabularyMagic);
  put32(out, static_cast<std::uint32_t>(bytes_));
  put32(out, static_cast<std::uint32_t>(branching_));
  put32(out, static_cast<std::uint32_t>(depth_));
  put32(out, static_cast<std::uint32_t>(words_));
  put32(out, static_cast<std::uint32_t>(trained_on_ & 0xFFFFFFFFu));
  put32(out, static_cast<std::uint32_t>(trained_on_ >> 32));
  put32(out, static_cast<std::uint32_t>(descriptor_name_.size()));
  out += descriptor_name_;
  put32(out, static_cast<std::uint32_t>(nodes_.size()));
  for (const Node& n : nodes_) {
    put32(out, n.first_child);
    put32(out, n.child_count);
    put32(out, static_cast<std::uint32_t>(n.word));
    put32(out, n.members);
    out.append(reinterpret_cast<const char*>(n.centre.data()), n.centre.size());
  }
  writeFileAtomic(path, out);
}

BinaryVocabulary BinaryVocabulary::load(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  const std::string source = path.string();
  if (bytes.size() < sizeof kVocabularyMagic || std::memcmp(bytes.data(), kVocabularyMagic, sizeof kVocabularyMagic) != 0) {
    throw InputError(source, "not an hnav vocabulary (expected the magic 'HNAVVOC1')");
  }
  Reader in{bytes, source, sizeof kVocabularyMagic, "vocabulary file"};
  BinaryVocabulary v;
  v.bytes_ = static_cast<int>(in.get32());
  v.branching_ = static_cast<int>(in.get32());
  v.depth_ = static_cast<int>(in.get32());
  const std::uint32_t words = in.get32();
  v.trained_on_ = in.get(8);
  const std::uint32_t name_length = in.get32();
  if (v.bytes_ < 1 || v.bytes_ > 1024 || v.branching_ < 2 || v.branching_ > 1000 || v.depth_ < 1 || v.depth_ > 20 ||
      name_length > 64) {
    throw InputError(source, "header out of range (descriptor bytes 1..1024, branching 2..1000, depth 1..20)");
  }
  if (in.at + name_length > bytes.size()) throw InputError(source, "truncated vocabulary file");
  v.descriptor_name_ = bytes.substr(in.at, name_length);
  in.at += name_length;
  const std::uint32_t count = in.get32();
  const std::size_t node_bytes = 16 + static_cast<std::size_t>(v.bytes_);
  if (count < 1 || bytes.size() - in.at != static_cast<std::size_t>(count) * node_bytes) {
    throw InputError(source, "node count does not match the file size");
  }
  if (words < 1 || words > count) throw InputError(source, "word count does not fit the node count");
  std::vector<char> has_parent(count, 0), word_seen(words, 0);
  for (std::uint32_t i = 0; i < count; ++i) {
    Node n;
    n.first_child = in.get32();
    n.child_count = in.get32();
    n.word = static_cast<std::int32_t>(in.get32());
    n.members = in.get32();
    n.centre.assign(bytes.begin() + static_cast<std::ptrdiff_t>(in.at),
                    bytes.begin() + static_cast<std::ptrdiff_t>(in.at) + v.bytes_);
    in.at += static_cast<std::size_t>(v.bytes_);
    const bool leaf = n.child_count == 0;
    const bool children_ok = leaf || (n.first_child > i && n.child_count <= static_cast<std::uint32_t>(v.branching_) &&
                                      std::uint64_t{n.first_child} + n.child_count <= count);
    const bool word_ok = leaf ? (n.word >= 0 && static_cast<std::uint32_t>(n.word) < words &&
                                 !word_seen[static_cast<std::size_t>(n.word)])
                              : n.word == -1;
    if (!children_ok || !word_ok) throw InputError(source, "node " + std::to_string(i) + " is not consistent");
    if (leaf) word_seen[static_cast<std::size_t>(n.word)] = 1;
    for (std::uint32_t c = 0; c < n.child_count; ++c) {
      if (has_parent[n.first_child + c]) {
        throw InputError(source, "node " + std::to_string(n.first_child + c) + " has two parents");
      }
      has_parent[n.first_child + c] = 1;
    }
    v.nodes_.push_back(std::move(n));
  }
  for (std::uint32_t i = 1; i < count; ++i) {
    if (!has_parent[i]) throw InputError(source, "node " + std::to_string(i) + " is not in the tree");
  }
  if (std::count(word_seen.begin(), word_seen.end(), 1) != static_cast<std::ptrdiff_t>(words)) {
    throw InputError(source, "the leaves do not hold every word");
  }
  v.words_ = static_cast<int>(words);
  return v;
}

}  // namespace hnav::slam
