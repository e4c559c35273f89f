#pragma once
/// @file
/// Integral images (eq. 4.2) of four interleaved channels, computed only on a set of marked 16 × 16 tiles — the
/// tiles that the keypoints' footprints touch — instead of the whole image. The values are the *global* S(x, y)
/// of the image whose pixels outside the marked tiles are zero, so a window sum from four corners, for any window
/// inside marked tiles, is exactly that of the whole-image IntegralImage (the pixels outside never enter it).
/// Layout: the image's corner grid with each band of 16 rows stored as 17 rows (its bottom row S(·, Y + 16)
/// repeated as the next band's top row), so a corner read through a pixel row of its window needs only one
/// more add than in IntegralImage. Only the marked tiles' 17 × 17 corners are written; the global values are
/// carried across unmarked tiles by one row of corner values per band, so the cost follows the marked area.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace hnav::features {

/// Four 32-bit lanes (GCC/Clang vector extension: one SSE register), one per channel.
using Lanes4 = std::uint32_t __attribute__((vector_size(16)));

/// The tiled integral image. Sums are kept modulo 2^32 like IntegralImage's, exact while below 2^32.
class TiledIntegralImage {
 public:
  static constexpr int kTile = 16;  ///< tile side, pixels
  /// The values of the tile with origin pixel (x0, y0): kTile rows of kTile pixels of 4 channels (row stride
  /// 4·kTile entries), pixels outside the image 0, values ≥ 0; valid until the next call.
  using TileSource = std::function<const std::int32_t*(int x0, int y0)>;
  /// Called after band ty (pixel rows [16·ty, 16·ty + 16)) is complete: every corner of the marked tiles of
  /// bands 0 … ty can be read from then on (rowOf(), at()), while they are still in the cache.
  using BandDone = std::function<void(int ty)>;

  TiledIntegralImage() = default;

  /// Tiles across and down for an image of the given size.
  static int tilesAcross(int width) { return (width + kTile - 1) / kTile; }
  static int tilesDown(int height) { return (height + kTile - 1) / kTile; }

  /// Rebuilds for an image of width × height pixels from `marked` (tilesAcross × tilesDown entries, row-major,
  /// non-zero = marked); `values` is called once per marked tile, in row-major order, and `band_done` (if set)
  /// after each band, in order. Reuses the memory of earlier builds.
  void build(int width, int height, const std::vector<std::uint8_t>& marked, const TileSource& values,
             const BandDone& band_done = nullptr);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  int channels() const noexcept { return 4; }
  /// Marked tiles of the last build.
  int markedTiles() const noexcept { return marked_count_; }
  /// Whether every pixel of [x0, x1) × [y0, y1), clipped to the image, lies in a marked tile (an empty
  /// rectangle is covered).
  bool covers(int x0, int y0, int x1, int y1) const;

  /// Sum of channel c over [x0, x1) × [y0, y1) (outside the image counts 0). The clipped rectangle must be
  /// covered (see covers()).
  std::uint32_t rectSum(int x0, int y0, int x1, int y1, int c) const {
    clampX(x0), clampX(x1), clampY(y0), clampY(y1);
    if (x1 <= x0 || y1 <= y0) return 0u;
    return (at(x1, y1, y1 - 1) - at(x1, y0, y0) - at(x0, y1, y1 - 1) + at(x0, y0, y0))[c];
  }
  /// The four channel sums over the (2·half + 1)² window centred on (x, y), eq. 4.3/4.4 (covered, as above).
  Lanes4 windowSums(int x, int y, int half) const {
    int x0 = x - half, x1 = x + half + 1, y0 = y - half, y1 = y + half + 1;
    clampX(x0), clampX(x1), clampY(y0), clampY(y1);
    if (x1 <= x0 || y1 <= y0) return Lanes4{0u, 0u, 0u, 0u};
    return at(x1, y1, y1 - 1) - at(x1, y0, y0) - at(x0, y1, y1 - 1) + at(x0, y0, y0);
  }
  /// S at corner position (x, y), 0 ≤ x ≤ width, 0 ≤ y ≤ height, as stored with the band of pixel row py
  /// (py = y or y − 1, a row of the window the corner belongs to; its tile must be marked).
  Lanes4 at(int x, int y, int py) const {
    Lanes4 v;
    __builtin_memcpy(&v, rowOf(y, py) + 4 * x, sizeof v);
    return v;
  }
  /// Start of corner row y as stored with the band of pixel row py.
  const std::uint32_t* rowOf(int y, int py) const {
    return data_.data() + static_cast<std::size_t>(y + py / kTile) * stride_;
  }

 private:
  void clampX(int& x) const { x = x < 0 ? 0 : (x > width_ ? width_ : x); }
  void clampY(int& y) const { y = y < 0 ? 0 : (y > height_ ? height_ : y); }

  int width_ = 0, height_ = 0, tiles_x_ = 0, tiles_y_ = 0, marked_count_ = 0;
  std::size_t stride_ = 0;              // entries per stored corner row: (tiles_x_·kTile + 1)·4
  std::vector<std::uint32_t> data_;     // tiles_y_·(kTile + 1) corner rows; only marked tiles' parts are valid
  std::vector<std::uint32_t> edge_, next_edge_;  // S(x, Y) along the top and the bottom of the current band
  std::vector<std::uint8_t> marked_;   // copy of the last mask, for covers()
};

}  // namespace hnav::features
