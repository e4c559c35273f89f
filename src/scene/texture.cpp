// Texture sampling (GL_LINEAR + GL_REPEAT on the CPU) and the seeded procedural patterns of generated scenes.

#include "hnav/scene/texture.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "hnav/core/error.hpp"

namespace hnav::scene {
namespace {

// SplitMix64: a well-mixed hash of a lattice point and the seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Value noise in [0, 1] with `period` lattice cells across the texture, so it wraps seamlessly at x, y ∈ [0, 1).
double periodicNoise(double x, double y, int period, std::uint64_t seed) {
  const double fx = x * period;
  const double fy = y * period;
  const int ix = static_cast<int>(std::floor(fx));
  const int iy = static_cast<int>(std::floor(fy));
  const double tx = fx - ix;
  const double ty = fy - iy;
  const auto lattice = [&](int a, int b) {
    const auto wa = static_cast<std::uint64_t>(((a % period) + period) % period);
    const auto wb = static_cast<std::uint64_t>(((b % period) + period) % period);
    return static_cast<double>(mix(seed ^ mix(wa * 73856093ull ^ wb * 19349663ull)) >> 11) * 0x1.0p-53;
  };
  const double sx = tx * tx * (3.0 - 2.0 * tx);
  const double sy = ty * ty * (3.0 - 2.0 * ty);
  const double top = lattice(ix, iy) + sx * (lattice(ix + 1, iy) - lattice(ix, iy));
  const double bottom = lattice(ix, iy + 1) + sx * (lattice(ix + 1, iy + 1) - lattice(ix, iy + 1));
  return top + sy * (bottom - top);
}

// Three octaves of periodic noise, in [0, 1].
double fractalNoise(double x, double y, int period, std::uint64_t seed) {
  return (4.0 * periodicNoise(x, y, period, seed) + 2.0 * periodicNoise(x, y, 2 * period, seed + 1) +
          periodicNoise(x, y, 4 * period, seed + 2)) / 7.0;
}

class Canvas {
 public:
  Canvas(int size, std::string name) {
    texture_.name = std::move(name);
    texture_.width = texture_.height = size;
    texture_.rgb.assign(3 * static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0);
  }
  int size() const { return texture_.width; }
  void set(int x, int y, const Eigen::Vector3d& c) {
    const int s = size();
    const std::size_t at = 3 * (static_cast<std::size_t>((y % s + s) % s) * static_cast<std::size_t>(s) +
                                static_cast<std::size_t>((x % s + s) % s));
    for (int k = 0; k < 3; ++k) {
      texture_.rgb[at + static_cast<std::size_t>(k)] =
          static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c[k], 0.0, 1.0)));
    }
  }
  // Fills [x0, x1) × [y0, y1) (wrapping) with `c`.
  void rect(int x0, int y0, int x1, int y1, const Eigen::Vector3d& c) {
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) set(x, y, c);
    }
  }
  Texture take() { return std::move(texture_); }

 private:
  Texture texture_;
};

Eigen::Vector3d randomColour(std::mt19937_64& rng, double saturation) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double hue = unit(rng) * 6.0;
  const double value = 0.35 + 0.6 * unit(rng);
  const double f = hue - std::floor(hue);
  const double p = value * (1.0 - saturation);
  const double q = value * (1.0 - saturation * f);
  const double t = value * (1.0 - saturation * (1.0 - f));
  switch (static_cast<int>(hue) % 6) {
    case 0: return {value, t, p};
    case 1: return {q, value, p};
    case 2: return {p, value, t};
    case 3: return {p, q, value};
    case 4: return {t, p, value};
    default: return {value, p, q};
  }
}

Texture wood(int size, std::uint64_t seed, const Eigen::Vector3d& tint) {
  Canvas canvas(size, "wood");
  const Eigen::Vector3d dark = tint.cwiseProduct(Eigen::Vector3d(0.42, 0.27, 0.15));
  const Eigen::Vector3d light = tint.cwiseProduct(Eigen::Vector3d(0.78, 0.58, 0.38));
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = static_cast<double>(x) / size;
      const double v = static_cast<double>(y) / size;
      // Grain along x: growth rings across y, bent by low-frequency noise, with fine streaks.
      const double ring = std::sin(2.0 * M_PI * (6.0 * v + 1.5 * fractalNoise(u, v, 2, seed)));
      const double streak = periodicNoise(u, v, 32, seed + 7) * periodicNoise(u, v, 64, seed + 9);
      const double knot = fractalNoise(u, v, 8, seed + 11);
      const double s = std::clamp(0.5 + 0.3 * ring + 0.5 * (streak - 0.25) + 0.4 * (knot - 0.5), 0.0, 1.0);
      canvas.set(x, y, dark + s * (light - dark));
    }
  }
  return canvas.take();
}

