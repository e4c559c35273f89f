#pragma once
// Small Cairo helpers shared by the picture and plot renderers (private to hnav::viz). Cairo's text caches live in
// fontconfig and are never freed; tests/lsan.supp suppresses exactly those for the sanitizer builds.

#include <cairo.h>

#include <memory>
#include <string>

#include "hnav/viz/color.hpp"

namespace hnav::viz_detail {

/// unique_ptr deleters for Cairo's reference-counted objects.
struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

/// Sets the source colour (RGBA in [0, 1]).
inline void setColor(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

/// Selects the sans-serif toy font at size_px, optionally bold.
inline void selectFont(cairo_t* cr, double size_px, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

/// A cairo_write_func_t that appends the encoder's bytes to the std::string passed as closure.
inline cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace hnav::viz_detail
