#include "hnav/directions/instruction.hpp"

namespace hnav::directions {

int Instruction::slots() const {
  int n = 1;  // the movement itself
  if (anchor != Anchor::kNext && anchor != Anchor::kGoal) ++n;
  n += static_cast<int>(name_out) + static_cast<int>(category_out) + static_cast<int>(name_along);
  n += static_cast<int>(follow_path) + static_cast<int>(isDoubleTurn());
  n += static_cast<int>(side_pick != 0) + static_cast<int>(ordinal != 0);
  n += static_cast<int>(passing_landmark >= 0) + static_cast<int>(heading_landmark >= 0);
  n += static_cast<int>(start_frame != StartFrame::kNone);
  return n;
}

std::string_view abstractionName(Abstraction a) {
  static constexpr std::string_view k[] = {"turn_by_turn", "chunked", "destination"};
  return k[static_cast<int>(a)];
}

std::string_view anchorName(Anchor a) {
  static constexpr std::string_view k[] = {"next",  "counter", "side_counter", "landmark", "metric",
                                           "cross_street", "cross_category", "goal", "times", "destination"};
  return k[static_cast<int>(a)];
}

std::string_view turnDirectionName(TurnDirection d) {
  static constexpr std::string_view k[] = {"straight", "slight_left", "left", "sharp_left",
                                           "slight_right", "right", "sharp_right"};
  return k[static_cast<int>(d)];
}

std::string_view turnFrameName(TurnFrame f) {
  static constexpr std::string_view k[] = {"none", "egocentric", "cardinal", "counter"};
  return k[static_cast<int>(f)];
}

std::string_view startFrameName(StartFrame f) {
  static constexpr std::string_view k[] = {"none", "cardinal", "landmark", "street"};
  return k[static_cast<int>(f)];
}

std::string_view startCueName(StartCue c) {
  static constexpr std::string_view k[] = {"",
                                           "street towards a street",
                                           "landmark ahead",
                                           "landmark beside",
                                           "landmark behind",
                                           "landmark at the first turn",
                                           "street towards its end",
                                           "street towards a street further on",
                                           "street away from a street behind",
                                           "landmark ahead to one side",
                                           "landmark behind to one side"};
  return k[static_cast<int>(c)];
}

std::string_view cardinalName(int cardinal) {
  static constexpr std::string_view k[] = {"north", "north-east", "east", "south-east",
                                           "south", "south-west", "west", "north-west"};
  return cardinal >= 0 && cardinal < 8 ? k[cardinal] : std::string_view("?");
}

bool isLeft(TurnDirection d) {
  return d == TurnDirection::kSlightLeft || d == TurnDirection::kLeft || d == TurnDirection::kSharpLeft;
}

nlohmann::json Instruction::toJson() const {
  nlohmann::json j = {{"from", from},
                      {"to", to},
                      {"abstraction", abstractionName(abstraction)},
                      {"anchor", anchorName(anchor)},
                      {"turn_frame", turnFrameName(turn_frame)},
                      {"turn", turnDirectionName(turn)},
                      {"start_frame", startFrameName(start_frame)},
                      {"name_out", name_out},
                      {"category_out", category_out},
                      {"name_along", name_along},
                      {"slots", slots()}};
  if (counter > 0) j["counter"] = counter;
  if (anchor == Anchor::kMetric) j["metric_m"] = metric_m;
  if (anchor_landmark >= 0) j["anchor_landmark"] = anchor_landmark;
  if (anchor_street >= 0) j["anchor_street"] = anchor_street;
  if (anchor == Anchor::kCrossCategory) j["anchor_category"] = streetCategoryName(anchor_category);
  if (cardinal >= 0) j["cardinal"] = cardinalName(cardinal);
  if (start_cardinal >= 0) j["start_cardinal"] = cardinalName(start_cardinal);
  if (start_landmark >= 0) j["start_landmark"] = start_landmark;
  if (start_street >= 0) j["start_street"] = start_street;
  if (start_cue_street >= 0) j["start_cue_street"] = start_cue_street;
  if (start_cue != StartCue::kNone) j["start_cue"] = startCueName(start_cue);
  if (start_frame != StartFrame::kCardinal && start_side != StartSide::kAhead) {
    static constexpr std::string_view kSides[] = {"ahead", "left", "right", "behind", "ahead left", "ahead right",
                                                  "behind left", "behind right"};
    j["start_side"] = kSides[static_cast<int>(start_side)];
  }
  if (passing_landmark >= 0) j["passing_landmark"] = passing_landmark, j["passing_side"] = passing_side;
  if (heading_landmark >= 0) j["heading_landmark"] = heading_landmark;
  if (side_pick != 0) j["side_pick"] = side_pick > 0 ? "sharpest" : "least_sharp";
  if (ordinal != 0) j["ordinal"] = ordinal;
  if (ways_side_by_side) j["ways_side_by_side"] = true;
  if (follow_path) j["follow_path"] = true;
  if (isDoubleTurn()) j["then_turn"] = turnDirectionName(then_turn);
  return j;
}

}  // namespace hnav::directions
