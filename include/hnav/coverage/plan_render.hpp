#pragma once
/// @file
/// Pictures of a coverage plan (ch. 5.7, Fig. 5.5–5.7): the scene's occupied voxels as cubes (grey, lighter
/// higher up), the ROI voxels green where a chosen pose sees them and red where none does, and at every viewing
/// pose the robot's collision shapes as boxes (blue) with its camera's frustum (yellow edges). Drawn with headless
/// GLES 3.2 (hnav::gl through the scene renderer), or the Embree ray caster where no GL context can be made.

#include "hnav/coverage/planner.hpp"
#include "hnav/scene/pose.hpp"
#include "hnav/scene/render_job.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace hnav::coverage {

/// How the plan is drawn.
struct PlanRenderOptions {
  int width = 960, height = 720;  ///< pixels of each picture
  double fov = 0.9;               ///< horizontal field of view of the picture cameras (rad)
  /// The cut-away picture leaves out the voxels (ROI included) more than this above the floor (m), so that the
  /// insides of low cupboards show from above.
  double cut_height = 0.6;
  double frustum_depth = 0.25;  ///< m: how far the drawn frusta reach
  std::string camera_link = "CameraTop_optical_frame";  ///< the link the poses' cameras are (places the robot)
  CameraModel camera;  ///< the head camera, for the frusta's field of view
  scene::RendererKind renderer = scene::RendererKind::kAuto;  ///< auto: GL, else the ray caster
  bool isValid(std::string* why = nullptr) const;
};

/// What renderPlan() did.
struct PlanRenderSummary {
  std::string renderer;         ///< "gl (<GL_RENDERER>)" or "raycast (Embree)"
  std::string fallback_reason;  ///< why GL was not used ("" when it was)
  std::vector<std::filesystem::path> files;
  nlohmann::json toJson() const;
};

/// The triangles of the plan's picture: voxel cubes (those above `max_height` m over the floor left out), robot
/// boxes and frusta at every pose. Object ids: 1 scene, 2 covered ROI, 3 uncovered ROI, 4 robot, 5 frustum.
/// `open_towards` (x, y; zero: none) opens the scene like a doll's house for an oblique view from that side: scene
/// voxels within 0.2 m of the occupied region's outer faces that face that way are left out (ROI voxels never), so
/// the outer walls nearest the eye do not hide the room.
scene::PosedGeometry planGeometry(const SceneMap& map, const CoveragePlan& plan, const RobotModel& model,
                                  const PlanRenderOptions& options,
                                  double max_height = std::numeric_limits<double>::infinity(),
                                  const Eigen::Vector2d& open_towards = Eigen::Vector2d::Zero());

/// Writes `overview.png` (oblique, whole scene, the outer walls on the eye's side opened) and `cutaway.png` (steeply from above, cut at cut_height) into
/// `dir`, atomically. Throws InputError("plan render options") for invalid options.
PlanRenderSummary renderPlan(const SceneMap& map, const CoveragePlan& plan, const RobotModel& model,
                             const PlanRenderOptions& options, const std::filesystem::path& dir);

}  // namespace hnav::coverage
