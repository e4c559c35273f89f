#pragma once
/// @file
/// A small humanoid written in code, for the demo and for runs without $HNAV_DATA_DIR: legs, torso and head with
/// the Nao's link and joint names, proportions (hip offsets, thigh 0.1 m, tibia 0.1029 m, foot height 0.045 m),
/// joint axes and limits, the mimicked hip yaw-pitch and the top camera's optical frame, but no arms and
/// simplified masses, so HumanoidSpec's Nao defaults work on it. It is not the Nao: use robots/nao/nao.urdf for
/// that.

#include <string>

namespace hnav::coverage {

/// The URDF text of the small humanoid (robot name "small_humanoid").
std::string smallHumanoidUrdf();

}  // namespace hnav::coverage
