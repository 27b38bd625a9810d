#pragma once
// The Python Map object, shared by the map and simulation bindings.

#include <filesystem>
#include <optional>
#include <utility>

#include "discoverage/core/cell_state.hpp"

namespace dcpy {

struct Map {
  dc::TruthMap map;
  std::filesystem::path path;  ///< the file it came from; empty when built from an array
};

/// Loads a map by extension (.yaml/.yml, .txt, or a bare .pgm/.png with `resolution` [m]).
Map loadAnyMap(const std::filesystem::path& path, std::optional<double> resolution,
               std::pair<double, double> origin);

}  // namespace dcpy
