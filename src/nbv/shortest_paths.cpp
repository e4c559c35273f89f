// Shortest paths on the cost grid: core's Dijkstra as the reference and Alg. 6.2 (Bellman-Ford with a changed
// flag, ping-pong textures and an atomic counter read back with a delay) on the GPU.

#include "hnav/nbv/shortest_paths.hpp"

#include <cmath>
#include <array>
#include <cstring>
#include <limits>
#include <numbers>

#include "hnav/core/error.hpp"
#include "hnav/core/graph.hpp"
#include "shortest_paths_state.hpp"

namespace hnav::nbv {

namespace detail {

const char* const kMoveTable = R"(
uniform highp sampler2D u_cost;
uniform highp usampler2D u_moves;
uniform ivec2 u_size;
uniform float u_resolution;
uniform float u_diagonal;
const ivec2 kMoves[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1),
                                 ivec2(1, 1), ivec2(1, -1), ivec2(-1, 1), ivec2(-1, -1));
float stepLength(int i) { return i < 4 ? u_resolution : u_diagonal; }
)";

bool legalMove(const Grid2D<float>& cost, Cell p, int dx, int dy) {
  auto enterable = [&](int x, int y) { return cost.inBounds(x, y) && !std::isinf(cost(x, y)); };
  if (!enterable(p.x + dx, p.y + dy)) return false;
  return dx == 0 || dy == 0 || (enterable(p.x + dx, p.y) && enterable(p.x, p.y + dy));
}

void checkCosts(const Grid2D<float>& cost) {
  if (cost.empty()) throw InputError("cost map", "the grid is empty");
  if (cost.size() > (1u << 30)) throw InputError("cost map", "more than 2^30 cells");
  for (float c : cost.data()) {
    if (std::isnan(c) || c < 0.0f) throw InputError("cost map", "costs must be non-negative numbers (+inf: blocked)");
  }
}

void checkShortestPathInput(const Grid2D<float>& cost, const ShortestPathOptions& options) {
  requireValid(options, "shortest path options");
  checkCosts(cost);
  if (!cost.inBounds(options.start)) throw InputError("start", "the start cell is outside the grid");
  if (std::isinf(cost[options.start])) throw InputError("start", "the start cell is blocked (infinite cost)");
}

const int kMoveSteps[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

void uploadStart(ShortestPathState& s, Cell start, std::uint32_t start_bits, int textures) {
  std::vector<std::uint32_t> texels(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height),
                                    kInfinityBits);
  texels[static_cast<std::size_t>(start.y) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(start.x)] =
      start_bits;
  for (int i = 0; i < textures; ++i) {
    uploadTexels(s.distance[static_cast<std::size_t>(i)], s.width, s.height, GL_RED_INTEGER, GL_UNSIGNED_INT,
                 texels.data());
  }
  s.result = 0;
}

}  // namespace detail

namespace {

// The move mask: bit i set when the move by kMoves[i] from this cell is legal (its reverse is then legal too).
const char* const kMoveMaskFragment = R"(
layout(location = 0) out uint o_moves;
bool enterable(ivec2 q) {
  return all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, u_size)) && !isinf(texelFetch(u_cost, q, 0).r);
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  uint mask = 0u;
  if (enterable(p)) {
    for (int i = 0; i < 8; ++i) {
      ivec2 d = kMoves[i];
      bool legal = enterable(p + d) && (i < 4 || (enterable(p + ivec2(d.x, 0)) && enterable(p + ivec2(0, d.y))));
      if (legal) mask |= 1u << uint(i);
    }
  }
  o_moves = mask;
}
)";

