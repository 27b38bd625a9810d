#include "discoverage/core/geodesic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <tuple>
#include <vector>

#include "discoverage/core/line_of_sight.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Grid<std::uint8_t> invert(const Grid<std::uint8_t>& m) { return test::invertMask(m); }

bool freeAt(const Grid<std::uint8_t>& trav, int x, int y) {
  return trav.contains(x, y) && trav.at(x, y) != 0;
}

bool edgeAllowed(const Grid<std::uint8_t>& trav, Cell a, Cell b) {
  const int dx = b.x - a.x, dy = b.y - a.y;
  if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return false;
  if (!freeAt(trav, a.x, a.y) || !freeAt(trav, b.x, b.y)) return false;
  if (dx != 0 && dy != 0) return freeAt(trav, a.x + dx, a.y) && freeAt(trav, a.x, a.y + dy);
  return true;
}

// Naive single-source reference in metres (double, std::priority_queue, same seeding rule).
std::vector<double> referenceDijkstra(const Grid<std::uint8_t>& trav, const GridGeometry& geo,
                                      Vec2 src) {
  std::vector<double> d(static_cast<std::size_t>(trav.size()), kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  const Cell c = geo.cellAt(src);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      if (!(dx == 0 && dy == 0) && !edgeAllowed(trav, c, n)) continue;
      const int i = geo.index(n);
      d[i] = distance(src, geo.cellCentre(n));
      pq.push({d[i], i});
    }
  while (!pq.empty()) {
    auto [du, u] = pq.top();
    pq.pop();
    if (du > d[u]) continue;
    const Cell cu = geo.cellOf(u);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{cu.x + dx, cu.y + dy};
        if (!edgeAllowed(trav, cu, n)) continue;
        const double cand = du + geo.resolution * std::hypot(dx, dy);
        const int v = geo.index(n);
        if (cand < d[v]) {
          d[v] = cand;
          pq.push({cand, v});
        }
      }
  }
  return d;
}

std::vector<Vec2> randomFreeSources(const Grid<std::uint8_t>& trav, const GridGeometry& geo,
                                    int count, std::mt19937& rng) {
  return test::randomFreePoints(trav, geo, count, rng);
}
TEST(Geodesic, OctileMatchesPerSourceReferenceOnRandomMaps) {
  std::mt19937 rng(7);
  GeodesicField field;
  GeodesicScratch scratch;
  for (int map = 0; map < 20; ++map) {
    const auto trav = invert(test::randomMask(31, 23, 0.25, 500u + static_cast<unsigned>(map)));
    const GridGeometry geo{31, 23, 0.05 + 0.01 * map, {-1.0 + 0.1 * map, 0.3}};
    const auto sources = randomFreeSources(trav, geo, 1 + map % 5, rng);
    computeGeodesicField(trav, geo, sources, DistanceMode::Octile, field, scratch);
    std::vector<std::vector<double>> ref;
    for (Vec2 s : sources) ref.push_back(referenceDijkstra(trav, geo, s));

    int reached = 0;
    for (int i = 0; i < trav.size(); ++i) {
      double best = kInf;
      for (const auto& r : ref) best = std::min(best, r[i]);
      if (best == kInf) {
        EXPECT_TRUE(std::isinf(field.distance[i]));
        EXPECT_EQ(field.owner[i], -1);
        EXPECT_EQ(field.parent(i), -1);
        continue;
      }
      ++reached;
      ASSERT_NEAR(field.distance[i], best, 1e-4 * best + 1e-6) << "map " << map << " cell " << i;
      const int own = field.owner[i];
      ASSERT_GE(own, 0);
      EXPECT_NEAR(ref[own][i], best, 1e-4 * best + 1e-6);
      const int par = field.parent(i);
      if (par < 0) {
        // A seed: exact Euclidean distance from its source point to its centre.
        EXPECT_NEAR(field.distance[i], distance(sources[own], geo.cellCentre(i)), 1e-5);
        EXPECT_TRUE(edgeAllowed(trav, geo.cellAt(sources[own]), geo.cellOf(i)) ||
                    geo.cellAt(sources[own]) == geo.cellOf(i));
      } else {
        ASSERT_TRUE(edgeAllowed(trav, geo.cellOf(par), geo.cellOf(i)));
        EXPECT_EQ(field.owner[par], own);
        const Cell a = geo.cellOf(par), b = geo.cellOf(i);
        const double cost = geo.resolution * std::hypot(b.x - a.x, b.y - a.y);
        EXPECT_NEAR(field.distance[i], field.distance[par] + cost, 1e-4 * best + 1e-6);
      }
    }
    ASSERT_EQ(static_cast<int>(field.order.size()), reached);
    // Settle order: parents first, distances non-decreasing up to one bucket (res).
    std::vector<int> pos(static_cast<std::size_t>(trav.size()), -1);
    for (std::size_t k = 0; k < field.order.size(); ++k) pos[field.order[k]] = static_cast<int>(k);
    float running_max = 0.0f;
    for (int v : field.order) {
      if (field.parent(v) >= 0) {
        EXPECT_LT(pos[field.parent(v)], pos[v]);
      }
      EXPECT_GT(field.distance[v] + geo.resolution * (1.0 + 1e-5), running_max);
      running_max = std::max(running_max, field.distance[v]);
    }
  }
}

