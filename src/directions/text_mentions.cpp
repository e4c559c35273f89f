// Finding what a route description mentions (street and landmark names, turns, counters, distances …) for
// grounding it in the instruction MDP (annotate.hpp).

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "directions/mention_patterns.hpp"
#include "directions/text_words.hpp"
#include "hnav/directions/annotate.hpp"

namespace hnav::directions {
namespace {

using text::Token;

using text::categoryWords;
using text::isAny;

struct Entity {
  bool landmark = false;
  int id = -1;
  std::vector<std::string> core;   // distinctive and generic words of the name (no stop words / street types)
  std::set<std::string> types;     // street-type classes in the name
};

struct Hit {
  std::size_t first = 0, last = 0;  // token range [first, last]
  NameCandidate candidate;
};

// Finds the mentions of one text: names of the route's streets and landmarks first, then the patterns.
class MentionFinder : public text::MentionPatterns {
 public:
  MentionFinder(const WalkingMap& map, const InstructionMdp& mdp, std::string_view text) : map_(map), text_(text) {
    std::vector<bool> starts;
    const auto clauses = text::splitClauses(text, &starts);
    for (std::size_t k = 0; k < clauses.size(); ++k) {
      const auto [b, e] = clauses[k];
      out_.segments.push_back({b, e, std::string(text.substr(b, e - b)), starts[k]});
    }
    // German compounds split like names are ("Bachstraße" → "bach", "strasse"); both halves keep the word's bytes.
    for (Token& t : text::tokenize(text, clauses)) {
      bool split = false;
      for (const char* suffix : {"strasse", "platz", "allee", "damm", "ufer", "gasse", "brucke", "weg", "str"}) {
        const std::string x(suffix);
        if (!t.number && t.norm.size() >= x.size() + 3 && t.norm.ends_with(x) && t.norm != "instr") {
          Token stem = t;
          stem.norm = t.norm.substr(0, t.norm.size() - x.size());
          tokens_.push_back(stem);
          t.norm = x;
          tokens_.push_back(t);
          split = true;
          break;
        }
      }
      if (!split) tokens_.push_back(t);
    }
    used_.assign(tokens_.size(), false);
    collectEntities(mdp);
  }

  TextAnalysis run() {
    findNames();
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (!used_[i]) findAt(i);
    }
    // "Your destination is on your left" places the goal: that side is no turn and no landmark passed.
    std::set<int> goal_clauses;
    for (const Mention& m : out_.mentions) {
      if (m.kind == MentionKind::kGoal) goal_clauses.insert(m.segment);
    }
    std::erase_if(out_.mentions, [&](const Mention& m) {
      return (m.kind == MentionKind::kSide || m.kind == MentionKind::kTurn) && goal_clauses.count(m.segment) > 0;
    });
    // "… further on" places the goal only in a clause that speaks of it or the clause next to it, in one sentence
    // ("Walk 200 m further, then turn left; your destination is on your right." keeps the 200 m for the turn).
    for (Mention& m : out_.mentions) {
      if (m.kind == MentionKind::kDistance && m.to_goal) m.to_goal = clauseNearGoal(m.segment, goal_clauses);
    }
    std::stable_sort(out_.mentions.begin(), out_.mentions.end(),
                     [](const Mention& a, const Mention& b) { return a.begin < b.begin; });
    return std::move(out_);
  }

 private:
  // Whether clause `segment` or a clause next to it in the same sentence is in `goal_clauses`.
  bool clauseNearGoal(int segment, const std::set<int>& goal_clauses) const {
    int first = segment, last = segment;
    if (first > 0 && !out_.segments[first].sentence_start) --first;
    if (last + 1 < static_cast<int>(out_.segments.size()) && !out_.segments[last + 1].sentence_start) ++last;
    for (int k = first; k <= last; ++k) {
      if (goal_clauses.count(k) > 0) return true;
    }
    return false;
  }

  void collectEntities(const InstructionMdp& mdp) {
    std::set<int> streets, landmarks;
    for (const MdpAction& a : mdp.actions()) {
      const Instruction& in = a.instruction;
      for (const int s : {in.out_street, in.along_street, in.start_street, in.anchor_street}) {
        if (s >= 0) streets.insert(s);
      }
      for (const int l : {in.anchor_landmark, in.passing_landmark, in.heading_landmark, in.start_landmark}) {
        if (l >= 0) landmarks.insert(l);
      }
    }
    for (const DecisionPoint& p : mdp.route().points) {
      for (const int s : {p.street_in, p.street_out}) {
        if (s >= 0) streets.insert(s);
      }
      for (const Branch& b : p.branches) {
        if (b.street >= 0) streets.insert(b.street);
      }
    }
    auto add = [&](bool landmark, int id, const std::string& name) {
      Entity e{landmark, id, {}, {}};
      for (const std::string& word : text::nameWords(name)) {
        if (text::isNameStopWord(word)) continue;
        if (!landmark && text::isStreetType(word)) {
          e.types.insert(text::streetTypeClass(word));
        } else if (std::find(e.core.begin(), e.core.end(), word) == e.core.end()) {
          e.core.push_back(word);
        }
      }
      if (!e.core.empty()) entities_.push_back(std::move(e));
    };
    for (const int s : streets) add(false, s, map_.streets()[s].name);
    for (const int l : landmarks) add(true, l, map_.landmarks()[l].name);
    landmark_ids_.assign(landmarks.begin(), landmarks.end());
  }

