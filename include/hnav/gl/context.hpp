#pragma once
/// @file
/// Headless OpenGL ES 3.2 through EGL (thesis ch. 6.4: the GPU algorithms run on the GLES 3.2 pipeline).
/// No window and no display server: EGL_PLATFORM_DEVICE_EXT devices are tried first (a GPU's vendor driver),
/// then Mesa's surfaceless platform (llvmpipe on machines without a GPU). A surfaceless context has no default
/// framebuffer, so everything renders into framebuffer objects (gl/objects.hpp).

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hnav::gl {

/// A GL call failed: what() names the call and the GL error (e.g. "glTexImage2D: GL_INVALID_VALUE").
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// No EGL display could give a GLES 3.2 context; what() lists every platform tried and why it failed.
class GlUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws GlError naming `call` when glGetError() reports an error (all pending errors are drained).
void checkError(const char* call);

/// Options of Context::create().
struct ContextOptions {
  int device = -1;                ///< EGL device index to use (-1: the first that works)
  bool allow_device = true;       ///< try EGL_PLATFORM_DEVICE_EXT devices
  bool allow_surfaceless = true;  ///< try Mesa's surfaceless platform
  bool debug = false;             ///< request a debug context

  bool isValid(std::string* why) const;
};

/// What the current context offers: the features ch. 6 relies on (compute shaders, image load/store, atomic
/// counters, transform feedback) and the limits that bound the algorithms.
struct Features {
  std::string platform;            ///< "device N" or "surfaceless"
  std::string egl_vendor;          ///< EGL_VENDOR of the display
  std::string vendor;              ///< GL_VENDOR
  std::string renderer;            ///< GL_RENDERER (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)")
  std::string version;             ///< GL_VERSION
  std::string glsl_version;        ///< GL_SHADING_LANGUAGE_VERSION
  int major = 0;                   ///< GLES major version
  int minor = 0;                   ///< GLES minor version
  bool compute_shaders = false;    ///< GLES ≥ 3.1 with a non-zero compute work-group size
  bool image_load_store = false;   ///< image units available to fragment and compute shaders
  bool atomic_counters = false;    ///< atomic counters in fragment and compute shaders
  bool transform_feedback = false; ///< separate transform-feedback attributes available
  bool geometry_shaders = false;   ///< GLES 3.2 or EXT_geometry_shader
  bool float_colour_buffers = false;  ///< 32-bit float colour attachments (EXT_color_buffer_float, core in 3.2)
  int max_texture_size = 0;        ///< GL_MAX_TEXTURE_SIZE, texels
  int max_draw_buffers = 0;        ///< GL_MAX_DRAW_BUFFERS
  int max_compute_invocations = 0; ///< GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS
  int max_image_units = 0;         ///< GL_MAX_IMAGE_UNITS
  int max_fragment_atomic_counters = 0;  ///< GL_MAX_FRAGMENT_ATOMIC_COUNTERS
  int max_ssbo_bindings = 0;       ///< GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS
  int max_geometry_image_uniforms = 0;  ///< GL_MAX_GEOMETRY_IMAGE_UNIFORMS (0 without geometry shaders)
  bool geometry_image_access = false;   ///< geometry shaders may read and write images (Alg. 6.3 needs it)
  std::vector<std::string> extensions;  ///< GL_EXTENSIONS

  nlohmann::json toJson() const;
  /// A few human-readable lines.
  std::string briefReport() const;
  /// "" when geometry shaders can access images; otherwise one line saying what is missing and that `fallback`
  /// is used instead (the thesis's notebook GPU lacked it, Table 6.2), for a caller to pass on to the user.
  std::string geometryImageAccessNote(const std::string& fallback) const;
};

/// An EGL display + GLES 3.2 context without surfaces, current on the thread that created it. Move-only; the
/// destructor releases the context (and the display when no other Context uses it).
class Context {
 public:
  /// Creates a context; throws GlUnavailable with every attempt's reason when none works.
  static Context create(const ContextOptions& options = {});

  Context(Context&& other) noexcept;
  Context& operator=(Context&& other) noexcept;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context();

  /// Makes this context current on the calling thread (surfaceless).
  void makeCurrent() const;
  /// Probes the features of this context (makes it current first).
  Features features() const;
  /// "device N" or "surfaceless".
  const std::string& platform() const { return platform_; }

 private:
  Context() = default;
  void release() noexcept;

  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_;
};

}  // namespace hnav::gl
