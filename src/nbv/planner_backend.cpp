// The next-best-view loop's two back ends: GL kernels (Alg. 6.1–6.6 on OpenGL ES 3.2) and the CPU references
// (Embree ray casting, core's EDT and Dijkstra), each evaluating the same questions on a state.

#include <cmath>
#include <limits>
#include <map>

#include "hnav/core/error.hpp"
#include "planner_state.hpp"

namespace hnav::nbv::detail {
namespace {

ShortestPathOptions pathOptions(const StateData& data, Cell start) {
  ShortestPathOptions o;
  o.start = start;
  o.resolution = data.floor.resolution;
  return o;
}

class CpuBackend final : public ViewBackend {
 public:
  CpuBackend(const scene::Scene& scene, const NbvOptions& options, const MapFrame& frame, const RoiTexels& roi)
      : scene_(scene), options_(options), frame_(frame), observed_(TexelObservations::none(roi)) {}

  Grid2D<float> distances(const StateData& data, Cell start) override {
    const Grid2D<double> d = shortestPathsCpu(data.cost_map.cost, pathOptions(data, start));
    Grid2D<float> out(d.width(), d.height(), 0.0f);
    for (std::size_t i = 0; i < d.size(); ++i) out[i] = static_cast<float>(d[i]);
    return out;
  }

  UtilityMap utility(StateData& data, const Grid2D<float>& cost) override {
    const Views& v = views(data);
    data.silent.resize(data.centres.size(), 0);
    UtilityMap total = cpuUtilityMap({}, cost, frame_, options_.utility);
    for (std::size_t i = 0; i < data.centres.size(); ++i) {
      if (data.silent[i] || (i < data.deferred.size() && data.deferred[i])) continue;
      const UtilityMap one = cpuUtilityMap({v.panorama->render(data.centres[i], observed_)}, cost, frame_, options_.utility);
      bool gains = false;
      for (std::size_t k = 0; k < one.gain.size(); ++k) {
        total.gain[k] += one.gain[k];
        gains = gains || one.gain[k] > 0;
      }
      data.silent[i] = gains ? 0 : 1;
    }
    // U as cpuUtilityMap forms it from the summed gains.
    const auto factor = static_cast<float>(options_.utility.gain_factor);
    for (std::size_t k = 0; k < total.gain.size(); ++k) total.utility[k] = factor * static_cast<float>(total.gain[k]) - cost[k];
    return total;
  }

  std::vector<std::size_t> gains(const StateData& data, const std::vector<scene::CameraModel>& cameras) override {
    const Views& v = views(data);
    std::vector<std::size_t> out;
    out.reserve(cameras.size());
    for (const scene::CameraModel& c : cameras) out.push_back(v.gain->gain(c, observed_, false));
    return out;
  }

  std::size_t commit(const StateData& data, const scene::CameraModel& camera) override {
    return views(data).gain->gain(camera, observed_, true);
  }

  TexelObservations observations() const override { return observed_; }

  CostMap costMap(const FloorGrid& floor, const CostMapOptions& options) override {
    return costMapCpu(floor.obstacles, floor.resolution, options);
  }

 private:
  struct Views {
    std::unique_ptr<CpuInformationGain> gain;
    std::unique_ptr<CpuPanorama> panorama;
  };
  // Embree scenes per state, built on first use (states recur from step to step).
  const Views& views(const StateData& data) {
    Views& v = cache_[&data];
    if (!v.gain) {
      v.gain = std::make_unique<CpuInformationGain>(scene_, data.geometry, data.roi);
      v.panorama = std::make_unique<CpuPanorama>(scene_, data.geometry, data.roi, options_.panorama);
    }
    return v;
  }

  const scene::Scene& scene_;
  NbvOptions options_;
  MapFrame frame_;
  TexelObservations observed_;
  std::map<const StateData*, Views> cache_;
};

class GlBackend final : public ViewBackend {
 public:
  GlBackend(gl::Context& context, const scene::Scene& scene, const NbvOptions& options, const MapFrame& frame,
            const StateData& first)
      : scene_(scene),
        cost_(context),
        paths_(context),
        gain_(context, scene, first.geometry, first.roi),
        panorama_(context, scene, first.geometry, first.roi, options.panorama),
        utility_(context, frame, options.utility),
        current_(&first) {}

  Grid2D<float> distances(const StateData& data, Cell start) override {
    paths_.upload(data.cost_map.cost);
    const ShortestPathOptions o = pathOptions(data, start);
    DistanceField field = paths_.transformFeedbackSupport().empty() ? paths_.runTransformFeedback(o)
                                                                    : paths_.runPingPong(o);
    paths_.download(field);
    return field.distance;
  }

  UtilityMap utility(StateData& data, const Grid2D<float>& cost) override {
    use(data);
    utility_.setCost(cost);
    utility_.clear();
    data.silent.resize(data.centres.size(), 0);
    UtilityMap map = utility_.read();
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < data.centres.size(); ++i) {
      if (data.silent[i] || (i < data.deferred.size() && data.deferred[i])) continue;
      panorama_.render(data.centres[i], gain_);
      utility_.add(panorama_);
      map = utility_.read();  // gains only grow with each panorama: an unchanged sum means it added none
      std::uint64_t sum = 0;
      for (std::size_t k = 0; k < map.gain.size(); ++k) sum += map.gain[k];
      data.silent[i] = sum == total ? 1 : 0;
      total = sum;
    }
    return map;
  }

  std::vector<std::size_t> gains(const StateData& data, const std::vector<scene::CameraModel>& cameras) override {
    use(data);
    return gain_.gains(cameras, false);
  }

  std::size_t commit(const StateData& data, const scene::CameraModel& camera) override {
    use(data);
    return gain_.gain(camera, true);
  }

  TexelObservations observations() const override { return gain_.observations(); }

  CostMap costMap(const FloorGrid& floor, const CostMapOptions& options) override {
    return cost_.compute(floor.obstacles, floor.resolution, options);
  }

 private:
  // Uploads a state's geometry to the view kernels when it is not the one they hold.
  void use(const StateData& data) {
    if (current_ == &data) return;
    gain_.setGeometry(scene_, data.geometry, data.roi);
    panorama_.setGeometry(scene_, data.geometry, data.roi);
    current_ = &data;
  }

  const scene::Scene& scene_;
  GlCostMapper cost_;
  GlShortestPaths paths_;
  GlInformationGain gain_;
  GlPanorama panorama_;
  GlUtilityMap utility_;
  const StateData* current_;
};

}  // namespace

std::unique_ptr<ViewBackend> makeCpuBackend(const scene::Scene& scene, const NbvOptions& options,
                                            const MapFrame& frame, const RoiTexels& roi) {
  return std::make_unique<CpuBackend>(scene, options, frame, roi);
}

std::unique_ptr<ViewBackend> makeGlBackend(gl::Context& context, const scene::Scene& scene,
                                           const NbvOptions& options, const MapFrame& frame,
                                           const StateData& first) {
  const gl::Features features = context.features();
  std::string why;
  if (!GlInformationGain::supported(features, &why) || !GlPanorama::supported(features, &why) ||
      !GlUtilityMap::supported(features, &why)) {
    throw gl::GlUnavailable(why);
  }
  return std::make_unique<GlBackend>(context, scene, options, frame, first);
}

}  // namespace hnav::nbv::detail
