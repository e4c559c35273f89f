// EGL display and GLES 3.2 context creation without surfaces; feature probes.

#include "hnav/gl/context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl32.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>

namespace hnav::gl {
namespace {

const char* glErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

std::string eglErrorText() {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "EGL error 0x%04x", static_cast<unsigned>(eglGetError()));
  return buffer;
}

// Displays are per-platform singletons in EGL: count the Contexts on each so the last one terminates it.
// Never destroyed: a Context held in a static may be released after other statics are gone.
std::mutex& displayMutex() {
  static auto* mutex = new std::mutex;
  return *mutex;
}
std::map<EGLDisplay, int>& displayUsers() {
  static auto* users = new std::map<EGLDisplay, int>;
  return *users;
}

bool hasExtension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  std::istringstream in(list);
  std::string word;
  while (in >> word) {
    if (word == name) return true;
  }
  return false;
}

// Initialises `display`, creates a surfaceless GLES 3.2 context on it and makes it current; on failure returns
// nullptr and appends the reason to `why`.
EGLContext tryDisplay(EGLDisplay display, const ContextOptions& options, std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why = "no display (" + eglErrorText() + ")";
    return EGL_NO_CONTEXT;
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    why = "eglInitialize failed (" + eglErrorText() + ")";
    return EGL_NO_CONTEXT;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    why = "display lacks EGL_KHR_surfaceless_context";
    return EGL_NO_CONTEXT;
  }
  if (eglBindAPI(EGL_OPENGL_ES_API) != EGL_TRUE) {
    why = "eglBindAPI(EGL_OPENGL_ES_API) failed (" + eglErrorText() + ")";
    return EGL_NO_CONTEXT;
  }
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (eglChooseConfig(display, config_attributes, &config, 1, &configs) != EGL_TRUE || configs < 1) {
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
      why = "no GLES 3 config without surfaces";
      return EGL_NO_CONTEXT;
    }
    config = nullptr;  // EGL_NO_CONFIG_KHR
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                       EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    why = "eglCreateContext(GLES 3.2) failed (" + eglErrorText() + ")";
    return EGL_NO_CONTEXT;
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    why = "eglMakeCurrent without surfaces failed (" + eglErrorText() + ")";
    eglDestroyContext(display, context);
    return EGL_NO_CONTEXT;
  }
  return context;
}

void addDisplayUser(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(displayMutex());
  ++displayUsers()[display];
}

void dropDisplayUser(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(displayMutex());
  auto& users = displayUsers();
  auto it = users.find(display);
  if (it == users.end() || --it->second <= 0) {
    if (it != users.end()) users.erase(it);
    eglTerminate(display);
  }
}

std::string glString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text));
}

int glInteger(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  while (glGetError() != GL_NO_ERROR) {
  }  // an unknown enum on an older context just reads as 0
  return value;
}

}  // namespace

void checkError(const char* call) {
  GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  std::string message = std::string(call) + ": " + glErrorName(error);
  while ((error = glGetError()) != GL_NO_ERROR) message += std::string(", ") + glErrorName(error);
  throw GlError(message);
}

bool ContextOptions::isValid(std::string* why) const {
  std::string reason;
  if (device < -1) reason = "device must be -1 (any) or an index >= 0";
  if (!allow_device && !allow_surfaceless) reason = "at least one EGL platform must be allowed";
  if (why != nullptr) *why = reason;
  return reason.empty();
}

Context Context::create(const ContextOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw GlUnavailable("EGL: " + why);
  std::vector<std::string> attempts;
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (get_platform_display == nullptr) throw GlUnavailable("EGL: eglGetPlatformDisplayEXT is missing");

  Context result;
  auto accept = [&](EGLDisplay display, EGLContext context, std::string platform) {
    result.display_ = display;
    result.context_ = context;
    result.platform_ = std::move(platform);
    addDisplayUser(display);
  };
  if (options.allow_device && query_devices != nullptr) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (query_devices(16, devices, &count) != EGL_TRUE) count = 0;
    if (count == 0) attempts.push_back("EGL_PLATFORM_DEVICE_EXT: no devices");
    for (EGLint i = 0; i < count; ++i) {
      if (options.device >= 0 && options.device != i) continue;
      EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      EGLContext context = tryDisplay(display, options, why);
      if (context != EGL_NO_CONTEXT) {
        accept(display, context, "device " + std::to_string(i));
        return result;
      }
      attempts.push_back("device " + std::to_string(i) + ": " + why);
    }
  } else if (options.allow_device) {
    attempts.push_back("EGL_PLATFORM_DEVICE_EXT: eglQueryDevicesEXT is missing");
  }
  if (options.allow_surfaceless) {
    EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLContext context = tryDisplay(display, options, why);
    if (context != EGL_NO_CONTEXT) {
      accept(display, context, "surfaceless");
      return result;
    }
    attempts.push_back("surfaceless: " + why);
  }
  std::string message = "no EGL display gives a GLES 3.2 context";
  for (const auto& attempt : attempts) message += "; " + attempt;
  throw GlUnavailable(message);
}

Context::Context(Context&& other) noexcept
    : display_(other.display_), context_(other.context_), platform_(std::move(other.platform_)) {
  other.display_ = nullptr;
  other.context_ = nullptr;
}

Context& Context::operator=(Context&& other) noexcept {
  if (this != &other) {
    release();
    display_ = other.display_;
    context_ = other.context_;
    platform_ = std::move(other.platform_);
    other.display_ = nullptr;
    other.context_ = nullptr;
  }
  return *this;
}

Context::~Context() { release(); }

