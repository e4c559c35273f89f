#pragma once
// Internal: the state of finding mentions in one route description (its tokens, which of them a mention already
// covers, the analysis so far) and the patterns that are not names: distances, counters, turns and sides,
// cardinal directions, street categories, repetitions, "straight on" and the goal.

#include <string>
#include <vector>

#include "directions/text_words.hpp"
#include "hnav/directions/annotate.hpp"

namespace hnav::directions::text {

/// Base of the mention finder: token helpers and the pattern mentions, found token by token.
class MentionPatterns {
 protected:
  /// The folded word at token i ("" past the end).
  const std::string& w(std::size_t i) const;
  /// Tokens i and j exist and lie in the same clause.
  bool sameSegment(std::size_t i, std::size_t j) const;
  /// What the words before token `first` make of a name there ("onto", "along", "past" …).
  NameRole roleBefore(std::size_t first) const;
  /// A mention of tokens [first, last] (bytes and clause filled in).
  Mention make(MentionKind kind, std::size_t first, std::size_t last) const;
  /// Clause `segment` already has a mention of this kind.
  bool segmentHas(MentionKind kind, int segment) const;
  /// Adds a mention and marks tokens [first, last] used.
  void push(Mention m, std::size_t first, std::size_t last);
  /// A number (digits or word) at token i; 0 when none.
  int numberAt(std::size_t i) const;
  /// The pattern mentions starting at token i; each returns whether it added one.
  bool findDistance(std::size_t i);
  Mention distance(std::size_t first, std::size_t last, double metres, double tolerance) const;
  bool findCounter(std::size_t i);
  bool findTurn(std::size_t i);
  bool findCardinal(std::size_t i);
  bool findCategory(std::size_t i);
  /// Every pattern at token i, then repetitions, "straight" and the goal.
  void findAt(std::size_t i);

  TextAnalysis out_;
  std::vector<Token> tokens_;
  std::vector<bool> used_;
};

}  // namespace hnav::directions::text
