#pragma once
/// @file
/// Colours for pictures and plots: plain RGBA values in [0, 1], a few named colours, a colour-blind-friendly
/// categorical palette (Okabe–Ito) and the perceptual viridis colormap for scalar fields.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace hnav {

/// An RGBA colour, each channel in [0, 1]; a = 1 is opaque.
struct Color {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;

  /// The same colour with alpha replaced.
  constexpr Color withAlpha(double alpha) const { return Color{r, g, b, alpha}; }
  /// A colour from 8-bit channels, e.g. fromRgb8(0xE6, 0x9F, 0x00).
  static constexpr Color fromRgb8(std::uint8_t red, std::uint8_t green, std::uint8_t blue, double alpha = 1.0) {
    return Color{red / 255.0, green / 255.0, blue / 255.0, alpha};
  }
  friend bool operator==(const Color&, const Color&) = default;
};

/// Named colours used across hnav's pictures.
namespace colors {
inline constexpr Color kWhite{1.0, 1.0, 1.0};
inline constexpr Color kBlack{0.0, 0.0, 0.0};
/// Unknown map cells: map_server's 205 grey.
inline constexpr Color kUnknownGrey{205 / 255.0, 205 / 255.0, 205 / 255.0};
inline constexpr Color kGrey{0.5, 0.5, 0.5};
inline constexpr Color kLightGrey{0.88, 0.88, 0.88};
inline constexpr Color kDarkGrey{0.25, 0.25, 0.25};
// Okabe–Ito colours (Okabe & Ito 2008, "Color Universal Design").
inline constexpr Color kBlue = Color::fromRgb8(0x00, 0x72, 0xB2);
inline constexpr Color kVermillion = Color::fromRgb8(0xD5, 0x5E, 0x00);
inline constexpr Color kGreen = Color::fromRgb8(0x00, 0x9E, 0x73);
inline constexpr Color kOrange = Color::fromRgb8(0xE6, 0x9F, 0x00);
inline constexpr Color kSkyBlue = Color::fromRgb8(0x56, 0xB4, 0xE9);
inline constexpr Color kPurple = Color::fromRgb8(0xCC, 0x79, 0xA7);
inline constexpr Color kYellow = Color::fromRgb8(0xF0, 0xE4, 0x42);
/// A strong red for highlights (not in Okabe–Ito; pair it with a marker or label).
inline constexpr Color kRed = Color::fromRgb8(0xE0, 0x1E, 0x1E);
}  // namespace colors

/// Number of distinct colours in the categorical palette before it repeats.
inline constexpr int kPaletteSize = 8;

/// The i-th colour of the categorical palette (Okabe–Ito order chosen for contrast on white and on maps:
/// blue, vermillion, green, orange, sky blue, purple, yellow, dark grey); any i, wraps around (negative too).
inline Color paletteColor(int i) {
  constexpr std::array<Color, kPaletteSize> kPalette{colors::kBlue,    colors::kVermillion, colors::kGreen,
                                                     colors::kOrange,  colors::kSkyBlue,    colors::kPurple,
                                                     colors::kYellow,  colors::kDarkGrey};
  const int k = ((i % kPaletteSize) + kPaletteSize) % kPaletteSize;
  return kPalette[static_cast<std::size_t>(k)];
}

/// Linear blend of two colours (all four channels): t = 0 gives a, t = 1 gives b.
inline Color mix(const Color& a, const Color& b, double t) {
  return Color{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, a.a + (b.a - a.a) * t};
}

/// Viridis colormap at t in [0, 1] (clamped; NaN gives the t = 0 colour): dark purple → blue → green → yellow.
/// Piecewise-linear through matplotlib's viridis sampled at t = 0, 0.1, …, 1.
inline Color viridis(double t) {
  constexpr std::array<Color, 11> kStops{
      Color::fromRgb8(0x44, 0x01, 0x54), Color::fromRgb8(0x48, 0x24, 0x75), Color::fromRgb8(0x41, 0x44, 0x87),
      Color::fromRgb8(0x35, 0x5F, 0x8D), Color::fromRgb8(0x2A, 0x78, 0x8E), Color::fromRgb8(0x21, 0x91, 0x8C),
      Color::fromRgb8(0x22, 0xA8, 0x84), Color::fromRgb8(0x44, 0xBF, 0x70), Color::fromRgb8(0x7A, 0xD1, 0x51),
      Color::fromRgb8(0xBD, 0xDF, 0x26), Color::fromRgb8(0xFD, 0xE7, 0x25)};
  if (!(t > 0.0)) return kStops.front();
  if (t >= 1.0) return kStops.back();
  const double scaled = t * static_cast<double>(kStops.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(scaled));
  return mix(kStops[lower], kStops[lower + 1], scaled - static_cast<double>(lower));
}

}  // namespace hnav
