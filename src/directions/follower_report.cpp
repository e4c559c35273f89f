// The strict-follower report (follower_report.hpp).

#include "hnav/directions/follower_report.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/strict_follower.hpp"

namespace hnav::directions {

bool FollowerReportOptions::isValid(std::string* why) const {
  if (routes_per_map < 1 || routes_per_map > 100000) {
    if (why != nullptr) *why = "routes_per_map must be a whole number in [1, 100000]";
    return false;
  }
  if (examples < 0 || examples > 1000) {
    if (why != nullptr) *why = "examples must be a whole number in [0, 1000]";
    return false;
  }
  if (texts < 0 || texts > 100000) {
    if (why != nullptr) *why = "texts must be a whole number in [0, 100000]";
    return false;
  }
  if (!checkRange(min_route_m, 0.0, 1e5, "min_route_m", why, true)) return false;
  if (!checkRange(max_route_m, min_route_m, 1e5, "max_route_m", why)) return false;
  if (!checkRange(short_step_m, 0.0, 1e4, "short_step_m", why)) return false;
  return recipient.isValid(why);
}

nlohmann::json ModelFollowStats::toJson() const {
  return {{"model", model},
          {"descriptions", descriptions},
          {"reached", reached},
          {"reached_percent", reachedPercent()},
          {"failures", failures},
          {"landmark_cues", landmark_cues},
          {"landmark_cues_near", landmark_cues_near},
          {"landmark_cues_near_percent", nearCuePercent()},
          {"turn_onto_current", turn_onto_current},
          {"fallback_routes", fallback_routes},
          {"landmark_use", landmark_use.toJson()},
          {"landmark_use_sampled", landmark_use_sampled.toJson()},
          {"starts", starts},
          {"instructions", instructions},
          {"short_steps", short_steps},
          {"text_rules", text_rules.toJson()},
          {"examples", examples},
          {"texts", texts}};
}

nlohmann::json FollowerReport::toJson() const {
  nlohmann::json m = nlohmann::json::array();
  for (const ModelFollowStats& s : models) m.push_back(s.toJson());
  return {{"maps", maps},
          {"routes", routes},
          {"mean_route_m", mean_route_m},
          {"models", m},
          {"duplicate_pairs", duplicate_pairs},
          {"same_instruction_pairs", same_instruction_pairs},
          {"compared_pairs", compared_pairs},
          {"duplicate_examples", duplicate_examples},
          {"seconds", seconds}};
}

int countTurnsOntoCurrentStreet(const WalkingMap& map, const Route& route, const Description& description) {
  int n = 0;
  const int goal = static_cast<int>(route.points.size()) - 1;
  for (std::size_t k = 0; k < description.instructions.size() && k < description.sentences.size(); ++k) {
    const Instruction& in = description.instructions[k];
    if (in.to <= 0 || in.to >= goal) continue;
    const int current = route.points[in.to].street_in;
    if (current < 0) continue;
    const std::string& name = map.streets()[current].name;
    const std::string& s = description.sentences[k];
    for (const char* prep : {"onto ", "into ", "on to "}) {
      if (s.find(prep + name) != std::string::npos) {
        ++n;
        break;
      }
    }
  }
  return n;
}

namespace {

// Adds one model's description of one route to its figures.
void account(const WalkingMap& map, const std::string& map_name, int route_id, const InstructionMdp& mdp,
             const Description& d, const FollowerReportOptions& o, ModelFollowStats& s) {
  const Route& route = mdp.route();
  const StrictFollowResult r = followStrictly(map, route, d.instructions, o.recipient);
  ++s.descriptions;
  if (r.reached) {
    ++s.reached;
  } else {
    ++s.failures[r.reason];
    if (static_cast<int>(s.examples.size()) < o.examples) {
      s.examples.push_back({{"map", map_name}, {"route", route_id}, {"text", d.text()}, {"follower", r.toJson()}});
    }
  }
  const int goal = static_cast<int>(route.points.size()) - 1;
  for (const Instruction& in : d.instructions) {
    ++s.instructions[map_name];
    if (route.points[in.to].along_m - route.points[in.from].along_m < o.short_step_m) ++s.short_steps[map_name];
  }
  for (const Instruction& in : d.instructions) {
    if (in.anchor_landmark < 0 || in.to == goal) continue;
    if (in.anchor != Anchor::kLandmark && in.anchor != Anchor::kDestination) continue;
    ++s.landmark_cues;
    // A double turn's landmark cues its first turn, one decision point before `to`.
    const double dist =
        (map.landmarks()[in.anchor_landmark].position - route.points[in.anchorPoint()].position).norm();
    if (dist <= o.recipient.landmark_cue_m) ++s.landmark_cues_near;
  }
  s.turn_onto_current += countTurnsOntoCurrentStreet(map, route, d);
  s.text_rules.add(checkTextRules(map, mdp, d, o.recipient.goal_landmark_m, o.recipient.goal_distance_m));
  if (mdp.summary().fallback_actions > 0) ++s.fallback_routes;
  s.landmark_use.add(landmarkUse(map, mdp, d.instructions));
  if (!d.instructions.empty()) {
    const Instruction& first = d.instructions.front();
    static constexpr const char* kSideNames[] = {"landmark ahead", "landmark beside", "landmark beside", "landmark behind",
                                                "landmark ahead to one side", "landmark ahead to one side",
                                                "landmark behind to one side", "landmark behind to one side"};
    const char* start = "none";
    if (first.start_frame == StartFrame::kCardinal) start = "cardinal";
    if (first.start_frame == StartFrame::kLandmark) start = kSideNames[static_cast<int>(first.start_side)];
    if (first.start_frame == StartFrame::kStreet) start = first.start_cue_street >= 0 ? "street towards a street" : "street";
    if (first.start_cue != StartCue::kNone) start = startCueName(first.start_cue).data();
    ++s.starts[start];
  }
}

}  // namespace

FollowerReport runFollowerReport(const std::vector<std::pair<std::string, const WalkingMap*>>& maps,
                                 const std::vector<DirectionsModel>& models, const FollowerReportOptions& options,
                                 Progress* progress) {
  requireValid(options, "follower report");
  Stopwatch watch;
  FollowerReport report;
  for (const DirectionsModel& m : models) {
    ModelFollowStats s;
    s.model = m.name;
    report.models.push_back(std::move(s));
  }
  InstructionMdpOptions mdp_options;
  mdp_options.recipient = options.recipient;
  RouteOptions route_options;  // decision points read sidewalks as the recipient does
  route_options.sidewalk_offset_m = options.recipient.sidewalk_offset_m;
  double total_m = 0.0;
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const auto& [name, map] = maps[k];
    report.maps.push_back(name);
    const std::vector<Route> routes =
        randomRoutes(*map, options.routes_per_map, options.min_route_m, options.max_route_m, options.seed + k,
                     route_options);
    for (std::size_t r = 0; r < routes.size(); ++r) {
      if (progress != nullptr) {
        progress->update((k + static_cast<double>(r) / routes.size()) / maps.size(), "following " + name);
      }
      const InstructionMdp mdp = InstructionMdp::build(*map, routes[r], mdp_options);
      std::vector<std::string> texts;
      std::vector<std::vector<int>> chosen;
      for (std::size_t m = 0; m < models.size(); ++m) {
        const Description d = describeRoute(*map, mdp, models[m], DescribeMode::kSample, options.describe_seed);
        account(*map, name, static_cast<int>(r), mdp, d, options, report.models[m]);
        // The same draw before the repairs: where a repair drops an offered landmark.
        std::vector<Instruction> drawn;
        for (const int a : d.drawn_actions) drawn.push_back(mdp.actions()[a].instruction);
        report.models[m].landmark_use_sampled.add(landmarkUse(*map, mdp, drawn));
        if (static_cast<int>(r) < options.texts) {
          report.models[m].texts.push_back({{"map", name}, {"route", r}, {"length_m", routes[r].length_m},
                                            {"text", d.text()}});
        }
        texts.push_back(d.text());
        chosen.push_back(d.actions);
      }
      for (std::size_t a = 0; a < texts.size(); ++a) {
        for (std::size_t b = a + 1; b < texts.size(); ++b) {
          ++report.compared_pairs;
          if (chosen[a] == chosen[b]) ++report.same_instruction_pairs;
          if (texts[a] != texts[b]) continue;
          ++report.duplicate_pairs;
          if (static_cast<int>(report.duplicate_examples.size()) < options.examples) {
            report.duplicate_examples.push_back(
                {{"map", name}, {"route", r}, {"models", {models[a].name, models[b].name}}, {"text", texts[a]}});
          }
        }
      }
      total_m += routes[r].length_m;
      ++report.routes;
    }
  }
  report.mean_route_m = report.routes > 0 ? total_m / report.routes : 0.0;
  report.seconds = watch.wallSeconds();
  if (progress != nullptr) progress->finish();
  return report;
}

}  // namespace hnav::directions
