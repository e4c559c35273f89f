// `hnav scene info|render|generate|synth-rgbd`: flags map onto hnav::scene options; the library does the work.

#include <iostream>
#include <memory>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/scene/generator.hpp"
#include "hnav/scene/load.hpp"
#include "hnav/scene/render_job.hpp"
#include "hnav/scene/synth_rgbd.hpp"

namespace hnav::cli {
namespace {

struct InfoArgs {
  std::string file;
  CommonOptions common;
};

int runInfo(const InfoArgs& a) {
  const scene::Scene s = scene::loadScene(a.file);
  const nlohmann::json info = s.infoJson();
  if (a.common.json) {
    printJson(info);
    return 0;
  }
  if (a.common.quiet) return 0;
  std::cout << a.file << ": " << info["nodes"].size() << " nodes, " << info["meshes"] << " meshes, "
            << info["triangles"] << " triangles, " << info["cameras"].size() << " cameras, " << info["lights"].size()
            << " lights\n";
  const auto& box = info["bounding_box"];
  std::cout << "bounding box   " << box["min"].dump() << " .. " << box["max"].dump() << " m\n";
  std::cout << "cameras       ";
  for (const auto& c : info["cameras"]) std::cout << " " << c["name"].get<std::string>();
  std::cout << "\narticulations  " << info["articulations"].size() << "\n";
  for (const auto& art : info["articulations"]) {
    std::cout << "  " << art["name"].get<std::string>() << "  " << art["type"].get<std::string>() << "  ["
              << art["range"][0] << ", " << art["range"][1] << "]\n";
  }
  const auto& sem = info["semantic"];
  std::cout << "regions of interest " << sem["regions_of_interest"].dump() << "\ncamera surfaces     "
            << sem["camera_surfaces"].dump() << "\nfloor               " << sem["floor"].dump() << "\n";
  return 0;
}

struct RenderArgs {
  std::string file;
  std::string camera;
  std::string pose;
  std::string intrinsics;
  std::vector<std::string> articulate;
  std::string what = "colour,depth";
  std::string renderer = "auto";
  int width = 640;
  double depth_scale = 1000.0;
  CommonOptions common;
};

int runRender(const RenderArgs& a) {
  if (a.common.out.empty()) throw InputError("--out", "a directory for the images is required");
  if (a.pose.empty() != a.intrinsics.empty()) throw InputError("--pose", "--pose and --intrinsics go together");
  const scene::Scene s = scene::loadScene(a.file);
  scene::RenderOptions options;
  options.camera = a.camera;
  if (!a.pose.empty()) options.pose = scene::parseCamera(a.pose, a.intrinsics);
  options.articulate = a.articulate;
  options.what = scene::RenderSelection::parse(a.what);
  options.renderer = scene::RenderOptions::parseRenderer(a.renderer);
  options.width = a.width;
  options.depth_scale = a.depth_scale;
  std::string why;
  if (!options.isValid(&why)) throw InputError("--width/--depth-scale", why);
  const scene::RenderSummary summary = scene::renderToFiles(s, options, a.common.out);
  if (a.common.json) {
    printJson(summary.toJson());
  } else if (!a.common.quiet) {
    if (!summary.fallback_reason.empty()) std::cerr << "hnav: note: ray casting: " << summary.fallback_reason << "\n";
    std::cout << summary.camera << " " << summary.width << "x" << summary.height << " with " << summary.renderer
              << " in " << summary.render_ms << " ms -> " << summary.files.size() << " files in " << a.common.out << "\n";
  }
  return 0;
}

struct GenerateArgs {
  std::string kind = "kitchen";
  int rooms = 3;
  bool closed = false;
  bool no_textures = false;
  std::string file;
  CommonOptions common;
};

int runGenerate(const GenerateArgs& a) {
  if (a.file.empty()) throw InputError("--out", "an output scene file (.glb or .dae) is required");
  scene::GeneratorOptions options;
  options.kind = scene::GeneratorOptions::parseKind(a.kind);
  options.seed = a.common.seed;
  options.rooms = a.rooms;
  options.closed = a.closed;
  options.textures = !a.no_textures;
  const scene::Scene s = scene::generateScene(options);
  scene::exportScene(s, a.file);
  if (a.common.json) {
    nlohmann::json info = s.infoJson();
    info["source"] = a.file;
    printJson(info);
  } else if (!a.common.quiet) {
    std::cout << a.file << ": " << a.kind << " (seed " << a.common.seed << "), " << s.nodes.size() << " nodes, "
              << s.articulations.size() << " articulations, " << s.semantic.regions_of_interest.size()
              << " regions of interest\n";
  }
  return 0;
}

struct SynthArgs {
  std::string file;
  std::string trajectory;
  std::string walk;
  int laps = 1;
  scene::GaitOptions gait;
  double rate = 30.0;
  std::string intrinsics = "525,525,319.5,239.5,640,480";
  std::vector<std::string> articulate;
  int blur = 1;
  bool noise = false;
  std::string renderer = "auto";
  CommonOptions common;
};

int runSynth(const SynthArgs& a) {
  if (a.common.out.empty()) throw InputError("--out", "a directory for the sequence is required");
  if (a.trajectory.empty() == a.walk.empty()) throw InputError("--trajectory", "give exactly one of --trajectory and --walk");
  const scene::Scene s = scene::loadScene(a.file);
  const std::vector<scene::StampedPose> trajectory =
      a.trajectory.empty() ? scene::walkTrajectory(scene::repeatWalk(scene::parseWaypoints(a.walk), a.laps), a.gait, a.rate)
                           : scene::readTumTrajectory(a.trajectory);
  scene::SynthRgbdOptions options;
  options.camera = scene::parseCamera("0,0,0,0,0,0,1", a.intrinsics);
  options.blur_samples = a.blur;
  options.depth_noise = a.noise;
  options.seed = a.common.seed;
  options.articulate = a.articulate;
  options.renderer = scene::RenderOptions::parseRenderer(a.renderer);
  std::string why;
  if (!options.isValid(&why)) throw InputError("--blur/--intrinsics", why);
  auto progress = makeProgress(a.common);
  const scene::SynthRgbdSummary summary = scene::synthesizeRgbd(s, trajectory, options, a.common.out, progress.get());
  if (a.common.json) {
    printJson(summary.toJson());
  } else if (!a.common.quiet) {
    std::cout << summary.frames << " RGB-D frames (TUM layout, depth scale 5000) with " << summary.renderer << " in "
              << summary.seconds << " s -> " << a.common.out << "\n";
  }
  return 0;
}

}  // namespace

void registerSceneCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* scene = app.add_subcommand("scene", std::string(systemSummary("scene")));
  scene->require_subcommand(1);

