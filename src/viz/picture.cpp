#include "hnav/viz/picture.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/occupancy_grid.hpp"

#include "cairo_support.hpp"

namespace hnav {
namespace {

using viz_detail::appendToString;
using viz_detail::ContextPtr;
using viz_detail::selectFont;
using viz_detail::setColor;
using viz_detail::SurfacePtr;

/// Largest picture in pixels (as for images read from disk) and Cairo's per-side limit.
constexpr double kMaxPixels = 268435456.0;
constexpr int kMaxSide = 32767;

/// One ARGB32 pixel, premultiplied, as Cairo stores it.
std::uint32_t packPremultiplied(const Color& c) {
  const double a = std::clamp(c.a, 0.0, 1.0);
  auto channel = [a](double v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * a * 255.0)); };
  return (static_cast<std::uint32_t>(std::lround(a * 255.0)) << 24) | (channel(c.r) << 16) | (channel(c.g) << 8) |
         channel(c.b);
}

/// The colour a map cell is drawn in: free white, occupied black, unknown grey, graded values in between.
Color cellColor(std::int8_t value) {
  if (value < 0) return colors::kUnknownGrey;
  if (value >= OccupancyGrid::kOccupied) return colors::kBlack;
  const double shade = 1.0 - static_cast<double>(value) / OccupancyGrid::kOccupied;
  return Color{shade, shade, shade};
}

/// Relative luminance, to pick a halo that contrasts with the text colour.
double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

/// Text with its baseline starting at (x, y), outlined by a halo of the contrasting shade.
void haloText(cairo_t* cr, double x, double y, const std::string& text, const Color& color, double size_px) {
  const Color halo = luminance(color) > 0.6 ? colors::kBlack.withAlpha(0.75) : colors::kWhite.withAlpha(0.85);
  cairo_new_path(cr);
  cairo_move_to(cr, x, y);
  cairo_text_path(cr, text.c_str());
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_width(cr, std::max(2.0, size_px * 0.28));
  setColor(cr, halo);
  cairo_stroke_preserve(cr);
  setColor(cr, color);
  cairo_fill(cr);
}

std::string formatLength(double length) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", length);
  return buffer;
}

}  // namespace

struct MapPicture::Impl {
  SurfacePtr surface;
  ContextPtr cr;
  int width_px = 0;
  int height_px = 0;
  Eigen::Matrix2d world_to_pixel = Eigen::Matrix2d::Identity();  ///< pixel = world_to_pixel · world + offset
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  // Only for pictures of a grid:
  bool has_grid = false;
  double pixels_per_cell = 1.0;
  Grid2D<std::int8_t> cells;

