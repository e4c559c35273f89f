#pragma once
// Grid kernels as full-screen passes (private to hnav::nbv): one fragment per grid cell, row 0 at the bottom
// (gl_FragCoord.y = 0.5 is row 0, as in core's grids), integer and float textures up and down.

#include <cstdint>
#include <string>
#include <vector>

#include "hnav/gl/objects.hpp"

namespace hnav::nbv::detail {

/// The GLSL ES header every nbv shader starts with (version, precisions).
extern const char* const kShaderHeader;
/// A vertex shader drawing one triangle that covers the viewport (three vertices, no attributes).
extern const char* const kFullscreenVertex;

/// A texture of `internal_format` (GL_R32UI, GL_R32F, GL_RG32I, GL_R8UI …), width × height, nearest filtering.
gl::Texture gridTexture(GLenum internal_format, int width, int height);
/// Replaces the whole texture's texels (tightly packed rows, row 0 first).
void uploadTexels(const gl::Texture& texture, int width, int height, GLenum format, GLenum type, const void* data);

/// Leaves the fixed-function state a grid pass needs: no depth test, blending, scissor or rasteriser discard
/// (another kernel on the same context may have left them on, or stopped by an exception before undoing them).
void resetGridState();
/// Draws the full-screen triangle with `program` into `framebuffer` (viewport width × height).
void drawGrid(const gl::Program& program, const gl::Framebuffer& framebuffer, int width, int height);

/// Binds `texture` to texture unit `unit` and the sampler uniform `name` of the current `program` to it.
void bindSampler(const gl::Program& program, const char* name, int unit, GLuint texture);

/// Reads colour attachment `attachment` (0 …) of `framebuffer`: an unsigned-integer texture's red channel.
std::vector<std::uint32_t> readUintTexels(const gl::Framebuffer& framebuffer, int attachment, int width, int height);
/// Reads colour attachment `attachment` of `framebuffer`: a float texture's red channel.
std::vector<float> readFloatTexels(const gl::Framebuffer& framebuffer, int attachment, int width, int height);

/// Throws gl::GlUnavailable("<what>: the GL driver lacks <feature>") when `available` is false.
void requireFeature(bool available, const std::string& what, const std::string& feature);

}  // namespace hnav::nbv::detail
