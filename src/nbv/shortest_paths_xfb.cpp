// Alg. 6.3: Bellman-Ford over a queue of cells in a transform-feedback buffer. Each round a geometry shader
// relaxes every queued cell against all its neighbours (imageAtomicMin on the distance image, so a concurrent
// update never raises a value) and, where it lowered the distance, emits the cell's neighbours into the next
// queue, each cell once per round (a stamp image). The round's queue length comes back by a query; a queue
// that overflows anyway falls back to every cell.

#include <cmath>
#include <numbers>

#include "hnav/core/error.hpp"
#include "shortest_paths_state.hpp"

namespace hnav::nbv {
namespace {

const char* const kQueueVertex = R"(#version 320 es
layout(location = 0) in highp int a_cell;
flat out highp int v_cell;
void main() {
  v_cell = a_cell;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
)";

const char* const kRelaxGeometry = R"(
layout(points) in;
layout(points, max_vertices = 8) out;
flat in highp int v_cell[];
flat out highp int g_cell;
layout(binding = 0, r32ui) coherent uniform highp uimage2D u_distance;
layout(binding = 1, r32ui) coherent uniform highp uimage2D u_stamps;
uniform uint u_round;
void main() {
  ivec2 p = ivec2(v_cell[0] % u_size.x, v_cell[0] / u_size.x);
  uint moves = texelFetch(u_moves, p, 0).r;
  if (moves == 0u) return;
  float c = texelFetch(u_cost, p, 0).r;
  uint old = imageLoad(u_distance, p).r;
  float best = uintBitsToFloat(old);
  for (int i = 0; i < 8; ++i) {
    if ((moves & (1u << uint(i))) == 0u) continue;
    best = min(best, uintBitsToFloat(imageLoad(u_distance, p + kMoves[i]).r) + stepLength(i) + c);
  }
  uint bits = floatBitsToUint(best);
  if (bits >= old) return;
  if (bits >= imageAtomicMin(u_distance, p, bits)) return;
  // Queue the neighbours, each once per round (the stamp says who queued it first).
  for (int i = 0; i < 8; ++i) {
    if ((moves & (1u << uint(i))) == 0u) continue;
    ivec2 q = p + kMoves[i];
    if (imageAtomicExchange(u_stamps, q, u_round) == u_round) continue;
    g_cell = q.y * u_size.x + q.x;
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    EmitVertex();
    EndPrimitive();
  }
}
)";

void bindQueue(gl::VertexArray& vao, const gl::Buffer& buffer) {
  vao.bind();
  glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
  glEnableVertexAttribArray(0);
  glVertexAttribIPointer(0, 1, GL_INT, 0, nullptr);
  gl::checkError("glVertexAttribIPointer (cell queue)");
}

}  // namespace

void detail::buildTransformFeedback(ShortestPathState& s, const gl::Context& context) {
  const gl::Features features = context.features();
  GLint geometry_images = 0;
  if (features.geometry_shaders) glGetIntegerv(GL_MAX_GEOMETRY_IMAGE_UNIFORMS, &geometry_images);
  if (!features.geometry_shaders) {
    s.xfb_missing = "geometry shaders";
  } else if (!features.transform_feedback) {
    s.xfb_missing = "transform feedback";
  } else if (geometry_images < 2) {
    s.xfb_missing = "image access in geometry shaders (GL_MAX_GEOMETRY_IMAGE_UNIFORMS = 0)";
  } else if (features.major * 10 + features.minor < 32) {
    s.xfb_missing = "OpenGL ES 3.2 (image atomics)";
  }
  if (!s.xfb_missing.empty()) return;
  s.xfb = gl::Program::transformFeedback(kQueueVertex, {"g_cell"}, "nbv/shortest_paths transform feedback",
                                         std::string(kShaderHeader) + kMoveTable + kRelaxGeometry);
}

