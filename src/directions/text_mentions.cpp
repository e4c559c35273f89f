// Finding what a route description mentions (street and landmark names, turns, counters, distances …) for
// grounding it in the instruction MDP (annotate.hpp).

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "directions/text_words.hpp"
#include "hnav/directions/annotate.hpp"

namespace hnav::directions {
namespace {

using text::Token;

using text::categoryWords;
using text::counterNoun;
using text::isAny;
using text::numberWord;
using text::ordinalWord;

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

class MentionFinder {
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
    std::stable_sort(out_.mentions.begin(), out_.mentions.end(),
                     [](const Mention& a, const Mention& b) { return a.begin < b.begin; });
    return std::move(out_);
  }

 private:
  const std::string& w(std::size_t i) const {
    static const std::string empty;
    return i < tokens_.size() ? tokens_[i].norm : empty;
  }
  bool sameSegment(std::size_t i, std::size_t j) const {
    return i < tokens_.size() && j < tokens_.size() && tokens_[i].segment == tokens_[j].segment;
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

  NameRole roleBefore(std::size_t first) const { return text::roleBefore(tokens_, first); }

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
  }

  Mention make(MentionKind kind, std::size_t first, std::size_t last) const {
    Mention m;
    m.kind = kind;
    m.segment = tokens_[first].segment;
    m.begin = tokens_[first].begin, m.end = tokens_[last].end;
    return m;
  }
  bool segmentHas(MentionKind kind, int segment) const {
    return std::any_of(out_.mentions.begin(), out_.mentions.end(),
                       [&](const Mention& m) { return m.kind == kind && m.segment == segment; });
  }
  void push(Mention m, std::size_t first, std::size_t last) {
    for (std::size_t k = first; k <= last && k < used_.size(); ++k) used_[k] = true;
    out_.mentions.push_back(std::move(m));
  }

  // A number (digits or word) at i, with the index of its last token.
  int numberAt(std::size_t i) const {
    if (tokens_[i].number && w(i).size() <= 5) return std::stoi(w(i));
    return numberWord(w(i));
  }

  bool findDistance(std::size_t i) {
    double value = 0.0, tolerance = 0.25;
    std::size_t unit = i + 1;
    if (tokens_[i].number || numberWord(w(i)) > 0) {
      value = numberAt(i);
      if (isAny(w(i + 1), {"hundred"})) value *= 100, ++unit;
      if (tokens_[i].number && sameSegment(i, i + 1) && tokens_[i + 1].number) {  // "100-200 m"
        value = 0.5 * (value + std::stoi(w(i + 1))), tolerance = 0.4, ++unit;
      }
    } else if (w(i) == "a" && isAny(w(i + 1), {"hundred"})) {
      value = 100, unit = i + 2;
    } else if (isAny(w(i), {"few", "several", "couple"}) && (w(i + 1) == "hundred" || w(i + 2) == "hundred")) {
      value = w(i) == "couple" ? 200 : w(i) == "few" ? 300 : 400, tolerance = 0.5;
      unit = w(i + 1) == "hundred" ? i + 2 : i + 3;
    } else if (w(i) == "half" && w(i + 1) == "a" && isAny(w(i + 2), {"kilometre", "kilometer", "km", "mile"})) {
      value = w(i + 2) == "mile" ? 800 : 500, tolerance = 0.3;
      push(distance(i, i + 2, value, tolerance), i, i + 2);
      return true;
    } else {
      return false;
    }
    if (!sameSegment(i, unit)) return false;
    const std::string& u = w(unit);
    if (isAny(u, {"m", "metre", "metres", "meter", "meters", "mtrs"})) {
    } else if (isAny(u, {"km", "kilometre", "kilometres", "kilometer", "kilometers"})) {
      value *= 1000.0;
    } else if (isAny(u, {"yards", "yard", "yds"})) {
      value *= 0.9144;
    } else if (isAny(u, {"minutes", "minute", "min", "mins"})) {
      value *= 80.0, tolerance = 0.5;
    } else {
      return false;
    }
    if (!(value > 0.0)) return false;
    push(distance(i, unit, value, tolerance), i, unit);
    return true;
  }
  Mention distance(std::size_t first, std::size_t last, double metres, double tolerance) const {
    Mention m = make(MentionKind::kDistance, first, last);
    m.metres = metres, m.tolerance = tolerance;
    return m;
  }

