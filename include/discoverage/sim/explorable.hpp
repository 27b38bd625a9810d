#pragma once
// What a team of disc robots of a given radius can explore on a ground-truth map: the area that
// explored_fraction, iterations_to, `complete` and the optimum bound are judged against
// (docs/model.md, "Explorable area").
//
// Definitions (cells of the truth's grid, docs/conventions.md):
//  * configuration space: the free cells a robot centre may occupy, i.e. Truth::Free cells with no
//    obstacle, void or outside-the-map cell centre within `robot_radius` of their centre (the disk
//    of diskOffsets: the same inflation as BeliefMap's, so planning and this definition agree);
//  * reachable configuration space R: the 4-connected components of the configuration space that
//    hold a start cell (equivalently 8-connected without corner cutting: the planner's moves);
//  * explorable cells E: the cells of R and every free cell 8-adjacent to a cell of R, a diagonal
//    neighbour only when one of the two cells beside the diagonal step is free (the frontier rule
//    of BeliefMap).
// E is what sensing from R is sure to reveal before the planner stops. When no frontier cell is
// reachable through the belief's traversable cells (the planner's completion), every cell of E is
// known: on a path in R from a start to an unknown cell of R, the last known cell is a reachable
// traversable frontier cell, and so is a known cell of R beside an unknown cell of E. Free cells
// deeper in the inflated band (a niche narrower than the robot, the far side of a corner of the
// band) are seen from some positions of R and not from others; a frontier planner cannot go to
// their frontier, so they are not explorable and do not count (they stay in the known free area).
// With radius 0 the configuration space is every free cell and E equals reachableFreeCells.

#include <cstdint>
#include <span>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/geometry.hpp"
#include "discoverage/core/grid.hpp"

namespace dc {

/// 1 where a robot of radius `robot_radius` [m] >= 0 may stand (see above), 0 elsewhere.
/// Cost: O(cells + boundary blockers · disk cells): only obstacle and void cells with a free
/// 4-neighbour stamp the disk (the nearest blocker of any cell has one).
Grid<std::uint8_t> configurationSpace(const TruthMap& truth, double robot_radius);

/// Cells of `mask` (!= 0) 4-connected to the cells of `starts` [m] (starts outside the map or off
/// the mask are ignored); 1 = connected. Cost O(cells).
Grid<std::uint8_t> connectedCells(const Grid<std::uint8_t>& mask, const GridGeometry& geometry,
                                  std::span<const Vec2> starts);

/// The explorable cells E of a team of radius `robot_radius` [m] >= 0 starting at `starts` [m]
/// (see above); 1 = explorable. Every explorable cell is Truth::Free. Cost as configurationSpace.
Grid<std::uint8_t> explorableCells(const TruthMap& truth, std::span<const Vec2> starts,
                                   double robot_radius);

}  // namespace dc
