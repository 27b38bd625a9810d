#pragma once
// Sweep files (YAML) for `discoverage batch`: the value lists a sweep runs over and the settings
// shared by all runs. Strict like scenario files: unknown keys and bad values are errors that
// name the file, the line and the key. Runs, order and ids: include/discoverage/study/batch.hpp.
//
//   maps:                           # relative to the sweep file; name = file stem unless given
//     - ../data/maps/office.txt
//     - {file: maps/lab.yaml, name: lab}
//   strategies:                     # a name, or a mapping with name + tunables; a list of values
//     - mindist                     # expands to one variant per value (cartesian product over
//     - {name: discoverage, theta: [0.3, 0.5], sigma: auto}   # the keys, first key outermost)
//   team_sizes: [1, 4]              # a number or a list
//   ranges: [2.0]                   # sensing radius r [m]; a number or a list
//   speeds: [0.1]                   # v [m/iteration]; a number or a list
//   starts: 10                      # seeded random start configurations per (map, team size)
//   seed: 1                         # base seed
//   robots:                         # as in scenario files, but only these keys:
//     radius: 0.0                   # [m]
//     dynamics: integrator          # integrator | unicycle
//     unicycle: {turn_rate: 0.5, heading_tolerance: 0.2, gain: 0.5,
//                heading_noise: 0, position_noise: 0}
//   geodesic: octile                # octile | any-angle
//   limits: {max_iterations: 20000, stall_iterations: 0, coverage_iterations: 0}
//   comm:                           # as in scenario files; range, loss and latency may be lists
//     model: limited                # (axes of the sweep, read under model: limited only)
//     range: [inf, 10, 5]           # [m]
//     loss: [0, 0.3]
//     latency: 0                    # [iterations]
//     line_of_sight: true
//
// The robots, geodesic, limits and comm sections read exactly as in scenario files (one reader, the
// same key names); team size, range and speed are lists here (the axes of the sweep), so they
// are team_sizes, ranges and speeds, and robots: holds the rest.
//
// Required: maps, strategies, team_sizes. Defaults: ranges 2, speeds 0.1, starts 1, seed 1, and
// the SimConfig defaults for the rest. Variant label: the name alone without tunables, else
// "name(key=value,...)" over the tunables in file order, numbers in shortest round-trip form and
// sigma 'auto' as auto: `{name: discoverage, theta: [0.3, 0.5]}` gives "discoverage(theta=0.3)"
// and "discoverage(theta=0.5)". Labels must be unique.

#include <filesystem>
#include <string_view>
#include <vector>

#include "discoverage/study/batch.hpp"

namespace dc::io {

struct Sweep {
  SweepSpec spec;
  std::vector<std::filesystem::path> map_paths;  ///< resolved, parallel to spec.maps
};

/// Largest number of runs a sweep may expand to (guards against typos such as starts: 1e9).
inline constexpr std::size_t kMaxSweepRuns = 10'000'000;

/// Parses sweep YAML; `name` is used in messages, `base_dir` resolves relative map paths (the
/// maps are not opened). Throws InputError.
Sweep parseSweep(std::string_view yaml_text, std::string_view name,
                 const std::filesystem::path& base_dir);
/// Reads and parses a sweep file. Throws InputError.
Sweep loadSweep(const std::filesystem::path& path);

}  // namespace dc::io
