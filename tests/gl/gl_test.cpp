// hnav::gl on whatever EGL offers (llvmpipe in CI): context, probes, RAII objects, error reporting.

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "hnav/gl/context.hpp"
#include "hnav/gl/objects.hpp"

namespace hnav::gl {
namespace {

class GlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      context_ = std::make_unique<Context>(Context::create());
    } catch (const GlUnavailable& e) {
      reason_ = e.what();
    }
  }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override {
    if (!context_) GTEST_SKIP() << "skipped: no EGL device: " << reason_;
    context_->makeCurrent();
    glDisable(GL_RASTERIZER_DISCARD);  // a failed test must not leave state behind for the next one
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    while (glGetError() != GL_NO_ERROR) {
    }
  }
  static std::unique_ptr<Context> context_;
  static std::string reason_;
};
std::unique_ptr<Context> GlTest::context_;
std::string GlTest::reason_;

TEST_F(GlTest, FeaturesReportGles32WithTheChapter6Features) {
  const Features f = context_->features();
  EXPECT_GE(f.major * 10 + f.minor, 32) << f.version;
  EXPECT_TRUE(f.compute_shaders);
  EXPECT_TRUE(f.image_load_store);
  EXPECT_TRUE(f.atomic_counters);
  EXPECT_TRUE(f.transform_feedback);
  EXPECT_TRUE(f.float_colour_buffers);
  EXPECT_GE(f.max_texture_size, 2048);
  EXPECT_GE(f.max_draw_buffers, 4);
  EXPECT_FALSE(f.renderer.empty());
  EXPECT_EQ(f.toJson()["compute_shaders"], true);
}

TEST_F(GlTest, ComputeShaderSquaresAnSsboAndCountsWithAnAtomicCounter) {
  const std::string source = R"(#version 310 es
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Values { uint v[]; };
layout(binding = 0, offset = 0) uniform atomic_uint evens;
void main() {
  uint i = gl_GlobalInvocationID.x;
  v[i] = v[i] * v[i];
  if ((v[i] & 1u) == 0u) atomicCounterIncrement(evens);
})";
  Program program = Program::compute(source, "test/square.comp");
  std::vector<GLuint> values(256);
  for (GLuint i = 0; i < values.size(); ++i) values[i] = i;
  Buffer ssbo;
  ssbo.data(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(values.size() * sizeof(GLuint)), values.data(),
            GL_DYNAMIC_COPY);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, ssbo.id());
  Buffer counter;
  const GLuint zero = 0;
  counter.data(GL_ATOMIC_COUNTER_BUFFER, sizeof zero, &zero, GL_DYNAMIC_COPY);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, counter.id());
  program.use();
  glDispatchCompute(4, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  checkError("glDispatchCompute");
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, ssbo.id());
  const auto* mapped = static_cast<const GLuint*>(
      glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(values.size() * sizeof(GLuint)),
                       GL_MAP_READ_BIT));
  ASSERT_NE(mapped, nullptr);
  for (GLuint i = 0; i < values.size(); ++i) ASSERT_EQ(mapped[i], i * i) << i;
  glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, counter.id());
  const auto* count = static_cast<const GLuint*>(glMapBufferRange(GL_ATOMIC_COUNTER_BUFFER, 0, 4, GL_MAP_READ_BIT));
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(*count, 128u);  // i² is even exactly when i is
  glUnmapBuffer(GL_ATOMIC_COUNTER_BUFFER);
  checkError("readback");
}

