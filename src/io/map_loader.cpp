#include "discoverage/io/map_loader.hpp"

#include <algorithm>
#include <string>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/ros_map.hpp"
#include "discoverage/io/text_map.hpp"

namespace dc::io {

TruthMap loadMap(const std::filesystem::path& path, const SizeCheck& check) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; });
  if (ext == ".yaml" || ext == ".yml") return loadRosMapFile(path, check).map;
  if (ext == ".txt") return loadTextMapFile(path, check);
  throw InputError(path.string(),
                   "unsupported map file extension '" + ext +
                       "': expected .yaml/.yml (map_server map) or .txt (text map)");
}

}  // namespace dc::io
