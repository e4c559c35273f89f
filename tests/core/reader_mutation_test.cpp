// Seeded mutation of core's readers (PGM, PNG, map_server YAML): each mutant loads into a valid object or throws
// InputError (tests/support/mutation.hpp).

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "hnav/core/image.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "mutation.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::expectInputErrorOrValid;
using hnav::testing::TempDir;

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string imageProblem(const Image8& image) {
  if (image.width < 1 || image.height < 1 || image.channels < 1 || image.channels > 4) return "bad dimensions";
  const std::size_t expected =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * static_cast<std::size_t>(image.channels);
  return image.pixels.size() == expected ? "" : "pixel count does not match the dimensions";
}

std::string gridProblem(const OccupancyGrid& grid) {
  std::string why;
  if (!grid.metadata().isValid(&why)) return "metadata: " + why;
  if (grid.width() < 1 || grid.height() < 1) return "empty grid";
  for (const std::int8_t v : grid.cells().data()) {
    if (v < -1 || v > 100) return "cell value " + std::to_string(v);
  }
  return "";
}

Image8 smallImage(int channels) {
  Image8 image;
  image.width = 9;
  image.height = 7;
  image.channels = channels;
  for (int i = 0; i < image.width * image.height * channels; ++i) {
    image.pixels.push_back(static_cast<std::uint8_t>((i * 37) % 256));
  }
  return image;
}

const char* kMapYaml = "image: m.pgm\nresolution: 0.05\norigin: [-1.5, 2.25, 0.3]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n";

TEST(CoreReaderMutation, PgmBinaryAsciiAndSixteenBit) {
  std::string p5 = encodePgm(smallImage(1));
  std::string p2 = "P2\n# a comment\n5 3\n200\n0 10 20 30 40\n50 60 70 80 90\n100 150 180 199 200\n";
  std::string p5_16 = "P5\n4 2\n65535\n";
  for (const int v : {0, 1, 256, 32768, 52428, 65534, 65535, 7}) {
    p5_16.push_back(static_cast<char>(v >> 8));
    p5_16.push_back(static_cast<char>(v & 0xff));
  }
  std::uint64_t seed = 11;
  for (const std::string* original : {&p5, &p2, &p5_16}) {
    expectInputErrorOrValid(*original, 300, seed++,
                            [](const std::string& bytes) { return imageProblem(decodePgm(bytes, "m.pgm")); });
  }
}

TEST(CoreReaderMutation, Png) {
  std::uint64_t seed = 21;
  for (const int channels : {1, 2, 3, 4}) {
    const std::string png = encodePng(smallImage(channels));
    const int rejected = expectInputErrorOrValid(png, 200, seed++, [](const std::string& bytes) {
      return imageProblem(decodePng(bytes, "m.png"));
    });
    EXPECT_GT(rejected, 100);  // most damage to a PNG is detected (CRCs, zlib, lengths)
  }
}

TEST(CoreReaderMutation, MapServerYamlAndItsImage) {
  TempDir dir;
  writeBytes(dir / "m.pgm", encodePgm(smallImage(1)));
  expectInputErrorOrValid(kMapYaml, 400, 31, [&dir](const std::string& bytes) {
    writeBytes(dir / "m.yaml", bytes);
    return gridProblem(loadMap(dir / "m.yaml"));
  });
  writeBytes(dir / "m.yaml", kMapYaml);
  expectInputErrorOrValid(encodePgm(smallImage(1)), 200, 32, [&dir](const std::string& bytes) {
    writeBytes(dir / "m.pgm", bytes);
    return gridProblem(loadMap(dir / "m.yaml"));
  });
}

}  // namespace
}  // namespace hnav
