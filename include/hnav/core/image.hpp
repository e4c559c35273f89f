#pragma once
/// @file
/// 8-bit raster images read from and written to PGM (P5 binary, P2 ASCII) and PNG (libpng). Readers validate
/// the header against the data actually present before allocating, and throw InputError with the file and,
/// for PGM headers, the line.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hnav {

/// An 8-bit image with 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA) interleaved channels; row 0 is the top.
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> pixels;  ///< row-major, channels interleaved

  std::uint8_t at(int x, int y, int channel = 0) const {
    return pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                      static_cast<std::size_t>(channels) +
                  static_cast<std::size_t>(channel)];
  }
  /// Whether the last channel is alpha (2 or 4 channels).
  bool hasAlpha() const { return channels == 2 || channels == 4; }
};

/// Largest image the readers accept, in pixels (2^28 ≈ 268 M).
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 28;

/// Reads a PGM or PNG file, chosen by content (magic bytes), not by extension. PGM samples are scaled to 8 bits
/// (v · 255 / maxval, rounded); PNG samples are read as stored, without gamma conversion: 1-, 2- and 4-bit grey
/// scaled to 8 bits, 16-bit samples to v · 255 / 65535 rounded, palettes expanded to RGB(A), tRNS to alpha.
Image8 readImage(const std::filesystem::path& path);

/// Decodes PGM bytes; `source` names the input in errors.
Image8 decodePgm(std::string_view bytes, const std::string& source);

/// Decodes PNG bytes (any bit depth and colour type, samples as in readImage); `source` names the input in
/// errors. Throws InputError for a bad signature, a corrupt or truncated stream, or dimensions over
/// kMaxImagePixels or too large for the file's size.
Image8 decodePng(std::string_view bytes, const std::string& source);

/// Encodes a 1-channel image as binary PGM (P5, maxval 255).
std::string encodePgm(const Image8& image);

/// Encodes an image (1–4 channels) as PNG.
std::string encodePng(const Image8& image);

}  // namespace hnav
