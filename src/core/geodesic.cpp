#include "discoverage/core/geodesic.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cassert>
#include <cmath>
#include <limits>

#include "discoverage/core/line_of_sight.hpp"

namespace dc {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kSqrt2 = 1.41421356237309505f;

struct Offset {
  int dx;
  int dy;
  float cost;  // grid units
};
// Orthogonal first, then diagonals; a diagonal at index 4+i passes orthogonals listed in kDiagSides.
constexpr Offset kNeighbours[8] = {{1, 0, 1.0f},     {-1, 0, 1.0f},     {0, 1, 1.0f},
                                   {0, -1, 1.0f},    {1, 1, kSqrt2},    {-1, 1, kSqrt2},
                                   {1, -1, kSqrt2},  {-1, -1, kSqrt2}};

// Internally every distance is in grid units (res = 1) so that bucket indices are exact floors;
// the field is scaled to metres once at the end.
struct Search {
  const Grid<std::uint8_t>& trav;
  int w;
  int h;
  float* dist;
  std::int32_t* owner;
  std::int32_t* parent;

  bool free(int x, int y) const {
    return x >= 0 && y >= 0 && x < w && y < h && trav[y * w + x] != 0;
  }
  // Update rule shared by seeding and relaxation: strictly shorter wins, equal distance goes to the
  // lower source index.
  bool offer(int v, float cand, std::int32_t own, std::int32_t par) {
    if (cand < dist[v] || (cand == dist[v] && own < owner[v])) {
      dist[v] = cand;
      owner[v] = own;
      parent[v] = par;
      return true;
    }
    return false;
  }
};

template <class Push>
void seedSources(Search& s, const GridGeometry& geometry, std::span<const Vec2> sources,
                 Push&& push) {
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const Vec2 p = geometry.toGridUnits(sources[i]);
    const Cell c = geometry.cellAt(sources[i]);
    assert(geometry.contains(c) && "source outside the grid");
    assert(s.free(c.x, c.y) && "source on a non-traversable cell");
    auto seed = [&](int x, int y) {
      const int v = y * s.w + x;
      const float d = static_cast<float>(std::hypot(x + 0.5 - p.x, y + 0.5 - p.y));
      if (s.offer(v, d, static_cast<std::int32_t>(i), -1)) push(v, d);
    };
    seed(c.x, c.y);
    for (const Offset& o : kNeighbours) {
      const int x = c.x + o.dx;
      const int y = c.y + o.dy;
      if (!s.free(x, y)) continue;
      if (o.dx != 0 && o.dy != 0 && !(s.free(c.x + o.dx, c.y) && s.free(c.x, c.y + o.dy))) continue;
      seed(x, y);
    }
  }
}

// Octile search. Edge costs are 1 and sqrt(2) grid units, so a bucket queue with bucket width 1 (the
// minimum edge cost) is exact: when bucket B = [B, B+1) is the lowest non-empty one, every tentative
// distance elsewhere is >= B and any relaxation adds >= 1, so nothing can improve a node in bucket B
// any more; all of them are final and can be settled in any order. A relaxation from bucket B lands
// below B + 1 + sqrt(2) < B + 3 and seeds lie below 2.13, so at most three buckets are live at once
// and four circular slots suffice. Each cell is pushed at most once per improvement (<= 8 times),
// giving O(cells) with no ordering work at all.
void runOctile(Search& s, GeodesicField& out, GeodesicScratch& scratch,
               const GridGeometry& geometry, std::span<const Vec2> sources) {
  auto& buckets = scratch.buckets;
  for (auto& b : buckets) b.clear();
  std::size_t pending = 0;
  auto push = [&](int v, float d) {
    buckets[static_cast<std::size_t>(d) & 3u].push_back(v);
    ++pending;
  };
  seedSources(s, geometry, sources, push);

  // Allowed moves per cell as a bit mask (bit k = kNeighbours[k], corner rule applied), built in one
  // sequential pass so that the search loop needs no coordinates, bounds checks or mask reads.
  const int w = s.w;
  const int h = s.h;
  const std::uint8_t* trav = s.trav.data();
  std::uint8_t* moves = scratch.moves.data();
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = trav + static_cast<std::ptrdiff_t>(y) * w;
    const std::uint8_t* below = y > 0 ? row - w : nullptr;
    const std::uint8_t* above = y + 1 < h ? row + w : nullptr;
    for (int x = 0; x < w; ++x) {
      if (!row[x]) {
        moves[y * w + x] = 0;
        continue;
      }
      const bool l = x > 0 && row[x - 1];
      const bool r = x + 1 < w && row[x + 1];
      const bool d = below && below[x];
      const bool t = above && above[x];
      const bool dl = l && d && below[x - 1];
      const bool dr = r && d && below[x + 1];
      const bool tl = l && t && above[x - 1];
      const bool tr = r && t && above[x + 1];
      // Bit order follows kNeighbours: +x, -x, +y, -y, (+1,+1), (-1,+1), (+1,-1), (-1,-1).
      moves[y * w + x] = static_cast<std::uint8_t>(r | (l << 1) | (t << 2) | (d << 3) | (tr << 4) |
                                                   (tl << 5) | (dr << 6) | (dl << 7));
    }
  }
  const int offsets[8] = {1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1};
  constexpr float kCosts[8] = {1.0f, 1.0f, 1.0f, 1.0f, kSqrt2, kSqrt2, kSqrt2, kSqrt2};

  std::uint8_t* settled = scratch.settled.data();
  float* dist = s.dist;
  std::int32_t* owner = s.owner;
  std::int32_t* parent = s.parent;
  for (std::size_t cur = 0; pending > 0; ++cur) {
    std::vector<int>& bucket = buckets[cur & 3u];
    // Relaxations from this bucket go to later slots only, so `bucket` does not grow while read.
    for (std::size_t i = 0; i < bucket.size(); ++i) {
      const int u = bucket[i];
      if (settled[u]) continue;
      settled[u] = 1;
      out.order.push_back(u);
      const float du = dist[u];
      const std::int32_t own = owner[u];
      for (unsigned m = moves[u]; m != 0; m &= m - 1) {
        const int k = std::countr_zero(m);
        const int v = u + offsets[k];
        // No settled[v] test: a settled v has dist[v] <= du < cand, so neither branch below fires.
        const float cand = du + kCosts[k];
        const bool improves = cand < dist[v];
        if (improves || (cand == dist[v] && own < owner[v])) {
          dist[v] = cand;
          owner[v] = own;
          parent[v] = u;
          // An equal-distance owner change keeps the queue entry already present.
          if (improves) push(v, cand);
        }
      }
    }
    pending -= bucket.size();
    bucket.clear();
  }
}

