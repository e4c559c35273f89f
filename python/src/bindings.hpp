#pragma once
// The submodules of hnav._hnav, one binding function per system (module.cpp calls those that are built).

#include <pybind11/pybind11.h>

namespace hnav::python {

/// hnav.map: occupancy grids in the map_server format (core).
void bindMap(pybind11::module_& m);
/// hnav.tsp: TspSolver on points or a cost matrix.
void bindTsp(pybind11::module_& m);
/// hnav.explore: topo-metric graphs, simulated exploration runs and the Table 3.1 benchmark.
void bindExplore(pybind11::module_& m);
/// hnav.features: keypoints and RGB-D descriptors on numpy images.
void bindFeatures(pybind11::module_& m);
/// hnav.directions: walking maps from OSM, routes and their descriptions.
void bindDirections(pybind11::module_& m);

}  // namespace hnav::python
