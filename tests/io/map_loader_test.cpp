#include "discoverage/io/map_loader.hpp"

#include <gtest/gtest.h>

#include <queue>

#include "discoverage/io/map_writer.hpp"
#include "io_test_util.hpp"
#include "test_maps.hpp"

namespace dc::io {
namespace {

// Number of 4-connected components of free cells (4-connectivity gives the same components as
// the project's 8-neighbourhood without corner cutting).
int freeComponents(const TruthMap& m) {
  Grid<int> label(m.cells.width(), m.cells.height(), -1);
  int count = 0;
  std::queue<Cell> queue;
  for (int i = 0; i < m.cells.size(); ++i) {
    if (m.cells[i] != Truth::Free || label[i] >= 0) continue;
    label[i] = count;
    queue.push(m.cells.cellOf(i));
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop();
      for (Cell n : {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
        if (!m.cells.contains(n) || m.cells.at(n) != Truth::Free || label.at(n) >= 0) continue;
        label.at(n) = count;
        queue.push(n);
      }
    }
    ++count;
  }
  return count;
}

TEST(MapLoader, PicksFormatByExtension) {
  test::ScratchDir dir;
  TruthMap m = test::drawTruth({"##~", "#.#"}, 0.2);
  m.geometry.origin = {5.0, -5.0};
  saveRosMap(m, dir / "a.yaml");
  saveTextMap(m, dir / "b.TXT");
  std::filesystem::copy_file(dir / "a.yaml", dir / "c.yml");
  for (const char* f : {"a.yaml", "b.TXT", "c.yml"}) {
    const TruthMap back = loadMap(dir / f);
    EXPECT_EQ(back.geometry, m.geometry) << f;
    EXPECT_EQ(back.cells, m.cells) << f;
  }
  test::expectInputError([&] { loadMap(dir / "a.pgm"); },
                         {(dir / "a.pgm").string(), "unsupported map file extension '.pgm'"});
}

TEST(BundledOfficeMap, LoadsWithOneConnectedFreeSpace) {
  const TruthMap m = loadMap(test::bundledMaps() / "office.txt");
  EXPECT_EQ(m.geometry, (GridGeometry{200, 100, 0.1, {0.0, 0.0}}));
  EXPECT_DOUBLE_EQ(m.geometry.widthMetres(), 20.0);
  EXPECT_DOUBLE_EQ(m.geometry.heightMetres(), 10.0);
  EXPECT_EQ(freeComponents(m), 1);
  // Closed outer wall frame.
  for (int x = 0; x < 200; ++x) {
    EXPECT_EQ(m.cells.at(x, 0), Truth::Obstacle);
    EXPECT_EQ(m.cells.at(x, 99), Truth::Obstacle);
  }
  for (int y = 0; y < 100; ++y) {
    EXPECT_EQ(m.cells.at(0, y), Truth::Obstacle);
    EXPECT_EQ(m.cells.at(199, y), Truth::Obstacle);
  }
  // Mostly free inside, not a trivial box.
  EXPECT_GT(m.freeCellCount(), 200 * 100 / 2);
  EXPECT_LT(m.freeCellCount(), 200 * 100 * 95 / 100);
}

}  // namespace
}  // namespace dc::io
