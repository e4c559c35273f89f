// `hnav directions bench` and `hnav directions follow`: reward recovery, style adaptation and the strict follower
// over seeded random routes (ch. 2, issue 16).

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "directions_commands.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower_report.hpp"
#include "hnav/directions/street_grid.hpp"

namespace hnav::cli {
namespace {

using namespace hnav::directions;

// The strict-follower table of `follow` and `bench`.
void printFollowerReport(const FollowerReport& report) {
  std::printf("%d routes (mean %.0f m) on %zu maps, strict follower (%.0f s)\n", report.routes, report.mean_route_m,
              report.maps.size(), report.seconds);
  std::printf("%-24s %9s %14s %12s %10s %11s %16s\n", "model", "reached", "cues <= 25 m", "onto same", "fallbacks",
              "text rules", "landmark turns");
  for (const ModelFollowStats& s : report.models) {
    const std::string turns = std::to_string(s.landmark_use.named_offered) + "/" + std::to_string(s.landmark_use.offered);
    std::printf("%-24s %8.1f%% %13.1f%% %12d %10d %11d %16s\n", s.model.c_str(), s.reachedPercent(),
                s.nearCuePercent(), s.turn_onto_current, s.fallback_routes, s.text_rules.total(), turns.c_str());
    for (const auto& [why, n] : s.failures) std::printf("    %4d x %s\n", n, why.c_str());
    for (const auto& [rule, n] : s.text_rules.counts) {
      std::printf("    %4d x text: %s (\"%s\")\n", n, rule.c_str(), s.text_rules.examples.at(rule).c_str());
    }
  }
  std::printf("identical texts: %d of %d model pairs (the same instructions: %d)\n", report.duplicate_pairs,
              report.compared_pairs, report.same_instruction_pairs);
  std::printf("(landmark turns: turns where the text names a landmark / turns where the MDP offers one)\n");
}

struct BenchArgs {
  std::string map;
  DirectionsBenchOptions options;
  int follow_routes = 30;
  std::vector<std::string> models;
  CommonOptions common;
};

int runBench(BenchArgs a) {
  a.options.seed = a.common.seed;
  std::shared_ptr<const WalkingMap> map;
  std::string name = "generated street grid (24 x 24, 90 m blocks)";
  if (!a.map.empty()) {
    map = loadWalkingMap(a.map, a.common.quiet);
    name = a.map;
  } else {
    StreetGridOptions grid;
    grid.columns = grid.rows = 24;
    grid.landmarks = 120;
    grid.seed = a.common.seed;
    map = std::make_shared<const WalkingMap>(makeStreetGrid(grid));
  }
  auto progress = makeProgress(a.common);
  const DirectionsBenchResult result = runDirectionsBench(*map, name, a.options, progress.get());
  // The strict follower on routes of the same map, for the fixed styles and the given models.
  nlohmann::json json = result.toJson();
  std::optional<FollowerReport> follow;
  if (a.follow_routes > 0) {
    std::vector<DirectionsModel> models = {DirectionsModel::turnByTurnBaseline(), DirectionsModel::landmarkTeacher(),
                                           DirectionsModel::streetTeacher()};
    for (const std::string& m : a.models) models.push_back(DirectionsModel::load(m));
    FollowerReportOptions fo;
    fo.routes_per_map = a.follow_routes;
    fo.seed = a.common.seed;
    follow = runFollowerReport({{name, map.get()}}, models, fo);
    json["follower"] = follow->toJson();
  }
  if (!a.common.out.empty()) writeJsonAtomic(std::filesystem::path(a.common.out) / "directions_bench.json", json);
  if (a.common.json) {
    printJson(json);
  } else if (!a.common.quiet) {
    if (follow) printFollowerReport(*follow);
    std::printf("%s: routes %.0f m, %.1f decision points, %.0f actions on average\n", name.c_str(), result.mean_route_m,
                result.mean_decision_points, result.mean_actions);
    std::printf("%8s %12s %12s %8s %12s\n", "demos", "learned NLL", "teacher NLL", "ratio", "|f~-E[f]|");
    for (const RecoveryPoint& p : result.curve) {
      std::printf("%8d %12.3f %12.3f %8.4f %12.2e\n", p.demonstrations, p.learned_nll, p.teacher_nll, p.ratio,
                  p.feature_difference);
    }
    auto row = [](const char* who, const StyleStatistics& s) {
      std::printf("%-18s %10.2f %14.2f %10.2f %10.2f %8.2f\n", who, s.landmarks_per_km, s.instructions_per_route,
                  s.counters_per_route, s.street_names_per_route, s.metric_per_route);
    };
    std::printf("%-18s %10s %14s %10s %10s %8s\n", "style", "lm/km", "instr/route", "counters", "streets", "metric");
    row("landmark teacher", result.landmark_teacher);
    row("landmark learned", result.landmark_learned);
    row("street teacher", result.street_teacher);
    row("street learned", result.street_learned);
    std::printf("%s (%.1f s)\n", result.passed ? "passed: held-out NLL within 5 % of the teacher's" : "FAILED", result.seconds);
  }
  return result.passed ? 0 : 4;
}

struct FollowArgs {
  std::vector<std::string> maps, models;
  bool baseline = true;
  FollowerReportOptions options;
  CommonOptions common;
};

int runFollow(FollowArgs a) {
  a.options.seed = a.common.seed;
  std::vector<std::shared_ptr<const WalkingMap>> loaded;
  std::vector<std::pair<std::string, const WalkingMap*>> maps;
  for (const std::string& m : a.maps) {
    loaded.push_back(loadWalkingMap(m, a.common.quiet));
    maps.emplace_back(std::filesystem::path(m).filename().string(), loaded.back().get());
  }
  if (maps.empty()) {
    StreetGridOptions grid;
    grid.columns = grid.rows = 16;
    grid.landmarks = 60;
    grid.seed = a.common.seed;
    loaded.push_back(std::make_shared<const WalkingMap>(makeStreetGrid(grid)));
    maps.emplace_back("generated street grid (16 x 16)", loaded.back().get());
  }
  std::vector<DirectionsModel> models;
  if (a.baseline) models.push_back(DirectionsModel::turnByTurnBaseline());
  for (const std::string& m : a.models) models.push_back(DirectionsModel::load(m));
  auto progress = makeProgress(a.common);
  const FollowerReport report = runFollowerReport(maps, models, a.options, progress.get());
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    writeJsonAtomic(std::filesystem::path(a.common.out) / "follow.json", report.toJson());
  }
  if (a.common.json) {
    printJson(report.toJson());
  } else if (!a.common.quiet) {
    printFollowerReport(report);
  }
  bool all = report.duplicate_pairs == 0;
  for (const ModelFollowStats& s : report.models) all = all && s.reached == s.descriptions;
  return all ? 0 : 4;
}

// `hnav directions follow`.
void registerFollowVerb(CLI::App& dir, CommandRegistry& registry) {
  auto follow = std::make_shared<FollowArgs>();
  CLI::App* v = registry.addVerb(dir, "follow",
                       "Strict follower over seeded random routes: who reaches the goal (exit 4: not all, or twins)",
                       "hnav directions follow --map osm/monaco.osm.gz --model data/models/style-landmark.json",
                       [follow] { return runFollow(*follow); });
  v->add_option("--map", follow->maps, "OSM extracts (repeatable; default: a generated street grid)");
  v->add_option("--model", follow->models, "Model files to describe with (repeatable)");
  v->add_flag("!--no-baseline", follow->baseline, "Leave out the fixed turn-by-turn baseline");
  v->add_option("--routes", follow->options.routes_per_map, "Random routes per map")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--min-m", follow->options.min_route_m, "Shortest route (m)")->check(numberIn(1.0, 1e5))->capture_default_str();
  v->add_option("--max-m", follow->options.max_route_m, "Longest route (m)")->check(numberIn(1.0, 1e5))->capture_default_str();
  v->add_option("--describe-seed", follow->options.describe_seed, "Seed of every description")->capture_default_str();
  v->add_option("--short-step-m", follow->options.short_step_m, "Instructions covering less walk are short steps (m)")
      ->check(numberIn(0.0, 1e4))->capture_default_str();
  v->add_option("--examples", follow->options.examples, "Failed descriptions kept per model")
      ->check(numberIn(0, 1000))->capture_default_str();
  v->add_option("--texts", follow->options.texts, "Descriptions of the first N routes per map kept per model (follow.json)")
      ->check(numberIn(0, 100000))->capture_default_str();
  CommandRegistry::addCommonOptions(v, follow->common);
}

}  // namespace