Texture tiles(int size, std::uint64_t seed, const Eigen::Vector3d& tint) {
  Canvas canvas(size, "tiles");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> shade(0.75, 1.0);
  const int count = 4;
  const int cell = size / count;
  const int grout = std::max(2, size / 64);
  for (int ty = 0; ty < count; ++ty) {
    for (int tx = 0; tx < count; ++tx) {
      const Eigen::Vector3d base = shade(rng) * tint.cwiseProduct(Eigen::Vector3d(0.85, 0.82, 0.76));
      for (int y = ty * cell; y < (ty + 1) * cell; ++y) {
        for (int x = tx * cell; x < (tx + 1) * cell; ++x) {
          const bool joint = x - tx * cell < grout || y - ty * cell < grout;
          const double speckle = fractalNoise(static_cast<double>(x) / size, static_cast<double>(y) / size, 16, seed);
          canvas.set(x, y, joint ? Eigen::Vector3d(0.3, 0.3, 0.32) : Eigen::Vector3d(base * (0.8 + 0.4 * speckle)));
        }
      }
    }
  }
  return canvas.take();
}

Texture poster(int size, std::uint64_t seed) {
  Canvas canvas(size, "poster");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> coord(0, size - 1);
  std::uniform_int_distribution<int> extent(size / 12, size / 3);
  canvas.rect(0, 0, size, size, randomColour(rng, 0.3));
  for (int i = 0; i < 14; ++i) {  // rectangles and discs of strong colours
    const Eigen::Vector3d c = randomColour(rng, 0.8);
    const int x = coord(rng);
    const int y = coord(rng);
    const int w = extent(rng);
    const int h = extent(rng);
    if (i % 2 == 0) {
      canvas.rect(x, y, x + w, y + h, c);
    } else {
      const int r = w / 2;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy <= r * r) canvas.set(x + dx, y + dy, c);
        }
      }
    }
  }
  const int line = std::max(2, size / 64);  // a few lines of "text": dark dashes of random lengths
  for (int row = 0; row < 5; ++row) {
    int x = size / 10;
    const int y = size * 3 / 4 + row * 3 * line;
    while (x < size * 9 / 10) {
      const int w = line * (2 + coord(rng) % 6);
      canvas.rect(x, y, std::min(x + w, size * 9 / 10), y + line, {0.08, 0.08, 0.1});
      x += w + 2 * line;
    }
  }
  return canvas.take();
}

Texture books(int size, std::uint64_t seed) {
  Canvas canvas(size, "books");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> width(size / 40 + 2, size / 14 + 3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int shelves = 3;
  const int shelf = size / shelves;
  const int board = std::max(3, size / 40);
  for (int s = 0; s < shelves; ++s) {
    const int y0 = s * shelf;
    canvas.rect(0, y0, size, y0 + board, {0.45, 0.3, 0.18});  // the shelf board
    int x = 0;
    while (x < size) {
      const int w = std::min(width(rng), size - x);
      const int top = y0 + board + static_cast<int>((0.05 + 0.3 * unit(rng)) * (shelf - board));
      const Eigen::Vector3d c = randomColour(rng, 0.7);
      canvas.rect(x, y0 + board, x + w, y0 + shelf, {0.12, 0.1, 0.08});  // shadow above shorter books
      canvas.rect(x, top, x + w, y0 + shelf, c);
      const int band = top + (y0 + shelf - top) / 3;
      canvas.rect(x + 1, band, x + w - 1, band + std::max(2, w / 3), c * 0.45 + Eigen::Vector3d::Constant(0.5));
      x += w;
    }
  }
  return canvas.take();
}

Texture fabric(int size, std::uint64_t seed, const Eigen::Vector3d& tint) {
  Canvas canvas(size, "fabric");
  std::mt19937_64 rng(seed);
  const Eigen::Vector3d a = tint.cwiseProduct(randomColour(rng, 0.6));
  const Eigen::Vector3d b = tint.cwiseProduct(randomColour(rng, 0.6));
  const int stripe = size / 8;
  const int thread = std::max(2, size / 128);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const bool warp = ((x / thread) + (y / thread)) % 2 == 0;  // plain weave
      const bool band_x = (x / stripe) % 2 == 0;                 // plaid: bands in both directions
      const bool band_y = (y / stripe) % 2 == 0;
      const Eigen::Vector3d base = (warp ? band_x : band_y) ? a : b;
      const double n = periodicNoise(static_cast<double>(x) / size, static_cast<double>(y) / size, 32, seed);
      canvas.set(x, y, base * ((warp ? 0.9 : 1.05) * (0.85 + 0.3 * n)));
    }
  }
  return canvas.take();
}

