#pragma once
/// @file
/// The inflation cost map of thesis ch. 6.4.2 (Alg. 6.1): the distance from every floor cell to the nearest
/// obstacle and a cost that is infinite inside the safety margin and decays exponentially beyond it. The GL
/// version finds nearest obstacles by the jump flooding algorithm (JFA) on OpenGL ES 3.2; the CPU reference uses
/// core's exact Euclidean distance transform. JFA is not exact: a cell can keep a nearby but not the nearest
/// obstacle (compareDistances() measures how often and by how much).

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "hnav/core/grid.hpp"
#include "hnav/gl/context.hpp"

namespace hnav::nbv {

/// The cost function infl(v) of eq. 6.1 and the JFA variant.
struct CostMapOptions {
  double cost_distance = 0.1;  ///< metres: cells nearer than this to an obstacle are lethal (cost +inf)
  double edge_cost = 0.1;      ///< cost (metres of path) of a cell exactly at cost_distance
  double decay = 10.0;         ///< 1/m: cost = edge_cost · exp(−decay · (d − cost_distance)) beyond the margin
  int refine_passes = 0;       ///< GL only: extra JFA passes with step 1 after the log n passes (JFA+k)

  /// False (with the reason) for a negative/NaN distance, cost or decay, or refine_passes outside [0, 8].
  bool isValid(std::string* why) const;
};

/// A cost map on the obstacle grid's cells.
struct CostMap {
  Grid2D<float> distance;  ///< metres from the cell centre to the nearest obstacle cell centre (+inf: none)
  Grid2D<float> cost;      ///< infl of eq. 6.1: +inf inside the margin and on obstacles
  double resolution = 0.05;  ///< metres per cell
};

/// infl(d) for a distance d (metres) to the nearest obstacle; +inf at d = 0 and inside the margin, 0 (or edge_cost
/// when decay = 0) without any obstacle (d = +inf).
float inflationCost(float distance_m, const CostMapOptions& options);

/// The CPU reference: core's exact EDT, then inflationCost per cell. Throws InputError for invalid options, a
/// resolution that is not a positive finite number or an empty grid.
CostMap costMapCpu(const GridMask& obstacles, double resolution, const CostMapOptions& options = {});

/// How far JFA distances are from exact ones (cells where both are finite; JFA is never below exact).
struct DistanceError {
  double max_error = 0.0;       ///< metres
  double mean_error = 0.0;      ///< metres, over all compared cells
  double wrong_fraction = 0.0;  ///< share of cells whose distance differs by more than 1e-4 cells
  std::size_t compared = 0;     ///< cells compared
  nlohmann::json toJson() const;
};

/// Compares `approximate` with `exact` distances (same size, metres); `resolution` scales the 1e-4-cell tolerance.
/// Cells where both are +inf are skipped; a cell where only one is +inf counts as wrong with an infinite error.
/// Throws std::logic_error for different sizes.
DistanceError compareDistances(const Grid2D<float>& approximate, const Grid2D<float>& exact, double resolution);

/// Alg. 6.1 on the GPU: seeds at obstacle cells, ⌈log₂ n⌉ jump-flood passes (steps n/2 … 1) over an RG32I texture
/// of nearest-obstacle coordinates, then one pass for distance and cost. Needs a current Context for its life.
class GlCostMapper {
 public:
  /// Compiles the shaders; throws GlUnavailable when the context lacks 32-bit float colour buffers.
  explicit GlCostMapper(const gl::Context& context);
  ~GlCostMapper();
  GlCostMapper(GlCostMapper&&) noexcept;
  GlCostMapper& operator=(GlCostMapper&&) noexcept;

  /// Uploads an obstacle grid (1 = obstacle) and allocates the textures for its size.
  void upload(const GridMask& obstacles, double resolution);
  /// Runs the passes on the uploaded grid; results stay on the GPU (the timed part of the benchmark).
  void run(const CostMapOptions& options);
  /// Reads the last run's distance and cost back.
  CostMap download() const;
  /// upload + run + download. Throws InputError like costMapCpu.
  CostMap compute(const GridMask& obstacles, double resolution, const CostMapOptions& options = {});
  /// The R32F cost texture of the last run (for the shortest-path kernels, which read it on the GPU).
  unsigned costTexture() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hnav::nbv
