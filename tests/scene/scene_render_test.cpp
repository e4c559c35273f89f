// GL renders against the Embree ray caster and against analytic depth; articulation changes in both.

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/scene/generator.hpp"
#include "hnav/scene/load.hpp"
#include "primitives.hpp"
#include "render_support.hpp"
#include "test_support.hpp"

namespace hnav::scene {
namespace {

using testing::compareDepth;

Scene unitCube() {
  Scene scene;
  scene.nodes.push_back(Node{"root", -1, {1}, Eigen::Affine3d::Identity(), {}, 0});
  scene.nodes.push_back(Node{"cube", 0, {}, Eigen::Affine3d::Identity(), {0}, 0});
  Mesh mesh;
  mesh.name = "cube";
  detail::appendBox(mesh, Eigen::Affine3d::Identity(), Eigen::Vector3d::Constant(0.5));
  scene.meshes.push_back(mesh);
  scene.classify();
  scene.validate();
  return scene;
}

// Ray/box slab intersection in double precision: depth (camera z) of the first hit, 0 when the ray misses.
double analyticDepth(const CameraModel& camera, int u, int v) {
  const Eigen::Vector3d d = camera.pose.linear() * camera.rayDirection(u, v);
  const Eigen::Vector3d o = camera.pose.translation();
  double t0 = 0.0;
  double t1 = 1e30;
  for (int k = 0; k < 3; ++k) {
    const double a = (-0.5 - o[k]) / d[k];
    const double b = (0.5 - o[k]) / d[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t0 <= t1 ? t0 : 0.0;  // t along a direction with camera z = 1 is the depth
}

CameraModel lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, int w, int h, double f) {
  CameraModel camera;
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  camera.pose.linear().col(0) = x;
  camera.pose.linear().col(1) = z.cross(x);
  camera.pose.linear().col(2) = z;
  camera.pose.translation() = eye;
  camera.width = w;
  camera.height = h;
  camera.fx = camera.fy = f;
  camera.cx = 0.5 * (w - 1);
  camera.cy = 0.5 * (h - 1);
  return camera;
}

TEST(SceneRender, UnitCubeGivesTheAnalyticDepthImageInGlAndRayCast) {
  // The ray caster is checked even without EGL; GL joins when a context exists.
  gl::Context* context = testing::sharedContext(nullptr);
  const Scene scene = unitCube();
  const PosedGeometry geometry = poseScene(scene, ArticulationState::uniform(scene));
  std::unique_ptr<GlRenderer> gl;
  if (context != nullptr) {
    gl = std::make_unique<GlRenderer>(*context);
    gl->setGeometry(geometry);
  }
  const RayCaster caster(geometry);
  RenderSelection what;
  what.normal = true;
  for (const Eigen::Vector3d& eye : {Eigen::Vector3d(0.3, -3.0, 0.2), Eigen::Vector3d(2.0, -1.5, 1.8)}) {
    const CameraModel camera = lookAt(eye, Eigen::Vector3d::Zero(), 160, 120, 150.0);
    const RenderImages b = caster.render(camera, what);
    const RenderImages a = gl ? gl->render(camera, what) : b;
    std::size_t hits = 0;
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        if (testing::nearEdge(b, u, v, 1e6f)) continue;  // silhouette pixels only
        const double expected = analyticDepth(camera, u, v);
        EXPECT_NEAR(a.depthAt(u, v), expected, 1e-4) << "GL " << u << "," << v;
        EXPECT_NEAR(b.depthAt(u, v), expected, 1e-4) << "ray " << u << "," << v;
        if (expected > 0.0) ++hits;
      }
    }
    EXPECT_GT(hits, 1000u);
  }
  // Looking straight at a face: its normal is the world axis towards the camera, in both renders.
  const CameraModel front = lookAt({0.0, -3.0, 0.0}, Eigen::Vector3d::Zero(), 64, 48, 60.0);
  const RenderImages b = caster.render(front, what);
  const RenderImages a = gl ? gl->render(front, what) : b;
  const std::size_t centre = static_cast<std::size_t>(24 * 64 + 32);
  for (const RenderImages* r : {&a, &b}) {
    EXPECT_NEAR(r->normal[3 * centre + 1], -1.0f, 1e-3f);
    EXPECT_NEAR(r->depth[centre], 2.5f, 1e-5f);
  }
}

TEST(SceneRender, CupboardGlDepthEqualsRayCastDepthWithinOneMillimetre) {
  HNAV_REQUIRE_GL(context);
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  const Scene scene = loadScene(path);
  GlRenderer gl(*context);
  for (double p : {0.0, 1.0}) {
    const ArticulationState state = ArticulationState::uniform(scene, p);
    const PosedGeometry geometry = poseScene(scene, state);
    gl.setGeometry(geometry);
    const RayCaster caster(geometry);
    for (const char* name : {"NBVcam", "Camera_002"}) {  // Camera_002: 145° wide angle
      const CameraModel camera = sceneCamera(scene, scene.findCamera(name), state, 320);
      const auto c = compareDepth(gl.render(camera), caster.render(camera), 0.001);
      EXPECT_GT(c.hits, c.compared / 2) << name;
      EXPECT_LT(c.max_error, 0.001) << name << " p=" << p;
      EXPECT_LE(c.disagreeing, c.compared / 1000) << name << " p=" << p;
    }
  }
}

// Pixels whose depth changes by more than 1 mm between two renders.
std::vector<bool> changed(const RenderImages& a, const RenderImages& b) {
  std::vector<bool> out(a.depth.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::abs(a.depth[i] - b.depth[i]) > 0.001f;
  return out;
}

TEST(SceneRender, CupboardDoorClosedAndOpenDifferInTheSamePixelsInGlAndRayCast) {
  HNAV_REQUIRE_GL(context);
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  const Scene scene = loadScene(path);
  GlRenderer gl(*context);
  const ArticulationState closed = ArticulationState::uniform(scene, 0.0);
  const ArticulationState open = ArticulationState::uniform(scene, 1.0);
  const CameraModel camera = sceneCamera(scene, scene.findCamera("NBVcam"), closed, 320);
  RenderImages gl_images[2];
  RenderImages ray_images[2];
  int k = 0;
  for (const ArticulationState* state : {&closed, &open}) {
    const PosedGeometry geometry = poseScene(scene, *state);
    gl.setGeometry(geometry);
    gl_images[k] = gl.render(camera);
    ray_images[k] = RayCaster(geometry).render(camera);
    ++k;
  }
  const auto a = changed(gl_images[0], gl_images[1]);
  const auto b = changed(ray_images[0], ray_images[1]);
  std::size_t both = 0;
  std::size_t either = 0;
  std::size_t mismatched_inside = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * camera.width + u);
      both += a[i] && b[i];
      either += a[i] || b[i];
      if (a[i] != b[i] && !testing::nearEdge(ray_images[0], u, v) && !testing::nearEdge(ray_images[1], u, v)) {
        ++mismatched_inside;
      }
    }
  }
  EXPECT_GT(both, a.size() / 50) << "the door moves in view";
  EXPECT_GE(static_cast<double>(both), 0.97 * static_cast<double>(either));
  EXPECT_EQ(mismatched_inside, 0u);
}

