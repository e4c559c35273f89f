// Alg. 6.1: inflation cost maps by jump flooding on the GPU, and the exact CPU reference (core's EDT).

#include "hnav/nbv/cost_map.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "gl_grid.hpp"
#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"

namespace hnav::nbv {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

void checkInput(const GridMask& obstacles, double resolution, const CostMapOptions& options) {
  requireValid(options, "cost map options");
  if (obstacles.empty()) throw InputError("obstacle map", "the grid is empty");
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw InputError("obstacle map", "the resolution must be a positive finite number of metres per cell");
  }
}

// Seeds: every obstacle cell names itself, every other cell names no obstacle (-1, -1).
const char* const kSeedFragment = R"(
uniform highp usampler2D u_obstacles;
layout(location = 0) out ivec2 o_seed;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  o_seed = texelFetch(u_obstacles, p, 0).r != 0u ? p : ivec2(-1);
}
)";

// One jump-flood pass: keep the nearest of the seeds named by the 3 × 3 cells `u_step` apart.
const char* const kJumpFragment = R"(
uniform highp isampler2D u_seeds;
uniform int u_step;
layout(location = 0) out ivec2 o_seed;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_seeds, 0);
  ivec2 best = ivec2(-1);
  int best_d2 = 0x7fffffff;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = p + ivec2(dx, dy) * u_step;
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      ivec2 s = texelFetch(u_seeds, q, 0).xy;
      if (s.x < 0) continue;
      ivec2 v = s - p;
      int d2 = v.x * v.x + v.y * v.y;
      if (d2 < best_d2) { best_d2 = d2; best = s; }
    }
  }
  o_seed = best;
}
)";

// Distance to the named seed (metres) and the inflation cost of eq. 6.1.
const char* const kCostFragment = R"(
uniform highp isampler2D u_seeds;
uniform float u_resolution;
uniform float u_cost_distance;
uniform float u_edge_cost;
uniform float u_decay;
layout(location = 0) out float o_distance;
layout(location = 1) out float o_cost;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 s = texelFetch(u_seeds, p, 0).xy;
  float inf = uintBitsToFloat(0x7f800000u);
  if (s.x < 0) { o_distance = inf; o_cost = u_decay > 0.0 ? 0.0 : u_edge_cost; return; }
  ivec2 v = s - p;
  float d = sqrt(float(v.x * v.x + v.y * v.y)) * u_resolution;
  o_distance = d;
  o_cost = (d == 0.0 || d < u_cost_distance) ? inf : u_edge_cost * exp(-u_decay * (d - u_cost_distance));
}
)";

}  // namespace

bool CostMapOptions::isValid(std::string* why) const {
  return checkRange(cost_distance, 0.0, 1e3, "cost_distance", why) &&
         checkRange(edge_cost, 0.0, 1e6, "edge_cost", why) && checkRange(decay, 0.0, 1e6, "decay", why) &&
         checkRange(refine_passes, 0, 8, "refine_passes", why);
}

float inflationCost(float distance_m, const CostMapOptions& options) {
  const auto cost_distance = static_cast<float>(options.cost_distance);
  if (distance_m == 0.0f || distance_m < cost_distance) return kInf;
  if (std::isinf(distance_m)) return options.decay > 0.0 ? 0.0f : static_cast<float>(options.edge_cost);
  return static_cast<float>(options.edge_cost) *
         std::exp(-static_cast<float>(options.decay) * (distance_m - cost_distance));
}

CostMap costMapCpu(const GridMask& obstacles, double resolution, const CostMapOptions& options) {
  checkInput(obstacles, resolution, options);
  CostMap map;
  map.resolution = resolution;
  map.distance = euclideanDistanceTransform(obstacles);
  map.cost = Grid2D<float>(obstacles.width(), obstacles.height(), 0.0f);
  const auto res = static_cast<float>(resolution);
  for (std::size_t i = 0; i < map.distance.size(); ++i) {
    map.distance[i] *= res;
    map.cost[i] = inflationCost(map.distance[i], options);
  }
  return map;
}

nlohmann::json DistanceError::toJson() const {
  return {{"max_error_m", max_error}, {"mean_error_m", mean_error}, {"wrong_fraction", wrong_fraction},
          {"compared_cells", compared}};
}

DistanceError compareDistances(const Grid2D<float>& approximate, const Grid2D<float>& exact, double resolution) {
  if (approximate.width() != exact.width() || approximate.height() != exact.height()) {
    throw std::logic_error("compareDistances: grids of different sizes");
  }
  DistanceError e;
  double sum = 0.0;
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double a = approximate[i], b = exact[i];
    if (std::isinf(a) && std::isinf(b)) continue;
    ++e.compared;
    const double err = (std::isinf(a) || std::isinf(b)) ? std::numeric_limits<double>::infinity() : std::abs(a - b);
    if (err > 1e-4 * resolution) ++wrong;
    e.max_error = std::max(e.max_error, err);
    sum += err;
  }
  if (e.compared > 0) {
    e.mean_error = sum / static_cast<double>(e.compared);
    e.wrong_fraction = static_cast<double>(wrong) / static_cast<double>(e.compared);
  }
  return e;
}