  Impl(int width, int height) : width_px(width), height_px(height) {
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide ||
        static_cast<double>(width) * height > kMaxPixels) {
      throw InputError("picture", "MapPicture: image of " + std::to_string(width) + " x " + std::to_string(height) +
                                  " pixels is out of range");
    }
    surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("MapPicture: cannot allocate the image");
    }
    cr.reset(cairo_create(surface.get()));
    cairo_set_line_cap(cr.get(), CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr.get(), CAIRO_LINE_JOIN_ROUND);
  }

  Eigen::Vector2d toPixel(const Eigen::Vector2d& world) const { return world_to_pixel * world + offset; }

  /// Paints a grid-sized layer (one pixel per cell, ARGB premultiplied, image row 0 = top map row) scaled to the
  /// picture. `colorOf(value_index)` returns the colour of each cell by row-major index.
  template <typename ColorOf>
  void paintCellLayer(ColorOf colorOf, double alpha = 1.0) {
    const int w = cells.width(), h = cells.height();
    if (w == 0 || h == 0) return;
    SurfacePtr layer(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
    if (cairo_surface_status(layer.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("MapPicture: cannot allocate a layer");
    }
    cairo_surface_flush(layer.get());
    unsigned char* data = cairo_image_surface_get_data(layer.get());
    const int stride = cairo_image_surface_get_stride(layer.get());
    for (int row = 0; row < h; ++row) {
      auto* out = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride);
      const int y = h - 1 - row;  // image rows run top-down, map rows bottom-up
      for (int x = 0; x < w; ++x) out[x] = packPremultiplied(colorOf(cells.index(x, y)));
    }
    cairo_surface_mark_dirty(layer.get());
    cairo_t* c = cr.get();
    cairo_save(c);
    cairo_scale(c, pixels_per_cell, pixels_per_cell);
    cairo_set_source_surface(c, layer.get(), 0.0, 0.0);
    cairo_pattern_t* pattern = cairo_get_source(c);
    cairo_pattern_set_filter(pattern, pixels_per_cell >= 1.0 ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
    cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
    if (alpha >= 1.0) {
      cairo_paint(c);
    } else {
      cairo_paint_with_alpha(c, std::max(0.0, alpha));
    }
    cairo_restore(c);
  }

  void requireGridLayer(int w, int h, const char* what) const {
    if (!has_grid) throw std::logic_error(std::string("MapPicture::") + what + ": the picture has no grid");
    if (w != cells.width() || h != cells.height()) {
      throw std::logic_error(std::string("MapPicture::") + what + ": layer is " + std::to_string(w) + " x " +
                                  std::to_string(h) + ", grid is " + std::to_string(cells.width()) + " x " +
                                  std::to_string(cells.height()));
    }
  }

  /// Top-left corner of a w × h box inset from a corner of the picture.
  Eigen::Vector2d cornerBox(Corner corner, double w, double h, double inset = 10.0) const {
    const bool left = corner == Corner::kTopLeft || corner == Corner::kBottomLeft;
    const bool top = corner == Corner::kTopLeft || corner == Corner::kTopRight;
    return {left ? inset : width_px - inset - w, top ? inset : height_px - inset - h};
  }
};

MapPicture::MapPicture(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MapPicture::~MapPicture() = default;
MapPicture::MapPicture(MapPicture&&) noexcept = default;
MapPicture& MapPicture::operator=(MapPicture&&) noexcept = default;

MapPicture::MapPicture(const OccupancyGrid& grid, double pixels_per_cell) {
  if (!std::isfinite(pixels_per_cell) || pixels_per_cell <= 0.0) {
    throw InputError("picture", "MapPicture: pixels_per_cell must be positive and finite");
  }
  const double w = std::ceil(grid.width() * pixels_per_cell), h = std::ceil(grid.height() * pixels_per_cell);
  if (w > kMaxSide || h > kMaxSide) throw InputError("picture", "MapPicture: image too large");
  impl_ = std::make_unique<Impl>(std::max(1, static_cast<int>(w)), std::max(1, static_cast<int>(h)));
  impl_->has_grid = true;
  impl_->pixels_per_cell = pixels_per_cell;
  impl_->cells = grid.cells();

  // World → continuous cell coordinates (u, v) from the grid's own cellToWorld (handles the origin's yaw):
  // cellToWorld(c) = w00 + M · (c − 0), cell (x, y) covering [x, x + 1) × [y, y + 1) in (u, v).
  const Eigen::Vector2d w00 = grid.cellToWorld(Cell{0, 0});
  Eigen::Matrix2d m;
  m.col(0) = grid.cellToWorld(Cell{1, 0}) - w00;
  m.col(1) = grid.cellToWorld(Cell{0, 1}) - w00;
  if (!m.allFinite() || std::abs(m.determinant()) < 1e-300) {
    throw InputError("picture", "MapPicture: the grid's cell-to-world transform is degenerate");
  }
  const Eigen::Matrix2d m_inv = m.inverse();
  // (u, v) = m_inv · (world − w00) + 0.5; pixel = (u · ppc, (height − v) · ppc).
  const Eigen::Matrix2d flip = Eigen::Vector2d(pixels_per_cell, -pixels_per_cell).asDiagonal();
  impl_->world_to_pixel = flip * m_inv;
  impl_->offset = flip * (Eigen::Vector2d(0.5, 0.5) - m_inv * w00) +
                  Eigen::Vector2d(0.0, grid.height() * pixels_per_cell);

  cairo_t* c = impl_->cr.get();
  setColor(c, colors::kUnknownGrey);
  cairo_paint(c);
  const auto& cells = impl_->cells;
  impl_->paintCellLayer([&cells](std::size_t i) { return cellColor(cells[i]); });
}

MapPicture MapPicture::blank(const Eigen::AlignedBox2d& bounds, int size_px, int margin_px, const Color& background) {
  if (margin_px < 0 || size_px - 2 * margin_px < 1) {
    throw std::logic_error("MapPicture::blank: size_px must exceed twice margin_px");
  }
  Eigen::Vector2d lo = bounds.min(), hi = bounds.max();
  if (bounds.isEmpty()) lo = hi = Eigen::Vector2d::Zero();
  if (!lo.allFinite() || !hi.allFinite()) throw InputError("picture", "MapPicture::blank: non-finite bounds");
  Eigen::Vector2d extent = hi - lo;
  const double longest = extent.maxCoeff();
  const double fallback = longest > 0.0 ? longest : std::max(1.0, lo.cwiseAbs().maxCoeff() * 0.1);
  for (int k = 0; k < 2; ++k) {
    if (extent[k] <= 0.0) {  // widen a degenerate axis around its centre
      lo[k] -= fallback / 2;
      extent[k] = fallback;
    }
  }
  const double scale = (size_px - 2.0 * margin_px) / extent.maxCoeff();
  const int w = static_cast<int>(std::lround(extent.x() * scale)) + 2 * margin_px;
  const int h = static_cast<int>(std::lround(extent.y() * scale)) + 2 * margin_px;
  auto impl = std::make_unique<Impl>(std::max(1, w), std::max(1, h));
  impl->world_to_pixel = Eigen::Vector2d(scale, -scale).asDiagonal();
  impl->offset = Eigen::Vector2d(margin_px - lo.x() * scale, margin_px + (lo.y() + extent.y()) * scale);
  setColor(impl->cr.get(), background.withAlpha(1.0));
  cairo_paint(impl->cr.get());
  return MapPicture(std::move(impl));
}

MapPicture MapPicture::fitted(std::span<const Eigen::Vector2d> points, int size_px, int margin_px) {
  Eigen::AlignedBox2d box;
  for (const auto& p : points) {
    if (p.allFinite()) box.extend(p);
  }
  return blank(box, size_px, margin_px);
}

int MapPicture::widthPx() const noexcept { return impl_->width_px; }
int MapPicture::heightPx() const noexcept { return impl_->height_px; }
double MapPicture::pixelsPerMetre() const noexcept { return std::sqrt(std::abs(impl_->world_to_pixel.determinant())); }
bool MapPicture::hasGrid() const noexcept { return impl_->has_grid; }

Eigen::Vector2d MapPicture::worldToPixel(const Eigen::Vector2d& world) const { return impl_->toPixel(world); }

Eigen::Vector2d MapPicture::pixelToWorld(const Eigen::Vector2d& pixel) const {
  return impl_->world_to_pixel.inverse() * (pixel - impl_->offset);
}

void MapPicture::drawHeatmap(const Grid2D<float>& field, double vmin, double vmax, double alpha, bool keep_obstacles) {
  impl_->requireGridLayer(field.width(), field.height(), "drawHeatmap");
  if (!std::isfinite(vmin) || !std::isfinite(vmax) || !(vmax > vmin)) {
    throw std::logic_error("MapPicture::drawHeatmap: need finite vmin < vmax");
  }
  const double span = vmax - vmin;
  impl_->paintCellLayer(
      [&](std::size_t i) {
        const double v = field[i];
        if (!std::isfinite(v)) return colors::kBlack.withAlpha(0.0);
        return viridis((v - vmin) / span);
      },
      alpha);
  if (keep_obstacles) {
    const auto& cells = impl_->cells;
    impl_->paintCellLayer([&cells](std::size_t i) {
      return cells[i] >= OccupancyGrid::kOccupied ? colors::kBlack : colors::kBlack.withAlpha(0.0);
    });
  }
}

void MapPicture::drawMask(const GridMask& mask, const Color& color) {
  impl_->requireGridLayer(mask.width(), mask.height(), "drawMask");
  const Color none = color.withAlpha(0.0);
  impl_->paintCellLayer([&](std::size_t i) { return mask[i] != 0 ? color : none; });
}

void MapPicture::drawPath(std::span<const Eigen::Vector2d> points, const Color& color, double width_px, bool closed) {
  cairo_t* c = impl_->cr.get();
  cairo_new_path(c);
  bool pen_down = false;
  bool all_finite = true;
  for (const auto& p : points) {
    if (!p.allFinite()) {
      pen_down = false;
      all_finite = false;
      continue;
    }
    const Eigen::Vector2d q = impl_->toPixel(p);
    if (pen_down) {
      cairo_line_to(c, q.x(), q.y());
    } else {
      cairo_move_to(c, q.x(), q.y());
      pen_down = true;
    }
  }
  if (closed && all_finite && points.size() >= 3) cairo_close_path(c);
  cairo_set_line_width(c, width_px);
  setColor(c, color);
  cairo_stroke(c);
}

void MapPicture::drawPoints(std::span<const Eigen::Vector2d> points, const Color& fill, double radius_px,
                            const Color& outline) {
  cairo_t* c = impl_->cr.get();
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector2d q = impl_->toPixel(p);
    cairo_new_path(c);
    cairo_arc(c, q.x(), q.y(), radius_px, 0.0, 2.0 * kPi);
    setColor(c, fill);
    if (outline.a > 0.0) {
      cairo_fill_preserve(c);
      cairo_set_line_width(c, std::clamp(radius_px * 0.3, 0.5, 1.5));
      setColor(c, outline);
      cairo_stroke(c);
    } else {
      cairo_fill(c);
    }
  }
}

void MapPicture::drawGraph(std::span<const Eigen::Vector2d> nodes, std::span<const std::pair<int, int>> edges,
                           const Color& node_color, const Color& edge_color, double node_radius_px,
                           double edge_width_px) {
  const auto n = static_cast<long long>(nodes.size());
  for (const auto& [a, b] : edges) {
    if (a < 0 || b < 0 || a >= n || b >= n) {
      throw std::logic_error("MapPicture::drawGraph: edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                  ") outside " + std::to_string(n) + " nodes");
    }
  }
  cairo_t* c = impl_->cr.get();
  cairo_new_path(c);
  for (const auto& [a, b] : edges) {
    const auto& pa = nodes[static_cast<std::size_t>(a)];
    const auto& pb = nodes[static_cast<std::size_t>(b)];
    if (!pa.allFinite() || !pb.allFinite()) continue;
    const Eigen::Vector2d qa = impl_->toPixel(pa), qb = impl_->toPixel(pb);
    cairo_move_to(c, qa.x(), qa.y());
    cairo_line_to(c, qb.x(), qb.y());
  }
  cairo_set_line_width(c, edge_width_px);
  setColor(c, edge_color);
  cairo_stroke(c);
  drawPoints(nodes, node_color, node_radius_px, colors::kWhite.withAlpha(0.8));
}

void MapPicture::drawPose(const Pose2& pose, const Color& color, double length_px) {
  const Eigen::Vector2d p = pose.position();
  if (!p.allFinite() || !std::isfinite(pose.theta)) return;
  const Eigen::Vector2d q = impl_->toPixel(p);
  Eigen::Vector2d dir = impl_->world_to_pixel * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta));
  dir.normalize();
  const Eigen::Vector2d side(-dir.y(), dir.x());
  const Eigen::Vector2d tip = q + dir * (0.6 * length_px), back = q - dir * (0.4 * length_px);
  const Eigen::Vector2d left = back + side * (0.35 * length_px), right = back - side * (0.35 * length_px);
  cairo_t* c = impl_->cr.get();
  cairo_new_path(c);
  cairo_move_to(c, tip.x(), tip.y());
  cairo_line_to(c, left.x(), left.y());
  cairo_line_to(c, q.x(), q.y());
  cairo_line_to(c, right.x(), right.y());
  cairo_close_path(c);
  setColor(c, color);
  cairo_fill_preserve(c);
  cairo_set_line_width(c, 1.0);
  setColor(c, colors::kWhite.withAlpha(0.9));
  cairo_stroke(c);
}

