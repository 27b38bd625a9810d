#pragma once
// One entry point for loading a truth map from any supported file.

#include <filesystem>

#include "discoverage/core/cell_state.hpp"

namespace dc::io {

/// Loads a truth map, choosing the format from the extension (case-insensitive):
/// `.yaml` / `.yml` -> map_server map (loadRosMapFile), `.txt` -> text map (loadTextMapFile).
/// Throws InputError for any other extension or malformed content.
TruthMap loadMap(const std::filesystem::path& path);

}  // namespace dc::io