// Naive multi-source reference in the field's own arithmetic: float grid units, the same seeding,
// (distance, source index) compared lexicographically, metres applied once at the end. The Octile
// field must equal it bit for bit (distance and owner).
struct FloatReference {
  std::vector<float> distance;
  std::vector<int> owner;
};
FloatReference floatReference(const Grid<std::uint8_t>& trav, const GridGeometry& geo,
                              const std::vector<Vec2>& sources) {
  const std::size_t n = static_cast<std::size_t>(trav.size());
  FloatReference r{std::vector<float>(n, std::numeric_limits<float>::infinity()),
                   std::vector<int>(n, -1)};
  using Item = std::tuple<float, int, int>;  // distance, owner, cell
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  auto offer = [&](int v, float d, int own) {
    if (d < r.distance[v] || (d == r.distance[v] && own < r.owner[v])) {
      r.distance[v] = d;
      r.owner[v] = own;
      pq.push({d, own, v});
    }
  };
  for (int s = 0; s < static_cast<int>(sources.size()); ++s) {
    const Vec2 p = geo.toGridUnits(sources[s]);
    const Cell c = geo.cellAt(sources[s]);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell nb{c.x + dx, c.y + dy};
        if (!(dx == 0 && dy == 0) && !edgeAllowed(trav, c, nb)) continue;
        offer(geo.index(nb), static_cast<float>(std::hypot(nb.x + 0.5 - p.x, nb.y + 0.5 - p.y)), s);
      }
  }
  while (!pq.empty()) {
    const auto [du, own, u] = pq.top();
    pq.pop();
    if (du != r.distance[u] || own != r.owner[u]) continue;
    const Cell cu = geo.cellOf(u);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell nb{cu.x + dx, cu.y + dy};
        if (!edgeAllowed(trav, cu, nb)) continue;
        offer(geo.index(nb), du + (dx != 0 && dy != 0 ? 1.41421356237309505f : 1.0f), own);
      }
  }
  const float res = static_cast<float>(geo.resolution);
  for (float& d : r.distance) d *= res;
  return r;
}

