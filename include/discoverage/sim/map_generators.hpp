#pragma once
// Seeded generators of small maps with the narrow structures that make motion and planning hard:
// slots and gaps of one or two cells, pinholes, dead-end pockets and diagonal slits. They exist to
// test that exploration always makes progress (tests/sim/hard_maps_test.cpp) and for sweeps over
// many such maps (examples/hard_maps_sweep.sh); `discoverage generate` writes one to a file.
//
// Every map has a one-cell obstacle border, and its free cells form one 4-connected region
// (closed pockets that a layout happens to create are filled with obstacle), so every free cell is
// reachable from any other for a robot of radius 0. Structures are laid out in cells (a gap of one
// cell is one cell at any resolution); the resolution only scales the map in metres. All
// randomness comes from one std::mt19937_64 seeded with `seed` and only its raw output is used, so
// the same parameters give the same map with every standard library.

#include <cstdint>
#include <optional>
#include <string_view>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/enum_names.hpp"

namespace dc {

enum class HardMapKind : std::uint8_t {
  /// Two to four straight walls across the map (each horizontal or vertical), made of dashes of
  /// 2–8 cells separated by gaps of 1–2 cells.
  DashedWalls,
  /// A warehouse: rows of shelving strips 1–2 cells thick with aisles of 2–5 cells between them;
  /// each row is broken by 1–2-cell gaps every 3–12 cells; sometimes a row touches a side wall.
  Shelving,
  /// A grid of 2–3 × 2–3 rooms behind solid walls 1–2 cells thick; each wall between two rooms has
  /// exactly one hole of one cell (a pinhole, a tunnel through a two-cell wall).
  Pinholes,
  /// Combs: teeth of 1–2 cells width and 2–10 cells length standing on the border walls and on
  /// both sides of a central spine wall, with slots of 1–2 cells between them (dead-end pockets
  /// with frontier cells inside while they are unexplored). The spine has one gap of 1–2 cells.
  Comb,
  /// Two or three straight walls at random slopes drawn as 4-connected staircases across the
  /// map (all from the left to the right side, or all from bottom to top, each in its own band so
  /// that they do not cross), each with one or two slits (2–3 consecutive wall cells removed).
  DiagonalSlits,
};
inline constexpr EnumNames<HardMapKind, 5> kHardMapKindNames{
    {{{HardMapKind::DashedWalls, "dashed_walls"},
      {HardMapKind::Shelving, "shelving"},
      {HardMapKind::Pinholes, "pinholes"},
      {HardMapKind::Comb, "comb"},
      {HardMapKind::DiagonalSlits, "diagonal_slits"}}}};
inline std::string_view toString(HardMapKind k) { return kHardMapKindNames.name(k); }
inline std::optional<HardMapKind> parseHardMapKind(std::string_view text) {
  return kHardMapKindNames.parse(text);
}

struct HardMapParams {
  HardMapKind kind = HardMapKind::DashedWalls;
  int width = 60;            ///< cells, >= 16
  int height = 60;           ///< cells, >= 16
  double resolution = 0.05;  ///< cell edge [m], > 0
  std::uint64_t seed = 1;    ///< the generator's seed
  /// Origin (lower left corner) of the map [m].
  Vec2 origin{0.0, 0.0};
};

/// A map of `params.kind` (see HardMapKind), drawn from `params.seed`. Contract (asserted):
/// width, height >= 16, resolution > 0. Cost O(width · height).
TruthMap generateHardMap(const HardMapParams& params);

}  // namespace dc
