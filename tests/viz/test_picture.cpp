// Map pictures: cell colours, row flip, scaling, world-to-pixel mapping, overlays and atomic PNG output, checked on
// the decoded pixels.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/viz/picture.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using Rgb = std::array<int, 3>;

Image8 decode(const std::string& png) {
  Image8 image = decodePng(png, "picture");
  EXPECT_GE(image.channels, 3);
  return image;
}

Rgb rgb(const Image8& image, int x, int y) { return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)}; }
Rgb rgb(const Image8& image, const Eigen::Vector2d& pixel) {
  return rgb(image, static_cast<int>(std::floor(pixel.x())), static_cast<int>(std::floor(pixel.y())));
}
Rgb toRgb(const Color& c) {
  return {static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
          static_cast<int>(std::lround(c.b * 255))};
}
::testing::AssertionResult near(const Rgb& actual, const Rgb& expected, int tolerance = 8) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(actual[static_cast<std::size_t>(k)] - expected[static_cast<std::size_t>(k)]) > tolerance) {
      return ::testing::AssertionFailure() << "pixel (" << actual[0] << ", " << actual[1] << ", " << actual[2]
                                           << ") expected (" << expected[0] << ", " << expected[1] << ", "
                                           << expected[2] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}
int brightPixels(const Image8& image, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += rgb(image, x, y)[1] > 200 ? 1 : 0;
  }
  return n;
}

const Rgb kWhiteRgb{255, 255, 255}, kBlackRgb{0, 0, 0}, kGreyRgb{205, 205, 205};

OccupancyGrid makeGrid(int w, int h, std::int8_t value, double resolution = 0.1, Pose2 origin = {}) {
  MapMetadata meta;
  meta.resolution = resolution;
  meta.origin = origin;
  return OccupancyGrid(w, h, meta, value);
}

TEST(PictureMap, FreeOccupiedUnknownColoursAndRowFlip) {
  OccupancyGrid grid = makeGrid(4, 3, OccupancyGrid::kFree, 0.5, Pose2{1.0, 2.0, 0.0});
  grid.cells()(0, 2) = OccupancyGrid::kOccupied;  // top-left of the map
  grid.cells()(1, 2) = OccupancyGrid::kUnknown;
  grid.cells()(3, 0) = OccupancyGrid::kOccupied;  // bottom-right
  MapPicture picture(grid);
  ASSERT_EQ(picture.widthPx(), 4);
  ASSERT_EQ(picture.heightPx(), 3);
  const Image8 image = decode(picture.encodePng());
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 3);
  EXPECT_TRUE(near(rgb(image, 0, 0), kBlackRgb, 0));  // image row 0 is the highest map row
  EXPECT_TRUE(near(rgb(image, 1, 0), kGreyRgb, 0));
  EXPECT_TRUE(near(rgb(image, 2, 0), kWhiteRgb, 0));
  EXPECT_TRUE(near(rgb(image, 3, 2), kBlackRgb, 0));  // map row 0 is the last image row
  EXPECT_TRUE(near(rgb(image, 0, 2), kWhiteRgb, 0));
  EXPECT_TRUE(near(rgb(image, 3, 0), kWhiteRgb, 0));
}

TEST(PictureMap, GradedValuesAreShadesBetweenWhiteAndBlack) {
  OccupancyGrid grid = makeGrid(2, 1, 25);
  grid.cells()(1, 0) = 75;
  const Image8 image = decode(MapPicture(grid).encodePng());
  EXPECT_TRUE(near(rgb(image, 0, 0), {191, 191, 191}, 2));
  EXPECT_TRUE(near(rgb(image, 1, 0), {64, 64, 64}, 2));
}