TEST(Geodesic, OctileEqualsFloatReferenceBitForBit) {
  std::mt19937 rng(17);
  GeodesicField field;
  GeodesicScratch scratch;
  // The last two maps have more than 2^16 cells, where dense fields are unpacked after the search
  // instead of written as cells settle; the last one is computed twice to reuse its buffers.
  for (int map = 0; map < 26; ++map) {
    const int w = map < 24 ? 25 + map % 9 : 300, h = map < 24 ? 18 + map % 5 : 240;
    const auto trav = invert(test::randomMask(w, h, 0.1 + 0.02 * (map % 10), 40u + map));
    const GridGeometry geo{w, h, 0.07 + 0.01 * map, {0.2 * map, -0.5}};
    auto sources = randomFreeSources(trav, geo, 1 + map % 8, rng);
    // Sources at cell centres (a seed at distance 0), on grid lines and on grid vertices.
    for (std::size_t i = 0; i < sources.size(); ++i) {
      const Cell c = geo.cellAt(sources[i]);
      Vec2 p = sources[i];
      if (i % 4 == 0) p = geo.cellCentre(c);  // source 0 at a centre: key (0, 0, seed)
      if (i % 4 == 2) p.x = geo.origin.x + c.x * geo.resolution;
      if (i % 4 == 3) p = geo.origin + geo.resolution * Vec2{double(c.x), double(c.y)};
      if (geo.cellAt(p) == c) sources[i] = p;  // rounding may leave the cell: keep the original
    }
    computeGeodesicField(trav, geo, sources, DistanceMode::Octile, field, scratch);
    if (map == 25) computeGeodesicField(trav, geo, sources, DistanceMode::Octile, field, scratch);
    const auto ref = floatReference(trav, geo, sources);
    std::vector<int> seen(static_cast<std::size_t>(trav.size()), 0);
    for (int v : field.order) ++seen[v];
    for (int i = 0; i < trav.size(); ++i) {
      ASSERT_EQ(field.distance[i], ref.distance[i]) << "map " << map << " cell " << i;
      ASSERT_EQ(field.owner[i], ref.owner[i]) << "map " << map << " cell " << i;
      EXPECT_EQ(seen[i], ref.owner[i] >= 0 ? 1 : 0) << "map " << map << " cell " << i;
    }
  }
}

// Each vector kernel the CPU has against the portable one.
void expectKernelEqualsPortable(SearchKernel kernel) {
  std::mt19937 rng(29);
  GeodesicField simd, portable;
  GeodesicScratch simd_scratch, portable_scratch;
  simd_scratch.kernel = kernel;
  portable_scratch.kernel = SearchKernel::Portable;
  int stopped = 0;
  // Small maps (fields written as cells settle), maps beyond 2^16 cells (unpacked after the
  // search by the vector unpack pass, widths not a multiple of 8), open and cluttered, with and
  // without a stop rule (which leaves tentative keys for the unpack pass to skip).
  for (int map = 0; map < 16; ++map) {
    const bool large = map >= 12;
    const int w = large ? 300 + map : 20 + 3 * map, h = large ? 240 : 15 + 2 * map;
    const auto trav = invert(test::randomMask(w, h, 0.04 * (map % 7), 900u + map));
    const GridGeometry geo{w, h, 0.05 + 0.01 * (map % 5), {0.1 * map, -0.4}};
    const auto sources = randomFreeSources(trav, geo, 1 + map % 9, rng);
    std::vector<int> targets;
    for (int i = 0; i < trav.size(); i += 97 + map) {
      if (trav[i] != 0) targets.push_back(i);
    }
    const GeodesicStop stop = map % 2 == 0 ? GeodesicStop{} : GeodesicStop{targets, 1.5, 0.1};
    computeGeodesicField(trav, geo, sources, DistanceMode::Octile, simd, simd_scratch, stop);
    computeGeodesicField(trav, geo, sources, DistanceMode::Octile, portable, portable_scratch,
                         stop);
    for (int i = 0; i < trav.size(); ++i) {
      // Bit patterns: +inf and every finite distance must match exactly.
      ASSERT_EQ(std::bit_cast<std::uint32_t>(simd.distance[i]),
                std::bit_cast<std::uint32_t>(portable.distance[i]))
          << toString(kernel) << " map " << map << " cell " << i;
    }
    EXPECT_EQ(simd.owner, portable.owner) << toString(kernel) << " map " << map;
    EXPECT_EQ(simd.parent_move, portable.parent_move) << toString(kernel) << " map " << map;
    EXPECT_EQ(simd.order, portable.order) << toString(kernel) << " map " << map;
    EXPECT_EQ(simd.complete, portable.complete) << toString(kernel) << " map " << map;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(simd.reach),
              std::bit_cast<std::uint32_t>(portable.reach))
        << toString(kernel) << " map " << map;
    EXPECT_GT(simd.order.size(), 0u);
    stopped += simd.complete ? 0 : 1;
  }
  EXPECT_GE(stopped, 3);  // the stop rule cut several searches short
}

