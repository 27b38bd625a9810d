#pragma once
// Pictures of a team's belief map: cells in the paper's colours (see colours.hpp), an optional
// geodesic Voronoi partition tint per robot, robot trajectories in per-robot colours, the robots
// with heading and sensing disk, and a scale bar in metres.
//
// The world frame is kept: x to the right and y UP, so row 0 of the grid (the bottom row) is the
// bottom row of cells in the picture. Every cell is a square of `cell_px` pixels; the map sits
// inside a margin, with the scale bar in a strip below it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/render/image.hpp"
#include "discoverage/sim/motion.hpp"

namespace dc::render {

/// A communication link between robots `a` and `b` (indices < MapScene::robot_count, a != b),
/// drawn as a segment in colours::kLink between their current poses.
struct RobotLink {
  int a = 0;
  int b = 0;
  friend bool operator==(const RobotLink&, const RobotLink&) = default;
};

/// Where robot `robot` was when the robot whose view is drawn last heard of it: a hollow ring in
/// robot's colour, labelled with the age.
struct HeardMark {
  int robot = 0;           ///< whose pose (its colour), < MapScene::robot_count
  Vec2 position;           ///< [m]
  int age = 0;             ///< [iterations] since the beacon was sent, >= 0
  bool forgotten = false;  ///< too old to be used in the partition: the ring is dashed
  friend bool operator==(const HeardMark&, const HeardMark&) = default;
};

/// What to draw. All pointers/spans stay owned by the caller; only `belief` is required.
struct MapScene {
  const BeliefMap* belief = nullptr;
  /// Optional ground truth on the same grid: its Void cells are drawn in colours::kVoid
  /// (whether sensed or not), the rest follows the belief.
  const Grid<Truth>* truth = nullptr;
  /// Optional geodesic Voronoi owner per cell (GeodesicField::owner; -1 = none): known free cells
  /// owned by robot i are tinted with robot i's colour (only when robot_count >= 2: with one robot
  /// the partition is trivial and free space stays white).
  const Grid<std::int16_t>* owner = nullptr;
  /// Robot states over time in Simulation::trajectory() layout: robot r at iteration k is
  /// trajectory[k * robot_count + r]. The last iteration gives the robots' current poses; earlier
  /// ones the trajectories. May be empty (no robots drawn).
  std::span<const RobotState> trajectory;
  int robot_count = 0;
  double sensor_range = 0.0;  ///< sensing disk radius [m]; 0 = no disk
  double robot_radius = 0.0;  ///< body radius [m]; drawn at least MapStyle::min_robot_px and 0.35 cells
  /// Communication links at the drawn iteration (limited communication); needs the trajectory.
  std::span<const RobotLink> links;
  /// Last heard positions of the others as one robot knows them (limited communication); drawn
  /// with the robots, so it needs the trajectory too.
  std::span<const HeardMark> heard;
};

/// How to draw it.
struct MapStyle {
  int min_cell_px = 4;       ///< smallest cell edge [px] (wins over max_image_px), >= 1
  int max_cell_px = 24;      ///< largest cell edge [px], >= min_cell_px
  int max_image_px = 1600;   ///< the map area's longer side is at most this [px] (unless min_cell_px forces more)
  bool partition = true;     ///< tint by `owner` when given
  bool trajectories = true;  ///< draw the trajectories
  bool sensing_disks = true; ///< draw the sensing disks
  bool links = true;         ///< draw MapScene::links
  bool heard = true;         ///< draw MapScene::heard
  bool scale_bar = true;     ///< draw the scale bar strip below the map
  double min_robot_px = 6.0; ///< smallest drawn robot body radius [px]
  /// Optional title in a strip above the map (one line, bold; cut with "..." when wider than the
  /// picture). Empty = no strip.
  std::string title{};
  /// With robot_count >= 2, the scale bar strip also names the robots ("robot 1", ...) next to
  /// their colours, so that captions can refer to them.
  bool robot_legend = true;
};

/// Where things go: the picture is `width` x `height` px; cell (x, y) covers the pixels
/// [map_left + x·cell_px, map_left + (x+1)·cell_px) × [map_top + (H-1-y)·cell_px, map_top + (H-y)·cell_px)
/// for a grid of H rows.
struct MapLayout {
  int cell_px = 0;
  int map_left = 0;
  int map_top = 0;
  int map_width = 0;   ///< [px]
  int map_height = 0;  ///< [px]
  int width = 0;       ///< whole picture [px]
  int height = 0;      ///< whole picture [px]
  /// Size of the text, margins, lines and robots relative to a picture whose map area is at most
  /// 1000 px on its longer side: max(1, longer map side [px] / 1000). A 4048 x 6748 px picture
  /// (1000 x 1700 cells at 4 px) draws them 6.7 times as large, so that its legend stays readable
  /// when the picture is shown whole.
  double scale = 1.0;
};

/// The layout renderMap uses for this scene. cell_px = clamp(max_image_px / longer side in cells,
/// min_cell_px, max_cell_px). The strip below the map holds the scale bar and, right-aligned after
/// it, the legend (robots, then cell colours, then "link" and "last heard (age)" when those
/// layers are drawn and not empty); when the legend does not fit there it wraps onto
/// rows of its own at the map's width, which makes the picture taller. Contract: as renderMap.
MapLayout mapLayout(const MapScene& scene, const MapStyle& style = {});
/// The layout of a scene of this geometry without robots or Void cells (the cells are where
/// they are in every scene of this geometry; only the strip's height depends on the scene).
/// Contract: geometry has at least one cell.
MapLayout mapLayout(const GridGeometry& geometry, const MapStyle& style = {});

/// Renders the scene to PNG, SVG or PDF bytes of mapLayout(...) size. Contract (asserted):
/// scene.belief non-null; truth/owner, when given, have the belief's size; trajectory.size() is a
/// multiple of robot_count.
EncodedImage renderMap(const MapScene& scene, ImageFormat format, const MapStyle& style = {});

/// Same picture as an in-memory raster (for animations).
Raster renderMapRaster(const MapScene& scene, const MapStyle& style = {});

/// What renderMapRaster(scene, style, cache) keeps between pictures of one map: the colour of
/// every cell and the pixels of the cell layer as last drawn. Start empty; reuse for the pictures
/// of one run (a different layout starts it again).
struct MapCellCache {
  MapLayout layout;
  std::vector<std::uint32_t> colour;  ///< 0xRRGGBB per cell
  std::vector<std::uint32_t> pixels;  ///< background and cells, 0xFFRRGGBB, layout.width x height
};

/// The same pixels as renderMapRaster(scene, style), drawing again only the cells whose colour
/// changed since the picture `cache` holds (belief, Void, frontier or partition tint): a frame of
/// a large map costs one pass over its cells plus the robots, instead of drawing every cell.
Raster renderMapRaster(const MapScene& scene, const MapStyle& style, MapCellCache& cache);

}  // namespace dc::render
