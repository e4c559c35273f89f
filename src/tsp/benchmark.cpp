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

std::vector<BenchmarkRow> runTsplibBenchmark(const std::filesystem::path& dir, const BenchmarkOptions& options,
                                             Progress* progress) {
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
    const double reference = row.known_optimum ? *row.known_optimum : s.length;
    row.matches_optimum = std::abs(s.length - reference) <= 1e-9 * std::max(1.0, std::abs(reference));
    const LinKernighanResult lk = linKernighan(p, options.lk);
    row.lk_length = lk.length;
    row.lk_seconds = lk.seconds;
    row.lk_gap = reference > 0.0 ? (lk.length - reference) / reference : 0.0;
    row.concorde_seconds = concordeReferenceSeconds(p.name());
    rows.push_back(row);
  }
  if (progress != nullptr) progress->finish();
  return rows;
}

nlohmann::json benchmarkToJson(const std::vector<BenchmarkRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json j;
    j["name"] = r.name;
    j["n"] = r.n;
    j["known_optimum"] = r.known_optimum ? nlohmann::json(*r.known_optimum) : nlohmann::json(nullptr);
    j["length"] = r.length;
    j["lower_bound"] = r.lower_bound;
    j["proved"] = r.proved;
    j["matches_optimum"] = r.matches_optimum;
    j["seconds"] = r.seconds;
    j["cpu_seconds"] = r.cpu_seconds;
    j["nodes"] = r.nodes;
    j["cuts"] = r.cuts;
    j["lk_length"] = r.lk_length;
    j["lk_gap"] = r.lk_gap;
    j["lk_seconds"] = r.lk_seconds;
    j["concorde_cpu_seconds"] = r.concorde_seconds ? nlohmann::json(*r.concorde_seconds) : nlohmann::json(nullptr);
    out.push_back(j);
  }
  return out;
}

std::string benchmarkToMarkdown(const std::vector<BenchmarkRow>& rows) {
  std::ostringstream out;
  out << "| instance | n | known optimum | our length | proved | CPU s | wall s | Concorde CPU s | ratio | nodes | "
         "LK gap % | LK s |\n"
      << "|---|---:|---:|---:|:---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char buf[512];
  for (const auto& r : rows) {
    const std::string known = r.known_optimum ? std::to_string(static_cast<long long>(std::llround(*r.known_optimum)))
                                              : std::string("–");
    std::string concorde = "–";
    std::string ratio = "–";
    if (r.concorde_seconds) {
      std::snprintf(buf, sizeof buf, "%.2f", *r.concorde_seconds);
      concorde = buf;
      std::snprintf(buf, sizeof buf, "%.1f×", r.cpu_seconds / *r.concorde_seconds);
      ratio = buf;
    }
    std::snprintf(buf, sizeof buf, "| %s | %d | %s | %.10g | %s | %.3f | %.3f | %s | %s | %ld | %.2f | %.3f |\n",
                  r.name.c_str(), r.n, known.c_str(), r.length,
                  r.proved ? (r.matches_optimum ? "yes" : "yes (≠ known!)") : "no", r.cpu_seconds, r.seconds,
                  concorde.c_str(), ratio.c_str(), r.nodes, 100.0 * r.lk_gap, r.lk_seconds);
    out << buf;
  }
  return out.str();
}

}  // namespace hnav::tsp