DistanceField GlShortestPaths::runTransformFeedback(const ShortestPathOptions& options) {
  detail::ShortestPathState& s = *state_;
  if (!s.xfb) throw gl::GlUnavailable("Bellman-Ford with transform feedback (Alg. 6.3): the GL driver lacks " +
                                      s.xfb_missing);
  if (s.width == 0) throw std::logic_error("GlShortestPaths::runTransformFeedback before upload");
  detail::checkShortestPathInput(s.cost_grid, options);
  const std::size_t cells = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
  if (s.queue_capacity == 0) {
    // A round queues every cell at most once.
    s.queue_capacity = cells + 8;
    for (std::size_t i = 0; i < 2; ++i) {
      s.queue[i].data(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(s.queue_capacity * 4), nullptr, GL_DYNAMIC_COPY);
      bindQueue(s.queue_vao[i], s.queue[i]);
    }
    std::vector<std::int32_t> all(cells);
    for (std::size_t i = 0; i < cells; ++i) all[i] = static_cast<std::int32_t>(i);
    s.all_cells.data(GL_COPY_READ_BUFFER, static_cast<GLsizeiptr>(cells * 4), all.data(), GL_STATIC_DRAW);
    s.stamps = detail::gridTexture(GL_R32UI, s.width, s.height);
    s.stamp_base = 0xffffffffu;  // forces the zeroing below
  }
  const auto max_rounds = static_cast<std::uint32_t>(options.max_passes > 0 ? options.max_passes
                                                                             : 8 * (s.width + s.height) + 16);
  if (s.stamp_base > 0xffffffffu - max_rounds - 1) {
    const std::vector<std::uint32_t> zeros(cells, 0u);
    detail::uploadTexels(s.stamps, s.width, s.height, GL_RED_INTEGER, GL_UNSIGNED_INT, zeros.data());
    s.stamp_base = 0;
  }
  detail::uploadStart(s, options.start, 0u, 1);
  // Line 6 of Alg. 6.3: the start's neighbours are the first queue.
  std::vector<std::int32_t> first;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx != 0 || dy != 0) && detail::legalMove(s.cost_grid, options.start, dx, dy)) {
        first.push_back((options.start.y + dy) * s.width + options.start.x + dx);
      }
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, s.queue[0].id());
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(first.size() * 4), first.data());

  const gl::Program& program = *s.xfb;
  program.use();
  glUniform2i(program.uniform("u_size"), s.width, s.height);
  glUniform1f(program.uniform("u_resolution"), static_cast<float>(options.resolution));
  glUniform1f(program.uniform("u_diagonal"), static_cast<float>(std::numbers::sqrt2 * options.resolution));
  detail::bindSampler(program, "u_cost", 1, s.cost.id());
  detail::bindSampler(program, "u_moves", 2, s.moves.id());
  glBindImageTexture(0, s.distance[0].id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(1, s.stamps.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  gl::checkError("glBindImageTexture (distance, stamps)");
  const GLint round_uniform = program.uniform("u_round");

  DistanceField field;
  field.converged = false;
  std::size_t count = first.size();
  std::size_t in = 0;
  gl::Query written, generated;
  detail::resetGridState();
  struct DiscardScope {  // rasterisation back on however the loop ends
    DiscardScope() { glEnable(GL_RASTERIZER_DISCARD); }
    ~DiscardScope() { glDisable(GL_RASTERIZER_DISCARD); }
  } discard;
  while (static_cast<std::uint32_t>(field.passes) < max_rounds) {
    if (count == 0) {
      field.converged = true;
      break;
    }
    field.queued += count;
    glUniform1ui(round_uniform, ++s.stamp_base);
    s.queue_vao[in].bind();
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, s.queue[1 - in].id());
    written.begin(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    generated.begin(GL_PRIMITIVES_GENERATED);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count));
    glEndTransformFeedback();
    generated.end();
    written.end();
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    gl::checkError("glDrawArrays (transform feedback round)");
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    ++field.passes;
    count = written.result();
    in = 1 - in;
    if (generated.result() > count) {
      // The next queue overflowed and lost cells: relax every cell next round instead (still exact).
      glBindBuffer(GL_COPY_READ_BUFFER, s.all_cells.id());
      glBindBuffer(GL_COPY_WRITE_BUFFER, s.queue[in].id());
      glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, static_cast<GLsizeiptr>(cells * 4));
      count = cells;
    }
  }
  glBindVertexArray(0);
  s.result = 0;
  return field;
}

}  // namespace hnav::nbv
