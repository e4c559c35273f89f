#pragma once
/// @file
/// Line and bar plots with error bars, rendered with Cairo to SVG and PNG: title, axis labels, linear or log y,
/// 1-2-5 ticks, grid lines and a legend placed where it hides no data. Non-finite values are skipped (and
/// non-positive ones on a log axis); a plot without drawable data shows its axes and "no data".

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hnav/viz/color.hpp"

namespace hnav {

/// Marker drawn at each point of a line series.
enum class Marker { kNone, kCircle, kSquare, kTriangle, kDiamond };

/// The interval an axis shows.
struct AxisRange {
  double lo = 0.0;
  double hi = 1.0;
};

/// Tick positions at multiples of a 1-2-5 step (1, 2 or 5 · 10^k) inside [lo, hi], at most max_ticks of them
/// and as many as that allows. Empty for a non-finite or empty interval.
std::vector<double> niceTicks(double lo, double hi, int max_ticks = 7);

/// Ticks for a log axis over [lo, hi] (0 < lo < hi): powers of ten (every k-th decade when there are many), with
/// 2 and 5 multiples added when fewer than three decades show, linear ticks when under one decade.
std::vector<double> logTicks(double lo, double hi, int max_ticks = 8);

/// A tick label: as few decimals as the tick spacing `step` needs ("0.25", "10", "0"); exponent notation for
/// very large or small magnitudes ("1e+06").
std::string formatTick(double value, double step);

/// A line and/or bar chart. Plain data: series are copied in, and each encode call renders from scratch.
/// With bar series the x axis is categorical: category i sits at x = i, and line series' xs are such positions.
class Plot {
 public:
  /// An empty plot of width × height pixels (SVG user units).
  explicit Plot(std::string title = {}, int width_px = 720, int height_px = 440);

  /// Title above the axes and axis labels below / left of them (empty: none).
  void setTitle(std::string title) { title_ = std::move(title); }
  void setXLabel(std::string label) { x_label_ = std::move(label); }
  void setYLabel(std::string label) { y_label_ = std::move(label); }
  /// Log-scale y axis (base 10); non-positive values are then skipped.
  void setLogY(bool log_y) { log_y_ = log_y; }
  /// Fixes the y axis interval instead of fitting it to the data (lo < hi; lo > 0 on a log axis).
  void setYRange(double lo, double hi);
  /// Fixes the x axis interval (line plots without bars).
  void setXRange(double lo, double hi);

  /// A line series through (xs[i], ys[i]); y_errors (empty, or one per point) draws ± error bars. Points with a
  /// non-finite coordinate are skipped and break the line. Colour defaults to the next palette colour.
  /// Throws std::logic_error when the sizes differ.
  void addLine(std::string name, std::span<const double> xs, std::span<const double> ys,
               std::span<const double> y_errors = {}, std::optional<Color> color = std::nullopt,
               Marker marker = Marker::kCircle);

  /// A bar series: values[i] for categories[i], errors (empty or one per value) as ± error bars. Several series
  /// are drawn as grouped bars; categories are merged by name in order of first appearance. Throws
  /// std::logic_error when the sizes differ.
  void addBars(const std::vector<std::string>& categories, std::string series, std::span<const double> values,
               std::span<const double> errors = {}, std::optional<Color> color = std::nullopt);

  /// Whether any series has a drawable value.
  bool hasData() const;
  /// The x and y intervals the axes will show (fitted to the data with a small margin, or as set).
  AxisRange xRange() const;
  AxisRange yRange() const;
  /// Picture size in pixels.
  int widthPx() const noexcept { return width_px_; }
  int heightPx() const noexcept { return height_px_; }

  /// SVG document (text is drawn as outlines; the title, axis labels and series names are also in the
  /// document's <title> and <desc> for search and accessibility).
  std::string encodeSvg() const;
  /// PNG bytes (8-bit RGB).
  std::string encodePng() const;
  /// Write the SVG / PNG atomically (temporary file, then rename); parent directories are created.
  void saveSvg(const std::filesystem::path& path) const;
  void savePng(const std::filesystem::path& path) const;

  /// One line series as stored.
  struct LineSeries {
    std::string name;
    std::vector<double> xs, ys, errors;
    Color color;
    Marker marker = Marker::kCircle;
  };
  /// One bar series as stored: values and errors indexed by category (NaN where the series has no value).
  struct BarSeries {
    std::string name;
    std::vector<double> values, errors;
    Color color;
  };

 private:
  friend class PlotRenderer;
  Color nextColor(const std::optional<Color>& color) const;

  std::string title_, x_label_, y_label_;
  int width_px_, height_px_;
  bool log_y_ = false;
  std::optional<AxisRange> x_range_, y_range_;
  std::vector<LineSeries> lines_;
  std::vector<BarSeries> bars_;
  std::vector<std::string> categories_;
};

}  // namespace hnav
