#include "hnav/directions/describe.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav::directions {
namespace {

// Weights over the base features only (no context-dependent copies).
DirectionsModel baseModel(const std::string& name, const std::vector<std::pair<int, double>>& weights) {
  DirectionsModel m;
  m.name = name;
  m.weights.assign(m.space.size(), 0.0);
  for (const auto& [k, w] : weights) m.weights[k] = w;
  return m;
}

// Adds instructions | is_turn: an instruction that ends without a turn costs `straight`, one with a turn `turn`.
DirectionsModel withTurnContext(DirectionsModel m, double straight, double turn) {
  m.space.pairs = {{feature::kInstructions, static_cast<int>(Context::kIsTurn)}};
  m.weights.resize(m.space.size(), 0.0);
  m.weights[feature::kCount + 0] = straight;
  m.weights[feature::kCount + 1] = turn;
  return m;
}

}  // namespace

nlohmann::json DirectionsModel::toJson() const {
  return {{"format", "hnav-directions-model"}, {"version", 1}, {"name", name}, {"features", space.names()},
          {"context_features", space.toJson()}, {"weights", weights}};
}

namespace {

// Largest |θ_k| a model file may hold: learned weights are O(10); beyond this exp() of a reward overflows.
constexpr double kMaxWeight = 1e6;

}  // namespace

DirectionsModel DirectionsModel::fromJson(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object() || !json.contains("weights") || !json["weights"].is_array()) {
    throw InputError(source, "a directions model needs a 'weights' array");
  }
  DirectionsModel m;
  if (json.contains("name") && json["name"].is_string()) m.name = json["name"];
  if (json.contains("context_features")) m.space = FeatureSpace::fromJson(json["context_features"], source);
  for (const auto& w : json["weights"]) {
    if (!w.is_number() || !(std::abs(w.get<double>()) <= kMaxWeight)) {
      throw InputError(source, "weights must be finite numbers within ±1e6");
    }
    m.weights.push_back(w.get<double>());
  }
  if (static_cast<int>(m.weights.size()) != m.space.size()) {
    throw InputError(source, "expected " + std::to_string(m.space.size()) + " weights for its features, found " +
                                 std::to_string(m.weights.size()));
  }
  if (json.contains("features")) {
    const std::vector<std::string> names = m.space.names();
    if (!json["features"].is_array() || json["features"].size() != names.size()) {
      throw InputError(source, "'features' does not match the feature set");
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (!json["features"][k].is_string() || json["features"][k].get<std::string>() != names[k]) {
        throw InputError(source, "feature " + std::to_string(k) + " should be '" + names[k] + "'");
      }
    }
  }
  return m;
}

DirectionsModel DirectionsModel::load(const std::filesystem::path& path) { return fromJson(readJsonFile(path), path.string()); }

void DirectionsModel::save(const std::filesystem::path& path) const { writeJsonAtomic(path, toJson()); }

DirectionsModel DirectionsModel::turnByTurnBaseline() {
  using namespace feature;
  // What web services never say gets −100 (excluded); among the rest, few instructions with distances,
  // egocentric turns and street names.
  // One instruction per turn: instructions that end without a turn cost extra (instructions | is_turn).
  DirectionsModel m = baseModel("turn-by-turn",
                   {{kInstructions, -1.0}, {kAnchorMetric, 3.0}, {kAnchorNext, 1.0}, {kAnchorGoal, 2.0},
                    {kStreetNameRefs, 1.5}, {kTurnEgocentric, 2.0}, {kStartCardinal, 4.0}, {kStartStreet, 2.0},
                    {kTurnCardinal, -100.0}, {kLandmarkRefs, -100.0}, {kHeadTowardsRefs, -100.0}, {kAnchorLandmark, -100.0},
                    {kDestinationLevel, -100.0}, {kAnchorCounter, -4.0}, {kAnchorSideCounter, -4.0},
                    {kAnchorCrossStreet, -1.0}, {kStreetCategoryRefs, -100.0}, {kAnchorCrossCategory, -100.0},
                    {kAnchorTimes, -100.0}});
  return withTurnContext(m, -6.0, 2.0);
}

