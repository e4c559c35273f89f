// hnav._hnav: the compiled part of the Python package hnav (python/hnav/__init__.py re-exports it). One submodule
// per system that is built; hnav's InputError becomes hnav.InputError (a ValueError) with source, line and detail.

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "hnav/core/error.hpp"

namespace py = pybind11;

namespace {

/// Raises `type` with the message of `error` and its parts as attributes (line None when unknown).
void raiseInputError(const py::object& type, const hnav::InputError& error) {
  py::object instance = type(error.what());
  instance.attr("source") = error.source();
  instance.attr("file") = error.source();
  instance.attr("line") = error.line() > 0 ? py::object(py::int_(error.line())) : py::object(py::none());
  instance.attr("detail") = error.detail();
  PyErr_SetObject(type.ptr(), instance.ptr());
}

}  // namespace

PYBIND11_MODULE(_hnav, m) {
  m.doc() = "hnav's library for Python: tsp, map, explore, directions and features (those that are built)";
  // Kept for the process's lifetime, as the module is (pybind11's idiom for custom exception types).
  static py::exception<hnav::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input (a file, an option, an array): str(e) is 'source:line: detail'; e.source (= e.file), e.line "
      "(None when unknown) and e.detail hold the parts.";
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const hnav::InputError& e) {
      raiseInputError(input_error, e);
    }
  });
  py::list systems;
  hnav::python::bindMap(m);
  systems.append("map");
#ifdef HNAV_HAVE_TSP
  hnav::python::bindTsp(m);
  systems.append("tsp");
#endif
#ifdef HNAV_HAVE_EXPLORE
  hnav::python::bindExplore(m);
  systems.append("explore");
#endif
#ifdef HNAV_HAVE_FEATURES
  hnav::python::bindFeatures(m);
  systems.append("features");
#endif
#ifdef HNAV_HAVE_DIRECTIONS
  hnav::python::bindDirections(m);
  systems.append("directions");
#endif
  m.attr("systems") = systems;
  m.attr("__version__") = HNAV_VERSION;
}