  // Hits of one entity: maximal windows of its words (stop words and street types may sit between them).
  void entityHits(const Entity& e, std::vector<Hit>& hits) const {
    for (std::size_t p = 0; p < tokens_.size(); ++p) {
      if (used_[p]) continue;
      std::set<std::size_t> matched;
      std::size_t last = p, q = p;
      bool distinctive = false;
      int types_here = 0, type_same = 0;
      for (; q < tokens_.size() && sameSegment(p, q) && !used_[q]; ++q) {
        const std::string word = text::translate(w(q));
        bool hit = false;
        for (std::size_t c = 0; c < e.core.size() && !hit; ++c) {
          if (matched.count(c) == 0 && text::sameWord(word, e.core[c])) {
            matched.insert(c), hit = true;
            if ((!e.landmark || categoryWords().count(e.core[c]) == 0) && (e.core[c].size() >= 3 || tokens_[q].number)) {
              distinctive = true;
            }
          }
        }
        if (hit) {
          last = q;
          continue;
        }
        if (q == p) break;
        if (text::isNameStopWord(word)) continue;
        if (!e.landmark && text::isStreetType(word)) {
          ++types_here, type_same += e.types.count(text::streetTypeClass(word)) != 0;
          last = q;
          continue;
        }
        break;
      }
      if (matched.empty() || !distinctive) continue;
      std::size_t first = p;
      // Street types and articles right before the name ("Rue Grimaldi", "the Place du Casino").
      if (!e.landmark) {
        std::size_t k = p;
        while (k > 0 && sameSegment(k - 1, p) && !used_[k - 1] && (text::isStreetType(w(k - 1)) || text::isNameStopWord(w(k - 1)))) --k;
        while (k < p && !text::isStreetType(w(k))) ++k;  // no leading articles
        for (std::size_t t = k; t < p; ++t) {
          if (text::isStreetType(w(t))) ++types_here, type_same += e.types.count(text::streetTypeClass(w(t))) != 0;
        }
        first = k;
      }
      const double f = static_cast<double>(matched.size()) / static_cast<double>(e.core.size());
      if (f < 0.5) continue;
      // Part of a name is enough only with a street type ("Boulevard Albert") or, for landmarks, two words or
      // one long one ("Hermitage"); "Walk" alone is not "River Walk".
      if (f < 1.0) {
        std::size_t longest = 0;
        for (const std::size_t c : matched) longest = std::max(longest, e.core[c].size());
        if (!e.landmark && types_here == 0) continue;
        if (e.landmark && matched.size() < 2 && longest < 6) continue;
      }
      double quality = e.landmark ? 0.4 + 0.6 * f : f * (type_same > 0 ? 1.0 : types_here > 0 ? 0.85 : 0.75);
      // Trailing street types belong to the name; a trailing unmatched type of another class is not ours.
      hits.push_back({first, last, {e.landmark, e.id, quality}});
      p = last;
    }
  }

  void addName(std::size_t first, std::size_t last, std::vector<NameCandidate> candidates) {
    Mention m;
    m.kind = MentionKind::kName;
    m.segment = tokens_[first].segment;
    m.begin = tokens_[first].begin, m.end = tokens_[last].end;
    m.role = roleBefore(first);
    // "<landmark> is on your left", "… will be on your right": a landmark passed.
    for (std::size_t k = last + 1, n = 0; k < tokens_.size() && sameSegment(first, k) && n < 6; ++k, ++n) {
      if (isAny(w(k), {"left", "right"})) {
        if (n >= 2) m.role = NameRole::kPast;
        break;
      }
      if (!isAny(w(k), {"is", "will", "be", "which", "on", "your", "the", "to", "s", "it", "lies", "stands", "are"})) break;
    }
    m.candidates = std::move(candidates);
    for (std::size_t k = first; k <= last; ++k) used_[k] = true;
    out_.mentions.push_back(std::move(m));
  }