// Alg. 6.2: one full-grid pass. A cell takes the best offer of its neighbours that changed in the last pass; with
// CHANGE_BOX defined, the changed cells' bounding box is gathered too (read back as late as the counter).
const char* const kPingPongFragment = R"(
uniform highp usampler2D u_state;
layout(binding = 0, offset = 0) uniform atomic_uint u_changed;
layout(location = 0) out uint o_state;
#ifdef CHANGE_BOX
layout(std430, binding = 0) buffer ChangeBox { int box[4]; };  // min x, min y, max x, max y of changed cells
#endif
const uint kFlag = 0x80000000u;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  uint self = texelFetch(u_state, p, 0).r;
  float best = uintBitsToFloat(self & ~kFlag);
  uint moves = texelFetch(u_moves, p, 0).r;
  bool changed = false;
  if (moves != 0u) {
    float c = texelFetch(u_cost, p, 0).r;
    for (int i = 0; i < 8; ++i) {
      if ((moves & (1u << uint(i))) == 0u) continue;
      uint s = texelFetch(u_state, p + kMoves[i], 0).r;
      if ((s & kFlag) == 0u) continue;
      float offer = uintBitsToFloat(s & ~kFlag) + stepLength(i) + c;
      if (offer < best) { best = offer; changed = true; }
    }
  }
  o_state = floatBitsToUint(best) | (changed ? kFlag : 0u);
  if (changed) {
    atomicCounterIncrement(u_changed);
#ifdef CHANGE_BOX
    atomicMin(box[0], p.x);
    atomicMin(box[1], p.y);
    atomicMax(box[2], p.x);
    atomicMax(box[3], p.y);
#endif
  }
}
)";

}  // namespace

bool ShortestPathOptions::isValid(std::string* why) const {
  return checkRange(resolution, 0.0, 1e3, "resolution", why, true) &&
         checkRange(readback_delay, 1, 8, "readback_delay", why) &&
         checkRange(max_passes, 0, 1e9, "max_passes", why);
}

nlohmann::json DistanceField::toJson() const {
  return {{"passes", passes}, {"queued", queued}, {"converged", converged}};
}

Graph costGridGraph(const Grid2D<float>& cost, double resolution) {
  detail::checkCosts(cost);
  Graph graph(static_cast<int>(cost.size()));
  const double diagonal = std::numbers::sqrt2 * resolution;
  for (int y = 0; y < cost.height(); ++y) {
    for (int x = 0; x < cost.width(); ++x) {
      if (std::isinf(cost(x, y))) continue;
      for (const auto& m : detail::kMoveSteps) {
        if (!detail::legalMove(cost, Cell{x, y}, m[0], m[1])) continue;
        const Cell p{x + m[0], y + m[1]};
        const double step = (m[0] != 0 && m[1] != 0) ? diagonal : resolution;
        graph.addEdge(static_cast<int>(cost.index(x, y)), static_cast<int>(cost.index(p)),
                      step + static_cast<double>(cost[p]));
      }
    }
  }
  return graph;
}

Grid2D<double> shortestPathsCpu(const Grid2D<float>& cost, const ShortestPathOptions& options) {
  detail::checkShortestPathInput(cost, options);
  const ShortestPaths paths = dijkstra(costGridGraph(cost, options.resolution), static_cast<int>(cost.index(options.start)));
  Grid2D<double> out(cost.width(), cost.height());
  out.data() = paths.distance;
  return out;
}

double relativeDistanceError(const Grid2D<float>& gl, const Grid2D<double>& cpu, double resolution) {
  if (gl.width() != cpu.width() || gl.height() != cpu.height()) {
    throw std::logic_error("relativeDistanceError: grids of different sizes");
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    const bool a = std::isinf(gl[i]), b = std::isinf(cpu[i]);
    if (a && b) continue;
    if (a != b) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, std::abs(static_cast<double>(gl[i]) - cpu[i]) / std::max(cpu[i], resolution));
  }
  return worst;
}

GlShortestPaths::GlShortestPaths(const gl::Context& context) {
  context.makeCurrent();
  const gl::Features features = context.features();
  detail::requireFeature(features.atomic_counters, "Bellman-Ford (Alg. 6.2)", "atomic counters in fragment shaders");
  GLint fragment_storage_blocks = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS, &fragment_storage_blocks);
  const bool change_box = fragment_storage_blocks >= 1;
  const std::string header = std::string(detail::kShaderHeader) + detail::kMoveTable;
  state_ = std::make_unique<detail::ShortestPathState>(
      gl::Program::graphics(detail::kFullscreenVertex,
                            header + (change_box ? "#define CHANGE_BOX 1\n" : "") + kPingPongFragment,
                            "nbv/shortest_paths ping-pong"),
      gl::Program::graphics(detail::kFullscreenVertex, header + kMoveMaskFragment, "nbv/shortest_paths moves"));
  state_->change_box = change_box;
  detail::buildTransformFeedback(*state_, context);
}

