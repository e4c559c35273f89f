#pragma once
/// @file
/// File helpers shared by every module: whole-file reads with clear errors, atomic writes (temporary file in the
/// same directory, then rename, so an interrupted run never leaves half a file), JSON and YAML documents, and the
/// location of the shared data directory.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace hnav {

/// Reads a whole file as bytes. Throws InputError when it is missing, a directory, unreadable, or larger than
/// max_bytes.
std::string readFile(const std::filesystem::path& path, std::uintmax_t max_bytes = std::uintmax_t{1} << 32);

/// Writes bytes to path atomically: a temporary file beside it is written, flushed and renamed over path.
/// Parent directories are created. Throws std::runtime_error when the disk refuses.
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

/// Writes a JSON document (pretty-printed, trailing newline) atomically.
void writeJsonAtomic(const std::filesystem::path& path, const nlohmann::json& document);

/// Parses a JSON file. Throws InputError naming the file and the byte offset of a syntax error.
nlohmann::json readJsonFile(const std::filesystem::path& path);

/// Parses a YAML file. Throws InputError naming the file and line of a syntax error, or when it is empty.
YAML::Node readYamlFile(const std::filesystem::path& path);

/// Creates dir (and parents) if missing; throws InputError when it exists as a non-directory.
void ensureDirectory(const std::filesystem::path& dir);

/// The real-data directory: $HNAV_DATA_DIR, else "../shared/data" relative to the working directory, else
/// shared/data beside the nearest directory above the running program that has one (/proc/self/exe: a program in
/// build/release/bin of a checkout finds the checkout's ../shared/data), else "../shared/data". Nothing is baked
/// in at build time.
std::filesystem::path dataDirectory();

/// dataDirectory() / relative if that file exists, else nullopt (tests then skip with "skipped: <file> not found").
std::optional<std::filesystem::path> findDataFile(const std::filesystem::path& relative);

}  // namespace hnav
