// Algorithm 6.4: information gain of a viewpoint, GL (imageAtomicMax + atomic counter) and Embree reference.

#include "hnav/nbv/information_gain.hpp"

#include <algorithm>
#include <optional>

#include "hnav/core/error.hpp"
#include "hnav/scene/render.hpp"
#include "view_geometry.hpp"

namespace hnav::nbv {

// ---- CPU reference -------------------------------------------------------------------------------------------

struct CpuInformationGain::Impl {
  const RoiTexels* roi;
  scene::PosedGeometry obstacles;       // everything but camera surfaces
  std::vector<std::uint32_t> source;    // obstacles' triangle → original triangle
  std::unique_ptr<scene::RayCaster> caster;
};

CpuInformationGain::CpuInformationGain(const scene::Scene& scene, const scene::PosedGeometry& geometry,
                                       const RoiTexels& roi)
    : impl_(std::make_unique<Impl>()) {
  if (roi.triangle_roi.size() != geometry.triangles.size()) {
    throw std::invalid_argument("CpuInformationGain: the texel grids belong to other geometry");
  }
  impl_->roi = &roi;
  impl_->obstacles = detail::selectTriangles(geometry, detail::cameraSurfaceTriangles(scene, geometry), 0,
                                             &impl_->source);
  impl_->caster = std::make_unique<scene::RayCaster>(impl_->obstacles);
}

CpuInformationGain::~CpuInformationGain() = default;

std::vector<std::vector<std::uint8_t>> CpuInformationGain::seenTexels(const scene::CameraModel& camera) const {
  const RoiTexels& roi = *impl_->roi;
  std::vector<std::vector<std::uint8_t>> seen;
  for (const auto& g : roi.grids) seen.emplace_back(g.inside.size(), 0);
  const std::vector<scene::RayHit> hits = impl_->caster->pixelHits(camera);
  const Eigen::Matrix3d rotation = camera.pose.linear();
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const scene::RayHit& h = hits[static_cast<std::size_t>(v) * static_cast<std::size_t>(camera.width) +
                                    static_cast<std::size_t>(u)];
      if (!h.hit()) continue;
      const std::uint32_t t = impl_->source[h.primitive];
      const std::int32_t r = roi.triangle_roi[t];
      if (r < 0 || !detail::frontFacing(impl_->obstacles, h.primitive, rotation * camera.rayDirection(u, v))) continue;
      const TexelGrid& grid = roi.grids[static_cast<std::size_t>(r)];
      const auto texel = texelOf(detail::hitUv(roi, t, h.b1, h.b2), grid.size);
      const std::size_t i = grid.index(texel[0], texel[1]);
      if (grid.inside[i]) seen[static_cast<std::size_t>(r)][i] = 1;
    }
  }
  return seen;
}

std::size_t CpuInformationGain::gain(const scene::CameraModel& camera, TexelObservations& observations,
                                     bool commit) const {
  const auto seen = seenTexels(camera);
  if (observations.observed.size() != seen.size()) throw std::invalid_argument("CpuInformationGain: observations of other grids");
  std::size_t gained = 0;
  for (std::size_t r = 0; r < seen.size(); ++r) {
    auto& observed = observations.observed[r];
    for (std::size_t i = 0; i < seen[r].size(); ++i) {
      if (!seen[r][i] || observed[i]) continue;
      ++gained;
      if (commit) observed[i] = 1;
    }
  }
  return gained;
}

// ---- GL kernel -----------------------------------------------------------------------------------------------

namespace {

constexpr std::uint32_t kObserved = 0xFFFFFFFFu;

// Both passes compute gl_Position with the same invariant expression, so the region fragments of the second pass
// meet exactly the depth the first pass wrote for them (GL_LEQUAL).
const char* kDepthVertex = R"(#version 320 es
layout(location = 0) in vec3 position;
uniform mat4 view_projection;
invariant gl_Position;
void main() { gl_Position = view_projection * vec4(position, 1.0); })";

const char* kDepthFragment = R"(#version 320 es
void main() {})";

const char* kMarkVertex = R"(#version 320 es
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in ivec2 grid;  // layer, side
uniform mat4 view_projection;
invariant gl_Position;
out vec2 v_uv;
flat out ivec2 v_grid;
void main() {
  v_uv = uv;
  v_grid = grid;
  gl_Position = view_projection * vec4(position, 1.0);
})";

// Hidden fragments never run (early tests), so only texels visible from the camera are marked; the old value
// tells whether this evaluation saw the texel first.
const char* kMarkFragment = R"(#version 320 es
precision highp float;
precision highp int;
layout(early_fragment_tests) in;
layout(r32ui, binding = 0) uniform highp uimage2DArray observed;
layout(binding = 0, offset = 0) uniform atomic_uint gained;
uniform uint stamp;
in vec2 v_uv;
flat in ivec2 v_grid;
void main() {
  float n = float(v_grid.y);
  ivec2 t = ivec2(clamp(floor(v_uv * n), vec2(0.0), vec2(n - 1.0)));
  uint old = imageAtomicMax(observed, ivec3(t, v_grid.x), stamp);
  if (old < stamp) atomicCounterIncrement(gained);
})";

}  // namespace

