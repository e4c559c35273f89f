#include "hnav/tsp/benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/tsp/tsplib.hpp"

namespace hnav::tsp {

std::map<std::string, double> readOptima(const std::filesystem::path& file) {
  const std::string text = readFile(file);
  std::istringstream in(text);
  std::string line;
  std::map<std::string, double> out;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream fields(line);
    std::string name;
    if (!(fields >> name) || name[0] == '#') continue;
    double value = 0.0;
    std::string rest;
    if (!(fields >> value) || (fields >> rest)) {
      throw InputError(file.string(), "expected 'name optimum', found '" + line + "'", line_no);
    }
    if (!std::isfinite(value) || value < 0.0) {
      throw InputError(file.string(), "the optimum of '" + name + "' must be a finite number ≥ 0", line_no);
    }
    if (out.count(name) != 0) throw InputError(file.string(), "'" + name + "' is listed twice", line_no);
    out[name] = value;
  }
  return out;
}

std::optional<double> concordeReferenceSeconds(const std::string& name) {
  static const std::map<std::string, double> kConcorde{{"kroA100", 0.10}, {"ch130", 0.25},  {"a280", 0.49},
                                                       {"kroA200", 0.52}, {"d198", 1.8},    {"lin318", 1.6},
                                                       {"pcb442", 11.6}};
  const auto it = kConcorde.find(name);
  if (it == kConcorde.end()) return std::nullopt;
  return it->second;
}

bool BenchmarkOptions::isValid(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  std::string inner;
  if (!solver.isValid(&inner)) return fail("solver: " + inner);
  if (!lk.isValid(&inner)) return fail("lk: " + inner);
  if (max_cities < 1 || max_cities > kMaxCities) return fail("max_cities must be in 1.." + std::to_string(kMaxCities));
  if (!concorde.empty() && !isExecutableFile(concorde)) {
    return fail("concorde: " + concorde.string() + " is not an executable file");
  }
  return true;
}

namespace {

/// Runs the user's Concorde on one instance into the row (or says why it was not run).
void compareWithConcorde(const std::filesystem::path& binary, const TspProblem& p, double time_limit_s,
                         BenchmarkRow& row) {
  if (!p.symmetric()) {
    row.concorde_skipped = "asymmetric: Concorde solves symmetric instances only";
  } else if (!p.integerCosts()) {
    row.concorde_skipped = "real-valued costs: Concorde takes integers only";
  } else if (largestCost(p) > kConcordeMaxCost) {
    row.concorde_skipped = "a cost above 2^31 - 1: Concorde's edge lengths are 32-bit ints";
  } else {
    row.concorde = runConcorde(binary, p, time_limit_s);
    // Concorde prints the length with two decimals.
    row.concorde_matches = std::abs(row.concorde->length - row.length) <= 0.005 + 1e-9 * std::abs(row.length);
  }
}

}  // namespace

std::vector<BenchmarkRow> runTsplibBenchmark(const std::filesystem::path& dir, const BenchmarkOptions& options,
                                             Progress* progress) {
  if (!options.concorde.empty() && !isExecutableFile(options.concorde)) {
    throw InputError(options.concorde.string(), "not an executable file (--concorde)");
  }
  std::string why;
  if (!options.isValid(&why)) throw InputError("BenchmarkOptions", why);
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string(), "not a directory");
  std::filesystem::path optima_file = options.optima;
  if (optima_file.empty() && std::filesystem::exists(dir / "optima.txt")) optima_file = dir / "optima.txt";
  const auto optima = optima_file.empty() ? std::map<std::string, double>{} : readOptima(optima_file);
  std::vector<std::pair<int, TspProblem>> problems;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (ext != ".tsp" && ext != ".atsp") continue;
    TspProblem p = readTsplib(entry.path());
    p.setName(entry.path().stem().string());  // optima files are keyed by file name (NAME may say "x.tsp")
    if (p.size() <= options.max_cities) problems.emplace_back(p.size(), std::move(p));
  }
  std::sort(problems.begin(), problems.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.name() < b.second.name();
  });
  std::vector<BenchmarkRow> rows;
  TspSolverOptions solver = options.solver;
  solver.method = SolveMethod::kExact;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const TspProblem& p = problems[i].second;
    if (progress != nullptr) progress->update(static_cast<double>(i) / problems.size(), p.name());
    BenchmarkRow row;
    row.name = p.name();
    row.n = p.size();
    if (const auto it = optima.find(p.name()); it != optima.end()) row.known_optimum = it->second;
    const TspSummary s = TspSolver::solve(p, solver);
    row.length = s.length;
    row.lower_bound = s.lower_bound;
    row.proved = s.optimal;
    row.seconds = s.seconds;
    row.cpu_seconds = s.cpu_seconds;
    row.nodes = s.nodes;
    row.cuts = s.cuts;
    if (row.known_optimum) {
      row.matches_optimum = std::abs(s.length - *row.known_optimum) <= 1e-9 * std::max(1.0, *row.known_optimum);
    }
    if (!options.concorde.empty()) compareWithConcorde(options.concorde, p, solver.time_limit_s, row);
    const double reference = row.known_optimum ? *row.known_optimum : s.length;
    const LinKernighanResult lk = linKernighan(p, options.lk);
    row.lk_length = lk.length;
    row.lk_seconds = lk.seconds;
    row.lk_gap = reference > 0.0 ? (lk.length - reference) / reference : 0.0;
    row.reference_concorde_cpu_seconds = concordeReferenceSeconds(p.name());
    rows.push_back(row);
  }
  if (progress != nullptr) progress->finish();
  return rows;
}

