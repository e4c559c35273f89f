// Algorithm 6.6 in GLES 3.2 compute shaders: integral image of a panorama, scatter of window sums to cells.

#include <optional>

#include "hnav/core/error.hpp"
#include "hnav/gl/objects.hpp"
#include "hnav/nbv/utility_map.hpp"

namespace hnav::nbv {
namespace {

// One invocation per panorama row: running count of unobserved pixels along the row (the pivoting ray).
const char* kRowSums = R"(#version 320 es
layout(local_size_x = 64) in;
uniform highp sampler2D panorama;
uniform ivec2 size;
layout(std430, binding = 0) writeonly buffer Sat { uint sat[]; };
void main() {
  int y = int(gl_GlobalInvocationID.x);
  if (y >= size.y) return;
  uint acc = 0u;
  for (int x = 0; x < size.x; ++x) {
    float label = texelFetch(panorama, ivec2(x, y), 0).r;
    acc += (label > 0.5 && label < 1.5) ? 1u : 0u;
    sat[y * size.x + x] = acc;
  }
})";

// One invocation per column: prefix sums of the row sums down the column.
const char* kColumnSums = R"(#version 320 es
layout(local_size_x = 64) in;
uniform ivec2 size;
layout(std430, binding = 0) buffer Sat { uint sat[]; };
void main() {
  int x = int(gl_GlobalInvocationID.x);
  if (x >= size.x) return;
  uint acc = 0u;
  for (int y = 0; y < size.y; ++y) {
    acc += sat[y * size.x + x];
    sat[y * size.x + x] = acc;
  }
})";

// One invocation per panorama pixel: a reachable pose gains the window sum around the opposite direction; the
// cell keeps the best of its poses.
const char* kScatter = R"(#version 320 es
layout(local_size_x = 8, local_size_y = 8) in;
uniform highp sampler2D panorama;
uniform ivec2 size;
uniform ivec2 half_window;
uniform vec2 origin;
uniform float inverse_resolution;
uniform ivec2 cells;
layout(std430, binding = 0) readonly buffer Sat { uint sat[]; };
layout(std430, binding = 1) buffer Best { uint best[]; };
uint at(int x, int y) { return (x < 0 || y < 0) ? 0u : sat[y * size.x + x]; }
uint rectangle(int x0, int x1, int y0, int y1) {
  return at(x1, y1) - at(x0 - 1, y1) - at(x1, y0 - 1) + at(x0 - 1, y0 - 1);
}
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= size.x || p.y >= size.y) return;
  vec4 v = texelFetch(panorama, p, 0);
  if (v.a < 0.5) return;
  vec2 f = floor((v.gb - origin) * inverse_resolution);
  if (!(f.x >= 0.0 && f.y >= 0.0 && f.x < float(cells.x) && f.y < float(cells.y))) return;
  ivec2 c = ivec2(f);
  int ox = (p.x + size.x / 2) % size.x;
  int oy = size.y - 1 - p.y;
  int y0 = max(oy - half_window.y, 0);
  int y1 = min(oy + half_window.y, size.y - 1);
  int x0 = ox - half_window.x;
  int x1 = ox + half_window.x;
  uint g;
  if (x0 < 0) {
    g = rectangle(x0 + size.x, size.x - 1, y0, y1) + rectangle(0, x1, y0, y1);
  } else if (x1 >= size.x) {
    g = rectangle(x0, size.x - 1, y0, y1) + rectangle(0, x1 - size.x, y0, y1);
  } else {
    g = rectangle(x0, x1, y0, y1);
  }
  atomicMax(best[c.y * cells.x + c.x], g);
})";

// Per cell: add the panorama's best gain to the total and reset it; U = gain_factor · total − cost.
const char* kAccumulate = R"(#version 320 es
layout(local_size_x = 64) in;
uniform int count;
uniform float gain_factor;
layout(std430, binding = 1) buffer Best { uint best[]; };
layout(std430, binding = 2) buffer Total { uint total[]; };
layout(std430, binding = 3) readonly buffer Cost { float cost[]; };
layout(std430, binding = 4) writeonly buffer Utility { float utility[]; };
void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= count) return;
  uint t = total[i] + best[i];
  total[i] = t;
  best[i] = 0u;
  precise float u = gain_factor * float(t) - cost[i];
  utility[i] = u;
})";

GLuint groups(int n, int size) { return static_cast<GLuint>((n + size - 1) / size); }

}  // namespace

struct GlUtilityMap::Impl {
  gl::Context* context;
  MapFrame frame;
  UtilityMapOptions options;
  gl::Program rows;
  gl::Program columns;
  gl::Program scatter;
  gl::Program accumulate;
  gl::Buffer sat;
  std::size_t sat_size = 0;
  gl::Buffer best;
  gl::Buffer total;
  gl::Buffer cost;
  gl::Buffer utility;

  Impl(gl::Context& c, const MapFrame& f, const UtilityMapOptions& o)
      : context(&c),
        frame(f),
        options(o),
        rows(gl::Program::compute(kRowSums, "nbv/utility_map.cpp (row sums)")),
        columns(gl::Program::compute(kColumnSums, "nbv/utility_map.cpp (column sums)")),
        scatter(gl::Program::compute(kScatter, "nbv/utility_map.cpp (scatter)")),
        accumulate(gl::Program::compute(kAccumulate, "nbv/utility_map.cpp (accumulate)")) {}

