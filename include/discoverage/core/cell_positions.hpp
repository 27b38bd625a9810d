#pragma once
// CellPositions: a map from cell index to a position in a list of cells, for lists that hold a
// small share of a grid's cells (e.g. the frontier): an open-addressing hash table (linear
// probing, deletion by backward shift, so no tombstones) whose storage follows the number of
// entries, 16 to 32 bytes per entry, instead of a grid-sized index of 4 bytes per cell.
//
// Deterministic: the table's contents depend only on the sequence of calls. Grows by doubling
// when more than half full and never shrinks, so no allocation once it has grown to the largest
// list. Not thread-safe for concurrent writes.

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dc {

class CellPositions {
 public:
  /// Position stored for `cell` [list index], or -1 when the cell has none. O(1) expected.
  int find(int cell) const {
    if (slots_.empty()) return -1;
    for (std::size_t i = home(cell);; i = (i + 1) & mask()) {
      if (slots_[i].cell == cell) return slots_[i].position;
      if (slots_[i].cell == kEmpty) return -1;
    }
  }
  /// Stores `position` for `cell`, replacing any earlier one. cell >= 0, position >= 0.
  void set(int cell, int position) {
    assert(cell >= 0 && position >= 0);
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = home(cell);
    while (slots_[i].cell != kEmpty && slots_[i].cell != cell) i = (i + 1) & mask();
    if (slots_[i].cell == kEmpty) ++size_;
    slots_[i] = {cell, position};
  }
  /// Removes `cell`'s position; the cell must have one.
  void erase(int cell) {
    assert(!slots_.empty());
    std::size_t i = home(cell);
    while (slots_[i].cell != cell) {
      assert(slots_[i].cell != kEmpty && "erase of a cell without a position");
      i = (i + 1) & mask();
    }
    // Backward shift: move every later entry of the probe run whose home does not lie in
    // (i, j] into the hole, so that lookups never need tombstones.
    for (std::size_t j = (i + 1) & mask(); slots_[j].cell != kEmpty; j = (j + 1) & mask()) {
      const std::size_t k = home(slots_[j].cell);
      const bool stays = i <= j ? (i < k && k <= j) : (i < k || k <= j);
      if (stays) continue;
      slots_[i] = slots_[j];
      i = j;
    }
    slots_[i].cell = kEmpty;
    --size_;
  }
  /// Number of cells with a position.
  std::size_t size() const { return size_; }
  /// Bytes of heap storage held now (capacity of the table).
  std::size_t memoryBytes() const { return slots_.capacity() * sizeof(Slot); }
  /// What memoryBytes() comes to once up to `entries` cells have had a position at once [bytes].
  static std::size_t estimateMemoryBytes(std::size_t entries) {
    if (entries == 0) return 0;
    return std::max(kMinSlots, std::bit_ceil(2 * entries)) * sizeof(Slot);
  }

 private:
  struct Slot {
    int cell;
    int position;
  };
  static constexpr int kEmpty = -1;
  static constexpr std::size_t kMinSlots = 16;

  std::size_t mask() const { return slots_.size() - 1; }
  // Fibonacci hashing: neighbouring cells (the frontier is a curve) spread over the table.
  std::size_t home(int cell) const {
    const auto h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell)) * 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(h >> (64 - std::countr_zero(slots_.size())));
  }
  void grow() {
    std::vector<Slot> old(std::max(kMinSlots, 2 * slots_.size()), Slot{kEmpty, 0});
    old.swap(slots_);
    size_ = 0;
    for (const Slot& s : old)
      if (s.cell != kEmpty) set(s.cell, s.position);
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

}  // namespace dc