TEST(SceneRender, GeneratedKitchenGlMatchesRayCastInDepthAndObjectIds) {
  HNAV_REQUIRE_GL(context);
  GeneratorOptions options;
  options.seed = 7;
  const Scene scene = generateScene(options);
  GlRenderer gl(*context);
  RenderSelection what;
  what.object_id = true;
  for (double p : {0.0, 0.6}) {
    const ArticulationState state = ArticulationState::uniform(scene, p);
    const PosedGeometry geometry = poseScene(scene, state);
    gl.setGeometry(geometry);
    const RayCaster caster(geometry);
    const CameraModel camera = sceneCamera(scene, scene.findCamera("Camera"), state, 320);
    const RenderImages a = gl.render(camera, what);
    const RenderImages b = caster.render(camera, what);
    const auto c = compareDepth(a, b, 0.001);
    EXPECT_LT(c.max_error, 0.001);
    EXPECT_LE(c.disagreeing, c.compared / 1000);
    std::size_t same = 0;
    std::size_t compared = 0;
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        if (testing::nearEdge(b, u, v)) continue;
        ++compared;
        same += a.idAt(u, v) == b.idAt(u, v);
      }
    }
    EXPECT_GE(static_cast<double>(same), 0.995 * static_cast<double>(compared)) << "p=" << p;
  }
}

