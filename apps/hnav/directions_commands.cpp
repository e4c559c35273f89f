// `hnav directions …`: route directions learned from human demonstrations (ch. 2).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "directions_commands.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/directions/annotate.hpp"
#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/corpus.hpp"
#include "hnav/directions/corpus_eval.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower_report.hpp"
#include "hnav/directions/route_picture.hpp"
#include "hnav/directions/street_grid.hpp"
#include "hnav/directions/training.hpp"

namespace hnav::cli {

// Loads a map and warns once about nodes missing at the extract boundary.
std::shared_ptr<const directions::WalkingMap> loadWalkingMap(const std::string& path, bool quiet) {
  using directions::WalkingMap;
  auto map = std::make_shared<const WalkingMap>(WalkingMap::load(directions::resolveMapPath(path)));
  if (map->summary().missing_node_refs > 0 && !quiet) {
    std::cerr << "hnav: warning: " << path << ": " << map->summary().missing_node_refs
              << " node references outside the extract were dropped (ways cut at the boundary)\n";
  }
  return map;
}

namespace {

using namespace hnav::directions;

struct RouteFlags {
  std::string map, from, to;
};

void addRouteFlags(CLI::App* v, RouteFlags& f) {
  v->add_option("--map", f.map, "OpenStreetMap extract (.osm, .osm.gz, .osm.bz2, .pbf)")->required();
  v->add_option("--from", f.from, "Start as LAT,LON (degrees)")->required();
  v->add_option("--to", f.to, "Goal as LAT,LON (degrees)")->required();
}

Route routeFrom(const WalkingMap& map, const RouteFlags& f) {
  return planRoute(map, parseGeoPoint(f.from, "--from"), parseGeoPoint(f.to, "--to"));
}

DirectionsModel modelFrom(const std::string& model, const std::string& style) {
  if (!model.empty()) return DirectionsModel::load(model);
  if (style == "turn-by-turn") return DirectionsModel::turnByTurnBaseline();
  if (style == "landmark") return DirectionsModel::landmarkTeacher();
  if (style == "street") return DirectionsModel::streetTeacher();
  throw InputError("--style", "unknown style '" + style + "' (turn-by-turn, landmark, street)");
}

struct RouteArgs {
  RouteFlags route;
  CommonOptions common;
};

int runRoute(const RouteArgs& a) {
  const auto map = loadWalkingMap(a.route.map, a.common.quiet);
  const Route route = routeFrom(*map, a.route);
  const std::vector<int> near = landmarksNearRoute(*map, route);
  const InstructionMdp mdp = InstructionMdp::build(*map, route);
  nlohmann::json result = {{"length_m", route.length_m},
                           {"decision_points", route.points.size()},
                           {"start_snap_m", route.start_snap_m},
                           {"goal_snap_m", route.goal_snap_m},
                           {"landmarks_near", near.size()},
                           {"mdp", mdp.summary().toJson()},
                           {"map", map->summary().toJson()}};
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    writeJsonAtomic(std::filesystem::path(a.common.out) / "route.geojson", route.toGeoJson(*map, near));
    const std::filesystem::path out(a.common.out);
    saveRoutePictures(*map, route, {}, out / "route.png", out / "route.svg");
  }
  if (a.common.json) {
    printJson(result);
  } else if (!a.common.quiet) {
    std::printf("route: %.0f m, %zu decision points, %zu landmarks nearby, %d instructions possible (%.3f s)\n",
                route.length_m, route.points.size(), near.size(), mdp.numActions(), mdp.summary().seconds);
  }
  return 0;
}

struct DescribeArgs {
  RouteFlags route;
  std::string model, style = "turn-by-turn";
  bool most_likely = false;
  CommonOptions common;
};

int runDescribe(const DescribeArgs& a) {
  const auto map = loadWalkingMap(a.route.map, a.common.quiet);
  const Route route = routeFrom(*map, a.route);
  const InstructionMdp mdp = InstructionMdp::build(*map, route);
  const DirectionsModel model = modelFrom(a.model, a.style);
  const bool sample = !a.most_likely && a.style != "turn-by-turn";
  const Description d =
      describeRoute(*map, mdp, model, sample ? DescribeMode::kSample : DescribeMode::kMostLikely, a.common.seed);
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    const std::filesystem::path out(a.common.out);
    saveRoutePictures(*map, route, numberedInstructions(d), out / "description.png", out / "description.svg", 1000,
                      model.name);
    writeJsonAtomic(std::filesystem::path(a.common.out) / "description.json", d.toJson(mdp));
  }
  if (a.common.json) {
    printJson(d.toJson(mdp));
  } else {
    for (std::size_t k = 0; k < d.sentences.size(); ++k) std::printf("%zu. %s\n", k + 1, d.sentences[k].c_str());
  }
  return 0;
}

