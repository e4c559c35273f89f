// Algorithm 6.4: texel grids of the regions of interest, GL information gain against the Embree reference.

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/nbv/information_gain.hpp"
#include "hnav/nbv/panorama.hpp"
#include "hnav/scene/generator.hpp"
#include "nbv_support.hpp"
#include "render_support.hpp"
#include "test_support.hpp"

namespace hnav::nbv {
namespace {

using testing::lookAt;

// Texels seen in one set but not the other, summed over regions.
std::size_t symmetricDifference(const std::vector<std::vector<std::uint8_t>>& a,
                                const std::vector<std::vector<std::uint8_t>>& b) {
  std::size_t n = 0;
  for (std::size_t r = 0; r < a.size(); ++r) {
    for (std::size_t i = 0; i < a[r].size(); ++i) n += a[r][i] != b[r][i];
  }
  return n;
}

std::size_t count(const std::vector<std::vector<std::uint8_t>>& a) {
  std::size_t n = 0;
  for (const auto& layer : a) n += static_cast<std::size_t>(std::count(layer.begin(), layer.end(), 1));
  return n;
}

TEST(TexelGrid, CupboardTargetUsesItsUvMapAndCountsTexelCentresInsideIt) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  const scene::Scene scene = scene::loadScene(path);
  const scene::PosedGeometry geometry = scene::poseScene(scene, scene::ArticulationState::uniform(scene, 0.0));
  TexelGridOptions options;
  options.size = 256;
  const RoiTexels roi = buildRoiTexels(scene, geometry, options);
  ASSERT_EQ(roi.grids.size(), 1u);
  const TexelGrid& grid = roi.grids[0];
  EXPECT_EQ(grid.name, "target");
  EXPECT_FALSE(grid.generated_uvs);
  EXPECT_EQ(grid.size, 256);
  // The box's 12 triangles; texel centres inside their UV images ≈ UV area × 256² (± one texel row per edge).
  double uv_area = 0.0;
  std::size_t triangles = 0;
  for (std::size_t t = 0; t < roi.triangle_roi.size(); ++t) {
    if (roi.triangle_roi[t] != 0) continue;
    ++triangles;
    const auto& uv = roi.triangle_uv[t];
    uv_area += 0.5 * std::abs((uv[1] - uv[0]).x() * (uv[2] - uv[0]).y() - (uv[1] - uv[0]).y() * (uv[2] - uv[0]).x());
  }
  EXPECT_EQ(triangles, 12u);
  const double expected = uv_area * 256.0 * 256.0;
  EXPECT_NEAR(static_cast<double>(grid.texel_count), expected, 0.03 * expected);
  EXPECT_EQ(roi.texelCount(), grid.texel_count);
  // From the texel size: the box's 1.16 m² over its UV area at 5 mm texels.
  const RoiTexels fine = buildRoiTexels(scene, geometry, {});
  EXPECT_GT(fine.grids[0].size, 150);
  EXPECT_LT(fine.grids[0].size, 400);
  TexelGridOptions bad;
  bad.texel_size = -1.0;
  EXPECT_THROW(buildRoiTexels(scene, geometry, bad), InputError);
  bad = {};
  bad.size = 5000;
  EXPECT_THROW(buildRoiTexels(scene, geometry, bad), InputError);
}

TEST(TexelGrid, RegionWithoutUvsGetsAnAtlasCellPerTriangle) {
  scene::Scene scene;
  scene.nodes.push_back(scene::Node{"root", -1, {1}, Eigen::Affine3d::Identity(), {}, 0});
  scene.nodes.push_back(scene::Node{"roi_wall", 0, {}, Eigen::Affine3d::Identity(), {0}, 0});
  scene::Mesh quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
  quad.normals.assign(4, Eigen::Vector3f(0, -1, 0));
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  scene.meshes.push_back(quad);
  scene.classify();
  const scene::PosedGeometry geometry = scene::poseScene(scene, scene::ArticulationState::uniform(scene));
  TexelGridOptions options;
  options.size = 64;
  const RoiTexels roi = buildRoiTexels(scene, geometry, options);
  ASSERT_EQ(roi.grids.size(), 1u);
  EXPECT_TRUE(roi.grids[0].generated_uvs);
  // Two triangles, each the lower half of a 32 × 32 cell less a 5 % margin: ≈ 2 × 0.5 × (0.9 × 32)² texels,
  // ± half a texel along every edge (2 × 28.8 × (2 + √2) / 2 ≈ 100).
  EXPECT_NEAR(static_cast<double>(roi.grids[0].texel_count), 2 * 0.5 * 28.8 * 28.8, 100.0);
  TexelObservations none = TexelObservations::none(roi);
  EXPECT_EQ(none.observedCount(roi), 0u);
  none.observed[0].assign(none.observed[0].size(), 1);
  EXPECT_DOUBLE_EQ(none.coverage(roi), 1.0);  // texels outside the region never count
}

class InformationGain : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto path = findDataFile("scenes/cupboard.dae");
    if (!path) GTEST_SKIP() << "skipped: scenes/cupboard.dae not found";
    scene_ = scene::loadScene(*path);
  }
  scene::Scene scene_;
};

