// Internal to the Octile geodesic search: what the vector kernels (geodesic_kernel_avx512.cpp,
// geodesic_kernel_avx2.cpp) share besides octile_search.inl, in an anonymous namespace for the
// same reason. They work on eight lanes in the portable order: E, W, N, S (bits 0-3), then NE, NW,
// SE, SW (bits 4-7).
#pragma once

#include <cstddef>
#include <cstdint>

namespace dc::detail::octile {
namespace {

// Diagonal lanes whose move cuts a blocked corner, for each mask of blocked orthogonal lanes.
constexpr std::uint8_t kClosedDiagonals[16] = {0x00, 0x50, 0xA0, 0xF0, 0x30, 0x70, 0xB0, 0xF0,
                                               0xC0, 0xD0, 0xE0, 0xF0, 0xF0, 0xF0, 0xF0, 0xF0};

// The lanes whose offers land in bucket cur + 2: the diagonal ones when offersOf says they are not
// near, else none; every other lane's offer lands in cur + 1. A mask, not a branch: `near` is
// close to a coin toss from one cell to the next.
inline unsigned farLanes(bool near) { return 0xF0u & (0u - static_cast<unsigned>(!near)); }

// The vector kernels' relaxed keys back to the grid, in their lane order (E, W, N, S, NE, NW, SE,
// SW), one store each: wider stores that straddle cells would defeat store-to-load forwarding into
// the next cell's loads.
inline void storeNeighbourKeys(std::uint64_t* keys, std::ptrdiff_t u, std::ptrdiff_t W,
                               const std::uint64_t* k) {
  keys[u + 1] = k[0];
  keys[u - 1] = k[1];
  keys[u + W] = k[2];
  keys[u - W] = k[3];
  keys[u + W + 1] = k[4];
  keys[u + W - 1] = k[5];
  keys[u - W + 1] = k[6];
  keys[u - W - 1] = k[7];
}

}  // namespace
}  // namespace dc::detail::octile
