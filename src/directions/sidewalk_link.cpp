// Linking unnamed footways to the named street they run beside (sidewalk_link.hpp), and how a stranger reads the
// link (perceivedStreet, route.hpp).

#include "directions/sidewalk_link.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <unordered_map>
#include <utility>

#include "hnav/directions/route.hpp"

namespace hnav::directions {
namespace {

constexpr double kCellM = kBesideMaxM;  // grid cell: the 3 × 3 cells round a point hold everything in reach
constexpr double kSampleStepM = 2.0;
// Metres: a straight piece longer than this (or not finite) is bad geometry, neither filed nor sampled.
constexpr double kLongestPieceM = 1e5;

// One straight piece of a named street's centre line.
struct Segment {
  Eigen::Vector2d a, b;
  int street = -1;
  StreetCategory category = StreetCategory::kFootway;
};

// Street segments bucketed by grid cell, for the neighbourhood of a point.
class SegmentGrid {
 public:
  // Files the segment under every cell it crosses: the cells of samples half a cell apart and their neighbours
  // (a point of the segment lies within a quarter cell of a sample); a non-finite or implausibly long piece is
  // not filed.
  void add(const Segment& s) {
    const double len = (s.b - s.a).norm();
    if (!s.a.allFinite() || !s.b.allFinite() || !(len <= kLongestPieceM)) return;
    const int index = static_cast<int>(segments_.size());
    segments_.push_back(s);
    const int n = 1 + static_cast<int>(std::ceil(len / (0.5 * kCellM)));
    std::int64_t last_x = 0, last_y = 0;
    for (int i = 0; i <= n; ++i) {
      const auto [cx, cy] = cell(s.a + (s.b - s.a) * (static_cast<double>(i) / n));
      if (i > 0 && cx == last_x && cy == last_y) continue;
      last_x = cx;
      last_y = cy;
      for (std::int64_t x = cx - 1; x <= cx + 1; ++x) {
        for (std::int64_t y = cy - 1; y <= cy + 1; ++y) {
          std::vector<int>& bucket = cells_[key(x, y)];
          if (bucket.empty() || bucket.back() != index) bucket.push_back(index);
        }
      }
    }
  }
  // Visits the segments in the 3 × 3 cells round p (a segment may come more than once): every cell a segment
  // crosses is filed, so every segment within kCellM of p comes.
  template <class Visit>
  void near(const Eigen::Vector2d& p, Visit visit) const {
    if (!p.allFinite()) return;
    const auto [cx, cy] = cell(p);
    for (std::int64_t x = cx - 1; x <= cx + 1; ++x) {
      for (std::int64_t y = cy - 1; y <= cy + 1; ++y) {
        const auto it = cells_.find(key(x, y));
        if (it == cells_.end()) continue;
        for (const int s : it->second) visit(segments_[s]);
      }
    }
  }
  bool empty() const { return segments_.empty(); }

 private:
  static std::pair<std::int64_t, std::int64_t> cell(const Eigen::Vector2d& p) {
    return {static_cast<std::int64_t>(std::floor(p.x() / kCellM)),
            static_cast<std::int64_t>(std::floor(p.y() / kCellM))};
  }
  static std::int64_t key(std::int64_t x, std::int64_t y) { return x * 4'000'003 + y; }
  std::vector<Segment> segments_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

// A point on a polyline and the unit direction of the piece it lies on.
struct Sample {
  Eigen::Vector2d p, dir;
};

std::vector<Sample> samples(const std::vector<Eigen::Vector2d>& line) {
  std::vector<Sample> out;
  for (std::size_t k = 1; k < line.size(); ++k) {
    const Eigen::Vector2d d = line[k] - line[k - 1];
    const double len = d.norm();
    if (!(len > 1e-9 && len <= kLongestPieceM)) continue;
    const int n = std::max(1, static_cast<int>(std::round(len / kSampleStepM)));
    for (int i = 0; i < n; ++i) out.push_back({line[k - 1] + d * ((i + 0.5) / n), d / len});
  }
  return out;
}

// The nearest parallel segment whose perpendicular foot lies on it (null when none in reach), and its distance.
std::pair<const Segment*, double> besideOf(const SegmentGrid& grid, const Sample& s) {
  const double min_cos = std::cos(kBesideAngleDeg * std::numbers::pi / 180.0);
  const Segment* best = nullptr;
  double best_d = kBesideMaxM;
  grid.near(s.p, [&](const Segment& seg) {
    const Eigen::Vector2d d = seg.b - seg.a;
    const double len2 = d.squaredNorm();
    if (len2 <= 1e-12) return;
    const double t = (s.p - seg.a).dot(d) / len2;
    if (t < 0.0 || t > 1.0) return;
    if (std::abs(s.dir.dot(d) / std::sqrt(len2)) < min_cos) return;
    const double dist = (s.p - (seg.a + t * d)).norm();
    if (dist <= best_d) best_d = dist, best = &seg;
  });
  return {best, best_d};
}

}  // namespace

void linkFootwaysBesideStreets(std::vector<StreetEdge>& edges) {
  SegmentGrid grid;
  for (StreetEdge& edge : edges) {
    edge.beside_street = -1;
    edge.beside_category = StreetCategory::kFootway;
    edge.beside_offset_m = 0.0;
    if (edge.street < 0 || edge.category == StreetCategory::kFootway) continue;
    for (std::size_t k = 1; k < edge.polyline.size(); ++k) {
      grid.add({edge.polyline[k - 1], edge.polyline[k], edge.street, edge.category});
    }
  }
  if (grid.empty()) return;
  for (StreetEdge& edge : edges) {
    if (edge.street >= 0 || edge.category != StreetCategory::kFootway) continue;
    const std::vector<Sample> points = samples(edge.polyline);
    std::map<int, std::vector<double>> offsets;  // street → distances of the samples beside it
    std::map<int, StreetCategory> category;      // street → largest category of its pieces beside
    for (const Sample& s : points) {
      const auto [seg, dist] = besideOf(grid, s);
      if (seg == nullptr) continue;
      offsets[seg->street].push_back(dist);
      category[seg->street] = std::max(category[seg->street], seg->category);
    }
    int street = -1;
    std::size_t most = 0;
    for (const auto& [s, d] : offsets) {
      if (d.size() > most) street = s, most = d.size();
    }
    if (street < 0 || static_cast<double>(most) < kBesideShare * static_cast<double>(points.size())) continue;
    std::vector<double>& d = offsets[street];
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    edge.beside_street = street;
    edge.beside_category = category[street];
    edge.beside_offset_m = d[d.size() / 2];
  }
}

// The recipient's reading of the link (route.hpp).
int perceivedStreet(const WalkingMap& map, int e, double sidewalk_offset_m) {
  const StreetEdge& edge = map.edges()[e];
  if (edge.street >= 0 || edge.beside_street < 0 || !(sidewalk_offset_m > 0.0)) return edge.street;
  const bool mapped_as = edge.footway != FootwayKind::kPlain;
  return mapped_as || edge.beside_offset_m <= sidewalk_offset_m ? edge.beside_street : -1;
}

StreetCategory perceivedCategory(const WalkingMap& map, int e, double sidewalk_offset_m) {
  const StreetEdge& edge = map.edges()[e];
  return perceivedStreet(map, e, sidewalk_offset_m) != edge.street ? edge.beside_category : edge.category;
}

bool crossingAcross(const WalkingMap& map, int e, double sidewalk_offset_m) {
  return map.edges()[e].footway == FootwayKind::kCrossing && perceivedStreet(map, e, sidewalk_offset_m) < 0;
}

}  // namespace hnav::directions
