#pragma once
// One entry point for loading a truth map from any supported file.

#include <filesystem>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/io/errors.hpp"

namespace dc::io {

/// Loads a truth map, choosing the format from the extension (case-insensitive):
/// `.yaml` / `.yml` -> map_server map (loadRosMapFile), `.txt` -> text map (loadTextMapFile).
/// Throws InputError for any other extension or malformed content. `check` sees the declared size
/// before any cell or pixel memory is allocated (see SizeCheck).
TruthMap loadMap(const std::filesystem::path& path, const SizeCheck& check = {});

}  // namespace dc::io
