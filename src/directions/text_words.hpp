#pragma once
// Words of route descriptions for grounding: tokens folded to lowercase ASCII with their byte ranges, clause
// segmentation, and the normalised word lists of street and landmark names (generic street types and stop words
// set apart, German "-straße" compounds split, a few French/German landmark words translated).

#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hnav/directions/annotate.hpp"

namespace hnav::directions::text {

/// A word or number of the text: `norm` is lowercase ASCII ("Straße" → "strasse", "Hôtel" → "hotel").
struct Token {
  std::string norm;
  std::size_t begin = 0, end = 0;  ///< bytes in the text
  int segment = 0;                 ///< clause index
  bool number = false;             ///< all digits
  bool decimal_point = false;      ///< digits followed by "." and more digits ("1.2 km": the token "1")
};

/// Lowercase ASCII folding of UTF-8 (Latin-1 and common Latin Extended letters; other bytes become spaces).
std::string fold(std::string_view text);

/// Clauses: sentences (., !, ? before a capital or the end, not after an abbreviation like "St." or a number
/// like "17."), cut further at ';', ':', " then " and ", and ". Byte ranges into `text`; `sentence_starts` (when
/// not null) gets whether each clause begins a sentence.
std::vector<std::pair<std::size_t, std::size_t>> splitClauses(std::string_view text,
                                                              std::vector<bool>* sentence_starts = nullptr);

/// Tokens of the text, each tagged with its clause. Letters and digits split ("200m" → "200", "m"); hyphens and
/// apostrophes separate words.
std::vector<Token> tokenize(std::string_view text, const std::vector<std::pair<std::size_t, std::size_t>>& clauses);

/// The words of a street or landmark name, normalised like tokens, German compounds split ("bachstrasse" →
/// "bach", "strasse") and known foreign words translated ("musee" → "museum").
std::vector<std::string> nameWords(std::string_view name);

/// Translation of a single normalised word (or the word itself).
std::string translate(const std::string& word);

/// Generic street-type words ("rue", "street", "avenue", "bd", "strasse", "str", "platz" …).
bool isStreetType(const std::string& word);
/// Equivalence class of a street-type word ("street" and "rue" share one, "bd" and "boulevard" one …).
std::string streetTypeClass(const std::string& word);
/// Articles and prepositions inside names ("de", "la", "the", "der", "des" …).
bool isNameStopWord(const std::string& word);

/// Levenshtein distance, stopping early beyond `limit`.
int editDistance(std::string_view a, std::string_view b, int limit);

/// Two normalised words are the same up to typos: equal, or edit distance 1 for words of ≥ 5 letters (2 for ≥ 9).
bool sameWord(const std::string& a, const std::string& b);

/// The role cue in the tokens before a name at `first` in its clause ("onto", "along", "at", "past", "towards",
/// "walk to", "start on"), skipping articles; kAny when there is none.
NameRole roleBefore(const std::vector<Token>& tokens, std::size_t first);

/// Whether `w` is one of `words`.
bool isAny(const std::string& w, std::initializer_list<const char*> words);
/// "one" … "ten" (and "couple") as numbers, 0 otherwise.
int numberWord(const std::string& w);
/// "first" … "tenth" (and "next" = 1) as numbers, 0 otherwise.
int ordinalWord(const std::string& w);
/// What a counted noun counts: 1 intersections ("junction", "block" …), 2 streets on a side ("street", "turning",
/// "left" …), 0 neither.
int counterNoun(const std::string& w);
/// Landmark category words ("church", "pharmacy" …, translated) and the OSM category fragments they refer to.
const std::map<std::string, std::vector<std::string>>& categoryWords();

}  // namespace hnav::directions::text
