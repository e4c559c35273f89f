#include "hnav/core/error.hpp"

#include <cmath>
#include <sstream>

namespace hnav {
namespace {

std::string formatInputError(const std::string& source, const std::string& detail, int line) {
  // Built with append() only: GCC 12 reports a false -Wrestrict for chained operator+ on strings.
  std::string text;
  text.append(source);
  if (line > 0) text.append(":").append(std::to_string(line));
  text.append(": ").append(detail);
  return text;
}

}  // namespace

InputError::InputError(std::string source, std::string detail, int line)
    : std::runtime_error(formatInputError(source, detail, line)),
      source_(std::move(source)),
      detail_(std::move(detail)),
      line_(line) {}

bool checkRange(double value, double lo, double hi, const char* name, std::string* why, bool lo_open) {
  const bool above = lo_open ? value > lo : value >= lo;
  if (std::isfinite(value) && above && value <= hi) return true;
  if (why != nullptr) {
    std::ostringstream text;
    text << name << " must be a finite number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "], not " << value;
    *why = text.str();
  }
  return false;
}

}  // namespace hnav
