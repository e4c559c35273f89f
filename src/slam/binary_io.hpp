#pragma once
// Little-endian fields of hnav's binary files (the vocabulary, the SLAM map): writers append to a byte string,
// the reader throws InputError naming the file for every read past its end.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>

#include "hnav/core/error.hpp"

namespace hnav::slam::binary {

/// Appends the low `width` bytes of v, least significant first.
inline void put(std::string& out, std::uint64_t v, int width) {
  for (int i = 0; i < width; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
inline void put32(std::string& out, std::uint32_t v) { put(out, v, 4); }
inline void putDouble(std::string& out, double v) { put(out, std::bit_cast<std::uint64_t>(v), 8); }
inline void putFloat(std::string& out, float v) { put(out, std::bit_cast<std::uint32_t>(v), 4); }

/// Reads little-endian fields from a file's bytes, starting at `at`.
struct Reader {
  const std::string& bytes;
  const std::string& source;  ///< the file, for errors
  std::size_t at = 0;
  const char* what = "file";  ///< "truncated <what>" in the error

  std::uint64_t get(int width) {
    if (at + static_cast<std::size_t>(width) > bytes.size()) throw InputError(source, std::string("truncated ") + what);
    std::uint64_t v = 0;
    for (int i = 0; i < width; ++i) v |= std::uint64_t{static_cast<unsigned char>(bytes[at + i])} << (8 * i);
    at += static_cast<std::size_t>(width);
    return v;
  }
  std::uint32_t get32() { return static_cast<std::uint32_t>(get(4)); }
  double getDouble() { return std::bit_cast<double>(get(8)); }
  float getFloat() { return std::bit_cast<float>(static_cast<std::uint32_t>(get(4))); }
  /// Bytes left after `at`.
  std::size_t left() const { return bytes.size() - at; }
};

}  // namespace hnav::slam::binary
