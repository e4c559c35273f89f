#include "hnav/viz/plot.hpp"
#include "plot_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace hnav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireSize(std::size_t n, std::size_t expected, const char* what) {
  if (n != expected && n != 0) {
    throw std::logic_error(std::string("Plot: ") + what + " has " + std::to_string(n) + " entries, expected " +
                                std::to_string(expected));
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Ticks

std::vector<double> niceTicks(double lo, double hi, int max_ticks) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || max_ticks < 1) return ticks;
  const double tolerance = (hi - lo) * 1e-9;
  const double decade = std::pow(10.0, std::floor(std::log10((hi - lo) / max_ticks)));
  for (const double m : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0}) {
    const double step = m * decade;
    const double first = std::ceil((lo - tolerance) / step), last = std::floor((hi + tolerance) / step);
    if (last - first + 1.0 > max_ticks) continue;
    for (double k = first; k <= last; k += 1.0) ticks.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);
    return ticks;
  }
  return ticks;
}

std::vector<double> logTicks(double lo, double hi, int max_ticks) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo > 0.0) || !(hi > lo)) return ticks;
  const double tolerance = 1e-9;
  const int first = static_cast<int>(std::ceil(std::log10(lo) - tolerance));
  const int last = static_cast<int>(std::floor(std::log10(hi) + tolerance));
  const int decades = last - first + 1;
  if (decades >= 3) {
    const int every = std::max(1, (decades + max_ticks - 1) / std::max(1, max_ticks));
    for (int k = first; k <= last; ++k) {
      if ((k - first) % every == 0) ticks.push_back(std::pow(10.0, k));
    }
    return ticks;
  }
  for (int k = first - 1; k <= last; ++k) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - tolerance) && v <= hi * (1 + tolerance)) ticks.push_back(v);
    }
  }
  if (ticks.size() < 2) return niceTicks(lo, hi, max_ticks);
  return ticks;
}

std::string formatTick(double value, double step) {
  char buffer[48];
  if (!std::isfinite(value)) return value > 0 ? "inf" : (value < 0 ? "-inf" : "nan");
  const double magnitude = std::abs(value);
  step = std::abs(step);
  if (magnitude <= step * 1e-9 || magnitude == 0.0) return "0";
  if (magnitude >= 1e6 || magnitude < 1e-4) {
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
  }
  const int decimals = step > 0.0 ? std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 8) : 3;
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// ---------------------------------------------------------------------------------------------------------------
// Plot data

Plot::Plot(std::string title, int width_px, int height_px)
    : title_(std::move(title)), width_px_(width_px), height_px_(height_px) {
  if (width_px < 100 || height_px < 80 || width_px > 16384 || height_px > 16384) {
    throw std::logic_error("Plot: size must be between 100 x 80 and 16384 x 16384 pixels");
  }
}

void Plot::setYRange(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) throw std::logic_error("Plot: need lo < hi");
  y_range_ = AxisRange{lo, hi};
}

void Plot::setXRange(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) throw std::logic_error("Plot: need lo < hi");
  x_range_ = AxisRange{lo, hi};
}

Color Plot::nextColor(const std::optional<Color>& color) const {
  return color ? *color : paletteColor(static_cast<int>(lines_.size() + bars_.size()));
}

void Plot::addLine(std::string name, std::span<const double> xs, std::span<const double> ys,
                   std::span<const double> y_errors, std::optional<Color> color, Marker marker) {
  if (xs.size() != ys.size()) throw std::logic_error("Plot::addLine: xs and ys differ in size");
  requireSize(y_errors.size(), ys.size(), "addLine y_errors");
  LineSeries s{std::move(name), {xs.begin(), xs.end()}, {ys.begin(), ys.end()}, {}, nextColor(color), marker};
  s.errors.assign(y_errors.begin(), y_errors.end());
  if (s.errors.empty()) s.errors.assign(ys.size(), kNaN);
  lines_.push_back(std::move(s));
}

void Plot::addBars(const std::vector<std::string>& categories, std::string series, std::span<const double> values,
                   std::span<const double> errors, std::optional<Color> color) {
  if (categories.size() != values.size()) throw std::logic_error("Plot::addBars: categories and values differ");
  requireSize(errors.size(), values.size(), "addBars errors");
  BarSeries s{std::move(series), {}, {}, nextColor(color)};
  for (std::size_t i = 0; i < categories.size(); ++i) {
    auto it = std::find(categories_.begin(), categories_.end(), categories[i]);
    const auto k = static_cast<std::size_t>(it - categories_.begin());
    if (it == categories_.end()) categories_.push_back(categories[i]);
    if (s.values.size() <= k) {
      s.values.resize(k + 1, kNaN);
      s.errors.resize(k + 1, kNaN);
    }
    s.values[k] = values[i];
    s.errors[k] = errors.empty() ? kNaN : errors[i];
  }
  bars_.push_back(std::move(s));
}

namespace {
using plot_values::usable;
using plot_values::usableError;
}  // namespace

bool Plot::hasData() const {
  for (const auto& s : lines_) {
    for (std::size_t i = 0; i < s.ys.size(); ++i) {
      if (std::isfinite(s.xs[i]) && usable(s.ys[i], log_y_)) return true;
    }
  }
  for (const auto& s : bars_) {
    for (const double v : s.values) {
      if (usable(v, log_y_)) return true;
    }
  }
  return false;
}

AxisRange Plot::xRange() const {
  if (!bars_.empty()) return {-0.5, static_cast<double>(std::max<std::size_t>(1, categories_.size())) - 0.5};
  if (x_range_) return *x_range_;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : lines_) {
    for (std::size_t i = 0; i < s.xs.size(); ++i) {
      if (!std::isfinite(s.xs[i]) || !usable(s.ys[i], log_y_)) continue;
      lo = std::min(lo, s.xs[i]);
      hi = std::max(hi, s.xs[i]);
    }
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (hi == lo) return {lo - std::max(1.0, std::abs(lo) * 0.1), hi + std::max(1.0, std::abs(hi) * 0.1)};
  const double pad = (hi - lo) * 0.03;
  return {lo - pad, hi + pad};
}

AxisRange Plot::yRange() const {
  if (y_range_) return *y_range_;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](double v) {
    if (!usable(v, log_y_)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  auto takeWithError = [&](double v, double e) {
    if (!usable(v, log_y_)) return;
    take(v);
    if (usableError(e)) {
      take(v + e);
      take(v - e);
    }
  };
  for (const auto& s : lines_) {
    for (std::size_t i = 0; i < s.ys.size(); ++i) {
      if (std::isfinite(s.xs[i])) takeWithError(s.ys[i], s.errors[i]);
    }
  }
  bool any_bar = false;
  for (const auto& s : bars_) {
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      any_bar = any_bar || usable(s.values[i], log_y_);
      takeWithError(s.values[i], s.errors[i]);
    }
  }
  if (log_y_) {
    if (!(lo <= hi)) return {1.0, 10.0};
    const double a = std::log10(lo), b = std::log10(hi);
    const double pad = b > a ? (b - a) * 0.05 : 0.5;
    return {std::pow(10.0, a - pad), std::pow(10.0, b + pad)};
  }
  if (any_bar) {  // bars grow from zero: keep the baseline on the axis, unpadded
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  if (hi == lo) return {lo - std::max(1.0, std::abs(lo) * 0.1), hi + std::max(1.0, std::abs(hi) * 0.1)};
  const double pad = (hi - lo) * 0.05;
  return {any_bar && lo == 0.0 ? 0.0 : lo - pad, any_bar && hi == 0.0 ? 0.0 : hi + pad};
}

}  // namespace hnav