  std::size_t cells() const { return static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height); }

  void bindBuffers() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, sat.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, best.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, total.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, cost.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, utility.id());
  }

  // Folds the last panorama's best gains into the totals and recomputes U from the current cost.
  void runAccumulate() const {
    bindBuffers();
    accumulate.use();
    glUniform1i(accumulate.uniform("count"), static_cast<GLint>(cells()));
    glUniform1f(accumulate.uniform("gain_factor"), static_cast<float>(options.gain_factor));
    glDispatchCompute(groups(static_cast<int>(cells()), 64), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    gl::checkError("GlUtilityMap (accumulate)");
  }
};

bool GlUtilityMap::supported(const gl::Features& features, std::string* why) {
  if (features.major * 10 + features.minor >= 32 && features.compute_shaders && features.max_ssbo_bindings >= 5) {
    return true;
  }
  if (why != nullptr) *why = features.renderer + " lacks GLES 3.2 compute shaders with 5 storage buffers; use cpuUtilityMap";
  return false;
}

GlUtilityMap::GlUtilityMap(gl::Context& context, const MapFrame& frame, const UtilityMapOptions& options) {
  requireValid(options, "utility map options");
  requireValid(frame, "utility map frame");
  context.makeCurrent();
  impl_ = std::make_unique<Impl>(context, frame, options);
  impl_->sat.data(GL_SHADER_STORAGE_BUFFER, sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
  const std::vector<float> zero(impl_->cells(), 0.0f);
  impl_->cost.data(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(zero.size() * sizeof(float)), zero.data());
  impl_->utility.data(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(zero.size() * sizeof(float)), zero.data(),
                      GL_DYNAMIC_COPY);
  clear();
}

GlUtilityMap::~GlUtilityMap() {
  if (impl_) impl_->context->makeCurrent();
}

void GlUtilityMap::setCost(const Grid2D<float>& cost) {
  if (cost.width() != impl_->frame.width || cost.height() != impl_->frame.height) {
    throw InputError("utility map", "the cost map's size differs from the frame's");
  }
  impl_->context->makeCurrent();
  impl_->cost.data(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(cost.size() * sizeof(float)), cost.data().data());
}

void GlUtilityMap::clear() {
  impl_->context->makeCurrent();
  const std::vector<GLuint> zero(impl_->cells(), 0u);
  const auto bytes = static_cast<GLsizeiptr>(zero.size() * sizeof(GLuint));
  impl_->best.data(GL_SHADER_STORAGE_BUFFER, bytes, zero.data(), GL_DYNAMIC_COPY);
  impl_->total.data(GL_SHADER_STORAGE_BUFFER, bytes, zero.data(), GL_DYNAMIC_COPY);
}

void GlUtilityMap::add(const GlPanorama& panorama) {
  Impl& m = *impl_;
  m.context->makeCurrent();
  const int w = panorama.options().width;
  const int h = w / 2;
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (m.sat_size != pixels) {
    m.sat.data(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(pixels * sizeof(GLuint)), nullptr, GL_DYNAMIC_COPY);
    m.sat_size = pixels;
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, panorama.texture().id());
  m.bindBuffers();
  m.rows.use();
  glUniform1i(m.rows.uniform("panorama"), 0);
  glUniform2i(m.rows.uniform("size"), w, h);
  glDispatchCompute(groups(h, 64), 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  m.columns.use();
  glUniform2i(m.columns.uniform("size"), w, h);
  glDispatchCompute(groups(w, 64), 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  const auto [hx, hy] = m.options.halfWindow(w);
  m.scatter.use();
  glUniform1i(m.scatter.uniform("panorama"), 0);
  glUniform2i(m.scatter.uniform("size"), w, h);
  glUniform2i(m.scatter.uniform("half_window"), hx, hy);
  glUniform2f(m.scatter.uniform("origin"), static_cast<float>(m.frame.origin.x()), static_cast<float>(m.frame.origin.y()));
  glUniform1f(m.scatter.uniform("inverse_resolution"), static_cast<float>(1.0 / m.frame.resolution));
  glUniform2i(m.scatter.uniform("cells"), m.frame.width, m.frame.height);
  glDispatchCompute(groups(w, 8), groups(h, 8), 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  gl::checkError("GlUtilityMap::add (compute)");
  m.runAccumulate();
}

namespace {

template <typename T>
void readBuffer(const gl::Buffer& buffer, std::vector<T>& out) {
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer.id());
  const auto bytes = static_cast<GLsizeiptr>(out.size() * sizeof(T));
  const auto* mapped = static_cast<const T*>(glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, bytes, GL_MAP_READ_BIT));
  if (mapped == nullptr) throw gl::GlError("glMapBufferRange(utility map): null");
  std::copy(mapped, mapped + out.size(), out.begin());
  glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
  gl::checkError("GlUtilityMap::read (map buffer)");
}

}  // namespace

UtilityMap GlUtilityMap::read() const {
  const Impl& m = *impl_;
  m.context->makeCurrent();
  m.runAccumulate();  // U from the current cost (no panorama is pending, so the totals stay)
  UtilityMap out;
  out.frame = m.frame;
  out.gain = Grid2D<std::uint32_t>(m.frame.width, m.frame.height, 0);
  out.utility = Grid2D<float>(m.frame.width, m.frame.height, 0.0f);
  readBuffer(m.total, out.gain.data());
  readBuffer(m.utility, out.utility.data());
  return out;
}

}  // namespace hnav::nbv
