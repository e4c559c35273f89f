#include "hnav/directions/benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "hnav/core/error.hpp"

namespace hnav::directions {
namespace {

std::vector<Demonstration> sampleDemonstrations(const std::vector<FeatureMdp>& mdps, const std::vector<double>& theta,
                                                int per_route, int total, std::mt19937_64& rng) {
  std::vector<Visitation> v;
  for (const FeatureMdp& m : mdps) v.push_back(computeVisitation(m, theta));
  std::vector<Demonstration> out;
  for (int k = 0; static_cast<int>(out.size()) < total && k < per_route * static_cast<int>(mdps.size()) + total; ++k) {
    const int m = k % static_cast<int>(mdps.size());
    out.push_back({m, sampleTrajectory(mdps[m], v[m], rng)});
  }
  return out;
}

double meanNll(const std::vector<FeatureMdp>& mdps, const std::vector<Demonstration>& demos,
               const std::vector<double>& theta) {
  return MaxEntIrl::objective(mdps, demos, theta, 0.0, nullptr);
}

}  // namespace

std::vector<Route> randomRoutes(const WalkingMap& map, int count, double min_m, double max_m, std::uint64_t seed,
                                const RouteOptions& route) {
  std::vector<int> junctions;
  for (int v = 0; v < static_cast<int>(map.nodes().size()); ++v) {
    if (map.degree(v) >= 3) junctions.push_back(v);
  }
  if (junctions.size() < 2) throw InputError("map", "too few intersections for random routes");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, junctions.size() - 1);
  std::vector<Route> out;
  for (int attempt = 0; attempt < 200 * count && static_cast<int>(out.size()) < count; ++attempt) {
    // Start and goal a few metres into an edge next to two random intersections.
    auto nearEdge = [&](int v) {
      const StreetEdge& e = map.edges()[map.incident(v).front()];
      const Eigen::Vector2d& a = e.polyline[e.from == v ? 0 : e.polyline.size() - 1];
      const Eigen::Vector2d& b = e.polyline[e.from == v ? 1 : e.polyline.size() - 2];
      return Eigen::Vector2d(a + (b - a) * std::min(0.5, 8.0 / std::max((b - a).norm(), 1e-9)));
    };
    const Eigen::Vector2d s = nearEdge(junctions[pick(rng)]), g = nearEdge(junctions[pick(rng)]);
    if ((s - g).norm() < 0.6 * min_m) continue;
    try {
      Route r = planRoute(map, s, g, route);
      if (r.length_m < min_m || r.length_m > max_m || r.points.size() < 5) continue;
      r.from = map.projection().toGeo(s);
      r.to = map.projection().toGeo(g);
      out.push_back(std::move(r));
    } catch (const InputError&) {
      continue;  // not connected
    }
  }
  if (static_cast<int>(out.size()) < count) {
    throw InputError("map", "found only " + std::to_string(out.size()) + " of " + std::to_string(count) +
                                " routes of " + std::to_string(static_cast<int>(min_m)) + "–" +
                                std::to_string(static_cast<int>(max_m)) + " m");
  }
  return out;
}

bool DirectionsBenchOptions::isValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (train_routes < 1 || test_routes < 1 || train_routes > 100000 || test_routes > 100000) {
    return fail("train_routes and test_routes must be in [1, 100000]");
  }
  if (curve.empty() || *std::min_element(curve.begin(), curve.end()) < 1 ||
      *std::max_element(curve.begin(), curve.end()) > 1000000) {
    return fail("curve needs counts in [1, 1000000]");
  }
  if (test_samples_per_route < 1 || test_samples_per_route > 100000) {
    return fail("test_samples_per_route must be in [1, 100000]");
  }
  if (!(min_route_m > 0.0) || !(max_route_m > min_route_m) || !std::isfinite(max_route_m)) {
    return fail("need 0 < min_route_m < max_route_m < inf");
  }
  return irl.isValid(why);
}

nlohmann::json StyleStatistics::toJson() const {
  return {{"landmarks_per_km", landmarks_per_km}, {"instructions_per_route", instructions_per_route},
          {"counters_per_route", counters_per_route}, {"street_names_per_route", street_names_per_route},
          {"metric_per_route", metric_per_route}};
}

StyleStatistics styleStatistics(const std::vector<InstructionMdp>& mdps, const std::vector<Demonstration>& descriptions) {
  StyleStatistics s;
  double km = 0.0, landmarks = 0.0;
  for (const Demonstration& d : descriptions) {
    km += mdps[d.mdp].route().length_m / 1000.0;
    s.instructions_per_route += static_cast<double>(d.actions.size());
    for (const int a : d.actions) {
      const std::vector<double> f = mdps[d.mdp].denseBaseFeatures(a);
      landmarks += f[feature::kLandmarkRefs] + f[feature::kHeadTowardsRefs];
      s.counters_per_route += f[feature::kAnchorCounter] + f[feature::kAnchorSideCounter];
      s.street_names_per_route += f[feature::kStreetNameRefs] + f[feature::kCrossStreetRefs];
      s.metric_per_route += f[feature::kAnchorMetric];
    }
  }
  const double n = std::max<double>(1.0, static_cast<double>(descriptions.size()));
  s.landmarks_per_km = km > 0.0 ? landmarks / km : 0.0;
  s.instructions_per_route /= n;
  s.counters_per_route /= n;
  s.street_names_per_route /= n;
  s.metric_per_route /= n;
  return s;
}

