#pragma once
/// @file
/// Pictures of maps and point sets, rendered with Cairo to PNG: an occupancy grid (free white, occupied black,
/// unknown grey), optional scalar-field and mask layers, and overlays given in world coordinates (metres): paths,
/// points, graphs, labels, a legend and a scale bar. MapPicture::blank draws the same overlays in an arbitrary
/// world box without a map (e.g. TSP tours of TSPLIB instances).

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hnav/core/geometry.hpp"
#include "hnav/core/grid.hpp"
#include "hnav/viz/color.hpp"

namespace hnav {

class OccupancyGrid;

/// A corner of a picture or plot area, for legends and scale bars.
enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

/// Where a label sits relative to its anchor point.
enum class LabelAnchor {
  kCenter,     ///< text centred on the point
  kAboveRight  ///< text starts a few pixels right of and above the point (for labelling markers)
};

/// One row of a legend: a swatch drawn as a line, a dot or a filled patch, and its text.
struct LegendEntry {
  enum class Kind { kLine, kPoint, kPatch };
  std::string label;
  Color color;
  Kind kind = Kind::kPatch;
};

/// A raster picture of a map (or of a blank world box) with overlays, encoded to PNG. Image row 0 is the top of
/// the world (highest map row). Drawing calls paint in call order, later ones on top. Move-only (a moved-from
/// picture may only be destroyed or assigned to).
class MapPicture {
 public:
  /// Renders `grid` at `pixels_per_cell` (> 0; fractional values up- or downscale, e.g. 0.25 for a large map,
  /// 8 for a tiny one). Image size: ceil(width · ppc) × ceil(height · ppc) pixels, at least 1 × 1.
  /// Cells: free white, occupied black, unknown grey, graded values (1..99) in between.
  /// Throws InputError for a non-positive or non-finite scale, or an image over 32767 pixels a side or
  /// 2^28 pixels in all.
  explicit MapPicture(const OccupancyGrid& grid, double pixels_per_cell = 1.0);

  /// A picture of the world box `bounds` without a map, on `background`: the longer side of the box spans
  /// size_px − 2 · margin_px pixels, with margin_px of empty border all round (so markers on the edge show).
  /// A degenerate box (a single point, or zero extent along one axis) is widened to stay drawable.
  static MapPicture blank(const Eigen::AlignedBox2d& bounds, int size_px = 800, int margin_px = 20,
                          const Color& background = colors::kWhite);

  /// A blank picture fitted to a point set (its bounding box), e.g. the cities of a TSP instance.
  static MapPicture fitted(std::span<const Eigen::Vector2d> points, int size_px = 800, int margin_px = 20);

  ~MapPicture();
  MapPicture(MapPicture&&) noexcept;
  MapPicture& operator=(MapPicture&&) noexcept;
  MapPicture(const MapPicture&) = delete;
  MapPicture& operator=(const MapPicture&) = delete;

  /// Image size in pixels.
  int widthPx() const noexcept;
  int heightPx() const noexcept;
  /// Pixels per metre (world unit) of the picture.
  double pixelsPerMetre() const noexcept;
  /// Whether the picture was made from an occupancy grid (heatmaps and masks need one).
  bool hasGrid() const noexcept;

  /// The image position (pixels, x right, y down, (0, 0) = top-left corner of the top-left pixel) of a world
  /// point (metres).
  Eigen::Vector2d worldToPixel(const Eigen::Vector2d& world) const;
  /// The world point (metres) at an image position (pixels).
  Eigen::Vector2d pixelToWorld(const Eigen::Vector2d& pixel) const;

  /// Paints a scalar field over the grid's cells (same size as the grid), mapping [vmin, vmax] through viridis;
  /// non-finite values are left unpainted. With keep_obstacles, occupied cells are repainted black on top, so a
  /// distance transform or cost map reads as an underlay of the map. Throws std::logic_error on a size
  /// mismatch or vmax ≤ vmin, std::logic_error for a blank picture.
  void drawHeatmap(const Grid2D<float>& field, double vmin, double vmax, double alpha = 1.0,
                   bool keep_obstacles = true);

  /// Paints the set cells of a mask (same size as the grid) in `color` (use alpha < 1 for a translucent layer,
  /// e.g. inflated obstacles). Same errors as drawHeatmap.
  void drawMask(const GridMask& mask, const Color& color);

  /// A polyline through world points (metres), width in pixels; `closed` joins the last point to the first.
  /// Non-finite points break the line into pieces.
  void drawPath(std::span<const Eigen::Vector2d> points, const Color& color, double width_px = 2.0,
                bool closed = false);

  /// Filled circles of radius_px at world points, with a thin outline when outline.a > 0. Non-finite points are
  /// skipped.
  void drawPoints(std::span<const Eigen::Vector2d> points, const Color& fill, double radius_px = 3.0,
                  const Color& outline = colors::kBlack.withAlpha(0.0));

  /// A graph: edges (index pairs into nodes) as straight lines under the nodes as dots. Throws
  /// std::logic_error for an edge index outside nodes.
  void drawGraph(std::span<const Eigen::Vector2d> nodes, std::span<const std::pair<int, int>> edges,
                 const Color& node_color, const Color& edge_color, double node_radius_px = 3.0,
                 double edge_width_px = 1.0);

  /// A robot pose as an arrow-shaped triangle pointing along theta, length in pixels.
  void drawPose(const Pose2& pose, const Color& color, double length_px = 14.0);

  /// Text at a world point, size in pixels, with a light halo so it reads on any background.
  void drawLabel(const Eigen::Vector2d& position, std::string_view text, const Color& color = colors::kBlack,
                 double size_px = 12.0, LabelAnchor anchor = LabelAnchor::kAboveRight);

  /// A legend box (white, translucent, framed) in a corner of the picture. Nothing for no entries.
  void drawLegend(std::span<const LegendEntry> entries, Corner corner = Corner::kTopRight, double size_px = 12.0);

  /// A scale bar in a corner, about a fifth of the picture wide, with a 1-2-5 length in `unit` ("5 m").
  void drawScaleBar(Corner corner = Corner::kBottomLeft, std::string_view unit = "m");

  /// The picture as PNG bytes (8-bit RGB).
  std::string encodePng() const;
  /// Writes the PNG atomically (temporary file, then rename); parent directories are created.
  void savePng(const std::filesystem::path& path) const;

 private:
  struct Impl;
  explicit MapPicture(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The largest length of the form {1, 2, 5} · 10^k that is ≤ max_length (> 0), for scale bars; 0 for
/// non-positive or non-finite input.
double niceScaleLength(double max_length);

}  // namespace hnav