struct GlCostMapper::State {
  State(gl::Program seed_program, gl::Program jump_program, gl::Program cost_program)
      : seed(std::move(seed_program)), jump(std::move(jump_program)), cost(std::move(cost_program)) {}
  gl::Program seed, jump, cost;
  gl::VertexArray vao;
  gl::Texture obstacles, seeds[2], distance, costs;
  gl::Framebuffer seed_fbo[2], out_fbo;
  int width = 0, height = 0, current = 0;
  double resolution = 0.05;
};

GlCostMapper::GlCostMapper(const gl::Context& context) {
  context.makeCurrent();
  const gl::Features features = context.features();
  detail::requireFeature(features.float_colour_buffers, "cost map (Alg. 6.1)", "32-bit float colour buffers");
  const std::string header = detail::kShaderHeader;
  state_ = std::make_unique<State>(
      gl::Program::graphics(detail::kFullscreenVertex, header + kSeedFragment, "nbv/cost_map seed"),
      gl::Program::graphics(detail::kFullscreenVertex, header + kJumpFragment, "nbv/cost_map jump"),
      gl::Program::graphics(detail::kFullscreenVertex, header + kCostFragment, "nbv/cost_map cost"));
}

GlCostMapper::~GlCostMapper() = default;
GlCostMapper::GlCostMapper(GlCostMapper&&) noexcept = default;
GlCostMapper& GlCostMapper::operator=(GlCostMapper&&) noexcept = default;

void GlCostMapper::upload(const GridMask& obstacles, double resolution) {
  checkInput(obstacles, resolution, CostMapOptions{});
  State& s = *state_;
  const int w = obstacles.width(), h = obstacles.height();
  if (w != s.width || h != s.height) {
    s.width = w;
    s.height = h;
    s.obstacles = detail::gridTexture(GL_R8UI, w, h);
    for (int i = 0; i < 2; ++i) {
      s.seeds[i] = detail::gridTexture(GL_RG32I, w, h);
      s.seed_fbo[i] = gl::Framebuffer();
      s.seed_fbo[i].bind();
      s.seed_fbo[i].attach(GL_COLOR_ATTACHMENT0, s.seeds[i]);
      s.seed_fbo[i].checkComplete("nbv/cost_map seeds");
    }
    s.distance = detail::gridTexture(GL_R32F, w, h);
    s.costs = detail::gridTexture(GL_R32F, w, h);
    s.out_fbo = gl::Framebuffer();
    s.out_fbo.bind();
    s.out_fbo.attach(GL_COLOR_ATTACHMENT0, s.distance);
    s.out_fbo.attach(GL_COLOR_ATTACHMENT1, s.costs);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, buffers);
    s.out_fbo.checkComplete("nbv/cost_map output");
  }
  s.resolution = resolution;
  detail::uploadTexels(s.obstacles, w, h, GL_RED_INTEGER, GL_UNSIGNED_BYTE, obstacles.data().data());
}

void GlCostMapper::run(const CostMapOptions& options) {
  requireValid(options, "cost map options");
  State& s = *state_;
  if (s.width == 0) throw std::logic_error("GlCostMapper::run before upload");
  s.vao.bind();
  detail::resetGridState();
  s.seed.use();
  detail::bindSampler(s.seed, "u_obstacles", 0, s.obstacles.id());
  detail::drawGrid(s.seed, s.seed_fbo[0], s.width, s.height);
  int current = 0;
  int n = 1;
  while (n < std::max(s.width, s.height)) n *= 2;
  std::vector<int> steps;
  for (int step = n / 2; step >= 1; step /= 2) steps.push_back(step);
  for (int i = 0; i < options.refine_passes; ++i) steps.push_back(1);
  s.jump.use();
  const GLint step_uniform = s.jump.uniform("u_step");
  for (int step : steps) {
    detail::bindSampler(s.jump, "u_seeds", 0, s.seeds[current].id());
    glUniform1i(step_uniform, step);
    detail::drawGrid(s.jump, s.seed_fbo[1 - current], s.width, s.height);
    current = 1 - current;
  }
  s.cost.use();
  detail::bindSampler(s.cost, "u_seeds", 0, s.seeds[current].id());
  glUniform1f(s.cost.uniform("u_resolution"), static_cast<float>(s.resolution));
  glUniform1f(s.cost.uniform("u_cost_distance"), static_cast<float>(options.cost_distance));
  glUniform1f(s.cost.uniform("u_edge_cost"), static_cast<float>(options.edge_cost));
  glUniform1f(s.cost.uniform("u_decay"), static_cast<float>(options.decay));
  detail::drawGrid(s.cost, s.out_fbo, s.width, s.height);
  s.current = current;
}

CostMap GlCostMapper::download() const {
  const State& s = *state_;
  CostMap map;
  map.resolution = s.resolution;
  map.distance = Grid2D<float>(s.width, s.height);
  map.cost = Grid2D<float>(s.width, s.height);
  map.distance.data() = detail::readFloatTexels(s.out_fbo, 0, s.width, s.height);
  map.cost.data() = detail::readFloatTexels(s.out_fbo, 1, s.width, s.height);
  return map;
}

CostMap GlCostMapper::compute(const GridMask& obstacles, double resolution, const CostMapOptions& options) {
  checkInput(obstacles, resolution, options);
  upload(obstacles, resolution);
  run(options);
  return download();
}

unsigned GlCostMapper::costTexture() const { return state_->costs.id(); }

}  // namespace hnav::nbv
