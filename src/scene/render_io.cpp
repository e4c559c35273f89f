// Render selections and PNG output (8-bit colour and normals, 16-bit depth and ids).

#include <png.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/scene/render.hpp"

namespace hnav::scene {
namespace {

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void flushNothing(png_structp) {}

}  // namespace

RenderSelection RenderSelection::parse(const std::string& list, const std::string& source) {
  RenderSelection selection{false, false, false, false};
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "colour" || item == "color") selection.colour = true;
    else if (item == "depth") selection.depth = true;
    else if (item == "normal" || item == "normals") selection.normal = true;
    else if (item == "id" || item == "ids") selection.object_id = true;
    else throw InputError(source, "unknown image '" + item + "' (use colour, depth, normal, id)");
  }
  if (!(selection.colour || selection.depth || selection.normal || selection.object_id)) {
    throw InputError(source, "selects no image");
  }
  return selection;
}

std::string encodePng16(int width, int height, const std::vector<std::uint16_t>& pixels) {
  if (width < 1 || height < 1 || pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::logic_error("encodePng16: size does not match the pixels");
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) throw std::runtime_error("png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  std::string out;
  std::vector<std::uint8_t> row(2 * static_cast<std::size_t>(width));
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed to encode a 16-bit image");
  }
  png_set_write_fn(png, &out, appendBytes, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 16, PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint16_t v = pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
      row[2 * static_cast<std::size_t>(x)] = static_cast<std::uint8_t>(v >> 8);  // PNG is big-endian
      row[2 * static_cast<std::size_t>(x) + 1] = static_cast<std::uint8_t>(v & 0xFF);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string encodeColourPng(const RenderImages& images) {
  Image8 image;
  image.width = images.width;
  image.height = images.height;
  image.channels = 3;
  image.pixels = images.colour;
  return encodePng(image);
}

std::vector<std::filesystem::path> writeRenderImages(const RenderImages& images, const std::filesystem::path& dir,
                                                     double depth_scale) {
  if (!(depth_scale > 0.0 && std::isfinite(depth_scale))) throw InputError("--depth-scale", "must be > 0");
  ensureDirectory(dir);
  std::vector<std::filesystem::path> written;
  const auto pixels = static_cast<std::size_t>(images.width) * static_cast<std::size_t>(images.height);
  if (!images.colour.empty()) {
    writeFileAtomic(dir / "colour.png", encodeColourPng(images));
    written.push_back(dir / "colour.png");
  }
  if (!images.depth.empty()) {
    std::vector<std::uint16_t> depth(pixels, 0);
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
      const double value = std::round(images.depth[i] * depth_scale);
      if (value > 65535.0) ++beyond;  // beyond the 16-bit range: written as 0 (no reading)
      depth[i] = value > 0.0 && value <= 65535.0 ? static_cast<std::uint16_t>(value) : 0;
    }
    writeFileAtomic(dir / "depth.png", encodePng16(images.width, images.height, depth));
    writeJsonAtomic(dir / "depth.json", {{"file", "depth.png"},
                                         {"depth_scale", depth_scale},
                                         {"unit", "metres = value / depth_scale; 0 = no surface"},
                                         {"pixels_beyond_range", beyond}});
    written.push_back(dir / "depth.png");
    written.push_back(dir / "depth.json");
  }
  if (!images.normal.empty()) {
    Image8 image;
    image.width = images.width;
    image.height = images.height;
    image.channels = 3;
    image.pixels.resize(3 * pixels);
    for (std::size_t i = 0; i < 3 * pixels; ++i) {
      image.pixels[i] = static_cast<std::uint8_t>(std::lround(127.5 * (std::clamp(images.normal[i], -1.0f, 1.0f) + 1.0f)));
    }
    writeFileAtomic(dir / "normal.png", encodePng(image));
    written.push_back(dir / "normal.png");
  }
  if (!images.object_id.empty()) {
    std::vector<std::uint16_t> ids(pixels);
    for (std::size_t i = 0; i < pixels; ++i) ids[i] = static_cast<std::uint16_t>(std::min<std::uint32_t>(images.object_id[i], 65535));
    writeFileAtomic(dir / "id.png", encodePng16(images.width, images.height, ids));
    written.push_back(dir / "id.png");
  }
  return written;
}

}  // namespace hnav::scene
