// Grounding a description: the slots of every MDP action are scored against groups of consecutive clauses, and
// dynamic programming over (state, clauses consumed) finds the best-scoring valid trajectory (annotate.hpp).

#include "hnav/directions/annotate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hnav/core/error.hpp"

namespace hnav::directions {
namespace {

enum class SlotKind : std::uint8_t {
  kOutStreet, kAlongStreet, kStartStreet, kCrossStreet, kDestinationStreet, kAnchorLandmark, kDestinationLandmark,
  kPassing, kHeading,
  kCounter, kNext, kMetric, kTimes, kCategoryOut, kCrossCategory, kStartCardinal, kTurnCardinal, kTurn,
  kStraightEnd, kGoal, kLength, kSidePick,
  kFollowPath,  // "follow the path": a footway mention with an "along" cue ("follow / stay on / along the path")
  kStartOn  // the street a cardinal start stands on ("Start on X, heading north."): said or not, never missing
};

struct Slot {
  SlotKind kind;
  int id = -1;          // street / landmark
  int value = 0;        // counter n, cardinal, category, side
  int detail = 0;       // counter kind (1 intersections, 2 side streets, 3 ways counted), turn degree class
  double metres = 0.0;  // metric / length
  bool informative = true;  // costs unsupported_penalty when the text does not mention it
};

std::vector<Slot> slotsOf(const InstructionMdp& mdp, const Instruction& in) {
  std::vector<Slot> s;
  const bool goal = in.to + 1 == mdp.numStates();
  const auto& pts = mdp.route().points;
  if (in.name_out && in.out_street >= 0) s.push_back({SlotKind::kOutStreet, in.out_street});
  if (in.name_along && in.along_street >= 0) s.push_back({SlotKind::kAlongStreet, in.along_street});
  if (in.start_frame == StartFrame::kStreet) s.push_back({SlotKind::kStartStreet, in.start_street});
  if (in.follow_path) s.push_back({SlotKind::kFollowPath, -1, static_cast<int>(StreetCategory::kFootway)});
  if (in.start_frame == StartFrame::kLandmark) s.push_back({SlotKind::kHeading, in.start_landmark});
  if (in.start_frame == StartFrame::kCardinal) {
    s.push_back({SlotKind::kStartCardinal, -1, in.start_cardinal});
    if (pts[0].street_out >= 0) s.push_back({SlotKind::kStartOn, pts[0].street_out, 0, 0, 0.0, false});
  }
  if (in.heading_landmark >= 0) s.push_back({SlotKind::kHeading, in.heading_landmark});
  if (in.passing_landmark >= 0) s.push_back({SlotKind::kPassing, in.passing_landmark, in.passing_side});
  switch (in.anchor) {
    case Anchor::kCrossStreet: s.push_back({SlotKind::kCrossStreet, in.anchor_street}); break;
    case Anchor::kLandmark: s.push_back({SlotKind::kAnchorLandmark, in.anchor_landmark}); break;
    case Anchor::kDestination:
      if (in.anchor_street >= 0) s.push_back({SlotKind::kDestinationStreet, in.anchor_street});
      else s.push_back({SlotKind::kDestinationLandmark, in.anchor_landmark});
      break;
    case Anchor::kCounter: s.push_back({SlotKind::kCounter, -1, in.counter, 1}); break;
    case Anchor::kSideCounter: s.push_back({SlotKind::kCounter, -1, in.counter, 2}); break;
    case Anchor::kMetric: s.push_back({SlotKind::kMetric, -1, 0, 0, in.metric_m}); break;
    case Anchor::kTimes: s.push_back({SlotKind::kTimes, -1, in.counter}); break;
    case Anchor::kCrossCategory: s.push_back({SlotKind::kCrossCategory, -1, static_cast<int>(in.anchor_category)}); break;
    case Anchor::kNext: s.push_back({SlotKind::kNext, -1, 1, 0, 0.0, false}); break;
    case Anchor::kGoal: break;
  }
  // "The second way from the left" counts too: a text that does not count ways does not support it; no mention
  // supports "the sharpest turning" (the texts do not say it), so a text naming the way grounds on the name.
  if (in.ordinal != 0) s.push_back({SlotKind::kCounter, -1, std::abs(in.ordinal), 3});
  if (in.side_pick != 0) s.push_back({SlotKind::kSidePick, -1, in.side_pick});
  if (in.category_out) s.push_back({SlotKind::kCategoryOut, -1, static_cast<int>(in.out_category)});
  if (in.turn_frame == TurnFrame::kCardinal) s.push_back({SlotKind::kTurnCardinal, -1, in.cardinal});
  if (!goal && in.turn != TurnDirection::kStraight) {
    const int t = static_cast<int>(in.turn);
    const int degree = (t == 1 || t == 4) ? 1 : (t == 3 || t == 6) ? 2 : 0;
    s.push_back({SlotKind::kTurn, -1, isLeft(in.turn) ? 1 : -1, degree, 0.0, in.turn_frame != TurnFrame::kCardinal});
  }
  if (in.isDoubleTurn()) {  // the second turn of "turn right and then immediately left"
    const int t = static_cast<int>(in.then_turn);
    const int degree = (t == 1 || t == 4) ? 1 : (t == 3 || t == 6) ? 2 : 0;
    s.push_back({SlotKind::kTurn, -1, isLeft(in.then_turn) ? 1 : -1, degree, 0.0, true});
  }
  if (!goal && in.turn == TurnDirection::kStraight) s.push_back({SlotKind::kStraightEnd, -1, 0, 0, 0.0, false});
  if (goal) s.push_back({SlotKind::kGoal, -1, 0, 0, 0.0, false});
  s.push_back({SlotKind::kLength, -1, 0, 0, pts[in.to].along_m - pts[in.from].along_m, false});
  return s;
}

// How well a role cue fits a slot (1 = the cue says exactly this).
double roleFit(NameRole role, SlotKind slot) {
  if (role == NameRole::kAny) return 0.8;
  switch (slot) {
    case SlotKind::kOutStreet: return role == NameRole::kOnto ? 1.0 : role == NameRole::kAt ? 0.55 : 0.5;
    case SlotKind::kAlongStreet: return role == NameRole::kAlong ? 1.0 : role == NameRole::kStart ? 0.8 : 0.5;
    case SlotKind::kStartStreet: return role == NameRole::kStart || role == NameRole::kAlong ? 1.0 : 0.6;
    case SlotKind::kStartOn: return role == NameRole::kStart ? 1.0 : 0.0;
    case SlotKind::kCrossStreet: return role == NameRole::kAt ? 1.0 : 0.5;
    case SlotKind::kDestinationStreet:
      return role == NameRole::kTo ? 1.0 : role == NameRole::kAt ? 0.8 : role == NameRole::kOnto ? 0.7 : 0.55;
    case SlotKind::kAnchorLandmark: return role == NameRole::kAt ? 1.0 : role == NameRole::kTo ? 0.6 : 0.5;
    case SlotKind::kDestinationLandmark: return role == NameRole::kTo ? 1.0 : role == NameRole::kAt ? 0.6 : 0.55;
    case SlotKind::kPassing: return role == NameRole::kPast ? 1.0 : 0.5;
    case SlotKind::kHeading: return role == NameRole::kTowards ? 1.0 : role == NameRole::kTo ? 0.6 : 0.5;
    default: return 0.0;
  }
}

bool isStreetSlot(SlotKind k) {
  return k == SlotKind::kOutStreet || k == SlotKind::kAlongStreet || k == SlotKind::kStartStreet ||
         k == SlotKind::kStartOn || k == SlotKind::kCrossStreet || k == SlotKind::kDestinationStreet;
}
bool isLandmarkSlot(SlotKind k) {
  return k == SlotKind::kAnchorLandmark || k == SlotKind::kDestinationLandmark || k == SlotKind::kPassing ||
         k == SlotKind::kHeading;
}
int cardinalGap(int a, int b) {
  const int d = std::abs(a - b) % 8;
  return std::min(d, 8 - d);
}

// Support of mention m for slot s in [0, 1.25] (0 = unrelated).
double support(const Mention& m, const Slot& s, const Instruction& in) {
  switch (m.kind) {
    case MentionKind::kName: {
      if (!isStreetSlot(s.kind) && !isLandmarkSlot(s.kind)) return 0.0;
      double best = 0.0;
      for (const NameCandidate& c : m.candidates) {
        if (c.id == s.id && c.landmark == isLandmarkSlot(s.kind)) best = std::max(best, 1.25 * roleFit(m.role, s.kind) * c.quality);
      }
      return best;
    }
    case MentionKind::kTurn:
      if (s.kind != SlotKind::kTurn || s.value != m.side) return 0.0;
      return m.degree == 0 ? 1.0 : m.degree == s.detail ? 1.1 : 0.8;
    case MentionKind::kSide:
      if (s.kind == SlotKind::kPassing && in.passing_side == m.side) return 0.6;
      if (s.kind == SlotKind::kTurn && s.value == m.side && in.turn_frame == TurnFrame::kCounter) return 0.8;
      return 0.0;
    case MentionKind::kStraight: return s.kind == SlotKind::kStraightEnd ? 0.4 : 0.0;
    case MentionKind::kCounter:
      if (s.kind == SlotKind::kCounter && s.value == m.count) return m.count_kind == 0 || m.count_kind == s.detail ? 1.1 : 0.75;
      if (s.kind == SlotKind::kNext && m.count == 1) return m.count_kind == 2 ? 0.6 : 0.9;
      return 0.0;
    case MentionKind::kTimes: return s.kind == SlotKind::kTimes && s.value == m.count ? 1.1 : 0.0;
    case MentionKind::kDistance: {
      // Graded: the said distance itself fits best, one tolerance off half as well, two not at all.
      const double rel = std::abs(s.metres - m.metres) / m.metres;
      // How much further the goal is: the length of the closing instruction (Anchor::kGoal), said; a distance
      // anchor fits it no better than any stretch's length does.
      // Said rounded (to 50 m below 300 m, 100 m above), so off by up to half a step besides the speaker's slack.
      if (m.to_goal && s.kind == SlotKind::kLength && in.anchor == Anchor::kGoal) {
        const double slack = (m.metres < 300.0 ? 25.0 : 50.0) + m.tolerance * m.metres;
        return std::max(0.0, 1.25 * (1.0 - std::abs(s.metres - m.metres) / (2.0 * slack)));
      }
      if (m.to_goal && s.kind == SlotKind::kMetric) return std::max(0.0, 0.6 * (1.0 - rel / (2.0 * m.tolerance + 0.2)));
      if (s.kind == SlotKind::kMetric) return std::max(0.0, 1.25 * (1.0 - rel / (2.0 * m.tolerance)));
      if (s.kind == SlotKind::kLength) return std::max(0.0, 0.6 * (1.0 - rel / (2.0 * m.tolerance + 0.2)));
      return 0.0;
    }
    case MentionKind::kCardinal:
      if (s.kind != SlotKind::kStartCardinal && s.kind != SlotKind::kTurnCardinal) return 0.0;
      return cardinalGap(s.value, m.cardinal) == 0 ? 1.1 : cardinalGap(s.value, m.cardinal) == 1 ? 0.5 : 0.0;
    case MentionKind::kCategory:
    {
      if (s.kind == SlotKind::kFollowPath) {
        if (m.category != StreetCategory::kFootway) return 0.0;
        return m.role == NameRole::kAlong ? 1.1 : m.role == NameRole::kAny ? 0.7 : 0.4;
      }
      if (s.kind != SlotKind::kCategoryOut && s.kind != SlotKind::kCrossCategory) return 0.0;
      const NameRole fits = s.kind == SlotKind::kCategoryOut ? NameRole::kOnto : NameRole::kAt;
      const double role = m.role == fits ? 1.0 : m.role == NameRole::kAny ? 0.9 : 0.6;
      return role * (s.value == static_cast<int>(m.category) ? 1.0 : std::abs(s.value - static_cast<int>(m.category)) == 1 ? 0.6 : 0.0);
    }
    case MentionKind::kGoal: return s.kind == SlotKind::kGoal ? 0.8 : 0.0;
  }
  return 0.0;
}

// Whether an unused mention contradicts the action (rather than merely being unused).
bool contradicts(const Mention& m, const std::vector<Slot>& slots) {
  for (const Slot& s : slots) {
    switch (m.kind) {
      case MentionKind::kTurn:
        if (s.kind == SlotKind::kTurn && s.value != m.side) return true;
        if (s.kind == SlotKind::kStraightEnd || s.kind == SlotKind::kGoal) return true;
        break;
      case MentionKind::kCounter:
        if (s.kind == SlotKind::kCounter && s.value != m.count) return true;
        break;
      case MentionKind::kTimes:
        if (s.kind == SlotKind::kTimes && s.value != m.count) return true;
        break;
      case MentionKind::kCardinal:
        if ((s.kind == SlotKind::kStartCardinal || s.kind == SlotKind::kTurnCardinal) && cardinalGap(s.value, m.cardinal) > 1) return true;
        break;
      case MentionKind::kDistance:
        if (s.kind == SlotKind::kMetric && std::abs(s.metres - m.metres) > 2 * m.tolerance * m.metres) return true;
        break;
      default: break;
    }
  }
  return false;
}

// Weight of an unused mention relative to unmatched_penalty.
double unusedWeight(const Mention& m) {
  switch (m.kind) {
    case MentionKind::kName: return m.candidates.empty() ? 0.4 : 1.0;
    case MentionKind::kSide: return 0.3;
    case MentionKind::kStraight: return 0.5;
    case MentionKind::kGoal: return 0.5;
    case MentionKind::kCategory: return 0.7;
    case MentionKind::kDistance: return 0.8;
    default: return 1.0;
  }
}

struct GroupScore {
  double score = 0.0;
  int mentions = 0, matched = 0, slots = 0, supported = 0, contradictions = 0;
};

class Aligner {
 public:
  Aligner(const InstructionMdp& mdp, const TextAnalysis& analysis, const GroundingOptions& o)
      : mdp_(mdp), analysis_(analysis), o_(o) {
    slots_.reserve(mdp.numActions());
    for (const MdpAction& a : mdp.actions()) slots_.push_back(slotsOf(mdp, a.instruction));
    by_segment_.resize(analysis.segments.size());
    for (std::size_t k = 0; k < analysis.mentions.size(); ++k) by_segment_[analysis.mentions[k].segment].push_back(static_cast<int>(k));
  }

