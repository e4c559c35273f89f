// Colour, metric depth, normal and object-id renders with OpenGL ES 3.2 into one multi-target FBO.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

#include "hnav/core/error.hpp"
#include "hnav/gl/objects.hpp"
#include "hnav/scene/render.hpp"
#include "shading.hpp"

namespace hnav::scene {
namespace {

const char* kVertexShader = R"(#version 300 es
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
layout(location = 3) in uint object_id;
layout(location = 4) in vec2 uv;
uniform mat4 view;        // camera <- world, OpenCV axes
uniform mat4 projection;  // camera -> clip, NDC y down the image
out vec3 v_camera;
out vec3 v_normal;
out vec3 v_colour;
out vec2 v_uv;
flat out uint v_id;
void main() {
  vec4 c = view * vec4(position, 1.0);
  v_camera = c.xyz;
  v_normal = normal;
  v_colour = colour;
  v_id = object_id;
  v_uv = uv;
  gl_Position = projection * c;
})";

const char* kFragmentShader = R"(#version 300 es
precision highp float;
precision highp int;
uniform mat4 view;
uniform float ambient;
uniform bool textured;      // the draw's triangles are textured: colour × texel
uniform sampler2D surface;  // GL_LINEAR, GL_REPEAT, image row 0 uploaded first (so t = 1 - v)
in vec3 v_camera;
in vec3 v_normal;
in vec3 v_colour;
in vec2 v_uv;
flat in uint v_id;
layout(location = 0) out vec4 out_colour;
layout(location = 1) out float out_depth;   // metres along the optical axis
layout(location = 2) out vec4 out_normal;   // world frame
layout(location = 3) out uint out_id;
void main() {
  vec3 n = normalize(v_normal);
  float s = ambient + (1.0 - ambient) * abs(dot(mat3(view) * n, normalize(v_camera)));
  vec3 base = v_colour;
  if (textured) base *= texture(surface, vec2(v_uv.x, 1.0 - v_uv.y)).rgb;
  out_colour = vec4(clamp(base * s, 0.0, 1.0), 1.0);
  out_depth = v_camera.z;
  out_normal = vec4(n, 0.0);
  out_id = v_id;
})";

// Reads the current read buffer with the implementation's preferred one-channel format when it offers one.
template <typename T>
void readChannel(int width, int height, GLenum single, GLenum quad, GLenum type, std::vector<T>& out, int keep) {
  GLint format = 0;
  GLint read_type = 0;
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT, &format);
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE, &read_type);
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (keep == 1 && static_cast<GLenum>(format) == single && static_cast<GLenum>(read_type) == type) {
    out.resize(pixels);
    glReadPixels(0, 0, width, height, single, type, out.data());
    gl::checkError("glReadPixels(single channel)");
    return;
  }
  std::vector<T> rgba(4 * pixels);
  glReadPixels(0, 0, width, height, quad, type, rgba.data());
  gl::checkError("glReadPixels(RGBA)");
  out.resize(static_cast<std::size_t>(keep) * pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int k = 0; k < keep; ++k) out[static_cast<std::size_t>(keep) * i + static_cast<std::size_t>(k)] = rgba[4 * i + static_cast<std::size_t>(k)];
  }
}

}  // namespace

struct GlRenderer::Impl {
  gl::Context* context;
  gl::Program program;
  gl::VertexArray vao;
  gl::Buffer vertices;
  gl::Buffer indices;
  GLsizei index_count = 0;
  struct Draw {           // a run of triangles with one texture (-1: none) in the index buffer
    int texture = -1;
    GLsizei first = 0;    // index offset
    GLsizei count = 0;    // indices
  };
  std::vector<Draw> draws;
  std::vector<gl::Texture> textures;
  GLint textured_location;
  int width = 0;
  int height = 0;
  std::optional<gl::Framebuffer> fbo;
  std::optional<gl::Texture> colour;
  std::optional<gl::Texture> depth;
  std::optional<gl::Texture> normal;
  std::optional<gl::Texture> ids;
  std::optional<gl::Renderbuffer> zbuffer;
  GLint view_location;
  GLint projection_location;

