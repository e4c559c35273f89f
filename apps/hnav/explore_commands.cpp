// `hnav explore …`: exploration guided by a user's topo-metric graph (ch. 3) against the greedy baseline.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/benchmark.hpp"
#include "hnav/explore/figures.hpp"
#include "hnav/explore/graph_draft.hpp"
#include "hnav/explore/run_picture.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/suite.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::cli {
namespace {

using namespace hnav::explore;

// Flags shared by run and bench, mapped one-to-one onto the library's Options.
struct ExploreFlags {
  std::string map, graph;
  bool no_return = false;
  bool no_replan = false;
  bool no_defer_overdue = false;
  bool refresh_edges = false;
  bool map_shortcuts = false;
  bool no_map_metric = false;
  bool no_commit_target = false;
  bool keep_blocked_target = false;
  std::string tour_direction = "solver";
  SimulatorOptions simulator;
  TourGuidedOptions tour_guided;
};

void addExploreFlags(CLI::App* v, ExploreFlags& f, bool map_and_graph = true) {
  if (map_and_graph) {
    v->add_option("--map", f.map, "Ground-truth map (map_server YAML); only free pixels are free")->required();
    v->add_option("--graph", f.graph, "The user's topo-metric graph (YAML, docs/formats.md)")->required();
  }
  v->add_flag("--no-return", f.no_return, "Do not return to the start (open tour, ch. 3.3.2)");
  v->add_flag("--no-replan", f.no_replan, "Do not re-plan when a graph edge is blocked (ch. 3.3.5)");
  v->add_option("--robot-radius", f.simulator.robot_radius_m, "Robot radius, metres")
      ->check(numberIn(0.0, 10.0))->capture_default_str();
  v->add_option("--beams", f.simulator.laser.beams, "Laser beams over 360°")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--max-range", f.simulator.laser.max_range_m, "Laser range, metres")
      ->check(positiveUpTo(1000.0))->capture_default_str();
  v->add_option("--speed", f.simulator.speed_mps, "Driving speed, metres per second")
      ->check(positiveUpTo(100.0))->capture_default_str();
  v->add_option("--min-frontier", f.simulator.min_frontier_size_m, "Smallest frontier, metres")
      ->check(numberIn(0.0, 100.0))->capture_default_str();
  v->add_option("--progress-timeout", f.simulator.progress_timeout_s,
                "Set a frontier aside after this many seconds without getting closer (0: never)")
      ->check(numberIn(0.0, 1e6))
      ->capture_default_str();
  v->add_option("--observed-unknown-share", f.simulator.observed_max_unknown_share,
                "Frontiers reached through observed space first: most unknown share of a 0.15 m cell (< 0: off)")
      ->check(numberIn(-1.0, 1.0))->capture_default_str();
  v->add_option("--alpha1", f.tour_guided.weights.alpha1, "Eq. 3.1: weight of the path distance")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--alpha2", f.tour_guided.weights.alpha2, "Eq. 3.1: weight of the orientation")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--alpha3", f.tour_guided.weights.alpha3, "Eq. 3.1: weight of the information gain")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--alpha4", f.tour_guided.weights.alpha4, "Weight of the tour distance d (eq. 3.3)")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_flag("--no-defer-overdue", f.no_defer_overdue,
              "A frontier whose node the tour passed for the last time is explored at once (eq. 3.3 literally), "
              "not when the tour comes closest again");
  v->add_option("--tour-direction", f.tour_direction,
                "Way round the closed tour: solver, nearer-first or earlier-completion")->capture_default_str();
  v->add_flag("--refresh-edges", f.refresh_edges,
              "Before a re-plan, every edge gets its path length on the map known so far (unknown as free)");
  v->add_flag("--map-shortcuts", f.map_shortcuts,
              "Solve the tour on the sketched graph and also on the paths through space already seen free "
              "(implies --no-map-metric)");
  v->add_flag("--no-map-metric", f.no_map_metric,
              "Solve the tour on the sketch's lines, not on node-to-node paths over the map known so far "
              "(unknown free, seen walls blocked)");
  v->add_option("--map-metric-sketch-factor", f.tour_guided.map_metric_sketch_factor,
                "The map metric's cost: the sketch's path between two nodes, bounded to [map path, factor · map path] "
                "(0: the map path alone; else >= 1)")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--map-metric-band", f.tour_guided.map_metric_band_m,
                "The map metric counts unknown space as free only within this many metres of the sketch's nodes "
                "and lines (0: everywhere)")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--replan-period", f.tour_guided.replan_period_s,
                "Also re-plan at this period (simulated seconds) on the map known by then (0: never)")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_flag("--no-commit-target", f.no_commit_target,
              "A re-plan may reorder every remaining node, the one the robot is heading for included");
  v->add_flag("--keep-blocked-target", f.keep_blocked_target,
              "A re-plan keeps its committed target even when an edge at it was just found blocked or longer");
  v->add_option("--passing-detour", f.tour_guided.passing_detour_m,
                "Explore a later node's frontier now when it lengthens the way to the tour's pick by at most this "
                "many metres (0: the tour's order strictly)")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--greedy-fallback", f.tour_guided.greedy_fallback_ratio,
                "Take greedy's frontier when the tour's is more than this many times farther (0: off; else >= 1)")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--greedy-fallback-floor", f.tour_guided.greedy_fallback_floor_m,
                "The fallback compares with at least this distance, metres")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--replan-margin", f.tour_guided.replan_margin,
                "A re-planned tour is taken only when shorter than going on with the current order by this fraction")
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  v->add_option("--correction-batch", f.tour_guided.correction_batch_s,
                "Edge corrections within this many simulated seconds of the last re-plan they caused wait for one "
                "re-plan together (0: re-plan at each)")
      ->check(numberIn(0.0, 1e6))->capture_default_str();
  v->add_option("--anchor-radius", f.tour_guided.anchor_radius_m,
                "At each edge check, move a node whose drawn lines the map contradicts up to this many metres to "
                "where most of them hold (0: off)")
      ->check(numberIn(0.0, 1e3))->capture_default_str();
  v->add_option("--wall-side-radius", f.tour_guided.wall_side_radius_m,
                "Move a node most of whose drawn lines reach it through a wall seen within this many metres (plus "
                "the declared noise) to the side they come from (0: off)")
      ->check(numberIn(0.0, 1e3))->capture_default_str();
  v->add_option("--declared-noise", f.tour_guided.declared_noise_m,
                "How far off (metres, one sigma) the graph's node positions may be; the *-per-noise rules scale "
                "with it (bench and bench-suite declare their --noise / --sigma instead)")
      ->check(numberIn(0.0, 1e3))->capture_default_str();
  v->add_option("--replan-margin-per-noise", f.tour_guided.replan_margin_per_noise,
                "Added to --replan-margin per metre of declared node noise (sum at most 0.5)")
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  v->add_option("--detour-slack-per-noise", f.tour_guided.detour_slack_per_noise,
                "Metres added to the blocked-edge slack per metre of declared node noise")
      ->check(numberIn(0.0, 1e3))->capture_default_str();
  v->add_option("--tsp-time-limit", f.tour_guided.tour.tsp.time_limit_s,
                "Seconds the exact TSP may take per solve (then the best tour is used)")
      ->check(positiveUpTo(1e6))
      ->capture_default_str();
  v->add_option("--assignment-resolution", f.tour_guided.assignment_resolution_m,
                "Coarse grid of the frontier assignment, metres")->check(positiveUpTo(100.0))->capture_default_str();
}

