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

/// For Options::isValid(): true when `value` is finite and lo ≤ value ≤ hi (lo < value when `lo_open`);
/// otherwise false with "<name> must be a finite number in [lo, hi]" in *why (when why is not null).
bool checkRange(double value, double lo, double hi, const char* name, std::string* why, bool lo_open = false);

/// Validates `options` once at a library entry point: throws InputError(source, reason) when
/// !options.isValid(&reason). `source` names the options for the message ("simulator options", "--scale" …).
template <class Options>
void requireValid(const Options& options, const std::string& source) {
  std::string why;
  if (!options.isValid(&why)) throw InputError(source, why);
}

}  // namespace hnav