// The descriptions of `split` in a corpus file, grounded in their routes; --split naming no description is an error.
GroundedCorpus groundSplit(const std::string& path, const std::string& split) {
  const Corpus corpus = Corpus::load(path).subset(split);
  if (corpus.entries.empty()) throw InputError("--split", "no descriptions in '" + split + "'");
  return groundCorpus(corpus, path);
}

struct LearnArgs {
  std::string corpus, out, split;
  std::vector<std::string> force_pairs;
  int max_pairs = 24;
  bool turn_by_turn_only = false;
  MaxEntIrl::Options irl;
  CommonOptions common;
};

int runLearn(const LearnArgs& a) {
  const GroundedCorpus g = groundSplit(a.corpus, a.split);
  TrainingOptions options;
  options.name = std::filesystem::path(a.out).stem().string();
  options.max_pairs = a.max_pairs;
  options.irl = a.irl;
  options.turn_by_turn_only = a.turn_by_turn_only;
  for (const std::string& p : a.force_pairs) options.force_pairs.push_back(parseFeatureContext(p, "--force-pairs"));
  auto progress = makeProgress(a.common);
  const TrainedModel trained = trainDirectionsModel(g, options, progress.get());
  trained.model.save(a.out);
  if (a.common.json) {
    printJson(trained.toJson());
  } else if (!a.common.quiet) {
    const MaxEntIrl::Summary& summary = trained.summary;
    std::printf("learned %d weights from %zu descriptions of %zu routes: mean NLL %.3f, |f~ - E[f]| %.2e (%s)\n",
                trained.model.space.size(), trained.demonstrations, trained.routes, summary.mean_nll,
                summary.feature_difference, summary.termination.c_str());
  }
  return 0;
}

struct SampleArgs {
  std::string model, style = "landmark", routes, out;
  int n = 3;
  CommonOptions common;
};

int runSample(const SampleArgs& a) {
  const DirectionsModel model = modelFrom(a.model, a.style);
  const std::vector<RouteRequest> routes = loadRoutes(a.routes);
  const Corpus corpus = sampleCorpus(routes, model, a.n, a.common.seed);
  corpus.save(a.out);
  if (!a.common.quiet) std::printf("%zu descriptions of %zu routes -> %s\n", corpus.entries.size(), routes.size(), a.out.c_str());
  return 0;
}

struct EvalArgs {
  std::string model, corpus, split, baseline;
  CommonOptions common;
};

// One row of the eval table; `e` null for the corpus descriptions themselves.
void printStats(const char* who, const CorpusModelEvaluation* e, const StyleStatistics& s) {
  const std::string nll = e == nullptr ? "-" : std::to_string(e->mean_nll).substr(0, 7);
  const std::string diff = e == nullptr ? "-" : std::to_string(e->base_feature_difference).substr(0, 6);
  const std::string reached =
      e == nullptr ? "-" : std::to_string(e->followed_reached) + "/" + std::to_string(e->followed_routes);
  std::printf("%-22s %10s %10s %8.2f %8.2f %9.2f %8.2f %7.2f %8s\n", who, nll.c_str(), diff.c_str(),
              s.instructions_per_route, s.landmarks_per_km, s.street_names_per_route, s.counters_per_route,
              s.metric_per_route, reached.c_str());
}

