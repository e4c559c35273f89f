// hnav.explore's option classes: SimulatorOptions and TourGuidedOptions, flattened under the CLI's flag names
// (laser beams and range, eq. 3.1 weights, the tour's direction and TSP time limit are fields of their own).

#include "explore_bindings.hpp"
#include "hnav/explore/tour.hpp"

namespace hnav::python {

using explore::SimulatorOptions;
using explore::TourGuidedOptions;

void bindExploreOptions(py::module_& m) {
  using S = SimulatorOptions;
  Record<S>(m, "SimulatorOptions", "Every knob of the exploration simulator (SimulatorOptions), with its default.")
      .field("robot_radius_m", &S::robot_radius_m, "Obstacles are inflated by this radius, metres")
      .property("beams", [](const S& o) { return o.laser.beams; }, [](S& o, int v) { o.laser.beams = v; },
                "Laser beams over 360 degrees")
      .property("max_range_m", [](const S& o) { return o.laser.max_range_m; },
                [](S& o, double v) { o.laser.max_range_m = v; }, "Laser range, metres")
      .field("speed_mps", &S::speed_mps, "Driving speed, metres per second")
      .field("decision_period_s", &S::decision_period_s, "The robot re-decides at this period, seconds")
      .field("scan_rate_hz", &S::scan_rate_hz, "Laser scans per second while driving")
      .field("min_frontier_size_m", &S::min_frontier_size_m, "Smaller frontiers are ignored, metres")
      .field("field_resolution_m", &S::field_resolution_m, "Grid of the robot's distance field, metres")
      .field("return_to_start", &S::return_to_start, "Drive back to the start (closed tour) or not (open)")
      .field("max_time_s", &S::max_time_s, "Simulated-time guard, seconds; reaching it is a failure")
      .field("min_explored_fraction", &S::min_explored_fraction, "A run observing less fails")
      .field("observed_max_unknown_share", &S::observed_max_unknown_share,
             "Frontiers reached through observed space first (< 0: off)")
      .field("progress_timeout_s", &S::progress_timeout_s, "Set a frontier aside after this long without progress")
      .field("smoothing_lookahead_m", &S::smoothing_lookahead_m, "String-pulling reach of the driven path, metres")
      .finish();

  using T = TourGuidedOptions;
  Record<T>(m, "TourOptions", "Options of the TSP-guided strategy (TourGuidedOptions), with their defaults.")
      .property("alpha1", [](const T& o) { return o.weights.alpha1; }, [](T& o, double v) { o.weights.alpha1 = v; },
                "Eq. 3.1: weight of the path distance (per metre)")
      .property("alpha2", [](const T& o) { return o.weights.alpha2; }, [](T& o, double v) { o.weights.alpha2 = v; },
                "Eq. 3.1: weight of the orientation (per radian)")
      .property("alpha3", [](const T& o) { return o.weights.alpha3; }, [](T& o, double v) { o.weights.alpha3 = v; },
                "Eq. 3.1: weight of the information gain (per metre of frontier)")
      .property("alpha4", [](const T& o) { return o.weights.alpha4; }, [](T& o, double v) { o.weights.alpha4 = v; },
                "Eq. 3.3: weight of the tour distance d (per metre); the greedy strategy uses 0")
      .property("tour_direction", [](const T& o) { return explore::tourDirectionName(o.tour.direction); },
                [](T& o, const std::string& v) { o.tour.direction = explore::parseTourDirection(v); },
                "Way round the closed tour: 'solver', 'nearer-first' or 'earlier-completion'")
      .property("tsp_time_limit_s", [](const T& o) { return o.tour.tsp.time_limit_s; },
                [](T& o, double v) { o.tour.tsp.time_limit_s = v; }, "Seconds the exact TSP may take per solve")
      .field("assignment_resolution_m", &T::assignment_resolution_m, "Coarse grid of the frontier assignment")
      .field("assignment_period_s", &T::assignment_period_s, "The assignment is recomputed at this period")
      .field("replan", &T::replan, "Re-plan when a graph edge turns out blocked (ch. 3.3.5)")
      .field("blocked_check_period_s", &T::blocked_check_period_s, "How often edges are checked against the map")
      .field("blocked_detour_factor", &T::blocked_detour_factor, "Edge blocked beyond factor * length + slack")
      .field("blocked_detour_slack_m", &T::blocked_detour_slack_m, "The slack of that test, metres")
      .field("correct_long_edges", &T::correct_long_edges, "Long edges get the observed length instead of removal")
      .field("visit_radius_m", &T::visit_radius_m, "A node is visited when the robot came this close")
      .field("defer_overdue", &T::defer_overdue, "Frontiers of nodes the tour passed are inserted where cheapest")
      .field("replan_margin", &T::replan_margin, "A re-planned tour must be shorter by this fraction")
      .field("declared_noise_m", &T::declared_noise_m, "How far off (one sigma) the user says the nodes may be, m")
      .field("replan_margin_per_noise", &T::replan_margin_per_noise, "Added to replan_margin per metre of that noise")
      .field("detour_slack_per_noise", &T::detour_slack_per_noise, "Added to the blocked-edge slack per metre of noise")
      .field("refresh_edge_lengths", &T::refresh_edge_lengths, "Edges get their path length on the known map")
      .field("map_shortcuts", &T::map_shortcuts, "Also solve on paths through space already seen free")
      .field("map_metric", &T::map_metric, "Solve on node-to-node paths over the known map, unknown free")
      .field("map_metric_sketch_factor", &T::map_metric_sketch_factor, "Sketch path bounded by factor x map path")
      .field("replan_period_s", &T::replan_period_s, "Also re-plan at this period (0: never)")
      .field("commit_to_target", &T::commit_to_target, "A re-plan keeps the node the robot heads for")
      .field("replan_in_background", &T::replan_in_background, "Periodic re-plans are solved on a worker thread")
      .field("passing_detour_m", &T::passing_detour_m, "Explore a later node's frontier now within this detour, m")
      .field("release_blocked_target", &T::release_blocked_target, "A blocked edge releases the committed node")
      .field("map_metric_band_m", &T::map_metric_band_m, "Unknown counts free only this near the sketch, m (0: off)")
      .field("correction_batch_s", &T::correction_batch_s, "Edge corrections within this many s share a re-plan")
      .field("anchor_radius_m", &T::anchor_radius_m, "Move a node its lines contradict up to this far, m (0: off)")
      .field("wall_side_radius_m", &T::wall_side_radius_m, "Move a node drawn across a seen wall back, m (0: off)")
      .field("greedy_fallback_ratio", &T::greedy_fallback_ratio, "Take greedy's pick beyond this detour ratio (0: off)")
      .field("greedy_fallback_floor_m", &T::greedy_fallback_floor_m, "The fallback measures against at least this, m")
      .finish();
}

}  // namespace hnav::python
