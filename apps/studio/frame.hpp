#pragma once
// One picture of the document: the render layer's map picture (the same cells, partition tint,
// trajectories, robots and sensing disks as `discoverage render`) as a QImage, with the studio's
// overlays drawn on top in the render layer's colours. No widgets: the map view shows it, the
// headless screenshot and the tests look at it.

#include <QByteArray>
#include <QColor>
#include <QImage>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "discoverage/render/colours.hpp"
#include "discoverage/render/map_picture.hpp"
#include "document.hpp"

namespace dc::studio {

/// The layers, each a toggle. Number key k+1 toggles layer k (k < 9), key 0 layer 9.
enum class Layer : std::uint8_t {
  Truth,          ///< draw the ground truth instead of the team's belief
  Frontiers,      ///< each robot's reachable frontier cells marked in its colour
  Partition,      ///< geodesic Voronoi partition tinted per robot
  Disks,          ///< sensing disks
  Trajectories,   ///< trajectories so far
  Headings,       ///< decided heading and intermediate goal point of every robot
  Distance,       ///< selected robot: geodesic distance over its Voronoi cell (heat map)
  StarTransform,  ///< selected robot: T_p(q) of its frontier cells with the segments from q
  Directions,     ///< selected robot: first-segment directions e(p, q), decimated arrows
  OwnMap,         ///< limited communication: the selected robot's own map instead of the union
  Links,          ///< limited communication: the links in range now
  Heard,          ///< limited communication: where the selected robot last heard the others
};
inline constexpr int kLayerCount = 12;

/// Short name of a layer ("truth", "frontiers", "partition", "disks", "trajectories", "headings",
/// "distance", "star", "directions", "own-map", "links", "heard"): the --layers names of the
/// headless mode.
std::string_view layerName(Layer layer);
/// Display name for menus.
std::string_view layerTitle(Layer layer);
std::optional<Layer> parseLayer(std::string_view name);

struct LayerSet {
  /// Default: frontiers, partition, disks, trajectories, headings, links and last heard positions
  /// on (the last two draw nothing without limited communication).
  std::array<bool, kLayerCount> on{false, true, true, true, true, true, false, false, false,
                                   false, true, true};
  bool operator[](Layer l) const { return on[static_cast<std::size_t>(l)]; }
  void set(Layer l, bool value) { on[static_cast<std::size_t>(l)] = value; }
};

/// A rendered picture and where the map lies in it.
struct Frame {
  QImage image;              ///< RGB32
  render::MapLayout layout;  ///< pixel layout of the map inside `image`
  GridGeometry geometry;     ///< the map's geometry
  /// Pixel position of world point p [m] (fractional).
  QPointF toPixel(Vec2 p) const;
  /// World position [m] of pixel position `px`.
  Vec2 toWorld(QPointF px) const;
};

/// Renders the document's current state. `selected_robot` (or -1) picks the robot of the
/// Distance, StarTransform, Directions, OwnMap and Heard layers. With the OwnMap layer (limited
/// communication and a selected robot) the map is that robot's own and the partition tint is
/// left out, as `discoverage render --own-map` draws it. The map area's longer side is at most
/// `max_image_px` [px]. With a simulation and `exact`, the partition, the frontiers and the
/// selected-robot layers use the complete fields of the current positions
/// (Simulation::currentView), as `discoverage render` does; without `exact` (while playing), the
/// partition and the frontiers are the last step's (Simulation::field, frontierPartition), as
/// `discoverage run --render` draws them, which costs no search. Without a simulation (a rejected
/// configuration) the map and the starts are drawn.
/// With `cells`, the map picture's cells are drawn again only where their colour changed since
/// the last frame drawn with it (render::MapCellCache): what the window does for every frame.
Frame renderFrame(Document& document, const LayerSet& layers, int selected_robot,
                  int max_image_px = 1600, bool exact = true, render::MapCellCache* cells = nullptr);

/// The view as SVG: what renderFrame(..., exact = true) draws, with the render layer's map picture
/// embedded as one image (its cells are pixels anyway) and every overlay of `layers` on top as
/// vectors. The bytes go to io::writeFileAtomic (the studio opens no files itself).
QByteArray renderViewSvg(Document& document, const LayerSet& layers, int selected_robot,
                         int max_image_px = 1600);

/// Qt colour of a render-layer colour.
QColor qColour(render::Rgb c, int alpha = 255);

}  // namespace dc::studio
