#pragma once
/// @file
/// Procedural articulated scenes (seeded): kitchens (a counter row of cupboards with hinged doors and drawers,
/// wall cupboards, a table) and small apartments (rooms joined by hinged room doors, furniture with doors and
/// drawers). Every door and drawer is a real articulation (a keyframed node animation, p = 0 closed, p = 1 open);
/// regions of interest ("target_*") sit inside the cupboards and drawers, a "FloorProjection" plane 1 mm above the floor
/// marks the reachable camera surface (as in the thesis's cupboard scene; the camera height is the planner's
/// business), "floor" the floor, and a camera "Camera" overlooks the room.

#include <cstdint>
#include <string>

#include "hnav/scene/scene.hpp"

namespace hnav::scene {

/// What generateScene() builds.
enum class SceneKind { kKitchen, kApartment };

/// Options of generateScene().
struct GeneratorOptions {
  SceneKind kind = SceneKind::kKitchen;
  std::uint64_t seed = 1;          ///< every random choice
  int min_cupboards = 3;           ///< kitchen: counter cupboards, at least
  int max_cupboards = 6;           ///< kitchen: counter cupboards, at most
  int rooms = 3;                   ///< apartment: rooms in a row
  double door_angle_deg = 100.0;   ///< opening angle of hinged doors at p = 1
  bool textures = true;            ///< seeded procedural textures: wood furniture, tiled floor (and, closed, more)
  int texture_size = 256;          ///< pixels per side of each procedural texture
  bool closed = false;             ///< apartment: a front wall too, posters and low bookcases on the walls, a rug
                                   ///< (for walks inside; the overview camera then looks at the front wall)

  bool isValid(std::string* why) const;
  /// "kitchen" or "apartment"; throws InputError otherwise.
  static SceneKind parseKind(const std::string& text);
};

/// Builds the scene in memory (already classified and validated).
Scene generateScene(const GeneratorOptions& options);

}  // namespace hnav::scene
