#pragma once
/// @file
/// Pictures of exploration runs: the final map with trajectory, graph and tour (the run's summary picture), and
/// a FrameRecorder that writes the robot's map every few decisions as a numbered PNG sequence (`--frames`), with
/// the frontiers it could choose from and the one it chose.

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "hnav/explore/simulator.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {

/// Pixels per map cell that make a picture of `map` about 1200 pixels wide (clamped to 0.5..8).
double runPictureScale(const OccupancyGrid& map);

/// Writes the final map of `run` with its trajectory (start and end marked), `graph` and the tour `walk` (node
/// indices; may be empty) as a PNG.
void saveRunPicture(const SimulationSummary& run, const TopoMetricGraph& graph, const std::vector<int>& walk,
                    const std::filesystem::path& png);

/// Writes `map` with `graph` over it and a scale bar as a PNG (the picture of a generated map).
void saveGraphPicture(const OccupancyGrid& map, const TopoMetricGraph& graph, const std::filesystem::path& png);

/// Writes a graph over its map for a person to review as a PNG: nodes (explore blue, skip red) with their ids,
/// edges, a legend and, when grid_m > 0, a coordinate grid every grid_m metres to read positions off.
void saveGraphReviewPicture(const OccupancyGrid& map, const TopoMetricGraph& graph, double grid_m,
                            const std::filesystem::path& png);

/// Writes `dir`/frame_00000.png, frame_00001.png … at every `every`-th decision (and the last one): the robot's map,
/// the trajectory so far, the graph (when given), every candidate frontier and the chosen goal.
class FrameRecorder final : public SimulationObserver {
 public:
  /// Creates `dir`. `graph` may be nullptr (greedy runs); it must outlive the recorder. `every` ≥ 1.
  FrameRecorder(std::filesystem::path dir, int every, const TopoMetricGraph* graph);
  void onDecision(const DecisionSnapshot& snapshot) override;
  /// Number of frames written so far.
  int framesWritten() const noexcept { return written_; }

 private:
  std::filesystem::path dir_;
  int every_;
  const TopoMetricGraph* graph_;
  int written_ = 0;
};

}  // namespace hnav::explore