DirectionsModel DirectionsModel::landmarkTeacher() {
  using namespace feature;
  return withTurnContext(baseModel("landmark-teacher",
                   {{kInstructions, -3.0}, {kLandmarkRefs, 1.2}, {kLandmarkSaliency, 1.5}, {kLandmarkDistance, -0.6},
                    {kAnchorLandmark, 1.0}, {kHeadTowardsRefs, 0.5}, {kStartLandmark, 1.5}, {kStreetNameRefs, -1.0},
                    {kAnchorMetric, -1.5}, {kChunked, 0.5}, {kAnchorCounter, 0.3}, {kTurnCardinal, -2.0},
                    {kStartCardinal, -0.5}, {kSlots5Plus, -1.0}, {kStreetCategoryRefs, -0.5}}),
                         -3.0, 0.5);
}

DirectionsModel DirectionsModel::streetTeacher() {
  using namespace feature;
  return withTurnContext(baseModel("street-teacher",
                   {{kInstructions, -2.0}, {kStreetNameRefs, 1.2}, {kStreetNameSaliency, 0.8}, {kAnchorMetric, 1.0},
                    {kAnchorCrossStreet, 1.0}, {kLandmarkRefs, -1.5}, {kTurnByTurn, 0.6}, {kStartStreet, 1.0},
                    {kStartCardinal, 0.8}, {kTurnCardinal, -1.5}, {kAnchorTimes, -1.0}, {kDestinationLevel, -2.0},
                    {kSlots5Plus, -0.8}}),
                         -3.0, 1.0);
}

std::string Description::text() const {
  std::string out;
  for (const std::string& s : sentences) out += (out.empty() ? "" : " ") + s;
  return out;
}

nlohmann::json Description::toJson(const InstructionMdp& mdp) const {
  nlohmann::json items = nlohmann::json::array();
  const std::vector<std::string> names = FeatureSpace{}.names();
  for (std::size_t k = 0; k < actions.size(); ++k) {
    nlohmann::json features = nlohmann::json::object();
    for (const auto& [f, v] : mdp.baseFeatures(actions[k])) features[names[f]] = v;
    items.push_back({{"text", k < sentences.size() ? sentences[k] : ""},
                     {"action", actions[k]},
                     {"instruction", instructions[k].toJson()},
                     {"features", features}});
  }
  return {{"text", text()}, {"log_likelihood", log_likelihood}, {"instructions", items}};
}

namespace {

// "Go straight on at the next intersection" repeated: a plain straight-on instruction to the next decision point.
bool plainStraight(const Instruction& in) {
  return in.anchor == Anchor::kNext && in.turn == TurnDirection::kStraight && in.turn_frame == TurnFrame::kEgocentric &&
         !in.name_out && !in.category_out && in.passing_landmark < 0 && in.heading_landmark < 0 &&
         in.start_frame == StartFrame::kNone;
}

}  // namespace

namespace {

// "Turn left at the next corner": a plain turn at the next decision point, nothing else said.
bool plainNextTurn(const Instruction& in) {
  return in.anchor == Anchor::kNext && in.turn != TurnDirection::kStraight && in.turn_frame == TurnFrame::kEgocentric &&
         in.passing_landmark < 0 && in.heading_landmark < 0 && in.start_frame == StartFrame::kNone && !in.follow_path;
}

// The MDP's counted instruction from `first`'s start that ends as `last` does (its end, turn and naming), or -1:
// "Go straight on at the next intersection. Turn left at the next corner." → "Turn left at the second intersection."
int countedTwin(const InstructionMdp& mdp, const Instruction& first, const Instruction& last) {
  const auto [begin, stop] = mdp.actionsFrom(first.from);
  for (int a = begin; a < stop; ++a) {
    const Instruction& in = mdp.actions()[a].instruction;
    if (in.to == last.to && in.anchor == Anchor::kCounter && in.turn == last.turn && in.turn_frame == last.turn_frame &&
        in.then_turn == last.then_turn && in.side_pick == last.side_pick && in.ordinal == last.ordinal &&
        in.name_out == last.name_out && (!in.name_out || in.out_street == last.out_street) &&
        in.category_out == last.category_out && in.name_along == first.name_along && !in.follow_path &&
        in.passing_landmark < 0 && in.heading_landmark < 0) {
      return a;
    }
  }
  return -1;
}

}  // namespace

