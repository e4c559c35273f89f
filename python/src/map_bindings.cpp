// hnav.map: OccupancyGrid as hnav.map.Map with its cells as a numpy array, loadMap/saveMap (core).

#include <cstring>

#include "bindings.hpp"
#include "convert.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/map_info.hpp"
#include "hnav/core/occupancy_grid.hpp"

namespace hnav::python {
namespace {

/// A map from an int8-convertible (height, width) array of nav_msgs values (row 0 at the bottom).
OccupancyGrid mapFromArray(const py::handle& cells, double resolution, const py::handle& origin) {
  const auto a = py::array_t<std::int8_t, py::array::c_style | py::array::forcecast>::ensure(cells);
  if (!a || a.ndim() != 2 || a.shape(0) < 1 || a.shape(1) < 1) {
    throw InputError("grid", "must be a non-empty (height, width) array of cell values (-1, 0..100)");
  }
  if (a.shape(0) > 1000000 || a.shape(1) > 1000000 || a.size() > (py::ssize_t{1} << 31)) {
    throw InputError("grid", "is too large (at most 10^6 cells a side, 2^31 in all)");
  }
  MapMetadata metadata;
  metadata.resolution = resolution;
  const auto o = py::array_t<double, py::array::forcecast>::ensure(origin);
  if (!o || o.ndim() != 1 || (o.size() != 2 && o.size() != 3)) {
    throw InputError("origin", "must be (x, y) or (x, y, yaw) in metres and radians");
  }
  metadata.origin = {o.at(0), o.at(1), o.size() == 3 ? o.at(2) : 0.0};
  OccupancyGrid grid(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)), metadata);
  std::memcpy(grid.cells().data().data(), a.data(), static_cast<std::size_t>(a.size()));
  return grid;
}

/// The cells as a writable (height, width) int8 view that keeps the map alive.
py::array cellView(py::object self) {
  auto& grid = self.cast<OccupancyGrid&>();
  const py::ssize_t w = grid.width(), h = grid.height();
  return py::array_t<std::int8_t>({h, w}, {w, py::ssize_t{1}}, grid.cells().data().data(), self);
}

}  // namespace

void bindMap(py::module_& parent) {
  py::module_ m = parent.def_submodule("map", "Occupancy grids in the ROS map_server format (YAML + PGM/PNG).");
  py::class_<OccupancyGrid>(m, "Map",
                            "An occupancy grid: cells -1 unknown, 0 free, 100 occupied (1..99 graded), column x, row y "
                            "with row 0 at the bottom (ROS), a resolution in metres per cell and an origin pose.")
      .def(py::init(&mapFromArray), py::arg("grid"), py::arg("resolution") = 0.05,
           py::arg("origin") = py::make_tuple(0.0, 0.0, 0.0),
           "A map from a (height, width) array of cell values (row 0 at the bottom), metres per cell and the "
           "origin (x, y[, yaw]) of the lower-left corner.")
      .def_property_readonly("width", &OccupancyGrid::width, "Cells along x.")
      .def_property_readonly("height", &OccupancyGrid::height, "Cells along y.")
      .def_property_readonly("resolution", &OccupancyGrid::resolution, "Metres per cell.")
      .def_property_readonly(
          "origin",
          [](const OccupancyGrid& g) {
            const Pose2& o = g.metadata().origin;
            return py::make_tuple(o.x, o.y, o.theta);
          },
          "(x, y, yaw) of the lower-left cell's lower-left corner, metres and radians.")
      .def_property_readonly("grid", &cellView,
                             "The cells as a writable (height, width) int8 array sharing the map's memory; row 0 "
                             "is the bottom of the map (flip it, e.g. numpy.flipud, to show it as an image).")
      .def(
          "world_to_cell",
          [](const OccupancyGrid& g, const py::object& point) -> py::object {
            const auto cell = g.worldToCell(pointFrom(point, "point"));
            if (!cell) return py::none();
            return py::make_tuple(cell->x, cell->y);
          },
          py::arg("point"), "The cell (x, y) containing a world point (metres), None outside the grid.")
      .def(
          "cell_to_world",
          [](const OccupancyGrid& g, int x, int y) {
            const Eigen::Vector2d p = g.cellToWorld({x, y});
            return py::make_tuple(p.x(), p.y());
          },
          py::arg("x"), py::arg("y"), "The world position (metres) of a cell's centre.")
      .def(
          "save",
          [](const OccupancyGrid& g, const py::object& path) {
            return saveMap(g, pathString(path)).string();
          },
          py::arg("path"), "Writes <stem>.yaml and <stem>.pgm as map_saver does; returns the YAML path.")
      .def("to_dict", [](const OccupancyGrid& g) { return toPython(mapInfoJson(g)); },
           "Size, resolution, origin and free/occupied/unknown counts (hnav map info --json).")
      .def("__repr__", [](const OccupancyGrid& g) {
        return "hnav.map.Map(" + std::to_string(g.width()) + " x " + std::to_string(g.height()) + " cells at " +
               std::to_string(g.resolution()) + " m)";
      });
  m.def(
      "load", [](const py::object& path) { return loadMap(pathString(path)); }, py::arg("path"),
      "Reads a map_server YAML file and its image; bad files raise hnav.InputError naming the file and key.");
}

}  // namespace hnav::python