  auto info = std::make_shared<InfoArgs>();
  CLI::App* v = registry.addVerb(*scene, "info", "Nodes, meshes, cameras, bounding box, articulations of a scene",
                                 "hnav scene info ../shared/data/scenes/cupboard.dae --json",
                                 [info] { return runInfo(*info); });
  v->add_option("file", info->file, "Scene file (Collada, glTF 2, OBJ, PLY, URDF …)")->required();
  CommandRegistry::addCommonOptions(v, info->common, false, false);

  auto render = std::make_shared<RenderArgs>();
  v = registry.addVerb(*scene, "render", "Render colour, metric depth, normals, object ids to PNGs",
                       "hnav scene render cupboard.dae --camera NBVcam --articulate door=1 --out out/",
                       [render] { return runRender(*render); });
  v->add_option("file", render->file, "Scene file")->required();
  v->add_option("--camera", render->camera, "Scene camera name (default: the first)");
  v->add_option("--pose", render->pose, "x,y,z,qx,qy,qz,qw: world <- camera, OpenCV axes (x right, y down, z ahead)");
  v->add_option("--intrinsics", render->intrinsics, "fx,fy,cx,cy,w,h in pixels (with --pose)");
  v->add_option("--articulate", render->articulate, "NAME=P with P in [0,1] (repeatable; others stay at 0)");
  v->add_option("--what", render->what, "Comma list of colour,depth,normal,id");
  v->add_option("--renderer", render->renderer, "auto (GL, else ray cast), gl or raycast");
  v->add_option("--width", render->width, "Image width for scene cameras, pixels")
      ->check(numberIn(1, 16384));
  v->add_option("--depth-scale", render->depth_scale, "Depth PNG value per metre (1000 = mm; TUM uses 5000)")
      ->check(positiveUpTo(65535.0));
  CommandRegistry::addCommonOptions(v, render->common, true, false);