TEST(PictureMap, UpscaleRepeatsCellsAndDownscaleAverages) {
  OccupancyGrid grid = makeGrid(3, 2, OccupancyGrid::kFree);
  grid.cells()(0, 1) = OccupancyGrid::kOccupied;
  MapPicture big(grid, 4.0);
  ASSERT_EQ(big.widthPx(), 12);
  ASSERT_EQ(big.heightPx(), 8);
  const Image8 up = decode(big.encodePng());
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_TRUE(near(rgb(up, x, y), kBlackRgb, 0)) << x << "," << y;
  }
  EXPECT_TRUE(near(rgb(up, 4, 0), kWhiteRgb, 0));
  EXPECT_TRUE(near(rgb(up, 0, 4), kWhiteRgb, 0));

  OccupancyGrid wide = makeGrid(10, 6, OccupancyGrid::kOccupied);
  for (int x = 5; x < 10; ++x) {
    for (int y = 0; y < 6; ++y) wide.cells()(x, y) = OccupancyGrid::kFree;
  }
  MapPicture small(wide, 0.5);
  ASSERT_EQ(small.widthPx(), 5);
  ASSERT_EQ(small.heightPx(), 3);
  const Image8 down = decode(small.encodePng());
  EXPECT_LT(rgb(down, 0, 1)[0], 40);   // left half occupied
  EXPECT_GT(rgb(down, 4, 1)[0], 215);  // right half free
  EXPECT_EQ(MapPicture(wide, 0.3).widthPx(), 3);  // ceil(10 · 0.3)
}

TEST(PictureMap, RejectsBadScale) {
  const OccupancyGrid grid = makeGrid(3, 3, OccupancyGrid::kFree);
  EXPECT_THROW(MapPicture(grid, 0.0), hnav::InputError);
  EXPECT_THROW(MapPicture(grid, -1.0), hnav::InputError);
  EXPECT_THROW(MapPicture(grid, std::numeric_limits<double>::quiet_NaN()), hnav::InputError);
  EXPECT_THROW(MapPicture(makeGrid(5000, 5000, 0), 8.0), hnav::InputError);  // 40000 px sides
}

TEST(PictureMap, EmptyGridGivesOneGreyPixel) {
  MapPicture picture(makeGrid(0, 0, OccupancyGrid::kFree));
  picture.drawMask(GridMask(0, 0), colors::kGreen);
  const Image8 image = decode(picture.encodePng());
  ASSERT_EQ(image.width, 1);
  ASSERT_EQ(image.height, 1);
  EXPECT_TRUE(near(rgb(image, 0, 0), kGreyRgb, 0));
}

TEST(PictureMap, WorldToPixelFollowsCellToWorld) {
  for (const double yaw : {0.0, 0.3}) {
    const OccupancyGrid grid = makeGrid(20, 10, OccupancyGrid::kFree, 0.05, Pose2{-3.0, 4.0, yaw});
    const double ppc = 3.0;
    MapPicture picture(grid, ppc);
    EXPECT_NEAR(picture.pixelsPerMetre(), ppc / 0.05, 1e-9);
    for (const Cell c : {Cell{0, 0}, Cell{19, 0}, Cell{7, 9}, Cell{19, 9}}) {
      const Eigen::Vector2d px = picture.worldToPixel(grid.cellToWorld(c));
      EXPECT_NEAR(px.x(), (c.x + 0.5) * ppc, 1e-9);
      EXPECT_NEAR(px.y(), (grid.height() - c.y - 0.5) * ppc, 1e-9);
      EXPECT_TRUE(picture.pixelToWorld(px).isApprox(grid.cellToWorld(c), 1e-12));
    }
  }
}

TEST(PicturePath, ColoursThePixelsUnderIt) {
  const OccupancyGrid grid = makeGrid(40, 20, OccupancyGrid::kFree, 0.1);
  MapPicture picture(grid, 2.0);  // 20 px per metre
  const std::vector<Eigen::Vector2d> path{{0.5, 1.0}, {3.5, 1.0}};
  picture.drawPath(path, colors::kRed, 3.0);
  const Image8 image = decode(picture.encodePng());
  for (const double x : {0.6, 1.3, 2.0, 3.4}) {
    EXPECT_TRUE(near(rgb(image, picture.worldToPixel({x, 1.0})), toRgb(colors::kRed), 12)) << "x = " << x;
  }
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({2.0, 1.4})), kWhiteRgb, 0));  // 8 px beside the line
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({3.8, 1.0})), kWhiteRgb, 0));  // 6 px past the end
}

