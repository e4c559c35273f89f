#pragma once
/// @file
/// Dense 2D grids indexed by integer cells: the storage under occupancy maps, distance transforms, cost maps and
/// pictures. Cell (x, y): x is the column, y the row; row 0 is the map's bottom edge (ROS convention).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

namespace hnav {

/// An integer cell of a grid: x = column, y = row.
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// A width × height grid of values stored row-major (index = y · width + x).
template <typename T>
class Grid2D {
 public:
  Grid2D() = default;
  /// A grid filled with `value`. Throws std::logic_error for negative sizes.
  Grid2D(int width, int height, const T& value = T{}) : width_(width), height_(height) {
    if (width < 0 || height < 0) throw std::logic_error("Grid2D: negative size");
    data_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), value);
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  std::size_t size() const noexcept { return data_.size(); }
  bool empty() const noexcept { return data_.empty(); }

  bool inBounds(int x, int y) const noexcept { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool inBounds(Cell c) const noexcept { return inBounds(c.x, c.y); }
  /// Row-major index of a cell (no bounds check).
  std::size_t index(int x, int y) const noexcept {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  std::size_t index(Cell c) const noexcept { return index(c.x, c.y); }
  /// The cell of a row-major index.
  Cell cellOf(std::size_t i) const noexcept {
    return Cell{static_cast<int>(i % static_cast<std::size_t>(width_)),
                static_cast<int>(i / static_cast<std::size_t>(width_))};
  }

  T& operator()(int x, int y) noexcept { return data_[index(x, y)]; }
  const T& operator()(int x, int y) const noexcept { return data_[index(x, y)]; }
  T& operator[](Cell c) noexcept { return data_[index(c)]; }
  const T& operator[](Cell c) const noexcept { return data_[index(c)]; }
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }

  std::vector<T>& data() noexcept { return data_; }
  const std::vector<T>& data() const noexcept { return data_; }
  void fill(const T& value) { std::fill(data_.begin(), data_.end(), value); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> data_;
};

/// A boolean mask (1 = set) as bytes, e.g. obstacles or traversable cells.
using GridMask = Grid2D<std::uint8_t>;

}  // namespace hnav

template <>
struct std::hash<hnav::Cell> {
  std::size_t operator()(const hnav::Cell& c) const noexcept {
    return std::hash<std::uint64_t>{}((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
                                      static_cast<std::uint32_t>(c.y));
  }
};
