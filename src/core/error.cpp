#include "hnav/core/error.hpp"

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

}  // namespace hnav
