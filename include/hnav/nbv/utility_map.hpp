#pragma once
/// @file
/// Estimated utility map (thesis Algorithm 6.6, eq. 6.2): from each panorama (Alg. 6.5) an integral image of its
/// unobserved region-of-interest pixels; a visible camera pose at pixel p then gains the region pixels in a
/// window of the robot camera's field of view around the opposite direction (the pose looks through the
/// panorama's centre, at the edge of an articulated object, into the container). Gains of several panoramas
/// add up; U = gain_factor · gain − cost on the grid of the cost map. GL runs it in compute shaders (row sums,
/// column sums, a scatter with atomicMax per cell, accumulation); the CPU reference does the same integer
/// arithmetic, so both give the same gains for the same panorama.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/gl/context.hpp"
#include "hnav/nbv/panorama.hpp"

namespace hnav::nbv {

/// The grid the utility map shares with the cost map: cell (x, y) covers world x ∈ origin.x + [x, x + 1) ·
/// resolution and likewise y; row 0 at the bottom (ROS convention, core/grid.hpp).
struct MapFrame {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< world x, y of cell (0, 0)'s lower-left corner, metres
  double resolution = 0.02;                          ///< metres per cell
  int width = 256;                                   ///< cells
  int height = 256;                                  ///< cells

  bool isValid(std::string* why) const;
  /// The cell of world position `xy` in float arithmetic, as the GL kernel computes it; nullopt outside.
  std::optional<Cell> cellOf(const Eigen::Vector2f& xy) const;
};

/// Window and weights of Algorithm 6.6.
struct UtilityMapOptions {
  double horizontal_fov = 0.8575;  ///< radians: the robot camera's field of view, the window's width (the cupboard's NBVcam: 49.1°)
  double vertical_fov = 0.5035;    ///< radians: the window's height (NBVcam at 16:9: 28.8°)
  double gain_factor = 1e-4;       ///< U = gain_factor · gain − cost (the thesis's released gainFactor)

  bool isValid(std::string* why) const;
  /// Half window in panorama pixels (columns, rows) for a panorama `width` × width / 2: ⌊fov / 2 / (2π) · width⌋
  /// and ⌊fov / 2 / π · height⌋, at most half the panorama.
  std::pair<int, int> halfWindow(int width) const;
};

/// A utility map: the estimated information gain per cell and U = gain_factor · gain − cost.
struct UtilityMap {
  MapFrame frame;
  Grid2D<std::uint32_t> gain;  ///< unobserved region pixels of the panoramas' windows, summed over panoramas
  Grid2D<float> utility;       ///< gain_factor · gain − cost; −cost where no panorama reaches the cell
};

/// The integral image (inclusive prefix sums, row-major, row 0 at the top) of a panorama's unobserved pixels.
std::vector<std::uint32_t> unobservedIntegralImage(const Panorama& panorama);

/// Algorithm 6.6 on the CPU: the reference of GlUtilityMap. `cost` has the frame's size (throws
/// InputError("utility map", …) otherwise or on bad options/frame).
UtilityMap cpuUtilityMap(const std::vector<Panorama>& panoramas, const Grid2D<float>& cost, const MapFrame& frame,
                         const UtilityMapOptions& options = {});

/// Algorithm 6.6 in GLES 3.2 compute shaders on panoramas that stay on the GPU.
class GlUtilityMap {
 public:
  /// Whether a context with `features` can run it (compute shaders, 5 storage-buffer bindings); otherwise false
  /// with the reason in *why, for a caller to fall back to cpuUtilityMap.
  static bool supported(const gl::Features& features, std::string* why);
  /// Needs `context` current while it lives; throws InputError on bad options or frame.
  GlUtilityMap(gl::Context& context, const MapFrame& frame, const UtilityMapOptions& options = {});
  ~GlUtilityMap();
  GlUtilityMap(const GlUtilityMap&) = delete;
  GlUtilityMap& operator=(const GlUtilityMap&) = delete;

  /// Uploads the cost map (the frame's size; from Alg. 6.1–6.3 and eq. 6.1).
  void setCost(const Grid2D<float>& cost);
  /// Sets every gain back to 0.
  void clear();
  /// Adds one panorama's gains (the panorama's last render).
  void add(const GlPanorama& panorama);
  /// Reads gains and utilities back.
  UtilityMap read() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hnav::nbv
