#include "directions/osm_text.hpp"

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <osmium/io/bzip2_compression.hpp>
#include <osmium/io/gzip_compression.hpp>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav::directions {
namespace {

bool endsWith(const std::string& name, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return name.size() >= n && name.compare(name.size() - n, n, suffix) == 0;
}

constexpr std::size_t kMaxTextBytes = std::size_t{1} << 32;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

int lineAt(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// A coordinate libosmium can parse without overflow: only digits, '-', '+', '.', 'e', 'E', the whole string one
// number to strtod, finite and within ±1000. libosmium keeps at most 8 fraction digits and drops the rest, so the
// integer it builds never exceeds |value| · 10^8 · 10.
bool plainCoordinate(std::string_view value) {
  if (value.empty() || value.size() > 64) return false;
  for (const char c : value) {
    if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E')) return false;
  }
  const std::string copy(value);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(copy.c_str(), &end);
  return errno == 0 && end == copy.c_str() + copy.size() && std::isfinite(v) && std::abs(v) <= 1000.0;
}

[[noreturn]] void reject(std::string_view text, std::size_t at, std::string_view value, const std::string& source) {
  // the quoted excerpt stops at a line break or control byte, so the message stays one line
  std::string excerpt;
  for (const char c : value.substr(0, 40)) {
    if (static_cast<unsigned char>(c) < 0x20) break;
    excerpt.push_back(c);
  }
  if (excerpt.size() < value.size()) excerpt += "...";
  throw InputError(source, "coordinate '" + excerpt + "' is not a decimal number within ±1000 degrees",
                   lineAt(text, at));
}

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' ||
         c == '-' || c == '.';
}

bool isCoordinateName(std::string_view name) {
  return name == "lat" || name == "lon" || name == "minlat" || name == "maxlat" || name == "minlon" ||
         name == "maxlon";
}

// Walks the markup: comments are skipped, and inside each tag every name="value" attribute is read, so text and
// attribute values that merely contain "lat=" are never taken for coordinates.
void checkXml(std::string_view text, const std::string& source) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    if (text[i] != '<') {
      ++i;
      continue;
    }
    if (text.substr(i, 4) == "<!--") {
      const std::size_t end = text.find("-->", i + 4);
      i = end == std::string_view::npos ? n : end + 3;
      continue;
    }
    ++i;
    while (i < n && text[i] != '>') {
      if (text[i] == '"' || text[i] == '\'') {  // a value without a name before it: skip it whole
        const std::size_t close = text.find(text[i], i + 1);
        i = close == std::string_view::npos ? n : close + 1;
        continue;
      }
      if (!isNameChar(text[i])) {
        ++i;
        continue;
      }
      const std::size_t name_start = i;
      while (i < n && isNameChar(text[i])) ++i;
      const std::string_view name = text.substr(name_start, i - name_start);
      std::size_t k = i;
      while (k < n && isSpace(text[k])) ++k;
      if (k >= n || text[k] != '=') continue;
      ++k;
      while (k < n && isSpace(text[k])) ++k;
      if (k >= n || (text[k] != '"' && text[k] != '\'')) {
        i = k;
        continue;
      }
      const std::size_t close = text.find(text[k], k + 1);
      const std::string_view value =
          text.substr(k + 1, close == std::string_view::npos ? std::string_view::npos : close - k - 1);
      if (isCoordinateName(name) && !plainCoordinate(value)) reject(text, name_start, value, source);
      i = close == std::string_view::npos ? n : close + 1;
    }
  }
}

void checkOpl(std::string_view text, const std::string& source) {
  std::size_t i = 0;
  while (i < text.size()) {
    // a field starts after a space (or at a line start, which is the object's type and id, never x / y)
    if ((text[i] == 'x' || text[i] == 'y') && i > 0 && text[i - 1] == ' ') {
      std::size_t end = i + 1;
      while (end < text.size() && text[end] != ' ' && text[end] != '\n' && text[end] != '\r') ++end;
      const std::string_view value = text.substr(i + 1, end - i - 1);
      if (!value.empty() && !plainCoordinate(value)) reject(text, i, value, source);
      i = end;
      continue;
    }
    ++i;
  }
}

}  // namespace

OsmStorage osmStorageOf(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  if (endsWith(name, ".pbf") || endsWith(name, ".o5m")) return OsmStorage::kBinary;
  if (endsWith(name, ".opl")) return OsmStorage::kOpl;
  if (endsWith(name, ".gz")) return OsmStorage::kXmlGzip;
  if (endsWith(name, ".bz2")) return OsmStorage::kXmlBzip2;
  return OsmStorage::kXml;
}

std::string readOsmText(const std::filesystem::path& path, OsmStorage storage) {
  const std::string source = path.string();
  if (storage == OsmStorage::kXml || storage == OsmStorage::kOpl) return readFile(path);
  const int fd = ::open(source.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(source, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  try {
    std::unique_ptr<osmium::io::Decompressor> decompressor;
    if (storage == OsmStorage::kXmlGzip) {
      decompressor = std::make_unique<osmium::io::GzipDecompressor>(fd);
    } else {
      decompressor = std::make_unique<osmium::io::Bzip2Decompressor>(fd);
    }
    for (std::string chunk = decompressor->read(); !chunk.empty(); chunk = decompressor->read()) {
      text += chunk;
      if (text.size() > kMaxTextBytes) throw InputError(source, "more than 4 GiB of OSM text after decompression");
    }
    decompressor->close();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(source, std::string("not a readable compressed OSM file (") + e.what() + ")");
  }
  return text;
}

void checkOsmTextCoordinates(std::string_view text, bool opl, const std::string& source) {
  if (opl) {
    checkOpl(text, source);
  } else {
    checkXml(text, source);
  }
}

}  // namespace hnav::directions