// The door open: cameras in front of the cupboard see into it; GL and the ray-cast reference mark the same texels
// but for pixels whose centre lies within float rounding of a texel border or silhouette.
TEST_F(InformationGain, GlMarksTheTexelsTheRayCasterSees) {
  HNAV_REQUIRE_GL(context);
  const scene::PosedGeometry geometry = scene::poseScene(scene_, scene::ArticulationState::uniform(scene_, 1.0));
  TexelGridOptions options;
  options.size = 256;
  const RoiTexels roi = buildRoiTexels(scene_, geometry, options);
  const CpuInformationGain cpu(scene_, geometry, roi);
  GlInformationGain gl(*context, scene_, geometry, roi);
  TexelObservations cpu_state = TexelObservations::none(roi);
  const std::vector<scene::CameraModel> cameras = {
      lookAt({0.0, -0.9, 0.25}, {0.0, 0.0, 0.1}, 320, 240), lookAt({0.4, -0.7, 0.5}, {0.0, 0.0, 0.1}, 320, 240),
      scene::sceneCamera(scene_, scene_.findCamera("NBVcam"), scene::ArticulationState::uniform(scene_, 1.0), 320)};
  std::size_t total = 0;
  for (const auto& camera : cameras) {
    const auto seen = cpu.seenTexels(camera);
    const TexelObservations before = gl.observations();
    const std::size_t estimate = gl.gain(camera, false);
    const std::size_t gl_gain = gl.gain(camera, true);
    EXPECT_EQ(estimate, gl_gain) << "an uncommitted evaluation must not change the state";
    const std::size_t cpu_gain = cpu.gain(camera, cpu_state, true);
    total += cpu_gain;
    // GL's newly observed texels, as the difference of the read-back states.
    const TexelObservations after = gl.observations();
    std::vector<std::vector<std::uint8_t>> gl_new(after.observed.size());
    for (std::size_t r = 0; r < after.observed.size(); ++r) {
      gl_new[r].resize(after.observed[r].size());
      for (std::size_t i = 0; i < gl_new[r].size(); ++i) gl_new[r][i] = after.observed[r][i] && !before.observed[r][i];
    }
    EXPECT_EQ(count(gl_new), gl_gain) << "the atomic counter counts exactly the texels marked";
    // Stated bound: GL and the reference agree on all but 1 % (+ 5 texels) of the texels either marks.
    const double bound = 0.01 * static_cast<double>(std::max(gl_gain, cpu_gain)) + 5.0;
    EXPECT_LE(static_cast<double>(std::max(gl_gain, cpu_gain) - std::min(gl_gain, cpu_gain)), bound);
    std::vector<std::vector<std::uint8_t>> cpu_new = seen;
    for (std::size_t r = 0; r < cpu_new.size(); ++r) {
      for (std::size_t i = 0; i < cpu_new[r].size(); ++i) cpu_new[r][i] = seen[r][i] && !before.observed[r][i];
    }
    EXPECT_LE(static_cast<double>(symmetricDifference(gl_new, cpu_new)), 2.0 * bound);
    // Seen again: nothing new.
    EXPECT_EQ(gl.gain(camera, false), 0u);
    EXPECT_EQ(cpu.gain(camera, cpu_state, false), 0u);
  }
  EXPECT_GT(total, roi.texelCount() / 20) << "the cameras see a good part of the target";
  EXPECT_NEAR(gl.observations().coverage(roi), cpu_state.coverage(roi), 0.01);
}

