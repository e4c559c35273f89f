// The pictures of `hnav map render|path|generate`: sizes follow the scale, the clearance maximum is the field's,
// the inflation band and the path change the pixels they should.

#include <gtest/gtest.h>

#include <cmath>

#include "hnav/core/floor_plan.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/viz/map_pictures.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

Image8 readPng(const std::filesystem::path& path) { return decodePng(readFile(path), path.string()); }

// Pixels that differ between two pictures of the same size.
int differing(const Image8& a, const Image8& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

TEST(MapPictures, ScaleSizesAndWhatEachPictureShows) {
  FloorPlanOptions o;
  o.width_m = 12.0;
  o.height_m = 8.0;
  o.resolution = 0.1;
  const FloorPlan plan = generateFloorPlan(o);
  testing::TempDir dir;
  MapPathOptions thin, wide;
  thin.robot_radius_m = 0.0;
  wide.robot_radius_m = 0.4;
  const MapPathPlanner none(plan.map, thin), inflated(plan.map, wide);
  saveInflationPicture(plan.map, none, 1.0, dir / "none.png");
  saveInflationPicture(plan.map, inflated, 1.0, dir / "inflated.png");
  saveInflationPicture(plan.map, inflated, 2.0, dir / "inflated2.png");
  const Image8 a = readPng(dir / "none.png"), b = readPng(dir / "inflated.png"), c = readPng(dir / "inflated2.png");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_NEAR(c.width, 2 * b.width, 2);
  EXPECT_NEAR(c.height, 2 * b.height, 2);
  EXPECT_GT(differing(a, b), 500);  // the band along every wall is shaded
  // The clearance maximum is the largest finite value of the field.
  const float vmax = saveClearancePicture(plan.map, inflated, 1.0, dir / "clearance.png");
  float expected = 0.0f;
  for (const float v : inflated.clearance().data()) {
    if (std::isfinite(v)) expected = std::max(expected, v);
  }
  EXPECT_EQ(vmax, expected);
  EXPECT_GT(vmax, 0.5f);
  EXPECT_LT(vmax, static_cast<float>(o.height_m));
  EXPECT_EQ(readPng(dir / "clearance.png").width, b.width);
  // The path picture draws at 4 pixels per cell for small maps; a path changes it.
  savePathPicture(plan.map, {}, dir / "empty.png");
  const Eigen::Vector2d p = plan.rooms.front().center(), q = plan.rooms.back().center();
  savePathPicture(plan.map, {p, q}, dir / "path.png");
  const Image8 empty = readPng(dir / "empty.png"), path = readPng(dir / "path.png");
  EXPECT_NEAR(path.width, 4 * a.width, 4);
  EXPECT_GT(differing(empty, path), 100);
  saveFloorPlanPicture(plan, dir / "plan.png");
  EXPECT_NEAR(readPng(dir / "plan.png").width, c.width, 2);  // 2 pixels per cell
}

}  // namespace
}  // namespace hnav
