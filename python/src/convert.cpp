// JSON to Python objects and numpy conversions shared by every binding file.

#include "convert.hpp"

#include <cmath>

#include "hnav/core/error.hpp"

namespace hnav::python {

py::object toPython(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(json.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(json.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(json.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(json.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& item : json) out.append(toPython(item));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : json.items()) out[py::str(key)] = toPython(item);
      return out;
    }
    case nlohmann::json::value_t::binary:
      break;
  }
  return py::bytes(std::string(json.get_binary().begin(), json.get_binary().end()));
}

std::vector<Eigen::Vector2d> pointsFromArray(const py::handle& array, const std::string& source) {
  // ensure() gives an empty array (and no Python error) when the object does not convert.
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || a.ndim() != 2 || a.shape(1) != 2) {
    throw InputError(source, "must be an (n, 2) array of x, y values");
  }
  std::vector<Eigen::Vector2d> points(static_cast<std::size_t>(a.shape(0)));
  auto view = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    if (!std::isfinite(view(i, 0)) || !std::isfinite(view(i, 1))) {
      throw InputError(source, "row " + std::to_string(i) + " is not finite");
    }
    points[static_cast<std::size_t>(i)] = {view(i, 0), view(i, 1)};
  }
  return points;
}

Eigen::Vector2d pointFrom(const py::handle& pair, const std::string& source) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(pair);
  if (!a || a.size() != 2 || a.ndim() != 1) throw InputError(source, "must be a pair of numbers (x, y)");
  const Eigen::Vector2d p(a.at(0), a.at(1));
  if (!p.allFinite()) throw InputError(source, "must be finite");
  return p;
}

py::array_t<double> pointsToArray(const std::vector<Eigen::Vector2d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    view(static_cast<py::ssize_t>(i), 0) = points[i].x();
    view(static_cast<py::ssize_t>(i), 1) = points[i].y();
  }
  return out;
}

py::array_t<std::int64_t> indicesToArray(const std::vector<int>& values) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(values.size()));
  auto view = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) view(static_cast<py::ssize_t>(i)) = values[i];
  return out;
}

std::string pathString(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

}  // namespace hnav::python
