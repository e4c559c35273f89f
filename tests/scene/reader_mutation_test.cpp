// Seeded mutation of the scene readers on small files: OBJ and glTF (Assimp) and TUM trajectories. Each mutant
// loads into a valid scene (Scene::validate passes) or throws InputError (tests/support/mutation.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>

#include "hnav/scene/load.hpp"
#include "hnav/scene/synth_rgbd.hpp"
#include "mutation.hpp"
#include "test_support.hpp"

namespace hnav::scene {
namespace {

using hnav::testing::expectInputErrorOrValid;

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string sceneProblem(const Scene& scene) {
  try {
    scene.validate();
  } catch (const InputError& e) {
    return std::string("loaded a scene that fails validate(): ") + e.what();
  }
  return "";
}

const char* kObj =
    "# a box corner and a quad\no corner\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1.5\n"
    "vn 0 0 1\nf 1//1 2//1 3//1 4//1\nf 1 2 5\no lid\nv 2 2 2\nv 3 2 2\nv 3 3 2\nf 6 7 8\n";

// One triangle; its 44-byte buffer (3 float3 positions, 3 uint16 indices) as a data URI.
const char* kGltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"name": "tri", "mesh": 0, "translation": [0.5, 0, 0.25]}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]}
)";

TEST(SceneReaderMutation, ObjAndGltf) {
  hnav::testing::TempDir dir;
  writeBytes(dir / "s.gltf", kGltf);
  ASSERT_EQ(sceneProblem(loadScene(dir / "s.gltf")), "");  // the original is a valid scene
  for (const auto& [name, text, seed] : {std::tuple{"s.obj", kObj, 71}, std::tuple{"s.gltf", kGltf, 72}}) {
    const auto path = dir / name;
    expectInputErrorOrValid(text, 200, static_cast<std::uint64_t>(seed), [&path](const std::string& bytes) {
      writeBytes(path, bytes);
      return sceneProblem(loadScene(path));
    });
  }
}

TEST(SceneReaderMutation, TumTrajectory) {
  hnav::testing::TempDir dir;
  const std::string trajectory = "# timestamp tx ty tz qx qy qz qw\n1.0 0.5 0.25 1.2 0 0 0 1\n"
                                 "1.033 0.51 0.25 1.2 0 0.0087 0 0.99996\n1.066 0.52 0.26 1.21 0 0.017 0 0.99985\n";
  expectInputErrorOrValid(trajectory, 400, 73, [&dir](const std::string& bytes) {
    writeBytes(dir / "t.txt", bytes);
    double last = -std::numeric_limits<double>::infinity();
    for (const StampedPose& p : readTumTrajectory(dir / "t.txt")) {
      if (!p.pose.matrix().allFinite() || !(p.time > last)) return std::string("bad pose");
      const double det = p.pose.linear().determinant();
      if (!(std::abs(det - 1.0) < 1e-6)) return "rotation with determinant " + std::to_string(det);
      last = p.time;
    }
    return std::string();
  });
}

}  // namespace
}  // namespace hnav::scene
