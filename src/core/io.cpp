#include "hnav/core/io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hnav/core/error.hpp"

namespace fs = std::filesystem;

namespace hnav {

std::string readFile(const fs::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path.string(), "file not found");
  if (fs::is_directory(status)) throw InputError(path.string(), "is a directory, expected a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw InputError(path.string(), "file is too large (" + std::to_string(size) + " bytes, at most " +
                                        std::to_string(max_bytes) + ")");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "read error");
  return std::move(buffer).str();
}

void writeFileAtomic(const fs::path& path, std::string_view bytes) {
  static std::atomic<unsigned> counter{0};
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(parent);
  const fs::path temp = parent / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                  std::to_string(counter.fetch_add(1)));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(temp.string() + ": cannot create: " + std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      throw std::runtime_error(path.string() + ": write failed: " + std::strerror(err));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw std::runtime_error(path.string() + ": flush failed: " + std::strerror(err));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw std::runtime_error(path.string() + ": rename failed: " + std::strerror(err));
  }
}

void writeJsonAtomic(const fs::path& path, const nlohmann::json& document) {
  writeFileAtomic(path, document.dump(2) + "\n");
}

nlohmann::json readJsonFile(const fs::path& path) {
  const std::string text = readFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string(), "invalid JSON at byte " + std::to_string(e.byte));
  }
}

YAML::Node readYamlFile(const fs::path& path) {
  const std::string text = readFile(path, std::uintmax_t{64} << 20);
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path.string(), "invalid YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
  if (!node || node.IsNull()) throw InputError(path.string(), "empty YAML document");
  return node;
}

void ensureDirectory(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), "exists and is not a directory");
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot create directory: " + ec.message());
}

fs::path dataDirectory() {
  if (const char* env = std::getenv("HNAV_DATA_DIR"); env != nullptr && *env != '\0') return fs::path(env);
  const fs::path relative = fs::path("shared") / "data";
  const fs::path beside_cwd = fs::path("..") / relative;
  std::error_code ec;
  if (fs::is_directory(beside_cwd, ec)) return beside_cwd;
  // Programs run from elsewhere (ctest, an installed hnav): shared/data beside a directory above the program.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir.has_relative_path(); dir = dir.parent_path()) {
      const fs::path candidate = dir.parent_path() / relative;
      if (fs::is_directory(candidate, ec)) return candidate;
    }
  }
  return beside_cwd;
}

std::optional<fs::path> findDataFile(const fs::path& relative) {
  const fs::path candidate = dataDirectory() / relative;
  std::error_code ec;
  if (fs::is_regular_file(candidate, ec)) return candidate;
  return std::nullopt;
}

}  // namespace hnav
