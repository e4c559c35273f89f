#include "hnav/features/tiled_integral_image.hpp"

#include <algorithm>
#include <stdexcept>


namespace hnav::features {
namespace {

constexpr int kTileSize = TiledIntegralImage::kTile;

Lanes4 load(const std::uint32_t* p) {
  Lanes4 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
void store(std::uint32_t* p, Lanes4 v) { __builtin_memcpy(p, &v, sizeof v); }

// Rows 1 … kTileSize of a marked tile's corners: eq. 4.2 as "corner above + running row sum", the running sum of row r
// starting from left[r] (the pixels left of the tile), which it leaves at the row's total.
void integrateTile(const std::int32_t* values, std::uint32_t* s, std::size_t stride, Lanes4* left) {
  for (int r = 1; r <= kTileSize; ++r) {
    const std::int32_t* v = values + static_cast<std::size_t>(r - 1) * kTileSize * 4u;
    const std::uint32_t* above = s + static_cast<std::size_t>(r - 1) * stride;
    std::uint32_t* here = s + static_cast<std::size_t>(r) * stride;
    Lanes4 acc = left[r - 1];
    store(here, load(above) + acc);
    for (int c = 0; c < kTileSize; ++c) {
      Lanes4 value;
      __builtin_memcpy(&value, v + 4 * c, sizeof value);
      acc += value;
      store(here + 4 * (c + 1), load(above + 4 * (c + 1)) + acc);
    }
    left[r - 1] = acc;
  }
}


}  // namespace

void TiledIntegralImage::build(int width, int height, const std::vector<std::uint8_t>& marked,
                               const TileSource& values, const BandDone& band_done) {
  if (width < 0 || height < 0) throw std::logic_error("TiledIntegralImage: negative size");
  width_ = width, height_ = height;
  tiles_x_ = tilesAcross(width), tiles_y_ = tilesDown(height);
  if (marked.size() != static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_)) {
    throw std::logic_error("TiledIntegralImage: mask has the wrong size");
  }
  marked_ = marked;
  marked_count_ = static_cast<int>(std::count_if(marked.begin(), marked.end(), [](std::uint8_t m) { return m != 0; }));
  stride_ = (static_cast<std::size_t>(tiles_x_) * kTileSize + 1) * 4u;
  // Grows only: unmarked tiles are never written nor read, so the memory of earlier builds is reused as it is.
  const std::size_t rows = static_cast<std::size_t>(tiles_y_) * (kTileSize + 1);
  if (data_.size() < rows * stride_) data_.resize(rows * stride_);
  // edge_ holds S(x, Y) for x = 0 … tiles_x_·kTileSize along the top Y of the current band; next_edge_ collects the
  // band's bottom. Where no tile is marked the pixels count 0, so S there only shifts by the band's sum to the
  // left.
  edge_.assign(stride_, 0u);
  next_edge_.assign(stride_, 0u);
  for (int ty = 0; ty < tiles_y_; ++ty) {
    const std::uint8_t* row_marks = marked.data() + static_cast<std::size_t>(ty) * tiles_x_;
    if (std::none_of(row_marks, row_marks + tiles_x_, [](std::uint8_t m) { return m != 0; })) {
      if (band_done) band_done(ty);
      continue;
    }
    Lanes4 left[kTileSize];  // per row of the band: the sum of the pixels left of the current tile
    for (Lanes4& l : left) l = Lanes4{0u, 0u, 0u, 0u};
    Lanes4 band_left{0u, 0u, 0u, 0u};  // sum of the band's pixels left of the current tile
    store(next_edge_.data(), load(edge_.data()));
    std::uint32_t* band = data_.data() + static_cast<std::size_t>(ty) * (kTileSize + 1) * stride_;
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::size_t x0 = static_cast<std::size_t>(tx) * kTileSize;
      if (row_marks[tx] == 0) {
        for (std::size_t x = x0 + 1; x <= x0 + kTileSize; ++x) store(&next_edge_[4 * x], load(&edge_[4 * x]) + band_left);
        continue;
      }
      const std::int32_t* tile_values = values(static_cast<int>(x0), ty * kTileSize);
      std::uint32_t* s = band + 4 * x0;
      std::copy_n(edge_.data() + 4 * x0, 4 * (kTileSize + 1), s);  // row 0: the band's top edge
      integrateTile(tile_values, s, stride_, left);
      const std::uint32_t* bottom = s + static_cast<std::size_t>(kTileSize) * stride_;
      std::copy_n(bottom + 4, 4 * kTileSize, next_edge_.data() + 4 * (x0 + 1));
      band_left = load(bottom + 4 * kTileSize) - load(&edge_[4 * (x0 + kTileSize)]);
    }
    edge_.swap(next_edge_);
    if (band_done) band_done(ty);
  }
}

bool TiledIntegralImage::covers(int x0, int y0, int x1, int y1) const {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  if (x1 <= x0 || y1 <= y0) return true;
  for (int ty = y0 / kTileSize; ty <= (y1 - 1) / kTileSize; ++ty) {
    for (int tx = x0 / kTileSize; tx <= (x1 - 1) / kTileSize; ++tx) {
      if (marked_[static_cast<std::size_t>(ty) * tiles_x_ + tx] == 0) return false;
    }
  }
  return true;
}

}  // namespace hnav::features
