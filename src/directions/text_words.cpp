#include "directions/text_words.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <initializer_list>
#include <map>
#include <set>

namespace hnav::directions::text {
namespace {

// Decodes one UTF-8 code point at `i` (advancing it); invalid bytes decode as U+FFFD.
char32_t decode(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i]);
  int len = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
  if (len == 0 || i + len > s.size()) {
    ++i;
    return 0xFFFD;
  }
  char32_t c = len == 1 ? b : len == 2 ? (b & 0x1F) : len == 3 ? (b & 0x0F) : (b & 0x07);
  for (int k = 1; k < len; ++k) c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
  i += len;
  return c;
}

// The ASCII letters of a code point ("" for non-letters).
std::string foldChar(char32_t c) {
  if (c < 0x80) {
    const char ch = static_cast<char>(c);
    return std::isalnum(static_cast<unsigned char>(ch)) ? std::string(1, static_cast<char>(std::tolower(ch))) : "";
  }
  if (c >= 0xC0 && c <= 0xFF) {
    static const char* const k[64] = {"a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i", "i",
                                      "d", "n", "o", "o", "o", "o", "o", "",  "o", "u", "u", "u", "u", "y", "th", "ss",
                                      "a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i", "i",
                                      "d", "n", "o", "o", "o", "o", "o", "",  "o", "u", "u", "u", "u", "y", "th", "y"};
    return k[c - 0xC0];
  }
  if (c >= 0x100 && c <= 0x17F) {
    struct Range {
      char32_t last;
      const char* letters;
    };
    static constexpr Range kRanges[] = {{0x105, "a"}, {0x10D, "c"}, {0x111, "d"}, {0x11B, "e"}, {0x123, "g"},
                                        {0x127, "h"}, {0x131, "i"}, {0x133, "ij"}, {0x135, "j"}, {0x138, "k"},
                                        {0x142, "l"}, {0x14B, "n"}, {0x151, "o"}, {0x153, "oe"}, {0x159, "r"},
                                        {0x161, "s"}, {0x167, "t"}, {0x173, "u"}, {0x175, "w"}, {0x178, "y"},
                                        {0x17E, "z"}, {0x17F, "s"}};
    for (const Range& r : kRanges) {
      if (c <= r.last) return r.letters;
    }
  }
  return "";
}

const std::set<std::string>& abbreviations() {
  static const std::set<std::string> k = {"st", "str", "bd", "bld", "blvd", "av", "ave", "rd", "dr", "mr", "mrs",
                                          "ca", "approx", "no", "nr", "eg", "ie", "e", "g", "i", "sq", "pl"};
  return k;
}

const std::set<std::string>& clauseVerbs() {
  static const std::set<std::string> k = {"turn", "take", "go", "walk", "keep", "follow", "continue", "cross",
                                          "head", "carry", "bear", "fork", "make", "pass", "you", "then", "stay",
                                          "look", "after", "at", "when", "once"};
  return k;
}

}  // namespace

