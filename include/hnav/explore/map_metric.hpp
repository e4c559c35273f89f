#pragma once
/// @file
/// The tour's metric from the map as it becomes known (TourGuidedOptions::map_metric): node-to-node path lengths
/// on the coarse assignment grid with unknown cells free and known walls blocked, so an unseen hall costs its
/// straight crossing however a person's lines zigzag across it, and a wall once seen is walked round.

#include <vector>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::explore {

/// Path lengths in metres between graph nodes on `open` (1 = traversable; cells of `cell_m` metres): one
/// Dijkstra from the cell of each node in `sources` (indices into `node_cells`). Entry (a, b) is finite when a or
/// b is a source and a path joins their cells; +inf otherwise (two non-sources, a node on a blocked cell, no
/// path). Symmetric. Throws std::logic_error for a source index outside node_cells.
Eigen::MatrixXd mapNodeDistances(const GridMask& open, const std::vector<Cell>& node_cells,
                                 const std::vector<int>& sources, double cell_m);

/// The graph the tour is planned on under map_metric: the nodes of `sketch`, an edge between every two nodes
/// whose entry in `map_distance` is finite (that length), and the sketch's own edges only between pairs with no
/// finite entry (so a node the map cannot reach keeps the person's lines). With `sketch_factor` ≥ 1 a map edge
/// is the sketch's shortest path between its ends instead, bounded to [map, sketch_factor · map] (the person
/// knows where the walls are that the map has not seen yet, the map bounds how wrong the lines can be); 0: the
/// map's length. Throws std::logic_error when the matrix is not numNodes() square or the factor is in (0, 1).
TopoMetricGraph mapMetricGraph(const TopoMetricGraph& sketch, const Eigen::MatrixXd& map_distance,
                               double sketch_factor = 0.0);

/// Where the person's drawing says the building is (TourGuidedOptions::map_metric_band_m): 1 on every cell of a
/// coarse grid (`factor` cells of `geometry` per side, `coarse_width` × `coarse_height`) within `band_m` metres of
/// a node or a line of `sketch`. Unknown space far from every line is most likely outside the building (the gap
/// between two wings), which unknown-as-free would let a tour cross. Throws std::logic_error for band_m ≤ 0 or
/// a factor < 1.
GridMask sketchBand(const TopoMetricGraph& sketch, const OccupancyGrid& geometry, int factor, int coarse_width,
                    int coarse_height, double band_m);

/// True when some fine cell of `map` inside coarse cell (cx, cy) (`factor` fine cells per side) is known.
bool coarseCellObserved(const LogOddsMap& map, int cx, int cy, int factor);

/// Closes, in `open` (coarse cells of `factor` fine cells of `map` per side), every cell outside `band` whose fine
/// cells are all still unknown: unknown space counts as free only where the sketch makes it plausible, space
/// seen free counts as free anywhere. Throws std::logic_error when the sizes do not match.
void closeUnknownOutsideBand(GridMask& open, const LogOddsMap& map, const GridMask& band, int factor);

}  // namespace hnav::explore
