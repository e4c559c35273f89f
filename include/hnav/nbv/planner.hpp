#pragma once
/// @file
/// The greedy next-best-view loop of thesis ch. 6.4.6 (eq. 6.1–6.2): per articulation candidate (the current
/// state and each object moved alone) the utility map is estimated — cost map (Alg. 6.1) → shortest paths from
/// the robot (Alg. 6.2/6.3) → panoramas at the openings (Alg. 6.5) → integral-image gains (Alg. 6.6) — the best
/// cells are checked with sampled camera orientations (Alg. 6.4), the (articulation state, viewpoint, orientation)
/// maximising U = gain_factor · IG − cost is taken (among views that reach NbvOptions::gain_floor while there
/// are any), its texels are marked observed, and this repeats until no view gains. One loop, two back ends: the GL kernels where the driver has them, the exact CPU references
/// otherwise (the reason is in NbvPlanner::note()).

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/gl/context.hpp"
#include "hnav/nbv/articulation_states.hpp"
#include "hnav/nbv/panorama.hpp"
#include "hnav/nbv/texel_grid.hpp"
#include "hnav/nbv/utility_map.hpp"
#include "hnav/scene/camera.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv {

struct ObservableTexels;  // observable.hpp: what the loop must cover, with a witness view of each texel

/// Everything the loop takes.
struct NbvOptions {
  double camera_height_min = 0.5;  ///< metres above a camera surface: the lowest camera pose
  double camera_height_max = 0.6;  ///< metres: the highest (panoramas lift the surfaces by the middle height)
  int camera_heights = 2;          ///< heights sampled in [min, max] per checked cell (1: the middle)
  int camera_width = 320;          ///< pixels of the robot camera (height from camera_aspect)
  double camera_aspect = 16.0 / 9.0;  ///< width / height (the cupboard's NBVcam)
  int orientations = 16;           ///< viewing directions sampled on the sphere per checked pose, besides the
                                   ///< directions towards each panorama centre
  double max_elevation = 1.2;      ///< radians: sampled directions look at most this far up or down
  int checked_cells = 4;           ///< per candidate: cells checked by Alg. 6.4 — this many of highest estimated
                                   ///< gain, of highest estimated utility among those with a gain, and among all
  std::size_t min_gain = 1;        ///< texels: the loop ends when the best view sees fewer new ones
  bool fallback = true;            ///< with observable texels set (NbvPlanner::setObservable): when no ranked view
                                   ///< reaches the gain floor, look from where unseen observable texels were seen
  int fallback_views = 64;         ///< views the fallback checks per step at most (the cheapest witnesses)
  double gain_floor = 0.05;        ///< a step prefers views that see at least this share of the unseen
                                   ///< observable texels (all unseen texels without setObservable): ranked
                                   ///< views below it send the step to the witness views, and a smaller view is
                                   ///< taken only when no witness view reaches it either; 0: plain U
  double state_margin = 0.1;       ///< utility (metres): a view that moves an object is taken over the best
                                   ///< ranked view that moves none only when its U is higher by more than this
  bool cull_views = true;          ///< views whose frustum holds no front face of a region triangle with an
                                   ///< unseen texel get gain 0 without being rendered (exact: they gain none)
  int new_panoramas = 24;          ///< panoramas a step renders for the first time at most (new articulation
                                   ///< states bring many); the others wait for a later step, and a step that
                                   ///< finds no view renders them all before the loop may end; 0: no limit
  int max_steps = 100;             ///< steps at most
  std::optional<Eigen::Vector2d> start;  ///< robot's start x, y (metres); none: the camera-surface cell nearest
                                         ///< the centre of the camera surfaces
  CandidateOptions candidates;     ///< positions {0, 1}, 128-cell floor grid, inflation cost, c = 0.05 + 0.1 |Δp|
  TexelGridOptions texels;         ///< the regions' texel grids (IG counts texels)
  PanoramaOptions panorama;        ///< face and equirectangular sizes (camera_height is set from the range)
  UtilityMapOptions utility;       ///< window (the robot camera's field of view) and gain_factor