TEST(SceneRender, ProjectionPutsThePrincipalPointAtItsPixel) {
  CameraModel camera;
  camera.width = 100;
  camera.height = 50;
  camera.cx = 20.0;
  camera.cy = 10.0;
  const Eigen::Vector4f clip = projectionMatrix(camera) * Eigen::Vector4f(0.0f, 0.0f, 2.0f, 1.0f);
  // NDC → window: pixel u has its centre at window x = u + 0.5
  EXPECT_NEAR((clip.x() / clip.w() + 1.0f) * 0.5f * 100.0f - 0.5f, 20.0f, 1e-4f);
  EXPECT_NEAR((clip.y() / clip.w() + 1.0f) * 0.5f * 50.0f - 0.5f, 10.0f, 1e-4f);
  const Eigen::Vector4f near_clip = projectionMatrix(camera) * Eigen::Vector4f(0.0f, 0.0f, 0.01f, 1.0f);
  EXPECT_NEAR(near_clip.z() / near_clip.w(), -1.0f, 1e-4f);
}

TEST(SceneRender, RenderSelectionParsesAndRejects) {
  const RenderSelection s = RenderSelection::parse("depth,id");
  EXPECT_FALSE(s.colour);
  EXPECT_TRUE(s.depth);
  EXPECT_TRUE(s.object_id);
  EXPECT_THROW(RenderSelection::parse("depth,heat"), InputError);
  EXPECT_THROW(RenderSelection::parse(""), InputError);
  EXPECT_THROW(parseCamera("0,0,0,0,0,0", "500,500,320,240,640,480"), InputError);
  EXPECT_THROW(parseCamera("0,0,0,0,0,0,1", "500,500,320,240,640,-1"), InputError);
  EXPECT_THROW(parseCamera("0,0,0,0,0,0,0", "500,500,320,240,640,480"), InputError);
}

}  // namespace
}  // namespace hnav::scene

namespace hnav::scene {
namespace {

TEST(SceneRender, RayHitsCarryThePrimitiveAndBarycentricsOfTheRenderedSurface) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  const Scene scene = loadScene(path);
  const ArticulationState state = ArticulationState::uniform(scene, 1.0);
  const PosedGeometry geometry = poseScene(scene, state);
  const RayCaster caster(geometry);
  const CameraModel camera = sceneCamera(scene, scene.findCamera("NBVcam"), state, 160);
  RenderSelection what;
  what.object_id = true;
  const RenderImages images = caster.render(camera, what);
  const std::vector<RayHit> hits = caster.pixelHits(camera);
  ASSERT_EQ(hits.size(), images.depth.size());
  std::size_t hit_count = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const RayHit& h = hits[static_cast<std::size_t>(v * camera.width + u)];
      ASSERT_EQ(h.hit(), images.depthAt(u, v) > 0.0f);
      if (!h.hit()) continue;
      ++hit_count;
      const auto& t = geometry.triangles[h.primitive];
      EXPECT_EQ(geometry.object_ids[t[0]], images.idAt(u, v));
      EXPECT_GE(h.b1, 0.0f);
      EXPECT_GE(h.b2, 0.0f);
      EXPECT_LE(h.b1 + h.b2, 1.0f + 1e-6f);
      // The barycentric point of the triangle is the point along the ray at the hit distance.
      const Eigen::Vector3f on_triangle = (1.0f - h.b1 - h.b2) * geometry.positions[t[0]] +
                                          h.b1 * geometry.positions[t[1]] + h.b2 * geometry.positions[t[2]];
      const Eigen::Vector3d along = camera.pose * (camera.rayDirection(u, v) * static_cast<double>(h.distance));
      EXPECT_LT((on_triangle.cast<double>() - along).norm(), 1e-4) << u << "," << v;
    }
  }
  EXPECT_GT(hit_count, hits.size() / 2);
  // One ray by hand: straight down from above the floor hits the floor plane at z = 0.
  const RayHit down = caster.cast({1.5, 1.5, 1.0}, {0.0, 0.0, -1.0}, 0.0, 10.0);
  ASSERT_TRUE(down.hit());
  EXPECT_NEAR(down.distance, 1.0f, 1e-5f);
  EXPECT_FALSE(caster.cast({1.5, 1.5, 1.0}, {0.0, 0.0, 1.0}, 0.0, 10.0).hit());
}

}  // namespace
}  // namespace hnav::scene
