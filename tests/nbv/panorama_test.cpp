// Algorithm 6.5: cube-map texel selection, GL panoramas (layered and six passes) against the Embree reference.

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/nbv/panorama.hpp"
#include "nbv_support.hpp"
#include "render_support.hpp"
#include "test_support.hpp"

namespace hnav::nbv {
namespace {

TEST(Panorama, CubeTexelsFollowTheGlFaceTable) {
  // Straight along each axis: the centre of the matching face.
  const int n = 8;
  const Eigen::Vector3f axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const CubeTexel t = cubeTexel(axes[f], n);
    EXPECT_EQ(t.face, f);
    EXPECT_EQ(t.s, n / 2);
    EXPECT_EQ(t.t, n / 2);
  }
  // +X face: s grows towards −z, t towards −y (GLES table): a direction towards −z, −y lands in the last texel.
  const CubeTexel corner = cubeTexel(Eigen::Vector3f(1.0f, -0.99f, -0.99f), n);
  EXPECT_EQ(corner.face, 0);
  EXPECT_EQ(corner.s, n - 1);
  EXPECT_EQ(corner.t, n - 1);
  // The direction through a texel's centre selects that texel again.
  for (int f = 0; f < 6; ++f) {
    for (int s = 0; s < n; ++s) {
      for (int t = 0; t < n; ++t) {
        const CubeTexel again = cubeTexel(cubeTexelDirection({f, s, t}, n).cast<float>(), n);
        EXPECT_EQ(again.face, f);
        EXPECT_EQ(again.s, s);
        EXPECT_EQ(again.t, t);
      }
    }
  }
  // Panorama directions: row 0 near the zenith, the middle column at azimuth 0 (+x).
  EXPECT_GT(panoramaDirection(3, 0, 64, 32).z(), 0.99f);
  EXPECT_GT(panoramaDirection(32, 16, 64, 32).x(), 0.99f);
  PanoramaOptions bad;
  bad.width = 1023;
  std::string why;
  EXPECT_FALSE(bad.isValid(&why));
  bad = {};
  bad.near = 0.0;
  EXPECT_FALSE(bad.isValid(&why));
}

struct Comparison {
  std::size_t pixels = 0;
  std::size_t label_mismatch = 0;
  std::size_t reachable_mismatch = 0;
  std::size_t unobserved = 0;
  std::size_t reachable = 0;
  double max_xy_error = 0.0;
};

Comparison compare(const Panorama& a, const Panorama& b) {
  Comparison c;
  c.pixels = a.label.size();
  for (std::size_t i = 0; i < a.label.size(); ++i) {
    c.label_mismatch += a.label[i] != b.label[i];
    c.reachable_mismatch += a.reachable[i] != b.reachable[i];
    c.unobserved += b.label[i] == static_cast<std::uint8_t>(PanoramaLabel::kUnobserved);
    c.reachable += b.reachable[i];
    if (a.reachable[i] && b.reachable[i]) {
      c.max_xy_error = std::max(c.max_xy_error, static_cast<double>((a.surface_xy[i] - b.surface_xy[i]).norm()));
    }
  }
  return c;
}

// The door open, the virtual camera at the door's edge (Camera_002): GL and the reference agree on labels and
// reachable poses but for pixels whose sample lies within float rounding of a silhouette or texel border.
TEST(Panorama, CupboardGlPanoramaEqualsTheRayCastReferenceLayeredAndInSixPasses) {
  HNAV_REQUIRE_GL(context);
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  const testing::PosedCupboard cupboard = testing::poseCupboard(path, 1.0, 128);
  const scene::Scene& scene = cupboard.scene;
  const scene::ArticulationState& open = cupboard.state;
  const scene::PosedGeometry& geometry = cupboard.geometry;
  const RoiTexels& roi = cupboard.roi;
  GlInformationGain gain(*context, scene, geometry, roi);
  // Observe part of the target first, so both labels occur.
  TexelObservations observations = TexelObservations::none(roi);
  const scene::CameraModel camera = testing::lookAt({-0.3, -0.8, 0.3}, {-0.3, 0.0, 0.1}, 160, 120);
  gain.gain(camera, true);
  observations = gain.observations();
  ASSERT_GT(observations.observedCount(roi), 100u);
  PanoramaOptions options;
  options.face_size = 128;
  options.width = 256;
  const Eigen::Vector3d centre = scene::sceneCamera(scene, scene.findCamera("Camera_002"), open).pose.translation();
  const Panorama reference = CpuPanorama(scene, geometry, roi, options).render(centre, observations);
  for (bool layered : {true, false}) {
    options.layered = layered;
    GlPanorama gl(*context, scene, geometry, roi, options);
    gl.render(centre, gain);
    const Panorama image = gl.read();
    ASSERT_EQ(image.label.size(), reference.label.size());
    const Comparison c = compare(image, reference);
    // Stated bounds: labels and reachability differ in at most 0.5 % of the pixels; positions within 1 mm.
    EXPECT_LE(c.label_mismatch, c.pixels / 200) << "layered " << layered;
    EXPECT_LE(c.reachable_mismatch, c.pixels / 200) << "layered " << layered;
    EXPECT_LT(c.max_xy_error, 1e-3) << "layered " << layered;
    EXPECT_GT(c.unobserved, 50u) << "the open cupboard shows unobserved target texels";
    EXPECT_GT(c.reachable, c.pixels / 20) << "the lifted floor projection is visible below the camera";
  }
}

}  // namespace
}  // namespace hnav::nbv