GlShortestPaths::~GlShortestPaths() = default;
GlShortestPaths::GlShortestPaths(GlShortestPaths&&) noexcept = default;
GlShortestPaths& GlShortestPaths::operator=(GlShortestPaths&&) noexcept = default;

const std::string& GlShortestPaths::transformFeedbackSupport() const { return state_->xfb_missing; }

void GlShortestPaths::upload(const Grid2D<float>& cost) {
  detail::checkCosts(cost);
  detail::ShortestPathState& s = *state_;
  if (cost.width() != s.width || cost.height() != s.height) {
    s.width = cost.width();
    s.height = cost.height();
    s.cost = detail::gridTexture(GL_R32F, s.width, s.height);
    for (int i = 0; i < 2; ++i) {
      s.distance[static_cast<std::size_t>(i)] = detail::gridTexture(GL_R32UI, s.width, s.height);
      s.fbo[static_cast<std::size_t>(i)] = gl::Framebuffer();
      s.fbo[static_cast<std::size_t>(i)].bind();
      s.fbo[static_cast<std::size_t>(i)].attach(GL_COLOR_ATTACHMENT0, s.distance[static_cast<std::size_t>(i)]);
      s.fbo[static_cast<std::size_t>(i)].checkComplete("nbv/shortest_paths distance");
    }
    s.moves = detail::gridTexture(GL_R8UI, s.width, s.height);
    s.moves_fbo = gl::Framebuffer();
    s.moves_fbo.bind();
    s.moves_fbo.attach(GL_COLOR_ATTACHMENT0, s.moves);
    s.moves_fbo.checkComplete("nbv/shortest_paths moves");
    s.queue_capacity = 0;  // the queues are sized on the first Alg. 6.3 run
  }
  s.cost_grid = cost;
  detail::uploadTexels(s.cost, s.width, s.height, GL_RED, GL_FLOAT, cost.data().data());
  s.empty_vao.bind();
  detail::resetGridState();
  s.move_mask.use();
  glUniform2i(s.move_mask.uniform("u_size"), s.width, s.height);
  detail::bindSampler(s.move_mask, "u_cost", 1, s.cost.id());
  detail::drawGrid(s.move_mask, s.moves_fbo, s.width, s.height);
}

namespace {

// What pass `pass − delay` left in ring slot `slot`: its changed count and, with the change box, the bounding box
// of its changed cells (x0, y0, x1, y1 inclusive). Resets the slot for the pass about to use it.
struct SlotReadback {
  std::uint32_t changed = 0;
  std::array<std::int32_t, 4> box{0, 0, -1, -1};
};

SlotReadback readSlot(detail::ShortestPathState& s, std::size_t slot) {
  SlotReadback r;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, s.counters[slot].id());
  const void* mapped = glMapBufferRange(GL_ATOMIC_COUNTER_BUFFER, 0, 4, GL_MAP_READ_BIT);
  if (mapped == nullptr) gl::checkError("glMapBufferRange (changed counter)");
  std::memcpy(&r.changed, mapped, 4);
  glUnmapBuffer(GL_ATOMIC_COUNTER_BUFFER);
  const std::uint32_t zero = 0;
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, 4, &zero);
  if (s.change_box) {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, s.boxes[slot].id());
    const void* box = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, 16, GL_MAP_READ_BIT);
    if (box == nullptr) gl::checkError("glMapBufferRange (change box)");
    std::memcpy(r.box.data(), box, 16);
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
    const std::int32_t empty[4] = {std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::max(),
                                   -1, -1};
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, 16, empty);
  }
  return r;
}

}  // namespace

