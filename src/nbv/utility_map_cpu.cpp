// Algorithm 6.6 on the CPU: integral images of unobserved panorama pixels, windows opposite reachable poses.

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/nbv/utility_map.hpp"

namespace hnav::nbv {

bool MapFrame::isValid(std::string* why) const {
  if (!checkRange(origin.x(), -1e6, 1e6, "origin x", why) || !checkRange(origin.y(), -1e6, 1e6, "origin y", why)) {
    return false;
  }
  if (!checkRange(resolution, 0.0, 1e3, "resolution", why, true)) return false;
  return checkRange(width, 1, 16384, "width", why) && checkRange(height, 1, 16384, "height", why);
}

std::optional<Cell> MapFrame::cellOf(const Eigen::Vector2f& xy) const {
  const float inverse = static_cast<float>(1.0 / resolution);
  const float fx = std::floor((xy.x() - static_cast<float>(origin.x())) * inverse);
  const float fy = std::floor((xy.y() - static_cast<float>(origin.y())) * inverse);
  if (!(fx >= 0.0f && fy >= 0.0f && fx < static_cast<float>(width) && fy < static_cast<float>(height))) return std::nullopt;
  return Cell{static_cast<int>(fx), static_cast<int>(fy)};
}

bool UtilityMapOptions::isValid(std::string* why) const {
  if (!checkRange(horizontal_fov, 0.0, 2.0 * M_PI, "horizontal_fov", why, true)) return false;
  if (!checkRange(vertical_fov, 0.0, M_PI, "vertical_fov", why, true)) return false;
  return checkRange(gain_factor, 0.0, 1e6, "gain_factor", why);
}

std::pair<int, int> UtilityMapOptions::halfWindow(int width) const {
  const int height = width / 2;
  const int hx = static_cast<int>(std::floor(0.5 * horizontal_fov / (2.0 * M_PI) * width));
  const int hy = static_cast<int>(std::floor(0.5 * vertical_fov / M_PI * height));
  return {std::min(hx, (width - 1) / 2), std::min(hy, (height - 1) / 2)};
}

std::vector<std::uint32_t> unobservedIntegralImage(const Panorama& panorama) {
  const int w = panorama.width;
  const int h = panorama.height;
  std::vector<std::uint32_t> sat(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  // Rows first (the thesis's sweep of the pivoting ray), then columns.
  for (int y = 0; y < h; ++y) {
    std::uint32_t acc = 0;
    for (int x = 0; x < w; ++x) {
      acc += panorama.label[panorama.index(x, y)] == static_cast<std::uint8_t>(PanoramaLabel::kUnobserved) ? 1u : 0u;
      sat[panorama.index(x, y)] = acc;
    }
  }
  for (int x = 0; x < w; ++x) {
    std::uint32_t acc = 0;
    for (int y = 0; y < h; ++y) {
      acc += sat[panorama.index(x, y)];
      sat[panorama.index(x, y)] = acc;
    }
  }
  return sat;
}

namespace {

// Sum over columns [x0, x1] and rows [y0, y1] (inclusive, in range) of an inclusive integral image.
std::uint32_t rectangle(const std::vector<std::uint32_t>& sat, int w, int x0, int x1, int y0, int y1) {
  const auto at = [&](int x, int y) -> std::uint32_t {
    return x < 0 || y < 0 ? 0u : sat[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
  };
  return at(x1, y1) - at(x0 - 1, y1) - at(x1, y0 - 1) + at(x0 - 1, y0 - 1);
}

}  // namespace

UtilityMap cpuUtilityMap(const std::vector<Panorama>& panoramas, const Grid2D<float>& cost, const MapFrame& frame,
                         const UtilityMapOptions& options) {
  requireValid(options, "utility map options");
  requireValid(frame, "utility map frame");
  if (cost.width() != frame.width || cost.height() != frame.height) {
    throw InputError("utility map", "the cost map is " + std::to_string(cost.width()) + " × " +
                                        std::to_string(cost.height()) + " cells, the frame " +
                                        std::to_string(frame.width) + " × " + std::to_string(frame.height));
  }
  UtilityMap out;
  out.frame = frame;
  out.gain = Grid2D<std::uint32_t>(frame.width, frame.height, 0);
  for (const Panorama& p : panoramas) {
    const std::vector<std::uint32_t> sat = unobservedIntegralImage(p);
    const auto [hx, hy] = options.halfWindow(p.width);
    Grid2D<std::uint32_t> best(frame.width, frame.height, 0);
    for (int y = 0; y < p.height; ++y) {
      for (int x = 0; x < p.width; ++x) {
        const std::size_t i = p.index(x, y);
        if (!p.reachable[i]) continue;
        const auto cell = frame.cellOf(p.surface_xy[i]);
        if (!cell) continue;
        const int ox = (x + p.width / 2) % p.width;
        const int oy = p.height - 1 - y;
        const int y0 = std::max(oy - hy, 0);
        const int y1 = std::min(oy + hy, p.height - 1);
        const int x0 = ox - hx;
        const int x1 = ox + hx;
        std::uint32_t g = 0;
        if (x0 < 0) {
          g = rectangle(sat, p.width, x0 + p.width, p.width - 1, y0, y1) + rectangle(sat, p.width, 0, x1, y0, y1);
        } else if (x1 >= p.width) {
          g = rectangle(sat, p.width, x0, p.width - 1, y0, y1) + rectangle(sat, p.width, 0, x1 - p.width, y0, y1);
        } else {
          g = rectangle(sat, p.width, x0, x1, y0, y1);
        }
        best[*cell] = std::max(best[*cell], g);
      }
    }
    for (std::size_t k = 0; k < best.size(); ++k) out.gain[k] += best[k];
  }
  out.utility = Grid2D<float>(frame.width, frame.height, 0.0f);
  const auto factor = static_cast<float>(options.gain_factor);
  for (std::size_t k = 0; k < out.gain.size(); ++k) out.utility[k] = factor * static_cast<float>(out.gain[k]) - cost[k];
  return out;
}

}  // namespace hnav::nbv
