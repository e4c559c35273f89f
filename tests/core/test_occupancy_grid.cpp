// Occupancy grids in the ROS map_server format: loading, saving, world/cell conversion and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::TempDir;

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string pgm3x2() {
  // Top row: free, occupied, unknown; bottom row: unknown, free, occupied.
  std::string s = "P5\n# comment\n3 2\n255\n";
  const unsigned char px[] = {254, 0, 205, 205, 254, 0};
  s.append(reinterpret_cast<const char*>(px), sizeof(px));
  return s;
}

const char* kYaml =
    "image: m.pgm\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

TEST(OccupancyGrid, LoadsPgmWithRowFlipAndTrinaryThresholds) {
  TempDir dir;
  writeText(dir / "m.pgm", pgm3x2());
  writeText(dir / "m.yaml", kYaml);
  const OccupancyGrid grid = loadMap(dir / "m.yaml");
  ASSERT_EQ(grid.width(), 3);
  ASSERT_EQ(grid.height(), 2);
  // Image row 0 (top) is map row 1.
  EXPECT_TRUE(grid.isFree({0, 1}));
  EXPECT_TRUE(grid.isOccupied({1, 1}));
  EXPECT_TRUE(grid.isUnknown({2, 1}));
  EXPECT_TRUE(grid.isUnknown({0, 0}));
  EXPECT_TRUE(grid.isFree({1, 0}));
  EXPECT_TRUE(grid.isOccupied({2, 0}));
  const auto counts = grid.counts();
  EXPECT_EQ(counts.free, 2u);
  EXPECT_EQ(counts.occupied, 2u);
  EXPECT_EQ(counts.unknown, 2u);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.5);
  EXPECT_DOUBLE_EQ(grid.metadata().origin.y, -2.0);
}

TEST(OccupancyGrid, NegateAndScaleModeFollowMapServer) {
  TempDir dir;
  std::string s = "P2\n4 1\n255\n0 255 128 100\n";
  writeText(dir / "m.pgm", s);
  writeText(dir / "m.yaml",
            "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\n"
            "free_thresh: 0.196\nmode: scale\n");
  const OccupancyGrid grid = loadMap(dir / "m.yaml");
  // negate: black (0) is free, white (255) is occupied.
  EXPECT_EQ(grid.at({0, 0}), OccupancyGrid::kFree);
  EXPECT_EQ(grid.at({1, 0}), OccupancyGrid::kOccupied);
  // 128 negated -> 127; occupancy (255-127)/255 = 0.502 -> graded 1 + 98 * (0.502-0.196)/(0.65-0.196) = 67.
  EXPECT_EQ(grid.at({2, 0}), 67);
  // 100 negated -> 155; occupancy 0.392 -> 1 + int(98 * 0.4318) = 43.
  EXPECT_EQ(grid.at({3, 0}), 43);
}

TEST(OccupancyGrid, LoadsPngAveragingColourChannels) {
  TempDir dir;
  Image8 rgb;
  rgb.width = 2;
  rgb.height = 1;
  rgb.channels = 3;
  rgb.pixels = {255, 255, 255, 10, 0, 5};
  writeFileAtomic(dir / "m.png", encodePng(rgb));
  writeText(dir / "m.yaml",
            "image: m.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid grid = loadMap(dir / "m.yaml");
  EXPECT_TRUE(grid.isFree({0, 0}));
  EXPECT_TRUE(grid.isOccupied({1, 0}));
}

TEST(OccupancyGrid, WorldCellRoundTripWithRotatedOrigin) {
  MapMetadata meta;
  meta.resolution = 0.05;
  meta.origin = Pose2{-3.0, 2.0, 0.3};
  const OccupancyGrid grid(40, 30, meta);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const auto cell = grid.worldToCell(grid.cellToWorld({x, y}));
      ASSERT_TRUE(cell.has_value());
      EXPECT_EQ(*cell, (Cell{x, y}));
    }
  }
  // The lower-left corner of cell (0,0) is the origin itself; just outside is out of bounds.
  const Eigen::Vector2d outside = meta.origin.transformPoint({-0.01, 0.01});
  EXPECT_FALSE(grid.worldToCell(outside).has_value());
  EXPECT_FALSE(grid.worldToCell({std::nan(""), 0.0}).has_value());
}