void Context::release() noexcept {
  if (context_ == nullptr) return;
  if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  dropDisplayUser(display_);
  context_ = nullptr;
  display_ = nullptr;
}

void Context::makeCurrent() const {
  if (context_ == nullptr) throw GlError("eglMakeCurrent: the context was moved from");
  if (eglGetCurrentContext() == context_) return;
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    throw GlError("eglMakeCurrent: " + eglErrorText());
  }
}

Features Context::features() const {
  makeCurrent();
  Features f;
  f.platform = platform_;
  const char* egl_vendor = eglQueryString(display_, EGL_VENDOR);
  f.egl_vendor = egl_vendor == nullptr ? "" : egl_vendor;
  f.vendor = glString(GL_VENDOR);
  f.renderer = glString(GL_RENDERER);
  f.version = glString(GL_VERSION);
  f.glsl_version = glString(GL_SHADING_LANGUAGE_VERSION);
  f.major = glInteger(GL_MAJOR_VERSION);
  f.minor = glInteger(GL_MINOR_VERSION);
  const int extension_count = glInteger(GL_NUM_EXTENSIONS);
  for (int i = 0; i < extension_count; ++i) {
    const GLubyte* name = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (name != nullptr) f.extensions.emplace_back(reinterpret_cast<const char*>(name));
  }
  auto has = [&](const std::string& name) {
    for (const auto& e : f.extensions) {
      if (e == name) return true;
    }
    return false;
  };
  const int version = f.major * 10 + f.minor;
  f.max_texture_size = glInteger(GL_MAX_TEXTURE_SIZE);
  f.max_draw_buffers = glInteger(GL_MAX_DRAW_BUFFERS);
  if (version >= 31) {
    f.max_compute_invocations = glInteger(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS);
    f.max_image_units = glInteger(GL_MAX_IMAGE_UNITS);
    f.max_fragment_atomic_counters = glInteger(GL_MAX_FRAGMENT_ATOMIC_COUNTERS);
    f.max_ssbo_bindings = glInteger(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS);
  }
  f.compute_shaders = version >= 31 && f.max_compute_invocations > 0;
  f.image_load_store = version >= 31 && f.max_image_units > 0;
  f.atomic_counters = version >= 31 && f.max_fragment_atomic_counters > 0;
  f.transform_feedback = version >= 30 && glInteger(GL_MAX_TRANSFORM_FEEDBACK_SEPARATE_ATTRIBS) > 0;
  f.geometry_shaders = version >= 32 || has("GL_EXT_geometry_shader");
  if (f.geometry_shaders) f.max_geometry_image_uniforms = glInteger(GL_MAX_GEOMETRY_IMAGE_UNIFORMS);
  f.geometry_image_access = f.geometry_shaders && f.max_geometry_image_uniforms > 0;
  f.float_colour_buffers = version >= 32 || has("GL_EXT_color_buffer_float");
  return f;
}

nlohmann::json Features::toJson() const {
  return {{"platform", platform},
          {"egl_vendor", egl_vendor},
          {"vendor", vendor},
          {"renderer", renderer},
          {"version", version},
          {"glsl_version", glsl_version},
          {"gles", std::to_string(major) + "." + std::to_string(minor)},
          {"compute_shaders", compute_shaders},
          {"image_load_store", image_load_store},
          {"atomic_counters", atomic_counters},
          {"transform_feedback", transform_feedback},
          {"geometry_shaders", geometry_shaders},
          {"float_colour_buffers", float_colour_buffers},
          {"max_texture_size", max_texture_size},
          {"max_draw_buffers", max_draw_buffers},
          {"max_compute_work_group_invocations", max_compute_invocations},
          {"max_image_units", max_image_units},
          {"max_fragment_atomic_counters", max_fragment_atomic_counters},
          {"max_shader_storage_buffer_bindings", max_ssbo_bindings},
          {"max_geometry_image_uniforms", max_geometry_image_uniforms},
          {"geometry_image_access", geometry_image_access},
          {"extensions", extensions.size()}};
}

std::string Features::briefReport() const {
  std::ostringstream out;
  auto yes = [](bool b) { return b ? "yes" : "no"; };
  out << "EGL platform      " << platform << " (" << egl_vendor << ")\n"
      << "GL vendor         " << vendor << "\n"
      << "GL renderer       " << renderer << "\n"
      << "GL version        " << version << " (GLSL " << glsl_version << ")\n"
      << "compute shaders   " << yes(compute_shaders) << " (max " << max_compute_invocations
      << " invocations per work group)\n"
      << "image load/store  " << yes(image_load_store) << " (" << max_image_units << " units)\n"
      << "atomic counters   " << yes(atomic_counters) << " (" << max_fragment_atomic_counters
      << " in fragment shaders)\n"
      << "transform feedback " << yes(transform_feedback) << "\n"
      << "geometry shaders  " << yes(geometry_shaders) << " (" << max_geometry_image_uniforms
      << " image uniforms)\n"
      << "float colour FBOs " << yes(float_colour_buffers) << "\n"
      << "max texture size  " << max_texture_size << "\n"
      << "max draw buffers  " << max_draw_buffers << "\n"
      << "extensions        " << extensions.size();
  return out.str();
}

std::string Features::geometryImageAccessNote(const std::string& fallback) const {
  if (geometry_image_access) return "";
  const std::string what = geometry_shaders ? "GL_MAX_GEOMETRY_IMAGE_UNIFORMS is 0" : "no geometry shaders";
  return renderer + ": " + what + " (no image access in geometry shaders); using " + fallback + " instead";
}

}  // namespace hnav::gl
