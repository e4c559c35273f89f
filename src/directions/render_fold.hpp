#pragma once
// Folding a lone straight-on into the turn after it (render_fold.cpp), applied by renderDescription.

#include "hnav/directions/describe.hpp"
#include "hnav/directions/route.hpp"

namespace hnav::directions {

/// Folds each lone straight-on paragraph (one sentence, not the first or the last instruction, between two turns)
/// into the turn sentence right after it, as one sentence: "Go straight across the next intersection, then after
/// about 100 m fork left." The paragraphs stay one per instruction (the straight-on one ends in ", then", the turn
/// one goes on in lower case); only turn sentences opening with a word of the templates are folded, and none that
/// would make a sentence longer than `max_chars`, say two distances or a second "then", say one street category
/// twice ("the footpath" for two ways) or count junctions or turns after the straight-on ("…, then at the second
/// intersection, …" reads as counting the ones just passed). `goal`: the route's last decision point.
void foldLoneStraights(Description& description, int goal, std::size_t max_chars = 170);

/// Folds a turn said as its own sentence a few metres after another turn (a jog the MDP's double turn cannot say:
/// the second turn onto a footpath at a junction a stranger only notices because the way is taken, or a first turn
/// that needs more than its direction) into the sentence of the first one: "Turn left at the next junction, then
/// go right onto the footpath when you get to the main road." Both instructions and their words stay (the strict
/// follower walks the same steps); only two turns at most `max_gap_m` apart (along `route`, the walk of the second
/// instruction) are joined, with the same limits as foldLoneStraights and at most one "at once" phrase in the
/// sentence. Run after foldLoneStraights (a paragraph that is already half of a fold is left alone).
void foldShortTurns(Description& description, const Route& route, double max_gap_m, std::size_t max_chars = 170);

}  // namespace hnav::directions
