// Algorithm 6.5 with OpenGL ES 3.2: semantic cube map (layered geometry-shader pass or six passes) →
// equirectangular panorama.

#include <array>
#include <optional>

#include "hnav/core/error.hpp"
#include "hnav/nbv/panorama.hpp"
#include "view_geometry.hpp"

namespace hnav::nbv {
namespace {

// Per-face vertex stage (six passes).
const char* kFaceVertex = R"(#version 320 es
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in ivec2 grid;  // layer (−1 other surfaces, −2 camera surfaces), side
uniform mat4 view_projection;
out vec3 v_world;
out vec2 v_uv;
flat out ivec2 v_grid;
void main() {
  v_world = position;
  v_uv = uv;
  v_grid = grid;
  gl_Position = view_projection * vec4(position, 1.0);
})";

// Layered: the vertex stage passes world data on, the geometry stage emits each triangle into all six faces.
const char* kLayeredVertex = R"(#version 320 es
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in ivec2 grid;
out vec3 g_world;
out vec2 g_uv;
flat out ivec2 g_grid;
void main() {
  g_world = position;
  g_uv = uv;
  g_grid = grid;
  gl_Position = vec4(position, 1.0);
})";

const char* kLayeredGeometry = R"(#version 320 es
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out;
uniform mat4 faces[6];
in vec3 g_world[];
in vec2 g_uv[];
flat in ivec2 g_grid[];
out vec3 v_world;
out vec2 v_uv;
flat out ivec2 v_grid;
void main() {
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < 3; ++k) {
      gl_Layer = f;
      v_world = g_world[k];
      v_uv = g_uv[k];
      v_grid = g_grid[k];
      gl_Position = faces[f] * vec4(g_world[k], 1.0);
      EmitVertex();
    }
    EndPrimitive();
  }
})";

// r: label of the first surface (pass 1, colour mask r); g, b, a: world x, y and 1 of a visible camera surface
// (pass 2, colour mask gba). Region texels are looked up in the observed-texel array of Alg. 6.4.
const char* kLabelFragment = R"(#version 320 es
precision highp float;
precision highp int;
uniform highp usampler2DArray observed;
in vec3 v_world;
in vec2 v_uv;
flat in ivec2 v_grid;
out vec4 result;
void main() {
  if (v_grid.x == -2) {
    result = vec4(0.0, v_world.x, v_world.y, 1.0);
    return;
  }
  float label = 0.0;
  if (v_grid.x >= 0 && gl_FrontFacing) {
    float n = float(v_grid.y);
    ivec2 t = ivec2(clamp(floor(v_uv * n), vec2(0.0), vec2(n - 1.0)));
    label = texelFetch(observed, ivec3(t, v_grid.x), 0).r == 0xFFFFFFFFu ? 2.0 : 1.0;
  }
  result = vec4(label, 0.0, 0.0, 0.0);
})";

// Obstacles only fill the depth buffer (the thesis's "obstacles (depth only)"); their label is the cleared 0.
const char* kFaceDepthFragment = R"(#version 320 es
void main() {})";

const char* kScreenVertex = R"(#version 320 es
const vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
void main() { gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0); })";

// Equirectangular projection: pixel centre → azimuth, elevation → direction → nearest cube-map texel.
const char* kEquirectFragment = R"(#version 320 es
precision highp float;
uniform highp samplerCube cube;
uniform vec2 size;
out vec4 result;
void main() {
  const float pi = 3.14159265358979;
  float azimuth = -pi + 2.0 * pi * gl_FragCoord.x / size.x;
  float elevation = 0.5 * pi - pi * gl_FragCoord.y / size.y;
  vec3 d = vec3(cos(elevation) * cos(azimuth), cos(elevation) * sin(azimuth), sin(elevation));
  result = texture(cube, d);
})";

}  // namespace

struct GlPanorama::Impl {
  gl::Context* context;
  PanoramaOptions options;
  bool layered = false;
  std::string note;
  std::optional<gl::Program> label_program;
  std::optional<gl::Program> depth_program;
  gl::VertexArray obstacle_vao;
  gl::Buffer obstacle_buffer;
  GLsizei obstacle_vertices = 0;
  gl::Program equirect_program;
  gl::VertexArray scene_vao;
  gl::Buffer scene_buffer;
  GLsizei scene_vertices = 0;
  gl::VertexArray surface_vao;
  gl::Buffer surface_buffer;
  GLsizei surface_vertices = 0;
  gl::VertexArray empty_vao;
  gl::Texture cube;
  gl::Texture cube_depth;
  gl::Texture panorama;
  gl::Framebuffer cube_fbo;
  gl::Framebuffer panorama_fbo;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();