struct GlInformationGain::Impl {
  gl::Context* context;
  gl::Program depth_program;
  gl::Program mark_program;
  GLint depth_vp;
  GLint mark_vp;
  GLint stamp_location;
  gl::VertexArray obstacle_vao;
  gl::Buffer obstacle_buffer;
  GLsizei obstacle_vertices = 0;
  gl::VertexArray roi_vao;
  gl::Buffer roi_buffer;
  GLsizei roi_vertices = 0;
  gl::Texture observed;
  gl::Buffer counter;
  std::vector<int> sizes;  // grid side per layer
  std::vector<std::vector<std::uint8_t>> inside;  // the grids' membership: texels outside are stored as observed
  int array_size = 1;
  std::uint32_t stamp = 0;
  std::optional<gl::Framebuffer> fbo;
  std::optional<gl::Renderbuffer> zbuffer;
  int width = 0;
  int height = 0;

  explicit Impl(gl::Context& c)
      : context(&c),
        depth_program(gl::Program::graphics(kDepthVertex, kDepthFragment, "nbv/information_gain.cpp (depth)")),
        mark_program(gl::Program::graphics(kMarkVertex, kMarkFragment, "nbv/information_gain.cpp (mark texels)")) {
    depth_vp = depth_program.uniform("view_projection");
    mark_vp = mark_program.uniform("view_projection");
    stamp_location = mark_program.uniform("stamp");
  }

  void resize(int w, int h) {
    if (fbo && w == width && h == height) return;
    fbo.emplace();
    zbuffer.emplace();
    zbuffer->storage(GL_DEPTH_COMPONENT32F, w, h);
    fbo->bind();
    fbo->attach(GL_DEPTH_ATTACHMENT, *zbuffer);
    const GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    fbo->checkComplete("information gain depth buffer");
    width = w;
    height = h;
  }
};

bool GlInformationGain::supported(const gl::Features& features, std::string* why) {
  std::string missing;
  if (features.major * 10 + features.minor < 32) missing = "GLES 3.2 (image atomics)";
  else if (!features.image_load_store) missing = "image load/store";
  else if (!features.atomic_counters) missing = "atomic counters in fragment shaders";
  if (missing.empty()) return true;
  if (why != nullptr) *why = features.renderer + " lacks " + missing + "; use CpuInformationGain";
  return false;
}

GlInformationGain::GlInformationGain(gl::Context& context, const scene::Scene& scene,
                                     const scene::PosedGeometry& geometry, const RoiTexels& roi) {
  context.makeCurrent();
  impl_ = std::make_unique<Impl>(context);
  for (const auto& g : roi.grids) {
    impl_->sizes.push_back(g.size);
    impl_->inside.push_back(g.inside);
  }
  impl_->array_size = std::max(1, roi.maxSize());
  const int layers = std::max<int>(1, static_cast<int>(roi.grids.size()));
  impl_->observed.storage2DArray(GL_R32UI, impl_->array_size, impl_->array_size, layers);
  const GLuint zero = 0;
  impl_->counter.data(GL_ATOMIC_COUNTER_BUFFER, sizeof zero, &zero, GL_DYNAMIC_COPY);
  setGeometry(scene, geometry, roi);
  setObservations(TexelObservations::none(roi));
}

GlInformationGain::~GlInformationGain() {
  if (impl_) impl_->context->makeCurrent();
}

void GlInformationGain::setGeometry(const scene::Scene& scene, const scene::PosedGeometry& geometry,
                                    const RoiTexels& roi) {
  if (roi.triangle_roi.size() != geometry.triangles.size()) {
    throw std::invalid_argument("GlInformationGain: the texel grids belong to other geometry");
  }
  if (roi.grids.size() != impl_->sizes.size()) throw std::invalid_argument("GlInformationGain: other regions");
  impl_->context->makeCurrent();
  const auto surfaces = detail::cameraSurfaceTriangles(scene, geometry);
  const std::vector<float> positions = detail::trianglePositions(geometry, surfaces, 0);
  detail::uploadPositions(impl_->obstacle_vao, impl_->obstacle_buffer, positions);
  impl_->obstacle_vertices = static_cast<GLsizei>(positions.size() / 3);
  const std::vector<detail::RoiVertex> vertices = detail::roiVertices(geometry, roi);
  detail::uploadRoiVertices(impl_->roi_vao, impl_->roi_buffer, vertices);
  impl_->roi_vertices = static_cast<GLsizei>(vertices.size());
}