  GroupScore score(int action, int seg_begin, int seg_end) const {
    const std::vector<Slot>& slots = slots_[action];
    const Instruction& in = mdp_.actions()[action].instruction;
    std::vector<int> mentions;
    for (int g = seg_begin; g < seg_end; ++g) mentions.insert(mentions.end(), by_segment_[g].begin(), by_segment_[g].end());
    GroupScore out;
    bool has_turn = false;
    for (const int m : mentions) has_turn = has_turn || analysis_.mentions[m].kind == MentionKind::kTurn;
    // The first clause saying how the instruction ends (a turn, count, distance, arrival, "at"/"onto" name).
    int first_core = seg_end;
    for (const int mi : mentions) {
      const Mention& m = analysis_.mentions[mi];
      const bool core = m.kind == MentionKind::kTurn || m.kind == MentionKind::kCounter || m.kind == MentionKind::kDistance ||
                        m.kind == MentionKind::kGoal || m.kind == MentionKind::kTimes ||
                        (m.kind == MentionKind::kName && (m.role == NameRole::kAt || m.role == NameRole::kOnto));
      if (core) first_core = std::min(first_core, m.segment);
    }
    struct Pair {
      double value;
      int mention, slot;
    };
    std::vector<Pair> pairs;
    for (std::size_t mi = 0; mi < mentions.size(); ++mi) {
      for (std::size_t si = 0; si < slots.size(); ++si) {
        const Mention& m = analysis_.mentions[mentions[mi]];
        double v = support(m, slots[si], in);
        // What opens an instruction ("Follow X.", "Head towards Y.") comes before where it ends and turns.
        const SlotKind k = slots[si].kind;
        if (m.segment > first_core && (k == SlotKind::kAlongStreet || k == SlotKind::kStartStreet || k == SlotKind::kFollowPath ||
                                       k == SlotKind::kHeading || k == SlotKind::kStartCardinal)) {
          v *= 0.85;
        }
        if (v > 0.0) pairs.push_back({v, static_cast<int>(mi), static_cast<int>(si)});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.value > b.value; });
    std::vector<char> mention_used(mentions.size(), 0), slot_used(slots.size(), 0), explained(mentions.size(), 0);
    for (const Pair& p : pairs) {
      if (mention_used[p.mention] == 0 && slot_used[p.slot] == 0) {
        mention_used[p.mention] = slot_used[p.slot] = 1;
        out.score += o_.match_weight * p.value;
      } else if (mention_used[p.mention] == 0) {
        explained[p.mention] = 1;  // says again what a slot already got
      }
    }
    for (std::size_t mi = 0; mi < mentions.size(); ++mi) {
      const Mention& m = analysis_.mentions[mentions[mi]];
      ++out.mentions;
      if (mention_used[mi] != 0 || explained[mi] != 0 || (m.kind == MentionKind::kStraight && has_turn)) {
        ++out.matched;
        continue;
      }
      if (contradicts(m, slots)) {
        out.score -= o_.contradiction_penalty;
        ++out.contradictions;
      } else {
        out.score -= o_.unmatched_penalty * unusedWeight(m);
      }
    }
    for (std::size_t si = 0; si < slots.size(); ++si) {
      const Slot& s = slots[si];
      const bool turn = s.kind == SlotKind::kTurn;
      if (!s.informative && !turn) continue;
      ++out.slots;
      if (slot_used[si] != 0) {
        ++out.supported;
      } else {
        out.score -= turn ? o_.silent_turn_penalty : o_.unsupported_penalty;
      }
    }
    out.score -= o_.action_penalty;
    if (seg_begin == seg_end) out.score -= o_.empty_action_penalty;
    if (seg_begin < seg_end && !analysis_.segments[seg_begin].sentence_start) out.score -= o_.mid_sentence_penalty;
    return out;
  }