  bool findCounter(std::size_t i) {
    int n = ordinalWord(w(i));
    std::size_t first = i, last = i;
    if (n == 0 && tokens_[i].number && isAny(w(i + 1), {"st", "nd", "rd", "th"}) && sameSegment(i, i + 1)) {
      n = numberAt(i), last = i + 1;
    }
    const bool ordinal = n > 0;
    if (!ordinal) n = numberAt(i);
    if (n <= 0 || n > 12) return false;
    // Counted nouns after it (skipping fillers).
    int kind = 0;
    std::size_t k = last + 1;
    for (int skipped = 0; k < tokens_.size() && sameSegment(i, k) && skipped <= 3; ++k, ++skipped) {
      kind = counterNoun(w(k));
      if (kind != 0) break;
      if (!isAny(w(k), {"side", "possible", "available", "small", "little", "big", "of", "cross", "traffic"})) break;
    }
    const bool plural = kind != 0 && w(k).back() == 's' && w(k) != "crossroads";
    if (ordinal) {
      if (kind == 0) {
        // "at the third", "the second one"; not "first, head north" or "next to".
        if (w(i) == "next" || i == 0 || w(i - 1) != "the" || !sameSegment(i - 1, i)) return false;
        if (k < tokens_.size() && sameSegment(i, k) && !isAny(w(k), {"one", "and", "then"})) return false;
      }
    } else if (kind == 0 || !plural) {
      return false;
    }
    // "at each of the next two intersections": n turns in a row.
    const bool each = i >= 3 && w(i - 1) == "next" && w(i - 2) == "the" && w(i - 3) == "of";
    Mention m = make(each ? MentionKind::kTimes : MentionKind::kCounter, first, kind != 0 ? k : last);
    m.count = n;
    m.count_kind = kind;
    if (kind == 2 && isAny(w(k), {"left", "right"})) {  // "the first left" is also the turn
      push(m, first, last);
      return true;
    }
    push(m, first, kind != 0 ? k : last);
    return true;
  }

  bool findTurn(std::size_t i) {
    if (!isAny(w(i), {"left", "right"})) return false;
    const int side = w(i) == "left" ? 1 : -1;
    auto before = [&](std::size_t back) -> std::string {
      return i >= back && sameSegment(i - back, i) ? w(i - back) : std::string();
    };
    const bool turn_verb = isAny(before(1), {"turn", "go", "bear", "keep", "fork", "take", "veer", "hang", "swing",
                                            "make", "head", "sharp", "sharply", "slight", "slightly", "hard", "first",
                                            "second", "third", "next", "a", "turning", "back"}) ||
                           isAny(before(2), {"turn", "turns", "go", "take", "make", "bear"});
    const bool side_phrase = (isAny(before(1), {"your", "the", "its", "my"}) && isAny(before(2), {"on", "to", "at"})) ||
                             (before(1) == "the" && before(2) == "on");
    if (side == -1 && !turn_verb && !side_phrase &&
        isAny(w(i + 1), {"there", "here", "away", "now", "in", "next", "by", "behind", "opposite", "across", "after",
                         "before", "beside", "under", "outside", "ahead", "where", "at", "opposite", "on"})) {
      return false;
    }
    if (side == 1 && isAny(before(1), {"ve", "have", "has", "is", "was"})) return false;
    const bool street_side = side_phrase && counterNoun(before(3)) == 2;
    if (side_phrase && !street_side && !(before(2) == "to" && before(1) == "the")) {
      Mention m = make(MentionKind::kSide, i, i);
      m.side = side;
      push(m, i, i);
      return true;
    }
    Mention m = make(MentionKind::kTurn, i, i);
    m.side = side;
    // The word right before ("bear left", "sharp right"), or the one before "a"/"the"/"to" ("make a hard left").
    std::vector<std::string> modifiers = {before(1)};
    if (isAny(before(1), {"a", "the", "to"}) || isAny(before(2), {"a", "the"})) modifiers.push_back(before(2));
    if (isAny(before(1), {"to"}) && isAny(before(2), {"the"})) modifiers.push_back(before(3));
    for (const std::string& b : modifiers) {
      if (isAny(b, {"slight", "slightly", "bear", "fork", "veer", "half", "keep"})) m.degree = 1;
      if (isAny(b, {"sharp", "sharply", "hard", "double"})) m.degree = 2;
    }
    push(m, i, i);
    return true;
  }

