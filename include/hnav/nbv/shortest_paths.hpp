#pragma once
/// @file
/// Single-source shortest paths on the cost grid (thesis ch. 6.4.3): dist(v₀, v) of eq. 6.1 for every cell. The
/// 8-connected grid of CostMap::cost: a move from q to its neighbour p costs ‖p − q‖ · resolution + cost_p
/// (metres); cells of infinite cost are never entered, and a diagonal move needs both orthogonal cells it passes
/// between to be enterable (no corner cutting, as core's grid searches). Two GL versions — Bellman-Ford with a
/// changed flag and delayed readback (Alg. 6.2) and with transform feedback (Alg. 6.3) — and the CPU reference,
/// core's Dijkstra on the same graph.
///
/// Precision: the GL versions add in 32-bit floats along each path, the reference in doubles, so the two differ by
/// float rounding only: |gl − cpu| ≤ kShortestPathRelativeTolerance · cpu (tests check it).

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "hnav/core/graph.hpp"
#include "hnav/core/grid.hpp"
#include "hnav/gl/context.hpp"

namespace hnav::nbv {

namespace detail {
struct ShortestPathState;  // the GL objects of GlShortestPaths (src/nbv/shortest_paths_state.hpp)
}  // namespace detail

/// The stated bound between the GL and the CPU distances, relative: a path of k moves accumulates at most about
/// k float roundings (2⁻²⁴ each); 1e-4 covers paths of well over a thousand moves.
inline constexpr double kShortestPathRelativeTolerance = 1e-4;

/// What the shortest-path kernels take besides the grid.
struct ShortestPathOptions {
  Cell start;                ///< v₀: the robot's cell
  double resolution = 0.05;  ///< metres per cell
  int readback_delay = 3;    ///< Alg. 6.2: the changed counter is read this many passes late (ring of counters)
  int max_passes = 0;        ///< passes at most before giving up (0: 8 · (width + height) + 16)

  /// False (with the reason) for a resolution that is not positive and finite, a delay outside [1, 8] or
  /// negative max_passes.
  bool isValid(std::string* why) const;
};

/// A distance field from the start.
struct DistanceField {
  Grid2D<float> distance;  ///< metres from the start, +inf where unreachable or not enterable
  int passes = 0;          ///< GL: shader passes run (Alg. 6.2) or queue rounds (Alg. 6.3); CPU: 0
  std::size_t queued = 0;  ///< Alg. 6.3: cells processed over all rounds (duplicates included)
  bool converged = true;   ///< false when max_passes stopped it first
  nlohmann::json toJson() const;
};

/// The graph of the grid's legal moves (node = row-major cell index, weights in metres), for core's Dijkstra.
/// Throws InputError for a grid that is empty or has NaN or negative costs.
Graph costGridGraph(const Grid2D<float>& cost, double resolution);

/// The CPU reference: core's Dijkstra (hnav::dijkstra on a Graph of the grid's moves). Throws InputError for
/// invalid options, a grid that is empty, a start outside the grid or on a cell of infinite cost, or a NaN or
/// negative cost.
Grid2D<double> shortestPathsCpu(const Grid2D<float>& cost, const ShortestPathOptions& options);

/// The largest |gl − cpu| / max(cpu, resolution) over cells where either is finite (+inf when only one is).
double relativeDistanceError(const Grid2D<float>& gl, const Grid2D<double>& cpu, double resolution);

/// Bellman-Ford on the GPU, both variants, on one cost grid uploaded once. Needs a current Context for its life.
class GlShortestPaths {
 public:
  /// Compiles the programs the context supports; throws GlUnavailable when it lacks atomic counters (Alg. 6.2).
  /// Alg. 6.3 also needs geometry shaders, transform feedback and image atomics in geometry shaders:
  /// transformFeedbackSupport() says whether it has them.
  explicit GlShortestPaths(const gl::Context& context);
  ~GlShortestPaths();
  GlShortestPaths(GlShortestPaths&&) noexcept;
  GlShortestPaths& operator=(GlShortestPaths&&) noexcept;

  /// Uploads the cost grid (+inf = not enterable). Throws InputError for an empty grid or NaN/negative costs.
  void upload(const Grid2D<float>& cost);
  /// Alg. 6.2: a full-grid pass per wavefront step over an R32UI texture (float distance bits, bit 31 = changed),
  /// ping-pong between two textures, changed cells counted by an atomic counter read `readback_delay` passes
  /// late. Results stay on the GPU until download().
  DistanceField runPingPong(const ShortestPathOptions& options);
  /// Alg. 6.3: the changed cells' neighbours are queued by a geometry shader into a transform-feedback buffer;
  /// each round relaxes only the queued cells (imageAtomicMin on the distance image). Throws GlUnavailable
  /// naming the missing feature when transformFeedbackSupport() is not empty.
  DistanceField runTransformFeedback(const ShortestPathOptions& options);
  /// Empty when Alg. 6.3 can run here, else what the driver lacks.
  const std::string& transformFeedbackSupport() const;
  /// The distances of the last run (metres, +inf unreachable); `field` gets them.
  void download(DistanceField& field) const;

 private:
  std::unique_ptr<detail::ShortestPathState> state_;
};

}  // namespace hnav::nbv
