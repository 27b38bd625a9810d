#include "discoverage/render/map_picture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "discoverage/render/colours.hpp"
#include "image_checks.hpp"
#include "test_maps.hpp"

namespace dc::render {
namespace {

// A 6 x 4 belief drawn top row first: '#' known obstacle, '.' known free, '?' unknown.
BeliefMap drawBelief(const std::vector<std::string_view>& rows) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  BeliefMap b(GridGeometry{w, h, 0.5, {-1.0, 2.0}});
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char c = rows[r][x];
      if (c == '#') b.observe(b.knowledge().index(x, h - 1 - r), Knowledge::Obstacle);
      if (c == '.') b.observe(b.knowledge().index(x, h - 1 - r), Knowledge::Free);
    }
  return b;
}

const std::vector<std::string_view> kRows = {
    "######",  // top row (y = 3): obstacles
    "#....?",  // (4, 2) is a frontier: next to the unknown (5, 2)
    "#....?",
    "#.???#",  // bottom row (y = 0)
};

std::uint32_t pixelOfCell(const Raster& r, const MapLayout& l, int height_cells, int x, int y) {
  const int px = l.map_left + x * l.cell_px + l.cell_px / 2;
  const int py = l.map_top + (height_cells - 1 - y) * l.cell_px + l.cell_px / 2;
  return r.at(px, py);
}

TEST(MapPicture, LayoutClampsTheCellSize) {
  const MapStyle style;
  EXPECT_EQ(mapLayout(GridGeometry{6, 4, 0.5, {}}, style).cell_px, style.max_cell_px);
  EXPECT_EQ(mapLayout(GridGeometry{200, 100, 0.1, {}}, style).cell_px, 8);      // 1600 / 200
  EXPECT_EQ(mapLayout(GridGeometry{2000, 100, 0.1, {}}, style).cell_px, 4);     // never below 4 px
  const MapLayout l = mapLayout(GridGeometry{200, 100, 0.1, {}}, style);
  EXPECT_EQ(l.map_width, 1600);
  EXPECT_EQ(l.map_height, 800);
  EXPECT_GT(l.width, l.map_width);
  EXPECT_GT(l.height, l.map_height);
}

TEST(MapPicture, PngPixelsHaveThePaperColoursWithYUp) {
  const BeliefMap belief = drawBelief(kRows);
  ASSERT_TRUE(belief.isFrontier(belief.knowledge().index(4, 2)));
  MapScene scene;
  scene.belief = &belief;
  const EncodedImage png = renderMap(scene, ImageFormat::Png);
  ASSERT_TRUE(test::isPng(png.bytes));
  const MapLayout l = mapLayout(belief.geometry());
  EXPECT_EQ(test::pngSize(png.bytes), std::make_pair(l.width, l.height));
  EXPECT_EQ(png.width, l.width);
  const Raster r = test::decodePng(png.bytes);
  ASSERT_EQ(r.width, l.width);
  EXPECT_EQ(pixelOfCell(r, l, 4, 4, 2), colours::kFrontier);
  EXPECT_EQ(pixelOfCell(r, l, 4, 0, 0), colours::kObstacle);
  EXPECT_EQ(pixelOfCell(r, l, 4, 3, 0), colours::kUnknown);
  EXPECT_FALSE(belief.isFrontier(belief.knowledge().index(2, 2)));
  EXPECT_EQ(pixelOfCell(r, l, 4, 2, 2), colours::kFree);  // interior free, not a frontier
  EXPECT_FALSE(belief.isFrontier(belief.knowledge().index(1, 2)));
  EXPECT_EQ(pixelOfCell(r, l, 4, 1, 2), colours::kFree);
  // y up: the top grid row (all obstacles) is the top row of cells in the picture, the bottom
  // row's unknown cells the bottom.
  EXPECT_EQ(r.at(l.map_left + 3 * l.cell_px + 2, l.map_top + 2), colours::kObstacle);
  EXPECT_EQ(r.at(l.map_left + 3 * l.cell_px + 2, l.map_top + l.map_height - 3), colours::kUnknown);
  // The raster path draws the same pixels.
  EXPECT_EQ(renderMapRaster(scene).argb.size(), r.argb.size());
  const Raster raw = renderMapRaster(scene);
  for (std::size_t i = 0; i < r.argb.size(); i += 97) EXPECT_EQ(raw.argb[i] & 0xFFFFFF, r.argb[i]);
}

TEST(MapPicture, VoidPartitionAndRobots) {
  const BeliefMap belief = drawBelief(kRows);
  Grid<Truth> truth(6, 4, Truth::Free);
  truth.at(5, 0) = Truth::Void;
  Grid<std::int16_t> owner(6, 4, -1);
  owner.at(1, 2) = 1;
  // Robot 0 at the lower-left corner of cell (2, 2), robot 1 far right.
  const std::vector<RobotState> traj = {{{0.0, 3.0}, 0.0, 0.0, RobotMode::Explore},
                                        {{1.75, 2.75}, 0.0, 0.0, RobotMode::Explore}};
  MapScene scene;
  scene.belief = &belief;
  scene.truth = &truth;
  scene.owner = &owner;
  scene.trajectory = traj;
  scene.robot_count = 2;
  scene.sensor_range = 0.0;
  const MapLayout l = mapLayout(belief.geometry());
  const Raster r = test::decodePng(renderMap(scene, ImageFormat::Png).bytes);
  EXPECT_EQ(pixelOfCell(r, l, 4, 5, 0), colours::kVoid);
  EXPECT_EQ(pixelOfCell(r, l, 4, 1, 2), toHex(mix(hexColour(colours::kFree), robotColour(1), 0.22)));
  // The robot body (robot 0's colour) sits at the lower-left corner of cell (2, 2).
  const int px = l.map_left + 2 * l.cell_px - 3, py = l.map_top + 2 * l.cell_px + 3;
  EXPECT_EQ(r.at(px, py), toHex(robotColour(0)));
}