int runEval(const EvalArgs& a) {
  const DirectionsModel model = DirectionsModel::load(a.model);
  const GroundedCorpus g = groundSplit(a.corpus, a.split);
  const CorpusEvaluationReport report = evaluateOnCorpus(g, model, a.split);
  std::optional<CorpusModelEvaluation> fitted;
  if (!a.baseline.empty()) fitted = evaluateModel(g, DirectionsModel::load(a.baseline));
  if (a.common.json) {
    nlohmann::json j = report.toJson();
    if (fitted) j["fitted_turn_by_turn"] = fitted->toJson();
    printJson(j);
    return 0;
  }
  std::printf("%zu descriptions of %zu routes%s\n", report.descriptions, report.routes,
              a.split.empty() ? "" : (" (split " + a.split + ")").c_str());
  std::printf("%-22s %10s %10s %8s %8s %9s %8s %7s %8s\n", "", "mean NLL", "|E[f]-f~|", "instr", "lm/km", "streets",
              "counters", "metric", "reached");
  printStats("corpus descriptions", nullptr, report.human);
  printStats(("learned: " + model.name).c_str(), &report.learned, report.learned.expected);
  printStats("turn-by-turn (fixed)", &report.turn_by_turn, report.turn_by_turn.expected);
  if (fitted) printStats("turn-by-turn (fitted)", &*fitted, fitted->expected);
  printStats("uniform (theta = 0)", &report.uniform, report.uniform.expected);
  std::printf("(reached: the strict follower on one sampled description per route)\n");
  auto use = [](const LandmarkUse& u) { return std::to_string(u.named_offered) + "/" + std::to_string(u.offered); };
  std::printf("landmarks named at the turns where the MDP offers one: corpus descriptions (as grounded) %s, "
              "learned (sampled) %s, turn-by-turn (fixed) %s%s%s\n",
              use(report.human_landmark_use).c_str(), use(report.learned.landmark_use).c_str(),
              use(report.turn_by_turn.landmark_use).c_str(), fitted ? ", turn-by-turn (fitted) " : "",
              fitted ? use(fitted->landmark_use).c_str() : "");
  // Table 2.3: street-name weights by context where the model has them (all context features with --json).
  const nlohmann::json& groups = report.weights_table;
  bool any23 = false;
  for (const auto& group : groups) any23 = any23 || group["feature"] == "street_name_refs";
  for (const auto& group : groups) {
    if (any23 && group["feature"] != "street_name_refs") continue;
    std::printf("\n%s | %s\n", group["feature"].get<std::string>().c_str(), group["context"].get<std::string>().c_str());
    for (const auto& row : group["rows"]) {
      std::printf("  %-28s %+7.2f\n", row["value"].get<std::string>().c_str(), row["weight"].get<double>());
    }
  }
  return 0;
}

struct AnnotateArgs {
  std::string corpus, out, pictures, text;
  RouteFlags route;
  AnnotateOptions options;
  bool explain = false;
  CommonOptions common;
};

void printGrounding(const std::string& text, const InstructionMdp& mdp, const Grounding& g, const TextAnalysis* analysis) {
  if (analysis != nullptr) {
    for (const Mention& m : analysis->mentions) {
      std::printf("    mention '%s' %s\n", text.substr(m.begin, m.end - m.begin).c_str(), m.toJson().dump().c_str());
    }
  }
  for (std::size_t k = 0; k < g.instructions.size(); ++k) {
    const GroundedInstruction& gi = g.instructions[k];
    std::printf("  %zu. [%.2f] %s\n", k + 1, gi.confidence, gi.snippet.empty() ? "(no text)" : gi.snippet.c_str());
    if (analysis != nullptr) std::printf("      -> %s\n", mdp.actions()[gi.action].instruction.toJson().dump().c_str());
  }
}

