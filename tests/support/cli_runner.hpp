#pragma once
// Runs the hnav binary in a shell and captures its exit code, stdout and stderr (for CLI tests).

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hnav::testing {

/// What one run of the CLI produced.
struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// The number of lines (newlines) in s: the CLI's error contract is one line.
inline int countLines(const std::string& s) {
  int n = 0;
  for (const char c : s) n += c == '\n';
  return n;
}

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `hnav <args>` (args are passed to /bin/sh as written) with stdin closed.
inline CliResult runCli(const std::string& args, const std::filesystem::path& scratch) {
  std::filesystem::create_directories(scratch);
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command = std::string("'") + HNAV_CLI_PATH + "' " + args + " </dev/null >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out);
  result.err = slurp(err);
  return result;
}

}  // namespace hnav::testing