void finishFlags(ExploreFlags& f) {
  f.simulator.return_to_start = !f.no_return;
  f.tour_guided.tour.return_to_start = !f.no_return;
  f.tour_guided.replan = !f.no_replan;
  f.tour_guided.defer_overdue = !f.no_defer_overdue;
  f.tour_guided.refresh_edge_lengths = f.refresh_edges;
  f.tour_guided.map_shortcuts = f.map_shortcuts;
  f.tour_guided.map_metric = !f.no_map_metric && !f.map_shortcuts;
  f.tour_guided.commit_to_target = !f.no_commit_target;
  f.tour_guided.release_blocked_target = !f.keep_blocked_target;
  try {
    f.tour_guided.tour.direction = parseTourDirection(f.tour_direction);
  } catch (const InputError& e) {
    throw InputError("--tour-direction", e.detail());
  }
  requireValid(f.simulator, "options");
  requireValid(f.tour_guided, "options");
}

FrontierCostWeights greedyWeights(const ExploreFlags& f) {
  FrontierCostWeights w = f.tour_guided.weights;
  w.alpha4 = 0.0;
  return w;
}

struct RunArgs {
  CommonOptions common;
  ExploreFlags flags;
  std::vector<double> start;
  std::string strategy = "tsp";
  int frames = 0;
  double node_noise_m = 0.0;
};

