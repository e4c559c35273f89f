// Set cover of the ROI voxels by candidate poses: greedy, and exact by integer programming with CBC.
#include "hnav/coverage/set_cover.hpp"

#include "hnav/core/error.hpp"

#include <CbcModel.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace hnav::coverage {

std::string toString(CoverMethod method) {
  switch (method) {
    case CoverMethod::kGreedy: return "greedy";
    case CoverMethod::kExact: return "exact";
    case CoverMethod::kAuto: return "auto";
  }
  return "auto";
}

CoverMethod parseCoverMethod(const std::string& text) {
  if (text == "greedy") return CoverMethod::kGreedy;
  if (text == "exact") return CoverMethod::kExact;
  if (text == "auto") return CoverMethod::kAuto;
  throw InputError("--cover", "expected greedy, exact or auto, got '" + text + "'");
}

bool CoverOptions::isValid(std::string* why) const { return checkRange(time_limit_s, 0.0, 1e6, "time_limit_s", why, true); }

SetCover greedyOrder(const std::vector<std::vector<std::uint32_t>>& sets, std::size_t universe,
                     const std::vector<double>& costs, const std::vector<int>& order) {
  SetCover out;
  out.method = "greedy";
  std::vector<std::uint8_t> seen(universe, 0);
  std::vector<int> left = order;
  while (true) {
    int best = -1;
    std::size_t best_gain = 0;
    for (int s : left) {
      std::size_t gain = 0;
      for (std::uint32_t e : sets[static_cast<std::size_t>(s)]) gain += seen[e] == 0 ? 1 : 0;
      const bool cheaper = best >= 0 && !costs.empty() && costs[static_cast<std::size_t>(s)] < costs[static_cast<std::size_t>(best)];
      if (gain > best_gain || (gain == best_gain && gain > 0 && cheaper)) {
        best = s;
        best_gain = gain;
      }
    }
    if (best < 0) break;
    for (std::uint32_t e : sets[static_cast<std::size_t>(best)]) seen[e] = 1;
    out.chosen.push_back(best);
    out.newly_covered.push_back(best_gain);
    out.covered += best_gain;
    left.erase(std::find(left.begin(), left.end(), best));
  }
  return out;
}

namespace {

/// The exact cover by CBC, started from `initial` (a feasible cover); returns the chosen set indices.
std::vector<int> exactCover(const std::vector<std::vector<std::uint32_t>>& sets, std::size_t universe,
                            const std::vector<int>& initial, double time_limit_s, bool* optimal) {
  // Rows: coverable elements, merged when the same sets hold them.
  std::vector<std::vector<int>> holders(universe);
  for (std::size_t s = 0; s < sets.size(); ++s) {
    for (std::uint32_t e : sets[s]) holders[e].push_back(static_cast<int>(s));
  }
  std::map<std::vector<int>, int> rows;
  for (std::vector<int>& h : holders) {
    if (!h.empty()) rows.emplace(std::move(h), static_cast<int>(rows.size()));
  }
  std::vector<std::vector<int>> column_rows(sets.size());
  for (const auto& [h, row] : rows) {
    for (int s : h) column_rows[static_cast<std::size_t>(s)].push_back(row);
  }
  CoinPackedMatrix matrix(true, 0, 0);
  matrix.setDimensions(static_cast<int>(rows.size()), 0);
  for (const std::vector<int>& r : column_rows) {
    const std::vector<double> ones(r.size(), 1.0);
    matrix.appendCol(static_cast<int>(r.size()), r.data(), ones.data());
  }
  const int n = static_cast<int>(sets.size()), m = static_cast<int>(rows.size());
  const std::vector<double> col_lo(n, 0.0), col_hi(n, 1.0), objective(n, 1.0), row_lo(m, 1.0), row_hi(m, 1e30);
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(matrix, col_lo.data(), col_hi.data(), objective.data(), row_lo.data(), row_hi.data());
  for (int j = 0; j < n; ++j) solver.setInteger(j);
  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.setMaximumSeconds(time_limit_s);
  std::vector<double> start(n, 0.0);
  for (int s : initial) start[static_cast<std::size_t>(s)] = 1.0;
  model.setBestSolution(start.data(), n, static_cast<double>(initial.size()), true);
  model.branchAndBound();
  *optimal = model.isProvenOptimal();
  std::vector<int> chosen;
  const double* x = model.bestSolution();
  if (x == nullptr) return initial;
  for (int j = 0; j < n; ++j) {
    if (x[j] > 0.5) chosen.push_back(j);
  }
  return chosen.size() <= initial.size() ? chosen : initial;
}

}  // namespace

SetCover coverSets(const std::vector<std::vector<std::uint32_t>>& sets, std::size_t universe,
                   const std::vector<double>& costs, const CoverOptions& options) {
  requireValid(options, "cover options");
  if (!costs.empty() && costs.size() != sets.size()) throw std::logic_error("coverSets: one cost per set");
  for (const auto& s : sets) {
    for (std::uint32_t e : s) {
      if (e >= universe) throw std::logic_error("coverSets: element outside the universe");
    }
  }
  std::vector<int> all(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) all[i] = static_cast<int>(i);
  SetCover greedy = greedyOrder(sets, universe, costs, all);
  const bool exact = options.method == CoverMethod::kExact ||
                     (options.method == CoverMethod::kAuto && sets.size() <= options.exact_max_sets);
  if (!exact || greedy.chosen.size() <= 1) {
    greedy.optimal = greedy.chosen.size() <= 1;
    return greedy;
  }
  bool optimal = false;
  const std::vector<int> chosen = exactCover(sets, universe, greedy.chosen, options.time_limit_s, &optimal);
  SetCover out = greedyOrder(sets, universe, costs, chosen);
  out.method = "exact";
  out.optimal = optimal;
  return out;
}

}  // namespace hnav::coverage