  Impl(gl::Context& c, const PanoramaOptions& o)
      : context(&c),
        options(o),
        equirect_program(gl::Program::graphics(kScreenVertex, kEquirectFragment, "nbv/panorama.cpp (equirectangular)")) {}
};

bool GlPanorama::supported(const gl::Features& features, std::string* why) {
  if (features.major * 10 + features.minor >= 32 && features.float_colour_buffers) return true;
  if (why != nullptr) *why = features.renderer + " lacks GLES 3.2 float colour attachments; use CpuPanorama";
  return false;
}

GlPanorama::GlPanorama(gl::Context& context, const scene::Scene& scene, const scene::PosedGeometry& geometry,
                       const RoiTexels& roi, const PanoramaOptions& options) {
  requireValid(options, "panorama options");
  context.makeCurrent();
  impl_ = std::make_unique<Impl>(context, options);
  Impl& m = *impl_;
  const gl::Features features = context.features();
  m.layered = options.layered && features.geometry_shaders;
  if (options.layered && !m.layered) {
    m.note = features.renderer + ": no geometry shaders; rendering the six cube faces in six passes";
  }
  m.label_program.emplace(m.layered ? gl::Program::graphics(kLayeredVertex, kLayeredGeometry, kLabelFragment,
                                                            "nbv/panorama.cpp (layered cube map)")
                                    : gl::Program::graphics(kFaceVertex, kLabelFragment, "nbv/panorama.cpp (cube face)"));
  m.depth_program.emplace(m.layered ? gl::Program::graphics(kLayeredVertex, kLayeredGeometry, kFaceDepthFragment,
                                                            "nbv/panorama.cpp (layered cube map depth)")
                                    : gl::Program::graphics(kFaceVertex, kFaceDepthFragment, "nbv/panorama.cpp (cube face depth)"));
  m.label_program->use();
  glUniform1i(m.label_program->uniform("observed"), 0);
  m.equirect_program.use();
  glUniform1i(m.equirect_program.uniform("cube"), 1);
  glUniform2f(m.equirect_program.uniform("size"), static_cast<float>(options.width),
              static_cast<float>(options.width / 2));
  m.cube.storageCube(GL_RGBA32F, options.face_size);
  m.cube_depth.storageCube(GL_DEPTH_COMPONENT32F, options.face_size);
  m.panorama.storage2D(GL_RGBA32F, options.width, options.width / 2);
  m.panorama_fbo.bind();
  m.panorama_fbo.attach(GL_COLOR_ATTACHMENT0, m.panorama);
  m.panorama_fbo.checkComplete("panorama");
  if (m.layered) {
    m.cube_fbo.bind();
    m.cube_fbo.attachLayered(GL_COLOR_ATTACHMENT0, m.cube);
    m.cube_fbo.attachLayered(GL_DEPTH_ATTACHMENT, m.cube_depth);
    m.cube_fbo.checkComplete("layered cube map");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  setGeometry(scene, geometry, roi);
}

GlPanorama::~GlPanorama() {
  if (impl_) impl_->context->makeCurrent();
}

void GlPanorama::setGeometry(const scene::Scene& scene, const scene::PosedGeometry& geometry, const RoiTexels& roi) {
  if (roi.triangle_roi.size() != geometry.triangles.size()) {
    throw std::invalid_argument("GlPanorama: the texel grids belong to other geometry");
  }
  Impl& m = *impl_;
  m.context->makeCurrent();
  // Per triangle: 0 obstacle, 1 region of interest, 2 camera surface.
  std::vector<std::uint8_t> kind = detail::cameraSurfaceTriangles(scene, geometry);
  for (std::size_t t = 0; t < kind.size(); ++t) kind[t] = kind[t] ? 2 : (roi.triangle_roi[t] >= 0 ? 1 : 0);
  const auto obstacle_vertices = detail::labelledVertices(geometry, roi, kind, 0, false, 0.0f);
  detail::uploadRoiVertices(m.obstacle_vao, m.obstacle_buffer, obstacle_vertices);
  m.obstacle_vertices = static_cast<GLsizei>(obstacle_vertices.size());
  const auto scene_vertices = detail::labelledVertices(geometry, roi, kind, 1, false, 0.0f);
  detail::uploadRoiVertices(m.scene_vao, m.scene_buffer, scene_vertices);
  m.scene_vertices = static_cast<GLsizei>(scene_vertices.size());
  const auto surface_vertices = detail::labelledVertices(geometry, roi, kind, 2, true,
                                                         static_cast<float>(m.options.camera_height));
  detail::uploadRoiVertices(m.surface_vao, m.surface_buffer, surface_vertices);
  m.surface_vertices = static_cast<GLsizei>(surface_vertices.size());
}

void GlPanorama::render(const Eigen::Vector3d& centre, const GlInformationGain& observed) {
  Impl& m = *impl_;
  m.context->makeCurrent();
  const int n = m.options.face_size;
  std::array<Eigen::Matrix4f, 6> faces;
  for (int f = 0; f < 6; ++f) faces[static_cast<std::size_t>(f)] = detail::cubeFaceViewProjection(f, centre, m.options);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, observed.observedTexture().id());
  glViewport(0, 0, n, n);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);  // the mirrored face frames undo the projection's flip of the winding
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const float far_depth = 1.0f;
  // Pass 1: obstacles into the depth buffer only; pass 2: the regions' labels (r); pass 3: the camera surfaces
  // (g, b, a) where nothing of passes 1–2 is nearer.
  const char* matrix = m.layered ? "faces" : "view_projection";
  const GLint depth_matrix = m.depth_program->uniform(matrix);
  const GLint label_matrix = m.label_program->uniform(matrix);
  const auto draw = [&](const Eigen::Matrix4f* matrices, GLsizei count) {
    m.depth_program->use();
    glUniformMatrix4fv(depth_matrix, count, GL_FALSE, matrices->data());
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    m.obstacle_vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, m.obstacle_vertices);
    m.label_program->use();
    glUniformMatrix4fv(label_matrix, count, GL_FALSE, matrices->data());
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    m.scene_vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, m.scene_vertices);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    m.surface_vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, m.surface_vertices);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  };
  m.cube_fbo.bind();
  if (m.layered) {
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    draw(faces.data(), 6);
  } else {
    for (int f = 0; f < 6; ++f) {
      m.cube_fbo.attachCubeFace(GL_COLOR_ATTACHMENT0, m.cube, f);
      m.cube_fbo.attachCubeFace(GL_DEPTH_ATTACHMENT, m.cube_depth, f);
      if (f == 0) m.cube_fbo.checkComplete("cube face");
      glClearBufferfv(GL_COLOR, 0, zero);
      glClearBufferfv(GL_DEPTH, 0, &far_depth);
      draw(&faces[static_cast<std::size_t>(f)], 1);
    }
  }
  gl::checkError("GlPanorama::render (cube map)");
  // Equirectangular projection.
  m.panorama_fbo.bind();
  glViewport(0, 0, m.options.width, m.options.width / 2);
  glDisable(GL_DEPTH_TEST);
  m.equirect_program.use();
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_CUBE_MAP, m.cube.id());
  m.empty_vao.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glActiveTexture(GL_TEXTURE0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glEnable(GL_DEPTH_TEST);
  gl::checkError("GlPanorama::render (equirectangular)");
  m.centre = centre;
}

