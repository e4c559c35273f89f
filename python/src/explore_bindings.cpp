// hnav.explore: topo-metric graphs, one simulated exploration run (`hnav explore run`) and the Table 3.1
// benchmark of both strategies from seeded starts (`hnav explore bench`), making the same library calls.

#include "explore_bindings.hpp"

#include "bindings.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/benchmark.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::python {
namespace {

using namespace hnav::explore;

/// One run as `hnav explore run` reports it: the simulator's summary, the start, the TSP time and the first tour.
struct RunResult {
  SimulationSummary run;
  Eigen::Vector2d start{0.0, 0.0};
  double tsp_seconds = 0.0;
  std::vector<int> initial_walk;  ///< node indices of the first tour's walk (empty for greedy)

  /// result.json of the CLI without the file names: the summary, start and tsp_seconds.
  nlohmann::json toJson() const {
    nlohmann::json j = run.toJson();
    j["start"] = {start.x(), start.y()};
    j["tsp_seconds"] = tsp_seconds;
    return j;
  }
};

/// A map argument: an hnav.map.Map or the path of a map_server YAML file.
OccupancyGrid mapArgument(const py::handle& map) {
  if (py::isinstance<OccupancyGrid>(map)) return map.cast<OccupancyGrid>();
  return loadMap(pathString(map));
}

/// A graph argument: an hnav.explore.Graph or the path of a graph YAML file (its nodes checked against `map`).
TopoMetricGraph graphArgument(const py::handle& graph, const OccupancyGrid& map) {
  if (py::isinstance<TopoMetricGraph>(graph)) return graph.cast<TopoMetricGraph>();
  return loadTopoMetricGraph(pathString(graph), &map);
}

/// The options as the CLI completes them: return_to_start shared by the simulator and the tour.
void completeOptions(SimulatorOptions& simulator, TourGuidedOptions& tour) {
  tour.tour.return_to_start = simulator.return_to_start;
  requireValid(simulator, "simulator options");
  requireValid(tour, "tour options");
}

/// The greedy baseline's weights: the tour's eq. 3.1 weights without α4.
FrontierCostWeights greedyWeights(const TourGuidedOptions& tour) {
  FrontierCostWeights w = tour.weights;
  w.alpha4 = 0.0;
  return w;
}

RunResult run(const py::object& map_arg, const py::object& graph_arg, const py::object& start_arg,
              const std::string& strategy_name, const py::object& options, const py::object& tour_options,
              std::uint64_t seed) {
  const OccupancyGrid map = mapArgument(map_arg);
  const TopoMetricGraph graph = graphArgument(graph_arg, map);
  RunResult result;
  result.start = pointFrom(start_arg, "start");
  SimulatorOptions simulator = options.is_none() ? SimulatorOptions{} : options.cast<SimulatorOptions>();
  TourGuidedOptions tour = tour_options.is_none() ? TourGuidedOptions{} : tour_options.cast<TourGuidedOptions>();
  completeOptions(simulator, tour);
  tour.tour.tsp.seed = seed;
  std::unique_ptr<ExplorationStrategy> strategy;
  TourGuided* guided = nullptr;
  if (strategy_name == "tsp") {
    auto g = std::make_unique<TourGuided>(graph, tour);
    guided = g.get();
    strategy = std::move(g);
  } else if (strategy_name == "greedy") {
    strategy = std::make_unique<GreedyFrontier>(greedyWeights(tour));
  } else {
    throw InputError("strategy", "must be 'tsp' or 'greedy', got '" + strategy_name + "'");
  }
  {
    py::gil_scoped_release release;
    result.run = simulateExploration(map, result.start, *strategy, simulator);
  }
  if (guided != nullptr) {
    result.tsp_seconds = guided->tspSeconds();
    result.initial_walk = guided->initialTour().walk;
  }
  return result;
}

BenchmarkSummary bench(const py::object& map_arg, const py::object& graph_arg, int starts, std::uint64_t seed,
                       const py::object& options, const py::object& tour_options, double noise_sigma_m) {
  const OccupancyGrid map = mapArgument(map_arg);
  const TopoMetricGraph graph = graphArgument(graph_arg, map);
  BenchmarkOptions o;
  o.starts = starts;
  o.seed = seed;
  o.simulator = options.is_none() ? SimulatorOptions{} : options.cast<SimulatorOptions>();
  o.tour_guided = tour_options.is_none() ? TourGuidedOptions{} : tour_options.cast<TourGuidedOptions>();
  completeOptions(o.simulator, o.tour_guided);
  o.greedy_weights = greedyWeights(o.tour_guided);
  o.node_noise_sigma_m = noise_sigma_m;
  py::gil_scoped_release release;
  return runBenchmark(map, graph, o);
}

/// Adds an edge between node indices, refusing unknown ones as bad input.
void addEdge(TopoMetricGraph& g, int a, int b, double length_m) {
  if (a < 0 || b < 0 || a >= g.numNodes() || b >= g.numNodes() || a == b) {
    throw InputError("edge", "must join two different node indices in 0.." + std::to_string(g.numNodes() - 1));
  }
  g.addEdge(a, b, length_m);
}

void bindGraph(py::module_& m) {
  py::class_<TopoMetricGraph>(m, "Graph",
                              "The user's topo-metric graph (ch. 3.3.1): nodes with positions (metres) and labels "
                              "'explore' or 'skip', undirected edges with lengths (metres).")
      .def(py::init<>(), "An empty graph; add_node and add_edge fill it.")
      .def(
          "add_node",
          [](TopoMetricGraph& g, int id, const py::object& position, const std::string& label,
             const std::string& name) {
            GraphNode node;
            node.id = id;
            node.position = pointFrom(position, "position");
            if (label != "explore" && label != "skip") throw InputError("label", "must be 'explore' or 'skip'");
            node.label = label == "skip" ? NodeLabel::kSkip : NodeLabel::kExplore;
            node.name = name;
            return g.addNode(node);
          },
          py::arg("id"), py::arg("position"), py::arg("label") = "explore", py::arg("name") = "",
          "Adds a node (a unique id, (x, y) in metres) and returns its index.")
      .def("add_edge", &addEdge, py::arg("a"), py::arg("b"), py::arg("length_m") = -1.0,
           "Joins nodes by index; a negative length means their Euclidean distance.")
      .def_property_readonly("num_nodes", &TopoMetricGraph::numNodes, "Number of nodes.")
      .def_property_readonly("positions", [](const TopoMetricGraph& g) { return pointsToArray(g.positions()); },
                             "(n, 2) node positions, metres.")
      .def_property_readonly(
          "ids",
          [](const TopoMetricGraph& g) {
            std::vector<int> ids;
            for (const GraphNode& n : g.nodes()) ids.push_back(n.id);
            return indicesToArray(ids);
          },
          "The user's node ids, by index.")
      .def_property_readonly(
          "labels",
          [](const TopoMetricGraph& g) {
            py::list labels;
            for (const GraphNode& n : g.nodes()) labels.append(toString(n.label));
            return labels;
          },
          "'explore' or 'skip' per node.")
      .def_property_readonly(
          "edges",
          [](const TopoMetricGraph& g) {
            py::array_t<double> out({static_cast<py::ssize_t>(g.edges().size()), py::ssize_t{3}});
            auto view = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < g.edges().size(); ++i) {
              const auto k = static_cast<py::ssize_t>(i);
              view(k, 0) = g.edges()[i].a;
              view(k, 1) = g.edges()[i].b;
              view(k, 2) = g.edges()[i].length_m;
            }
            return out;
          },
          "(m, 3) rows of node index a, node index b, length in metres.")
      .def("save", [](const TopoMetricGraph& g, const py::object& path) { saveTopoMetricGraph(g, pathString(path)); },
           py::arg("path"), "Writes the graph YAML of docs/formats.md.")
      .def("__repr__", [](const TopoMetricGraph& g) {
        return "hnav.explore.Graph(" + std::to_string(g.numNodes()) + " nodes, " +
               std::to_string(g.edges().size()) + " edges)";
      });
  m.def(
      "load_graph",
      [](const py::object& path, const py::object& map) {
        if (map.is_none()) return loadTopoMetricGraph(pathString(path));
        const OccupancyGrid grid = mapArgument(map);
        return loadTopoMetricGraph(pathString(path), &grid);
      },
      py::arg("path"), py::arg("map") = py::none(),
      "Reads a graph YAML file; with map= every node must lie inside that map.");
  m.def(
      "artificial_map",
      [](int index, std::uint64_t seed, double resolution) {
        ArtificialMap a = makeArtificialMap(index, seed, resolution);
        return py::make_tuple(std::move(a.plan.map), std::move(a.graph));
      },
      py::arg("index"), py::arg("seed") = 1, py::arg("resolution") = 0.05,
      "Map 1..4 of Fig. 3.4 (seeded) and the graph a person would draw for it, as (hnav.map.Map, Graph); "
      "`hnav explore generate` writes the same.");
}

}  // namespace