int runRun(RunArgs& a) {
  finishFlags(a.flags);
  const OccupancyGrid map = loadMap(a.flags.map);
  TopoMetricGraph graph = loadTopoMetricGraph(a.flags.graph, &map);
  // The same noisy graph as the first start of a bench or bench-suite run with this --seed and --sigma.
  if (a.node_noise_m > 0.0) graph = perturbGraph(graph, a.node_noise_m, a.common.seed * 1000003u);
  const Eigen::Vector2d start(a.start.at(0), a.start.at(1));
  a.flags.tour_guided.tour.tsp.seed = a.common.seed;
  std::unique_ptr<ExplorationStrategy> strategy;
  TourGuided* guided = nullptr;
  if (a.strategy == "tsp") {
    auto g = std::make_unique<TourGuided>(graph, a.flags.tour_guided);
    guided = g.get();
    strategy = std::move(g);
  } else {
    strategy = std::make_unique<GreedyFrontier>(greedyWeights(a.flags));
  }
  auto progress = makeProgress(a.common);
  std::unique_ptr<FrameRecorder> recorder;
  if (a.frames > 0) {
    if (a.common.out.empty()) throw InputError("--frames", "needs --out DIR for the frame pictures");
    recorder = std::make_unique<FrameRecorder>(std::filesystem::path(a.common.out) / "frames", a.frames,
                                               a.strategy == "tsp" ? &graph : nullptr);
  }
  const SimulationSummary run =
      simulateExploration(map, start, *strategy, a.flags.simulator, progress.get(), recorder.get());
  nlohmann::json result = run.toJson();
  result["map"] = a.flags.map;
  result["graph"] = a.flags.graph;
  result["start"] = {start.x(), start.y()};
  result["tsp_seconds"] = guided != nullptr ? guided->tspSeconds() : 0.0;
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    const std::filesystem::path dir(a.common.out);
    saveRunPicture(run, guided != nullptr ? guided->graph() : graph,
            guided != nullptr ? guided->initialTour().walk : std::vector<int>{}, dir / "final.png");
    result["picture"] = (dir / "final.png").string();
    if (recorder) result["frames"] = {{"dir", (dir / "frames").string()}, {"count", recorder->framesWritten()}};
    writeJsonAtomic(dir / "result.json", result);
  }
  if (a.common.json) {
    result.erase("progress_m_m2");
    printJson(result);
  } else if (!a.common.quiet) {
    std::cout << run.strategy << ": travelled " << run.travelled_m << " m, explored "
              << 100.0 * run.explored_fraction << " % of the reachable free space, " << run.decisions
              << " decisions, " << run.termination << (run.success ? "" : " — FAILED (below the threshold)")
              << "\n";
  }
  return run.success ? 0 : 4;
}

struct BenchArgs {
  CommonOptions common;
  ExploreFlags flags;
  int starts = 10;
  std::vector<double> noise;
};

int runBench(BenchArgs& a) {
  finishFlags(a.flags);
  const OccupancyGrid map = loadMap(a.flags.map);
  const TopoMetricGraph graph = loadTopoMetricGraph(a.flags.graph, &map);
  BenchmarkOptions options;
  options.starts = a.starts;
  options.seed = a.common.seed;
  options.simulator = a.flags.simulator;
  options.tour_guided = a.flags.tour_guided;
  options.greedy_weights = greedyWeights(a.flags);
  for (const double s : a.noise) {
    if (!(s >= 0) || !std::isfinite(s)) throw InputError("--noise", "sigmas must be finite and ≥ 0");
  }
  auto progress = makeProgress(a.common);
  const BenchmarkSummary main = runBenchmark(map, graph, options, progress.get());
  nlohmann::json result = main.toJson();
  result["map"] = a.flags.map;
  result["graph"] = a.flags.graph;
  result["return_to_start"] = !a.flags.no_return;
  const std::vector<NoiseRun> noise = runNoiseSweep(map, graph, options, a.noise, progress.get());
  if (!noise.empty()) {
    result["noise"] = nlohmann::json::array();
    for (const NoiseRun& r : noise) result["noise"].push_back(r.toJson());
  }
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    const std::filesystem::path dir(a.common.out);
    writeBenchmarkFigures(main, noise, dir);
    writeJsonAtomic(dir / "bench.json", result);
  }
  if (a.common.json) {
    printJson(result);
  } else if (!a.common.quiet) {
    std::cout << main.runs.size() << " starts: greedy " << main.mean_greedy_m << " m, TSP-guided " << main.mean_tsp_m
              << " m, gain " << main.gain_percent << " %, p = " << main.test.p_value << ", explored ≥ "
              << 100.0 * main.explored_fraction_min << " %" << (main.failures > 0 ? " — FAILURES" : "") << "\n";
  }
  return main.failures == 0 ? 0 : 4;
}