TEST(Geodesic, VectorAndPortableSearchKernelsAgreeBitForBit) {
  int compared = 0;
  for (const SearchKernel kernel : {SearchKernel::Avx512, SearchKernel::Avx2}) {
    if (resolveSearchKernel(kernel) != kernel) {
      std::printf("this CPU has no %s: that kernel is not compared\n", toString(kernel));
      continue;
    }
    SCOPED_TRACE(toString(kernel));
    expectKernelEqualsPortable(kernel);
    ++compared;
  }
  if (compared == 0) GTEST_SKIP() << "this CPU runs the portable search kernel only";
}

TEST(Geodesic, ReusedBuffersGiveTheSameFieldAsFreshOnes) {
  std::mt19937 rng(23);
  GeodesicField reused;
  GeodesicScratch scratch;
  const int sizes[][2] = {{40, 30}, {12, 9}, {40, 30}, {33, 41}};
  for (int r = 0; r < 4; ++r) {
    const int w = sizes[r][0], h = sizes[r][1];
    const auto trav = invert(test::randomMask(w, h, 0.2, 80u + r));
    const GridGeometry geo{w, h, 0.1, {0.0, 0.0}};
    const auto sources = randomFreeSources(trav, geo, 1 + r, rng);
    for (DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
      computeGeodesicField(trav, geo, sources, mode, reused, scratch);
      GeodesicField fresh;
      GeodesicScratch fresh_scratch;
      computeGeodesicField(trav, geo, sources, mode, fresh, fresh_scratch);
      EXPECT_EQ(reused.distance, fresh.distance);
      EXPECT_EQ(reused.owner, fresh.owner);
      EXPECT_EQ(reused.parent_move, fresh.parent_move);
      EXPECT_EQ(reused.pivot, fresh.pivot);
      EXPECT_EQ(reused.order, fresh.order);
    }
  }
}

TEST(Geodesic, AnyAngleIsNeverShorterThanEuclideanAndParentsSeeTheirChildren) {
  std::mt19937 rng(11);
  GeodesicField field;
  GeodesicScratch scratch;
  for (int map = 0; map < 10; ++map) {
    const auto trav = invert(test::randomMask(27, 19, 0.2, 900u + static_cast<unsigned>(map)));
    const auto blocking = invert(trav);
    const GridGeometry geo{27, 19, 0.1, {0.0, 0.0}};
    const auto sources = randomFreeSources(trav, geo, 1 + map % 3, rng);
    computeGeodesicField(trav, geo, sources, DistanceMode::AnyAngle, field, scratch);
    float last = 0.0f;
    for (int v : field.order) {
      EXPECT_GE(field.distance[v], last);
      last = field.distance[v];
      const int own = field.owner[v];
      const Vec2 c = geo.cellCentre(v);
      EXPECT_GE(field.distance[v], distance(sources[own], c) * (1.0 - 1e-6));
      const int par = field.parent(v);
      const Vec2 pivot = par < 0 ? sources[own] : geo.cellCentre(par);
      EXPECT_TRUE(segmentClear(blocking, geo, pivot, c));
      const double via = (par < 0 ? 0.0 : field.distance[par]) + distance(pivot, c);
      EXPECT_NEAR(field.distance[v], via, 1e-5);
      // Reachability is the same as in the 8-connected graph.
    }
    GeodesicField oct;
    computeGeodesicField(trav, geo, sources, DistanceMode::Octile, oct, scratch);
    for (int i = 0; i < trav.size(); ++i) {
      EXPECT_EQ(field.owner[i] < 0, oct.owner[i] < 0);
      if (oct.owner[i] >= 0) {
        EXPECT_LE(field.distance[i], oct.distance[i] * (1.0 + 1e-6));
      }
    }
  }
}