  void findNames() {
    std::vector<Hit> hits;
    for (const Entity& e : entities_) entityHits(e, hits);
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
      return a.first != b.first ? a.first < b.first : a.last > b.last;
    });
    // Overlapping hits form one mention; candidates far below the best one are dropped.
    for (std::size_t k = 0; k < hits.size();) {
      std::size_t first = hits[k].first, last = hits[k].last, j = k;
      std::map<std::pair<bool, int>, double> best;
      for (; j < hits.size() && hits[j].first <= last; ++j) last = std::max(last, hits[j].last);
      // A name covering only part of the words found ("Oak Street" inside "Oak Street 2") fits less well.
      for (std::size_t h = k; h < j; ++h) {
        const double cover = static_cast<double>(hits[h].last - hits[h].first + 1) / static_cast<double>(last - first + 1);
        double& q = best[{hits[h].candidate.landmark, hits[h].candidate.id}];
        q = std::max(q, hits[h].candidate.quality * std::sqrt(cover));
      }
      double top = 0.0;
      for (const auto& [key, q] : best) top = std::max(top, q);
      std::vector<NameCandidate> candidates;
      for (const auto& [key, q] : best) {
        if (q >= 0.75 * top) candidates.push_back({key.first, key.second, q});
      }
      addName(first, last, std::move(candidates));
      k = j;
    }
    // Landmark categories ("the church", "a pharmacy").
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (used_[i]) continue;
      const std::string word = text::translate(w(i));
      const auto it = categoryWords().find(word);
      if (it == categoryWords().end()) continue;
      std::vector<NameCandidate> candidates;
      for (const int l : landmark_ids_) {
        const std::string& category = map_.landmarks()[l].category;
        bool fits = false;
        for (const std::string& fragment : it->second) fits = fits || category.find(fragment) != std::string::npos;
        if (fits) candidates.push_back({true, l, 0.5});
      }
      addName(i, i, std::move(candidates));
    }
    findStreetPronouns();
  }

  // "When you reach Oak Street, turn left onto it", "Follow Oak Street … left, staying on it": "onto / into it"
  // and "to stay / staying on it" name the street last named in this sentence or the one before, in the role the
  // name would have there.
  void findStreetPronouns() {
    for (std::size_t i = 1; i < tokens_.size(); ++i) {
      if (used_[i] || w(i) != "it" || !sameSegment(i - 1, i)) continue;
      const bool two = i >= 2 && sameSegment(i - 2, i);
      const bool onto = isAny(w(i - 1), {"onto", "into"}) || (two && w(i - 2) == "on" && w(i - 1) == "to");
      // Only inside a turn phrase ("left, staying on it", "left to stay on it"), not "stay on it for 400 m".
      const bool stay = two && w(i - 1) == "on" &&
                        (w(i - 2) == "staying" || (w(i - 2) == "stay" && i >= 3 && sameSegment(i - 3, i) && w(i - 3) == "to"));
      if (!onto && !stay) continue;
      const Mention* named = nullptr;
      for (const Mention& m : out_.mentions) {
        if (m.kind != MentionKind::kName || m.begin >= tokens_[i].begin) continue;
        bool street = false;
        for (const NameCandidate& c : m.candidates) street = street || !c.landmark;
        if (street && (named == nullptr || m.begin > named->begin)) named = &m;
      }
      if (named == nullptr) continue;
      // Named in this sentence or the one before.
      int sentences_between = 0;
      for (int g = named->segment + 1; g <= tokens_[i].segment; ++g) sentences_between += out_.segments[g].sentence_start ? 1 : 0;
      if (sentences_between > 1) continue;
      std::vector<NameCandidate> candidates;
      for (const NameCandidate& c : named->candidates) {
        if (!c.landmark) candidates.push_back(c);
      }
      addName(i, i, std::move(candidates));
      out_.mentions.back().role = onto ? NameRole::kOnto : NameRole::kAlong;
    }
  }

  const WalkingMap& map_;
  std::string_view text_;
  std::vector<Entity> entities_;
  std::vector<int> landmark_ids_;
};

}  // namespace

std::string_view mentionKindName(MentionKind kind) {
  static constexpr std::string_view k[] = {"name",     "turn",     "straight", "side",     "counter",
                                           "times",    "distance", "cardinal", "category", "goal"};
  return k[static_cast<int>(kind)];
}

nlohmann::json Mention::toJson() const {
  nlohmann::json j = {{"kind", mentionKindName(kind)}, {"segment", segment}, {"begin", begin}, {"end", end}};
  if (kind == MentionKind::kName) {
    static constexpr std::string_view roles[] = {"any", "onto", "along", "at", "past", "towards", "to", "start"};
    j["role"] = roles[static_cast<int>(role)];
    nlohmann::json c = nlohmann::json::array();
    for (const NameCandidate& n : candidates) {
      c.push_back({{n.landmark ? "landmark" : "street", n.id}, {"quality", n.quality}});
    }
    j["candidates"] = c;
  }
  if (kind == MentionKind::kTurn || kind == MentionKind::kSide) j["side"] = side > 0 ? "left" : "right";
  if (kind == MentionKind::kTurn && degree != 0) j["degree"] = degree == 1 ? "slight" : "sharp";
  if (kind == MentionKind::kCounter || kind == MentionKind::kTimes) j["count"] = count;
  if (kind == MentionKind::kDistance) j["metres"] = metres, j["tolerance"] = tolerance;
  if (kind == MentionKind::kDistance && to_goal) j["to_goal"] = true;
  if (kind == MentionKind::kCardinal) j["cardinal"] = cardinalName(cardinal);
  if (kind == MentionKind::kCategory) j["category"] = streetCategoryName(category);
  return j;
}

TextAnalysis analyseText(const WalkingMap& map, const InstructionMdp& mdp, std::string_view text) {
  return MentionFinder(map, mdp, text).run();
}

}  // namespace hnav::directions
