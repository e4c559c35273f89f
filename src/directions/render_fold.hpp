#pragma once
// Folding a lone straight-on into the turn after it (render_fold.cpp), applied by renderDescription.

#include "hnav/directions/describe.hpp"

namespace hnav::directions {

/// Folds each lone straight-on paragraph (one sentence, not the first or the last instruction, between two turns)
/// into the turn sentence right after it, as one sentence: "Go straight across the next intersection, then after
/// about 100 m fork left." The paragraphs stay one per instruction (the straight-on one ends in ", then", the turn
/// one goes on in lower case); only turn sentences opening with a word of the templates are folded, and none that
/// would make a sentence longer than `max_chars`, say two distances or a second "then", say one street category
/// twice ("the footpath" for two ways) or count junctions or turns after the straight-on ("…, then at the second
/// intersection, …" reads as counting the ones just passed). `goal`: the route's last decision point.
void foldLoneStraights(Description& description, int goal, std::size_t max_chars = 170);

}  // namespace hnav::directions