// Light wallpaper: a jittered lattice of small diamonds and dots of two muted colours on a near-white ground,
// over faint noise, so plain walls still give corners to track.
Texture wallpaper(int size, std::uint64_t seed, const Eigen::Vector3d& tint) {
  Canvas canvas(size, "wallpaper");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double n = fractalNoise(static_cast<double>(x) / size, static_cast<double>(y) / size, 8, seed);
      canvas.set(x, y, tint * (0.88 + 0.12 * n));
    }
  }
  const Eigen::Vector3d a = 0.6 * tint.cwiseProduct(randomColour(rng, 0.5)) + 0.25 * tint;
  const Eigen::Vector3d b = 0.6 * tint.cwiseProduct(randomColour(rng, 0.5)) + 0.25 * tint;
  const int cells = 8;
  const int cell = size / cells;
  for (int cy = 0; cy < cells; ++cy) {
    for (int cx = 0; cx < cells; ++cx) {
      const int x0 = cx * cell + static_cast<int>(unit(rng) * cell * 0.4);
      const int y0 = cy * cell + static_cast<int>(unit(rng) * cell * 0.4);
      const int r = std::max(2, static_cast<int>(cell * (0.15 + 0.2 * unit(rng))));
      const bool diamond = (cx + cy) % 2 == 0;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const bool inside = diamond ? std::abs(dx) + std::abs(dy) <= r : dx * dx + dy * dy <= r * r / 2;
          if (inside) canvas.set(x0 + r + dx, y0 + r + dy, diamond ? a : b);
        }
      }
    }
  }
  return canvas.take();
}

}  // namespace

bool Texture::isValid() const {
  return width > 0 && height > 0 &&
         rgb.size() == 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

Eigen::Vector3f sampleTexture(const Texture& texture, const Eigen::Vector2f& uv) {
  // Texel space of GL_LINEAR: texel centres at integer + 0.5; image row 0 is the top, v points up.
  const float x = uv.x() * static_cast<float>(texture.width) - 0.5f;
  const float y = (1.0f - uv.y()) * static_cast<float>(texture.height) - 0.5f;
  const float fx = std::floor(x);
  const float fy = std::floor(y);
  const float ax = x - fx;
  const float ay = y - fy;
  const auto wrap = [](float i, int n) {
    const auto k = static_cast<long long>(i) % n;
    return static_cast<std::size_t>(k < 0 ? k + n : k);
  };
  const std::size_t x0 = wrap(fx, texture.width);
  const std::size_t x1 = wrap(fx + 1.0f, texture.width);
  const std::size_t y0 = wrap(fy, texture.height);
  const std::size_t y1 = wrap(fy + 1.0f, texture.height);
  const auto w = static_cast<std::size_t>(texture.width);
  const auto texel = [&](std::size_t tx, std::size_t ty) {
    const std::size_t at = 3 * (ty * w + tx);
    constexpr float kScale = 1.0f / 255.0f;
    Eigen::Vector3f c;
    c << kScale * static_cast<float>(texture.rgb[at]), kScale * static_cast<float>(texture.rgb[at + 1]),
        kScale * static_cast<float>(texture.rgb[at + 2]);
    return c;
  };
  const Eigen::Vector3f top = (1.0f - ax) * texel(x0, y0) + ax * texel(x1, y0);
  const Eigen::Vector3f bottom = (1.0f - ax) * texel(x0, y1) + ax * texel(x1, y1);
  return (1.0f - ay) * top + ay * bottom;
}

std::string texturePatternName(TexturePattern pattern) {
  switch (pattern) {
    case TexturePattern::kWood: return "wood";
    case TexturePattern::kTiles: return "tiles";
    case TexturePattern::kPoster: return "poster";
    case TexturePattern::kBooks: return "books";
    case TexturePattern::kFabric: return "fabric";
    case TexturePattern::kWallpaper: return "wallpaper";
  }
  return "unknown";
}

Texture proceduralTexture(TexturePattern pattern, std::uint64_t seed, int size, const Eigen::Vector3f& tint) {
  if (size < 16 || size > 4096) throw InputError("texture size", "must lie in 16..4096 pixels");
  const Eigen::Vector3d t = tint.cast<double>();
  switch (pattern) {
    case TexturePattern::kWood: return wood(size, seed, t);
    case TexturePattern::kTiles: return tiles(size, seed, t);
    case TexturePattern::kPoster: return poster(size, seed);
    case TexturePattern::kBooks: return books(size, seed);
    case TexturePattern::kFabric: return fabric(size, seed, t);
    case TexturePattern::kWallpaper: return wallpaper(size, seed, t);
  }
  throw InputError("texture pattern", "unknown");
}

}  // namespace hnav::scene