std::string fold(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::string f = foldChar(decode(text, i));
    out += f.empty() ? " " : f;
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> splitClauses(std::string_view text, std::vector<bool>* sentence_starts) {
  std::vector<std::size_t> cuts = {0};
  std::vector<std::size_t> sentence_cuts = {0};
  auto word_before = [&](std::size_t p) {
    std::size_t b = p;
    while (b > 0 && (std::isalnum(static_cast<unsigned char>(text[b - 1])) || text[b - 1] < 0)) --b;
    return std::string(text.substr(b, p - b));
  };
  auto word_after = [&](std::size_t p) {
    while (p < text.size() && text[p] == ' ') ++p;
    std::size_t e = p;
    while (e < text.size() && std::isalpha(static_cast<unsigned char>(text[e]))) ++e;
    return fold(text.substr(p, e - p));
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';' || c == ':' || c == '\n') {
      cuts.push_back(i + 1);
      if (c == '\n') sentence_cuts.push_back(i + 1);
    } else if (c == '.' || c == '!' || c == '?') {
      std::size_t j = i + 1;
      while (j < text.size() && (text[j] == '"' || text[j] == ')' || text[j] == '\'')) ++j;
      if (j < text.size() && text[j] != ' ') continue;
      while (j < text.size() && text[j] == ' ') ++j;
      const bool next_ok = j >= text.size() || std::isupper(static_cast<unsigned char>(text[j])) ||
                           std::isdigit(static_cast<unsigned char>(text[j])) || text[j] < 0 || text[j] == '"';
      if (!next_ok) continue;
      if (c == '.') {
        const std::string w = fold(word_before(i));
        const bool digits = !w.empty() && std::all_of(w.begin(), w.end(), [](char x) { return std::isdigit(static_cast<unsigned char>(x)); });
        if (digits && j < text.size() && !std::isdigit(static_cast<unsigned char>(text[j]))) {
          // "Straße des 17. Juni": a number followed by a capitalised word stays inside the clause …
          if (word_after(j) == "juni" || word_after(j) == "juli" || word_after(j) == "november") continue;
        }
        if (abbreviations().count(w) != 0 && w.size() <= 4) continue;
      }
      cuts.push_back(i + 1);
      sentence_cuts.push_back(i + 1);
    } else if (c == ' ' || c == ',') {
      // " then …", ", and …", " and <verb> …"
      const std::string next = word_after(i + 1);
      static const std::set<std::string> kAfterComma = {"left", "right", "sharp", "straight", "slight", "up", "down",
                                                        "past", "around", "round", "through", "into", "onto"};
      if (next == "then" && !fold(word_before(i)).ends_with("and")) {
        cuts.push_back(i + 1);
      } else if (c == ',' && (kAfterComma.count(next) != 0 || (clauseVerbs().count(next) != 0 && next != "at" &&
                                                                 next != "when" && next != "once" && next != "you"))) {
        cuts.push_back(i + 1);
      } else if (next == "and") {
        std::size_t p = i + 1;
        while (p < text.size() && text[p] == ' ') ++p;
        const std::string after = word_after(p + 3);
        if (c == ',' || clauseVerbs().count(after) != 0) cuts.push_back(i + 1);
      }
    }
  }
  cuts.push_back(text.size());
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    std::size_t b = cuts[k], e = cuts[k + 1];
    while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
    bool letters = false;
    for (std::size_t p = b; p < e && !letters; ++p) letters = std::isalnum(static_cast<unsigned char>(text[p])) || text[p] < 0;
    if (letters) {
      out.emplace_back(b, e);
      if (sentence_starts != nullptr) {
        sentence_starts->push_back(std::find(sentence_cuts.begin(), sentence_cuts.end(), cuts[k]) != sentence_cuts.end());
      }
    }
  }
  return out;
}

std::vector<Token> tokenize(std::string_view text, const std::vector<std::pair<std::size_t, std::size_t>>& clauses) {
  std::vector<Token> out;
  Token current;
  int kind = 0;  // 0 none, 1 letters, 2 digits
  auto flush = [&] {
    if (kind != 0 && !current.norm.empty()) out.push_back(current);
    current = Token{};
    kind = 0;
  };
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t start = i;
    const std::string f = foldChar(decode(text, i));
    if (f.empty()) {
      flush();
      continue;
    }
    const int k = std::isdigit(static_cast<unsigned char>(f[0])) ? 2 : 1;
    if (kind != 0 && k != kind) flush();
    if (kind == 0) current.begin = start, current.number = k == 2;
    kind = k;
    current.norm += f;
    current.end = i;
  }
  flush();
  for (std::size_t k = 0; k + 1 < out.size(); ++k) {
    out[k].decimal_point = out[k].number && out[k + 1].number && out[k + 1].begin == out[k].end + 1 &&
                           text[out[k].end] == '.';
  }
  for (Token& t : out) {
    t.segment = -1;
    for (std::size_t c = 0; c < clauses.size(); ++c) {
      if (t.begin >= clauses[c].first && t.begin < clauses[c].second) t.segment = static_cast<int>(c);
    }
  }
  std::erase_if(out, [](const Token& t) { return t.segment < 0; });
  return out;
}