  bool findCardinal(std::size_t i) {
    auto base = [](std::string s) {
      for (const char* suffix : {"wards", "ward", "erly"}) {
        const std::string x(suffix);
        if (s.size() > x.size() + 3 && s.ends_with(x)) return s.substr(0, s.size() - x.size());
      }
      return s;
    };
    static const std::map<std::string, int> k = {{"north", 0}, {"northeast", 1}, {"east", 2}, {"southeast", 3},
                                                 {"south", 4}, {"southwest", 5}, {"west", 6}, {"northwest", 7}};
    const auto it = k.find(base(w(i)));
    if (it == k.end()) return false;
    int c = it->second;
    std::size_t last = i;
    if ((c == 0 || c == 4) && sameSegment(i, i + 1)) {
      const std::string next = base(w(i + 1));
      if (next == "east") c = c == 0 ? 1 : 3, last = i + 1;
      if (next == "west") c = c == 0 ? 7 : 5, last = i + 1;
    }
    Mention m = make(MentionKind::kCardinal, i, last);
    m.cardinal = c;
    push(m, i, last);
    return true;
  }

  bool findCategory(std::size_t i) {
    const std::string& a = w(i);
    const std::string b = sameSegment(i, i + 1) ? w(i + 1) : "";
    int category = -1;
    std::size_t last = i;
    if (isAny(a, {"footpath", "footway", "path", "walkway", "steps", "stairs", "staircase", "stairway", "pathway"})) {
      category = 0;
    } else if (a == "living" && b == "street") {
      category = 1, last = i + 1;
    } else if ((a == "service" && b == "road") || isAny(a, {"alley", "alleyway"})) {
      category = 2, last = a == "service" ? i + 1 : i;
    } else if (isAny(a, {"residential", "small", "little"}) && isAny(b, {"street", "road"})) {
      category = 3, last = i + 1;
    } else if (a == "side" && b == "road") {
      category = 4, last = i + 1;
    } else if (isAny(a, {"main", "big", "busy", "large", "wide"}) && isAny(b, {"road", "street"})) {
      category = 5, last = i + 1;
    } else if (a == "major" && b == "road") {
      category = 6, last = i + 1;
    }
    if (category < 0) return false;
    Mention m = make(MentionKind::kCategory, i, last);
    m.category = static_cast<StreetCategory>(category);
    m.role = roleBefore(i);
    push(m, i, last);
    return true;
  }

  void findAt(std::size_t i) {
    if (findDistance(i) || findCounter(i) || findTurn(i) || findCardinal(i) || findCategory(i)) return;
    const std::string& a = w(i);
    const int segment = tokens_[i].segment;
    if (a == "twice" || (a == "times" && i > 0 && numberAt(i - 1) > 0) || (a == "again" && segmentHas(MentionKind::kTurn, segment))) {
      Mention m = make(MentionKind::kTimes, a == "times" ? i - 1 : i, i);
      m.count = a == "times" ? numberAt(i - 1) : 2;
      if (!segmentHas(MentionKind::kTimes, segment)) push(m, i, i);
      return;
    }
    if ((a == "row" && i > 1 && w(i - 1) == "a" && w(i - 2) == "in") || a == "succession" ||
        (a == "other" && i > 2 && w(i - 2) == "after")) {
      if (segmentHas(MentionKind::kTimes, segment)) return;
      Mention m = make(MentionKind::kTimes, i, i);
      m.count = 2;
      for (std::size_t k = 0; k < tokens_.size(); ++k) {
        if (tokens_[k].segment == segment && numberAt(k) >= 2 && numberAt(k) <= 5) m.count = numberAt(k);
      }
      push(m, i, i);
      return;
    }
    if (a == "straight" && !segmentHas(MentionKind::kStraight, segment)) {
      push(make(MentionKind::kStraight, i, i), i, i);
      return;
    }
    const bool there = a == "there" && i >= 2 && w(i - 2) == "you" && isAny(w(i - 1), {"re", "are"});
    if ((isAny(a, {"destination", "arrive", "arrived", "goal", "target"}) || there ||
         (a == "made" && w(i + 1) == "it")) &&
        !segmentHas(MentionKind::kGoal, segment)) {
      push(make(MentionKind::kGoal, i, i), i, i);
    }
  }

  const WalkingMap& map_;
  std::string_view text_;
  TextAnalysis out_;
  std::vector<Token> tokens_;
  std::vector<bool> used_;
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
  if (kind == MentionKind::kCardinal) j["cardinal"] = cardinalName(cardinal);
  if (kind == MentionKind::kCategory) j["category"] = streetCategoryName(category);
  return j;
}

TextAnalysis analyseText(const WalkingMap& map, const InstructionMdp& mdp, std::string_view text) {
  return MentionFinder(map, mdp, text).run();
}

}  // namespace hnav::directions
