// hnav.tsp: TspSolver::solve on planar points, a cost matrix or a TSPLIB file, as `hnav tsp solve` calls it.

#include "bindings.hpp"
#include "convert.hpp"
#include "hnav/core/error.hpp"
#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"

namespace hnav::python {
namespace {

using tsp::SolveMethod;
using tsp::TspSolverOptions;
using tsp::TspSummary;

SolveMethod parseMethod(const std::string& text) {
  if (text == "exact") return SolveMethod::kExact;
  if (text == "heuristic") return SolveMethod::kHeuristic;
  if (text == "auto") return SolveMethod::kAuto;
  throw InputError("method", "must be exact, heuristic or auto, got '" + text + "'");
}

/// The problem from exactly one of points, matrix and file.
tsp::TspProblem problemFrom(const py::object& points, const py::object& matrix, const py::object& file) {
  const int given = static_cast<int>(!points.is_none()) + static_cast<int>(!matrix.is_none()) +
                    static_cast<int>(!file.is_none());
  if (given != 1) throw InputError("solve", "give exactly one of points=, matrix= and file=");
  if (!points.is_none()) return tsp::TspProblem::fromPoints(pointsFromArray(points, "points"));
  if (!file.is_none()) {
    const std::string path = pathString(file);
    tsp::TspProblem problem = tsp::readTsplib(path);
    problem.setName(std::filesystem::path(path).stem().string());
    return problem;
  }
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(matrix);
  if (!a || a.ndim() != 2 || a.shape(0) != a.shape(1) || a.shape(0) < 1) {
    throw InputError("matrix", "must be a square (n, n) array of costs");
  }
  if (a.shape(0) > tsp::kMaxCities) {
    throw InputError("matrix", "has " + std::to_string(a.shape(0)) + " cities; at most " +
                                   std::to_string(tsp::kMaxCities));
  }
  std::vector<double> costs(a.data(), a.data() + a.size());
  return tsp::TspProblem::fromMatrix(static_cast<int>(a.shape(0)), std::move(costs), "matrix");
}

TspSummary solve(const py::object& points, const py::object& matrix, const py::object& file,
                 const py::object& exact, const py::object& time_limit, int start, bool open,
                 const py::object& end, const py::object& seed, const py::object& options) {
  tsp::TspProblem problem = problemFrom(points, matrix, file);
  if (open && !end.is_none()) throw InputError("open", "an open path has no fixed end (give open= or end=)");
  if (start < 0 || start >= problem.size()) {
    throw InputError("start", "must be a city in 0.." + std::to_string(problem.size() - 1));
  }
  if (open) {
    problem.setOpenPath(start);
  } else if (!end.is_none()) {
    problem.setFixedEnds(start, end.cast<int>());
  } else {
    problem.setClosedTour(start);
  }
  TspSolverOptions o = options.is_none() ? TspSolverOptions{} : options.cast<TspSolverOptions>();
  if (!exact.is_none()) o.method = exact.cast<bool>() ? SolveMethod::kExact : SolveMethod::kHeuristic;
  if (!time_limit.is_none()) o.time_limit_s = time_limit.cast<double>();
  if (!seed.is_none()) o.seed = seed.cast<std::uint64_t>();
  requireValid(o, "tsp options");
  py::gil_scoped_release release;
  return tsp::TspSolver::solve(problem, o);
}

}  // namespace

void bindTsp(py::module_& parent) {
  py::module_ m = parent.def_submodule("tsp", "Exact (certified) and Lin-Kernighan TSP / ATSP tours (ch. 3.3, 5.6).");
  Record<TspSolverOptions>(m, "Options", "Every knob of the TSP solver (TspSolverOptions), with its default.")
      .property(
          "method", [](const TspSolverOptions& o) { return tsp::toString(o.method); },
          [](TspSolverOptions& o, const std::string& text) { o.method = parseMethod(text); },
          "'exact' (branch-and-cut to a proof), 'heuristic' (Lin-Kernighan only) or 'auto' (exact up to "
          "auto_exact_max_cities)")
      .field("time_limit_s", &TspSolverOptions::time_limit_s, "Wall-clock limit of the whole solve, seconds")
      .field("seed", &TspSolverOptions::seed, "Seed of the heuristic's kicks")
      .field("threads", &TspSolverOptions::threads, "Parallel Lin-Kernighan restarts (1..256)")
      .field("lk_time_limit_s", &TspSolverOptions::lk_time_limit_s, "Lin-Kernighan seconds, -1 automatic")
      .field("lk_kicks", &TspSolverOptions::lk_kicks, "Lin-Kernighan kicks, -1 automatic")
      .field("auto_exact_max_cities", &TspSolverOptions::auto_exact_max_cities, "'auto' is exact up to this size")
      .field("blossom_cuts", &TspSolverOptions::blossom_cuts, "Separate blossom combs")
      .finish()
      .def("is_valid", [](const TspSolverOptions& o) {
        std::string why;
        const bool ok = o.isValid(&why);
        return py::make_tuple(ok, why);
      }, "(True, '') or (False, the reason).");

  Record<TspSummary>(m, "Summary", "What the solver did and found (TspSummary).")
      .readonly("name", &TspSummary::name, "Problem name")
      .readonly("n", &TspSummary::n, "Cities")
      .readonly("kind", &TspSummary::kind, "'closed', 'open' or 'fixed-ends'")
      .computed("tour", [](const TspSummary& s) { return indicesToArray(s.tour); },
                "Visiting order (0-based int64 array), from the start city")
      .readonly("length", &TspSummary::length, "Route length of the tour")
      .readonly("lower_bound", &TspSummary::lower_bound, "Proved lower bound on every route")
      .readonly("gap", &TspSummary::gap, "(length - lower_bound) / length")
      .readonly("optimal", &TspSummary::optimal, "True only when the bound proves the tour optimal")
      .readonly("nodes", &TspSummary::nodes, "Branch-and-bound nodes")
      .readonly("cuts", &TspSummary::cuts, "Cuts added to the LP")
      .readonly("seconds", &TspSummary::seconds, "Wall-clock seconds")
      .readonly("lk_length", &TspSummary::lk_length, "Length of the first Lin-Kernighan tour")
      .readonly("method", &TspSummary::method, "Method run: 'exact' or 'heuristic'")
      .computed("termination", [](const TspSummary& s) { return tsp::toString(s.termination); },
                "'optimal', 'time_limit', 'heuristic' or 'lp_failure'")
      .finish([](const TspSummary& s) { return s.toJson(); })
      .def("brief_report", &TspSummary::briefReport, "Two lines for people: length, bound, gap, proof, time.");

  m.def("solve", &solve, py::kw_only(), py::arg("points") = py::none(), py::arg("matrix") = py::none(),
        py::arg("file") = py::none(), py::arg("exact") = py::none(), py::arg("time_limit") = py::none(),
        py::arg("start") = 0, py::arg("open") = false, py::arg("end") = py::none(), py::arg("seed") = py::none(),
        py::arg("options") = py::none(),
        "Solves one instance given as points= (an (n, 2) array, Euclidean costs), matrix= (an (n, n) array, "
        "symmetric or not) or file= (TSPLIB .tsp/.atsp). exact=True proves optimality, False runs Lin-Kernighan "
        "only, None (default) is exact up to 1000 cities. time_limit in seconds; start city; open=True for a path "
        "ending anywhere, end=k for a path to city k; seed; options= an hnav.tsp.Options for the other knobs (the "
        "keywords override it). Returns an hnav.tsp.Summary.");
}

}  // namespace hnav::python