int runAnnotate(AnnotateArgs a) {
  if (!a.text.empty()) {
    if (a.route.map.empty() || a.route.from.empty() || a.route.to.empty()) {
      throw InputError("--text", "needs --map, --from and --to");
    }
    const auto map = loadWalkingMap(a.route.map, a.common.quiet);
    const InstructionMdp mdp = InstructionMdp::build(*map, routeFrom(*map, a.route));
    const Grounding g = groundText(*map, mdp, a.text, a.options.grounding);
    const TextAnalysis analysis = analyseText(*map, mdp, a.text);
    if (a.common.json) {
      nlohmann::json j = g.toJson(mdp);
      j["mentions"] = nlohmann::json::array();
      for (const Mention& m : analysis.mentions) j["mentions"].push_back(m.toJson());
      printJson(j);
    } else {
      std::printf("confidence %.2f, %zu instructions\n", g.confidence, g.instructions.size());
      printGrounding(a.text, mdp, g, a.explain ? &analysis : nullptr);
    }
    return 0;
  }
  if (a.corpus.empty() || a.out.empty()) throw InputError("annotate", "needs --corpus and --out (or --text with a route)");
  a.options.picture_dir = a.pictures;
  const Corpus raw = Corpus::load(a.corpus);
  auto progress = makeProgress(a.common);
  AnnotateSummary summary;
  const Corpus grounded = annotateCorpus(raw, a.options, &summary, progress.get());
  grounded.save(a.out);
  if (a.common.json) {
    printJson(summary.toJson());
    return 0;
  }
  if (!a.common.quiet) {
    for (std::size_t k = 0; k < grounded.entries.size(); ++k) {
      const CorpusEntry& e = grounded.entries[k];
      const double c = e.grounding.value("confidence", 0.0);
      std::printf("%-12s %-10s confidence %.2f, %zu instructions%s\n", e.id.empty() ? std::to_string(k).c_str() : e.id.c_str(),
                  e.style.c_str(), c, e.actions.size(), c < a.options.warn_below ? "  <- check" : "");
    }
    std::printf("%d descriptions of %d routes: mean confidence %.2f, min %.2f, %d below %.2f (%.1f s) -> %s\n",
                summary.descriptions, summary.routes, summary.mean_confidence, summary.min_confidence,
                summary.low_confidence, a.options.warn_below, summary.seconds, a.out.c_str());
  }
  return 0;
}

}  // namespace

void registerDirectionsCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* dir = app.add_subcommand("directions", std::string(systemSummary("directions")));
  dir->require_subcommand(1);
  const std::string example_route = "--map osm/monaco.osm.gz --from 43.7396,7.4277 --to 43.7314,7.4198";

  auto route = std::make_shared<RouteArgs>();
  CLI::App* v = registry.addVerb(*dir, "route", "Shortest walking route: GeoJSON and a picture with streets and landmarks",
                                 "hnav directions route " + example_route + " --out out/route",
                                 [route] { return runRoute(*route); });
  addRouteFlags(v, route->route);
  CommandRegistry::addCommonOptions(v, route->common, true, false);

  auto describe = std::make_shared<DescribeArgs>();
  v = registry.addVerb(*dir, "describe", "Describe a route with a learned model or a built-in style",
                       "hnav directions describe " + example_route + " --style landmark --seed 3",
                       [describe] { return runDescribe(*describe); });
  addRouteFlags(v, describe->route);
  v->add_option("--model", describe->model, "Learned model (JSON from 'learn')");
  v->add_option("--style", describe->style, "Built-in style without --model: turn-by-turn | landmark | street")
      ->capture_default_str();
  v->add_flag("--most-likely", describe->most_likely, "The most likely description instead of a sample");
  CommandRegistry::addCommonOptions(v, describe->common);

  auto learn = std::make_shared<LearnArgs>();
  v = registry.addVerb(*dir, "learn", "MaxEnt IRL from a demonstration corpus (features chosen by mutual information)",
                       "hnav directions learn --corpus corpus.json --out model.json",
                       [learn] { return runLearn(*learn); });
  v->add_option("--corpus", learn->corpus, "Corpus JSON (docs/formats.md)")->required();
  v->add_option("--out", learn->out, "Model JSON to write")->required();
  v->add_option("--lambda", learn->irl.lambda, "L2 weight")->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--max-iterations", learn->irl.max_iterations, "L-BFGS iterations")
      ->check(numberIn(1, 1e6))->capture_default_str();
  v->add_option("--max-pairs", learn->max_pairs, "Most (feature, context) pairs (eq. 2.8/2.9)")
      ->check(numberIn(0, 100000))->capture_default_str();
  v->add_option("--split", learn->split,
                "Only descriptions of this split (train, test) or style (style:NAME); comma-joined: all of them");
  v->add_flag("--turn-by-turn-only", learn->turn_by_turn_only,
              "Fit only the turn-by-turn features (the fitted baseline beside the fixed one)");
  v->add_option("--force-pairs", learn->force_pairs, "Also learn these FEATURE:CONTEXT pairs (e.g. street_name_refs:turn_angle)")
      ->delimiter(',');
  CommandRegistry::addCommonOptions(v, learn->common, false, false);

  auto sample = std::make_shared<SampleArgs>();
  v = registry.addVerb(*dir, "sample", "Demonstrations from a known reward (a model or a built-in style)",
                       "hnav directions sample --style landmark --routes routes.json --n 3 --out corpus.json",
                       [sample] { return runSample(*sample); });
  v->add_option("--model", sample->model, "Model JSON");
  v->add_option("--style", sample->style, "Built-in style without --model")->capture_default_str();
  v->add_option("--routes", sample->routes, "Routes JSON {\"routes\": [{map, from, to}]}")->required();
  v->add_option("--n", sample->n, "Descriptions per route")->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--out", sample->out, "Corpus JSON to write")->required();
  CommandRegistry::addCommonOptions(v, sample->common, false, true);

  auto eval = std::make_shared<EvalArgs>();
  v = registry.addVerb(*dir, "eval", "Held-out NLL and feature expectations of a model on a corpus, vs the baseline",
                       "hnav directions eval --model model.json --corpus heldout.json",
                       [eval] { return runEval(*eval); });
  v->add_option("--model", eval->model, "Model JSON")->required();
  v->add_option("--corpus", eval->corpus, "Corpus JSON")->required();
  v->add_option("--split", eval->split,
                "Only descriptions of this split (train, test) or style (style:NAME); comma-joined: all of them");
  v->add_option("--baseline", eval->baseline, "A fitted baseline model (learn --turn-by-turn-only) to report too");
  CommandRegistry::addCommonOptions(v, eval->common, false, false);

  auto annotate = std::make_shared<AnnotateArgs>();
  v = registry.addVerb(*dir, "annotate", "Ground raw descriptions in their routes' MDPs (closest valid trajectory)",
                       "hnav directions annotate --corpus data/corpus/raw.json --out grounded.json --pictures out/check",
                       [annotate] { return runAnnotate(*annotate); });
  v->add_option("--corpus", annotate->corpus, "Raw corpus JSON (descriptions with map, from, to, text)");
  v->add_option("--out", annotate->out, "Grounded corpus JSON to write");
  v->add_option("--pictures", annotate->pictures, "Directory for one PNG + SVG per description to check");
  v->add_option("--warn-below", annotate->options.warn_below, "Flag descriptions below this confidence")
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  v->add_option("--max-group", annotate->options.grounding.max_group, "Most clauses per instruction")
      ->check(numberIn(1, 20))->capture_default_str();
  v->add_option("--text", annotate->text, "Ground one text on the route of --map/--from/--to instead");
  v->add_option("--map", annotate->route.map, "With --text: OSM extract");
  v->add_option("--from", annotate->route.from, "With --text: start LAT,LON");
  v->add_option("--to", annotate->route.to, "With --text: goal LAT,LON");
  v->add_flag("--explain", annotate->explain, "With --text: list the mentions found and the grounded instructions");
  CommandRegistry::addCommonOptions(v, annotate->common, false, false);

  registerDirectionsEvaluationVerbs(*dir, registry);
}

}  // namespace hnav::cli
