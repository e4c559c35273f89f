#pragma once
/// @file
/// RAII wrappers of GLES objects (buffers, textures, renderbuffers, framebuffers, vertex arrays, queries,
/// shader programs). Each owns one GL name, deletes it on destruction and is move-only. They need a current
/// Context (gl/context.hpp) for their whole life.

#include <GLES3/gl32.h>

#include <string>
#include <vector>

namespace hnav::gl {

/// The kinds of GL object that Object can own.
enum class ObjectKind { kBuffer, kTexture, kRenderbuffer, kFramebuffer, kVertexArray, kQuery, kTransformFeedback };

/// One owned GL object name (glGen* on construction, glDelete* on destruction).
class Object {
 public:
  explicit Object(ObjectKind kind);
  Object(Object&& other) noexcept : kind_(other.kind_), id_(other.id_) { other.id_ = 0; }
  Object& operator=(Object&& other) noexcept;
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  ~Object();

  GLuint id() const { return id_; }
  ObjectKind kind() const { return kind_; }

 private:
  void release() noexcept;
  ObjectKind kind_;
  GLuint id_ = 0;
};

/// A buffer object; data() uploads (re-specifies) its whole store.
class Buffer : public Object {
 public:
  Buffer() : Object(ObjectKind::kBuffer) {}
  /// glBufferData on `target` (GL_ARRAY_BUFFER, GL_SHADER_STORAGE_BUFFER …); leaves it bound there.
  void data(GLenum target, GLsizeiptr bytes, const void* data, GLenum usage = GL_STATIC_DRAW);
};

/// A texture object.
class Texture : public Object {
 public:
  Texture() : Object(ObjectKind::kTexture) {}
  /// Immutable 2D storage (glTexStorage2D, one level, nearest filtering); leaves it bound to GL_TEXTURE_2D.
  void storage2D(GLenum internal_format, int width, int height);
  /// Immutable cube-map storage, six size × size faces (one level, nearest filtering, clamped at the edges);
  /// leaves it bound to GL_TEXTURE_CUBE_MAP. Faces are layers 0..5 in GL's order +X, −X, +Y, −Y, +Z, −Z.
  void storageCube(GLenum internal_format, int size);
  /// Immutable 2D-array storage, `layers` width × height images (one level, nearest filtering); leaves it
  /// bound to GL_TEXTURE_2D_ARRAY.
  void storage2DArray(GLenum internal_format, int width, int height, int layers);
};

/// A renderbuffer object.
class Renderbuffer : public Object {
 public:
  Renderbuffer() : Object(ObjectKind::kRenderbuffer) {}
  /// glRenderbufferStorage (e.g. GL_DEPTH_COMPONENT32F).
  void storage(GLenum internal_format, int width, int height);
};

/// A framebuffer object.
class Framebuffer : public Object {
 public:
  Framebuffer() : Object(ObjectKind::kFramebuffer) {}
  /// Binds it to GL_FRAMEBUFFER.
  void bind() const;
  /// Attaches a 2D texture at `attachment` (GL_COLOR_ATTACHMENTi, GL_DEPTH_ATTACHMENT) of the bound FBO.
  void attach(GLenum attachment, const Texture& texture) const;
  /// Attaches face `face` (0..5: +X, −X, +Y, −Y, +Z, −Z) of a cube-map texture at `attachment` of the bound FBO.
  void attachCubeFace(GLenum attachment, const Texture& cube, int face) const;
  /// Attaches every layer of a cube-map or array texture (layered rendering: a geometry shader picks the layer
  /// with gl_Layer) at `attachment` of the bound FBO (GLES 3.2).
  void attachLayered(GLenum attachment, const Texture& texture) const;
  /// Attaches a renderbuffer at `attachment` of the bound FBO.
  void attach(GLenum attachment, const Renderbuffer& renderbuffer) const;
  /// Throws GlError with the status name when the bound framebuffer is incomplete; `what` names it.
  void checkComplete(const std::string& what) const;
};

/// A vertex array object.
class VertexArray : public Object {
 public:
  VertexArray() : Object(ObjectKind::kVertexArray) {}
  void bind() const;
};

/// A query object (GL_ANY_SAMPLES_PASSED, GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN).
class Query : public Object {
 public:
  Query() : Object(ObjectKind::kQuery) {}
  void begin(GLenum target);
  void end();
  /// Waits for and returns GL_QUERY_RESULT.
  GLuint result() const;

 private:
  GLenum target_ = 0;
};

/// A linked shader program. Compile and link failures throw GlError with the stage, the source name (file) and
/// the driver's info log.
class Program {
 public:
  /// Vertex + fragment program; `name` names the sources in errors (e.g. "scene/render.glsl").
  static Program graphics(const std::string& vertex, const std::string& fragment, const std::string& name);
  /// Vertex + geometry + fragment program (GLES 3.2 or EXT_geometry_shader; Features::geometry_shaders).
  static Program graphics(const std::string& vertex, const std::string& geometry, const std::string& fragment,
                          const std::string& name);
  /// Compute program (GLES ≥ 3.1).
  static Program compute(const std::string& source, const std::string& name);
  /// Program whose outputs `varyings` are captured by transform feedback (interleaved): the vertex shader's, or
  /// with a non-empty `geometry` source (GLES 3.2) the geometry shader's, which may emit any number of vertices
  /// per input primitive. The fragment stage is an empty shader; the caller discards rasterisation.
  static Program transformFeedback(const std::string& vertex, const std::vector<std::string>& varyings,
                                   const std::string& name, const std::string& geometry = {});

  Program(Program&& other) noexcept : id_(other.id_), name_(std::move(other.name_)) { other.id_ = 0; }
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  ~Program();

  GLuint id() const { return id_; }
  /// glUseProgram.
  void use() const;
  /// Uniform location; throws GlError naming the program when the uniform does not exist (or was optimised out).
  GLint uniform(const char* name) const;

 private:
  Program(GLuint id, std::string name) : id_(id), name_(std::move(name)) {}
  GLuint id_ = 0;
  std::string name_;
};

}  // namespace hnav::gl