TEST(Geodesic, TiesGoToTheLowerSourceIndex) {
  // Two sources mirrored about column 5: column 5 is equidistant in exact float arithmetic.
  const auto trav = invert(test::drawMask({"...........", "...........", "..........."}));
  const GridGeometry geo{11, 3, 1.0, {0.0, 0.0}};
  GeodesicField field;
  GeodesicScratch scratch;
  for (DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    const std::vector<Vec2> ab{{1.5, 1.5}, {9.5, 1.5}};
    computeGeodesicField(trav, geo, ab, mode, field, scratch);
    for (int y = 0; y < 3; ++y) {
      EXPECT_EQ(field.distance.at(4, y), field.distance.at(6, y));
      EXPECT_EQ(field.owner.at(5, y), 0);
      EXPECT_EQ(field.owner.at(4, y), 0);
      EXPECT_EQ(field.owner.at(6, y), 1);
    }
    const std::vector<Vec2> ba{{9.5, 1.5}, {1.5, 1.5}};
    computeGeodesicField(trav, geo, ba, mode, field, scratch);
    for (int y = 0; y < 3; ++y) {
      EXPECT_EQ(field.owner.at(5, y), 0);
      EXPECT_EQ(field.owner.at(4, y), 1);
    }
  }
}

TEST(Geodesic, NoCornerCuttingAndUnreachableCellsAreMarked) {
  // The right part is connected to the left only through a diagonal gap: unreachable.
  const auto trav = invert(test::drawMask({
      "..#...",
      "..#...",
      "...#..",
      "..#...",
  }));
  const GridGeometry geo{6, 4, 0.5, {0.0, 0.0}};
  GeodesicField field;
  GeodesicScratch scratch;
  for (DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    const std::vector<Vec2> src{{0.3, 0.3}};
    computeGeodesicField(trav, geo, src, mode, field, scratch);
    EXPECT_GE(field.owner.at(2, 1), 0);  // the pocket cell below-right of the wall kink
    for (int y = 0; y < 4; ++y)
      for (int x = 3; x < 6; ++x) {
        if (!trav.at(x, y)) continue;
        EXPECT_EQ(field.owner.at(x, y), -1) << x << "," << y;
        EXPECT_TRUE(std::isinf(field.distance.at(x, y)));
      }
  }
}

TEST(Geodesic, NoSourcesMeansNothingReached) {
  const auto trav = invert(test::drawMask({"...", "..."}));
  GeodesicField field;
  GeodesicScratch scratch;
  computeGeodesicField(trav, GridGeometry{3, 2, 1.0, {}}, {}, DistanceMode::Octile, field, scratch);
  EXPECT_TRUE(field.order.empty());
  for (int i = 0; i < 6; ++i) EXPECT_EQ(field.owner[i], -1);
}

struct ErrorStats {
  double max_over = 0.0;   // max (d / truth - 1)
  double min_ratio = kInf;  // min d / truth
  double max_excess = 0.0;  // max (d - kOctileBound * truth) / res
};
constexpr double kOctileBound = 1.0823922002923940;  // sqrt(4 - 2 sqrt(2)): worst 8-connected ratio

// Error of both modes against analytic continuous geodesic distances from p to cell centres.
ErrorStats measure(const Grid<std::uint8_t>& trav, const GridGeometry& geo, Vec2 p,
                   DistanceMode mode, double (*truth)(Vec2, Vec2), double min_truth) {
  GeodesicField field;
  GeodesicScratch scratch;
  const std::vector<Vec2> src{p};
  computeGeodesicField(trav, geo, src, mode, field, scratch);
  ErrorStats st;
  for (int v : field.order) {
    const double t = truth(p, geo.cellCentre(v));
    if (t < min_truth) continue;
    st.max_over = std::max(st.max_over, field.distance[v] / t - 1.0);
    st.min_ratio = std::min(st.min_ratio, field.distance[v] / t);
    st.max_excess = std::max(st.max_excess, (field.distance[v] - kOctileBound * t) / geo.resolution);
  }
  return st;
}