std::vector<int> mergeRepeatedStraights(const InstructionMdp& mdp, std::vector<int> actions) {
  auto instruction = [&](std::size_t k) -> const Instruction& { return mdp.actions()[actions[k]].instruction; };
  std::vector<int> out;
  for (std::size_t k = 0; k < actions.size();) {
    std::size_t end = k;
    while (end < actions.size() && plainStraight(instruction(end))) ++end;
    // Straight on, then a turn at the next junction: one counted turn where the MDP has it.
    if (end > k && end < actions.size() && plainNextTurn(instruction(end))) {
      if (const int a = countedTwin(mdp, instruction(k), instruction(end)); a >= 0) {
        out.push_back(a);
        k = end + 1;
        continue;
      }
    }
    // The longest run from k that one counted instruction covers ("Go straight on through three intersections").
    int merged = -1;
    std::size_t merged_end = k;
    for (std::size_t e = end; e >= k + 2 && merged < 0; --e) {
      const Instruction& first = instruction(k);
      const int to = instruction(e - 1).to;
      const auto [begin, stop] = mdp.actionsFrom(first.from);
      for (int a = begin; a < stop && merged < 0; ++a) {
        const Instruction& in = mdp.actions()[a].instruction;
        if (in.to == to && in.anchor == Anchor::kCounter && in.turn == TurnDirection::kStraight &&
            in.turn_frame == TurnFrame::kEgocentric && in.name_along == first.name_along && !in.name_out &&
            !in.category_out && in.passing_landmark < 0 && in.heading_landmark < 0) {
          merged = a, merged_end = e;
        }
      }
    }
    if (merged >= 0) {
      out.push_back(merged);
      k = merged_end;
    } else {
      out.push_back(actions[k]);
      ++k;
    }
  }
  return out;
}

namespace {

// Whether `a` says what `b` says up to its decision point: the start, lead parts, anchor and the turn there.
bool sameUpToTheTurn(const Instruction& a, const Instruction& b) {
  return a.from == b.from && a.anchor == b.anchor && a.counter == b.counter && a.metric_m == b.metric_m &&
         a.anchor_landmark == b.anchor_landmark && a.anchor_street == b.anchor_street &&
         (a.anchor != Anchor::kCrossCategory || a.anchor_category == b.anchor_category) && a.turn == b.turn &&
         a.turn_frame == b.turn_frame && a.side_pick == b.side_pick && a.ordinal == b.ordinal &&
         a.start_frame == b.start_frame && a.start_cardinal == b.start_cardinal && a.start_landmark == b.start_landmark &&
         a.start_street == b.start_street && a.start_side == b.start_side &&
         a.start_cue_street == b.start_cue_street && a.name_along == b.name_along && a.follow_path == b.follow_path &&
         a.passing_landmark == b.passing_landmark && a.heading_landmark == b.heading_landmark;
}

}  // namespace

