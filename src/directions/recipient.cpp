// Validation of the stranger recipient's rules (recipient.hpp).

#include "hnav/directions/recipient.hpp"

#include "hnav/core/error.hpp"

namespace hnav::directions {

bool RecipientOptions::isValid(std::string* why) const {
  if (!checkRange(landmark_cue_m, 0.0, 1000.0, "landmark_cue_m", why, true)) return false;
  if (!checkRange(landmark_beyond_m, 0.0, 1000.0, "landmark_beyond_m", why)) return false;
  if (!checkRange(visible_target_m, 0.0, 10000.0, "visible_target_m", why, true)) return false;
  if (!checkRange(line_of_sight_m, 0.0, 1000.0, "line_of_sight_m", why, true)) return false;
  if (!checkRange(street_sight_offset_m, 0.0, 100.0, "street_sight_offset_m", why)) return false;
  if (!checkRange(goal_landmark_m, 0.0, 1000.0, "goal_landmark_m", why, true)) return false;
  if (!checkRange(goal_distance_m, 0.0, 1000.0, "goal_distance_m", why)) return false;
  if (!checkRange(same_name_max_bend_deg, 0.0, 180.0, "same_name_max_bend_deg", why, true)) return false;
  if (!checkRange(straight_max_bend_deg, 0.0, 180.0, "straight_max_bend_deg", why, true)) return false;
  if (!checkRange(straight_margin_deg, 0.0, 180.0, "straight_margin_deg", why)) return false;
  if (!checkRange(max_count_m, 0.0, 10000.0, "max_count_m", why)) return false;
  if (!checkRange(short_way_m, 0.0, 100.0, "short_way_m", why)) return false;
  if (!checkRange(fork_view_m, 15.0, 200.0, "fork_view_m", why)) return false;
  if (!checkRange(fork_margin_deg, 0.0, 90.0, "fork_margin_deg", why, true)) return false;
  if (!checkRange(ordinal_margin_deg, 0.0, 90.0, "ordinal_margin_deg", why, true)) return false;
  if (!checkRange(path_max_bend_deg, 0.0, 180.0, "path_max_bend_deg", why, true)) return false;
  if (!checkRange(path_margin_deg, 0.0, 180.0, "path_margin_deg", why)) return false;
  if (!checkRange(double_turn_max_m, 0.0, 100.0, "double_turn_max_m", why)) return false;
  if (!checkRange(sidewalk_offset_m, 0.0, kBesideMaxM, "sidewalk_offset_m", why)) return false;
  if (max_count < 1 || max_count > 10) {
    if (why != nullptr) *why = "max_count must be a whole number in [1, 10]";
    return false;
  }
  return true;
}

void RecipientOptions::requireValid(const std::string& source) const { hnav::requireValid(*this, source); }

bool isMinorCategory(StreetCategory category) {
  return category == StreetCategory::kFootway || category == StreetCategory::kService;
}

}  // namespace hnav::directions