TEST_F(GlTest, TransformFeedbackCapturesVertexOutputsAndTheQueryCountsThem) {
  Program program = Program::transformFeedback(R"(#version 300 es
out float doubled;
void main() { doubled = 2.0 * float(gl_VertexID) + 0.5; gl_Position = vec4(0.0); })",
                                               {"doubled"}, "test/feedback.vert");
  // A surfaceless context has no default framebuffer: even a discarded draw needs a complete FBO.
  Renderbuffer target;
  target.storage(GL_RGBA8, 1, 1);
  Framebuffer fbo;
  fbo.bind();
  fbo.attach(GL_COLOR_ATTACHMENT0, target);
  fbo.checkComplete("feedback target");
  VertexArray vao;
  vao.bind();
  Buffer captured;
  captured.data(GL_TRANSFORM_FEEDBACK_BUFFER, 10 * sizeof(float), nullptr, GL_DYNAMIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured.id());
  program.use();
  Query written;
  glEnable(GL_RASTERIZER_DISCARD);
  written.begin(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, 10);
  glEndTransformFeedback();
  written.end();
  glDisable(GL_RASTERIZER_DISCARD);
  checkError("transform feedback");
  EXPECT_EQ(written.result(), 10u);
  const auto* data = static_cast<const float*>(
      glMapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 10 * sizeof(float), GL_MAP_READ_BIT));
  ASSERT_NE(data, nullptr);
  for (int i = 0; i < 10; ++i) EXPECT_FLOAT_EQ(data[i], 2.0f * static_cast<float>(i) + 0.5f);
  glUnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
}

TEST_F(GlTest, FramebufferWithFloatAttachmentRendersAHalfScreenTriangle) {
  const int w = 8;
  const int h = 8;
  Texture colour;
  colour.storage2D(GL_R32F, w, h);
  Framebuffer fbo;
  fbo.bind();
  fbo.attach(GL_COLOR_ATTACHMENT0, colour);
  fbo.checkComplete("test fbo");
  Program program = Program::graphics(R"(#version 300 es
const vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0));
void main() { gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0); })",
                                      R"(#version 300 es
precision highp float;
uniform float value;
out float result;
void main() { result = value; })",
                                      "test/triangle");
  VertexArray vao;
  vao.bind();
  glViewport(0, 0, w, h);
  const float clear[4] = {-1.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferfv(GL_COLOR, 0, clear);
  program.use();
  glUniform1f(program.uniform("value"), 3.25f);
  Query samples;
  samples.begin(GL_ANY_SAMPLES_PASSED);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  samples.end();
  std::vector<float> pixels(static_cast<std::size_t>(w * h * 4));
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, pixels.data());
  checkError("glReadPixels");
  EXPECT_EQ(samples.result(), 1u);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float v = pixels[static_cast<std::size_t>((y * w + x) * 4)];
      // pixel centre (x+0.5, y+0.5) lies inside the triangle x + y < w
      EXPECT_FLOAT_EQ(v, x + y + 1 < w ? 3.25f : -1.0f) << x << "," << y;
    }
  }
}

TEST_F(GlTest, GeometryShaderRendersIntoEveryCubeFaceByLayer) {
  const Features f = context_->features();
  if (!f.geometry_shaders) GTEST_SKIP() << "skipped: " << f.renderer << " has no geometry shaders";
  const int size = 4;
  Texture cube;
  cube.storageCube(GL_R32F, size);
  Framebuffer layered;
  layered.bind();
  layered.attachLayered(GL_COLOR_ATTACHMENT0, cube);
  layered.checkComplete("layered cube");
  // One input triangle; the geometry shader emits it once per face with the face index as its value, and only
  // over the lower-left half of each face (x + y < 0 in NDC), so a wrong layer or a missing stage shows.
  Program program = Program::graphics(R"(#version 320 es
const vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0));
void main() { gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0); })",
                                      R"(#version 320 es
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out;
out float face;
void main() {
  for (int layer = 0; layer < 6; ++layer) {
    for (int k = 0; k < 3; ++k) {
      gl_Layer = layer;
      face = float(layer) + 1.0;
      gl_Position = gl_in[k].gl_Position;
      EmitVertex();
    }
    EndPrimitive();
  }
})",
                                      R"(#version 320 es