TEST(OccupancyGrid, SaveThenLoadRoundTrips) {
  TempDir dir;
  MapMetadata meta;
  meta.resolution = 0.1;
  meta.origin = Pose2{0.5, -1.5, 0.0};
  OccupancyGrid grid(5, 4, meta, OccupancyGrid::kFree);
  grid.cells()(1, 2) = OccupancyGrid::kOccupied;
  grid.cells()(4, 0) = OccupancyGrid::kUnknown;
  saveMap(grid, dir / "saved.yaml");
  const OccupancyGrid back = loadMap(dir / "saved.yaml");
  ASSERT_EQ(back.width(), 5);
  ASSERT_EQ(back.height(), 4);
  EXPECT_EQ(back.cells().data(), grid.cells().data());
  EXPECT_DOUBLE_EQ(back.metadata().origin.x, 0.5);
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

/// Expects loadMap to throw an InputError whose message contains `needle`.
void expectRejected(const TempDir& dir, const std::string& yaml, const std::string& needle) {
  writeText(dir / "bad.yaml", yaml);
  try {
    loadMap(dir / "bad.yaml");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

std::string yamlWith(const std::string& key, const std::string& value) {
  std::string text;
  const std::pair<std::string, std::string> fields[] = {{"image", "m.pgm"},   {"resolution", "0.5"},
                                                        {"origin", "[0, 0, 0]"}, {"negate", "0"},
                                                        {"occupied_thresh", "0.65"}, {"free_thresh", "0.196"}};
  for (const auto& [k, v] : fields) {
    if (k == key) {
      if (!value.empty()) text += k + ": " + value + "\n";
    } else {
      text += k + ": " + v + "\n";
    }
  }
  return text;
}

TEST(OccupancyGrid, RejectsMalformedYamlNamingTheKey) {
  TempDir dir;
  writeText(dir / "m.pgm", pgm3x2());
  expectRejected(dir, yamlWith("image", ""), "missing key 'image'");
  expectRejected(dir, yamlWith("image", "absent.pgm"), "absent.pgm: file not found");
  expectRejected(dir, yamlWith("resolution", "-0.1"), "'resolution' must be positive");
  expectRejected(dir, yamlWith("resolution", "0"), "'resolution' must be positive");
  expectRejected(dir, yamlWith("resolution", "abc"), "'resolution' has an invalid value");
  expectRejected(dir, yamlWith("resolution", ".nan"), "'resolution' must be a finite number");
  expectRejected(dir, yamlWith("origin", "[0, .nan, 0]"), "'origin' must hold finite numbers");
  expectRejected(dir, yamlWith("origin", "[0, x, 0]"), "'origin' has a non-numeric entry 'x'");
  expectRejected(dir, yamlWith("origin", "[0, 0]"), "'origin' must be a list of three numbers");
  expectRejected(dir, yamlWith("free_thresh", "0.7"), "'free_thresh' must be smaller than 'occupied_thresh'");
  expectRejected(dir, yamlWith("occupied_thresh", "1.5"), "'occupied_thresh' must lie in [0, 1]");
  expectRejected(dir, yamlWith("negate", "2"), "'negate' must be 0 or 1");
  expectRejected(dir, yamlWith("negate", ""), "missing key 'negate'");
  expectRejected(dir, yamlWith("image", "m.pgm") + "mode: fancy\n", "'mode' must be trinary, scale or raw");
  expectRejected(dir, "", "empty YAML");
  expectRejected(dir, "image: [unclosed\n", "invalid YAML");
  expectRejected(dir, "- just\n- a list\n", "expected a YAML mapping");
}

TEST(OccupancyGrid, ErrorsCarryTheLineOfTheKey) {
  TempDir dir;
  writeText(dir / "m.pgm", pgm3x2());
  writeText(dir / "bad.yaml", yamlWith("resolution", "-1"));
  try {
    loadMap(dir / "bad.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.source(), (dir / "bad.yaml").string());
  }
}

TEST(OccupancyGrid, RejectsBadImages) {
  TempDir dir;
  // Truncated PGM: header promises 3x2, data has 4 bytes.
  writeText(dir / "m.pgm", pgm3x2().substr(0, pgm3x2().size() - 2));
  expectRejected(dir, yamlWith("image", "m.pgm"), "truncated PGM");
  // Absurd dimensions: must fail before allocating.
  writeText(dir / "m.pgm", "P5\n1000000 1000000\n255\n\x01\x02");
  expectRejected(dir, yamlWith("image", "m.pgm"), "larger than the supported maximum");
  writeText(dir / "m.pgm", "P5\n16000 16000\n255\n\x01\x02");
  expectRejected(dir, yamlWith("image", "m.pgm"), "truncated PGM");
  writeText(dir / "m.pgm", "P5\n3 x\n255\n");
  expectRejected(dir, yamlWith("image", "m.pgm"), "height is not a non-negative integer");
  writeText(dir / "m.pgm", "");
  expectRejected(dir, yamlWith("image", "m.pgm"), "empty image file");
  writeText(dir / "m.pgm", "hello world");
  expectRejected(dir, yamlWith("image", "m.pgm"), "unsupported image format");
  // A directory where the image should be.
  std::filesystem::create_directories(dir / "imgdir");
  expectRejected(dir, yamlWith("image", "imgdir"), "is a directory");
  // Truncated PNG.
  Image8 img;
  img.width = 64;
  img.height = 64;
  img.pixels.assign(64 * 64, 0);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<std::uint8_t>(i * 7);
  const std::string png = encodePng(img);
  writeText(dir / "t.png", png.substr(0, png.size() / 2));
  expectRejected(dir, yamlWith("image", "t.png"), "PNG");
}

TEST(OccupancyGrid, IntelMapMatchesItsImage) {
  HNAV_REQUIRE_DATA(yaml, "maps/intel.yaml");
  const OccupancyGrid grid = loadMap(yaml);
  ASSERT_EQ(grid.width(), 888);
  ASSERT_EQ(grid.height(), 848);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.05);
  // Count the pixel values of the image independently: 254 free, 0 occupied, 205 unknown.
  const Image8 image = readImage(yaml.parent_path() / "intel.pgm");
  std::size_t free = 0, occupied = 0, unknown = 0;
  for (const std::uint8_t p : image.pixels) {
    const double occupancy = (255.0 - p) / 255.0;
    if (occupancy > 0.65) ++occupied;
    else if (occupancy < 0.196) ++free;
    else ++unknown;
  }
  const auto counts = grid.counts();
  EXPECT_EQ(counts.free, free);
  EXPECT_EQ(counts.occupied, occupied);
  EXPECT_EQ(counts.unknown, unknown);
  EXPECT_EQ(counts.free + counts.occupied + counts.unknown, 888u * 848u);
  EXPECT_GT(counts.free, 100000u);
  // Pixel (x, row) of the image is cell (x, 847 - row).
  EXPECT_EQ(grid.isFree({400, 847 - 300}), image.at(400, 300) == 254);
  for (int y = 0; y < grid.height(); y += 7) {
    for (int x = 0; x < grid.width(); x += 5) {
      ASSERT_EQ(grid.worldToCell(grid.cellToWorld({x, y})), (std::optional<Cell>(Cell{x, y})));
    }
  }
}

}  // namespace
}  // namespace hnav
