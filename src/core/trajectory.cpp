// TUM trajectory text: the strict reader, the benchmark tools' lenient reader, and the writer.

#include "hnav/core/trajectory.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav {
namespace {

bool isSeparator(char c, TumReadMode mode) {
  if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') return true;
  return mode == TumReadMode::kBenchmark && c == ',';
}

// Splits a line into fields; returns false when a field is not a number.
bool splitNumbers(std::string_view line, TumReadMode mode, std::vector<double>& values) {
  values.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSeparator(line[i], mode)) ++i;
    if (i == line.size()) break;
    std::size_t end = i;
    while (end < line.size() && !isSeparator(line[end], mode)) ++end;
    const char* first = line.data() + i;
    const char* last = line.data() + end;
    if (*first == '+') ++first;  // Python's float() accepts a leading '+', from_chars does not
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last) return false;
    values.push_back(value);
    i = end;
  }
  return true;
}

StampedPose poseFromFields(const std::vector<double>& v, const std::string& source, int line) {
  // Unix timestamps (≈ 1.3e9 s in the TUM data) need more room than positions.
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(std::abs(v[i]) <= (i == 0 ? 1e12 : 1e9))) {
      throw InputError(source, "expected 'timestamp tx ty tz qx qy qz qw' (finite; time within ±1e12 s, the rest ±1e9)",
                       line);
    }
  }
  const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
  if (q.norm() < 1e-9) throw InputError(source, "zero quaternion", line);
  StampedPose pose;
  pose.time = v[0];
  pose.pose.linear() = q.normalized().toRotationMatrix();
  pose.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
  return pose;
}

}  // namespace

std::vector<StampedPose> parseTumTrajectory(std::string_view text, const std::string& source, TumReadMode mode) {
  std::vector<StampedPose> out;
  std::map<double, StampedPose> by_time;  // kBenchmark: a later line replaces an earlier one of the same time
  std::vector<double> values;
  int number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (!splitNumbers(line, mode, values)) {
      throw InputError(source, "expected 'timestamp tx ty tz qx qy qz qw' (numbers only)", number);
    }
    if (values.empty()) continue;
    if (values.size() != 8) {
      throw InputError(source, "expected 8 fields 'timestamp tx ty tz qx qy qz qw', found " +
                                   std::to_string(values.size()), number);
    }
    const StampedPose pose = poseFromFields(values, source, number);
    if (mode == TumReadMode::kBenchmark) {
      by_time[pose.time] = pose;
      continue;
    }
    if (!out.empty() && pose.time <= out.back().time) throw InputError(source, "timestamps must increase", number);
    out.push_back(pose);
  }
  if (mode == TumReadMode::kBenchmark) {
    for (const auto& [time, pose] : by_time) out.push_back(pose);
  }
  if (out.empty()) throw InputError(source, "no poses");
  return out;
}

std::vector<StampedPose> readTumTrajectory(const std::filesystem::path& path, TumReadMode mode) {
  return parseTumTrajectory(readFile(path), path.string(), mode);
}

std::string formatTumTrajectory(const std::vector<StampedPose>& poses, const std::string& header) {
  std::string text = "# " + (header.empty() ? std::string("trajectory") : header) + "\n# timestamp tx ty tz qx qy qz qw\n";
  char line[256];
  for (const StampedPose& p : poses) {
    Eigen::Quaterniond q(p.pose.linear());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const Eigen::Vector3d t = p.pose.translation();
    std::snprintf(line, sizeof line, "%.6f %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", p.time, t.x(), t.y(), t.z(), q.x(),
                  q.y(), q.z(), q.w());
    text += line;
  }
  return text;
}

void writeTumTrajectory(const std::filesystem::path& path, const std::vector<StampedPose>& poses,
                        const std::string& header) {
  writeFileAtomic(path, formatTumTrajectory(poses, header));
}

}  // namespace hnav