DistanceField GlShortestPaths::runPingPong(const ShortestPathOptions& options) {
  detail::ShortestPathState& s = *state_;
  if (s.width == 0) throw std::logic_error("GlShortestPaths::runPingPong before upload");
  detail::checkShortestPathInput(s.cost_grid, options);
  detail::uploadStart(s, options.start, detail::kChangedFlag, 2);
  const auto delay = static_cast<std::size_t>(options.readback_delay);
  s.counters.clear();
  s.counters.resize(delay);
  s.boxes.clear();
  s.boxes.resize(s.change_box ? delay : 0);
  const std::uint32_t zero = 0;
  const std::int32_t empty[4] = {std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::max(),
                                 -1, -1};
  for (gl::Buffer& counter : s.counters) counter.data(GL_ATOMIC_COUNTER_BUFFER, 4, &zero, GL_DYNAMIC_READ);
  for (gl::Buffer& box : s.boxes) box.data(GL_SHADER_STORAGE_BUFFER, 16, empty, GL_DYNAMIC_READ);
  const int max_passes = options.max_passes > 0 ? options.max_passes : 8 * (s.width + s.height) + 16;

  s.empty_vao.bind();
  detail::resetGridState();
  s.ping_pong.use();
  glUniform1f(s.ping_pong.uniform("u_resolution"), static_cast<float>(options.resolution));
  glUniform1f(s.ping_pong.uniform("u_diagonal"), static_cast<float>(std::numbers::sqrt2 * options.resolution));
  detail::bindSampler(s.ping_pong, "u_cost", 1, s.cost.id());
  detail::bindSampler(s.ping_pong, "u_moves", 2, s.moves.id());
  const GLint state_uniform = s.ping_pong.uniform("u_state");
  DistanceField field;
  field.converged = false;
  int current = 0;
  glEnable(GL_SCISSOR_TEST);
  for (int pass = 0;; ++pass) {
    const std::size_t slot = static_cast<std::size_t>(pass) % delay;
    // Pass k changes only cells within k + 1 moves of the start (both textures hold the initial values beyond)
    // and, with the change box, only cells within `delay` moves of those pass k − delay changed. Delays ≥ 2 also
    // keep every cell changed in the two passes before inside, so both textures stay current outside the box.
    const int reach = pass + 1;
    int x0 = options.start.x - reach, y0 = options.start.y - reach;
    int x1 = options.start.x + reach, y1 = options.start.y + reach;
    if (static_cast<std::size_t>(pass) >= delay) {
      const SlotReadback earlier = readSlot(s, slot);
      if (earlier.changed == 0) {  // that pass changed nothing, so neither did any after it
        field.converged = true;
        break;
      }
      if (s.change_box && delay >= 2) {
        const int grow = static_cast<int>(delay);
        x0 = std::max(x0, earlier.box[0] - grow);
        y0 = std::max(y0, earlier.box[1] - grow);
        x1 = std::min(x1, earlier.box[2] + grow);
        y1 = std::min(y1, earlier.box[3] + grow);
      }
    }
    if (pass >= max_passes) break;
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, s.width - 1);
    y1 = std::min(y1, s.height - 1);
    glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, s.counters[slot].id());
    if (s.change_box) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, s.boxes[slot].id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, s.distance[static_cast<std::size_t>(current)].id());
    glUniform1i(state_uniform, 0);
    glScissor(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    detail::drawGrid(s.ping_pong, s.fbo[static_cast<std::size_t>(1 - current)], s.width, s.height);
    glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    current = 1 - current;
    ++field.passes;
  }
  glDisable(GL_SCISSOR_TEST);
  s.result = current;
  return field;
}

void GlShortestPaths::download(DistanceField& field) const {
  const detail::ShortestPathState& s = *state_;
  const std::vector<std::uint32_t> bits =
      detail::readUintTexels(s.fbo[static_cast<std::size_t>(s.result)], 0, s.width, s.height);
  field.distance = Grid2D<float>(s.width, s.height);
  for (std::size_t i = 0; i < bits.size(); ++i) {
    const std::uint32_t value = bits[i] & ~detail::kChangedFlag;
    float d = 0.0f;
    std::memcpy(&d, &value, 4);
    field.distance[i] = d;
  }
}

}  // namespace hnav::nbv
