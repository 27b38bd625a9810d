#pragma once
// Plain-text truth maps, for tests, sketches and the bundled maps (see docs/map-formats.md).
//
//   ; Lines starting with ';' are comments (allowed anywhere).
//   resolution: 0.1        <- optional header lines "key: value" before the first row
//   origin: -1.5 2.0       <- world position [m] of the lower-left corner of the map
//   ##########
//   #....#~~~#             <- rows, TOP row first: '#' obstacle, '.' free,
//   #........#                '~' void (not part of the environment)
//   ##########
//
// Header keys: `resolution` (cell edge [m], finite, > 0; default 1) and `origin` (two numbers
// x y [m]; default 0 0), each at most once. A header line starts with a letter, so it can never
// be confused with a row. Blank lines are allowed before the first row and after the last row;
// trailing spaces, tabs and '\r' are ignored. All rows must have the same length. Any other
// character is an error naming its line and column.

#include <filesystem>
#include <string>
#include <string_view>

#include "discoverage/io/errors.hpp"
#include "discoverage/core/cell_state.hpp"

namespace dc::io {

/// Parses a text map; `name` is used in error messages. Throws InputError (with line and, for a
/// bad character, column) on malformed input or when the map exceeds kMaxCells.
TruthMap parseTextMap(std::string_view text, const std::string& name,
                      const SizeCheck& check = {});

/// Reads and parses the text map at `path`.
TruthMap loadTextMapFile(const std::filesystem::path& path, const SizeCheck& check = {});

/// The text form of `map`: a resolution and origin header (numbers that parse back exactly)
/// followed by the rows, top row first. parseTextMap(formatTextMap(m)) == m.
std::string formatTextMap(const TruthMap& map);

}  // namespace dc::io
