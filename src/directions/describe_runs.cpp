// Runs of straight-ons said in one instruction (describe.hpp, mergeStraightRuns): "Go straight on at the next
// intersection. Keep to X. At the junction after that, go straight on again. Walk past Y, …" becomes the MDP's
// one instruction over the stretch ("Follow X past Y as far as Z and turn left there").

#include <limits>

#include "hnav/directions/describe.hpp"

namespace hnav::directions {

bool isStraightOn(const InstructionMdp& mdp, const Instruction& in) {
  return in.turn == TurnDirection::kStraight && !in.isDoubleTurn() && in.turn_frame != TurnFrame::kNone &&
         in.to + 1 < mdp.numStates();
}

bool coversStraightRun(const Instruction& first, const Instruction& last, const Instruction& candidate) {
  if (candidate.from != first.from || candidate.to != last.to) return false;
  // The end said as the last instruction of the run said it: its turn (straight on, or the turn after the run),
  // double turn, way pick and the street it goes into.
  if (candidate.turn != last.turn || candidate.then_turn != last.then_turn || candidate.side_pick != last.side_pick ||
      candidate.ordinal != last.ordinal || candidate.ways_side_by_side != last.ways_side_by_side ||
      (candidate.turn_frame == TurnFrame::kNone) != (last.turn_frame == TurnFrame::kNone)) {
    return false;
  }
  // Counting the turns or the ways on one side reads the junctions passed: not for a run that passes them.
  if (candidate.anchor == Anchor::kTimes || candidate.anchor == Anchor::kSideCounter) return false;
  if (last.name_out && (!candidate.name_out || candidate.out_street != last.out_street)) return false;
  // A start given by a landmark or a street stays so (not traded for a compass direction).
  if (first.start_frame != StartFrame::kNone && first.start_frame != StartFrame::kCardinal &&
      candidate.start_frame == StartFrame::kCardinal) {
    return false;
  }
  return true;
}

namespace {

// Whether an instruction names what the walker checks the stretch by: the street followed, a landmark passed, or
// the end by a landmark or a crossing street.
bool namesTheWay(const Instruction& in) {
  return in.name_along || in.passing_landmark >= 0 || in.anchor_landmark >= 0 || in.anchor == Anchor::kCrossStreet;
}

// The MDP's instruction covering actions [k, e] (see coversStraightRun) that names the way where one does, the
// model's most likely among those; -1 where the MDP has none.
int straightRunCover(const InstructionMdp& mdp, const FeatureMdp& fm, std::span<const double> theta,
                     const Instruction& first, const Instruction& last) {
  int chosen = -1;
  bool chosen_names = false;
  double top = -std::numeric_limits<double>::infinity();
  const auto [begin, end] = mdp.actionsFrom(first.from);
  for (int a = begin; a < end; ++a) {
    const Instruction& c = mdp.actions()[a].instruction;
    if (!coversStraightRun(first, last, c)) continue;
    const bool names = namesTheWay(c);
    const double r = fm.reward(a, theta);
    if ((names && !chosen_names) || (names == chosen_names && r > top)) chosen = a, chosen_names = names, top = r;
  }
  return chosen;
}

}  // namespace

std::vector<int> mergeStraightRuns(const InstructionMdp& mdp, const FeatureMdp& fm, std::span<const double> theta,
                                   std::vector<int> actions) {
  auto instruction = [&](std::size_t k) -> const Instruction& { return mdp.actions()[actions[k]].instruction; };
  std::vector<int> out;
  for (std::size_t k = 0; k < actions.size();) {
    std::size_t run = k;  // one past the last straight-on from k
    while (run < actions.size() && isStraightOn(mdp, instruction(run))) ++run;
    int merged = -1;
    std::size_t next = k + 1;
    if (run >= k + 2) {
      // The run and the instruction after it (a turn, or the goal) as one; else the longest part of the run from
      // k that one instruction covers.
      if (run < actions.size()) {
        merged = straightRunCover(mdp, fm, theta, instruction(k), instruction(run));
        next = run + 1;
      }
      for (std::size_t e = run; merged < 0 && e >= k + 2; --e) {
        merged = straightRunCover(mdp, fm, theta, instruction(k), instruction(e - 1));
        next = e;
      }
    }
    if (merged >= 0) {
      out.push_back(merged);
      k = next;
    } else {
      out.push_back(actions[k]);
      ++k;
    }
  }
  return out;
}

}  // namespace hnav::directions