  NbvOptions();
  /// False (with the reason) for an empty or negative height range, sizes out of range or invalid parts.
  bool isValid(std::string* why) const;
  /// The robot camera at `pose` (world ← camera, OpenCV axes) with these intrinsics.
  scene::CameraModel camera(const Eigen::Isometry3d& pose) const;
};

/// Where a step's wall time went (seconds): the parts of the loop, for profiling on slow drivers.
struct NbvStepTimes {
  double states = 0.0;     ///< posing new articulation states: geometry, texel grids, floor and cost maps
  double paths = 0.0;      ///< shortest paths from the robot (Alg. 6.2/6.3), one per candidate evaluated
  double utility = 0.0;    ///< panoramas and utility maps (Alg. 6.5–6.6)
  double checks = 0.0;     ///< checked views (Alg. 6.4 with sampled orientations), the fallback's included
  int candidates = 0;      ///< articulation candidates of the step
  int skipped = 0;         ///< of them, skipped by the gain bound without a utility map
  std::size_t views = 0;   ///< views rendered by Alg. 6.4 (ranked and fallback)
  std::size_t culled = 0;  ///< views given gain 0 without rendering (NbvOptions::cull_views)
  int cells = 0;           ///< ranked cells checked (each with its cameras)
  int panoramas = 0;       ///< panoramas rendered (Alg. 6.5)
  int deferred = 0;        ///< first panoramas put off by NbvOptions::new_panoramas
  std::size_t fallback_views = 0;  ///< witness views of the fallback, rendered or culled
  nlohmann::json toJson() const;
};

/// One step of the plan: s_i = (v_i, p_i) of eq. 6.1 with its gain and costs.
struct NbvStep {
  int articulation = -1;             ///< object moved for this view (-1: none)
  double p = 0.0;                    ///< its new position
  scene::ArticulationState state;    ///< the whole articulation state at this view
  scene::CameraModel camera;         ///< the view (position on a camera surface at camera height, orientation)
  std::size_t gain = 0;              ///< IG(v_i): texels seen for the first time (Alg. 6.4)
  std::uint32_t estimated_gain = 0;  ///< the utility map's gain at the view's cell (Alg. 6.6, panorama pixels)
  double path_cost = 0.0;            ///< dist(v_{i−1}, v_i), inflation of the cells entered included, metres
  double articulation_cost = 0.0;    ///< Σ_a c(p_{i−1}^a, p_i^a)
  double utility = 0.0;              ///< gain_factor · gain − path_cost − articulation_cost
  std::size_t observed = 0;          ///< texels observed after this step
  bool fallback = false;             ///< taken by the fallback (no ranked view reached the floor), not a utility map
  double seconds = 0.0;              ///< wall time of the step (all candidates, check and commit)
  double cpu_seconds = 0.0;          ///< process CPU time of the step (all threads, the driver's included)
  NbvStepTimes times;                ///< the step's wall time by part
  nlohmann::json toJson() const;
};

/// The utility map of one articulation candidate at one step (for pictures and the ground truth).
struct CandidateUtility {
  int articulation = -1;
  double p = 0.0;
  scene::ArticulationState state;
  UtilityMap map;                             ///< gains and U over the floor grid
  std::vector<Eigen::Vector3d> centres;       ///< panorama centres (Alg. 6.5), world metres
  Grid2D<float> cost;                         ///< dist + articulation cost (+inf off camera surfaces / unreachable)
};

/// The greedy loop on one scene. Needs `context` current while it lives (null: CPU references only).
class NbvPlanner {
 public:
  /// Throws InputError for invalid options or a scene without regions of interest, camera surfaces or floor.
  NbvPlanner(const scene::Scene& scene, const NbvOptions& options, gl::Context* context = nullptr);
  ~NbvPlanner();
  NbvPlanner(const NbvPlanner&) = delete;
  NbvPlanner& operator=(const NbvPlanner&) = delete;