std::string translate(const std::string& word) {
  static const std::map<std::string, std::string> k = {
      {"musee", "museum"},       {"eglise", "church"},         {"kirche", "church"},      {"chapelle", "chapel"},
      {"cathedrale", "cathedral"}, {"jardin", "garden"},       {"jardins", "garden"},     {"gardens", "garden"},
      {"palais", "palace"},      {"oceanographique", "oceanographic"}, {"theatre", "theater"}, {"gare", "station"},
      {"bahnhof", "station"},    {"brunnen", "fountain"},      {"fontaine", "fountain"},  {"denkmal", "monument"},
      {"saule", "column"},       {"bibliotheque", "library"},  {"pharmacie", "pharmacy"}, {"apotheke", "pharmacy"},
      {"princier", "prince"},    {"princes", "prince"},        {"marche", "market"},      {"halle", "hall"},
      {"plage", "beach"},        {"port", "harbour"},          {"harbor", "harbour"},     {"hafen", "harbour"},
      {"botschaft", "embassy"},  {"ambassade", "embassy"},     {"tor", "gate"},           {"siegessaeule", "siegessaule"},
      {"caffe", "cafe"},         {"coffee", "cafe"},           {"hotels", "hotel"},       {"ecole", "school"},
      {"schule", "school"},      {"poste", "post"},            {"rathaus", "townhall"},   {"mairie", "townhall"}};
  const auto it = k.find(word);
  return it == k.end() ? word : it->second;
}

std::string streetTypeClass(const std::string& w) {
  static const std::map<std::string, std::string> k = {
      {"rue", "street"},       {"street", "street"},   {"st", "street"},        {"strasse", "street"},
      {"str", "street"},       {"strase", "street"},   {"road", "road"},        {"rd", "road"},
      {"route", "road"},       {"chaussee", "road"},   {"avenue", "avenue"},    {"ave", "avenue"},
      {"av", "avenue"},        {"boulevard", "boulevard"}, {"bd", "boulevard"}, {"bld", "boulevard"},
      {"blvd", "boulevard"},   {"place", "square"},    {"square", "square"},    {"platz", "square"},
      {"pl", "square"},        {"sq", "square"},       {"allee", "alley"},      {"alley", "alley"},
      {"lane", "alley"},       {"gasse", "alley"},     {"chemin", "path"},      {"path", "path"},
      {"weg", "path"},         {"sentier", "path"},    {"quai", "quay"},        {"quay", "quay"},
      {"ufer", "quay"},        {"escalier", "steps"},  {"escaliers", "steps"},  {"steps", "steps"},
      {"stairs", "steps"},     {"rampe", "ramp"},      {"ramp", "ramp"},        {"impasse", "dead end"},
      {"passage", "passage"},  {"promenade", "promenade"}, {"esplanade", "promenade"}, {"traverse", "passage"},
      {"montee", "ramp"},      {"descente", "ramp"},   {"damm", "road"},        {"brucke", "bridge"},
      {"bridge", "bridge"},    {"ring", "road"},       {"drive", "road"},       {"way", "path"},
      {"tunnel", "tunnel"},    {"galerie", "passage"}};
  const auto it = k.find(w);
  return it == k.end() ? "" : it->second;
}

bool isStreetType(const std::string& word) { return !streetTypeClass(word).empty(); }

bool isNameStopWord(const std::string& w) {
  static const std::set<std::string> k = {"de", "des", "du", "la", "le", "les", "l", "d", "the", "of", "der",
                                          "die", "das", "dem", "den", "am", "an", "im", "zum", "zur", "von", "et",
                                          "and", "a", "au", "aux", "en", "s", "saint", "sainte", "st"};
  return k.count(w) != 0;
}

std::vector<std::string> nameWords(std::string_view name) {
  static constexpr std::array<std::string_view, 11> kSuffixes = {"strasse", "platz", "allee", "damm", "ufer", "weg",
                                                                 "gasse", "brucke", "str", "chaussee", "ring"};
  std::vector<std::string> out;
  for (const Token& t : tokenize(name, {{0, name.size()}})) {
    bool split = false;
    for (const std::string_view s : kSuffixes) {
      if (t.norm.size() >= s.size() + 3 && t.norm.ends_with(s)) {
        out.push_back(translate(t.norm.substr(0, t.norm.size() - s.size())));
        out.emplace_back(s);
        split = true;
        break;
      }
    }
    if (!split) out.push_back(translate(t.norm));
  }
  return out;
}