void GlInformationGain::setObservations(const TexelObservations& observations) {
  if (observations.observed.size() != impl_->sizes.size()) {
    throw std::invalid_argument("GlInformationGain::setObservations: observations of other grids");
  }
  impl_->context->makeCurrent();
  glBindTexture(GL_TEXTURE_2D_ARRAY, impl_->observed.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (std::size_t r = 0; r < impl_->sizes.size(); ++r) {
    const int n = impl_->sizes[r];
    if (observations.observed[r].size() != impl_->inside[r].size()) {
      throw std::invalid_argument("GlInformationGain::setObservations: a layer of another size");
    }
    std::vector<GLuint> values(impl_->inside[r].size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      values[i] = impl_->inside[r][i] && !observations.observed[r][i] ? 0u : kObserved;
    }
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, static_cast<GLint>(r), n, n, 1, GL_RED_INTEGER, GL_UNSIGNED_INT,
                    values.data());
  }
  gl::checkError("GlInformationGain::setObservations (glTexSubImage3D)");
  impl_->stamp = 0;
}

TexelObservations GlInformationGain::observations() const {
  impl_->context->makeCurrent();
  glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  TexelObservations out;
  gl::Framebuffer fbo;
  fbo.bind();
  for (std::size_t r = 0; r < impl_->sizes.size(); ++r) {
    const int n = impl_->sizes[r];
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, impl_->observed.id(), 0, static_cast<GLint>(r));
    fbo.checkComplete("observed texels (read back)");
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    std::vector<GLuint> rgba(4 * static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    glReadPixels(0, 0, n, n, GL_RGBA_INTEGER, GL_UNSIGNED_INT, rgba.data());
    gl::checkError("GlInformationGain::observations (glReadPixels)");
    std::vector<std::uint8_t> flags(rgba.size() / 4);
    for (std::size_t i = 0; i < flags.size(); ++i) flags[i] = impl_->inside[r][i] && rgba[4 * i] == kObserved ? 1 : 0;
    out.observed.push_back(std::move(flags));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

void GlInformationGain::drawView(const scene::CameraModel& camera, std::uint32_t stamp, std::size_t slot) {
  Impl& m = *impl_;
  m.resize(camera.width, camera.height);
  m.fbo->bind();
  glViewport(0, 0, camera.width, camera.height);
  const float far_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  const Eigen::Matrix4f vp = detail::viewProjection(camera);
  // Pass 1: every obstacle (regions included) into the depth buffer.
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  m.depth_program.use();
  glUniformMatrix4fv(m.depth_vp, 1, GL_FALSE, vp.data());
  m.obstacle_vao.bind();
  glDrawArrays(GL_TRIANGLES, 0, m.obstacle_vertices);
  // Pass 2: the regions' front faces at exactly their depth mark their texels, counted in counter `slot`. The
  // projection flips y (image rows down), so front faces, counter-clockwise in the world, arrive clockwise.
  glBindBufferRange(GL_ATOMIC_COUNTER_BUFFER, 0, m.counter.id(), static_cast<GLintptr>(slot * sizeof(GLuint)),
                    sizeof(GLuint));
  glBindImageTexture(0, m.observed.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);
  m.mark_program.use();
  glUniformMatrix4fv(m.mark_vp, 1, GL_FALSE, vp.data());
  glUniform1ui(m.stamp_location, stamp);
  m.roi_vao.bind();
  glDrawArrays(GL_TRIANGLES, 0, m.roi_vertices);
  glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  gl::checkError("GlInformationGain (draws)");
}

std::vector<std::size_t> GlInformationGain::gains(const std::vector<scene::CameraModel>& cameras, bool commit) {
  std::string why;
  for (const auto& camera : cameras) {
    if (!camera.isValid(&why)) throw InputError("camera", why);
  }
  Impl& m = *impl_;
  m.context->makeCurrent();
  if (!commit && m.stamp + cameras.size() + 1 >= kObserved) setObservations(observations());  // stamps run out
  // One counter per view, zeroed; every view is drawn before the one read-back.
  const std::vector<GLuint> zero(std::max<std::size_t>(1, cameras.size()), 0u);
  m.counter.data(GL_ATOMIC_COUNTER_BUFFER, static_cast<GLsizeiptr>(zero.size() * sizeof(GLuint)), zero.data(),
                 GL_DYNAMIC_COPY);
  for (std::size_t k = 0; k < cameras.size(); ++k) drawView(cameras[k], commit ? kObserved : ++m.stamp, k);
  std::vector<std::size_t> out(cameras.size());
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, m.counter.id());
  const auto* mapped = static_cast<const GLuint*>(glMapBufferRange(
      GL_ATOMIC_COUNTER_BUFFER, 0, static_cast<GLsizeiptr>(zero.size() * sizeof(GLuint)), GL_MAP_READ_BIT));
  if (mapped == nullptr) throw gl::GlError("glMapBufferRange(atomic counters): null");
  std::copy(mapped, mapped + out.size(), out.begin());
  glUnmapBuffer(GL_ATOMIC_COUNTER_BUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::checkError("GlInformationGain (read back)");
  return out;
}

std::size_t GlInformationGain::gain(const scene::CameraModel& camera, bool commit) {
  return gains({camera}, commit).front();
}

const gl::Texture& GlInformationGain::observedTexture() const { return impl_->observed; }

int GlInformationGain::arraySize() const { return impl_->array_size; }

}  // namespace hnav::nbv
