#pragma once
// What both GL Bellman-Ford variants share (private to hnav::nbv): the uploaded cost grid, the R32UI distance
// textures (float bits, bit 31 = Alg. 6.2's changed flag) and their framebuffers.

#include <array>
#include <utility>
#include <optional>
#include <string>
#include <vector>

#include "gl_grid.hpp"
#include "hnav/core/grid.hpp"
#include "hnav/nbv/shortest_paths.hpp"

namespace hnav::nbv::detail {

/// Bit 31 of a distance texel: Alg. 6.2's "changed in the last pass".
inline constexpr std::uint32_t kChangedFlag = 0x80000000u;
/// +inf as float bits.
inline constexpr std::uint32_t kInfinityBits = 0x7f800000u;

/// GLSL: the uniforms of the cost grid (u_cost, u_moves, u_size, u_resolution, u_diagonal), the eight moves
/// kMoves[i] (orthogonal first) and stepLength(i), the move's length in metres. u_moves holds per cell a mask
/// whose bit i says that the move by kMoves[i] is legal (both ends enterable, no corner cutting).
extern const char* const kMoveTable;
/// The same eight moves on the CPU, in the same order.
extern const int kMoveSteps[8][2];

/// Shared state of GlShortestPaths.
struct ShortestPathState {
  ShortestPathState(gl::Program ping_pong_program, gl::Program move_mask_program)
      : ping_pong(std::move(ping_pong_program)), move_mask(std::move(move_mask_program)) {}
  gl::VertexArray empty_vao;
  gl::Program ping_pong;
  gl::Program move_mask;              ///< computes `moves` from the cost texture on upload
  std::optional<gl::Program> xfb;     ///< Alg. 6.3, when the driver has what it needs
  std::string xfb_missing;            ///< why not, else empty
  gl::Texture cost;
  gl::Texture moves;                  ///< R8UI legal-move mask per cell (kMoveTable)
  gl::Framebuffer moves_fbo;
  gl::Texture stamps;                 ///< Alg. 6.3: R32UI, the last round that queued each cell
  std::uint32_t stamp_base = 0;       ///< Alg. 6.3: rounds run on `stamps` so far
  std::array<gl::Texture, 2> distance;
  std::array<gl::Framebuffer, 2> fbo;
  std::vector<gl::Buffer> counters;   ///< Alg. 6.2's ring of atomic counters
  std::vector<gl::Buffer> boxes;      ///< Alg. 6.2's ring of changed-cell bounding boxes (SSBOs, 4 ints)
  bool change_box = false;            ///< fragment shaders may write SSBOs: passes are clipped to the box
  std::array<gl::Buffer, 2> queue;    ///< Alg. 6.3's cell queues (int cell indices), in and out
  std::array<gl::VertexArray, 2> queue_vao;
  gl::Buffer all_cells;               ///< Alg. 6.3's fallback queue after an overflow: every cell
  std::size_t queue_capacity = 0;     ///< cells each queue holds
  Grid2D<float> cost_grid;            ///< the uploaded costs (for the initial queue and checks)
  int width = 0, height = 0;
  int result = 0;                     ///< which distance texture holds the last run's result
};

/// The first texel values of a run in the first `textures` distance textures: +inf everywhere but 0 at the
/// start (with `start_bits` or-ed in).
void uploadStart(ShortestPathState& s, Cell start, std::uint32_t start_bits, int textures);
/// Throws InputError for an empty grid, more than 2^30 cells, or NaN or negative costs.
void checkCosts(const Grid2D<float>& cost);
/// Throws InputError when `options` are invalid for `cost` (see shortestPathsCpu).
void checkShortestPathInput(const Grid2D<float>& cost, const ShortestPathOptions& options);
/// True when the move from p by (dx, dy) is legal on `cost` (both ends enterable, no corner cutting).
bool legalMove(const Grid2D<float>& cost, Cell p, int dx, int dy);

}  // namespace hnav::nbv::detail

namespace hnav::nbv::detail {
/// Compiles Alg. 6.3's program when the context has geometry shaders, transform feedback and image atomics in
/// geometry shaders; otherwise leaves s.xfb empty and says why in s.xfb_missing.
void buildTransformFeedback(ShortestPathState& s, const gl::Context& context);
}  // namespace hnav::nbv::detail
