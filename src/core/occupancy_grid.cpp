#include "hnav/core/occupancy_grid.hpp"

#include <cmath>
#include <sstream>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"

namespace fs = std::filesystem;

namespace hnav {

bool MapMetadata::isValid(std::string* why) const {
  if (!checkRange(resolution, 0.0, 1e4, "resolution", why, true) || !checkRange(origin.x, -1e9, 1e9, "origin x", why) ||
      !checkRange(origin.y, -1e9, 1e9, "origin y", why) || !checkRange(origin.theta, -1e9, 1e9, "origin yaw", why) ||
      !checkRange(free_thresh, 0.0, 1.0, "free_thresh", why) ||
      !checkRange(occupied_thresh, 0.0, 1.0, "occupied_thresh", why)) {
    return false;
  }
  if (free_thresh < occupied_thresh) return true;
  if (why != nullptr) *why = "free_thresh must be smaller than occupied_thresh";
  return false;
}

OccupancyGrid::OccupancyGrid(int width, int height, const MapMetadata& metadata, std::int8_t value)
    : metadata_(metadata), cells_(width, height, value) {
  requireValid(metadata, "map");
}

namespace {

// floor(v) as a cell index, saturated far outside any grid (a cast of a huge or NaN double is undefined).
int cellIndex(double v) {
  constexpr double kLimit = 1 << 30;
  if (!(v > -kLimit)) return -(1 << 30);
  if (!(v < kLimit)) return 1 << 30;
  return static_cast<int>(std::floor(v));
}

}  // namespace

Cell OccupancyGrid::worldToCellUnchecked(const Eigen::Vector2d& world) const {
  const Pose2& o = metadata_.origin;
  const double dx = world.x() - o.x, dy = world.y() - o.y;
  const double c = std::cos(o.theta), s = std::sin(o.theta);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;  // into the map frame
  return Cell{cellIndex(lx / metadata_.resolution), cellIndex(ly / metadata_.resolution)};
}

std::optional<Cell> OccupancyGrid::worldToCell(const Eigen::Vector2d& world) const {
  if (!world.allFinite()) return std::nullopt;
  const Pose2& o = metadata_.origin;
  const double dx = world.x() - o.x, dy = world.y() - o.y;
  const double c = std::cos(o.theta), s = std::sin(o.theta);
  const double fx = (c * dx + s * dy) / metadata_.resolution, fy = (-s * dx + c * dy) / metadata_.resolution;
  if (fx < 0.0 || fy < 0.0 || fx >= width() || fy >= height()) return std::nullopt;
  return Cell{static_cast<int>(fx), static_cast<int>(fy)};
}

Eigen::Vector2d OccupancyGrid::cellToWorld(Cell cell) const {
  const Eigen::Vector2d local((cell.x + 0.5) * metadata_.resolution, (cell.y + 0.5) * metadata_.resolution);
  return metadata_.origin.transformPoint(local);
}

OccupancyGrid::Counts OccupancyGrid::counts() const {
  Counts counts;
  for (const std::int8_t v : cells_.data()) {
    if (v < 0) ++counts.unknown;
    else if (v >= kOccupiedValueThreshold) ++counts.occupied;
    else ++counts.free;
  }
  return counts;
}

GridMask OccupancyGrid::freeMask() const {
  GridMask mask(width(), height(), 0);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    mask[i] = cells_[i] >= 0 && cells_[i] < kOccupiedValueThreshold ? 1 : 0;
  }
  return mask;
}

GridMask OccupancyGrid::obstacleMask() const {
  GridMask mask = freeMask();
  for (auto& v : mask.data()) v = v ? 0 : 1;
  return mask;
}

namespace {

/// Reads a required YAML scalar as T, or throws InputError naming the key and its line.
template <typename T>
T requiredScalar(const YAML::Node& doc, const char* key, const std::string& source) {
  const YAML::Node node = doc[key];
  if (!node) throw InputError(source, std::string("missing key '") + key + "'");
  const int line = node.Mark().line + 1;
  if (!node.IsScalar()) throw InputError(source, std::string("key '") + key + "' must be a scalar", line);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(source, std::string("key '") + key + "' has an invalid value '" + node.Scalar() + "'", line);
  }
}

double finiteNumber(const YAML::Node& doc, const char* key, const std::string& source) {
  const double value = requiredScalar<double>(doc, key, source);
  if (!std::isfinite(value)) {
    throw InputError(source, std::string("key '") + key + "' must be a finite number", doc[key].Mark().line + 1);
  }
  return value;
}

double threshold(const YAML::Node& doc, const char* key, const std::string& source) {
  const double value = finiteNumber(doc, key, source);
  if (value < 0.0 || value > 1.0) {
    throw InputError(source, std::string("key '") + key + "' must lie in [0, 1]", doc[key].Mark().line + 1);
  }
  return value;
}

Pose2 readOrigin(const YAML::Node& doc, const std::string& source) {
  const YAML::Node node = doc["origin"];
  if (!node) throw InputError(source, "missing key 'origin'");
  const int line = node.Mark().line + 1;
  if (!node.IsSequence() || node.size() != 3) {
    throw InputError(source, "key 'origin' must be a list of three numbers [x, y, yaw]", line);
  }
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      v[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(source, "key 'origin' has a non-numeric entry '" + node[i].Scalar() + "'", line);
    }
    if (!std::isfinite(v[i])) throw InputError(source, "key 'origin' must hold finite numbers", line);
  }
  return Pose2{v[0], v[1], v[2]};
}

