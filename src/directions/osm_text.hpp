#pragma once
// Reading OSM text formats (XML, OPL) into memory with their coordinates checked before libosmium parses them.
// libosmium's coordinate parser multiplies in 64-bit integers without an overflow check, so a coordinate such as
// "1e308" is undefined behaviour inside the library (UBSan reports it) before it can throw; every coordinate string
// is therefore checked here first, and only plain decimal numbers within ±1000 degrees reach it.

#include <filesystem>
#include <string>
#include <string_view>

namespace hnav::directions {

/// How an OSM file is stored: a text format (optionally compressed) or a binary one libosmium reads directly.
enum class OsmStorage { kXml, kXmlGzip, kXmlBzip2, kOpl, kBinary };

/// The storage the file name says (.osm, .osm.gz / .gz, .osm.bz2 / .bz2, .opl, .pbf, .o5m; anything else is XML).
OsmStorage osmStorageOf(const std::filesystem::path& path);

/// The file's text, decompressed (kXml, kXmlGzip, kXmlBzip2, kOpl). Throws InputError naming the file.
std::string readOsmText(const std::filesystem::path& path, OsmStorage storage);

/// Throws InputError (source:line) at the first coordinate — an XML attribute lat / lon / minlat / maxlat / minlon
/// / maxlon, or an OPL x / y field — that is not a plain decimal number (digits, '-', '.', an exponent) within
/// ±1000. Coordinates beyond ±180 / ±90 that pass are left to libosmium, which rejects them without overflow.
void checkOsmTextCoordinates(std::string_view text, bool opl, const std::string& source);

}  // namespace hnav::directions