// A batch of views drawn back to back with one read-back: each view's gain as if evaluated alone; committed,
// each view counts only what the earlier ones left.
TEST_F(InformationGain, BatchedViewsEqualSingleEvaluations) {
  HNAV_REQUIRE_GL(context);
  const scene::PosedGeometry geometry = scene::poseScene(scene_, scene::ArticulationState::uniform(scene_, 1.0));
  TexelGridOptions options;
  options.size = 128;
  const RoiTexels roi = buildRoiTexels(scene_, geometry, options);
  GlInformationGain gl(*context, scene_, geometry, roi);
  const std::vector<scene::CameraModel> views = {lookAt({0.0, -0.9, 0.25}, {0.0, 0.0, 0.1}, 160, 120),
                                                 lookAt({0.3, -0.8, 0.3}, {0.2, 0.0, 0.1}, 160, 120),
                                                 lookAt({-0.3, -0.8, 0.3}, {-0.2, 0.0, 0.1}, 160, 120)};
  const std::vector<std::size_t> batch = gl.gains(views);
  ASSERT_EQ(batch.size(), views.size());
  for (std::size_t k = 0; k < views.size(); ++k) EXPECT_EQ(batch[k], gl.gain(views[k], false)) << k;
  const std::vector<std::size_t> committed = gl.gains(views, true);
  EXPECT_EQ(committed[0], batch[0]);
  EXPECT_LE(committed[1], batch[1]);  // the views overlap: later ones gain less
  EXPECT_LT(committed[1] + committed[2], batch[1] + batch[2]);
  EXPECT_EQ(gl.observations().observedCount(roi), committed[0] + committed[1] + committed[2]);
  EXPECT_TRUE(gl.gains({}).empty());
}

// The sliding door covers a third of the front: closed, it hides the target from a camera right in front of it.
TEST_F(InformationGain, ClosedDoorHidesTheTargetAndUploadedObservationsCount) {
  HNAV_REQUIRE_GL(context);
  const scene::PosedGeometry closed = scene::poseScene(scene_, scene::ArticulationState::uniform(scene_, 0.0));
  TexelGridOptions options;
  options.size = 128;
  const RoiTexels roi = buildRoiTexels(scene_, closed, options);
  GlInformationGain gl(*context, scene_, closed, roi);
  const CpuInformationGain cpu(scene_, closed, roi);
  const Eigen::Vector3d door = scene::nodeWorldTransforms(scene_, scene::ArticulationState::uniform(scene_, 0.0))
                                   [static_cast<std::size_t>(scene_.findNode("door"))].translation();
  const scene::CameraModel front = lookAt({door.x(), -0.35, 0.12}, {door.x(), 0.0, 0.1}, 320, 240);
  TexelObservations state = TexelObservations::none(roi);
  EXPECT_EQ(gl.gain(front, false), 0u);
  EXPECT_EQ(cpu.gain(front, state, false), 0u);
  // Opened: the view gains; with every texel uploaded as observed it gains nothing.
  const scene::PosedGeometry open = scene::poseScene(scene_, scene::ArticulationState::uniform(scene_, 1.0));
  const RoiTexels roi_open = buildRoiTexels(scene_, open, options);
  gl.setGeometry(scene_, open, roi_open);
  EXPECT_GT(gl.gain(front, false), 100u);
  TexelObservations all = TexelObservations::none(roi_open);
  for (auto& layer : all.observed) layer.assign(layer.size(), 1);
  gl.setObservations(all);
  EXPECT_EQ(gl.gain(front, false), 0u);
  EXPECT_DOUBLE_EQ(gl.observations().coverage(roi_open), 1.0);
  EXPECT_THROW(gl.gain(scene::CameraModel{.width = 0}, false), InputError);
}

