#include "hnav/core/image.hpp"

#include <png.h>

#include <cctype>
#include <cstring>
#include <limits>
#include <memory>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav {
namespace {

/// Tokeniser for the PGM header: whitespace-separated fields, '#' comments to the end of the line.
class PgmHeaderReader {
 public:
  PgmHeaderReader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  /// The next header field as a non-negative integer ≤ max_value.
  std::uint64_t nextNumber(const char* what, std::uint64_t max_value) {
    skipSpaceAndComments();
    if (pos_ >= bytes_.size()) throw InputError(source_, std::string("truncated PGM header: missing ") + what, line_);
    if (!std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      throw InputError(source_, std::string("PGM header: ") + what + " is not a non-negative integer", line_);
    }
    std::uint64_t value = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      value = value * 10 + static_cast<std::uint64_t>(bytes_[pos_] - '0');
      if (value > max_value) {
        throw InputError(source_, std::string("PGM header: ") + what + " is too large (at most " +
                                      std::to_string(max_value) + ")", line_);
      }
      ++pos_;
    }
    return value;
  }

  /// Consumes the single whitespace byte that ends a P5 header; returns the offset of the pixel data.
  std::size_t endOfBinaryHeader() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      throw InputError(source_, "PGM header: expected whitespace before the pixel data", line_);
    }
    return pos_ + 1;
  }

  void skipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        break;
      }
    }
  }

  std::size_t position() const { return pos_; }
  void setPosition(std::size_t pos) { pos_ = pos; }
  int line() const { return line_; }

 private:
  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 2;  // after the magic number
  int line_ = 1;
};

std::uint8_t scaleSample(std::uint64_t value, std::uint64_t maxval) {
  return static_cast<std::uint8_t>((value * 255 + maxval / 2) / maxval);
}

}  // namespace

Image8 decodePgm(std::string_view bytes, const std::string& source) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw InputError(source, "not a PGM file (expected magic P5 or P2)");
  }
  const bool binary = bytes[1] == '5';
  PgmHeaderReader header(bytes, source);
  const std::uint64_t width = header.nextNumber("width", 1u << 20);
  const std::uint64_t height = header.nextNumber("height", 1u << 20);
  const std::uint64_t maxval = header.nextNumber("maxval", 65535);
  if (width == 0 || height == 0) throw InputError(source, "PGM header: zero width or height", header.line());
  if (maxval == 0) throw InputError(source, "PGM header: maxval must be between 1 and 65535", header.line());
  const std::uint64_t pixels = width * height;
  if (pixels > kMaxImagePixels) {
    throw InputError(source, "PGM header: " + std::to_string(width) + "x" + std::to_string(height) +
                                 " pixels is larger than the supported maximum", header.line());
  }
  const std::uint64_t bytes_per_sample = maxval > 255 ? 2 : 1;
  Image8 image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.channels = 1;
  if (binary) {
    const std::size_t offset = header.endOfBinaryHeader();
    const std::uint64_t available = bytes.size() - offset;
    if (available < pixels * bytes_per_sample) {
      throw InputError(source, "truncated PGM: header says " + std::to_string(width) + "x" +
                                   std::to_string(height) + " (" + std::to_string(pixels * bytes_per_sample) +
                                   " bytes) but only " + std::to_string(available) + " bytes of pixel data follow");
    }
    image.pixels.resize(pixels);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + offset);
    for (std::uint64_t i = 0; i < pixels; ++i) {
      const std::uint64_t v = bytes_per_sample == 2 ? (std::uint64_t{data[2 * i]} << 8) | data[2 * i + 1] : data[i];
      if (v > maxval) throw InputError(source, "PGM sample " + std::to_string(v) + " exceeds maxval");
      image.pixels[i] = bytes_per_sample == 2 || maxval != 255 ? scaleSample(v, maxval) : static_cast<std::uint8_t>(v);
    }
  } else {
    // Every ASCII sample takes at least two bytes (digit + separator), so the file size bounds the pixel count.
    if (pixels > bytes.size()) {
      throw InputError(source, "truncated PGM: header says " + std::to_string(width) + "x" +
                                   std::to_string(height) + " but the file is only " +
                                   std::to_string(bytes.size()) + " bytes");
    }
    image.pixels.resize(pixels);
    for (std::uint64_t i = 0; i < pixels; ++i) {
      header.skipSpaceAndComments();
      if (header.position() >= bytes.size()) {
        throw InputError(source, "truncated PGM: " + std::to_string(i) + " of " + std::to_string(pixels) +
                                     " samples present", header.line());
      }
      const std::uint64_t v = header.nextNumber("sample", 65535);
      if (v > maxval) throw InputError(source, "PGM sample " + std::to_string(v) + " exceeds maxval", header.line());
      image.pixels[i] = scaleSample(v, maxval);
    }
  }
  return image;
}

Image8 decodePng(std::string_view bytes, const std::string& source) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) {
    throw InputError(source, "not a PNG file (bad signature)");
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(source, "invalid PNG: " + message);
  }
  const bool color = (png.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = color ? (alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB) : (alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY);
  const std::uint64_t pixels = std::uint64_t{png.width} * png.height;
  if (png.width == 0 || png.height == 0 || pixels > kMaxImagePixels) {
    png_image_free(&png);
    throw InputError(source, "PNG dimensions " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                                 " are out of range");
  }
  Image8 image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.channels = static_cast<int>(PNG_IMAGE_SAMPLE_CHANNELS(png.format));
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(source, "invalid or truncated PNG: " + message);
  }
  png_image_free(&png);
  return image;
}

Image8 readImage(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) return decodePgm(bytes, path.string());
  if (bytes.size() >= 4 && static_cast<unsigned char>(bytes[0]) == 0x89 && bytes[1] == 'P') {
    return decodePng(bytes, path.string());
  }
  throw InputError(path.string(), bytes.empty() ? "empty image file" : "unsupported image format (expected PGM or PNG)");
}

std::string encodePgm(const Image8& image) {
  if (image.channels != 1) throw std::invalid_argument("encodePgm: image must have one channel");
  std::string out = "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size());
  return out;
}

std::string encodePng(const Image8& image) {
  if (image.channels < 1 || image.channels > 4) throw std::invalid_argument("encodePng: 1 to 4 channels");
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  static constexpr png_uint_32 kFormats[5] = {0, PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB, PNG_FORMAT_RGBA};
  png.format = kFormats[image.channels];
  png_alloc_size_t size = 0;
  if (png_image_write_to_memory(&png, nullptr, &size, 0, image.pixels.data(), 0, nullptr) == 0) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + png.message);
  }
  std::string out(size, '\0');
  if (png_image_write_to_memory(&png, out.data(), &size, 0, image.pixels.data(), 0, nullptr) == 0) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + png.message);
  }
  out.resize(size);
  return out;
}

}  // namespace hnav
