// Textures: GL_LINEAR sampling on the CPU, seeded procedural patterns, texture coordinates through Assimp and
// exports, and GL renders of a textured scene against the ray caster.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>

#include "hnav/core/error.hpp"
#include "hnav/scene/generator.hpp"
#include "hnav/scene/load.hpp"
#include "hnav/scene/render.hpp"
#include "hnav/scene/synth_rgbd.hpp"
#include "render_support.hpp"
#include "test_support.hpp"

namespace hnav::scene {
namespace {

Texture twoByTwo() {
  Texture t;
  t.name = "2x2";
  t.width = t.height = 2;
  // top row: black, white; bottom row: red, blue
  t.rgb = {0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 0, 255};
  return t;
}

TEST(Texture, SamplingHitsTexelCentresAveragesBetweenThemAndWraps) {
  const Texture t = twoByTwo();
  // v points up: the top row (black, white) is at v = 0.75, the bottom row (red, blue) at v = 0.25.
  EXPECT_TRUE(sampleTexture(t, {0.25f, 0.75f}).isApprox(Eigen::Vector3f(0, 0, 0), 1e-6f));
  EXPECT_TRUE(sampleTexture(t, {0.75f, 0.75f}).isApprox(Eigen::Vector3f(1, 1, 1), 1e-6f));
  EXPECT_TRUE(sampleTexture(t, {0.25f, 0.25f}).isApprox(Eigen::Vector3f(1, 0, 0), 1e-6f));
  const Eigen::Vector3f centre = sampleTexture(t, {0.5f, 0.5f});
  EXPECT_NEAR(centre.x(), 0.5f, 1e-6f);  // (0 + 1 + 1 + 0) / 4
  EXPECT_NEAR(centre.z(), 0.5f, 1e-6f);  // (0 + 1 + 0 + 1) / 4
  // Repeat: a whole period away gives the same colour, and u = 0 lies halfway between the two columns.
  EXPECT_TRUE(sampleTexture(t, {1.25f, -0.25f}).isApprox(sampleTexture(t, {0.25f, 0.75f}), 1e-5f));
  EXPECT_TRUE(sampleTexture(t, {0.0f, 0.75f}).isApprox(Eigen::Vector3f(0.5f, 0.5f, 0.5f), 1e-6f));
}

TEST(Texture, ProceduralPatternsAreSeededAndCarryContrast) {
  for (auto pattern : {TexturePattern::kWood, TexturePattern::kTiles, TexturePattern::kPoster, TexturePattern::kBooks,
                       TexturePattern::kFabric, TexturePattern::kWallpaper}) {
    const Texture a = proceduralTexture(pattern, 5, 64);
    const Texture b = proceduralTexture(pattern, 5, 64);
    const Texture c = proceduralTexture(pattern, 6, 64);
    ASSERT_TRUE(a.isValid());
    EXPECT_EQ(a.rgb, b.rgb) << texturePatternName(pattern);
    EXPECT_NE(a.rgb, c.rgb) << texturePatternName(pattern);
    const double mean = std::accumulate(a.rgb.begin(), a.rgb.end(), 0.0) / static_cast<double>(a.rgb.size());
    double variance = 0.0;
    for (auto v : a.rgb) variance += (v - mean) * (v - mean);
    EXPECT_GT(std::sqrt(variance / static_cast<double>(a.rgb.size())), 10.0) << texturePatternName(pattern);
  }
  EXPECT_THROW(proceduralTexture(TexturePattern::kWood, 1, 8), InputError);
}

Scene closedApartment() {
  GeneratorOptions options;
  options.kind = SceneKind::kApartment;
  options.rooms = 2;
  options.closed = true;
  options.texture_size = 128;
  options.seed = 4;
  return generateScene(options);
}

CameraModel inside(int width, int height) {
  CameraModel camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.8 * width;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  const Eigen::Vector3d eye(1.0, 1.0, 0.5);
  const Eigen::Vector3d z = Eigen::Vector3d(1.0, 1.2, -0.25).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  camera.pose.linear().col(0) = x;
  camera.pose.linear().col(1) = z.cross(x);
  camera.pose.linear().col(2) = z;
  camera.pose.translation() = eye;
  return camera;
}

// Share of surface pixels away from edges whose colours differ by at most `tolerance` levels in every channel.
double agreeing(const RenderImages& a, const RenderImages& b, int tolerance) {
  std::size_t same = 0;
  std::size_t compared = 0;
  for (int v = 0; v < a.height; ++v) {
    for (int u = 0; u < a.width; ++u) {
      if (b.depthAt(u, v) <= 0.0f || testing::nearEdge(b, u, v)) continue;
      ++compared;
      const std::size_t i = 3 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(u));
      bool close = true;
      for (int k = 0; k < 3; ++k) close = close && std::abs(int{a.colour[i + k]} - int{b.colour[i + k]}) <= tolerance;
      same += close;
    }
  }
  return compared == 0 ? 0.0 : static_cast<double>(same) / static_cast<double>(compared);
}

TEST(Texture, GeneratedClosedApartmentIsTexturedEverywhereItMatters) {
  const Scene scene = closedApartment();
  EXPECT_GE(scene.textures.size(), 5u);  // wood ×2, tiles, posters / books, the rug
  for (const Mesh& mesh : scene.meshes) EXPECT_EQ(mesh.uvs.size(), mesh.positions.size()) << mesh.name;
  const PosedGeometry geometry = poseScene(scene, ArticulationState::uniform(scene));
  ASSERT_EQ(geometry.uvs.size(), geometry.positions.size());
  const RayCaster caster(geometry);
  const RenderImages image = caster.render(inside(160, 120), RenderSelection{true, true, false, false});
  // A textured view has many distinct colours; the same view untextured has a handful.
  std::set<int> colours;
  for (std::size_t i = 0; i + 2 < image.colour.size(); i += 3) {
    colours.insert(image.colour[i] << 16 | image.colour[i + 1] << 8 | image.colour[i + 2]);
  }
  EXPECT_GT(colours.size(), 500u);
}

TEST(Texture, GlMatchesTheRayCasterOnATexturedScene) {
  HNAV_REQUIRE_GL(context);
  const Scene scene = closedApartment();
  const PosedGeometry geometry = poseScene(scene, ArticulationState::uniform(scene));
  GlRenderer gl(*context);
  gl.setGeometry(geometry);
  const RayCaster caster(geometry);
  const CameraModel camera = inside(320, 240);
  const RenderSelection what{true, true, false, false};
  const RenderImages a = gl.render(camera, what);
  const RenderImages b = caster.render(camera, what);
  // Bilinear weights in GL have finite precision (8 fractional bits at least), so allow a few levels.
  EXPECT_GE(agreeing(a, b, 3), 0.98);
  EXPECT_GE(agreeing(a, b, 12), 0.995);
}

class TexturedExport : public ::testing::TestWithParam<const char*> {};

TEST_P(TexturedExport, KeepsTextureCoordinatesAndImages) {
  hnav::testing::TempDir dir;
  const Scene scene = closedApartment();
  const auto file = dir.path() / (std::string("apartment") + GetParam());
  exportScene(scene, file);
  const Scene back = loadScene(file);
  EXPECT_EQ(back.textures.size(), scene.textures.size());
  EXPECT_TRUE(back.texture_notes.empty());
  const CameraModel camera = inside(120, 90);
  const RenderSelection what{true, true, false, false};
  const RenderImages a = RayCaster(poseScene(scene, ArticulationState::uniform(scene))).render(camera, what);
  const RenderImages b = RayCaster(poseScene(back, ArticulationState::uniform(back))).render(camera, what);
  EXPECT_GE(agreeing(a, b, 2), 0.99);
}

INSTANTIATE_TEST_SUITE_P(Formats, TexturedExport, ::testing::Values(".glb", ".dae"),
                         [](const ::testing::TestParamInfo<const char*>& param) { return std::string(param.param + 1); });

TEST(SynthRgbd, RepeatedWalksCloseTheLoopAndRoundTheirCorners) {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto laps = repeatWalk(square, 2);
  ASSERT_EQ(laps.size(), 9u);  // closed (5 points), then 4 more
  EXPECT_TRUE(laps.back().isApprox(square.front()));
  EXPECT_TRUE(laps[4].isApprox(square.front()));
  EXPECT_EQ(repeatWalk(square, 1).size(), square.size());  // one lap: the walk as given
  EXPECT_THROW(repeatWalk(square, 0), InputError);
  GaitOptions gait;
  gait.speed = 0.5;
  const auto poses = walkTrajectory(laps, gait, 20.0);
  // The heading never jumps: at 0.5 m/s, 20 Hz and a 0.3 m corner radius it turns < 10° per frame.
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const Eigen::Vector3d a = poses[k - 1].pose.linear().col(2);
    const Eigen::Vector3d b = poses[k].pose.linear().col(2);
    ASSERT_LT(std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / M_PI, 10.0) << "frame " << k;
  }
  // The second lap passes the first lap's places again.
  const std::size_t half = poses.size() / 2;
  EXPECT_LT((poses[half + 10].pose.translation() - poses[10].pose.translation()).head<2>().norm(), 0.1);
}

}  // namespace
}  // namespace hnav::scene
