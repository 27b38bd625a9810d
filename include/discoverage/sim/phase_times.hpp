#pragma once
// Per-phase timing of Simulation::step().
//
// Timing is opt-in: Simulation::setProfiler(&times) makes every following step() overwrite
// `times` with the wall-clock durations of its phases (std::chrono::steady_clock, seconds).
// Without a profiler a step reads no clock at all.

#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <optional>
#include <string_view>

#include "discoverage/core/enum_names.hpp"

namespace dc {

/// The phases of one iteration, in execution order. The frontier update is part of Sensing (the
/// belief map updates its frontiers cell by cell as observations arrive) and cannot be separated.
enum class Phase : std::uint8_t {
  Masks,       ///< traversable and blocking masks for this iteration
  Geodesic,    ///< multi-source Dijkstra: distances and Voronoi owner
  Directions,  ///< first-segment direction field (for the star transform)
  Partition,   ///< frontier cells per Voronoi cell
  Objective,   ///< strategy: objective terms (DisCoverage: star transform + weights per frontier)
  Heading,     ///< strategy: heading search (DisCoverage) or the rest of decide() (others)
  Fallback,    ///< strategy: geodesic Voronoi coverage fallback
  Motion,      ///< dynamics of every robot
  Sensing,     ///< every robot senses; belief, frontiers and inflation update
  Record,      ///< metrics and trajectory row
};
inline constexpr std::size_t kPhaseCount = 10;
inline constexpr EnumNames<Phase, kPhaseCount> kPhaseNames{{{
    {Phase::Masks, "masks"},
    {Phase::Geodesic, "geodesic"},
    {Phase::Directions, "directions"},
    {Phase::Partition, "partition"},
    {Phase::Objective, "objective"},
    {Phase::Heading, "heading"},
    {Phase::Fallback, "fallback"},
    {Phase::Motion, "motion"},
    {Phase::Sensing, "sensing"},
    {Phase::Record, "record"},
}}};
inline std::string_view toString(Phase phase) { return kPhaseNames.name(phase); }
inline std::optional<Phase> parsePhase(std::string_view text) { return kPhaseNames.parse(text); }

/// Durations of one step's phases [s], indexed by Phase.
struct PhaseTimes {
  std::array<double, kPhaseCount> seconds{};
  double& operator[](Phase p) { return seconds[static_cast<std::size_t>(p)]; }
  double operator[](Phase p) const { return seconds[static_cast<std::size_t>(p)]; }
  double total() const { return std::accumulate(seconds.begin(), seconds.end(), 0.0); }
};

}  // namespace dc