struct SuiteArgs {
  CommonOptions common;
  ExploreFlags flags;
  int buildings = 3;
  int starts = 10;
  int threads = 1;
  double sigma = 0.0;
  std::string noise_oracle = "none";
  double resolution = 0.05;
  SketchOptions sketch;
  std::vector<std::string> real_maps, real_graphs;
};

int runSuiteCommand(SuiteArgs& a) {
  finishFlags(a.flags);
  if (a.real_maps.size() != a.real_graphs.size()) {
    throw InputError("--real-graph", "give one --real-graph for each --real-map");
  }
  requireValid(a.sketch, "options");
  SuiteOptions options;
  options.threads = a.threads;
  options.bench.starts = a.starts;
  options.bench.seed = a.common.seed;
  options.bench.simulator = a.flags.simulator;
  options.bench.tour_guided = a.flags.tour_guided;
  options.bench.greedy_weights = greedyWeights(a.flags);
  options.bench.node_noise_sigma_m = a.sigma;
  options.bench.noise_oracle = parseNoiseOracle(a.noise_oracle);
  requireValid(options, "options");
  std::vector<SuiteCase> cases;
  for (int i = 0; i < a.buildings; ++i) {
    cases.push_back(makeBuildingCase(a.common.seed + static_cast<std::uint64_t>(i), a.sketch, a.resolution));
  }
  for (std::size_t i = 0; i < a.real_maps.size(); ++i) {
    OccupancyGrid map = loadMap(a.real_maps[i]);
    const TopoMetricGraph graph = loadTopoMetricGraph(a.real_graphs[i], &map);
    cases.push_back(makeRealCase(std::filesystem::path(a.real_maps[i]).stem().string(), std::move(map), graph, a.sketch,
                                 a.common.seed + 1000003u * (i + 1)));
  }
  if (cases.empty()) throw InputError("--buildings", "nothing to run: no building and no --real-map");
  auto progress = makeProgress(a.common);
  const SuiteSummary suite = runSuite(cases, options, progress.get());
  nlohmann::json result = suite.toJson();
  result["first_building_seed"] = a.common.seed;
  result["starts"] = a.starts;
  result["sigma_m"] = a.sigma;
  result["noise_oracle"] = a.noise_oracle;
  result["return_to_start"] = !a.flags.no_return;
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    const std::filesystem::path dir(a.common.out);
    for (const SuiteCase& c : cases) {
      std::string stem = c.name;
      std::replace(stem.begin(), stem.end(), ' ', '_');
      saveMap(c.map, dir / (stem + ".yaml"));
      saveTopoMetricGraph(c.graph, dir / (stem + ".graph.yaml"));
      saveGraphPicture(c.map, c.graph, dir / (stem + ".png"));
    }
    writeJsonAtomic(dir / "suite.json", result);
    writeFileAtomic(dir / "suite.md", suite.toMarkdown());
  }
  if (a.common.json) printJson(result);
  else if (!a.common.quiet) std::cout << suite.toMarkdown();
  return suite.pooled.failures == 0 ? 0 : 4;
}

struct GenerateArgs {
  CommonOptions common;
  int index = 1;
  double resolution = 0.05;
};

int runGenerate(const GenerateArgs& a) {
  if (a.common.out.empty()) throw InputError("--out", "an output directory is required");
  ensureDirectory(a.common.out);
  const ArtificialMap m = makeArtificialMap(a.index, a.common.seed, a.resolution);
  const std::filesystem::path dir(a.common.out);
  const auto yaml = saveMap(m.plan.map, dir / (m.name + ".yaml"));
  saveTopoMetricGraph(m.graph, dir / (m.name + ".graph.yaml"));
  saveGraphPicture(m.plan.map, m.graph, dir / (m.name + ".png"));
  const nlohmann::json result = {{"map", yaml.string()},
                                 {"graph", (dir / (m.name + ".graph.yaml")).string()},
                                 {"picture", (dir / (m.name + ".png")).string()},
                                 {"rooms", m.plan.rooms.size()},
                                 {"doors", m.plan.doors.size()},
                                 {"nodes", m.graph.numNodes()}};
  if (a.common.json) printJson(result);
  else if (!a.common.quiet) std::cout << "wrote " << yaml.string() << " and its graph (" << m.graph.numNodes() << " nodes)\n";
  return 0;
}

