// Rendering of hnav::Plot with Cairo (layout, axes, series, legend) and its SVG / PNG encoders.
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "hnav/core/io.hpp"
#include "hnav/viz/html_report.hpp"
#include "hnav/viz/plot.hpp"
#include "plot_values.hpp"

#include "cairo_support.hpp"

namespace hnav {
namespace {

using viz_detail::appendToString;
using viz_detail::ContextPtr;
using viz_detail::setColor;
using viz_detail::SurfacePtr;

constexpr double kTitleSize = 16.0, kLabelSize = 13.0, kTickSize = 11.0, kLegendSize = 11.0;

void font(cairo_t* cr, double size, bool bold = false) { viz_detail::selectFont(cr, size, bold); }

double textWidth(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

/// Draws s with its horizontal anchor at x (0 left, 0.5 centre, 1 right) and its visual middle at y.
void text(cairo_t* cr, const std::string& s, double x, double y, double align) {
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_move_to(cr, x - align * textWidth(cr, s), y + (fe.ascent - fe.descent) / 2.0);
  cairo_show_text(cr, s.c_str());
}

struct Box {
  double x0, y0, x1, y1;
  bool contains(double x, double y, double r = 0.0) const {
    return x >= x0 - r && x <= x1 + r && y >= y0 - r && y <= y1 + r;
  }
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

/// Whether segment (a, b) crosses the box (Liang–Barsky clipping).
bool segmentHitsBox(double ax, double ay, double bx, double by, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - box.x0, box.x1 - ax, ay - box.y0, box.y1 - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

using plot_values::usable;
using plot_values::usableError;

}  // namespace


/// Lays out and draws one Plot on a Cairo context.
class PlotRenderer {
 public:
  PlotRenderer(const Plot& plot, cairo_t* cr) : p_(plot), cr_(cr), xr_(plot.xRange()), yr_(plot.yRange()) {
    if (p_.log_y_ && !(yr_.lo > 0.0)) throw std::logic_error("Plot: a log y axis needs a positive range");
  }

  void render() {
    collectLegend();
    layout(0.0);
    legend_box_ = chooseLegendBox();
    if (!legend_.empty() && !legend_inside_) {  // every corner hides data: put the legend right of the axes
      layout(legend_w_ + 12.0);
      legend_box_ = Box{area_.x1 + 12.0, area_.y0, area_.x1 + 12.0 + legend_w_, area_.y0 + legend_h_};
    }
    setColor(cr_, colors::kWhite);
    cairo_paint(cr_);
    drawGridAndTicks();
    cairo_save(cr_);
    cairo_rectangle(cr_, area_.x0, area_.y0, area_.x1 - area_.x0, area_.y1 - area_.y0);
    cairo_clip(cr_);
    drawBars();
    drawLines();
    cairo_restore(cr_);
    drawFrameAndLabels();
    drawLegend();
  }

 private:
  double px(double x) const { return area_.x0 + (x - xr_.lo) / (xr_.hi - xr_.lo) * (area_.x1 - area_.x0); }
  double py(double y) const {
    const double t = p_.log_y_ ? (std::log10(y) - std::log10(yr_.lo)) / (std::log10(yr_.hi) - std::log10(yr_.lo))
                               : (y - yr_.lo) / (yr_.hi - yr_.lo);
    return area_.y1 - t * (area_.y1 - area_.y0);
  }
  bool categorical() const { return !p_.bars_.empty(); }

  void collectLegend() {
    for (const auto& s : p_.bars_) {
      if (!s.name.empty()) legend_.push_back({s.name, s.color, true});
    }
    for (const auto& s : p_.lines_) {
      if (!s.name.empty()) legend_.push_back({s.name, s.color, false});
    }
    font(cr_, kLegendSize);
    double w = 0.0;
    for (const auto& e : legend_) w = std::max(w, textWidth(cr_, e.name));
    legend_w_ = 6.0 + 22.0 + 6.0 + w + 8.0;
    legend_h_ = 10.0 + 17.0 * static_cast<double>(legend_.size());
  }

  /// Places the axes' rectangle given extra room on the right, and computes the ticks.
  void layout(double extra_right) {
    const double top = p_.title_.empty() ? 14.0 : 40.0;
    double bottom = 10.0 + kTickSize + 6.0 + (p_.x_label_.empty() ? 0.0 : kLabelSize + 10.0);
    const double plot_h_guess = p_.height_px_ - top - bottom;
    const int max_y = std::max(2, static_cast<int>(plot_h_guess / 45.0));
    y_ticks_ = p_.log_y_ ? logTicks(yr_.lo, yr_.hi, max_y) : niceTicks(yr_.lo, yr_.hi, max_y);
    y_step_ = y_ticks_.size() >= 2 ? y_ticks_[1] - y_ticks_[0] : (yr_.hi - yr_.lo);
    font(cr_, kTickSize);
    double label_w = 0.0;
    for (const double t : y_ticks_) label_w = std::max(label_w, textWidth(cr_, yTickLabel(t)));
    y_tick_label_w_ = label_w;
    double left = 10.0 + (p_.y_label_.empty() ? 0.0 : kLabelSize + 10.0) + label_w + 8.0;
    const double right = p_.width_px_ - 18.0 - extra_right;
    // Categorical labels that do not fit their slot are drawn slanted, which needs more room below.
    rotate_categories_ = false;
    if (categorical()) {
      const double slot = (right - left) / static_cast<double>(std::max<std::size_t>(1, p_.categories_.size()));
      double widest = 0.0;
      for (const auto& c : p_.categories_) widest = std::max(widest, textWidth(cr_, c));
      if (widest > slot * 0.95) {
        rotate_categories_ = true;
        bottom += std::min(widest * 0.6, p_.height_px_ * 0.3);
        // The first label slants left of its tick: widen the left margin so it is not cut off.
        const double half_slots = 2.0 * static_cast<double>(p_.categories_.size());
        const double need = textWidth(cr_, p_.categories_.front()) * std::cos(0.6) + 6.0;
        left = std::clamp((need - right / half_slots) / (1.0 - 1.0 / half_slots), left, p_.width_px_ * 0.4);
      }
    }
    area_ = Box{left, top, std::max(left + 10.0, right), std::max(top + 10.0, p_.height_px_ - bottom)};
    x_ticks_.clear();
    if (categorical()) {
      for (std::size_t i = 0; i < p_.categories_.size(); ++i) x_ticks_.push_back(static_cast<double>(i));
      x_step_ = 1.0;
    } else {
      x_ticks_ = niceTicks(xr_.lo, xr_.hi, std::max(2, static_cast<int>((area_.x1 - area_.x0) / 85.0)));
      x_step_ = x_ticks_.size() >= 2 ? x_ticks_[1] - x_ticks_[0] : (xr_.hi - xr_.lo);
    }
  }

  std::string yTickLabel(double t) const { return formatTick(t, p_.log_y_ ? t : y_step_); }

  /// Geometry of one bar: left, right, top and bottom pixel of series s in category k.
  Box barBox(std::size_t s, std::size_t k, double value) const {
    const double group = 0.8, width = group / static_cast<double>(p_.bars_.size());
    const double x0 = static_cast<double>(k) - group / 2.0 + static_cast<double>(s) * width;
    const double base = p_.log_y_ ? yr_.lo : 0.0;
    const double ya = py(value), yb = py(base);
    return Box{px(x0), std::min(ya, yb), px(x0 + width), std::max(ya, yb)};
  }

  /// How much data a legend box at `box` would hide.
  int overlap(const Box& box) const {
    int hits = 0;
    for (std::size_t s = 0; s < p_.bars_.size(); ++s) {
      const auto& values = p_.bars_[s].values;
      for (std::size_t k = 0; k < values.size(); ++k) {
        if (!usable(values[k], p_.log_y_)) continue;
        Box bar = barBox(s, k, values[k]);
        const double e = p_.bars_[s].errors[k];
        if (usableError(e)) bar.y0 = std::min(bar.y0, py(values[k] + e));
        if (bar.overlaps(box)) ++hits;
      }
    }
    for (const auto& s : p_.lines_) {
      bool have_prev = false;
      double qx = 0, qy = 0;
      for (std::size_t i = 0; i < s.ys.size(); ++i) {
        if (!std::isfinite(s.xs[i]) || !usable(s.ys[i], p_.log_y_)) {
          have_prev = false;
          continue;
        }
        const double x = px(s.xs[i]), y = py(s.ys[i]);
        if (box.contains(x, y, 5.0)) ++hits;
        if (have_prev && segmentHitsBox(qx, qy, x, y, box)) ++hits;
        if (usableError(s.errors[i])) {
          const double lo = s.ys[i] - s.errors[i];
          const double y_lo = p_.log_y_ && lo <= 0.0 ? area_.y1 : py(lo);
          if (segmentHitsBox(x, py(s.ys[i] + s.errors[i]), x, y_lo, box)) ++hits;
        }
        have_prev = true;
        qx = x;
        qy = y;
      }
    }
    return hits;
  }

  Box chooseLegendBox() {
    legend_inside_ = true;
    if (legend_.empty()) return Box{};
    const double inset = 8.0;
    const Box candidates[4] = {
        {area_.x1 - inset - legend_w_, area_.y0 + inset, area_.x1 - inset, area_.y0 + inset + legend_h_},
        {area_.x0 + inset, area_.y0 + inset, area_.x0 + inset + legend_w_, area_.y0 + inset + legend_h_},
        {area_.x1 - inset - legend_w_, area_.y1 - inset - legend_h_, area_.x1 - inset, area_.y1 - inset},
        {area_.x0 + inset, area_.y1 - inset - legend_h_, area_.x0 + inset + legend_w_, area_.y1 - inset}};
    int best = 0, best_hits = std::numeric_limits<int>::max();
    for (int i = 0; i < 4; ++i) {
      const int hits = overlap(candidates[i]);
      if (hits < best_hits) {
        best = i;
        best_hits = hits;
      }
    }
    const bool fits = legend_w_ < (area_.x1 - area_.x0) * 0.6 && legend_h_ < (area_.y1 - area_.y0) * 0.8;
    legend_inside_ = best_hits == 0 && fits;
    return candidates[best];
  }

  void drawGridAndTicks() {
    cairo_set_line_width(cr_, 1.0);
    setColor(cr_, Color{0.9, 0.9, 0.9});
    for (const double t : y_ticks_) {
      const double y = std::round(py(t)) + 0.5;
      cairo_move_to(cr_, area_.x0, y);
      cairo_line_to(cr_, area_.x1, y);
    }
    if (!categorical()) {
      for (const double t : x_ticks_) {
        const double x = std::round(px(t)) + 0.5;
        cairo_move_to(cr_, x, area_.y0);
        cairo_line_to(cr_, x, area_.y1);
      }
    }
    cairo_stroke(cr_);
  }

  void drawBars() {
    for (std::size_t s = 0; s < p_.bars_.size(); ++s) {
      const auto& series = p_.bars_[s];
      for (std::size_t k = 0; k < series.values.size(); ++k) {
        if (!usable(series.values[k], p_.log_y_)) continue;
        const Box b = barBox(s, k, series.values[k]);
        cairo_rectangle(cr_, b.x0 + 0.5, b.y0, std::max(1.0, b.x1 - b.x0 - 1.0), b.y1 - b.y0);
        setColor(cr_, series.color);
        cairo_fill(cr_);
        if (usableError(series.errors[k])) {
          errorBar((b.x0 + b.x1) / 2.0, series.values[k], series.errors[k], Color{0.15, 0.15, 0.15},
                   std::min(8.0, (b.x1 - b.x0) * 0.5));
        }
      }
    }
  }

  void errorBar(double x, double y, double e, const Color& color, double cap_w) {
    const double lo = y - e;
    const double y_top = py(y + e);
    const double y_bot = (p_.log_y_ && lo <= 0.0) ? area_.y1 + 2.0 : py(lo);
    cairo_new_path(cr_);
    cairo_move_to(cr_, x, y_top);
    cairo_line_to(cr_, x, y_bot);
    cairo_move_to(cr_, x - cap_w / 2.0, y_top);
    cairo_line_to(cr_, x + cap_w / 2.0, y_top);
    cairo_move_to(cr_, x - cap_w / 2.0, y_bot);
    cairo_line_to(cr_, x + cap_w / 2.0, y_bot);
    cairo_set_line_width(cr_, 1.3);
    setColor(cr_, color);
    cairo_stroke(cr_);
  }

  void marker(Marker m, double x, double y, const Color& color) {
    const double r = 3.5;
    cairo_new_path(cr_);
    switch (m) {
      case Marker::kNone: return;
      case Marker::kCircle: cairo_arc(cr_, x, y, r, 0.0, 2.0 * 3.14159265358979323846); break;
      case Marker::kSquare: cairo_rectangle(cr_, x - r, y - r, 2 * r, 2 * r); break;
      case Marker::kTriangle:
        cairo_move_to(cr_, x, y - 1.2 * r);
        cairo_line_to(cr_, x + 1.1 * r, y + 0.8 * r);
        cairo_line_to(cr_, x - 1.1 * r, y + 0.8 * r);
        cairo_close_path(cr_);
        break;
      case Marker::kDiamond:
        cairo_move_to(cr_, x, y - 1.3 * r);
        cairo_line_to(cr_, x + 1.3 * r, y);
        cairo_line_to(cr_, x, y + 1.3 * r);
        cairo_line_to(cr_, x - 1.3 * r, y);
        cairo_close_path(cr_);
        break;
    }
    setColor(cr_, color);
    cairo_fill_preserve(cr_);
    cairo_set_line_width(cr_, 1.0);
    setColor(cr_, colors::kWhite);
    cairo_stroke(cr_);
  }

  void drawLines() {
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    for (const auto& s : p_.lines_) {
      auto ok = [&](std::size_t i) { return std::isfinite(s.xs[i]) && usable(s.ys[i], p_.log_y_); };
      for (std::size_t i = 0; i < s.ys.size(); ++i) {
        if (ok(i) && usableError(s.errors[i])) errorBar(px(s.xs[i]), s.ys[i], s.errors[i], s.color, 7.0);
      }
      cairo_new_path(cr_);
      bool pen_down = false;
      for (std::size_t i = 0; i < s.ys.size(); ++i) {
        if (!ok(i)) {
          pen_down = false;
          continue;
        }
        if (pen_down) cairo_line_to(cr_, px(s.xs[i]), py(s.ys[i]));
        else cairo_move_to(cr_, px(s.xs[i]), py(s.ys[i]));
        pen_down = true;
      }
      cairo_set_line_width(cr_, 2.0);
      setColor(cr_, s.color);
      cairo_stroke(cr_);
      for (std::size_t i = 0; i < s.ys.size(); ++i) {
        if (ok(i)) marker(s.marker, px(s.xs[i]), py(s.ys[i]), s.color);
      }
    }
  }

  void drawFrameAndLabels() {
    const Color ink{0.15, 0.15, 0.15};
    cairo_set_line_width(cr_, 1.0);
    setColor(cr_, ink);
    cairo_rectangle(cr_, std::round(area_.x0) + 0.5, std::round(area_.y0) + 0.5, std::round(area_.x1 - area_.x0),
                    std::round(area_.y1 - area_.y0));
    for (const double t : y_ticks_) {
      const double y = std::round(py(t)) + 0.5;
      cairo_move_to(cr_, area_.x0 - 4.0, y);
      cairo_line_to(cr_, area_.x0, y);
    }
    for (const double t : x_ticks_) {
      const double x = std::round(px(t)) + 0.5;
      cairo_move_to(cr_, x, area_.y1);
      cairo_line_to(cr_, x, area_.y1 + 4.0);
    }
    cairo_stroke(cr_);
    font(cr_, kTickSize);
    for (const double t : y_ticks_) text(cr_, yTickLabel(t), area_.x0 - 7.0, py(t), 1.0);
    const double tick_label_y = area_.y1 + 6.0 + kTickSize / 2.0;
    for (const double t : x_ticks_) {
      const std::string label = categorical() ? p_.categories_[static_cast<std::size_t>(t)] : formatTick(t, x_step_);
      if (!rotate_categories_) {
        text(cr_, label, px(t), tick_label_y, 0.5);
        continue;
      }
      cairo_save(cr_);
      cairo_translate(cr_, px(t), area_.y1 + 8.0);
      cairo_rotate(cr_, -0.6);
      text(cr_, label, 0.0, 0.0, 1.0);
      cairo_restore(cr_);
    }
    setColor(cr_, colors::kBlack);
    if (!p_.x_label_.empty()) {
      font(cr_, kLabelSize);
      text(cr_, p_.x_label_, (area_.x0 + area_.x1) / 2.0, p_.height_px_ - 8.0 - kLabelSize / 2.0, 0.5);
    }
    if (!p_.y_label_.empty()) {
      font(cr_, kLabelSize);
      cairo_save(cr_);
      cairo_translate(cr_, area_.x0 - 8.0 - y_tick_label_w_ - 10.0 - kLabelSize / 2.0, (area_.y0 + area_.y1) / 2.0);
      cairo_rotate(cr_, -3.14159265358979323846 / 2.0);
      text(cr_, p_.y_label_, 0.0, 0.0, 0.5);
      cairo_restore(cr_);
    }
    if (!p_.title_.empty()) {
      font(cr_, kTitleSize, true);
      text(cr_, p_.title_, p_.width_px_ / 2.0, 20.0, 0.5);
    }
    if (!p_.hasData()) {
      font(cr_, 14.0);
      setColor(cr_, colors::kGrey);
      text(cr_, "no data", (area_.x0 + area_.x1) / 2.0, (area_.y0 + area_.y1) / 2.0, 0.5);
    }
  }

  void drawLegend() {
    if (legend_.empty()) return;
    const Box& b = legend_box_;
    cairo_rectangle(cr_, std::round(b.x0) + 0.5, std::round(b.y0) + 0.5, std::round(b.x1 - b.x0),
                    std::round(b.y1 - b.y0));
    setColor(cr_, colors::kWhite.withAlpha(0.92));
    cairo_fill_preserve(cr_);
    cairo_set_line_width(cr_, 1.0);
    setColor(cr_, Color{0.7, 0.7, 0.7});
    cairo_stroke(cr_);
    font(cr_, kLegendSize);
    for (std::size_t i = 0; i < legend_.size(); ++i) {
      const auto& e = legend_[i];
      const double cy = b.y0 + 5.0 + 17.0 * (static_cast<double>(i) + 0.5), x = b.x0 + 6.0;
      setColor(cr_, e.color);
      if (e.patch) {
        cairo_rectangle(cr_, x, cy - 5.0, 22.0, 10.0);
        cairo_fill(cr_);
      } else {
        cairo_move_to(cr_, x, cy);
        cairo_line_to(cr_, x + 22.0, cy);
        cairo_set_line_width(cr_, 2.0);
        cairo_stroke(cr_);
      }
      setColor(cr_, colors::kBlack);
      text(cr_, e.name, x + 28.0, cy, 0.0);
    }
  }

  struct LegendRow {
    std::string name;
    Color color;
    bool patch;
  };

  const Plot& p_;
  cairo_t* cr_;
  AxisRange xr_, yr_;
  Box area_{};
  std::vector<double> x_ticks_, y_ticks_;
  double x_step_ = 1.0, y_step_ = 1.0, y_tick_label_w_ = 0.0;
  bool rotate_categories_ = false;
  std::vector<LegendRow> legend_;
  double legend_w_ = 0.0, legend_h_ = 0.0;
  bool legend_inside_ = true;
  Box legend_box_{};
};

std::string Plot::encodeSvg() const {
  std::string bytes;
  {
    SurfacePtr surface(
        cairo_svg_surface_create_for_stream(&appendToString, &bytes, width_px_, height_px_));
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_USER);  // width="720", i.e. CSS pixels
    ContextPtr cr(cairo_create(surface.get()));
    PlotRenderer(*this, cr.get()).render();
    cr.reset();
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("Plot: SVG encoding failed");
    }
  }
  // Text is drawn as glyph outlines; name the document and its labels in <title>/<desc> as well.
  const auto svg = bytes.find("<svg");
  const auto end = svg == std::string::npos ? svg : bytes.find('>', svg);
  if (end != std::string::npos) {
    std::string desc = "x: " + x_label_ + "; y: " + y_label_;
    for (const auto& s : bars_) desc += "; bars: " + s.name;
    for (const auto& s : lines_) desc += "; line: " + s.name;
    bytes.insert(end + 1, "\n<title>" + escapeHtml(title_) + "</title>\n<desc>" + escapeHtml(desc) + "</desc>");
  }
  return bytes;
}

std::string Plot::encodePng() const {
  SurfacePtr surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px_, height_px_));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("Plot: no memory");
  {
    ContextPtr cr(cairo_create(surface.get()));
    PlotRenderer(*this, cr.get()).render();
  }
  cairo_surface_flush(surface.get());
  std::string bytes;
  if (cairo_surface_write_to_png_stream(surface.get(), &appendToString, &bytes) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("Plot: PNG encoding failed");
  }
  return bytes;
}

void Plot::saveSvg(const std::filesystem::path& path) const { writeFileAtomic(path, encodeSvg()); }
void Plot::savePng(const std::filesystem::path& path) const { writeFileAtomic(path, encodePng()); }

}  // namespace hnav