TEST(PicturePath, ClosedTourOnBlankPictureDrawsClosingEdgeAndPoints) {
  const std::vector<Eigen::Vector2d> tour{{0, 0}, {100, 0}, {100, 50}, {0, 50}};
  MapPicture picture = MapPicture::blank(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(100, 50)), 220, 10);
  ASSERT_EQ(picture.widthPx(), 220);
  ASSERT_EQ(picture.heightPx(), 120);
  EXPECT_FALSE(picture.hasGrid());
  EXPECT_TRUE(picture.worldToPixel({0, 50}).isApprox(Eigen::Vector2d(10, 10)));
  EXPECT_TRUE(picture.worldToPixel({100, 0}).isApprox(Eigen::Vector2d(210, 110)));
  picture.drawPath(tour, colors::kBlue, 3.0, /*closed=*/true);
  picture.drawPoints(tour, colors::kVermillion, 5.0);
  const Image8 image = decode(picture.encodePng());
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({0, 25})), toRgb(colors::kBlue), 12));  // closing edge
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({50, 0})), toRgb(colors::kBlue), 12));
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({100, 50})), toRgb(colors::kVermillion), 12));
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({50, 25})), kWhiteRgb, 0));  // inside stays empty
  MapPicture open = MapPicture::blank(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(100, 50)), 220, 10);
  open.drawPath(tour, colors::kBlue, 3.0, /*closed=*/false);
  EXPECT_TRUE(near(rgb(decode(open.encodePng()), open.worldToPixel({0, 25})), kWhiteRgb, 0));
}

TEST(PicturePath, FittedHandlesDegenerateAndNonFinitePoints) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector2d> one{{5.0, 5.0}, {nan, 1.0}};
  MapPicture picture = MapPicture::fitted(one, 100, 10);
  EXPECT_GT(picture.widthPx(), 20);
  EXPECT_GT(picture.heightPx(), 20);
  picture.drawPoints(one, colors::kGreen, 4.0);
  picture.drawPath(one, colors::kBlue);
  const Image8 image = decode(picture.encodePng());
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({5.0, 5.0})), toRgb(colors::kGreen), 12));
  EXPECT_THROW(MapPicture::blank(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 30, 20),
               std::logic_error);
}

TEST(PictureGraph, DrawsEdgesAndNodesAndRejectsBadIndices) {
  MapPicture picture = MapPicture::blank(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10)), 120, 10);
  const std::vector<Eigen::Vector2d> nodes{{0, 0}, {10, 0}, {10, 10}};
  const std::vector<std::pair<int, int>> edges{{0, 1}, {1, 2}};
  picture.drawGraph(nodes, edges, colors::kVermillion, colors::kBlue, 4.0, 2.0);
  const Image8 image = decode(picture.encodePng());
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({5, 0})), toRgb(colors::kBlue), 16));
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({10, 5})), toRgb(colors::kBlue), 16));
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({5, 5})), kWhiteRgb, 0));  // no edge 0–2
  EXPECT_TRUE(near(rgb(image, picture.worldToPixel({10, 10})), toRgb(colors::kVermillion), 12));
  const std::vector<std::pair<int, int>> bad{{0, 3}};
  EXPECT_THROW(picture.drawGraph(nodes, bad, colors::kBlack, colors::kBlack), std::logic_error);
}

TEST(PictureLayers, MaskAndHeatmapPaintCells) {
  OccupancyGrid grid = makeGrid(4, 2, OccupancyGrid::kFree);
  grid.cells()(3, 1) = OccupancyGrid::kOccupied;
  MapPicture picture(grid);
  GridMask mask(4, 2, 0);
  mask(0, 0) = 1;
  picture.drawMask(mask, colors::kGreen);
  Image8 image = decode(picture.encodePng());
  EXPECT_TRUE(near(rgb(image, 0, 1), toRgb(colors::kGreen), 1));  // cell (0, 0) is the bottom-left pixel
  EXPECT_TRUE(near(rgb(image, 0, 0), kWhiteRgb, 0));

  Grid2D<float> field(4, 2, std::numeric_limits<float>::quiet_NaN());
  field(1, 0) = 0.0F;
  field(2, 0) = 10.0F;
  field(3, 1) = 5.0F;  // occupied cell: stays black
  picture.drawHeatmap(field, 0.0, 10.0);
  image = decode(picture.encodePng());
  EXPECT_TRUE(near(rgb(image, 1, 1), toRgb(viridis(0.0)), 1));
  EXPECT_TRUE(near(rgb(image, 2, 1), toRgb(viridis(1.0)), 1));
  EXPECT_TRUE(near(rgb(image, 0, 1), toRgb(colors::kGreen), 1));  // NaN leaves what was there
  EXPECT_TRUE(near(rgb(image, 3, 0), kBlackRgb, 0));

  EXPECT_THROW(picture.drawMask(GridMask(3, 2, 0), colors::kGreen), std::logic_error);
  EXPECT_THROW(picture.drawHeatmap(field, 1.0, 1.0), std::logic_error);
  MapPicture blank = MapPicture::blank(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)));
  EXPECT_THROW(blank.drawMask(mask, colors::kGreen), std::logic_error);
}

