// Map titles, robot legend, shared optimum lines and the scenes of a simulation.

#include <gtest/gtest.h>

#include "discoverage/explore/registry.hpp"
#include "discoverage/render/figures.hpp"
#include "discoverage/render/map_picture.hpp"
#include "discoverage/render/scenes.hpp"
#include "discoverage/sim/replay.hpp"
#include "image_checks.hpp"
#include "test_maps.hpp"

namespace dc::render {
namespace {

TruthMap room() {
  return test::drawTruth(
      {
          "############",
          "#..........#",
          "#....##....#",
          "#..........#",
          "############",
      },
      0.1);
}

Simulation twoRobots(const TruthMap& truth, int steps) {
  SimConfig c;
  c.sensor_range = 0.3;
  Simulation sim(truth, c, {{0.15, 0.15}, {1.05, 0.35}}, makeStrategy("discoverage", {}).value());
  for (int k = 0; k < steps && sim.step(); ++k) {
  }
  return sim;
}

TEST(MapTitle, AddsAStripAboveTheMapAndKeepsTheCellsWhereTheLayoutSays) {
  const TruthMap truth = room();
  const Simulation sim = twoRobots(truth, 3);
  MapStyle plain;
  MapStyle titled;
  titled.title =
      "Fig. 5b: a title long enough to be cut at the right edge of this small picture, surely";
  const MapLayout a = mapLayout(truth.geometry, plain);
  const MapLayout b = mapLayout(truth.geometry, titled);
  EXPECT_EQ(b.height, a.height + (b.map_top - a.map_top));
  EXPECT_GT(b.map_top, a.map_top);
  const EncodedImage png = renderMap(simulationScene(sim), ImageFormat::Png, titled);
  ASSERT_TRUE(test::isPng(png.bytes));
  EXPECT_EQ(test::pngSize(png.bytes), std::make_pair(b.width, b.height));
  const Raster r = test::decodePng(png.bytes);
  // Below the strip the picture is the untitled one, shifted down by the strip.
  const Raster plain_r =
      test::decodePng(renderMap(simulationScene(sim), ImageFormat::Png, plain).bytes);
  const int dy = b.map_top - a.map_top;
  for (int y = a.map_top - 1; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) ASSERT_EQ(r.at(x, y + dy), plain_r.at(x, y)) << x << "," << y;
  // Ink in the title strip (text), none at its far right where the cut title ends early enough.
  int ink = 0;
  for (int y = 0; y < b.map_top; ++y)
    for (int x = 0; x < b.width; ++x) ink += r.at(x, y) != colours::kBackground;
  EXPECT_GT(ink, 50);
  for (int y = 0; y < b.map_top; ++y) EXPECT_EQ(r.at(b.width - 2, y), colours::kBackground);
  EXPECT_EQ(png.bytes, renderMap(simulationScene(sim), ImageFormat::Png, titled).bytes);
}

TEST(MapLegend, NamesTheRobotsInTheirColoursWithTwoOrMore) {
  // Wide enough for the whole legend (it is left out when it does not fit).
  const TruthMap truth = test::drawTruth(
      {
          "##############################",
          "#............................#",
          "#....##......................#",
          "#............................#",
          "##############################",
      },
      0.1);
  const Simulation sim = twoRobots(truth, 2);
  MapStyle style;
  style.max_cell_px = 40;
  const MapLayout l = mapLayout(truth.geometry, style);
  auto countColour = [&](const Raster& r, std::uint32_t c) {
    int n = 0;
    for (int y = l.map_top + l.map_height + 2; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x) n += r.at(x, y) == c;
    return n;
  };
  const std::uint32_t red = toHex(robotColour(1));
  const Raster with =
      test::decodePng(renderMap(simulationScene(sim), ImageFormat::Png, style).bytes);
  EXPECT_GT(countColour(with, red), 20);
  style.robot_legend = false;
  const Raster without =
      test::decodePng(renderMap(simulationScene(sim), ImageFormat::Png, style).bytes);
  EXPECT_EQ(countColour(without, red), 0);
}

TEST(ProgressPlot, RunsFromTheSameStartShareOneOptimumLineAsLongAsTheLongest) {
  std::vector<IterationMetrics> a(5), b(8), c(4);
  for (int k = 0; k < 8; ++k) {
    if (k < 5) a[k] = {k, 1.0 * k, 0.1, 2.0 * k, 0, 0, 0.0};
    b[k] = {k, 0.5 * k, 0.1, 2.0 * k, 0, 0, 0.0};
    if (k < 4) c[k] = {k, 0.5 * k, 0.1, 3.0 * k, 0, 0, 0.0};
  }
  const ProgressRun runs[] = {{"a", a}, {"b", b}, {"c", c}};
  const LinePlot p = progressPlot(runs);
  ASSERT_EQ(p.series.size(), 5u);  // two optimum lines (a/b, c) and three runs
  EXPECT_EQ(p.series[0].name, "theoretical optimum");
  EXPECT_EQ(p.series[0].points.size(), 8u);
  EXPECT_EQ(p.series[1].name, "optimum (c)");
  EXPECT_EQ(p.series[2].name, "a");
}

TEST(Scenes, ReplayedSceneDrawsTheRunAsItWasAtThatIteration) {
  const TruthMap truth = room();
  Simulation sim = twoRobots(truth, 6);
  const ReplayedState state = replayState(sim.truth(), sim.config(), sim.trajectory(), 2, 2);
  const MapScene scene = replayedScene(state, sim);
  EXPECT_EQ(scene.trajectory.size(), 6u);
  EXPECT_EQ(scene.robot_count, 2);
  EXPECT_EQ(scene.owner, &state.field.owner);
  EXPECT_EQ(simulationScene(sim).trajectory.size(), sim.trajectory().size());
  const EncodedImage png = renderMap(scene, ImageFormat::Png);
  EXPECT_TRUE(test::isPng(png.bytes));
}

TEST(MapCellCache, RedrawsOnlyChangedCellsToTheSamePixels) {
  // A map with rooms to explore, two robots and the partition tint: each step changes the
  // belief, the frontiers and the owners of some cells, and moves the robots.
  const TruthMap truth = test::drawTruth(
      {
          "##################",
          "#.......#........#",
          "#.......#...##...#",
          "#................#",
          "#....#######.....#",
          "#................#",
          "##################",
      },
      0.1);
  Simulation sim = twoRobots(truth, 0);
  MapCellCache cache;
  MapStyle style;
  for (int k = 0; k < 25; ++k) {
    if (k == 12) style.partition = false;  // every tinted cell changes colour at once
    const MapScene scene = simulationScene(sim);
    const Raster fresh = renderMapRaster(scene, style);
    const Raster cached = renderMapRaster(scene, style, cache);
    ASSERT_EQ(cached.width, fresh.width);
    ASSERT_EQ(cached.height, fresh.height);
    ASSERT_EQ(cached.argb, fresh.argb) << "iteration " << sim.iteration();
    if (!sim.step()) break;
  }
  EXPECT_GT(sim.iteration(), 10);
  // Another layout (a larger style) starts the cache again.
  style.max_cell_px = 12;
  const MapScene scene = simulationScene(sim);
  EXPECT_EQ(renderMapRaster(scene, style, cache).argb, renderMapRaster(scene, style).argb);
}

}  // namespace
}  // namespace dc::render
