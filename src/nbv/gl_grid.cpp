// Full-screen grid passes and texture transfers shared by the nbv GL kernels.

#include "gl_grid.hpp"

#include "hnav/gl/context.hpp"

namespace hnav::nbv::detail {

const char* const kShaderHeader =
    "#version 320 es\n"
    "precision highp float;\nprecision highp int;\n"
    "precision highp usampler2D;\nprecision highp isampler2D;\nprecision highp sampler2D;\n";

const char* const kFullscreenVertex =
    "#version 320 es\n"
    "void main() {\n"
    "  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
    "  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);\n"
    "}\n";

gl::Texture gridTexture(GLenum internal_format, int width, int height) {
  gl::Texture texture;
  texture.storage2D(internal_format, width, height);
  return texture;
}

void uploadTexels(const gl::Texture& texture, int width, int height, GLenum format, GLenum type, const void* data) {
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, format, type, data);
  gl::checkError("glTexSubImage2D");
}

void resetGridState() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_RASTERIZER_DISCARD);
}

void drawGrid(const gl::Program& program, const gl::Framebuffer& framebuffer, int width, int height) {
  framebuffer.bind();
  glViewport(0, 0, width, height);
  program.use();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  gl::checkError("glDrawArrays (grid pass)");
}

void bindSampler(const gl::Program& program, const char* name, int unit, GLuint texture) {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(program.uniform(name), unit);
}

namespace {

template <typename T>
std::vector<T> readRed(const gl::Framebuffer& framebuffer, int attachment, int width, int height, GLenum format,
                       GLenum type) {
  framebuffer.bind();
  glReadBuffer(static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + attachment));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<T> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glReadPixels(0, 0, width, height, format, type, rgba.data());
  gl::checkError("glReadPixels");
  std::vector<T> red(rgba.size() / 4);
  for (std::size_t i = 0; i < red.size(); ++i) red[i] = rgba[4 * i];
  return red;
}

}  // namespace

std::vector<std::uint32_t> readUintTexels(const gl::Framebuffer& framebuffer, int attachment, int width,
                                          int height) {
  return readRed<std::uint32_t>(framebuffer, attachment, width, height, GL_RGBA_INTEGER, GL_UNSIGNED_INT);
}

std::vector<float> readFloatTexels(const gl::Framebuffer& framebuffer, int attachment, int width, int height) {
  return readRed<float>(framebuffer, attachment, width, height, GL_RGBA, GL_FLOAT);
}

void requireFeature(bool available, const std::string& what, const std::string& feature) {
  if (!available) throw gl::GlUnavailable(what + ": the GL driver lacks " + feature);
}

}  // namespace hnav::nbv::detail