precision highp float;
in float face;
out float result;
void main() { result = face; })",
                                      "test/layers");
  VertexArray vao;
  vao.bind();
  glViewport(0, 0, size, size);
  const float clear[4] = {-1.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferfv(GL_COLOR, 0, clear);
  program.use();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  checkError("glDrawArrays (layered)");
  Framebuffer one;
  one.bind();
  for (int face = 0; face < 6; ++face) {
    one.attachCubeFace(GL_COLOR_ATTACHMENT0, cube, face);
    one.checkComplete("cube face");
    std::vector<float> pixels(static_cast<std::size_t>(size * size * 4));
    glReadPixels(0, 0, size, size, GL_RGBA, GL_FLOAT, pixels.data());
    checkError("glReadPixels (cube face)");
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const float v = pixels[static_cast<std::size_t>((y * size + x) * 4)];
        EXPECT_FLOAT_EQ(v, x + y + 1 < size ? static_cast<float>(face + 1) : -1.0f) << face << ": " << x << "," << y;
      }
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_THROW(one.attachCubeFace(GL_COLOR_ATTACHMENT0, cube, 6), std::invalid_argument);
}

TEST_F(GlTest, GeometryImageAccessProbeAndItsFallbackNote) {
  Features f = context_->features();
  EXPECT_EQ(f.geometry_image_access, f.geometry_shaders && f.max_geometry_image_uniforms > 0);
  EXPECT_EQ(f.toJson()["geometry_image_access"], f.geometry_image_access);
  EXPECT_EQ(f.geometryImageAccessNote("ping-pong").empty(), f.geometry_image_access);
  // A driver without it (the thesis's notebook GPU): the note names the limit and the fallback.
  f.geometry_shaders = true;
  f.max_geometry_image_uniforms = 0;
  f.geometry_image_access = false;
  const std::string note = f.geometryImageAccessNote("Algorithm 6.2 (ping-pong)");
  EXPECT_NE(note.find("GL_MAX_GEOMETRY_IMAGE_UNIFORMS is 0"), std::string::npos) << note;
  EXPECT_NE(note.find("Algorithm 6.2 (ping-pong)"), std::string::npos) << note;
  f.geometry_shaders = false;
  EXPECT_NE(f.geometryImageAccessNote("x").find("no geometry shaders"), std::string::npos);
}

TEST_F(GlTest, ShaderErrorsNameTheSourceAndCarryTheLog) {
  try {
    Program::graphics("#version 300 es\nvoid main() { gl_Position = undefined_thing; }\n",
                      "#version 300 es\nvoid main() {}\n", "shaders/broken.vert");
    FAIL() << "compiled a broken shader";
  } catch (const GlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("shaders/broken.vert"), std::string::npos) << what;
    EXPECT_NE(what.find("vertex"), std::string::npos) << what;
    EXPECT_NE(what.find("undefined_thing"), std::string::npos) << what;
  }
}

TEST_F(GlTest, GlErrorsNameTheCall) {
  glBindBuffer(GL_TEXTURE_2D, 0);  // not a buffer target
  try {
    checkError("glBindBuffer(GL_TEXTURE_2D)");
    FAIL() << "no error reported";
  } catch (const GlError& e) {
    EXPECT_STREQ(e.what(), "glBindBuffer(GL_TEXTURE_2D): GL_INVALID_ENUM");
  }
  Texture texture;
  EXPECT_THROW(texture.storage2D(GL_RGBA8, -4, 4), GlError);
  Framebuffer empty;
  empty.bind();
  EXPECT_THROW(empty.checkComplete("empty"), GlError);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST_F(GlTest, MissingUniformIsAnError) {
  Program program = Program::graphics("#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n",
                                      "#version 300 es\nvoid main() {}\n", "test/plain");
  EXPECT_THROW((void)program.uniform("nope"), GlError);
}

TEST(GlOptions, InvalidOptionsAreRejected) {
  ContextOptions options;
  options.allow_device = false;
  options.allow_surfaceless = false;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_THROW(Context::create(options), GlUnavailable);
  options = ContextOptions{};
  options.device = -3;
  EXPECT_FALSE(options.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::gl