Panorama GlPanorama::read() const {
  const Impl& m = *impl_;
  m.context->makeCurrent();
  Panorama out;
  out.width = m.options.width;
  out.height = m.options.width / 2;
  out.centre = m.centre;
  const std::size_t pixels = static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height);
  std::vector<float> rgba(4 * pixels);
  m.panorama_fbo.bind();
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, out.width, out.height, GL_RGBA, GL_FLOAT, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::checkError("GlPanorama::read (glReadPixels)");
  out.label.resize(pixels);
  out.reachable.resize(pixels);
  out.surface_xy.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    out.label[i] = static_cast<std::uint8_t>(rgba[4 * i] + 0.5f);
    out.reachable[i] = rgba[4 * i + 3] > 0.5f ? 1 : 0;
    out.surface_xy[i] = out.reachable[i] ? Eigen::Vector2f(rgba[4 * i + 1], rgba[4 * i + 2]) : Eigen::Vector2f::Zero();
  }
  return out;
}

const gl::Texture& GlPanorama::texture() const { return impl_->panorama; }

bool GlPanorama::layered() const { return impl_->layered; }

const std::string& GlPanorama::note() const { return impl_->note; }

const PanoramaOptions& GlPanorama::options() const { return impl_->options; }

}  // namespace hnav::nbv
