#pragma once
// Which plot values can be drawn: shared by the plot's range computation and its renderer.
#include <cmath>

namespace hnav::plot_values {

/// Whether y can be drawn: finite, and positive on a log axis.
inline bool usable(double y, bool log_y) { return std::isfinite(y) && (!log_y || y > 0.0); }
/// Whether an error bar of half-height e can be drawn: finite and positive.
inline bool usableError(double e) { return std::isfinite(e) && e > 0.0; }

}  // namespace hnav::plot_values