  auto generate = std::make_shared<GenerateArgs>();
  v = registry.addVerb(*scene, "generate", "Generate a seeded kitchen or apartment with doors and drawers",
                       "hnav scene generate --kind kitchen --seed 3 --out kitchen.glb",
                       [generate] { return runGenerate(*generate); });
  v->add_option("--kind", generate->kind, "kitchen or apartment");
  v->add_option("--out", generate->file, "Output scene file (.glb glTF 2 or .dae Collada)")->required();
  v->add_option("--seed", generate->common.seed, "Seed of every random choice");
  v->add_option("--rooms", generate->rooms, "Apartment: rooms in a row (1..10)")->check(numberIn(1, 10));
  v->add_flag("--closed", generate->closed, "Apartment: a front wall, posters and bookcases on the walls, a rug");
  v->add_flag("--no-textures", generate->no_textures, "Plain colours instead of the seeded procedural textures");
  v->add_flag("--json", generate->common.json, "Print the scene summary as JSON");
  v->add_flag("--quiet", generate->common.quiet, "No human summary");

  auto synth = std::make_shared<SynthArgs>();
  v = registry.addVerb(*scene, "synth-rgbd", "Synthetic RGB-D sequence (TUM layout) along a trajectory or a humanoid walk",
                       "hnav scene synth-rgbd kitchen.glb --walk 0.5,0.5;2.5,1.0 --blur 5 --noise --out seq/",
                       [synth] { return runSynth(*synth); });
  v->add_option("file", synth->file, "Scene file")->required();
  v->add_option("--trajectory", synth->trajectory, "TUM trajectory: timestamp tx ty tz qx qy qz qw (world <- camera)");
  v->add_option("--walk", synth->walk, "x,y;x,y;... floor polyline walked with a Nao's gait");
  v->add_option("--laps", synth->laps, "Walk the polyline this many times round (closed back to its start): loops")
      ->check(numberIn(1, 100));
  v->add_option("--corner-radius", synth->gait.corner_radius, "Corners of the walk rounded with this radius, m")
      ->check(numberIn(0.0, 10.0));
  v->add_option("--speed", synth->gait.speed, "Walking speed, m/s")
      ->check(positiveUpTo(10.0));
  v->add_option("--step-frequency", synth->gait.step_frequency, "Steps per second")
      ->check(positiveUpTo(20.0));
  v->add_option("--camera-height", synth->gait.camera_height, "Camera height above the floor, m")
      ->check(positiveUpTo(100.0));
  v->add_option("--pitch", synth->gait.camera_pitch_deg, "Optical axis below the horizontal, degrees")
      ->check(numberIn(-89.0, 89.0));
  v->add_option("--sway", synth->gait.sway, "Lateral sway amplitude, m")
      ->check(numberIn(0.0, 10.0));
  v->add_option("--bounce", synth->gait.bounce, "Vertical bounce amplitude, m")
      ->check(numberIn(0.0, 10.0));
  v->add_option("--rate", synth->rate, "Frames per second")
      ->check(positiveUpTo(1000.0));
  v->add_option("--intrinsics", synth->intrinsics, "fx,fy,cx,cy,w,h");
  v->add_option("--articulate", synth->articulate, "NAME=P for the whole sequence (repeatable)");
  v->add_option("--blur", synth->blur, "Motion blur: colour averaged over this many poses in the exposure (1 = off)")
      ->check(numberIn(1, 64));
  v->add_flag("--noise", synth->noise, "Kinect-like depth noise, quantisation and range limits");
  v->add_option("--renderer", synth->renderer, "auto, gl or raycast");
  CommandRegistry::addCommonOptions(v, synth->common, true, true);
}

}  // namespace hnav::cli