  explicit Impl(gl::Context& c)
      : context(&c),
        program(gl::Program::graphics(kVertexShader, kFragmentShader, "scene/gl_renderer.cpp (render shaders)")) {
    view_location = program.uniform("view");
    projection_location = program.uniform("projection");
    textured_location = program.uniform("textured");
    program.use();
    glUniform1i(program.uniform("surface"), 0);
    glUniform1f(program.uniform("ambient"), detail::kAmbient);
  }

  void resize(int w, int h) {
    if (fbo && w == width && h == height) return;
    fbo.emplace();
    colour.emplace();
    depth.emplace();
    normal.emplace();
    ids.emplace();
    zbuffer.emplace();
    colour->storage2D(GL_RGBA8, w, h);
    depth->storage2D(GL_R32F, w, h);
    normal->storage2D(GL_RGBA16F, w, h);
    ids->storage2D(GL_R32UI, w, h);
    zbuffer->storage(GL_DEPTH_COMPONENT32F, w, h);
    fbo->bind();
    fbo->attach(GL_COLOR_ATTACHMENT0, *colour);
    fbo->attach(GL_COLOR_ATTACHMENT1, *depth);
    fbo->attach(GL_COLOR_ATTACHMENT2, *normal);
    fbo->attach(GL_COLOR_ATTACHMENT3, *ids);
    fbo->attach(GL_DEPTH_ATTACHMENT, *zbuffer);
    const GLenum all[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
    glDrawBuffers(4, all);
    fbo->checkComplete("scene render targets");
    width = w;
    height = h;
  }
};

GlRenderer::GlRenderer(gl::Context& context) {
  context.makeCurrent();
  impl_ = std::make_unique<Impl>(context);
}

GlRenderer::~GlRenderer() {
  if (impl_) impl_->context->makeCurrent();
}

void GlRenderer::setGeometry(const PosedGeometry& geometry) {
  impl_->context->makeCurrent();
  // Interleaved: position, normal, colour (floats) and the object id (uint) per vertex.
  struct Vertex {
    float p[3];
    float n[3];
    float c[3];
    std::uint32_t id;
    float uv[2];
  };
  std::vector<Vertex> data(geometry.positions.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      data[i].p[k] = geometry.positions[i][k];
      data[i].n[k] = geometry.normals[i][k];
      data[i].c[k] = geometry.colours[i][k];
    }
    data[i].id = geometry.object_ids[i];
    data[i].uv[0] = geometry.uvs[i].x();
    data[i].uv[1] = geometry.uvs[i].y();
  }
  impl_->vao.bind();
  impl_->vertices.data(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(Vertex)), data.data());
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, p)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, n)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, c)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(offsetof(Vertex, id)));
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, uv)));
  // Triangles grouped by texture (stable, so untextured scenes draw in their own order): one draw per group.
  std::vector<std::array<std::uint32_t, 3>> sorted = geometry.triangles;
  std::stable_sort(sorted.begin(), sorted.end(), [&](const auto& a, const auto& b) {
    return geometry.texture_ids[a[0]] < geometry.texture_ids[b[0]];
  });
  impl_->draws.clear();
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const int texture = geometry.texture_ids[sorted[i][0]];
    if (impl_->draws.empty() || impl_->draws.back().texture != texture) {
      impl_->draws.push_back({texture, static_cast<GLsizei>(3 * i), 0});
    }
    impl_->draws.back().count += 3;
  }
  impl_->indices.data(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(sorted.size() * sizeof(sorted[0])),
                      sorted.data());
  impl_->index_count = static_cast<GLsizei>(3 * sorted.size());
  impl_->textures.clear();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const Texture& texture : geometry.textures) {
    impl_->textures.emplace_back();
    gl::Texture& t = impl_->textures.back();
    t.storage2D(GL_RGB8, texture.width, texture.height);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, texture.width, texture.height, GL_RGB, GL_UNSIGNED_BYTE, texture.rgb.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }
  gl::checkError("GlRenderer::setGeometry");
}

