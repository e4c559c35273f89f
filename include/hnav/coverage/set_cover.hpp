#pragma once
/// @file
/// Choosing few viewing poses that still see every observed voxel (ch. 5.6.3, after Dornhege): set cover over
/// the ROI voxels, greedily (the pose that adds most unseen voxels next, ties to the cheaper pose) or exactly as an
/// integer programme (minimise Σ x_i subject to every coverable voxel being in some chosen set; COIN-OR CBC).

#include <cstdint>
#include <string>
#include <vector>

namespace hnav::coverage {

/// Which solver chooses the poses.
enum class CoverMethod {
  kGreedy,  ///< most new voxels first
  kExact,   ///< ILP with CBC (time-limited; falls back to the greedy cover when CBC proves nothing better in time)
  kAuto,    ///< exact up to CoverOptions::exact_max_sets candidate sets, greedy beyond
};

/// "greedy", "exact", "auto"; parseCoverMethod throws InputError("--cover") for anything else.
std::string toString(CoverMethod method);
CoverMethod parseCoverMethod(const std::string& text);

/// Options of coverSets().
struct CoverOptions {
  CoverMethod method = CoverMethod::kAuto;
  std::size_t exact_max_sets = 400;  ///< kAuto: the most candidate sets an instance may have to be solved exactly
  double time_limit_s = 5;           ///< CBC's wall-clock limit (s)
  bool isValid(std::string* why = nullptr) const;
};

/// A cover: the chosen sets in greedy order (most new elements first) and what each adds.
struct SetCover {
  std::vector<int> chosen;               ///< indices into the input sets
  std::vector<std::size_t> newly_covered;  ///< per chosen set, elements it adds after the ones before it
  std::size_t covered = 0;               ///< elements covered (all coverable ones)
  std::string method;                    ///< "greedy" or "exact"
  bool optimal = false;                  ///< true when CBC proved the number of sets minimal
};

/// Covers every element that some set holds. `sets` hold element ids in [0, universe); `costs` (one per set, or
/// empty) break ties. Deterministic.
SetCover coverSets(const std::vector<std::vector<std::uint32_t>>& sets, std::size_t universe,
                   const std::vector<double>& costs, const CoverOptions& options);

/// The greedy cover alone, and the ordering it uses: `order` (indices into sets) rearranged most-new-first, with
/// the new elements of each; sets that add nothing are dropped.
SetCover greedyOrder(const std::vector<std::vector<std::uint32_t>>& sets, std::size_t universe,
                     const std::vector<double>& costs, const std::vector<int>& order);

}  // namespace hnav::coverage