void MapPicture::drawLabel(const Eigen::Vector2d& position, std::string_view text, const Color& color,
                           double size_px, LabelAnchor anchor) {
  if (text.empty() || !position.allFinite()) return;
  const std::string s(text);
  cairo_t* c = impl_->cr.get();
  selectFont(c, size_px);
  cairo_text_extents_t ext;
  cairo_text_extents(c, s.c_str(), &ext);
  const Eigen::Vector2d q = impl_->toPixel(position);
  double x = q.x() + 0.4 * size_px, y = q.y() - 0.4 * size_px;
  if (anchor == LabelAnchor::kCenter) {
    x = q.x() - (ext.x_bearing + ext.width / 2.0);
    y = q.y() - (ext.y_bearing + ext.height / 2.0);
  }
  haloText(c, x, y, s, color, size_px);
}

void MapPicture::drawLegend(std::span<const LegendEntry> entries, Corner corner, double size_px) {
  if (entries.empty()) return;
  cairo_t* c = impl_->cr.get();
  selectFont(c, size_px);
  double text_w = 0.0;
  for (const auto& e : entries) {
    cairo_text_extents_t ext;
    cairo_text_extents(c, e.label.c_str(), &ext);
    text_w = std::max(text_w, ext.x_advance);
  }
  cairo_font_extents_t font;
  cairo_font_extents(c, &font);
  const double pad = 0.6 * size_px, row_h = 1.5 * size_px, swatch_w = 2.0 * size_px;
  const double box_w = pad + swatch_w + pad + text_w + pad;
  const double box_h = 2.0 * pad + row_h * static_cast<double>(entries.size());
  const Eigen::Vector2d tl = impl_->cornerBox(corner, box_w, box_h);
  cairo_new_path(c);
  cairo_rectangle(c, std::round(tl.x()) + 0.5, std::round(tl.y()) + 0.5, std::round(box_w), std::round(box_h));
  setColor(c, colors::kWhite.withAlpha(0.9));
  cairo_fill_preserve(c);
  cairo_set_line_width(c, 1.0);
  setColor(c, colors::kGrey);
  cairo_stroke(c);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const double cy = tl.y() + pad + (static_cast<double>(i) + 0.5) * row_h;
    const double sx = tl.x() + pad;
    cairo_new_path(c);
    setColor(c, e.color);
    switch (e.kind) {
      case LegendEntry::Kind::kLine:
        cairo_move_to(c, sx, cy);
        cairo_line_to(c, sx + swatch_w, cy);
        cairo_set_line_width(c, std::max(2.0, size_px * 0.25));
        cairo_stroke(c);
        break;
      case LegendEntry::Kind::kPoint:
        cairo_arc(c, sx + swatch_w / 2.0, cy, size_px * 0.35, 0.0, 2.0 * kPi);
        cairo_fill(c);
        break;
      case LegendEntry::Kind::kPatch:
        cairo_rectangle(c, sx, cy - 0.4 * size_px, swatch_w, 0.8 * size_px);
        cairo_fill(c);
        break;
    }
    setColor(c, colors::kBlack);
    cairo_move_to(c, sx + swatch_w + pad, cy + (font.ascent - font.descent) / 2.0);
    cairo_show_text(c, e.label.c_str());
  }
}

