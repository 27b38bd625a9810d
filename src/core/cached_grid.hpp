#pragma once
// Internal to the core library: the grid size below which a field's per-cell buffers stay in the
// CPU caches, so that writing or reading them in settle order (scattered) costs no more than a
// sequential pass. Above it the field kernels switch to sequential passes over the grid.

#include <cstddef>

namespace dc::detail {

inline constexpr std::size_t kCachedGridCells = std::size_t{1} << 16;

}  // namespace dc::detail
