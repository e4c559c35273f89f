#include "hnav/core/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hnav/core/error.hpp"

namespace hnav {
namespace {

constexpr double kInfDistance = std::numeric_limits<double>::infinity();

/// Scratch space for the 1D transform: parabola apexes and the boundaries between them.
struct Envelope {
  std::vector<int> apex;        // v in the paper: sites whose parabolas form the lower envelope
  std::vector<double> bound;    // z: parabola k is lowest on [bound[k], bound[k+1])
  std::vector<double> result;
};

/// 1D squared-distance transform of a sampled function f (length n): d(q) = min_p (q − p)² + f(p). Sites with
/// f = +inf are skipped, so a function that is +inf everywhere stays +inf. Writes d into f.
void transform1d(double* f, int n, Envelope& env) {
  env.apex.resize(static_cast<std::size_t>(n));
  env.bound.resize(static_cast<std::size_t>(n) + 1);
  env.result.resize(static_cast<std::size_t>(n));
  int* v = env.apex.data();
  double* z = env.bound.data();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const double fq = f[q];
    if (fq == kInfDistance) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInfDistance;
      z[1] = kInfDistance;
      continue;
    }
    const double dq = static_cast<double>(q);
    double s = 0.0;
    for (;;) {
      const int p = v[k];
      const double dp = static_cast<double>(p);
      // Where the parabolas from p and q intersect. Everything is an integer below 2^53, so s is exact to well
      // within the 1/(2n) that separates it from the nearest integer it is not equal to.
      s = ((fq + dq * dq) - (f[p] + dp * dp)) / (2.0 * (dq - dp));
      if (s > z[k]) break;
      --k;  // parabola k is nowhere lowest any more; z[0] = -inf stops this at k = 0
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInfDistance;
  }
  if (k < 0) return;  // no finite site: stays +inf
  double* d = env.result.data();
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < static_cast<double>(q)) ++j;
    const double offset = static_cast<double>(q - v[j]);
    d[q] = offset * offset + f[v[j]];
  }
  std::copy(d, d + n, f);
}

}  // namespace

Grid2D<double> squaredEuclideanDistanceTransform(const GridMask& obstacles) {
  const int width = obstacles.width();
  const int height = obstacles.height();
  Grid2D<double> squared(width, height, kInfDistance);

  // Columns: on a binary function the 1D transform is the squared offset to the nearest obstacle in the column,
  // found by one sweep up and one down. All columns are swept together, row by row, so memory is read in order.
  std::vector<int> nearest(static_cast<std::size_t>(width), -1);  // row of the last obstacle seen per column
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = &obstacles(0, y);
    double* out = &squared(0, y);
    for (int x = 0; x < width; ++x) {
      int& last = nearest[static_cast<std::size_t>(x)];
      if (in[x] != 0) last = y;
      if (last >= 0) out[x] = static_cast<double>(y - last) * static_cast<double>(y - last);
    }
  }
  std::fill(nearest.begin(), nearest.end(), -1);
  for (int y = height - 1; y >= 0; --y) {
    const std::uint8_t* in = &obstacles(0, y);
    double* out = &squared(0, y);
    for (int x = 0; x < width; ++x) {
      int& last = nearest[static_cast<std::size_t>(x)];
      if (in[x] != 0) last = y;
      if (last >= 0) out[x] = std::min(out[x], static_cast<double>(last - y) * static_cast<double>(last - y));
    }
  }

  // Rows: lower envelope of the parabolas rooted at the column results, in place.
  Envelope env;
  for (int y = 0; y < height; ++y) transform1d(&squared(0, y), width, env);
  return squared;
}

Grid2D<float> euclideanDistanceTransform(const GridMask& obstacles) {
  const Grid2D<double> squared = squaredEuclideanDistanceTransform(obstacles);
  Grid2D<float> distance(squared.width(), squared.height());
  for (std::size_t i = 0; i < squared.size(); ++i) distance[i] = static_cast<float>(std::sqrt(squared[i]));
  return distance;
}

GridMask inflateObstacles(const GridMask& obstacles, double radius_cells) {
  if (!(radius_cells >= 0.0)) {
    throw InputError("inflateObstacles", "inflateObstacles: radius must be a non-negative number of cells");
  }
  const Grid2D<double> squared = squaredEuclideanDistanceTransform(obstacles);
  GridMask inflated(squared.width(), squared.height(), 0);
  for (std::size_t i = 0; i < squared.size(); ++i) {
    inflated[i] = std::sqrt(squared[i]) <= radius_cells ? 1 : 0;
  }
  return inflated;
}

}  // namespace hnav