// Rows of the strip below the map holding near-black pixels (text, scale bar, swatch outlines).
int darkRowsBelowTheMap(const Raster& r, const MapLayout& l) {
  int rows = 0;
  for (int y = l.map_top + l.map_height + static_cast<int>(std::ceil(l.scale)) + 1; y < r.height; ++y) {
    bool dark = false;
    for (int x = 0; x < r.width && !dark; ++x) dark = (r.at(x, y) & 0xFFFFFF) == colours::kInk;
    rows += dark;
  }
  return rows;
}

int pixelsBelowTheMap(const Raster& r, const MapLayout& l, std::uint32_t colour) {
  int n = 0;
  for (int y = l.map_top + l.map_height + static_cast<int>(std::ceil(l.scale)) + 1; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) n += (r.at(x, y) & 0xFFFFFF) == colour;
  return n;
}

TEST(MapPicture, LegendAndScaleBarGrowWithThePicture) {
  const BeliefMap small(GridGeometry{50, 30, 0.1, {}});
  const BeliefMap large(GridGeometry{500, 850, 0.05, {}});  // 4 px cells: 2000 x 3400 px of map
  MapStyle style;
  style.max_image_px = 800;
  MapScene s;
  s.belief = &small;
  const MapLayout ls = mapLayout(s, style);
  EXPECT_EQ(ls.scale, 1.0);
  const Raster rs = renderMapRaster(s, style);

  // Eight robots on the narrow, tall map: their legend does not fit next to the scale bar.
  std::vector<RobotState> robots;
  for (int k = 0; k < 8; ++k) robots.push_back({{2.0 + 2.0 * k, 20.0}, 0.0, 0.0, RobotMode::Explore});
  MapScene l;
  l.belief = &large;
  l.trajectory = robots;
  l.robot_count = 8;
  style.max_image_px = 1600;
  const MapLayout ll = mapLayout(l, style);
  EXPECT_EQ(ll.cell_px, 4);
  EXPECT_DOUBLE_EQ(ll.scale, 3.4);
  const Raster rl = renderMapRaster(l, style);
  ASSERT_EQ(rl.height, ll.height);
  EXPECT_GT(ll.height, mapLayout(large.geometry(), style).height);  // legend rows of its own

  // The strip's text and lines take the same share of both pictures' longer sides.
  const int dark_small = darkRowsBelowTheMap(rs, ls), dark_large = darkRowsBelowTheMap(rl, ll);
  EXPECT_GT(dark_small, 8);
  EXPECT_GE(dark_large, 3 * dark_small) << dark_small << " vs " << dark_large;
  EXPECT_GE(dark_large / static_cast<double>(ll.height), 0.01);
  // Every legend entry is there: the cell colours and all eight robots.
  EXPECT_GT(pixelsBelowTheMap(rl, ll, colours::kFrontier), 100);
  for (int k = 0; k < 8; ++k)
    EXPECT_GT(pixelsBelowTheMap(rl, ll, toHex(robotColour(k))), 100) << "robot " << k + 1;
  // A margin that grows too, and the cells still where the layout says.
  EXPECT_EQ(ll.map_left, 41);
  EXPECT_EQ(rl.at(ll.map_left + 2, ll.map_top + 2) & 0xFFFFFF, colours::kUnknown);
}

TEST(MapPicture, VectorFormatsHaveTheRequestedSize) {
  const BeliefMap belief = drawBelief(kRows);
  MapScene scene;
  scene.belief = &belief;
  const MapLayout l = mapLayout(belief.geometry());
  const EncodedImage svg = renderMap(scene, ImageFormat::Svg);
  const std::string s = test::text(svg.bytes);
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("<svg"), std::string::npos);
  EXPECT_NE(s.find("width=\"" + std::to_string(l.width) + "px\""), std::string::npos) << s.substr(0, 300);
  EXPECT_NE(s.find("height=\"" + std::to_string(l.height) + "px\""), std::string::npos);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
  const EncodedImage pdf = renderMap(scene, ImageFormat::Pdf);
  const std::string p = test::text(pdf.bytes);
  EXPECT_EQ(p.rfind("%PDF", 0), 0u);
  EXPECT_NE(p.find("%%EOF"), std::string::npos);
  EXPECT_NE(p.find("/MediaBox [ 0 0 " + std::to_string(l.width) + " " + std::to_string(l.height) + " ]"),
            std::string::npos);
}

}  // namespace
}  // namespace dc::render