void registerDirectionsEvaluationVerbs(CLI::App& dir_app, CommandRegistry& registry) {
  CLI::App* dir = &dir_app;
  CLI::App* v = nullptr;
  auto bench = std::make_shared<BenchArgs>();
  v = registry.addVerb(*dir, "bench", "Reward recovery (learning curve) and style adaptation (exit 4: ratio > 1.05)",
                       "hnav directions bench --map osm/monaco.osm.gz --out out/bench",
                       [bench] { return runBench(*bench); });
  v->add_option("--map", bench->map, "OSM extract (default: a generated street grid)");
  v->add_option("--train-routes", bench->options.train_routes, "Training routes")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--test-routes", bench->options.test_routes, "Held-out routes")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--curve", bench->options.curve, "Numbers of demonstrations")->delimiter(',')
      ->check(numberIn(1, 1e6));
  v->add_option("--lambda", bench->options.irl.lambda, "L2 weight")->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--follow-routes", bench->follow_routes, "Random routes for the strict follower (0: none)")
      ->check(numberIn(0, 100000))->capture_default_str();
  v->add_option("--model", bench->models, "Model files the strict follower also walks (repeatable)");
  CommandRegistry::addCommonOptions(v, bench->common);

  registerFollowVerb(*dir, registry);
}

}  // namespace hnav::cli