TEST(PictureText, LabelHasHaloLegendAndScaleBarAreReadableOnBlack) {
  const OccupancyGrid grid = makeGrid(200, 120, OccupancyGrid::kOccupied, 0.05);
  MapPicture picture(grid);
  const Image8 before = decode(picture.encodePng());
  ASSERT_EQ(brightPixels(before, 0, 0, 200, 120), 0);

  picture.drawLabel(grid.cellToWorld({100, 60}), "Room", colors::kBlack, 14.0, LabelAnchor::kCenter);
  const std::vector<LegendEntry> legend{{"path", colors::kVermillion, LegendEntry::Kind::kLine},
                                        {"goal", colors::kGreen, LegendEntry::Kind::kPoint}};
  picture.drawLegend(legend, Corner::kTopRight);
  picture.drawScaleBar(Corner::kBottomLeft);
  const Image8 image = decode(picture.encodePng());
  EXPECT_GT(brightPixels(image, 80, 45, 120, 75), 40);  // halo around the black text
  EXPECT_TRUE(near(rgb(image, 200 - 14, 14), kWhiteRgb, 30));  // legend box
  EXPECT_GT(brightPixels(image, 0, 60, 70, 120), 200);        // scale bar box
  EXPECT_EQ(brightPixels(image, 0, 0, 60, 40), 0);            // top-left untouched
}

TEST(PictureText, NiceScaleLengthIsOneTwoFive) {
  EXPECT_DOUBLE_EQ(niceScaleLength(3.7), 2.0);
  EXPECT_DOUBLE_EQ(niceScaleLength(10.0), 10.0);
  EXPECT_DOUBLE_EQ(niceScaleLength(0.07), 0.05);
  EXPECT_DOUBLE_EQ(niceScaleLength(999.0), 500.0);
  EXPECT_DOUBLE_EQ(niceScaleLength(0.0), 0.0);
  EXPECT_DOUBLE_EQ(niceScaleLength(std::numeric_limits<double>::infinity()), 0.0);
}

TEST(PicturePng, HasSignatureAndSaveIsAtomic) {
  const OccupancyGrid grid = makeGrid(30, 20, OccupancyGrid::kUnknown);
  MapPicture picture(grid, 1.5);
  const std::string png = picture.encodePng();
  ASSERT_GE(png.size(), 8U);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const Image8 image = decode(png);
  EXPECT_EQ(image.width, 45);
  EXPECT_EQ(image.height, 30);

  testing::TempDir dir;
  const auto path = dir / "sub/map.png";
  picture.savePng(path);
  EXPECT_EQ(readFile(path), png);
  picture.drawPoints(std::vector<Eigen::Vector2d>{grid.cellToWorld({5, 5})}, colors::kBlue, 3.0);
  picture.savePng(path);  // overwrite
  EXPECT_NE(readFile(path), png);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path.parent_path())) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST(PicturePng, MovedPictureStillRenders) {
  MapPicture a(makeGrid(5, 5, OccupancyGrid::kFree));
  MapPicture b = std::move(a);
  b.drawPose(Pose2{0.25, 0.25, 1.0}, colors::kBlue, 4.0);
  EXPECT_EQ(decode(b.encodePng()).width, 5);
}

}  // namespace
}  // namespace hnav