int editDistance(std::string_view a, std::string_view b, int limit) {
  const int n = static_cast<int>(a.size()), m = static_cast<int>(b.size());
  if (std::abs(n - m) > limit) return limit + 1;
  std::vector<int> prev(m + 1), cur(m + 1);
  for (int j = 0; j <= m; ++j) prev[j] = j;
  for (int i = 1; i <= n; ++i) {
    cur[0] = i;
    int best = cur[0];
    for (int j = 1; j <= m; ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      best = std::min(best, cur[j]);
    }
    if (best > limit) return limit + 1;
    std::swap(prev, cur);
  }
  return prev[m];
}

bool sameWord(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const std::size_t len = std::min(a.size(), b.size());
  if (len < 5) return false;
  return editDistance(a, b, len >= 9 ? 2 : 1) <= (len >= 9 ? 2 : 1);
}

bool isAny(const std::string& w, std::initializer_list<const char*> words) {
  for (const char* x : words) {
    if (w == x) return true;
  }
  return false;
}

int numberWord(const std::string& w) {
  static const std::map<std::string, int> k = {{"one", 1}, {"two", 2},   {"three", 3}, {"four", 4}, {"five", 5},
                                               {"six", 6}, {"seven", 7}, {"eight", 8}, {"nine", 9}, {"ten", 10},
                                               {"couple", 2}};
  const auto it = k.find(w);
  return it == k.end() ? 0 : it->second;
}

int ordinalWord(const std::string& w) {
  static const std::map<std::string, int> k = {{"first", 1}, {"second", 2}, {"third", 3}, {"fourth", 4},
                                               {"fifth", 5}, {"sixth", 6},  {"seventh", 7}, {"eighth", 8},
                                               {"ninth", 9}, {"tenth", 10}, {"next", 1}};
  const auto it = k.find(w);
  return it == k.end() ? 0 : it->second;
}

// 1 intersection-like, 2 street-like, 0 neither.
int counterNoun(const std::string& w) {
  if (isAny(w, {"intersection", "intersections", "junction", "junctions", "crossing", "crossings", "crossroads",
                "corner", "corners", "block", "blocks", "lights"})) {
    return 1;
  }
  if (isAny(w, {"street", "streets", "road", "roads", "turning", "turnings", "turn", "turns", "left", "right",
                "lane", "lanes", "alley", "exit", "opportunity", "possibility", "sidestreet", "sidestreets"})) {
    return 2;
  }
  return 0;
}

// Landmark category words and the OSM category fragments they refer to.
const std::map<std::string, std::vector<std::string>>& categoryWords() {
  static const std::map<std::string, std::vector<std::string>> k = {
      {"church", {"place_of_worship", "church"}}, {"chapel", {"place_of_worship", "chapel"}},
      {"cathedral", {"place_of_worship", "cathedral"}}, {"pharmacy", {"pharmacy"}}, {"chemist", {"pharmacy"}},
      {"cafe", {"cafe"}}, {"restaurant", {"restaurant"}}, {"bar", {"bar", "pub"}}, {"pub", {"pub", "bar"}},
      {"hotel", {"hotel"}}, {"museum", {"museum"}}, {"bank", {"bank"}}, {"park", {"park", "garden"}},
      {"garden", {"garden", "park"}}, {"fountain", {"fountain"}}, {"statue", {"artwork", "statue", "monument"}},
      {"monument", {"monument", "memorial", "artwork"}}, {"memorial", {"memorial", "monument"}},
      {"supermarket", {"supermarket"}}, {"bakery", {"bakery"}}, {"casino", {"casino"}}, {"school", {"school"}},
      {"hospital", {"hospital", "clinic"}}, {"police", {"police"}}, {"station", {"station"}},
      {"theater", {"theatre"}}, {"palace", {"castle", "palace"}}, {"castle", {"castle"}},
      {"viewpoint", {"viewpoint"}}, {"playground", {"playground"}}, {"embassy", {"embassy"}},
      {"library", {"library"}}, {"shop", {"shop="}}, {"kiosk", {"kiosk"}}, {"column", {"column", "memorial"}},
      {"post", {"post_office"}}, {"cinema", {"cinema"}}, {"stadium", {"stadium"}}, {"gate", {"gate"}}};
  return k;
}

