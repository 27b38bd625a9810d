#include "discoverage/core/belief_map.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dc {

namespace {

// Shared by diskOffsets and border stamping so both agree at ties. The relative tolerance keeps
// radii such as 0.3 m at 0.1 m cells inclusive although 3 * 0.1 rounds above 0.3.
bool withinRadius(int dx, int dy, double radius, double resolution) {
  const double ex = dx * resolution;
  const double ey = dy * resolution;
  return ex * ex + ey * ey <= radius * radius * (1.0 + 1e-9);
}

constexpr int kNeighbourDx[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
constexpr int kNeighbourDy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};

}  // namespace

std::vector<Cell> diskOffsets(double radius, double resolution) {
  assert(radius >= 0.0 && resolution > 0.0);
  const int reach = static_cast<int>(std::floor(radius / resolution)) + 1;
  std::vector<Cell> offsets;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      if (withinRadius(dx, dy, radius, resolution)) offsets.push_back({dx, dy});
  return offsets;
}

BeliefMap::BeliefMap(const GridGeometry& geometry, double inflation_radius)
    : geometry_(geometry),
      inflation_radius_(inflation_radius),
      knowledge_(geometry.width, geometry.height, Knowledge::Unknown),
      neighbourhood_(geometry.width, geometry.height, 0),
      traversable_(geometry.width, geometry.height, 0),
      frontier_mask_(geometry.width, geometry.height, 0),
      inflation_offsets_(diskOffsets(inflation_radius, geometry.resolution)) {
  assert(geometry.width >= 0 && geometry.height >= 0 && geometry.resolution > 0.0);
  assert(inflation_radius >= 0.0);
  const int w = geometry.width;
  const int h = geometry.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int nx = 1 + (x > 0) + (x + 1 < w);
      const int ny = 1 + (y > 0) + (y + 1 < h);
      // The nearest cell outside the map is always straight across the nearest edge.
      const int to_outside = std::min({x + 1, y + 1, w - x, h - y});
      const bool inflated = withinRadius(to_outside, 0, inflation_radius, geometry.resolution);
      neighbourhood_.at(x, y) = static_cast<std::uint8_t>((nx * ny - 1) | (inflated ? kInflated : 0));
    }
}

bool BeliefMap::hasOpenUnknownNeighbour(int index) const {
  const Cell c = geometry_.cellOf(index);
  const int w = geometry_.width;
  const int h = geometry_.height;
  auto unknown = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && knowledge_[y * w + x] == Knowledge::Unknown;
  };
  auto wall = [&](int x, int y) { return knowledge_[y * w + x] == Knowledge::Obstacle; };
  if (unknown(c.x - 1, c.y) || unknown(c.x + 1, c.y) || unknown(c.x, c.y - 1) || unknown(c.x, c.y + 1))
    return true;
  for (const int dy : {-1, 1})
    for (const int dx : {-1, 1})
      if (unknown(c.x + dx, c.y + dy) && !(wall(c.x + dx, c.y) && wall(c.x, c.y + dy))) return true;
  return false;
}

void BeliefMap::updateFrontier(int index) {
  const bool should = knowledge_[index] == Knowledge::Free && unknownNeighbourCount(index) > 0 &&
                      hasOpenUnknownNeighbour(index);
  if (should == (frontier_mask_[index] != 0)) return;
  frontier_mask_[index] = should ? 1 : 0;
  if (should) {
    frontier_pos_.set(index, static_cast<int>(frontier_list_.size()));
    frontier_list_.push_back(index);
  } else {
    const int pos = frontier_pos_.find(index);
    const int last = frontier_list_.back();
    frontier_list_[static_cast<std::size_t>(pos)] = last;
    if (last != index) frontier_pos_.set(last, pos);
    frontier_pos_.erase(index);
    frontier_list_.pop_back();
  }
  changed_box_.extend(geometry_.cellOf(index));
}

void BeliefMap::stampInflation(Cell centre) {
  const int w = geometry_.width;
  const int h = geometry_.height;
  for (const Cell off : inflation_offsets_) {
    const int x = centre.x + off.x;
    const int y = centre.y + off.y;
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const int j = y * w + x;
    if (neighbourhood_[j] & kInflated) continue;
    neighbourhood_[j] = static_cast<std::uint8_t>(neighbourhood_[j] | kInflated);
    if (traversable_[j]) {
      traversable_[j] = 0;
      changed_box_.extend({x, y});
    }
  }
}

bool BeliefMap::observe(int index, Knowledge k) {
  assert(index >= 0 && index < knowledge_.size());
  assert(k == Knowledge::Free || k == Knowledge::Obstacle);
  if (knowledge_[index] != Knowledge::Unknown) return false;
  knowledge_[index] = k;
  ++revision_;
  changed_cells_.push_back(index);
  const Cell c = geometry_.cellOf(index);
  changed_box_.extend(c);

  const int w = geometry_.width;
  const int h = geometry_.height;
  for (int n = 0; n < 8; ++n) {
    const int x = c.x + kNeighbourDx[n];
    const int y = c.y + kNeighbourDy[n];
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const int j = y * w + x;
    assert(unknownNeighbourCount(j) > 0);
    // A neighbour can only stop being a frontier: when its last unknown neighbour goes, or when
    // a new obstacle closes the corner in front of its last open diagonal unknown neighbour.
    --neighbourhood_[j];  // the count is the low bits and above 0
    if (frontier_mask_[j] != 0) updateFrontier(j);
  }

  if (k == Knowledge::Free) {
    ++known_free_;
    if (!isInflated(index)) traversable_[index] = 1;
    updateFrontier(index);
  } else {
    ++known_obstacle_;
    stampInflation(c);
  }
  return true;
}

std::size_t BeliefMap::memoryBytes() const {
  return knowledge_.capacityBytes() + neighbourhood_.capacityBytes() +
         traversable_.capacityBytes() + frontier_pos_.memoryBytes() +
         frontier_mask_.capacityBytes() + capacityBytes(frontier_list_) +
         capacityBytes(inflation_offsets_) + capacityBytes(changed_cells_);
}

std::size_t BeliefMap::estimateMemoryBytes(const GridGeometry& geometry,
                                           std::size_t changes_per_round) {
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  const std::size_t grids = n * (sizeof(Knowledge) + 3 * sizeof(std::uint8_t));
  const std::size_t frontier =
      2 * (n / 16 + 1) * sizeof(int) + CellPositions::estimateMemoryBytes(n / 16 + 1);
  const std::size_t changes = 2 * std::min(n, changes_per_round) * sizeof(int);
  return grids + frontier + changes;
}

}  // namespace dc