  double skipCost(int segment) const {
    double c = 0.1;
    for (const int m : by_segment_[segment]) c += o_.unmatched_penalty * unusedWeight(analysis_.mentions[m]);
    return c;
  }

 private:
  const InstructionMdp& mdp_;
  const TextAnalysis& analysis_;
  const GroundingOptions& o_;
  std::vector<std::vector<Slot>> slots_;
  std::vector<std::vector<int>> by_segment_;
};

double f1Confidence(int mentions, int matched, int slots, int supported, int contradictions, int empty, int count) {
  if (mentions == 0) return 0.0;
  const double precision = static_cast<double>(matched) / mentions;
  const double recall = slots > 0 ? static_cast<double>(supported) / slots : 1.0;
  const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
  const double silent = count > 0 ? static_cast<double>(empty) / count : 0.0;
  return f1 * std::max(0.0, 1.0 - 0.15 * contradictions) * (1.0 - 0.5 * silent);
}

}  // namespace

bool GroundingOptions::isValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  for (const double x : {match_weight, unmatched_penalty, contradiction_penalty, unsupported_penalty,
                         silent_turn_penalty, action_penalty, empty_action_penalty, mid_sentence_penalty}) {
    if (!std::isfinite(x) || x < 0.0) return fail("weights and penalties must be finite and >= 0");
  }
  if (max_group < 1 || max_group > 20) return fail("max_group must be in [1, 20]");
  return true;
}

