#pragma once
/// @file
/// Pictures of a route for people to check: the streets around it (wider for bigger categories), the route,
/// its decision points, nearby landmarks with names, optionally numbered instruction ends with the landmarks they
/// name, and a text panel below the map (one line per numbered instruction). PNG (viz/picture.hpp) and SVG.

#include <filesystem>
#include <string>
#include <vector>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/route.hpp"

namespace hnav::directions {

/// Landmarks within `radius_m` of the route, most salient first (at most `limit`).
std::vector<int> landmarksNearRoute(const WalkingMap& map, const Route& route, double radius_m = 120.0, int limit = 40);

/// One numbered instruction of a picture: where it ends (decision point index), the text for the panel, and the
/// landmarks it names (labelled in bold).
struct NumberedInstruction {
  int to = 0;
  std::string text;
  std::vector<int> landmarks;
};

/// Draws the route with numbered instructions (none: the plain route) and writes a PNG and/or an SVG (an empty
/// path skips that format); `title` heads the text panel. The longer side of the map area is about size_px.
void saveRoutePictures(const WalkingMap& map, const Route& route, const std::vector<NumberedInstruction>& numbered,
                       const std::filesystem::path& png, const std::filesystem::path& svg, int size_px = 1000,
                       const std::string& title = "");

/// The numbered instructions of a description (text = its sentences).
std::vector<NumberedInstruction> numberedInstructions(const Description& description);

/// Draws the route (and, when description is not null, numbered instruction end points and the landmarks it
/// names) and writes a PNG of about size_px on its longer side.
void saveRoutePicture(const WalkingMap& map, const Route& route, const std::filesystem::path& png,
                      const Description* description = nullptr, int size_px = 1000);

}  // namespace hnav::directions
