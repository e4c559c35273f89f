// PNG maps at every bit depth: samples are read as stored (no gamma conversion), 16-bit ones scaled to
// round(v · 255 / 65535), low-bit grey scaled to 0–255, palettes expanded. The PNGs are written here with
// libpng's full API, so the file holds exactly the samples the test chose.

#include <gtest/gtest.h>

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::TempDir;

struct PngSpec {
  int width = 0, height = 0;
  int color_type = PNG_COLOR_TYPE_GRAY;
  int bit_depth = 8;
  std::vector<std::uint16_t> samples;         // row-major, channels interleaved, in the file's bit depth
  std::vector<png_color> palette;             // for PNG_COLOR_TYPE_PALETTE
  double gamma = 0.0;                         // > 0: write a gAMA chunk with this file gamma
};

void appendBytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void flushNothing(png_structp) {}

std::string writePng(const PngSpec& spec) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("writing the test PNG failed");
  }
  png_set_write_fn(png, &out, appendBytes, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(spec.width), static_cast<png_uint_32>(spec.height),
               spec.bit_depth, spec.color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!spec.palette.empty()) {
    png_set_PLTE(png, info, spec.palette.data(), static_cast<int>(spec.palette.size()));
  }
  if (spec.gamma > 0) png_set_gAMA(png, info, spec.gamma);
  png_write_info(png, info);
  const int channels = png_get_channels(png, info);
  const std::size_t per_row = static_cast<std::size_t>(spec.width * channels);
  for (int y = 0; y < spec.height; ++y) {
    // Pack one row at the file's bit depth (big-endian 16-bit, MSB-first sub-byte samples).
    std::vector<png_byte> row((per_row * static_cast<std::size_t>(spec.bit_depth) + 7) / 8, 0);
    for (std::size_t i = 0; i < per_row; ++i) {
      const std::uint16_t v = spec.samples[static_cast<std::size_t>(y) * per_row + i];
      if (spec.bit_depth == 16) {
        row[2 * i] = static_cast<png_byte>(v >> 8);
        row[2 * i + 1] = static_cast<png_byte>(v & 0xff);
      } else if (spec.bit_depth == 8) {
        row[i] = static_cast<png_byte>(v);
      } else {
        const std::size_t bit = i * static_cast<std::size_t>(spec.bit_depth);
        row[bit / 8] = static_cast<png_byte>(row[bit / 8] | (v << (8 - spec.bit_depth - bit % 8)));
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::uint8_t expected8(std::uint32_t v16) { return static_cast<std::uint8_t>((v16 * 255 + 32767) / 65535); }

TEST(PngDepth, SixteenBitGreyMapsExactlyWithoutGamma) {
  const std::vector<std::uint16_t> levels = {0, 65535, 32768, 52428, 257, 128, 129, 32767, 13107, 65534, 1, 51400};
  for (const double gamma : {0.0, 1.0, 1.0 / 2.2}) {
    PngSpec spec;
    spec.width = static_cast<int>(levels.size());
    spec.height = 1;
    spec.bit_depth = 16;
    spec.samples = levels;
    spec.gamma = gamma;
    const Image8 image = decodePng(writePng(spec), "grey16.png");
    ASSERT_EQ(image.channels, 1);
    ASSERT_EQ(image.width, spec.width);
    for (std::size_t i = 0; i < levels.size(); ++i) {
      EXPECT_EQ(image.pixels[i], expected8(levels[i])) << "level " << levels[i] << ", gAMA " << gamma;
    }
    // The documented anchors, spelled out.
    EXPECT_EQ(image.pixels[0], 0);
    EXPECT_EQ(image.pixels[1], 255);
    EXPECT_EQ(image.pixels[2], 128);
    EXPECT_EQ(image.pixels[3], 204);
  }
}

TEST(PngDepth, EightBitGreyIgnoresAGammaChunk) {
  PngSpec spec;
  spec.width = 4;
  spec.height = 1;
  spec.samples = {0, 100, 205, 254};
  spec.gamma = 1.0 / 2.2;
  const Image8 image = decodePng(writePng(spec), "grey8.png");
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{0, 100, 205, 254}));
}

TEST(PngDepth, SixteenBitRgbaAndGreyAlpha) {
  PngSpec rgba;
  rgba.width = 2;
  rgba.height = 1;
  rgba.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  rgba.bit_depth = 16;
  rgba.samples = {65535, 32768, 0, 65535, 52428, 257, 1000, 0};
  const Image8 a = decodePng(writePng(rgba), "rgba16.png");
  ASSERT_EQ(a.channels, 4);
  for (std::size_t i = 0; i < rgba.samples.size(); ++i) EXPECT_EQ(a.pixels[i], expected8(rgba.samples[i]));
  PngSpec ga;
  ga.width = 1;
  ga.height = 2;
  ga.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
  ga.bit_depth = 16;
  ga.samples = {52428, 65535, 32768, 0};
  const Image8 g = decodePng(writePng(ga), "ga16.png");
  ASSERT_EQ(g.channels, 2);
  EXPECT_EQ(g.pixels, (std::vector<std::uint8_t>{204, 255, 128, 0}));
}

TEST(PngDepth, LowBitGreyAndPaletteExpand) {
  PngSpec one;
  one.width = 3;
  one.height = 1;
  one.bit_depth = 1;
  one.samples = {1, 0, 1};
  EXPECT_EQ(decodePng(writePng(one), "g1.png").pixels, (std::vector<std::uint8_t>{255, 0, 255}));
  PngSpec two = one;
  two.bit_depth = 2;
  two.samples = {0, 1, 3};  // ×85
  EXPECT_EQ(decodePng(writePng(two), "g2.png").pixels, (std::vector<std::uint8_t>{0, 85, 255}));
  PngSpec four = one;
  four.bit_depth = 4;
  four.samples = {15, 8, 1};  // ×17
  EXPECT_EQ(decodePng(writePng(four), "g4.png").pixels, (std::vector<std::uint8_t>{255, 136, 17}));
  PngSpec palette;
  palette.width = 2;
  palette.height = 1;
  palette.color_type = PNG_COLOR_TYPE_PALETTE;
  palette.bit_depth = 4;
  palette.palette = {{10, 20, 30}, {254, 254, 254}};
  palette.samples = {1, 0};
  const Image8 p = decodePng(writePng(palette), "pal.png");
  ASSERT_EQ(p.channels, 3);
  EXPECT_EQ(p.pixels, (std::vector<std::uint8_t>{254, 254, 254, 10, 20, 30}));
}

TEST(PngDepth, SixteenBitMapLoadsTheFilesLevels) {
  // 65535 free (p = 0), 0 occupied (p = 1), 52428 → 204 → p = 0.2 and 51400 → 200 → p = 0.216 between the
  // thresholds 0.196 and 0.65 (graded values in scale mode), 65534 → 255 free. A gamma-converted read would move
  // 52428 and 51400 to other levels.
  TempDir dir;
  PngSpec spec;
  spec.width = 5;
  spec.height = 1;
  spec.bit_depth = 16;
  spec.samples = {65535, 0, 52428, 51400, 65534};
  std::ofstream(dir / "m.png", std::ios::binary) << writePng(spec);
  std::ofstream(dir / "m.yaml") << "image: m.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n";
  const OccupancyGrid grid = loadMap(dir / "m.yaml");
  ASSERT_EQ(grid.width(), 5);
  EXPECT_EQ(grid.at({0, 0}), OccupancyGrid::kFree);
  EXPECT_EQ(grid.at({1, 0}), OccupancyGrid::kOccupied);
  // scale mode: 1 + ⌊98 · (p − free)/(occ − free)⌋ with p = (255 − 204)/255 = 0.2 and 0.2157 for 200
  EXPECT_EQ(grid.at({2, 0}), 1 + static_cast<int>(98 * ((255.0 - 204) / 255 - 0.196) / (0.65 - 0.196)));
  EXPECT_EQ(grid.at({3, 0}), 1 + static_cast<int>(98 * ((255.0 - 200) / 255 - 0.196) / (0.65 - 0.196)));
  EXPECT_EQ(grid.at({4, 0}), OccupancyGrid::kFree);
}

TEST(PngDepth, RejectsDimensionsTheFileCannotHold) {
  // A valid 16-bit header claiming 16384 × 16384 pixels over a few bytes of data: refused before allocating.
  PngSpec spec;
  spec.width = 1;
  spec.height = 1;
  spec.bit_depth = 16;
  spec.samples = {7};
  std::string bytes = writePng(spec);
  // IHDR data starts at 16: width and height, big-endian; patch them and fix the chunk's CRC.
  const unsigned char big[8] = {0, 0, 0x40, 0, 0, 0, 0x40, 0};
  bytes.replace(16, 8, reinterpret_cast<const char*>(big), 8);
  const std::uint32_t crc = static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const unsigned char*>(bytes.data()) + 12, 17));
  for (int k = 0; k < 4; ++k) bytes[29 + k] = static_cast<char>((crc >> (24 - 8 * k)) & 0xff);
  try {
    decodePng(bytes, "big.png");
    FAIL() << "decoded a 16384 x 16384 PNG from " << bytes.size() << " bytes";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hnav
