#include "discoverage/io/memory_budget.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "discoverage/io/errors.hpp"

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
                    std::string_view flag) {
  if (budget == 0) return;
  const std::uint64_t one = estimateRunMemory(geometry, config, strategy).total();
  const std::uint64_t estimate = one * static_cast<std::uint64_t>(std::max(runs_at_once, 1));
  if (estimate <= budget) return;
  const int robots = static_cast<int>(teamSize(config));
  const std::string runs = runs_at_once > 1 ? std::to_string(runs_at_once) + " parallel runs" : "a run";
  throw InputError(what, runs + " on " + std::to_string(geometry.width) + " x " +
                             std::to_string(geometry.height) + " cells with " +
                             std::to_string(robots) + (robots == 1 ? " robot" : " robots") +
                             " need" + (runs_at_once > 1 ? "" : "s") + " about " +
                             formatBytes(estimate) + " (estimate), more than the memory limit " +
                             formatBytes(budget) + "; raise the limit with " + std::string(flag) +
                             " SIZE (e.g. " + std::string(flag) + " " +
                             std::to_string(estimate / 1073741824 + 1) + "G)" +
                             (runs_at_once > 1 ? ", run fewer jobs at once (--jobs)" : "") +
                             " or use a smaller map");
}

GridGeometry declaredGeometry(std::int64_t width, std::int64_t height) {
  // Resolution 1 km: every sensing disk is a few cells, the smallest change list there is.
  return GridGeometry{static_cast<int>(width), static_cast<int>(height), 1000.0, {0.0, 0.0}};
}

}  // namespace dc::io