std::vector<int> mergeJogs(const InstructionMdp& mdp, std::vector<int> actions) {
  auto instruction = [&](int a) -> const Instruction& { return mdp.actions()[a].instruction; };
  std::vector<int> out;
  for (std::size_t k = 0; k < actions.size(); ++k) {
    if (k + 1 < actions.size()) {
      const Instruction& first = instruction(actions[k]);
      const Instruction& second = instruction(actions[k + 1]);
      // The second turn, whatever anchor its sentence found it by (the next junction, a street or category
      // there, "the next right", a few metres), is the MDP's double turn's to say when it is a plain egocentric
      // turn with nothing else to tell (no branch pick, street to follow, path, landmark passed). Not a turn at a
      // landmark: the double turn has no anchor at its second turn, so merging would drop the landmark a person
      // names at a zigzag ("… then walk up to the bar and turn left there").
      const bool jog_second = second.turn_frame == TurnFrame::kEgocentric && second.turn != TurnDirection::kStraight &&
                              !second.isDoubleTurn() && second.side_pick == 0 && second.ordinal == 0 &&
                              !second.name_along && !second.follow_path && second.passing_landmark < 0 &&
                              second.heading_landmark < 0 && second.anchor_landmark < 0;
      int merged = -1;
      int merged_cost = 3;
      if (jog_second && !first.isDoubleTurn() && first.turn != TurnDirection::kStraight) {
        const auto [begin, stop] = mdp.actionsFrom(first.from);
        for (int a = begin; a < stop && merged_cost > 0; ++a) {
          const Instruction& in = instruction(a);
          if (in.to != second.to || in.anchorPoint() != first.to || in.then_turn != second.turn ||
              !sameUpToTheTurn(in, first)) {
            continue;
          }
          // Best the one naming the street the second sentence named (or none where it named none); else one that
          // names it where the sentence did not, else one without the name ("onto the footpath" goes unsaid).
          const bool same_name = in.name_out == second.name_out && (!in.name_out || in.out_street == second.out_street);
          const int cost = same_name && in.category_out == second.category_out ? 0 : same_name ? 1 : in.name_out ? 1 : 2;
          if (cost < merged_cost) merged = a, merged_cost = cost;
        }
      }
      if (merged >= 0) {
        out.push_back(merged);
        ++k;
        continue;
      }
    }
    out.push_back(actions[k]);
  }
  return out;
}

