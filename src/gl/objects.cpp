// RAII GL objects and shader programs.

#include "hnav/gl/objects.hpp"

#include <stdexcept>
#include <utility>

#include "hnav/gl/context.hpp"

namespace hnav::gl {

Object::Object(ObjectKind kind) : kind_(kind) {
  switch (kind_) {
    case ObjectKind::kBuffer: glGenBuffers(1, &id_); break;
    case ObjectKind::kTexture: glGenTextures(1, &id_); break;
    case ObjectKind::kRenderbuffer: glGenRenderbuffers(1, &id_); break;
    case ObjectKind::kFramebuffer: glGenFramebuffers(1, &id_); break;
    case ObjectKind::kVertexArray: glGenVertexArrays(1, &id_); break;
    case ObjectKind::kQuery: glGenQueries(1, &id_); break;
    case ObjectKind::kTransformFeedback: glGenTransformFeedbacks(1, &id_); break;
  }
  checkError("glGen* (object creation)");
  if (id_ == 0) throw GlError("glGen*: returned name 0 (is a context current?)");
}

Object& Object::operator=(Object&& other) noexcept {
  if (this != &other) {
    release();
    kind_ = other.kind_;
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

Object::~Object() { release(); }

void Object::release() noexcept {
  if (id_ == 0) return;
  switch (kind_) {
    case ObjectKind::kBuffer: glDeleteBuffers(1, &id_); break;
    case ObjectKind::kTexture: glDeleteTextures(1, &id_); break;
    case ObjectKind::kRenderbuffer: glDeleteRenderbuffers(1, &id_); break;
    case ObjectKind::kFramebuffer: glDeleteFramebuffers(1, &id_); break;
    case ObjectKind::kVertexArray: glDeleteVertexArrays(1, &id_); break;
    case ObjectKind::kQuery: glDeleteQueries(1, &id_); break;
    case ObjectKind::kTransformFeedback: glDeleteTransformFeedbacks(1, &id_); break;
  }
  id_ = 0;
}

void Buffer::data(GLenum target, GLsizeiptr bytes, const void* data, GLenum usage) {
  glBindBuffer(target, id());
  glBufferData(target, bytes, data, usage);
  checkError("glBufferData");
}

void Texture::storage2D(GLenum internal_format, int width, int height) {
  glBindTexture(GL_TEXTURE_2D, id());
  glTexStorage2D(GL_TEXTURE_2D, 1, internal_format, width, height);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  checkError("glTexStorage2D");
}

void Texture::storageCube(GLenum internal_format, int size) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, id());
  glTexStorage2D(GL_TEXTURE_CUBE_MAP, 1, internal_format, size, size);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  checkError("glTexStorage2D(GL_TEXTURE_CUBE_MAP)");
}

void Texture::storage2DArray(GLenum internal_format, int width, int height, int layers) {
  glBindTexture(GL_TEXTURE_2D_ARRAY, id());
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, internal_format, width, height, layers);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  checkError("glTexStorage3D(GL_TEXTURE_2D_ARRAY)");
}

void Renderbuffer::storage(GLenum internal_format, int width, int height) {
  glBindRenderbuffer(GL_RENDERBUFFER, id());
  glRenderbufferStorage(GL_RENDERBUFFER, internal_format, width, height);
  checkError("glRenderbufferStorage");
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, id());
  checkError("glBindFramebuffer");
}

void Framebuffer::attach(GLenum attachment, const Texture& texture) const {
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture.id(), 0);
  checkError("glFramebufferTexture2D");
}

void Framebuffer::attachCubeFace(GLenum attachment, const Texture& cube, int face) const {
  if (face < 0 || face > 5) throw std::invalid_argument("Framebuffer::attachCubeFace: face must be 0..5");
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face),
                         cube.id(), 0);
  checkError("glFramebufferTexture2D(cube face)");
}

void Framebuffer::attachLayered(GLenum attachment, const Texture& texture) const {
  glFramebufferTexture(GL_FRAMEBUFFER, attachment, texture.id(), 0);
  checkError("glFramebufferTexture (layered)");
}

void Framebuffer::attach(GLenum attachment, const Renderbuffer& renderbuffer) const {
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer.id());
  checkError("glFramebufferRenderbuffer");
}

void Framebuffer::checkComplete(const std::string& what) const {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return;
  std::string name;
  switch (status) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: name = "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT"; break;
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: name = "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT"; break;
    case GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS: name = "GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS"; break;
    case GL_FRAMEBUFFER_UNSUPPORTED: name = "GL_FRAMEBUFFER_UNSUPPORTED"; break;
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: name = "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE"; break;
    default: name = "status " + std::to_string(status);
  }
  throw GlError("glCheckFramebufferStatus(" + what + "): " + name);
}

void VertexArray::bind() const {
  glBindVertexArray(id());
  checkError("glBindVertexArray");
}

