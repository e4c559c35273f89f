#pragma once
// What every binding file shares: JSON → Python objects, numpy arrays ↔ points, and Record<T>, which binds an
// Options or Summary struct as a Python class with keyword arguments, to_dict() and a readable repr.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace hnav::python {

namespace py = pybind11;

/// The JSON document as Python objects (dict, list, str, int, float, bool, None), as json.loads would give.
py::object toPython(const nlohmann::json& json);

/// The rows of an (n, 2) float array (or any sequence of pairs) as points; throws InputError(source) for another
/// shape or a value that is not finite.
std::vector<Eigen::Vector2d> pointsFromArray(const py::handle& array, const std::string& source);

/// One point from a pair of numbers (a tuple, list or array of 2); throws InputError(source) otherwise.
Eigen::Vector2d pointFrom(const py::handle& pair, const std::string& source);

/// Points as an (n, 2) float64 array.
py::array_t<double> pointsToArray(const std::vector<Eigen::Vector2d>& points);

/// Integers as a 1-D int64 array.
py::array_t<std::int64_t> indicesToArray(const std::vector<int>& values);

/// Binds struct T as a Python class whose fields are listed once: each becomes an attribute, a keyword of the
/// constructor (unknown keywords raise TypeError) and an entry of to_dict(). Summaries use readonly() fields;
/// their to_dict() is usually the library's own toJson() instead (json_to_dict).
template <class T>
class Record {
 public:
  Record(py::handle scope, const char* name, const char* doc)
      : cls_(scope, name, doc), names_(std::make_shared<std::vector<std::string>>()) {}

  /// A read-write field.
  template <class M>
  Record& field(const char* name, M T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    names_->push_back(name);
    return *this;
  }
  /// A read-write attribute through a getter and a setter (enums as strings, nested values).
  template <class Get, class Set>
  Record& property(const char* name, Get get, Set set, const char* doc) {
    cls_.def_property(name, get, set, doc);
    names_->push_back(name);
    return *this;
  }
  /// A read-only field (summaries).
  template <class M>
  Record& readonly(const char* name, M T::*member, const char* doc) {
    cls_.def_readonly(name, member, doc);
    names_->push_back(name);
    return *this;
  }
  /// A read-only attribute through a getter (arrays made from vectors).
  template <class Get>
  Record& computed(const char* name, Get get, const char* doc) {
    cls_.def_property_readonly(name, get, doc);
    names_->push_back(name);
    return *this;
  }

  /// Adds __init__(**kwargs), to_dict() (every field, nested records as dicts) and __repr__; returns the class.
  /// With `json` (summaries, which only the library makes): no constructor, and to_dict() is json(self)
  /// converted (a summary's toJson(): the CLI's JSON).
  template <class Json = std::nullptr_t>
  py::class_<T>& finish(Json json = nullptr) {
    auto names = names_;
    if constexpr (std::is_same_v<Json, std::nullptr_t>) {
      defineKeywordInit(names);
      cls_.def("to_dict", [names](const py::object& self) { return fieldsToDict(self, *names); },
               "Every field by name (nested options as dicts).");
    } else {
      cls_.def("to_dict", [json](const T& self) { return toPython(json(self)); },
               "The library's JSON of this object (what the CLI prints with --json), as Python objects.");
    }
    const std::string type_name = py::str(cls_.attr("__name__"));
    cls_.def("__repr__", [names, type_name](const py::object& self) {
      std::string text = type_name + "(";
      for (std::size_t i = 0; i < names->size(); ++i) {
        if (i > 0) text += ", ";
        const py::object value = self.attr((*names)[i].c_str());
        // Arrays (trajectories, descriptors) show their shape only.
        const std::string shown = py::isinstance<py::array>(value) ? "array" + std::string(py::str(value.attr("shape")))
                                                                    : std::string(py::repr(value));
        text += (*names)[i] + "=" + shown;
      }
      return text + ")";
    });
    return cls_;
  }

 private:
  /// __init__(**kwargs): each keyword sets the field of that name (TypeError for any other).
  void defineKeywordInit(const std::shared_ptr<std::vector<std::string>>& names) {
    cls_.def(py::init([names](const py::kwargs& kwargs) {
               auto value = std::make_unique<T>();
               py::object self = py::cast(value.get(), py::return_value_policy::reference);
               for (const auto& [key, item] : kwargs) {
                 const std::string k = py::str(key);
                 if (std::find(names->begin(), names->end(), k) == names->end()) {
                   throw py::type_error("unexpected keyword argument '" + k + "'");
                 }
                 py::setattr(self, key, item);
               }
               return value;
             }),
             "Keyword arguments set the fields of the same names; the others keep their defaults.");
  }

  static py::dict fieldsToDict(const py::object& self, const std::vector<std::string>& names) {
    py::dict out;
    for (const std::string& name : names) {
      py::object value = self.attr(name.c_str());
      if (py::hasattr(value, "to_dict")) value = value.attr("to_dict")();
      out[name.c_str()] = value;
    }
    return out;
  }

  py::class_<T> cls_;
  std::shared_ptr<std::vector<std::string>> names_;
};

/// A Python object from a path-like (str or os.PathLike) as a string.
std::string pathString(const py::handle& path);

}  // namespace hnav::python
