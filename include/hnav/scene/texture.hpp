#pragma once
/// @file
/// Surface textures: 8-bit RGB images sampled like OpenGL's GL_LINEAR + GL_REPEAT (so the ray caster and the GL
/// renderer give the same colours), and seeded procedural patterns (wood, tiles, posters, books, fabric, wallpaper) for
/// generated scenes, whose frames then carry enough texture for feature tracking and place recognition.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hnav::scene {

/// An RGB texture, row 0 at the top of the image. Texture coordinates follow OpenGL and Assimp: u to the right,
/// v upwards (v = 0 is the bottom row), repeating outside [0, 1].
struct Texture {
  std::string name;                 ///< file name, "*N" for a file's N-th embedded image, or the pattern's name
  int width = 0;                    ///< pixels
  int height = 0;                   ///< pixels
  std::vector<std::uint8_t> rgb;    ///< width × height × 3 bytes, row-major

  /// Whether the size is positive and matches the pixel data.
  bool isValid() const;
};

/// The texel colour in [0, 1]³ at texture coordinates `uv`: bilinear between the four nearest texel centres,
/// wrapping around every edge (GL_LINEAR, GL_REPEAT, no mipmaps).
Eigen::Vector3f sampleTexture(const Texture& texture, const Eigen::Vector2f& uv);

/// The procedural patterns of generated scenes.
enum class TexturePattern { kWood, kTiles, kPoster, kBooks, kFabric, kWallpaper };

/// "wood", "tiles", "poster", "books", "fabric", "wallpaper".
std::string texturePatternName(TexturePattern pattern);

/// A seeded size × size texture of the pattern that tiles seamlessly (every random choice from `seed`; the
/// same seed gives the same pixels). `tint` scales the colours of wood, tiles, fabric and wallpaper.
Texture proceduralTexture(TexturePattern pattern, std::uint64_t seed, int size = 256,
                          const Eigen::Vector3f& tint = Eigen::Vector3f::Ones());

}  // namespace hnav::scene