struct GraphArgs {
  CommonOptions common;
  std::string map, check, draft;
  double grid_m = 0.0;
  GraphDraftOptions options;
};

// Drafts a graph from a map or checks one, and draws it over its map for a person to review.
int runGraphCheck(const GraphArgs& a) {
  if (a.common.out.empty()) throw InputError("--out", "an output directory is required");
  if (!(a.grid_m >= 0) || !std::isfinite(a.grid_m) || (a.grid_m > 0 && a.grid_m < 0.01)) {
    throw InputError("--grid", "must be 0 (no grid) or a finite spacing of at least 0.01 m");
  }
  if (a.check.empty() == a.draft.empty()) throw InputError("explore graph", "give exactly one of --draft and --check");
  const OccupancyGrid map = loadMap(a.map);
  ensureDirectory(a.common.out);
  TopoMetricGraph graph;
  if (!a.draft.empty()) {
    graph = draftGraph(map, a.options);
    saveTopoMetricGraph(graph, std::filesystem::path(a.common.out) / a.draft);
  } else {
    graph = loadTopoMetricGraph(a.check, &map);
  }
  const auto png = std::filesystem::path(a.common.out) / "graph.png";
  saveGraphReviewPicture(map, graph, a.grid_m, png);
  const nlohmann::json result = {{"graph", a.check.empty() ? (std::filesystem::path(a.common.out) / a.draft).string() : a.check},
                                 {"nodes", graph.numNodes()},
                                 {"explore_nodes", graph.exploreNodes().size()},
                                 {"edges", graph.edges().size()},
                                 {"picture", png.string()}};
  if (a.common.json) printJson(result);
  else if (!a.common.quiet) std::cout << "wrote " << png.string() << " (" << graph.numNodes() << " nodes)\n";
  return 0;
}

}  // namespace

void registerExploreCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* explore = app.add_subcommand("explore", std::string(systemSummary("explore")));
  explore->require_subcommand(1);

  auto run = std::make_shared<RunArgs>();
  CLI::App* v = registry.addVerb(
      *explore, "run", "Explore a map in simulation with the TSP-guided or the greedy strategy (exit 4: < 99 %)",
      "hnav explore run --map maps/map1.yaml --graph maps/map1.graph.yaml --start 2,2 --strategy tsp --out out/run",
      [run] { return runRun(*run); });
  addExploreFlags(v, run->flags);
  v->add_option("--start", run->start, "Start x,y in metres (map frame)")
      ->required()->delimiter(',')->expected(2)->check(numberIn(-1e7, 1e7));
  v->add_option("--strategy", run->strategy, "tsp | greedy")
      ->check(CLI::IsMember({"tsp", "greedy"}))
      ->capture_default_str();
  v->add_option("--frames", run->frames, "Write DIR/frames/frame_NNNNN.png every N decisions (0: none)")
      ->check(numberIn(0, 1e6))
      ->capture_default_str();
  v->add_option("--node-noise", run->node_noise_m,
                "Gaussian noise (metres) on the graph's node positions, seeded by --seed as a bench run's first start")
      ->check(numberIn(0.0, 1e3))
      ->capture_default_str();
  CommandRegistry::addCommonOptions(v, run->common);

  auto bench = std::make_shared<BenchArgs>();
  v = registry.addVerb(*explore, "bench",
                       "Both strategies from N seeded starts: Table 3.1 statistics and Fig. 3.6/3.7/3.8 (exit 4: failures)",
                       "hnav explore bench --map maps/map1.yaml --graph maps/map1.graph.yaml --starts 10 --out out/bench",
                       [bench] { return runBench(*bench); });
  addExploreFlags(v, bench->flags);
  v->add_option("--starts", bench->starts, "Seeded random start positions")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--noise", bench->noise, "Gaussian noise sigmas (metres) on node positions, e.g. 0,0.5,1,2")
      ->delimiter(',')->check(numberIn(0.0, 1000.0));
  CommandRegistry::addCommonOptions(v, bench->common);

  auto suite = std::make_shared<SuiteArgs>();
  v = registry.addVerb(*explore, "bench-suite",
                       "Both strategies on a seeded family of buildings with person-sketched graphs (and real maps): "
                       "Table 3.1 per map and a pooled paired test (exit 4: failures)",
                       "hnav explore bench-suite --buildings 20 --seed 1 --starts 10 --threads 2 --out suite",
                       [suite] { return runSuiteCommand(*suite); });
  addExploreFlags(v, suite->flags, false);
  v->add_option("--buildings", suite->buildings, "Buildings of the family, seeds --seed, --seed + 1, …")
      ->check(numberIn(0, 100000))->capture_default_str();
  v->add_option("--starts", suite->starts, "Seeded random start positions per map")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--threads", suite->threads, "Worker threads (results do not depend on it)")
      ->check(numberIn(1, 256))->capture_default_str();
  v->add_option("--sigma", suite->sigma, "Extra Gaussian noise (metres) on the sketched node positions per run")
      ->check(numberIn(0.0, 100.0))->capture_default_str();
  v->add_option("--noise-oracle", suite->noise_oracle,
                "Diagnosis only: the part of the TSP-guided run given the noise-free sketch under --sigma "
                "(none, first-tour: start node and first tour; positions: the nodes' places for the frontier "
                "assignment, edge checks and map metric)")
      ->check(CLI::IsMember({"none", "first-tour", "positions"}))
      ->capture_default_str();
  v->add_option("--resolution", suite->resolution, "Metres per cell of the generated buildings")
      ->check(numberIn(0.01, 0.1))->capture_default_str();
  v->add_option("--sketch-sigma", suite->sketch.position_sigma_m, "The person's node placement error, metres")
      ->check(numberIn(0.0, 100.0))->capture_default_str();
  v->add_option("--sketch-missing", suite->sketch.missing_edge_probability, "Chance that a line is forgotten")
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  v->add_option("--sketch-extra", suite->sketch.extra_edge_probability, "Chance of an extra line at a node")
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  v->add_option("--real-map", suite->real_maps, "A real map (map_server YAML) to add, sketched from --real-graph");
  v->add_option("--real-graph", suite->real_graphs, "The hand-made graph of the --real-map at the same position");
  CommandRegistry::addCommonOptions(v, suite->common);

  auto graph = std::make_shared<GraphArgs>();
  v = registry.addVerb(*explore, "graph", "Draft a graph from a map (--draft) or draw one over its map for review (--check)",
                       "hnav explore graph --map maps/intel.yaml --check data/graphs/intel.graph.yaml --grid 2 --out out/g",
                       [graph] { return runGraphCheck(*graph); });
  v->add_option("--map", graph->map, "map_server YAML file")->required();
  v->add_option("--check", graph->check, "Graph YAML to draw over the map");
  v->add_option("--draft", graph->draft, "Draft a graph into --out/NAME (e.g. intel.graph.yaml)");
  v->add_option("--spacing", graph->options.spacing_m, "Draft: least distance between nodes, metres")
      ->check(numberIn(0.1, 1e4))->capture_default_str();
  v->add_option("--coverage", graph->options.coverage_m, "Draft: most path distance from any free cell to a node")
      ->check(numberIn(0.1, 1e4))->capture_default_str();
  v->add_option("--grid", graph->grid_m, "Coordinate grid spacing in metres (0: none)")
      ->check(numberIn(0.0, 1000.0))->capture_default_str();
  CommandRegistry::addCommonOptions(v, graph->common, true, false);

  auto gen = std::make_shared<GenerateArgs>();
  v = registry.addVerb(*explore, "generate", "Write artificial map 1–4 of Fig. 3.4 (seeded) with its graph",
                       "hnav explore generate --index 2 --seed 1 --out maps", [gen] { return runGenerate(*gen); });
  v->add_option("--index", gen->index, "Which map: 1 tree, 2 loops, 3 large rooms, 4 long building")
      ->check(numberIn(1, 4))->capture_default_str();
  v->add_option("--resolution", gen->resolution, "Metres per cell")->check(numberIn(0.01, 0.15))->capture_default_str();
  CommandRegistry::addCommonOptions(v, gen->common);
}

}  // namespace hnav::cli