NameRole roleBefore(const std::vector<Token>& tokens, std::size_t first) {
  auto w = [&](std::size_t i) -> const std::string& { return tokens[i].norm; };
  // Tokens before the mention in its clause, nearest first, skipping articles.
  std::vector<std::string> before;
  for (std::size_t k = first; k > 0 && before.size() < 5;) {
    --k;
    if (tokens[k].segment != tokens[first].segment) break;
    if (isAny(w(k), {"the", "a", "an", "st", "saint", "sainte", "le", "la", "les", "l"})) continue;
    before.push_back(w(k));
  }
  auto ends = [&](std::initializer_list<const char*> phrase) {
    const std::vector<const char*> p(phrase);
    if (p.size() > before.size()) return false;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (before[k] != p[p.size() - 1 - k]) return false;
    }
    return true;
  };
  if (before.empty()) return NameRole::kAny;
  if (ends({"go", "on", "to"}) || ends({"walk", "on", "to"}) || ends({"up", "to"}) || ends({"as", "far", "as"}) ||
      ends({"next", "to"}) || ends({"get", "to"}) || ends({"come", "to"}) || ends({"junction", "with"}) ||
      ends({"corner", "of"}) || ends({"crossing", "with"})) {
    return NameRole::kAt;
  }
  if (ends({"make", "your", "way", "to"}) || ends({"find", "your", "way", "to"}) || ends({"walk", "over", "to"}) ||
      ends({"walk", "to"}) || ends({"go", "to"}) || ends({"head", "for"}) || ends({"head", "to"}) ||
      ends({"go", "over", "to"}) || ends({"walk", "up", "to"}) || ends({"down", "to"}) || ends({"get", "onto"})) {
    return NameRole::kTo;
  }
  if (ends({"start", "on"}) || ends({"start", "at"}) || ends({"start", "from"}) || ends({"begin", "on"}) ||
      ends({"start", "out", "on"}) || ends({"starts", "on"}) || ends({"begins", "on"}) || ends({"are", "on"}) ||
      ends({"start", "in"})) {
    return NameRole::kStart;
  }
  if (ends({"on", "to"}) || ends({"onto"}) || ends({"into"}) || ends({"take"}) ||
      (before.size() >= 2 && isAny(before[0], {"on", "in"}) && isAny(before[1], {"left", "right"}))) {
    return NameRole::kOnto;
  }
  if (ends({"along"}) || ends({"follow"}) || ends({"following"}) || ends({"down"}) || ends({"up"}) ||
      ends({"stay", "on"}) || ends({"keep", "on"}) || ends({"keep", "to"}) || ends({"stick", "to"}) ||
      ends({"continue", "on"}) || ends({"through"}) || ends({"via"}) || ends({"remain", "on"})) {
    return NameRole::kAlong;
  }
  if (ends({"pass"}) || ends({"past"}) || ends({"passing"}) || ends({"go", "by"}) || ends({"walk", "by"}) ||
      ends({"passes"})) {
    return NameRole::kPast;
  }
  if (ends({"towards"}) || ends({"toward"}) || ends({"direction", "of"}) || ends({"facing"}) || ends({"face"}) ||
      ends({"make", "for"}) || ends({"aim", "for"})) {
    return NameRole::kTowards;
  }
  if (ends({"at"}) || ends({"reach"}) || ends({"reaching"}) || ends({"until"}) || ends({"till"}) ||
      ends({"cross"}) || ends({"crossing"}) || ends({"across"}) || ends({"over"}) || ends({"meet"}) ||
      ends({"meets"}) || ends({"hit"}) || ends({"by"}) || ends({"reached"})) {
    return NameRole::kAt;
  }
  return NameRole::kAny;
}

}  // namespace hnav::directions::text