// A generated kitchen (every door and drawer open): several regions, so several layers of the texel array with
// grids of their own sizes; GL and the reference agree on each.
TEST(InformationGainKitchen, EveryRegionLayerMatchesTheReference) {
  HNAV_REQUIRE_GL(context);
  scene::GeneratorOptions generator;
  generator.seed = 7;
  generator.texture_size = 32;
  const scene::Scene scene = scene::generateScene(generator);
  const scene::ArticulationState open = scene::ArticulationState::uniform(scene, 1.0);
  const scene::PosedGeometry geometry = scene::poseScene(scene, open);
  TexelGridOptions grid;
  grid.texel_size = 0.01;
  const RoiTexels roi = buildRoiTexels(scene, geometry, grid);
  ASSERT_GE(roi.grids.size(), 3u);
  GlInformationGain gl(*context, scene, geometry, roi);
  const CpuInformationGain cpu(scene, geometry, roi);
  TexelObservations state = TexelObservations::none(roi);
  const scene::CameraModel camera = scene::sceneCamera(scene, scene.findCamera("Camera"), open, 320);
  const std::size_t gl_gain = gl.gain(camera, true);
  const std::size_t cpu_gain = cpu.gain(camera, state, true);
  EXPECT_GT(cpu_gain, 0u);
  EXPECT_LE(static_cast<double>(std::max(gl_gain, cpu_gain) - std::min(gl_gain, cpu_gain)),
            0.01 * static_cast<double>(cpu_gain) + 5.0);
  const TexelObservations observed = gl.observations();
  std::size_t regions_seen = 0;
  for (std::size_t r = 0; r < roi.grids.size(); ++r) {
    std::size_t gl_count = 0;
    std::size_t cpu_count = 0;
    for (std::size_t i = 0; i < state.observed[r].size(); ++i) {
      gl_count += observed.observed[r][i];
      cpu_count += state.observed[r][i];
    }
    regions_seen += cpu_count > 0;
    EXPECT_LE(static_cast<double>(std::max(gl_count, cpu_count) - std::min(gl_count, cpu_count)),
              0.01 * static_cast<double>(cpu_count) + 5.0) << roi.grids[r].name;
  }
  EXPECT_GE(regions_seen, 2u) << "the overview camera looks into several open cupboards";
  // The panorama labels those regions' texels as observed now.
  PanoramaOptions options;
  options.face_size = 256;
  options.width = 512;
  GlPanorama panorama(*context, scene, geometry, roi, options);
  panorama.render(camera.pose.translation(), gl);
  const Panorama gl_image = panorama.read();
  const Panorama cpu_image = CpuPanorama(scene, geometry, roi, options).render(camera.pose.translation(), state);
  std::size_t mismatched = 0;
  std::size_t observed_pixels = 0;
  for (std::size_t i = 0; i < gl_image.label.size(); ++i) {
    mismatched += gl_image.label[i] != cpu_image.label[i];
    observed_pixels += cpu_image.label[i] == static_cast<std::uint8_t>(PanoramaLabel::kObserved);
  }
  EXPECT_GT(observed_pixels, 0u);
  EXPECT_LE(mismatched, gl_image.label.size() / 100);
}

}  // namespace
}  // namespace hnav::nbv
