// `hnav scene render` as a library call.

#include "hnav/scene/render_job.hpp"

#include <chrono>
#include <stdexcept>

#include "hnav/core/error.hpp"

namespace hnav::scene {

AutoRenderer::AutoRenderer(RendererKind kind) {
  if (kind != RendererKind::kRayCast) {
    try {
      context_ = std::make_unique<gl::Context>(gl::Context::create());
      gl_ = std::make_unique<GlRenderer>(*context_);
      name_ = "gl (" + context_->features().renderer + ")";
      return;
    } catch (const gl::GlUnavailable& e) {
      if (kind == RendererKind::kGl) throw;
      fallback_reason_ = e.what();
    }
  }
  name_ = "raycast (Embree)";
}

AutoRenderer::~AutoRenderer() {
  gl_.reset();  // GL objects go before their context
  context_.reset();
}

void AutoRenderer::setGeometry(const PosedGeometry& geometry) {
  if (gl_) {
    gl_->setGeometry(geometry);
  } else {
    ray_ = std::make_unique<RayCaster>(geometry);
  }
}

RenderImages AutoRenderer::render(const CameraModel& camera, const RenderSelection& what) {
  if (gl_) return gl_->render(camera, what);
  if (!ray_) throw std::logic_error("AutoRenderer::render before setGeometry");
  return ray_->render(camera, what);
}

bool RenderOptions::isValid(std::string* why) const {
  std::string reason;
  if (width < 1 || width > 16384) reason = "width must lie in 1..16384";
  else if (!(depth_scale > 0.0 && depth_scale <= 65535.0)) reason = "depth_scale must lie in (0, 65535]";
  else if (pose && !pose->isValid(&reason)) reason = "pose: " + reason;
  if (why != nullptr) *why = reason;
  return reason.empty();
}

RendererKind RenderOptions::parseRenderer(const std::string& text) {
  if (text == "auto") return RendererKind::kAuto;
  if (text == "gl") return RendererKind::kGl;
  if (text == "raycast") return RendererKind::kRayCast;
  throw InputError("--renderer", "must be auto, gl or raycast, not '" + text + "'");
}

nlohmann::json RenderSummary::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : files) list.push_back(f.string());
  return {{"renderer", renderer}, {"fallback_reason", fallback_reason}, {"camera", camera}, {"width", width},
          {"height", height}, {"render_ms", render_ms}, {"files", list}};
}

CameraModel selectCamera(const Scene& scene, const RenderOptions& options, const ArticulationState& state,
                         std::string* name) {
  if (options.pose) {
    if (name != nullptr) *name = "pose";
    return *options.pose;
  }
  int index = 0;
  if (!options.camera.empty()) {
    index = scene.findCamera(options.camera);
    if (index < 0) {
      std::string known;
      for (const auto& c : scene.cameras) known += (known.empty() ? "" : ", ") + c.name;
      throw InputError("--camera", "no camera '" + options.camera + "' (known: " + (known.empty() ? "none" : known) + ")");
    }
  } else if (scene.cameras.empty()) {
    throw InputError(scene.source, "has no camera: give --pose and --intrinsics");
  }
  if (name != nullptr) *name = scene.cameras[static_cast<std::size_t>(index)].name;
  return sceneCamera(scene, index, state, options.width);
}

RenderSummary renderToFiles(const Scene& scene, const RenderOptions& options, const std::filesystem::path& dir) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("render options", why);
  ArticulationState state = ArticulationState::uniform(scene, 0.0);
  for (const auto& assignment : options.articulate) state.parseAndSet(scene, assignment);
  RenderSummary summary;
  const CameraModel camera = selectCamera(scene, options, state, &summary.camera);
  const PosedGeometry geometry = poseScene(scene, state);
  summary.width = camera.width;
  summary.height = camera.height;
  AutoRenderer renderer(options.renderer);
  renderer.setGeometry(geometry);
  const auto start = std::chrono::steady_clock::now();
  const RenderImages images = renderer.render(camera, options.what);
  summary.render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  summary.renderer = renderer.name();
  summary.fallback_reason = renderer.fallbackReason();
  summary.files = writeRenderImages(images, dir, options.depth_scale);
  return summary;
}

}  // namespace hnav::scene
