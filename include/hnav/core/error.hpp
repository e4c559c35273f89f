#pragma once
/// @file
/// Errors for bad input. Every parser and every public entry point that takes user data throws InputError with
/// the file (or other source) and, where known, the line, so the CLI can print one clear line and exit 1.

#include <stdexcept>
#include <string>

namespace hnav {

/// Bad input: a file or value that cannot be used as given (missing, malformed, inconsistent, out of range).
/// what() reads "source:line: detail" (or "source: detail" when the line is unknown).
class InputError : public std::runtime_error {
 public:
  /// @param source the file path or other name of the input ("--start", "graph" …)
  /// @param detail what is wrong, in words a user can act on
  /// @param line 1-based line in the source, 0 when unknown
  InputError(std::string source, std::string detail, int line = 0);

  const std::string& source() const noexcept { return source_; }
  const std::string& detail() const noexcept { return detail_; }
  int line() const noexcept { return line_; }

 private:
  std::string source_;
  std::string detail_;
  int line_;
};

}  // namespace hnav
