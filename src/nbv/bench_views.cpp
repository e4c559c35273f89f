// Table 6.2's rows for Alg. 6.4–6.6 at the sizes on the bench kitchen, every object open.

#include "bench_views.hpp"

#include <GLES3/gl32.h>

#include "hnav/nbv/information_gain.hpp"
#include "hnav/nbv/panorama.hpp"
#include "hnav/nbv/planner.hpp"
#include "hnav/nbv/utility_map.hpp"
#include "planner_state.hpp"

namespace hnav::nbv::detail {
namespace {

// The posed, open kitchen with its texel grids, the overview camera and the panorama centre; shared by a row's
// GL and CPU factories through the BenchInput it belongs to.
struct ViewScene {
  scene::PosedGeometry geometry;
  RoiTexels roi;
  scene::CameraModel camera;
  Eigen::Vector3d centre;
  MapFrame frame;
  PanoramaOptions panorama;
};

std::shared_ptr<ViewScene> viewScene(const BenchInput& in) {
  auto v = std::make_shared<ViewScene>();
  const scene::ArticulationState open = scene::ArticulationState::uniform(in.scene, 1.0);
  v->geometry = scene::poseScene(in.scene, open);
  TexelGridOptions grid;
  grid.size = 1024;
  v->roi = buildRoiTexels(in.scene, v->geometry, grid);
  const int camera = in.scene.cameras.empty() ? -1 : 0;
  if (camera < 0) throw gl::GlUnavailable("the bench scene has no camera");
  v->camera = scene::sceneCamera(in.scene, camera, open, 1280);
  v->camera.height = 960;
  v->camera.cy = 479.5;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (std::size_t t = 0; t < v->roi.triangle_roi.size(); ++t) {
    if (v->roi.triangle_roi[t] != 0) continue;
    for (std::uint32_t i : v->geometry.triangles[t]) {
      lo = lo.cwiseMin(v->geometry.positions[i].cast<double>());
      hi = hi.cwiseMax(v->geometry.positions[i].cast<double>());
    }
  }
  const Eigen::Vector3d region = 0.5 * (lo + hi);
  v->centre = region + 0.3 * (v->camera.pose.translation() - region).normalized();
  v->frame.origin = in.floor.origin;
  v->frame.resolution = in.floor.resolution;
  v->frame.width = in.floor.obstacles.width();
  v->frame.height = in.floor.obstacles.height();
  // Of the loop's panorama centres at this state (openings, regions), the one whose utility map has the most
  // cells with a gain, so that Alg. 6.6's check compares gains that are not all zero (found at a small size).
  StateData data;
  data.state = open;
  data.geometry = v->geometry;
  data.roi = v->roi;
  PanoramaOptions small;
  small.face_size = 64;
  small.width = 128;
  const CpuPanorama probe(in.scene, v->geometry, v->roi, small);
  const TexelObservations none = TexelObservations::none(v->roi);
  std::size_t most = 0;
  for (const Eigen::Vector3d& c : panoramaCentres(data, movingParts(in.scene))) {
    const UtilityMap map = cpuUtilityMap({probe.render(c, none)}, in.cost_map.cost, v->frame);
    std::size_t gaining = 0;
    for (std::size_t i = 0; i < map.gain.size(); ++i) gaining += map.gain[i] > 0 ? 1 : 0;
    if (gaining > most) {
      most = gaining;
      v->centre = c;
    }
  }
  return v;
}

// The view kernels make the context current and so take it non-const; the bench holds it for them.
gl::Context& mutableContext(const BenchInput& in) { return const_cast<gl::Context&>(*in.context); }

}  // namespace

PreparedKernel glInformationGainKernel(BenchInput& in) {
  auto v = viewScene(in);
  std::string why;
  if (!GlInformationGain::supported(in.context->features(), &why)) throw gl::GlUnavailable(why);
  auto gain = std::make_shared<GlInformationGain>(mutableContext(in), in.scene, v->geometry, v->roi);
  auto last = std::make_shared<std::size_t>(0);
  return {[gain, v, last] { *last = gain->gain(v->camera, false); },
          [v, last, &in] {
            const CpuInformationGain reference(in.scene, v->geometry, v->roi);
            TexelObservations none = TexelObservations::none(v->roi);
            const std::size_t cpu = reference.gain(v->camera, none, false);
            return nlohmann::json{{"gl_texels", *last}, {"cpu_texels", cpu}};
          }};
}

PreparedKernel cpuInformationGainKernel(BenchInput& in) {
  auto v = viewScene(in);
  auto gain = std::make_shared<CpuInformationGain>(in.scene, v->geometry, v->roi);
  auto observed = std::make_shared<TexelObservations>(TexelObservations::none(v->roi));
  return {[gain, v, observed] { (void)gain->gain(v->camera, *observed, false); }, {}};
}

PreparedKernel glPanoramaKernel(BenchInput& in) {
  auto v = viewScene(in);
  std::string why;
  if (!GlPanorama::supported(in.context->features(), &why) || !GlInformationGain::supported(in.context->features(), &why)) {
    throw gl::GlUnavailable(why);
  }
  auto gain = std::make_shared<GlInformationGain>(mutableContext(in), in.scene, v->geometry, v->roi);
  auto panorama = std::make_shared<GlPanorama>(mutableContext(in), in.scene, v->geometry, v->roi, v->panorama);
  return {[gain, panorama, v] {
            panorama->render(v->centre, *gain);
            glFinish();
          },
          [panorama, v, &in] {
            const Panorama gl = panorama->read();
            const Panorama cpu = CpuPanorama(in.scene, v->geometry, v->roi, v->panorama)
                                     .render(v->centre, TexelObservations::none(v->roi));
            std::size_t differ = 0;
            for (std::size_t i = 0; i < gl.label.size(); ++i) differ += gl.label[i] != cpu.label[i];
            return nlohmann::json{{"label_differences", differ}, {"pixels", gl.label.size()}};
          }};
}

PreparedKernel cpuPanoramaKernel(BenchInput& in) {
  auto v = viewScene(in);
  auto panorama = std::make_shared<CpuPanorama>(in.scene, v->geometry, v->roi, v->panorama);
  auto observed = std::make_shared<TexelObservations>(TexelObservations::none(v->roi));
  return {[panorama, v, observed] { (void)panorama->render(v->centre, *observed); }, {}};
}

PreparedKernel glUtilityMapKernel(BenchInput& in) {
  auto v = viewScene(in);
  std::string why;
  const gl::Features f = in.context->features();
  if (!GlUtilityMap::supported(f, &why) || !GlPanorama::supported(f, &why) || !GlInformationGain::supported(f, &why)) {
    throw gl::GlUnavailable(why);
  }
  auto gain = std::make_shared<GlInformationGain>(mutableContext(in), in.scene, v->geometry, v->roi);
  auto panorama = std::make_shared<GlPanorama>(mutableContext(in), in.scene, v->geometry, v->roi, v->panorama);
  panorama->render(v->centre, *gain);
  auto utility = std::make_shared<GlUtilityMap>(mutableContext(in), v->frame);
  utility->setCost(in.cost_map.cost);
  auto last = std::make_shared<UtilityMap>();
  return {[utility, panorama, last] {
            utility->clear();
            utility->add(*panorama);
            *last = utility->read();
          },
          [panorama, last, v, &in] {
            const UtilityMap cpu = cpuUtilityMap({panorama->read()}, in.cost_map.cost, v->frame);
            std::size_t differ = 0, gaining = 0;
            for (std::size_t i = 0; i < cpu.gain.size(); ++i) {
              differ += cpu.gain[i] != last->gain[i];
              gaining += cpu.gain[i] > 0;
            }
            return nlohmann::json{{"gain_differences", differ}, {"gaining_cells", gaining}};
          }};
}

PreparedKernel cpuUtilityMapKernel(BenchInput& in) {
  auto v = viewScene(in);
  auto panorama = std::make_shared<Panorama>(CpuPanorama(in.scene, v->geometry, v->roi, v->panorama)
                                                 .render(v->centre, TexelObservations::none(v->roi)));
  return {[panorama, v, &in] { (void)cpuUtilityMap({*panorama}, in.cost_map.cost, v->frame); }, {}};
}

}  // namespace hnav::nbv::detail
