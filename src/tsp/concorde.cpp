#include "hnav/tsp/concorde.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/tsp/tsplib.hpp"

namespace hnav::tsp {
namespace {

/// The number after `label` on the first line that starts with it (leading blanks allowed).
std::optional<double> numberAfter(std::string_view text, std::string_view label) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (line.substr(0, label.size()) == label) {
      const std::string rest(line.substr(label.size()));
      char* stop = nullptr;
      const double v = std::strtod(rest.c_str(), &stop);
      if (stop == rest.c_str() || !std::isfinite(v)) return std::nullopt;
      return v;
    }
    pos = end + 1;
  }
  return std::nullopt;
}

/// A fresh private directory under the system's temporary directory, removed with everything in it.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "hnav-concorde-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw InputError(pattern, std::string("cannot create a temporary directory: ") + std::strerror(errno));
    }
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

/// Starts `argv` in `dir` with stdout and stderr to files there; returns the child's pid. Throws InputError (source
/// argv[0]) when exec fails, with the reason the child reports through a close-on-exec pipe.
pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& dir) {
  const std::string out_path = (dir / "stdout.txt").string();
  const std::string err_path = (dir / "stderr.txt").string();
  const std::string dir_path = dir.string();
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) throw InputError(argv[0], std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(report[0]);
    ::close(report[1]);
    throw InputError(argv[0], std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {  // child: async-signal-safe calls only
    int error = 0;
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int in = ::open("/dev/null", O_RDONLY);
    if (out < 0 || err < 0 || in < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0 || ::dup2(in, 0) < 0 ||
        ::chdir(dir_path.c_str()) != 0) {
      error = errno;
    } else {
      ::execv(args[0], args.data());
      error = errno;
    }
    [[maybe_unused]] const ssize_t written = ::write(report[1], &error, sizeof error);
    ::_exit(127);
  }
  ::close(report[1]);
  int error = 0;
  const ssize_t got = ::read(report[0], &error, sizeof error);
  ::close(report[0]);
  if (got == static_cast<ssize_t>(sizeof error)) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    throw InputError(argv[0], std::string("cannot run it: ") + std::strerror(error));
  }
  return pid;
}

/// The first line of a file (for error messages), at most 200 characters.
std::string firstLine(const std::filesystem::path& path) {
  std::string text;
  try {
    text = readFile(path, 1 << 16);
  } catch (const InputError&) {
    return {};
  }
  const std::size_t end = std::min(text.find('\n'), std::size_t{200});
  return text.substr(0, end);
}

}  // namespace

double largestCost(const TspProblem& problem) {
  double largest = 0.0;
  for (int i = 0; i < problem.size(); ++i)
    for (int j = 0; j < problem.size(); ++j) largest = std::max(largest, problem.cost(i, j));
  return largest;
}

ConcordeRun parseConcordeOutput(std::string_view text, const std::string& source) {
  ConcordeRun run;
  const auto length = numberAfter(text, "Optimal Solution:");
  if (!length) throw InputError(source, "its output has no 'Optimal Solution: <length>' line");
  const auto time = numberAfter(text, "Total Running Time:");
  if (!time) throw InputError(source, "its output has no 'Total Running Time: <seconds>' line");
  run.length = *length;
  run.reported_seconds = *time;
  return run;
}

bool isExecutableFile(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

ConcordeRun runConcorde(const std::filesystem::path& binary, const TspProblem& problem, double time_limit_s) {
  const std::string source = binary.string();
  if (!isExecutableFile(binary)) throw InputError(source, "not an executable file (--concorde)");
  if (!problem.symmetric()) throw InputError(problem.name(), "Concorde solves symmetric instances only");
  if (!problem.integerCosts()) throw InputError(problem.name(), "Concorde takes integer costs only");
  if (largestCost(problem) > kConcordeMaxCost) {
    throw InputError(problem.name(), "a cost exceeds 2^31 - 1, beyond Concorde's integer edge lengths");
  }
  if (!(time_limit_s > 0.0 && std::isfinite(time_limit_s))) throw InputError(source, "time limit must be positive");
  const ScratchDirectory dir;
  writeFileAtomic(dir.path() / "instance.tsp", formatTsplib(problem));
  const std::string program = std::filesystem::absolute(binary).string();
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(time_limit_s));
  const pid_t pid = spawn({program, "-x", "-o", "tour.sol", "instance.tsp"}, dir.path());
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw InputError(source, std::string("wait4: ") + std::strerror(errno));
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      std::ostringstream why;
      why << "did not finish within the time limit of " << time_limit_s << " s (killed)";
      throw InputError(source, why.str());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFSIGNALED(status)) {
    throw InputError(source, "was killed by signal " + std::to_string(WTERMSIG(status)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string detail = firstLine(dir.path() / "stderr.txt");
    throw InputError(source, "exited with status " + std::to_string(WEXITSTATUS(status)) +
                                 (detail.empty() ? std::string() : ": " + detail));
  }
  ConcordeRun run = parseConcordeOutput(readFile(dir.path() / "stdout.txt"), source);
  run.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  run.wall_seconds = wall;
  return run;
}

}  // namespace hnav::tsp
