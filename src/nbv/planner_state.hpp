#pragma once
// Private pieces of the next-best-view loop: what one articulation state needs (posed geometry, texel grids,
// floor grid, cost map, camera-surface cells, panorama centres) and the two back ends that evaluate views on it
// (GL kernels, CPU references) behind one interface.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hnav/nbv/cost_map.hpp"
#include "hnav/nbv/information_gain.hpp"
#include "hnav/nbv/obstacle_map.hpp"
#include "hnav/nbv/panorama.hpp"
#include "hnav/nbv/planner.hpp"
#include "hnav/nbv/shortest_paths.hpp"
#include "hnav/nbv/utility_map.hpp"

namespace hnav::nbv::detail {

/// Everything of one articulation state that does not depend on the robot's position.
struct StateData {
  scene::ArticulationState state;
  scene::PosedGeometry geometry;
  RoiTexels roi;
  FloorGrid floor;
  CostMap cost_map;
  Grid2D<float> surface_z;          ///< world z of the camera surface under each cell centre (NaN: none)
  std::vector<Eigen::Vector3d> centres;  ///< panorama centres (Alg. 6.5) at this state
  /// Per centre: 1 once its panorama added no gain to the utility map. It never will again — its reachable
  /// poses are fixed by the state and its unobserved pixels only shrink — so it is not rendered again.
  std::vector<std::uint8_t> silent;
  /// Per centre: 1 once its panorama has been rendered at least once.
  std::vector<std::uint8_t> drawn;
  /// Per centre: 1 while its first panorama is put off to a later step (NbvOptions::new_panoramas); not rendered.
  std::vector<std::uint8_t> deferred;
};

/// The vertices an articulation moves (indices into PosedGeometry::positions) and their box when closed.
struct MovingPart {
  std::vector<std::uint32_t> vertices;
  Eigen::Vector3d closed_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d closed_max = Eigen::Vector3d::Zero();
};

/// Per articulation of `scene`: the vertices that move between p = 0 and p = 1 (the others closed).
std::vector<MovingPart> movingParts(const scene::Scene& scene);

/// Panorama centres at a state: per opened object (p > 0) the centre and both horizontal ends (at 10 % and 90 %)
/// of its closed box — the opening — and a point 2 cm above its box at the state; per region of interest the
/// centre of its box. Points closer than 5 cm to an earlier one are dropped.
std::vector<Eigen::Vector3d> panoramaCentres(const StateData& data, const std::vector<MovingPart>& parts);

/// World z of the highest camera-surface triangle under each cell centre of `floor` (NaN where none).
Grid2D<float> cameraSurfaceHeights(const scene::Scene& scene, const scene::PosedGeometry& geometry,
                                   const FloorGrid& floor);

/// The cell of finite cost nearest to world (x, y); throws InputError("scene", …) when every cell is lethal.
Cell nearestFreeCell(const CostMap& map, const FloorGrid& floor, const Eigen::Vector2d& xy);

/// Evaluates views on states: Alg. 6.4–6.6 and the shortest paths, on the GPU or with the CPU references.
class ViewBackend {
 public:
  virtual ~ViewBackend() = default;
  /// dist(v0, ·) in metres on `data`'s cost map from `start` (+inf unreachable).
  virtual Grid2D<float> distances(const StateData& data, Cell start) = 0;
  /// Alg. 6.5 at each of `data.centres` not marked silent or deferred, with the committed observations, then Alg. 6.6 with
  /// `cost`; marks the centres whose panorama adds no gain silent.
  virtual UtilityMap utility(StateData& data, const Grid2D<float>& cost) = 0;
  /// IG of each camera at `data` against the committed observations.
  virtual std::vector<std::size_t> gains(const StateData& data, const std::vector<scene::CameraModel>& cameras) = 0;
  /// Marks what `camera` sees at `data` observed; returns its gain.
  virtual std::size_t commit(const StateData& data, const scene::CameraModel& camera) = 0;
  /// The committed observations.
  virtual TexelObservations observations() const = 0;
  /// The cost map of an obstacle grid (Alg. 6.1 or the exact EDT).
  virtual CostMap costMap(const FloorGrid& floor, const CostMapOptions& options) = 0;
};

/// The CPU references (Embree, core's EDT and Dijkstra).
std::unique_ptr<ViewBackend> makeCpuBackend(const scene::Scene& scene, const NbvOptions& options,
                                            const MapFrame& frame, const RoiTexels& roi);
/// The GL kernels; throws gl::GlUnavailable naming the missing feature (the planner then uses the CPU).
std::unique_ptr<ViewBackend> makeGlBackend(gl::Context& context, const scene::Scene& scene,
                                           const NbvOptions& options, const MapFrame& frame,
                                           const StateData& first);

}  // namespace hnav::nbv::detail