std::vector<std::string> benchmarkFailures(const std::vector<BenchmarkRow>& rows) {
  std::vector<std::string> out;
  char buf[512];
  for (const auto& r : rows) {
    if (r.proved && r.matches_optimum == false) {
      std::snprintf(buf, sizeof buf, "%s: proved length %.17g differs from the known optimum %.17g", r.name.c_str(),
                    r.length, *r.known_optimum);
      out.emplace_back(buf);
    }
    if (r.proved && r.concorde_matches == false) {
      std::snprintf(buf, sizeof buf, "%s: proved length %.17g differs from Concorde's %.2f", r.name.c_str(), r.length,
                    r.concorde->length);
      out.emplace_back(buf);
    }
  }
  return out;
}

nlohmann::json benchmarkToJson(const std::vector<BenchmarkRow>& rows) {
  auto optional = [](const auto& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json j;
    j["name"] = r.name;
    j["n"] = r.n;
    j["known_optimum"] = optional(r.known_optimum);
    j["length"] = r.length;
    j["lower_bound"] = r.lower_bound;
    j["proved"] = r.proved;
    j["matches_optimum"] = optional(r.matches_optimum);
    j["seconds"] = r.seconds;
    j["cpu_seconds"] = r.cpu_seconds;
    j["nodes"] = r.nodes;
    j["cuts"] = r.cuts;
    j["lk_length"] = r.lk_length;
    j["lk_gap"] = r.lk_gap;
    j["lk_seconds"] = r.lk_seconds;
    if (r.concorde) {
      const double cpu = r.concorde->cpu_seconds;
      j["concorde"] = {{"cpu_seconds", cpu},
                       {"reported_seconds", r.concorde->reported_seconds},
                       {"wall_seconds", r.concorde->wall_seconds},
                       {"length", r.concorde->length},
                       {"length_matches", optional(r.concorde_matches)},
                       {"cpu_ratio", cpu > 0.0 ? nlohmann::json(r.cpu_seconds / cpu) : nlohmann::json(nullptr)}};
    } else if (!r.concorde_skipped.empty()) {
      j["concorde"] = {{"skipped", r.concorde_skipped}};
    } else {
      j["concorde"] = nullptr;
    }
    if (r.reference_concorde_cpu_seconds) {
      j["concorde_reference"] = {{"cpu_seconds", *r.reference_concorde_cpu_seconds},
                                 {"source", kConcordeReferenceSource}};
    } else {
      j["concorde_reference"] = nullptr;
    }
    out.push_back(j);
  }
  return out;
}

std::string benchmarkToMarkdown(const std::vector<BenchmarkRow>& rows) {
  std::ostringstream out;
  out << "| instance | n | known optimum | our length | proved | CPU s | wall s | Concorde CPU s (measured) | ratio | "
         "Concorde CPU s (reference) | ratio to reference | nodes | LK gap % | LK s |\n"
      << "|---|---:|---:|---:|:---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char buf[1024];
  bool any_reference = false;
  for (const auto& r : rows) {
    const std::string known = r.known_optimum ? std::to_string(static_cast<long long>(std::llround(*r.known_optimum)))
                                              : std::string("–");
    std::string measured = "–";
    std::string ratio = "–";
    if (r.concorde) {
      std::snprintf(buf, sizeof buf, "%.2f%s", r.concorde->cpu_seconds,
                    r.concorde_matches == false ? " (length ≠ ours!)" : "");
      measured = buf;
      if (r.concorde->cpu_seconds > 0.0) {
        std::snprintf(buf, sizeof buf, "%.2f×", r.cpu_seconds / r.concorde->cpu_seconds);
        ratio = buf;
      }
    } else if (!r.concorde_skipped.empty()) {
      measured = "not run";
    }
    std::string reference = "–";
    std::string reference_ratio = "–";
    if (r.reference_concorde_cpu_seconds) {
      any_reference = true;
      std::snprintf(buf, sizeof buf, "%.2f", *r.reference_concorde_cpu_seconds);
      reference = buf;
      std::snprintf(buf, sizeof buf, "%.1f×", r.cpu_seconds / *r.reference_concorde_cpu_seconds);
      reference_ratio = buf;
    }
    const char* proved = !r.proved ? "no" : r.matches_optimum == false ? "yes (≠ known!)" : "yes";
    std::snprintf(buf, sizeof buf,
                  "| %s | %d | %s | %.10g | %s | %.3f | %.3f | %s | %s | %s | %s | %ld | %.2f | %.3f |\n",
                  r.name.c_str(), r.n, known.c_str(), r.length, proved, r.cpu_seconds, r.seconds, measured.c_str(),
                  ratio.c_str(), reference.c_str(), reference_ratio.c_str(), r.nodes, 100.0 * r.lk_gap, r.lk_seconds);
    out << buf;
  }
  if (any_reference) out << "\nReference column: " << kConcordeReferenceSource << ".\n";
  return out.str();
}

}  // namespace hnav::tsp
