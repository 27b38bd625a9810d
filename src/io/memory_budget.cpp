#include "discoverage/io/memory_budget.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/explore/registry.hpp"

namespace dc::io {

std::uint64_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
}

std::uint64_t defaultMemoryBudget() {
  return static_cast<std::uint64_t>(kDefaultMemoryShare * static_cast<double>(physicalMemoryBytes()));
}

std::uint64_t parseMemorySize(std::string_view text, const std::string& where) {
  const std::string expected = "expected a size such as 4G, 512M or 1.5G (K, M, G, T: powers of 1024; "
                               "no unit: bytes), got '" + std::string(text) + "'";
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end == text.data() || !std::isfinite(value) || value <= 0.0)
    throw InputError(where, expected);
  std::string unit(end, text.data() + text.size());
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  struct Unit {
    std::string_view name;
    double factor;
  };
  constexpr double kKi = 1024.0;
  constexpr Unit kUnits[] = {{"", 1.0},     {"B", 1.0},
                             {"K", kKi},    {"KB", kKi},    {"KIB", kKi},
                             {"M", kKi * kKi},    {"MB", kKi * kKi},    {"MIB", kKi * kKi},
                             {"G", kKi * kKi * kKi}, {"GB", kKi * kKi * kKi}, {"GIB", kKi * kKi * kKi},
                             {"T", kKi * kKi * kKi * kKi}, {"TB", kKi * kKi * kKi * kKi},
                             {"TIB", kKi * kKi * kKi * kKi}};
  double scale = 0.0;
  for (const Unit& u : kUnits)
    if (u.name == unit) scale = u.factor;
  const double bytes = value * scale;
  if (scale == 0.0 || bytes < 1.0 || bytes >= 1.8e19) throw InputError(where, expected);
  return static_cast<std::uint64_t>(bytes);
}

std::string formatBytes(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  auto v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 6) {
    v /= 1024.0;
    ++u;
  }
  char text[32];
  if (u == 0)
    std::snprintf(text, sizeof text, "%llu B", static_cast<unsigned long long>(bytes));
  else
    std::snprintf(text, sizeof text, v < 10.0 ? "%.2f %s" : v < 100.0 ? "%.1f %s" : "%.0f %s", v,
                  units[u]);
  return text;
}

void checkRunMemory(const GridGeometry& geometry, const SimConfig& config, const Strategy& strategy,
                    std::uint64_t budget, int runs_at_once, const std::string& what,
                    std::string_view flag, double explorable_bound_m2) {
  if (budget == 0) return;
  const std::uint64_t one = estimateRunMemory(geometry, config, strategy, explorable_bound_m2).total();
  const std::uint64_t estimate = one * static_cast<std::uint64_t>(std::max(runs_at_once, 1));
  if (estimate <= budget) return;
  const int robots = static_cast<int>(teamSize(config));
  const std::string runs = runs_at_once > 1 ? std::to_string(runs_at_once) + " parallel runs" : "a run";
  // A command-line flag ("--memory-limit SIZE") or a keyword argument ("memory_limit='SIZE'").
  const std::string f(flag);
  const std::string suggested = std::to_string(estimate / 1073741824 + 1) + "G";
  const bool keyword = f.ends_with('=');
  const std::string raise = keyword ? f + "'SIZE' (e.g. " + f + "'" + suggested + "')"
                                    : f + " SIZE (e.g. " + f + " " + suggested + ")";
  const std::string jobs = keyword ? "jobs=" : "--jobs";
  throw InputError(what, runs + " on " + std::to_string(geometry.width) + " x " +
                             std::to_string(geometry.height) + " cells with " +
                             std::to_string(robots) + (robots == 1 ? " robot" : " robots") +
                             " need" + (runs_at_once > 1 ? "" : "s") + " about " +
                             formatBytes(estimate) + " (estimate), more than the memory limit " +
                             formatBytes(budget) + "; raise the limit with " + raise +
                             (runs_at_once > 1 ? ", run fewer jobs at once (" + jobs + ")" : "") +
                             " or use a smaller map");
}

GridGeometry declaredGeometry(std::int64_t width, std::int64_t height) {
  // Resolution 1 km: every sensing disk is a few cells, the smallest change list there is.
  return GridGeometry{static_cast<int>(width), static_cast<int>(height), 1000.0, {0.0, 0.0}};
}

TruthMap loadMapWithinBudget(const std::filesystem::path& path, const SimConfig& config,
                             const Strategy& strategy, std::uint64_t budget, std::string_view flag) {
  const std::string name = path.string();
  TruthMap map = loadMap(path, [&](std::int64_t w, std::int64_t h) {
    checkRunMemory(declaredGeometry(w, h), config, strategy, budget, 1, name, flag, 0.0);
  });
  checkRunMemory(map.geometry, config, strategy, budget, 1, name, flag, map.freeArea());
  return map;
}

std::vector<TruthMap> loadSweepMapsWithinBudget(const Sweep& sweep, std::span<const RunSpec> runs,
                                                std::uint64_t budget, int runs_at_once,
                                                std::string_view flag) {
  // Each run's configuration and strategy, made once for both checks of its map.
  struct Checked {
    std::size_t map;
    SimConfig config;
    std::unique_ptr<Strategy> strategy;
  };
  std::vector<Checked> checked;
  for (const RunSpec& r : runs) {
    SimConfig config = runConfig(sweep.spec, r);
    Result<std::unique_ptr<Strategy>> strategy =
        makeStrategy(config.strategy, config.strategy_parameters);
    if (strategy)
      checked.push_back({static_cast<std::size_t>(r.map), std::move(config), std::move(strategy).value()});
  }
  auto check = [&](std::size_t map, const GridGeometry& geometry, const std::string& name, double free_m2) {
    for (const Checked& c : checked)
      if (c.map == map)
        checkRunMemory(geometry, c.config, *c.strategy, budget, runs_at_once, name, flag, free_m2);
  };
  std::vector<TruthMap> maps;
  for (std::size_t i = 0; i < sweep.map_paths.size(); ++i) {
    const std::string name = sweep.map_paths[i].string();
    maps.push_back(loadMap(sweep.map_paths[i], [&](std::int64_t w, std::int64_t h) {
      check(i, declaredGeometry(w, h), name, 0.0);
    }));
    check(i, maps.back().geometry, name, maps.back().freeArea());
  }
  return maps;
}

}  // namespace dc::io