void MapPicture::drawScaleBar(Corner corner, std::string_view unit) {
  const double ppm = pixelsPerMetre();
  const double length = niceScaleLength(impl_->width_px / 5.0 / ppm);
  if (length <= 0.0) return;
  const double bar_px = length * ppm;
  const std::string label = formatLength(length) + (unit.empty() ? "" : " ") + std::string(unit);
  cairo_t* c = impl_->cr.get();
  const double size_px = 12.0;
  selectFont(c, size_px);
  cairo_text_extents_t ext;
  cairo_text_extents(c, label.c_str(), &ext);
  const double pad = 5.0, bar_h = 4.0;
  const double box_w = std::max(bar_px, ext.x_advance) + 2.0 * pad;
  const double box_h = pad + size_px + 4.0 + bar_h + 2.0 + pad;
  const Eigen::Vector2d tl = impl_->cornerBox(corner, box_w, box_h);
  cairo_new_path(c);
  cairo_rectangle(c, tl.x(), tl.y(), box_w, box_h);
  setColor(c, colors::kWhite.withAlpha(0.8));
  cairo_fill(c);
  const double bar_x = tl.x() + (box_w - bar_px) / 2.0, bar_y = tl.y() + pad + size_px + 4.0;
  cairo_rectangle(c, bar_x, bar_y, bar_px, bar_h);
  setColor(c, colors::kBlack);
  cairo_fill(c);
  cairo_rectangle(c, bar_x, bar_y - 3.0, 1.5, bar_h + 5.0);  // end ticks
  cairo_rectangle(c, bar_x + bar_px - 1.5, bar_y - 3.0, 1.5, bar_h + 5.0);
  cairo_fill(c);
  cairo_move_to(c, tl.x() + (box_w - ext.x_advance) / 2.0, tl.y() + pad + size_px - 2.0);
  cairo_show_text(c, label.c_str());
}

std::string MapPicture::encodePng() const {
  cairo_surface_flush(impl_->surface.get());
  std::string bytes;
  if (cairo_surface_write_to_png_stream(impl_->surface.get(), &appendToString, &bytes) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("MapPicture: PNG encoding failed");
  }
  return bytes;
}

void MapPicture::savePng(const std::filesystem::path& path) const { writeFileAtomic(path, encodePng()); }

double niceScaleLength(double max_length) {
  if (!std::isfinite(max_length) || max_length <= 0.0) return 0.0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_length)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= max_length * (1.0 + 1e-12)) return m * decade;
  }
  return decade;
}

}  // namespace hnav
