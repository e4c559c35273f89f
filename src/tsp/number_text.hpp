#pragma once
// Internal: numbers in error messages, with all 17 significant digits so that a rejected value reads back exactly.

#include <sstream>
#include <string>

namespace hnav::tsp::detail {

inline std::string numberText(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace hnav::tsp::detail
