// Algorithm 6.6: window sums opposite reachable poses on hand-made panoramas, GL compute against the CPU.

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/nbv/utility_map.hpp"
#include "hnav/scene/load.hpp"
#include "nbv_support.hpp"
#include "render_support.hpp"
#include "test_support.hpp"

namespace hnav::nbv {
namespace {

Panorama emptyPanorama(int width) {
  Panorama p;
  p.width = width;
  p.height = width / 2;
  const std::size_t n = static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height);
  p.label.assign(n, 0);
  p.reachable.assign(n, 0);
  p.surface_xy.assign(n, Eigen::Vector2f::Zero());
  return p;
}

TEST(UtilityMap, ReachablePoseGainsTheUnobservedPixelsInTheWindowOppositeIt) {
  Panorama p = emptyPanorama(64);  // 64 × 32
  // Unobserved region pixels: columns 40..43, rows 10..12 (12 pixels), and one at column 0 (wrap-around).
  for (int y = 10; y <= 12; ++y) {
    for (int x = 40; x <= 43; ++x) p.label[p.index(x, y)] = 1;
  }
  p.label[p.index(0, 11)] = 1;
  p.label[p.index(41, 11)] = 2;  // observed: does not count
  // A pose opposite column 41, row 11 → pixel (41 − 32, 31 − 11) = (9, 20); another opposite column 63.
  p.reachable[p.index(9, 20)] = 1;
  p.surface_xy[p.index(9, 20)] = {0.05f, 0.05f};
  p.reachable[p.index(31, 20)] = 1;
  p.surface_xy[p.index(31, 20)] = {0.15f, 0.05f};
  p.reachable[p.index(31, 25)] = 1;  // same cell, window misses the rows: the cell keeps the better pose
  p.surface_xy[p.index(31, 25)] = {0.15f, 0.07f};
  MapFrame frame;
  frame.resolution = 0.1;
  frame.width = 4;
  frame.height = 2;
  UtilityMapOptions options;
  // Half windows: 2 columns (fov/2 of 2π over 64 px → ⌊5/64 · 64⌋ ... set by the fov) and 1 row.
  options.horizontal_fov = 2.0 * M_PI * 5.0 / 64.0;  // ⌊2.5⌋ = 2 columns each side
  options.vertical_fov = M_PI * 3.0 / 32.0;          // ⌊1.5⌋ = 1 row each side
  ASSERT_EQ(options.halfWindow(64), std::make_pair(2, 1));
  Grid2D<float> cost(4, 2, 1.0f);
  options.gain_factor = 0.5;
  const UtilityMap map = cpuUtilityMap({p}, cost, frame, options);
  // Window columns 39..43, rows 10..12: 4 × 3 unobserved minus the observed one = 11.
  EXPECT_EQ(map.gain(0, 0), 11u);
  // Window columns 61..65 wraps to 61..63 and 0..1, rows 10..12: the single pixel at (0, 11).
  EXPECT_EQ(map.gain(1, 0), 1u);
  EXPECT_EQ(map.gain(2, 0), 0u);
  EXPECT_FLOAT_EQ(map.utility(0, 0), 0.5f * 11.0f - 1.0f);
  EXPECT_FLOAT_EQ(map.utility(2, 0), -1.0f);
  // Two panoramas add up.
  EXPECT_EQ(cpuUtilityMap({p, p}, cost, frame, options).gain(0, 0), 22u);
  // The integral image's corner is the number of unobserved pixels.
  EXPECT_EQ(unobservedIntegralImage(p).back(), 12u);
  EXPECT_THROW(cpuUtilityMap({p}, Grid2D<float>(3, 2, 0.0f), frame, options), InputError);
  options.horizontal_fov = -1.0;
  EXPECT_THROW(cpuUtilityMap({p}, cost, frame, options), InputError);
  MapFrame bad = frame;
  bad.resolution = 0.0;
  EXPECT_THROW(cpuUtilityMap({p}, cost, bad, {}), InputError);
  EXPECT_FALSE(frame.cellOf({-0.01f, 0.0f}).has_value());
  EXPECT_FALSE(frame.cellOf({0.4f, 0.0f}).has_value());
  EXPECT_EQ(*frame.cellOf({0.39f, 0.19f}), (Cell{3, 1}));
}

// The cupboard open, panoramas at both door-edge cameras: the GL compute kernels give the CPU's integer gains
// for the same panoramas in every cell, and utilities within float rounding.
TEST(UtilityMap, GlComputeEqualsTheCpuReferenceOnCupboardPanoramas) {
  HNAV_REQUIRE_GL(context);
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  const testing::PosedCupboard cupboard = testing::poseCupboard(path, 1.0, 128);
  const scene::Scene& scene = cupboard.scene;
  const scene::ArticulationState& open = cupboard.state;
  const scene::PosedGeometry& geometry = cupboard.geometry;
  const RoiTexels& roi = cupboard.roi;
  GlInformationGain gain(*context, scene, geometry, roi);
  PanoramaOptions options;
  options.face_size = 128;
  options.width = 256;
  GlPanorama gl_panorama(*context, scene, geometry, roi, options);
  MapFrame frame;
  frame.origin = {-1.9, -2.2};
  frame.resolution = 3.8 / 64.0;
  frame.width = 64;
  frame.height = 64;
  Grid2D<float> cost(64, 64, 0.0f);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) cost(x, y) = 0.01f * static_cast<float>(x + y);
  }
  UtilityMapOptions utility;
  GlUtilityMap gl(*context, frame, utility);
  gl.setCost(cost);
  std::vector<Panorama> panoramas;
  for (const char* camera : {"Camera_001", "Camera_002"}) {
    gl_panorama.render(scene::sceneCamera(scene, scene.findCamera(camera), open).pose.translation(), gain);
    panoramas.push_back(gl_panorama.read());
    gl.add(gl_panorama);
  }
  const UtilityMap reference = cpuUtilityMap(panoramas, cost, frame, utility);
  const UtilityMap map = gl.read();
  std::size_t differing = 0;
  std::size_t gaining = 0;
  double max_error = 0.0;
  for (std::size_t i = 0; i < map.gain.size(); ++i) {
    differing += map.gain[i] != reference.gain[i];
    gaining += reference.gain[i] > 0;
    max_error = std::max(max_error, static_cast<double>(std::abs(map.utility[i] - reference.utility[i])));
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(gaining, 20u) << "poses in front of the open cupboard gain";
  EXPECT_LT(max_error, 1e-5);
  // End to end against the all-CPU pipeline (Embree panoramas): a few cells may differ where a panorama pixel
  // did (bound: 2 % of the cells that gain).
  const CpuPanorama cpu_panorama(scene, geometry, roi, options);
  std::vector<Panorama> cpu_panoramas;
  for (const Panorama& p : panoramas) cpu_panoramas.push_back(cpu_panorama.render(p.centre, TexelObservations::none(roi)));
  const UtilityMap cpu = cpuUtilityMap(cpu_panoramas, cost, frame, utility);
  std::size_t end_to_end = 0;
  for (std::size_t i = 0; i < map.gain.size(); ++i) end_to_end += map.gain[i] != cpu.gain[i];
  EXPECT_LE(end_to_end, gaining / 50);
  gl.clear();
  const UtilityMap cleared = gl.read();
  EXPECT_EQ(cleared.gain(10, 10), 0u);
  EXPECT_FLOAT_EQ(cleared.utility(10, 10), -cost(10, 10));
  EXPECT_THROW(gl.setCost(Grid2D<float>(3, 3, 0.0f)), InputError);
}

// The drivers' features decide whether each GL kernel runs; without them the reason names the CPU fallback.
TEST(UtilityMap, KernelsSayWhetherTheDriverCanRunThem) {
  HNAV_REQUIRE_GL(context);
  gl::Features f = context->features();
  std::string why;
  EXPECT_TRUE(GlInformationGain::supported(f, &why)) << why;
  EXPECT_TRUE(GlPanorama::supported(f, &why)) << why;
  EXPECT_TRUE(GlUtilityMap::supported(f, &why)) << why;
  f.atomic_counters = false;
  EXPECT_FALSE(GlInformationGain::supported(f, &why));
  EXPECT_NE(why.find("CpuInformationGain"), std::string::npos) << why;
  f.float_colour_buffers = false;
  EXPECT_FALSE(GlPanorama::supported(f, &why));
  EXPECT_NE(why.find("CpuPanorama"), std::string::npos) << why;
  f.compute_shaders = false;
  EXPECT_FALSE(GlUtilityMap::supported(f, &why));
  EXPECT_NE(why.find("cpuUtilityMap"), std::string::npos) << why;
}

}  // namespace
}  // namespace hnav::nbv
