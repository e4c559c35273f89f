#pragma once
// Number formatting shared by the demo's sections.

#include <sstream>
#include <string>

namespace hnav::demo {

/// `value` with exactly `digits` digits after the decimal point.
inline std::string fixed(double value, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << value;
  return s.str();
}

}  // namespace hnav::demo