void bindExplore(py::module_& parent) {
  py::module_ m = parent.def_submodule("explore", "Exploration guided by a topo-metric graph and a TSP tour (ch. 3).");
  bindGraph(m);
  bindExploreOptions(m);
  Record<RunResult>(m, "RunResult", "What one exploration run did (SimulationSummary, the start, the TSP time).")
      .computed("strategy", [](const RunResult& r) { return r.run.strategy; }, "'tsp' or 'greedy'")
      .computed("travelled_m", [](const RunResult& r) { return r.run.travelled_m; }, "Path length, return included")
      .computed("explored_fraction", [](const RunResult& r) { return r.run.explored_fraction; },
                "Observed share of the reachable free space")
      .computed("reachable_area_m2", [](const RunResult& r) { return r.run.reachable_area_m2; }, "Its area")
      .computed("decisions", [](const RunResult& r) { return r.run.decisions; }, "Decisions taken (1 Hz)")
      .computed("simulated_s", [](const RunResult& r) { return r.run.simulated_s; }, "Simulated seconds")
      .computed("termination", [](const RunResult& r) { return r.run.termination; },
                "'no_frontiers' or 'time_limit'")
      .computed("success", [](const RunResult& r) { return r.run.success; },
                "No frontier left and the explored fraction reached the threshold")
      .computed("tsp_seconds", [](const RunResult& r) { return r.tsp_seconds; }, "Time in the TSP solver")
      .computed("trajectory", [](const RunResult& r) { return pointsToArray(r.run.trajectory); },
                "(k, 2) executed positions, metres, start first")
      .computed(
          "progress",
          [](const RunResult& r) {
            std::vector<Eigen::Vector2d> samples;
            for (const ProgressSample& s : r.run.progress) samples.push_back({s.travelled_m, s.explored_m2});
            return pointsToArray(samples);
          },
          "(k, 2) rows of metres travelled and square metres explored (Fig. 3.8)")
      .computed("final_map", [](const RunResult& r) { return r.run.final_map; }, "The robot's map at the end")
      .computed("tour", [](const RunResult& r) { return indicesToArray(r.initial_walk); },
                "Node indices of the first tour's walk (empty for greedy)")
      .finish([](const RunResult& r) { return r.toJson(); });

  Record<BenchmarkSummary>(m, "BenchSummary", "Table 3.1 for one map: both strategies from seeded starts.")
      .readonly("mean_greedy_m", &BenchmarkSummary::mean_greedy_m, "Mean greedy path, metres")
      .readonly("mean_tsp_m", &BenchmarkSummary::mean_tsp_m, "Mean TSP-guided path, metres")
      .readonly("gain_percent", &BenchmarkSummary::gain_percent, "100 * mean(greedy - tsp) / mean(greedy)")
      .computed("p_value", [](const BenchmarkSummary& s) { return s.test.p_value; }, "Paired two-sided t-test")
      .readonly("explored_fraction_min", &BenchmarkSummary::explored_fraction_min, "Least explored share")
      .readonly("failures", &BenchmarkSummary::failures, "Runs that did not succeed")
      .computed(
          "starts",
          [](const BenchmarkSummary& s) {
            std::vector<Eigen::Vector2d> starts;
            for (const BenchmarkRun& r : s.runs) starts.push_back(r.start);
            return pointsToArray(starts);
          },
          "(k, 2) start positions, metres")
      .computed(
          "travelled_m",
          [](const BenchmarkSummary& s) {
            std::vector<Eigen::Vector2d> rows;
            for (const BenchmarkRun& r : s.runs) rows.push_back({r.greedy.travelled_m, r.tsp.travelled_m});
            return pointsToArray(rows);
          },
          "(k, 2) rows of greedy and TSP-guided path lengths per start, metres")
      .finish([](const BenchmarkSummary& s) { return s.toJson(); });

  m.def("run", &run, py::arg("map"), py::arg("graph"), py::arg("start"), py::kw_only(), py::arg("strategy") = "tsp",
        py::arg("options") = py::none(), py::arg("tour_options") = py::none(), py::arg("seed") = 1,
        "One simulated exploration of `map` (an hnav.map.Map or a map YAML path; only free cells are free) from "
        "start (x, y) metres, guided by `graph` (an hnav.explore.Graph or a graph YAML path) with strategy 'tsp', "
        "or the nearest frontier with 'greedy'. options: SimulatorOptions, tour_options: TourOptions, seed: the "
        "TSP's. Returns a RunResult; the same inputs give what `hnav explore run` prints.");
  m.def(
      "random_starts",
      [](const py::object& map_arg, const py::object& graph_arg, int count, std::uint64_t seed) {
        if (count < 1 || count > 100000) throw InputError("count", "must be in 1..100000");
        const OccupancyGrid map = mapArgument(map_arg);
        return pointsToArray(randomStarts(map, graphArgument(graph_arg, map), count, seed));
      },
      py::arg("map"), py::arg("graph"), py::arg("count") = 1, py::arg("seed") = 1,
      "(count, 2) seeded start positions, metres: free cells at least 0.5 m from walls in the free region that "
      "holds most explore-nodes (the benchmark's starts).");
  m.def("bench", &bench, py::arg("map"), py::arg("graph"), py::kw_only(), py::arg("starts") = 10,
        py::arg("seed") = 1, py::arg("options") = py::none(), py::arg("tour_options") = py::none(),
        py::arg("noise_sigma_m") = 0.0,
        "Both strategies from `starts` seeded start positions (`hnav explore bench`); returns a BenchSummary.");
}

}  // namespace hnav::python