  /// One greedy step; nullopt (and nothing changes) when no view gains min_gain texels.
  std::optional<NbvStep> step();
  /// The texels the loop is to cover and where each was found visible (observableTexels() of this planner).
  /// With them and NbvOptions::fallback, a step in which no ranked view reaches the gain floor checks views from
  /// the witnesses of unseen observable texels before it takes a smaller view or the loop gives up; the floor is a
  /// share of the unseen observable texels.
  void setObservable(const ObservableTexels& observable);
  /// Steps until no gain or max_steps; `each` (optional) sees every step as it is taken.
  std::vector<NbvStep> run(const std::function<void(const NbvStep&)>& each = {});

  /// The texel grids (at the start state; regions keep their grids in every state).
  const RoiTexels& roi() const;
  /// Observed texels so far (read back from the GPU on the GL path).
  TexelObservations observations() const;
  /// The utility maps of the last step, one per candidate evaluated (the gain bound skips candidates whose best
  /// possible view — every unseen texel at their cheapest cell — cannot beat the best view found before them).
  const std::vector<CandidateUtility>& lastUtilities() const;
  /// The current articulation state and robot position (x, y, metres).
  const scene::ArticulationState& state() const;
  Eigen::Vector2d robot() const;
  /// The floor grid's frame (shared by every candidate's maps).
  const MapFrame& frame() const;
  /// Per cell at `state`: 1 where a camera surface lies under the cell centre and the cost map is finite.
  GridMask cameraCells(const scene::ArticulationState& state);
  /// "gl" or "cpu".
  const std::string& implementation() const;
  /// "" or why a CPU reference replaced a GL kernel.
  const std::string& note() const;
  const NbvOptions& options() const;
  const scene::Scene& scene() const;

  /// IG of each camera at `state` against the committed observations (nothing is committed).
  std::vector<std::size_t> gains(const scene::ArticulationState& state, const std::vector<scene::CameraModel>& cameras);
  /// Per camera at `state`: 0 where it cannot gain a texel against the committed observations (no front face of
  /// a region triangle with an unseen texel in its frustum) — the views NbvOptions::cull_views leaves unrendered.
  std::vector<std::uint8_t> mayGain(const scene::ArticulationState& state,
                                    const std::vector<scene::CameraModel>& cameras);
  /// The cameras the loop checks at a cell: each sampled height × (towards each panorama centre of `state`, then
  /// the sampled directions).
  std::vector<scene::CameraModel> camerasAt(const scene::ArticulationState& state, Cell cell);
  /// The state `from` and each state where one object moves to one of the candidate positions (the loop's
  /// candidates from `from`).
  std::vector<scene::ArticulationState> candidateStates(const scene::ArticulationState& from) const;
  /// dist from the robot's start (at the start state, or its nearest free cell) over `state`'s cost map.
  Grid2D<float> startDistances(const scene::ArticulationState& state);
  /// The posed geometry, texel grids and camera-surface heights of `state` (cached).
  const scene::PosedGeometry& geometry(const scene::ArticulationState& state);
  const RoiTexels& roiAt(const scene::ArticulationState& state);
  /// World z of the camera surface under each cell (NaN: none).
  const Grid2D<float>& surfaceHeights(const scene::ArticulationState& state);
  /// The floor cell of world x, y (clamped to the grid).
  Cell cellOf(const Eigen::Vector2d& xy) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Viewing directions on the unit sphere (a Fibonacci lattice of `count` points with |elevation| ≤
/// max_elevation), deterministic.
std::vector<Eigen::Vector3d> sampleDirections(int count, double max_elevation);

/// The camera pose at `eye` looking along `direction` (world z up, OpenCV axes: x right, y down).
Eigen::Isometry3d lookAlong(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction);

}  // namespace hnav::nbv
