#pragma once
// The memory budget a run is checked against before anything large is allocated
// (docs/reliability.md): the machine's physical memory, sizes as users write them ("4G"), and the
// refusal message that names the estimate, the limit and the flag that raises it.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/grid.hpp"
#include "discoverage/io/sweep.hpp"
#include "discoverage/sim/memory_estimate.hpp"

namespace dc::io {

/// Physical memory of this machine [bytes] (sysconf); 0 when the system does not say.
std::uint64_t physicalMemoryBytes();

/// Share of physical memory a run (or a batch's parallel runs together) may use by default.
inline constexpr double kDefaultMemoryShare = 0.75;

/// kDefaultMemoryShare of physical memory [bytes]; 0 (no limit) when that is unknown.
std::uint64_t defaultMemoryBudget();

/// A size as written on a command line or in a file: a number (whole or decimal, > 0) with an
/// optional unit K, M, G or T (powers of 1024; "KiB", "KB", "k" and so on also accepted; "B" or no
/// unit = bytes), e.g. "4G", "512M", "1.5G". Throws InputError naming `where` and what was
/// expected otherwise.
std::uint64_t parseMemorySize(std::string_view text, const std::string& where);

/// A size for messages: "1.50 GiB", "512 MiB", "900 KiB", "12 B".
std::string formatBytes(std::uint64_t bytes);

/// Throws InputError(`what`, ...) when `runs_at_once` runs of `config`, deciding with `strategy`, on
/// a map of `geometry` would together need more than `budget` [bytes] (0 = no limit) by
/// estimateRunMemory. The message names the map size and team, the estimate, the limit and that
/// `flag` raises it (a flag such as "--memory-limit", or a keyword ending in '=' such as
/// "memory_limit="), e.g. "a run on 16384 x 16384 cells with 4 robots needs about 13.4 GiB
/// (estimate), more than the memory limit 4.00 GiB; raise the limit with --memory-limit SIZE".
/// `explorable_bound_m2` is estimateRunMemory's: an upper bound of the explorable area [m²] (the
/// map's free area), < 0 for the whole map's.
void checkRunMemory(const GridGeometry& geometry, const SimConfig& config, const Strategy& strategy,
                    std::uint64_t budget, int runs_at_once, const std::string& what,
                    std::string_view flag, double explorable_bound_m2 = -1.0);

/// The geometry checkRunMemory is given for a map of a declared size before it is loaded: the
/// resolution is not known yet (an image's YAML gives it), so a coarse one is taken, under which
/// the estimate is lowest, and with explorable_bound_m2 0 (the automatic iteration cap at its
/// minimum); the check on the loaded map then never accepts less.
GridGeometry declaredGeometry(std::int64_t width, std::int64_t height);

/// The map at `path` for one run of `config` deciding with `strategy`, checked by checkRunMemory
/// against `budget` [bytes] (0 = no limit) on its declared size before its cells are decoded and
/// again once loaded. Throws InputError (naming the map and `flag`) or what loadMap throws.
TruthMap loadMapWithinBudget(const std::filesystem::path& path, const SimConfig& config,
                             const Strategy& strategy, std::uint64_t budget, std::string_view flag);

/// The maps of `sweep`, each checked as loadMapWithinBudget does for every run of `runs` on it,
/// `runs_at_once` of them together (a batch's workers hold one run each). Runs whose strategy
/// cannot be made are skipped here (the batch reports them as their outcome).
std::vector<TruthMap> loadSweepMapsWithinBudget(const Sweep& sweep, std::span<const RunSpec> runs,
                                                std::uint64_t budget, int runs_at_once,
                                                std::string_view flag);

}  // namespace dc::io