// Any-angle search (Theta*-style, multi-source): a binary heap because the straight-segment
// candidates have arbitrary lengths.
void runAnyAngle(Search& s, GeodesicField& out, GeodesicScratch& scratch,
                 const GridGeometry& geometry, std::span<const Vec2> sources) {
  auto& heap = scratch.heap;
  heap.clear();
  auto later = [](const GeodesicScratch::HeapEntry& a, const GeodesicScratch::HeapEntry& b) {
    return a.distance > b.distance || (a.distance == b.distance && a.cell > b.cell);
  };
  auto push = [&](int v, float d) {
    heap.push_back({d, v});
    std::push_heap(heap.begin(), heap.end(), later);
  };
  seedSources(s, geometry, sources, push);

  const Grid<std::uint8_t>& blocking = scratch.blocking;
  std::uint8_t* settled = scratch.settled.data();
  const int w = s.w;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto top = heap.back();
    heap.pop_back();
    const int u = top.cell;
    if (settled[u] || top.distance != s.dist[u]) continue;
    settled[u] = 1;
    out.order.push_back(u);
    const int x = u % w;
    const int y = u / w;
    const std::int32_t own = s.owner[u];
    const std::int32_t pu = s.parent[u];
    const Vec2 pivot = pu < 0 ? geometry.toGridUnits(sources[static_cast<std::size_t>(own)])
                              : Vec2{pu % w + 0.5, pu / w + 0.5};
    const double d_pivot = pu < 0 ? 0.0 : static_cast<double>(s.dist[pu]);
    for (const Offset& o : kNeighbours) {
      const int vx = x + o.dx;
      const int vy = y + o.dy;
      if (!s.free(vx, vy)) continue;
      if (o.dx != 0 && o.dy != 0 && !(s.free(x + o.dx, y) && s.free(x, y + o.dy))) continue;
      const int v = vy * w + vx;
      if (settled[v]) continue;
      const Vec2 cv{vx + 0.5, vy + 0.5};
      if (segmentClear(blocking, pivot, cv)) {
        const float cand = static_cast<float>(d_pivot + distance(pivot, cv));
        const bool improves = cand < s.dist[v];
        if (s.offer(v, cand, own, pu) && improves) push(v, cand);
      } else {
        const float cand = s.dist[u] + o.cost;
        const bool improves = cand < s.dist[v];
        if (s.offer(v, cand, own, u) && improves) push(v, cand);
      }
    }
  }
}

}  // namespace

void computeGeodesicField(const Grid<std::uint8_t>& traversable, const GridGeometry& geometry,
                          std::span<const Vec2> sources, DistanceMode mode, GeodesicField& out,
                          GeodesicScratch& scratch) {
  assert(traversable.width() == geometry.width && traversable.height() == geometry.height);
  const int w = geometry.width;
  const int h = geometry.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  out.distance.reset(w, h, kInf);
  out.owner.reset(w, h, -1);
  out.parent.reset(w, h, -1);
  out.order.clear();
  out.order.reserve(n);
  out.mode = mode;
  out.geometry = geometry;
  scratch.settled.assign(n, 0);

  Search s{traversable, w, h, out.distance.data(), out.owner.data(), out.parent.data()};
  if (mode == DistanceMode::Octile) {
    scratch.moves.resize(n);
    runOctile(s, out, scratch, geometry, sources);
  } else {
    scratch.blocking.reset(w, h, 0);
    for (std::size_t i = 0; i < n; ++i)
      scratch.blocking.data()[i] = traversable.data()[i] != 0 ? 0 : 1;
    scratch.heap.reserve(n);
    runAnyAngle(s, out, scratch, geometry, sources);
  }

  // One sequential (vectorisable) pass; infinity stays infinity.
  const float res = static_cast<float>(geometry.resolution);
  float* dist = out.distance.data();
  for (std::size_t i = 0; i < n; ++i) dist[i] *= res;
}

}  // namespace dc