nlohmann::json Grounding::toJson(const InstructionMdp& mdp) const {
  nlohmann::json items = nlohmann::json::array();
  for (const GroundedInstruction& g : instructions) {
    items.push_back({{"action", g.action}, {"instruction", mdp.actions()[g.action].instruction.toJson()},
                     {"text", g.snippet}, {"clauses", {g.segment_begin, g.segment_end}}, {"score", g.score},
                     {"mentions", g.mentions}, {"mentions_matched", g.mentions_matched}, {"slots", g.slots},
                     {"slots_supported", g.slots_supported}, {"contradictions", g.contradictions},
                     {"confidence", g.confidence}});
  }
  return {{"confidence", confidence}, {"score", score}, {"mentions", mentions}, {"mentions_matched", mentions_matched},
          {"slots", slots}, {"slots_supported", slots_supported}, {"contradictions", contradictions},
          {"instructions_without_text", empty_actions}, {"skipped_clauses", skipped_segments}, {"instructions", items}};
}

Grounding groundText(const WalkingMap& map, const InstructionMdp& mdp, std::string_view text,
                     const GroundingOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("grounding options", why);
  const TextAnalysis analysis = analyseText(map, mdp, text);
  const Aligner aligner(mdp, analysis, options);
  const int S = mdp.numStates(), K = static_cast<int>(analysis.segments.size());
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  struct Cell {
    double value = kNone;
    int prev_state = -1, prev_segment = -1, action = -1;  // action −1: a skipped clause
  };
  std::vector<Cell> cells(static_cast<std::size_t>(S) * (K + 1));
  auto at = [&](int s, int k) -> Cell& { return cells[static_cast<std::size_t>(s) * (K + 1) + k]; };
  at(0, 0).value = 0.0;
  for (int k = 0; k <= K; ++k) {
    for (int s = 0; s + 1 < S || (s + 1 == S && k < K); ++s) {
      const Cell& here = at(s, k);
      if (here.value == kNone) continue;
      if (k < K) {
        Cell& next = at(s, k + 1);
        const double v = here.value - aligner.skipCost(k);
        if (v > next.value) next = {v, s, k, -1};
      }
      if (s + 1 == S) continue;
      const auto [begin, end] = mdp.actionsFrom(s);
      for (int a = begin; a < end; ++a) {
        const int to = mdp.actions()[a].instruction.to;
        for (int g = 0; g <= options.max_group && k + g <= K; ++g) {
          const double v = here.value + aligner.score(a, k, k + g).score;
          Cell& next = at(to, k + g);
          if (v > next.value) next = {v, s, k, a};
        }
      }
    }
  }
  Grounding out;
  out.score = at(S - 1, K).value;
  if (out.score == kNone) throw InputError("route", "no valid description of the route exists");
  for (int s = S - 1, k = K; s != 0 || k != 0;) {
    const Cell& c = at(s, k);
    if (c.action < 0) {
      out.skipped_segments.push_back(c.prev_segment);
    } else {
      GroundedInstruction g;
      g.action = c.action;
      g.segment_begin = c.prev_segment, g.segment_end = k;
      out.instructions.push_back(g);
    }
    s = c.prev_state, k = c.prev_segment;
  }
  std::reverse(out.instructions.begin(), out.instructions.end());
  std::reverse(out.skipped_segments.begin(), out.skipped_segments.end());
  for (const int k : out.skipped_segments) out.mentions += aligner.score(0, k, k + 1).mentions;
  for (GroundedInstruction& g : out.instructions) {
    const GroupScore gs = aligner.score(g.action, g.segment_begin, g.segment_end);
    g.score = gs.score;
    g.mentions = gs.mentions, g.mentions_matched = gs.matched, g.slots = gs.slots, g.slots_supported = gs.supported;
    g.contradictions = gs.contradictions;
    const bool empty = g.segment_begin == g.segment_end;
    if (!empty) {
      const std::size_t b = analysis.segments[g.segment_begin].begin, e = analysis.segments[g.segment_end - 1].end;
      g.snippet = std::string(text.substr(b, e - b));
    }
    g.confidence = empty ? 0.0 : f1Confidence(std::max(1, gs.mentions), gs.matched, gs.slots, gs.supported, gs.contradictions, 0, 1);
    out.actions.push_back(g.action);
    out.mentions += gs.mentions, out.mentions_matched += gs.matched, out.slots += gs.slots;
    out.slots_supported += gs.supported, out.contradictions += gs.contradictions;
    out.empty_actions += empty ? 1 : 0;
  }
  out.confidence = f1Confidence(out.mentions, out.mentions_matched, out.slots, out.slots_supported, out.contradictions,
                                out.empty_actions, static_cast<int>(out.instructions.size()));
  return out;
}

}  // namespace hnav::directions