nlohmann::json DirectionsBenchResult::toJson() const {
  nlohmann::json c = nlohmann::json::array();
  for (const RecoveryPoint& p : curve) {
    c.push_back({{"demonstrations", p.demonstrations}, {"learned_nll", p.learned_nll}, {"teacher_nll", p.teacher_nll},
                 {"ratio", p.ratio}, {"feature_difference", p.feature_difference}, {"seconds", p.seconds}});
  }
  return {{"map", map_name},
          {"mean_route_m", mean_route_m},
          {"mean_decision_points", mean_decision_points},
          {"mean_actions", mean_actions},
          {"reward_recovery", c},
          {"style", {{"landmark_teacher", landmark_teacher.toJson()}, {"landmark_learned", landmark_learned.toJson()},
                     {"street_teacher", street_teacher.toJson()}, {"street_learned", street_learned.toJson()}}},
          {"seconds", seconds},
          {"passed", passed}};
}

DirectionsBenchResult runDirectionsBench(const WalkingMap& map, const std::string& map_name,
                                         const DirectionsBenchOptions& options, Progress* progress) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("bench options", why);
  Stopwatch watch;
  DirectionsBenchResult result;
  result.map_name = map_name;
  const std::vector<Route> routes =
      randomRoutes(map, options.train_routes + options.test_routes, options.min_route_m, options.max_route_m, options.seed);
  std::vector<InstructionMdp> train, test;
  for (std::size_t k = 0; k < routes.size(); ++k) {
    (static_cast<int>(k) < options.train_routes ? train : test).push_back(InstructionMdp::build(map, routes[k]));
    result.mean_route_m += routes[k].length_m / static_cast<double>(routes.size());
    result.mean_decision_points += static_cast<double>(routes[k].points.size()) / static_cast<double>(routes.size());
  }
  // Teacher and learner share the teachers' feature space (base features plus instructions | is_turn).
  const FeatureSpace space = DirectionsModel::landmarkTeacher().space;
  std::vector<FeatureMdp> train_f, test_f;
  for (const InstructionMdp& m : train) train_f.push_back(space.featureMdp(m));
  for (const InstructionMdp& m : test) test_f.push_back(space.featureMdp(m));
  for (const InstructionMdp& m : train) result.mean_actions += m.numActions() / static_cast<double>(routes.size());
  for (const InstructionMdp& m : test) result.mean_actions += m.numActions() / static_cast<double>(routes.size());

  std::mt19937_64 rng(options.seed * 7919 + 1);
  const int most = *std::max_element(options.curve.begin(), options.curve.end());
  auto experiment = [&](const DirectionsModel& teacher, StyleStatistics& teacher_stats, StyleStatistics& learned_stats,
                        bool curve) {
    const std::vector<Demonstration> demos = sampleDemonstrations(train_f, teacher.weights, most, most, rng);
    const std::vector<Demonstration> fresh =
        sampleDemonstrations(test_f, teacher.weights, options.test_samples_per_route,
                             options.test_samples_per_route * options.test_routes, rng);
    teacher_stats = styleStatistics(test, fresh);
    std::vector<double> theta;
    for (std::size_t c = 0; c < options.curve.size(); ++c) {
      const int n = options.curve[c];
      if (!curve && n != most) continue;
      const std::vector<Demonstration> subset(demos.begin(), demos.begin() + n);
      MaxEntIrl::Summary summary;
      theta = MaxEntIrl::learn(train_f, subset, options.irl, &summary);
      if (curve) {
        RecoveryPoint p;
        p.demonstrations = n;
        p.learned_nll = meanNll(test_f, fresh, theta);
        p.teacher_nll = meanNll(test_f, fresh, teacher.weights);
        p.ratio = p.learned_nll / p.teacher_nll;
        p.feature_difference = summary.feature_difference;
        p.seconds = summary.seconds;
        result.curve.push_back(p);
      }
      if (progress != nullptr) progress->update(0.5 * static_cast<double>(c + 1) / options.curve.size(), "learning");
    }
    const std::vector<Demonstration> generated = sampleDemonstrations(
        test_f, theta, options.test_samples_per_route, options.test_samples_per_route * options.test_routes, rng);
    learned_stats = styleStatistics(test, generated);
  };
  experiment(DirectionsModel::landmarkTeacher(), result.landmark_teacher, result.landmark_learned, true);
  experiment(DirectionsModel::streetTeacher(), result.street_teacher, result.street_learned, false);
  result.passed = !result.curve.empty() && result.curve.back().ratio <= 1.05;
  result.seconds = watch.wallSeconds();
  if (progress != nullptr) progress->finish();
  return result;
}

}  // namespace hnav::directions