double euclidean(Vec2 a, Vec2 b) { return distance(a, b); }

// L-shaped room, 60x60 cells at 0.1 m with the top-right quadrant blocked: the only reflex vertex
// is c = (3, 3) m. Hidden points are reached via c.
Grid<std::uint8_t> lRoom() {
  Grid<std::uint8_t> trav(60, 60, 1);
  for (int y = 30; y < 60; ++y)
    for (int x = 30; x < 60; ++x) trav.at(x, y) = 0;
  return trav;
}
// For p in the bottom arm right of the corner (p.x > 3, p.y < 3).
double lTruth(Vec2 p, Vec2 q) {
  const Vec2 c{3.0, 3.0};
  if (q.y <= 3.0) return distance(p, q);  // both in the bottom arm, a rectangle
  // q in the left arm: visible when the segment passes below-left of c.
  if (cross(q - p, c - p) < 0.0) return distance(p, q);
  return distance(p, c) + distance(c, q);
}

TEST(Geodesic, ModeErrorsAgainstAnalyticDistances) {
  const GridGeometry geo{60, 60, 0.1, {0.0, 0.0}};
  const Grid<std::uint8_t> room(60, 60, 1);
  const Vec2 p_room{2.037, 1.713};
  const auto oct_room = measure(room, geo, p_room, DistanceMode::Octile, euclidean, 0.0);
  const auto any_room = measure(room, geo, p_room, DistanceMode::AnyAngle, euclidean, 0.0);
  const Vec2 p_l{4.513, 1.207};
  const auto oct_l = measure(lRoom(), geo, p_l, DistanceMode::Octile, lTruth, 0.5);
  const auto any_l = measure(lRoom(), geo, p_l, DistanceMode::AnyAngle, lTruth, 0.5);
  std::printf("octile room +%.4f (min ratio %.6f, excess %.3f res), L +%.4f (min %.6f, excess %.3f res)\n",
              oct_room.max_over, oct_room.min_ratio, oct_room.max_excess, oct_l.max_over,
              oct_l.min_ratio, oct_l.max_excess);
  std::printf("anyangle room +%.4f (min ratio %.6f), L +%.4f (min %.6f)\n", any_room.max_over,
              any_room.min_ratio, any_l.max_over, any_l.min_ratio);
  // The seed hop is Euclidean, so the octile bound holds up to a constant of about one cell.
  EXPECT_LE(oct_room.max_excess, 0.1);
  EXPECT_LE(oct_l.max_excess, 0.1);
  const auto oct_room_far = measure(room, geo, p_room, DistanceMode::Octile, euclidean, 2.0);
  const auto oct_l_far = measure(lRoom(), geo, p_l, DistanceMode::Octile, lTruth, 2.0);
  std::printf("octile beyond 2 m: room +%.4f, L +%.4f\n", oct_room_far.max_over, oct_l_far.max_over);
  EXPECT_LE(oct_room_far.max_over, 0.083);
  EXPECT_LE(oct_l_far.max_over, 0.083);
  EXPECT_GE(oct_room.min_ratio, 1.0 - 1e-6);
  EXPECT_GE(oct_l.min_ratio, 1.0 - 1e-6);
  EXPECT_LE(any_room.max_over, 1e-5);
  EXPECT_GE(any_room.min_ratio, 1.0 - 1e-6);
  EXPECT_LE(any_l.max_over, 0.02);
  EXPECT_GE(any_l.min_ratio, 1.0 - 1e-6);
}

}  // namespace
}  // namespace dc
