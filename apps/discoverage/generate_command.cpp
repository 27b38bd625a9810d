// `discoverage generate KIND --seed N --out map.yaml`: a map with narrow structures
// (include/discoverage/sim/map_generators.hpp), written as a map_server pair or a text map.

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "option_checks.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/file_stream.hpp"
#include "discoverage/io/map_writer.hpp"
#include "discoverage/sim/map_generators.hpp"

namespace dc::app {
namespace {

namespace fs = std::filesystem;

struct GenerateOptions {
  std::string kind, out;
  long long seed = 1;
  int width = 60, height = 60;
  double resolution = 0.05;
  bool quiet = false;
};

std::string kindList() { return kHardMapKindNames.alternatives(); }

int executeGenerate(const GenerateOptions& o) {
  const std::optional<HardMapKind> kind = parseHardMapKind(o.kind);
  if (!kind) throw io::InputError("KIND", "expected one of " + kindList() + ", got '" + o.kind + "'");
  if (!(o.resolution > 0.0) || o.resolution > 100.0)
    throw io::InputError("--resolution", "expected a cell size in metres above 0 and at most 100");
  HardMapParams p;
  p.kind = *kind;
  p.width = o.width;
  p.height = o.height;
  p.resolution = o.resolution;
  p.seed = static_cast<std::uint64_t>(o.seed);
  const TruthMap map = generateHardMap(p);
  const fs::path out = o.out;
  const bool text = out.extension() == ".txt";
  if (!text && out.extension() != ".yaml" && out.extension() != ".yml")
    throw io::InputError("--out", "expected a file name ending in .yaml (map_server pair) or .txt "
                                  "(text map), got '" + o.out + "'");
  if (out.has_parent_path()) io::createDirectories(out.parent_path());
  if (text) {
    io::saveTextMap(map, out);
  } else {
    io::saveRosMap(map, out);
  }
  if (!o.quiet)
    std::printf("wrote %s: %s, %d x %d cells of %g m, seed %lld, %d free cells\n", out.string().c_str(),
                o.kind.c_str(), o.width, o.height, o.resolution, o.seed, map.freeCellCount());
  return 0;
}

}  // namespace

std::function<int()> addGenerateCommand(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Write a seeded map with narrow structures (1-2-cell slots and gaps, pinholes, dead-end\n"
      "pockets, diagonal slits) for testing exploration: " + kindList() + ".\n"
      "Bordered by obstacle; all free cells form one connected region. Same arguments, same map.");
  cmd->add_option("kind", o->kind, "Map kind: " + kindList())->required();
  cmd->add_option("--seed", o->seed, "Generator seed (default 1)")->check(nonNegativeWhole());
  cmd->add_option("--width", o->width, "Width [cells] (default 60; 16..4000)")
      ->check(wholeBetween(16, 4000));
  cmd->add_option("--height", o->height, "Height [cells] (default 60; 16..4000)")
      ->check(wholeBetween(16, 4000));
  cmd->add_option("--resolution", o->resolution, "Cell size [m] (default 0.05)");
  cmd->add_option("--out", o->out,
                  "Output: MAP.yaml writes a map_server pair (MAP.pgm next to it), MAP.txt a text "
                  "map;\nmissing directories are created, the files are replaced atomically")
      ->required();
  cmd->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  return [o] { return executeGenerate(*o); };
}

}  // namespace dc::app
