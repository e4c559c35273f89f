#pragma once
// What hnav.explore's two binding files share.

#include "convert.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::python {

/// Binds hnav.explore.SimulatorOptions and hnav.explore.TourOptions into `m`.
void bindExploreOptions(py::module_& m);

}  // namespace hnav::python
