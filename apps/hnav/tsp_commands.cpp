// `hnav tsp solve` and `hnav tsp bench`: flags map one-to-one onto hnav::tsp options; the library does the work.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/tsp/benchmark.hpp"
#include "hnav/tsp/solver.hpp"
#ifdef HNAV_HAVE_VIZ
#include "hnav/tsp/tour_picture.hpp"
#endif
#include "hnav/tsp/tsplib.hpp"

namespace hnav::cli {
namespace {

std::string formatValue(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

/// Throws InputError(option) unless value is a number of seconds in (0, kMaxTimeLimitSeconds].
void requireSeconds(const char* option, double value) {
  if (!(value > 0.0 && value <= tsp::kMaxTimeLimitSeconds)) {
    throw InputError(option, "must be a number of seconds in (0, 1e7], got " + formatValue(value));
  }
}

/// Throws InputError(option) unless lo ≤ value ≤ hi.
void requireRange(const char* option, long value, long lo, long hi) {
  if (value < lo || value > hi) {
    throw InputError(option, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                                 std::to_string(value));
  }
}

struct SolveArgs {
  std::string file;
  bool exact = false;
  bool heuristic = false;
  double time_limit_s = 600.0;
  int start = 0;
  bool open = false;
  std::optional<int> end;
  int threads = 1;
  CommonOptions common;
};

int runSolve(const SolveArgs& a) {
  requireSeconds("--time-limit", a.time_limit_s);
  requireRange("--threads", a.threads, 1, tsp::kMaxThreads);
  tsp::TspProblem problem = tsp::readTsplib(a.file);
  problem.setName(std::filesystem::path(a.file).stem().string());  // output files are named after the input
  if (a.open) {
    problem.setOpenPath(a.start);
  } else if (a.end) {
    problem.setFixedEnds(a.start, *a.end);
  } else {
    problem.setClosedTour(a.start);
  }
  tsp::TspSolverOptions options;
  options.method = a.exact ? tsp::SolveMethod::kExact
                   : a.heuristic ? tsp::SolveMethod::kHeuristic
                                 : tsp::SolveMethod::kAuto;
  options.time_limit_s = a.time_limit_s;
  options.seed = a.common.seed;
  options.threads = a.threads;
  options.tune_allocator = true;  // the CLI owns its process, so it may change glibc's malloc settings
  std::string why;
  if (!options.isValid(&why)) throw InputError("tsp solve options", why);
  auto progress = makeProgress(a.common);
  const tsp::TspSummary summary = tsp::TspSolver::solve(problem, options, progress.get());
  if (!a.common.out.empty()) {
    const std::filesystem::path dir(a.common.out);
    ensureDirectory(dir);
    tsp::writeTour(dir / (summary.name + ".tour"), summary.name, summary.tour, summary.length);
    writeJsonAtomic(dir / (summary.name + ".json"), summary.toJson());
#ifdef HNAV_HAVE_VIZ
    if (!problem.coordinates().empty()) tsp::writeTourPicture(problem, summary.tour, dir / (summary.name + ".png"));
#endif
  }
  if (a.common.json) {
    printJson(summary.toJson());
  } else if (!a.common.quiet) {
    std::cout << summary.briefReport() << "\n";
  }
  return 0;
}

struct BenchArgs {
  std::string dir;
  std::string optima;
  double time_limit_s = 600.0;
  int max_cities = tsp::kMaxCities;
  std::string concorde;
  CommonOptions common;
};

int runBench(const BenchArgs& a) {
  requireSeconds("--time-limit", a.time_limit_s);
  if (a.max_cities < 1) throw InputError("--max-cities", "must be at least 1, got " + std::to_string(a.max_cities));
  if (!a.concorde.empty() && !tsp::isExecutableFile(a.concorde)) {
    throw InputError(a.concorde, "not an executable file (--concorde)");
  }
  tsp::BenchmarkOptions options;
  options.optima = a.optima;
  options.concorde = a.concorde;
  options.solver.time_limit_s = a.time_limit_s;
  options.solver.seed = a.common.seed;
  options.solver.tune_allocator = true;  // the CLI owns its process, so it may change glibc's malloc settings
  options.lk.seed = a.common.seed;
  options.max_cities = std::min(a.max_cities, tsp::kMaxCities);  // no instance is larger
  std::string why;
  if (!options.isValid(&why)) throw InputError("tsp bench options", why);
  auto progress = makeProgress(a.common);
  const auto rows = tsp::runTsplibBenchmark(a.dir, options, progress.get());
  const std::string table = tsp::benchmarkToMarkdown(rows);
  if (!a.common.out.empty()) {
    const std::filesystem::path dir(a.common.out);
    ensureDirectory(dir);
    writeJsonAtomic(dir / "tsp_bench.json", tsp::benchmarkToJson(rows));
    writeFileAtomic(dir / "tsp_bench.md", table);
  }
  if (a.common.json) {
    printJson(tsp::benchmarkToJson(rows));
  } else if (!a.common.quiet) {
    std::cout << table;
  }
  const auto failures = tsp::benchmarkFailures(rows);
  for (const auto& f : failures) std::cerr << "hnav: tsp bench failed: " << f << "\n";
  return failures.empty() ? 0 : 4;  // 4: the benchmark ran but a certified length is wrong
}

}  // namespace

void registerTspCommands(CLI::App& app, CommandRegistry& registry) {
  auto* tsp = app.add_subcommand("tsp", std::string(systemSummary("tsp")));
  tsp->require_subcommand(1);

  auto solve = std::make_shared<SolveArgs>();
  CLI::App* s = registry.addVerb(*tsp, "solve", "Solve one TSPLIB instance (.tsp/.atsp), proving optimality",
                                 "hnav tsp solve ../shared/data/tsplib/kroA100.tsp --json --out out/kroA100",
                                 [solve] { return runSolve(*solve); });
  s->add_option("FILE", solve->file, "TSPLIB instance")->required();
  auto* exact = s->add_flag("--exact", solve->exact, "Branch-and-cut to a proof of optimality");
  auto* heuristic = s->add_flag("--heuristic", solve->heuristic, "Lin-Kernighan only (no proof)");
  exact->excludes(heuristic);
  // Numeric values are range-checked by the verb (exit 1 with the option's name), not by CLI11 (exit 2).
  s->add_option("--time-limit", solve->time_limit_s,
                "Wall-clock limit in seconds, at most 1e7 (best tour, bound and gap after)");
  s->add_option("--start", solve->start, "Start city (0-based)");
  auto* open = s->add_flag("--open", solve->open, "Open path from the start city to any end");
  auto* end = s->add_option("--end", solve->end, "Path from the start city to this end city (0-based)");
  open->excludes(end);
  s->add_option("--threads", solve->threads, "Parallel Lin-Kernighan restarts (1..256), best tour wins (default 1)");
  CommandRegistry::addCommonOptions(s, solve->common);

  auto bench = std::make_shared<BenchArgs>();
  CLI::App* b = registry.addVerb(*tsp, "bench",
                                 "Solve every instance of a directory; table of optimum, our length, proof, times, "
                                 "LK gap, Concorde run here (--concorde) and Concorde's reference times from issue 3; "
                                 "exit 4 when a proved length differs from a known optimum or from Concorde's",
                                 "hnav tsp bench ../shared/data/tsplib --optima ../shared/data/tsplib/optima.txt",
                                 [bench] { return runBench(*bench); });
  b->add_option("DIR", bench->dir, "Directory of TSPLIB instances")->required();
  b->add_option("--optima", bench->optima, "File of 'name optimum' lines (default DIR/optima.txt)");
  b->add_option("--time-limit", bench->time_limit_s, "Per-instance wall-clock limit in seconds, at most 1e7");
  b->add_option("--max-cities", bench->max_cities, "Skip larger instances");
  b->add_option("--concorde", bench->concorde,
                "A Concorde binary to run on every symmetric instance right after ours (CPU time and length "
                "compared in the same run)");
  CommandRegistry::addCommonOptions(b, bench->common);
}

}  // namespace hnav::cli