RenderImages GlRenderer::render(const CameraModel& camera, const RenderSelection& what) {
  std::string why;
  if (!camera.isValid(&why)) throw InputError("camera", why);
  impl_->context->makeCurrent();
  impl_->resize(camera.width, camera.height);
  impl_->fbo->bind();
  const auto target = [](bool wanted, GLenum attachment) { return wanted ? attachment : static_cast<GLenum>(GL_NONE); };
  const GLenum buffers[4] = {target(what.colour, GL_COLOR_ATTACHMENT0), target(what.depth, GL_COLOR_ATTACHMENT1),
                             target(what.normal, GL_COLOR_ATTACHMENT2), target(what.object_id, GL_COLOR_ATTACHMENT3)};
  glDrawBuffers(4, buffers);
  glViewport(0, 0, camera.width, camera.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const GLuint zero_id[4] = {0, 0, 0, 0};
  const float far_depth = 1.0f;
  if (what.colour) glClearBufferfv(GL_COLOR, 0, zero);
  if (what.depth) glClearBufferfv(GL_COLOR, 1, zero);
  if (what.normal) glClearBufferfv(GL_COLOR, 2, zero);
  if (what.object_id) glClearBufferuiv(GL_COLOR, 3, zero_id);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl::checkError("glClearBuffer (scene render targets)");
  impl_->program.use();
  const Eigen::Matrix4f view = camera.pose.inverse().matrix().cast<float>();
  const Eigen::Matrix4f projection = projectionMatrix(camera);
  glUniformMatrix4fv(impl_->view_location, 1, GL_FALSE, view.data());  // Eigen is column-major like GL
  glUniformMatrix4fv(impl_->projection_location, 1, GL_FALSE, projection.data());
  impl_->vao.bind();
  glActiveTexture(GL_TEXTURE0);
  for (const auto& draw : impl_->draws) {
    glUniform1i(impl_->textured_location, draw.texture >= 0 ? 1 : 0);
    if (draw.texture >= 0) glBindTexture(GL_TEXTURE_2D, impl_->textures[static_cast<std::size_t>(draw.texture)].id());
    glDrawElements(GL_TRIANGLES, draw.count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::uintptr_t>(draw.first) * sizeof(std::uint32_t)));
  }
  gl::checkError("glDrawElements (scene)");

  RenderImages out;
  out.width = camera.width;
  out.height = camera.height;
  if (what.colour) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    readChannel<std::uint8_t>(camera.width, camera.height, GL_RGB, GL_RGBA, GL_UNSIGNED_BYTE, out.colour, 3);
  }
  if (what.depth) {
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    readChannel<float>(camera.width, camera.height, GL_RED, GL_RGBA, GL_FLOAT, out.depth, 1);
  }
  if (what.normal) {
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    readChannel<float>(camera.width, camera.height, GL_RGB, GL_RGBA, GL_FLOAT, out.normal, 3);
  }
  if (what.object_id) {
    glReadBuffer(GL_COLOR_ATTACHMENT3);
    readChannel<std::uint32_t>(camera.width, camera.height, GL_RED_INTEGER, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
                               out.object_id, 1);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

Eigen::Matrix4f projectionMatrix(const CameraModel& camera) {
  const double w = camera.width;
  const double h = camera.height;
  const double n = camera.near;
  const double f = camera.far;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * camera.fx / w;
  p(0, 2) = 2.0 * (camera.cx + 0.5) / w - 1.0;
  p(1, 1) = 2.0 * camera.fy / h;
  p(1, 2) = 2.0 * (camera.cy + 0.5) / h - 1.0;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p.cast<float>();
}

}  // namespace hnav::scene
