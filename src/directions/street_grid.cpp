#include "hnav/directions/street_grid.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/core/graph.hpp"

namespace hnav::directions {

bool StreetGridOptions::isValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (columns < 2 || rows < 2 || columns > 200 || rows > 200) return fail("columns and rows must be in 2 … 200");
  if (!(spacing_m > 1.0 && spacing_m <= 1e5)) return fail("spacing_m must be in (1, 100000] m");
  if (!(missing_fraction >= 0.0 && missing_fraction < 0.5)) return fail("missing_fraction must be in [0, 0.5)");
  if (landmarks < 0 || landmarks > 100000) return fail("landmarks must be in [0, 100000]");
  return true;
}

WalkingMap makeStreetGrid(const StreetGridOptions& o) {
  std::string why;
  if (!o.isValid(&why)) throw InputError("street grid", why);
  static const char* const kStreetNames[] = {"Oak Street", "Elm Street", "Mill Lane", "Church Road", "Market Street",
                                             "River Walk", "Hill Street", "Garden Row", "Station Road", "Park Lane"};
  static const char* const kOrdinal[] = {"st", "nd", "rd"};
  std::vector<Street> streets;
  for (int c = 0; c < o.columns; ++c) {
    const int k = c + 1;
    const char* suffix = (k % 100 >= 11 && k % 100 <= 13) || k % 10 == 0 || k % 10 > 3 ? "th" : kOrdinal[k % 10 - 1];
    streets.push_back({std::to_string(k) + suffix + " Avenue", 0.0,
                       c % 3 == 1 ? StreetCategory::kTertiary : StreetCategory::kResidential, 0.0});
  }
  for (int r = 0; r < o.rows; ++r) {
    const std::string base = kStreetNames[r % 10];
    streets.push_back({r < 10 ? base : base + " " + std::to_string(r / 10 + 1), 0.0,
                       r % 4 == 2 ? StreetCategory::kSecondary : StreetCategory::kResidential, 0.0});
  }
  std::vector<Eigen::Vector2d> nodes;
  for (int r = 0; r < o.rows; ++r) {
    for (int c = 0; c < o.columns; ++c) nodes.emplace_back(c * o.spacing_m, r * o.spacing_m);
  }
  auto id = [&](int c, int r) { return r * o.columns + c; };
  std::vector<StreetEdge> all;
  for (int r = 0; r < o.rows; ++r) {
    for (int c = 0; c < o.columns; ++c) {
      if (c + 1 < o.columns) all.push_back({id(c, r), id(c + 1, r), {}, 0.0, o.columns + r, streets[o.columns + r].category, 0});
      if (r + 1 < o.rows) all.push_back({id(c, r), id(c, r + 1), {}, 0.0, c, streets[c].category, 0});
    }
  }
  // Remove pieces at random while the grid stays connected.
  std::mt19937_64 rng(o.seed);
  std::vector<int> order(all.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<bool> removed(all.size(), false);
  const int to_remove = static_cast<int>(o.missing_fraction * static_cast<double>(all.size()));
  int count = 0;
  for (const int e : order) {
    if (count >= to_remove) break;
    removed[e] = true;
    Graph g(static_cast<int>(nodes.size()));
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (!removed[k]) g.addUndirectedEdge(all[k].from, all[k].to, 1.0);
    }
    if (countComponents(g) == 1) ++count;
    else removed[e] = false;
  }
  std::vector<StreetEdge> edges;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (!removed[k]) edges.push_back(all[k]);
  }
  // Landmarks at corners, offset into a block.
  static const char* const kKinds[][3] = {
      {"St. Mary's Church", "amenity=place_of_worship", "1"}, {"Town Hall", "amenity=townhall", "1"},
      {"City Museum", "tourism=museum", "1"},                 {"Old Fountain", "amenity=fountain", "1"},
      {"Café Luna", "amenity=cafe", "0"},                     {"Corner Bakery", "shop=bakery", "0"},
      {"Grand Hotel", "tourism=hotel", "0"},                  {"Public Library", "amenity=library", "1"},
      {"Rose Pharmacy", "amenity=pharmacy", "0"},             {"Blue Bank", "amenity=bank", "0"},
      {"Clock Tower", "historic=monument", "1"},              {"City Park", "leisure=park", "0"}};
  std::vector<Landmark> landmarks;
  std::uniform_int_distribution<int> col(0, o.columns - 1), row(0, o.rows - 1);
  for (int k = 0; k < o.landmarks; ++k) {
    const auto& kind = kKinds[k % 12];
    Landmark l;
    l.name = k < 12 ? kind[0] : std::string(kind[0]) + " " + std::to_string(k / 12 + 1);
    l.category = kind[1];
    l.famous = kind[2][0] == '1' && k < 12;
    l.position = Eigen::Vector2d(col(rng) * o.spacing_m + 12.0, row(rng) * o.spacing_m + 12.0);
    l.osm_id = k + 1;
    landmarks.push_back(std::move(l));
  }
  for (Landmark& l : landmarks) {
    int same_category = 0;
    for (const Landmark& other : landmarks) same_category += other.category == l.category ? 1 : 0;
    const double rarity = 1.0 - std::log1p(same_category) / std::log1p(std::max(2, (o.landmarks + 11) / 12));
    l.saliency = landmarkSaliency(l.famous, landmarkProminence(l.category), rarity, 1);
  }
  return WalkingMap::fromParts(std::move(nodes), std::move(edges), std::move(streets), std::move(landmarks),
                               LocalProjection(GeoPoint{48.0, 7.85}));
}

}  // namespace hnav::directions