bool readNegate(const YAML::Node& doc, const std::string& source) {
  const YAML::Node node = doc["negate"];
  if (!node) throw InputError(source, "missing key 'negate'");
  const int line = node.Mark().line + 1;
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text == "0" || text == "false" || text == "False") return false;
  if (text == "1" || text == "true" || text == "True") return true;
  throw InputError(source, "key 'negate' must be 0 or 1", line);
}

MapMode readMode(const YAML::Node& doc, const std::string& source) {
  const YAML::Node node = doc["mode"];
  if (!node) return MapMode::kTrinary;
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text == "trinary") return MapMode::kTrinary;
  if (text == "scale") return MapMode::kScale;
  if (text == "raw") return MapMode::kRaw;
  throw InputError(source, "key 'mode' must be trinary, scale or raw, not '" + text + "'", node.Mark().line + 1);
}

/// map_server's pixel rule: mean of the colour channels, optional negation, then thresholds on occupancy.
std::int8_t pixelToValue(const Image8& image, int x, int y, const MapMetadata& meta) {
  const int colour_channels = image.hasAlpha() ? image.channels - 1 : image.channels;
  int sum = 0;
  for (int c = 0; c < colour_channels; ++c) sum += image.at(x, y, c);
  double average = static_cast<double>(sum) / colour_channels;
  const int alpha = image.hasAlpha() ? image.at(x, y, image.channels - 1) : 255;
  if (meta.negate) average = 255.0 - average;
  if (meta.mode == MapMode::kRaw) return static_cast<std::int8_t>(static_cast<int>(average));
  const double occupancy = (255.0 - average) / 255.0;
  if (occupancy > meta.occupied_thresh) return OccupancyGrid::kOccupied;
  if (occupancy < meta.free_thresh) return OccupancyGrid::kFree;
  if (meta.mode == MapMode::kTrinary || alpha < 1) return OccupancyGrid::kUnknown;
  const double ratio = (occupancy - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
  return static_cast<std::int8_t>(1 + static_cast<int>(98.0 * ratio));
}

}  // namespace

OccupancyGrid loadMap(const fs::path& yaml_path) {
  const std::string source = yaml_path.string();
  const YAML::Node doc = readYamlFile(yaml_path);
  if (!doc.IsMap()) throw InputError(source, "expected a YAML mapping with map_server keys");

  const auto image_name = requiredScalar<std::string>(doc, "image", source);
  if (image_name.empty()) throw InputError(source, "key 'image' is empty", doc["image"].Mark().line + 1);
  MapMetadata meta;
  meta.resolution = finiteNumber(doc, "resolution", source);
  if (!(meta.resolution > 0.0)) {
    throw InputError(source, "key 'resolution' must be positive", doc["resolution"].Mark().line + 1);
  }
  meta.origin = readOrigin(doc, source);
  meta.negate = readNegate(doc, source);
  meta.occupied_thresh = threshold(doc, "occupied_thresh", source);
  meta.free_thresh = threshold(doc, "free_thresh", source);
  if (meta.free_thresh >= meta.occupied_thresh) {
    throw InputError(source, "key 'free_thresh' must be smaller than 'occupied_thresh'",
                     doc["free_thresh"].Mark().line + 1);
  }
  meta.mode = readMode(doc, source);
  std::string why;
  if (!meta.isValid(&why)) throw InputError(source, why);

  fs::path image_path(image_name);
  if (image_path.is_relative()) image_path = yaml_path.parent_path() / image_path;
  const Image8 image = readImage(image_path);

  OccupancyGrid grid(image.width, image.height, meta);
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // image row 0 is the top of the map
    for (int x = 0; x < image.width; ++x) grid.cells()(x, y) = pixelToValue(image, x, row, meta);
  }
  return grid;
}

fs::path saveMap(const OccupancyGrid& grid, const fs::path& yaml_path) {
  fs::path image_path = yaml_path;
  image_path.replace_extension(".pgm");
  Image8 image;
  image.width = grid.width();
  image.height = grid.height();
  image.channels = 1;
  image.pixels.resize(grid.cells().size());
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const int v = grid.cells()(x, y);
      const std::uint8_t pixel = (v >= 0 && v <= 25) ? 254 : (v >= 65 ? 0 : 205);
      image.pixels[static_cast<std::size_t>(grid.height() - 1 - y) * static_cast<std::size_t>(grid.width()) +
                   static_cast<std::size_t>(x)] = pixel;
    }
  }
  const MapMetadata& m = grid.metadata();
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "image: " << image_path.filename().string() << "\n"
       << "resolution: " << m.resolution << "\n"
       << "origin: [" << m.origin.x << ", " << m.origin.y << ", " << m.origin.theta << "]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n";
  writeFileAtomic(image_path, encodePgm(image));
  writeFileAtomic(yaml_path, yaml.str());
  return yaml_path;
}

}  // namespace hnav