void Query::begin(GLenum target) {
  target_ = target;
  glBeginQuery(target, id());
  checkError("glBeginQuery");
}

void Query::end() {
  glEndQuery(target_);
  checkError("glEndQuery");
}

GLuint Query::result() const {
  GLuint value = 0;
  glGetQueryObjectuiv(id(), GL_QUERY_RESULT, &value);
  checkError("glGetQueryObjectuiv(GL_QUERY_RESULT)");
  return value;
}

namespace {

const char* stageName(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_COMPUTE_SHADER: return "compute";
    case GL_GEOMETRY_SHADER: return "geometry";
    default: return "shader";
  }
}

// Owns one shader object while a program is linked.
struct ShaderObject {
  GLuint id = 0;
  ~ShaderObject() {
    if (id != 0) glDeleteShader(id);
  }
};

void compile(ShaderObject& shader, GLenum stage, const std::string& source, const std::string& name) {
  shader.id = glCreateShader(stage);
  checkError("glCreateShader");
  const char* text = source.c_str();
  glShaderSource(shader.id, 1, &text, nullptr);
  glCompileShader(shader.id);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return;
  GLint length = 0;
  glGetShaderiv(shader.id, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader.id, static_cast<GLsizei>(log.size()), nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  throw GlError("glCompileShader(" + name + ", " + stageName(stage) + "): " + log);
}

GLuint link(GLuint program, const std::string& name) {
  glLinkProgram(program);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  glDeleteProgram(program);
  throw GlError("glLinkProgram(" + name + "): " + log);
}

GLuint newProgram() {
  const GLuint program = glCreateProgram();
  checkError("glCreateProgram");
  return program;
}

}  // namespace

namespace {

// Compiles every (stage, source) and links them into one program.
GLuint buildProgram(const std::vector<std::pair<GLenum, const std::string*>>& stages, const std::string& name) {
  std::vector<ShaderObject> shaders(stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) compile(shaders[i], stages[i].first, *stages[i].second, name);
  const GLuint program = newProgram();
  for (const auto& shader : shaders) glAttachShader(program, shader.id);
  return link(program, name);
}

}  // namespace

Program Program::graphics(const std::string& vertex, const std::string& fragment, const std::string& name) {
  return Program(buildProgram({{GL_VERTEX_SHADER, &vertex}, {GL_FRAGMENT_SHADER, &fragment}}, name), name);
}

Program Program::graphics(const std::string& vertex, const std::string& geometry, const std::string& fragment,
                          const std::string& name) {
  return Program(buildProgram({{GL_VERTEX_SHADER, &vertex}, {GL_GEOMETRY_SHADER, &geometry},
                               {GL_FRAGMENT_SHADER, &fragment}}, name),
                 name);
}

Program Program::compute(const std::string& source, const std::string& name) {
  ShaderObject cs;
  compile(cs, GL_COMPUTE_SHADER, source, name);
  const GLuint program = newProgram();
  glAttachShader(program, cs.id);
  return Program(link(program, name), name);
}

Program Program::transformFeedback(const std::string& vertex, const std::vector<std::string>& varyings,
                                   const std::string& name, const std::string& geometry) {
  ShaderObject vs;
  ShaderObject gs;
  ShaderObject fs;
  compile(vs, GL_VERTEX_SHADER, vertex, name);
  if (!geometry.empty()) compile(gs, GL_GEOMETRY_SHADER, geometry, name);
  // GLSL ES needs one version for all stages: the empty fragment stage copies the vertex shader's.
  std::string version = "#version 300 es";
  if (vertex.rfind("#version", 0) == 0) version = vertex.substr(0, vertex.find('\n'));
  compile(fs, GL_FRAGMENT_SHADER, version + "\nprecision highp float;\nvoid main() {}\n", name);
  const GLuint program = newProgram();
  glAttachShader(program, vs.id);
  if (!geometry.empty()) glAttachShader(program, gs.id);
  glAttachShader(program, fs.id);
  std::vector<const char*> names;
  for (const auto& v : varyings) names.push_back(v.c_str());
  glTransformFeedbackVaryings(program, static_cast<GLsizei>(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  checkError("glTransformFeedbackVaryings");
  return Program(link(program, name), name);
}

Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = other.id_;
    name_ = std::move(other.name_);
    other.id_ = 0;
  }
  return *this;
}

Program::~Program() {
  if (id_ != 0) glDeleteProgram(id_);
}

void Program::use() const {
  glUseProgram(id_);
  checkError("glUseProgram");
}

GLint Program::uniform(const char* name) const {
  const GLint location = glGetUniformLocation(id_, name);
  if (location < 0) throw GlError("glGetUniformLocation(" + name_ + "): no active uniform '" + name + "'");
  return location;
}

}  // namespace hnav::gl
