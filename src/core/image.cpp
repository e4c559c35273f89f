#include "hnav/core/image.hpp"

#include <png.h>

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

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

namespace {

// State of one PNG decode, on the heap: libpng reports errors by longjmp, so nothing that the jump could leave
// half-updated lives in registers of the function that calls setjmp.
struct PngDecode {
  std::string_view bytes;
  std::size_t pos = 0;
  char message[200] = {};
  png_structp png = nullptr;
  png_infop info = nullptr;
  png_uint_32 width = 0, height = 0;
  int channels = 0, bit_depth = 0;
  std::vector<std::uint8_t> raw;  // decoded rows as libpng gives them (16-bit samples big-endian)
  std::vector<png_bytep> rows;

  ~PngDecode() { png_destroy_read_struct(&png, &info, nullptr); }
};

void pngError(png_structp png, png_const_charp message) {
  auto* d = static_cast<PngDecode*>(png_get_error_ptr(png));
  std::snprintf(d->message, sizeof(d->message), "%s", message);
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

void pngRead(png_structp png, png_bytep out, png_size_t n) {
  auto* d = static_cast<PngDecode*>(png_get_io_ptr(png));
  if (n > d->bytes.size() - d->pos) png_error(png, "the file is truncated");
  std::memcpy(out, d->bytes.data() + d->pos, n);
  d->pos += n;
}

// Decodes into d with libpng's full API and no gamma handling (the samples as stored, as map_server reads them):
// palettes become RGB(A), grey below 8 bits is scaled to 8 bits, tRNS becomes alpha. Returns false with
// d.message set on an error; "too large" when the image exceeds kMaxImagePixels.
bool decodePngRows(PngDecode& d) {
  d.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d, pngError, pngWarning);
  if (d.png == nullptr) return false;
  d.info = png_create_info_struct(d.png);
  if (d.info == nullptr) return false;
  if (setjmp(png_jmpbuf(d.png)) != 0) return false;
  png_set_read_fn(d.png, &d, pngRead);
  png_read_info(d.png, d.info);
  d.width = png_get_image_width(d.png, d.info);
  d.height = png_get_image_height(d.png, d.info);
  if (d.width == 0 || d.height == 0 || std::uint64_t{d.width} * d.height > kMaxImagePixels) {
    std::snprintf(d.message, sizeof(d.message), "too large");
    return false;
  }
  const int color_type = png_get_color_type(d.png, d.info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(d.png);
  if (color_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(d.png, d.info) < 8) {
    png_set_expand_gray_1_2_4_to_8(d.png);
  }
  if (png_get_valid(d.png, d.info, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(d.png);
  png_set_interlace_handling(d.png);
  png_read_update_info(d.png, d.info);
  d.channels = png_get_channels(d.png, d.info);
  d.bit_depth = png_get_bit_depth(d.png, d.info);
  const std::size_t row_bytes = png_get_rowbytes(d.png, d.info);
  // Deflate expands at most 1032:1, so a file far too small for its dimensions is rejected before allocating.
  if (static_cast<double>(row_bytes + 1) * d.height > 1100.0 * static_cast<double>(d.bytes.size()) + 65536.0) {
    std::snprintf(d.message, sizeof(d.message), "the file is too small for its %ux%u pixels",
                  static_cast<unsigned>(d.width), static_cast<unsigned>(d.height));
    return false;
  }
  d.raw.resize(row_bytes * d.height);
  d.rows.resize(d.height);
  for (png_uint_32 y = 0; y < d.height; ++y) d.rows[y] = d.raw.data() + row_bytes * y;
  png_read_image(d.png, d.rows.data());
  png_read_end(d.png, nullptr);
  return true;
}

}  // namespace

Image8 decodePng(std::string_view bytes, const std::string& source) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) {
    throw InputError(source, "not a PNG file (bad signature)");
  }
  const auto d = std::make_unique<PngDecode>();
  d->bytes = bytes;
  if (!decodePngRows(*d)) {
    if (std::strcmp(d->message, "too large") == 0) {
      throw InputError(source, "PNG dimensions " + std::to_string(d->width) + "x" + std::to_string(d->height) +
                                   " are out of range");
    }
    throw InputError(source, std::string("invalid or truncated PNG: ") + d->message);
  }
  if (d->channels < 1 || d->channels > 4 || (d->bit_depth != 8 && d->bit_depth != 16)) {
    throw InputError(source, "unsupported PNG layout: " + std::to_string(d->channels) + " channels of " +
                                 std::to_string(d->bit_depth) + " bits");
  }
  Image8 image;
  image.width = static_cast<int>(d->width);
  image.height = static_cast<int>(d->height);
  image.channels = d->channels;
  const std::size_t samples = std::size_t{d->width} * d->height * static_cast<std::size_t>(d->channels);
  if (d->bit_depth == 8) {
    image.pixels.assign(d->raw.begin(), d->raw.begin() + static_cast<std::ptrdiff_t>(samples));
  } else {
    image.pixels.resize(samples);
    for (std::size_t i = 0; i < samples; ++i) {
      const std::uint32_t v = (std::uint32_t{d->raw[2 * i]} << 8) | d->raw[2 * i + 1];
      image.pixels[i] = static_cast<std::uint8_t>((v * 255 + 32767) / 65535);
    }
  }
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
  if (image.channels != 1) throw std::logic_error("encodePgm: image must have one channel");
  std::string out = "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size());
  return out;
}

std::string encodePng(const Image8& image) {
  if (image.channels < 1 || image.channels > 4) throw std::logic_error("encodePng: 1 to 4 channels");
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
