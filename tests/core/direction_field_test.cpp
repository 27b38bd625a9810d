#include "discoverage/core/direction_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "discoverage/core/line_of_sight.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

Grid<std::uint8_t> invert(const Grid<std::uint8_t>& m) { return test::invertMask(m); }
// A free continuous point; `kind` 0 = generic, 1 = cell centre, 2 = grid vertex, 3 = on a grid line.
Vec2 randomFreePoint(const Grid<std::uint8_t>& blocking, std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> ux(0.0, blocking.width()), uy(0.0, blocking.height());
  for (;;) {
    Vec2 p{ux(rng), uy(rng)};
    if (kind == 1) p = {std::floor(p.x) + 0.5, std::floor(p.y) + 0.5};
    if (kind == 2) p = {std::floor(p.x), std::floor(p.y)};
    if (kind == 3) p.x = std::floor(p.x);
    const Cell c{static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
    if (blocking.contains(c) && !blocking.at(c)) return p;
  }
}

// Compares the sweep's visibility with segmentClear for every reached cell; returns mismatches.
int visibilityMismatches(const Grid<std::uint8_t>& blocking, const GridGeometry& geo,
                         const std::vector<Vec2>& src, const DirectionOptions& opt,
                         int* invented = nullptr, bool* transposed = nullptr) {
  GeodesicField field;
  GeodesicScratch gs;
  DirectionField dir;
  DirectionScratch ds;
  computeGeodesicField(invert(blocking), geo, src, DistanceMode::Octile, field, gs);
  computeDirectionField(blocking, geo, src, field, dir, ds, opt);
  // The sweep ran half its octants on transposed grids.
  if (transposed) *transposed = ds.sweptTransposed();
  int bad = 0;
  for (int q : field.order) {
    // In grid units, as the field does: converting cell centres to metres and back would perturb
    // exact ties (rays through grid vertices).
    const Cell cq = geo.cellOf(q);
    const bool ref = segmentClear(blocking, geo.toGridUnits(src[field.owner[q]]),
                                  Vec2{cq.x + 0.5, cq.y + 0.5});
    if (ref != (dir.visible[q] != 0)) {
      ++bad;
      // Pruning can only lose visibility, never invent it.
      if (invented && !ref) ++*invented;
    }
  }
  return bad;
}

TEST(DirectionField, SweepVisibilityEqualsSegmentClearForSingleSources) {
  std::mt19937 rng(5);
  const DirectionOptions opt;
  // The last four maps are large and sparse: long unblocked rows in wide wedges.
  for (int map = 0; map < 44; ++map) {
    const bool large = map >= 40;
    const int w = large ? 150 + map : 20 + map % 13, h = large ? 110 : 15 + map % 7;
    const double density = large ? 0.005 * (map - 39) : 0.05 + 0.01 * (map % 20);
    const auto blocking = test::randomMask(w, h, density, 300u + map);
    const GridGeometry geo{w, h, 1.0, {0.0, 0.0}};
    for (int kind = 0; kind < 4; ++kind)
      for (int k = 0; k < 3; ++k) {
        const std::vector<Vec2> src{randomFreePoint(blocking, rng, kind)};
        ASSERT_EQ(visibilityMismatches(blocking, geo, src, opt), 0)
            << "map " << map << " kind " << kind << " p=(" << src[0].x << "," << src[0].y << ")";
      }
  }
}

TEST(DirectionField, SweepVisibilityWithManySources) {
  std::mt19937 rng(9);
  DirectionOptions full;
  full.ownership_margin = 1 << 30;
  int total_pruned = 0, total_cells = 0;
  // The last four maps are large and sparse: long unblocked runs shared by several sources.
  for (int map = 0; map < 24; ++map) {
    const bool large = map >= 20;
    const int w = large ? 150 + map : 40, h = large ? 110 : 30;
    const auto blocking = test::randomMask(w, h, large ? 0.005 * (map - 19) : 0.12, 700u + map);
    const GridGeometry geo{w, h, 0.1, {1.0, -2.0}};
    std::vector<Vec2> src;
    for (int i = 0; i < 6; ++i) {
      const Vec2 g = randomFreePoint(blocking, rng, i % 2);
      src.push_back(geo.origin + geo.resolution * g);
    }
    ASSERT_EQ(visibilityMismatches(blocking, geo, src, full), 0) << "map " << map;
    int invented = 0;
    total_pruned += visibilityMismatches(blocking, geo, src, DirectionOptions{}, &invented);
    EXPECT_EQ(invented, 0);
    total_cells += w * h;
  }
  std::printf("ownership pruning lost %d of %d cells\n", total_pruned, total_cells);
  EXPECT_LE(total_pruned, total_cells / 100);
}

// Grids above 2^16 cells whose sources see much of them sweep half the octants on transposed
// grids (16 x 16 tiles, here with partial ones at the edges).
TEST(DirectionField, SweepOnTransposedGridsEqualsSegmentClear) {
  std::mt19937 rng(31);
  DirectionOptions full;
  full.ownership_margin = 1 << 30;
  for (int map = 0; map < 3; ++map) {
    const int w = 301 + 7 * map, h = 229 + 5 * map;
    const auto blocking = test::randomMask(w, h, 0.004 * (map + 1), 900u + map);
    const GridGeometry geo{w, h, 1.0, {0.0, 0.0}};
    for (int kind = 0; kind < 4; ++kind) {
      const std::vector<Vec2> one{randomFreePoint(blocking, rng, kind)};
      bool transposed = false;
      ASSERT_EQ(visibilityMismatches(blocking, geo, one, full, nullptr, &transposed), 0)
          << "map " << map << " kind " << kind;
      EXPECT_TRUE(transposed) << "map " << map << " kind " << kind;
    }
    std::vector<Vec2> many;
    for (int i = 0; i < 5; ++i) many.push_back(randomFreePoint(blocking, rng, i % 4));
    bool transposed = false;
    ASSERT_EQ(visibilityMismatches(blocking, geo, many, full, nullptr, &transposed), 0)
        << "map " << map;
    EXPECT_TRUE(transposed) << "map " << map;
    int invented = 0;
    visibilityMismatches(blocking, geo, many, DirectionOptions{}, &invented);
    EXPECT_EQ(invented, 0) << "map " << map;
  }
}

struct Scene {
  Grid<std::uint8_t> blocking;
  GridGeometry geo;
  std::vector<Vec2> src;
  GeodesicField field;
  DirectionField dir;
};

void compute(Scene& s, DistanceMode mode) {
  GeodesicScratch gs;
  DirectionScratch ds;
  computeGeodesicField(invert(s.blocking), s.geo, s.src, mode, s.field, gs);
  computeDirectionField(s.blocking, s.geo, s.src, s.field, s.dir, ds);
}

TEST(DirectionField, StarTransformProperties) {
  std::mt19937 rng(21);
  for (DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    for (int map = 0; map < 8; ++map) {
      Scene s;
      s.blocking = test::randomMask(30, 20, 0.15, 40u + map);
      s.geo = GridGeometry{30, 20, 0.1, {0.0, 0.0}};
      for (int i = 0; i < 1 + map % 3; ++i)
        s.src.push_back(s.geo.resolution * randomFreePoint(s.blocking, rng, 0));
      compute(s, mode);
      for (int q : s.field.order) {
        const Vec2 p = s.src[s.field.owner[q]];
        const Vec2 e = firstSegmentDirection(s.geo, p, s.dir, q);
        EXPECT_NEAR(norm(e), 1.0, 1e-12);
        const Vec2 t = starTransform(s.geo, p, s.field, s.dir, q);
        const double dg = s.field.distance[q];
        if (s.dir.visible[q]) {
          EXPECT_EQ(s.dir.first_corner[q], q);
          EXPECT_LE(distance(t, s.geo.cellCentre(q)), 1e-12);
        }
        // Visible cells keep their centre; d_g may exceed |centre - p| there (Octile always,
        // AnyAngle when the Theta*-style search missed the direct segment).
        if (s.dir.first_corner[q] != q) {
          EXPECT_NEAR(distance(t, p), dg, 1e-6) << "mode " << int(mode);
        }
        // The first corner is visible from p and no farther than q along the path.
        const int c = s.dir.first_corner[q];
        EXPECT_TRUE(s.dir.visible[c] || s.field.parent(c) < 0);
        EXPECT_LE(s.field.distance[c], dg);
      }
    }
  }
}

TEST(DirectionField, FirstCornersFollowTheSettleOrderRecursionAndBuffersAreReusable) {
  std::mt19937 rng(31);
  DirectionField reused;
  DirectionScratch reused_scratch;
  for (DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    // Maps 10-14 have more than 2^16 cells. Where the sweep examined under three quarters of the
    // reached cells, at least a quarter are hidden and the settle order resolves them (10, 13:
    // nearly all hidden; 14: about half). Otherwise one sequential pass resolves the visible ones
    // and finds none hidden (11) or a few, reached by their parent chains (12). The hidden shares
    // are checked below.
    bool none_hidden = false, few_hidden = false, half_hidden = false, most_hidden = false;
    for (int map = 0; map < 15; ++map) {
      Scene s;
      const bool large = map >= 10;
      const int w = large ? 300 : 20 + 3 * map, h = large ? 240 : 35 - 2 * map;
      if (map == 11 || map == 12 || map == 14) {
        s.blocking = Grid<std::uint8_t>(w, h, 0);
        if (map == 12)
          for (int y = 90; y < 150; ++y) s.blocking.at(200, y) = s.blocking.at(201, y) = 1;
        if (map == 14)  // a wall with a gap at the top, right of the source
          for (int y = 0; y < 200; ++y) s.blocking.at(150, y) = s.blocking.at(151, y) = 1;
      } else {
        s.blocking = test::randomMask(w, h, map == 13 ? 0.3 : 0.2, 60u + map);
      }
      s.geo = GridGeometry{w, h, 0.1, {0.0, 0.0}};
      const int sources = large ? (map == 13 ? 3 : 1) : 1 + map % 4;
      for (int i = 0; i < sources; ++i)
        s.src.push_back(large && map != 13 && map != 10
                            ? Vec2{5.03, 12.01}
                            : s.geo.resolution * randomFreePoint(s.blocking, rng, i % 4));
      compute(s, mode);
      // Reference: parents come before children in `order`.
      std::vector<int> ref(static_cast<std::size_t>(w * h), -1);
      std::size_t hidden = 0;
      for (int q : s.field.order) {
        const int par = s.field.parent(q);
        ref[q] = (s.dir.visible[q] || par < 0) ? q : ref[par];
        hidden += !s.dir.visible[q] && par >= 0;
      }
      for (int i = 0; i < w * h; ++i) ASSERT_EQ(s.dir.first_corner[i], ref[i]) << "map " << map;
      if (large) {
        const double share = static_cast<double>(hidden) / static_cast<double>(s.field.order.size());
        std::printf("mode %d map %d: %zu of %zu reached cells hidden (%.3f)\n", int(mode), map,
                    hidden, s.field.order.size(), share);
        none_hidden |= hidden == 0;
        few_hidden |= hidden > 0 && share < 0.2;
        half_hidden |= share > 0.3 && share < 0.7;
        most_hidden |= share > 0.95;
      }
      computeDirectionField(s.blocking, s.geo, s.src, s.field, reused, reused_scratch);
      EXPECT_EQ(reused.first_corner, s.dir.first_corner);
      EXPECT_EQ(reused.visible, s.dir.visible);
    }
    EXPECT_TRUE(none_hidden && few_hidden && half_hidden && most_hidden)
        << "a resolution path went untested";
  }
}

// One cell's first corner by its parent chain equals the direction field's, for every reached
// cell of single-source fields: generic points, cell centres, grid vertices and grid lines, on
// random maps from open to dense, both distance modes.
TEST(DirectionField, OneCellsFirstCornerEqualsTheFieldsForASingleSource) {
  std::mt19937 rng(47);
  for (DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    std::size_t hidden = 0;
    for (int map = 0; map < 24; ++map) {
      Scene s;
      const int w = 25 + map, h = 40 - map;
      s.blocking = test::randomMask(w, h, 0.02 * (map % 12), 500u + map);
      s.geo = GridGeometry{w, h, 0.1, {1.0, -2.0}};
      s.src.push_back(s.geo.origin + s.geo.resolution * randomFreePoint(s.blocking, rng, map % 4));
      compute(s, mode);
      for (int q = 0; q < w * h; ++q) {
        ASSERT_EQ(firstCornerOf(s.blocking, s.geo, s.src[0], s.field, q), s.dir.first_corner[q])
            << "mode " << int(mode) << " map " << map << " cell " << q;
        hidden += s.dir.first_corner[q] >= 0 && s.dir.first_corner[q] != q;
      }
    }
    EXPECT_GT(hidden, 500u) << "the parent chains went untested";
  }
}

TEST(DirectionField, HiddenCellsPointAtTheCornerOfAnLShapedCorridor) {
  // 60x60 at 0.1 m with the top-right quadrant blocked: the reflex vertex is (3, 3) m.
  Scene s;
  s.blocking = Grid<std::uint8_t>(60, 60, 0);
  for (int y = 30; y < 60; ++y)
    for (int x = 30; x < 60; ++x) s.blocking.at(x, y) = 1;
  s.geo = GridGeometry{60, 60, 0.1, {0.0, 0.0}};
  s.src = {{5.013, 1.207}};
  const Vec2 corner{3.0, 3.0};
  for (DistanceMode mode : {DistanceMode::Octile, DistanceMode::AnyAngle}) {
    compute(s, mode);
    const Vec2 p = s.src[0];
    const double tol = 1.5 * s.geo.resolution / distance(corner, p);
    double worst = 0.0;
    int hidden = 0;
    for (int q : s.field.order) {
      if (s.dir.visible[q]) continue;
      ++hidden;
      const Vec2 e = firstSegmentDirection(s.geo, p, s.dir, q);
      const double err = std::abs(wrapAngle(angleOf(e) - angleOf(corner - p)));
      worst = std::max(worst, err);
    }
    std::printf("mode %d: %d hidden cells, worst angle to corner %.4f rad (tol %.4f)\n", int(mode),
                hidden, worst, tol);
    EXPECT_GT(hidden, 300);
    EXPECT_LE(worst, tol);
  }
}

TEST(DirectionField, SourceOnAGridLineNextToAnObstacleSeesNothing) {
  Scene s;
  s.blocking = test::drawMask({"....", "....", ".#.."});
  s.geo = GridGeometry{4, 3, 1.0, {0.0, 0.0}};
  s.src = {{1.5, 1.0}};  // on the top edge of the obstacle
  compute(s, DistanceMode::Octile);
  for (int q : s.field.order) {
    EXPECT_EQ(s.dir.visible[q], 0);
    EXPECT_FALSE(segmentClear(s.blocking, s.geo, s.src[0], s.geo.cellCentre(q)));
  }
  // Seeds still have themselves as first corner, everything else inherits one.
  for (int q : s.field.order) EXPECT_GE(s.dir.first_corner[q], 0);
}

}  // namespace
}  // namespace dc
