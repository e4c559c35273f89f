#include "hnav/explore/noise_oracle.hpp"

#include <limits>
#include <stdexcept>

#include "hnav/core/error.hpp"
#include "hnav/explore/map_metric.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {

NoiseOracle parseNoiseOracle(const std::string& name) {
  if (name == "none") return NoiseOracle::kNone;
  if (name == "first-tour") return NoiseOracle::kFirstTour;
  if (name == "positions") return NoiseOracle::kNodePositions;
  throw InputError("noise oracle", "unknown noise oracle '" + name + "' (none, first-tour or positions)");
}

std::string noiseOracleName(NoiseOracle oracle) {
  switch (oracle) {
    case NoiseOracle::kNone:
      return "none";
    case NoiseOracle::kFirstTour:
      return "first-tour";
    case NoiseOracle::kNodePositions:
      return "positions";
  }
  return "none";
}

void TourGuided::setNoiseOracle(TopoMetricGraph reference, NoiseOracle oracle) {
  if (reference.numNodes() != graph_.numNodes()) {
    throw std::logic_error("TourGuided::setNoiseOracle: the reference has another node count");
  }
  reference_ = std::move(reference);
  oracle_ = oracle;
}

void TourGuided::planFirstTourOnReference(const DecisionInput& input) {
  // begin() as it would run on the noise-free sketch: its nodes' cells, its start node, its band and lines.
  const auto& md = input.map.geometry().metadata();
  FrontierAssigner placed(input.map.width(), input.map.height(), md.resolution,
                          Eigen::Vector2d(md.origin.x, md.origin.y), options_.assignment_resolution_m,
                          reference_->positions());
  placed.update(input.map);
  start_node_ = placed.nodeOf(input.robot_cell);
  if (start_node_ < 0) {
    double best = std::numeric_limits<double>::infinity();
    for (int v = 0; v < reference_->numNodes(); ++v) {
      const double d = (reference_->nodes()[v].position - input.robot).norm();
      if (d < best) best = d, start_node_ = v;
    }
  }
  TopoMetricGraph planning = *reference_;
  if (options_.map_metric) {
    GridMask open = placed.coarseTraversable(input.map);
    if (options_.map_metric_band_m > 0.0) {
      const GridMask band = sketchBand(*reference_, input.map.geometry(), placed.factor(), placed.coarseWidth(),
                                       placed.coarseHeight(), options_.map_metric_band_m);
      closeUnknownOutsideBand(open, input.map, band, placed.factor());
    }
    std::vector<int> all(static_cast<std::size_t>(reference_->numNodes()));
    for (int v = 0; v < reference_->numNodes(); ++v) all[static_cast<std::size_t>(v)] = v;
    planning = mapMetricGraph(*reference_, mapNodeDistances(open, placed.nodeCells(), all, placed.coarseResolution()),
                              options_.map_metric_sketch_factor);
  }
  const AllPairsShortestPaths paths = planning.completeToClique();
  setTour(planTour(planning, paths, start_node_, planning.exploreNodes(), options_.tour), paths);
  initial_tour_ = tour_;
  last_check_s_ = last_replan_s_ = input.time_s;
}

}  // namespace hnav::explore
