#pragma once
/// @file
/// What `hnav nbv cost-map` does: a scene file at an articulation state → its floor grid and cost map (Alg. 6.1 on
/// the GPU, or the exact CPU reference), pictures of both and a JSON summary with JFA's error against the exact map.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/gl/context.hpp"
#include "hnav/nbv/cost_map.hpp"
#include "hnav/nbv/obstacle_map.hpp"

namespace hnav::nbv {

/// One cost-map run.
struct CostMapJob {
  std::filesystem::path scene_file;      ///< any format loadScene reads
  std::vector<std::string> articulate;   ///< "NAME=P" assignments; the other objects stay at 0 (closed)
  ObstacleMapOptions obstacles;
  CostMapOptions cost;
  std::filesystem::path out;             ///< directory for obstacles.png, distance.png, cost.png, cost_map.json

  /// False (with the reason) for an empty scene path or output directory, or invalid map options.
  bool isValid(std::string* why) const;
};

/// Runs the job: the cost map on `context` (Alg. 6.1) when given, else the CPU reference only. Pictures have north
/// (grid row height − 1) at the top: obstacles black on white; distance grey (white = farthest); cost black on
/// obstacles, dark red where lethal, grey from dark (edge_cost) to white (0). Returns what cost_map.json holds.
/// Throws InputError for a bad scene file, assignment or options.
nlohmann::json runCostMapJob(const CostMapJob& job, const gl::Context* context);

}  // namespace hnav::nbv