namespace {

// The landmarks an instruction names, in any role (turn anchor, destination, passed, headed for, at the start).
std::array<int, 4> landmarksOf(const Instruction& in) {
  return {in.anchor_landmark, in.passing_landmark, in.heading_landmark, in.start_landmark};
}

// The same landmark, or two with the same name ("the pharmacy … the pharmacy"), in both instructions.
bool shareLandmark(const WalkingMap& map, const Instruction& a, const Instruction& b) {
  for (const int x : landmarksOf(a)) {
    if (x < 0) continue;
    for (const int y : landmarksOf(b)) {
      if (y >= 0 && (x == y || map.landmarks()[x].name == map.landmarks()[y].name)) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<int> avoidRepeatedLandmarks(const WalkingMap& map, const InstructionMdp& mdp, const FeatureMdp& fm,
                                        std::span<const double> theta, std::vector<int> actions, int* unresolved) {
  auto instruction = [&](int a) -> const Instruction& { return mdp.actions()[a].instruction; };
  // No landmark in common with the neighbours of position k (other than `skip`, the one being replaced).
  auto fits = [&](const Instruction& c, std::size_t k, std::size_t skip_to) {
    if (k > 0 && shareLandmark(map, c, instruction(actions[k - 1]))) return false;
    return skip_to + 1 >= actions.size() || !shareLandmark(map, c, instruction(actions[skip_to + 1]));
  };
  // The model's most likely action from `from` to `to` that fits between positions k − 1 and skip_to + 1: all
  // candidates end in the same state, so π(a | s) ∝ exp(θᵀ f(a)).
  auto best = [&](int from, int to, std::size_t k, std::size_t skip_to) {
    int chosen = -1;
    double top = -std::numeric_limits<double>::infinity();
    const auto [begin, end] = mdp.actionsFrom(from);
    for (int a = begin; a < end; ++a) {
      const Instruction& c = instruction(a);
      if (c.to != to || !fits(c, k, skip_to)) continue;
      const double r = fm.reward(a, theta);
      if (r > top) top = r, chosen = a;
    }
    return chosen;
  };
  int left = 0;
  for (std::size_t k = 1; k < actions.size(); ++k) {
    if (!shareLandmark(map, instruction(actions[k - 1]), instruction(actions[k]))) continue;
    // Say the landmark once: the later instruction without it, else the earlier one, else one over both stretches.
    const Instruction& later = instruction(actions[k]);
    const Instruction& earlier = instruction(actions[k - 1]);
    if (const int a = best(later.from, later.to, k, k); a >= 0) {
      actions[k] = a;
    } else if (const int b = best(earlier.from, earlier.to, k - 1, k - 1); b >= 0 && !shareLandmark(map, instruction(b), later)) {
      actions[k - 1] = b;
    } else if (const int c = best(earlier.from, later.to, k - 1, k); c >= 0) {
      actions[k - 1] = c;
      actions.erase(actions.begin() + static_cast<std::ptrdiff_t>(k));
      --k;
    } else {
      ++left;
    }
  }
  if (unresolved != nullptr) *unresolved = left;
  return actions;
}

Description describeRoute(const WalkingMap& map, const InstructionMdp& mdp, const DirectionsModel& model,
                          DescribeMode mode, std::uint64_t seed, bool filter_repeats) {
  if (static_cast<int>(model.weights.size()) != model.space.size()) {
    throw InputError("model", "weights do not match the model's features");
  }
  const FeatureMdp fm = model.space.featureMdp(mdp);
  const Visitation v = computeVisitation(fm, model.weights);
  Description d;
  std::mt19937_64 rng(seed);
  d.actions = mode == DescribeMode::kSample ? sampleTrajectory(fm, v, rng) : mostLikelyTrajectory(fm, model.weights);
  d.drawn_actions = d.actions;
  if (mode == DescribeMode::kSample && filter_repeats) {
    d.actions = mergeJogs(mdp, mergeRepeatedStraights(mdp, std::move(d.actions)));
    d.actions = mergeStraightRuns(mdp, fm, model.weights, std::move(d.actions));
  }
  if (filter_repeats) {
    d.actions = avoidRepeatedLandmarks(map, mdp, fm, model.weights, std::move(d.actions));
    d.actions = avoidRepeatedStreetNames(map, mdp, std::move(d.actions));
  }
  d.log_likelihood = logLikelihood(fm, v, model.weights, d.actions);
  for (const int a : d.actions) d.instructions.push_back(mdp.actions()[a].instruction);
  // A compass start said by a street or landmark cue where one exists (the action and its features stay).
  // The cues are those the MDP's recipient can execute (its sight distances, sidewalks).
  if (filter_repeats) giveStartByCue(map, mdp.route(), d.instructions, mdp.options().recipient);
  // Each model phrases with its own template draws (FNV-1a of its name), so two styles that pick the same
  // instructions still read as two authors; and each route with its own (of its start and goal), so that two
  // models whose draws coincide on one short route do not coincide on every route of that shape.
  std::uint64_t hash = 1469598103934665603ULL;
  auto mix = [&](std::uint64_t byte) { hash = (hash ^ byte) * 1099511628211ULL; };
  for (const char c : model.name) mix(static_cast<unsigned char>(c));
  const Route& route = mdp.route();
  for (const double x : {route.start.x(), route.start.y(), route.goal.x(), route.goal.y()}) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    for (int b = 0; b < 64; b += 8) mix((bits >> b) & 0xffU);
  }
  renderDescription(map, route, d, seed ^ 0x9e3779b97f4a7c15ULL ^ hash, mdp.options().recipient);
  return d;
}

}  // namespace hnav::directions
