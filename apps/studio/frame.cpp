#include "frame.hpp"

#include <QBuffer>
#include <QPainter>
#include <QSvgGenerator>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "discoverage/core/direction_field.hpp"
#include "discoverage/render/colours.hpp"
#include "discoverage/render/scenes.hpp"

namespace dc::studio {

namespace {

constexpr std::array<std::string_view, kLayerCount> kNames{
    "truth",    "frontiers", "partition", "disks",   "trajectories", "headings",
    "distance", "star",      "directions", "own-map", "links",        "heard"};
constexpr std::array<std::string_view, kLayerCount> kTitles{
    "Ground truth (instead of belief)",
    "Frontier cells per robot",
    "Voronoi partition",
    "Sensing disks",
    "Trajectories",
    "Headings and goal points",
    "Selected robot: geodesic distance",
    "Selected robot: transformed frontier T_p(q)",
    "Selected robot: first-segment directions",
    "Selected robot: own map (limited communication)",
    "Communication links",
    "Selected robot: last heard positions"};

// Everything a scene points to, kept alive while it is drawn.
struct SceneData {
  std::vector<RobotState> starts;
  std::optional<TeamView> view;
  render::CommMarks comm;
  render::MapScene scene;
  render::MapStyle style;
};

void buildScene(Document& doc, const LayerSet& layers, int selected, bool want_view,
                int max_image_px, SceneData& d) {
  Simulation* sim = doc.simulation();
  const SimConfig& c = sim ? sim->config() : doc.scenario().config;
  if (sim && want_view) d.view.emplace(sim->currentView());
  if (layers[Layer::Truth] || !sim) {
    d.scene.belief = &doc.truthAsBelief();
  } else {
    d.scene.belief = &sim->belief();
  }
  d.scene.truth = &doc.truth().cells;
  if (sim) {
    d.scene.trajectory = sim->trajectory();
    d.scene.robot_count = sim->robotCount();
    if (d.view) {
      d.scene.owner = &d.view->field.owner;
    } else if (sim->field().owner.size() == sim->belief().geometry().cellCount()) {
      d.scene.owner = &sim->field().owner;  // the last step's field, as `discoverage run --render`
    }
  } else {
    for (const StartPose& s : doc.starts())
      d.starts.push_back(RobotState{s.position, s.heading, 0.0, RobotMode::Idle});
    d.scene.trajectory = d.starts;
    d.scene.robot_count = static_cast<int>(d.starts.size());
  }
  d.scene.sensor_range = c.sensor_range;
  d.scene.robot_radius = c.robot_radius;
  d.style.min_cell_px = 1;
  d.style.max_image_px = max_image_px;
  d.style.partition = layers[Layer::Partition];
  d.style.trajectories = layers[Layer::Trajectories];
  d.style.sensing_disks = layers[Layer::Disks];
  // Limited communication: what the team knows, as `discoverage render --own-map/--links/--heard`.
  const TeamKnowledge* knowledge = sim ? sim->knowledge() : nullptr;
  if (!knowledge) return;
  const bool own = selected >= 0 && selected < knowledge->robotCount();
  d.comm = render::commMarks(*knowledge, own && layers[Layer::Heard] ? selected : -1);
  const bool own_map = own && layers[Layer::OwnMap] && !layers[Layer::Truth];
  render::showCommunication(d.scene, *knowledge, d.comm, own_map ? selected : -1, layers[Layer::Links]);
}

QImage toQImage(const render::Raster& r) {
  QImage img(r.width, r.height, QImage::Format_RGB32);
  // Raster pixels are 0xFFRRGGBB words, which is exactly Format_RGB32's per-pixel layout.
  for (int y = 0; y < r.height; ++y)
    std::memcpy(img.scanLine(y), r.argb.data() + static_cast<std::size_t>(y) * r.width,
                static_cast<std::size_t>(r.width) * sizeof(std::uint32_t));
  return img;
}

void arrow(QPainter& p, QPointF from, QPointF to, double head_px) {
  p.drawLine(from, to);
  const double a = std::atan2(to.y() - from.y(), to.x() - from.x());
  for (double s : {-1.0, 1.0}) {
    const double b = a + std::numbers::pi - s * 0.45;
    p.drawLine(to, to + QPointF(head_px * std::cos(b), head_px * std::sin(b)));
  }
}

}  // namespace

std::string_view layerName(Layer layer) {
  return kNames[static_cast<std::size_t>(layer)];
}
std::string_view layerTitle(Layer layer) {
  return kTitles[static_cast<std::size_t>(layer)];
}
std::optional<Layer> parseLayer(std::string_view name) {
  for (int i = 0; i < kLayerCount; ++i)
    if (kNames[static_cast<std::size_t>(i)] == name) return static_cast<Layer>(i);
  return std::nullopt;
}

QColor qColour(render::Rgb c, int alpha) {
  return QColor::fromRgbF(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
                          static_cast<float>(alpha / 255.0));
}

QPointF Frame::toPixel(Vec2 p) const {
  const Vec2 g = geometry.toGridUnits(p);
  return {layout.map_left + g.x * layout.cell_px,
          layout.map_top + layout.map_height - g.y * layout.cell_px};
}

Vec2 Frame::toWorld(QPointF px) const {
  const double gx = (px.x() - layout.map_left) / layout.cell_px;
  const double gy = (layout.map_top + layout.map_height - px.y()) / layout.cell_px;
  return {geometry.origin.x + gx * geometry.resolution,
          geometry.origin.y + gy * geometry.resolution};
}

namespace {
void paintOverlays(QPainter& p, const Frame& f, Simulation& sim, const SceneData& d,
                   const LayerSet& layers, int selected);

// The scene of the view: with `exact`, the complete fields of the current positions (see
// renderFrame).
void viewScene(Document& doc, const LayerSet& layers, int selected, int max_image_px, bool exact,
               SceneData& d) {
  Simulation* sim = doc.simulation();
  const bool sel_layers =
      selected >= 0 &&
      (layers[Layer::Distance] || layers[Layer::StarTransform] || layers[Layer::Directions]);
  // The complete fields cost a geodesic search over the whole map: while playing, the partition
  // and the frontiers come from the last step's own fields instead (until it has run, there are
  // none).
  const bool stepped_fields = !exact && sim && sim->iteration() > 0;
  const bool want_view =
      sel_layers || (!stepped_fields && (layers[Layer::Partition] || layers[Layer::Frontiers]));
  buildScene(doc, layers, selected, want_view, max_image_px, d);
}
}  // namespace

Frame renderFrame(Document& doc, const LayerSet& layers, int selected, int max_image_px,
                  bool exact, render::MapCellCache* cells) {
  Simulation* sim = doc.simulation();
  SceneData d;
  viewScene(doc, layers, selected, max_image_px, exact, d);

  Frame f;
  f.geometry = doc.truth().geometry;
  f.layout = render::mapLayout(d.scene, d.style);
  f.image = toQImage(cells ? render::renderMapRaster(d.scene, d.style, *cells)
                           : render::renderMapRaster(d.scene, d.style));
  if (!sim) return f;

  QPainter p(&f.image);
  paintOverlays(p, f, *sim, d, layers, selected);
  return f;
}

namespace {

// The studio's overlays on the map picture of `f`, in its pixel coordinates.
void paintOverlays(QPainter& p, const Frame& f, Simulation& sim_ref, const SceneData& d,
                   const LayerSet& layers, int selected) {
  Simulation* sim = &sim_ref;
  p.setRenderHint(QPainter::Antialiasing);
  p.setClipRect(
      QRect(f.layout.map_left, f.layout.map_top, f.layout.map_width, f.layout.map_height));
  const GridGeometry& g = f.geometry;
  const double cell = f.layout.cell_px;
  const int robots = sim->robotCount();
  const bool has_sel = selected >= 0 && selected < robots && d.view;

  if (has_sel && layers[Layer::Distance]) {
    // Inside its own Voronoi cell the team's multi-source distance is the robot's own distance.
    const GeodesicField& field = d.view->field;
    float far = 0.0f;
    for (int i = 0; i < field.owner.size(); ++i)
      if (field.owner[i] == selected && std::isfinite(field.distance[i]))
        far = std::max(far, field.distance[i]);
    const render::Rgb near_c = render::robotColour(selected);
    const render::Rgb far_c = render::hexColour(0xFFF5B0);
    p.setPen(Qt::NoPen);
    for (int i = 0; i < field.owner.size(); ++i) {
      if (field.owner[i] != selected || !std::isfinite(field.distance[i])) continue;
      const double t = far > 0.0f ? field.distance[i] / far : 0.0;
      const QPointF corner = f.toPixel(g.cellCentre(i)) - QPointF(cell / 2, cell / 2);
      p.fillRect(QRectF(corner, QSizeF(cell, cell)), qColour(render::mix(near_c, far_c, t), 190));
    }
  }

  const FrontierPartition* frontiers = d.view ? &d.view->frontiers : &sim->frontierPartition();
  if (layers[Layer::Frontiers] && frontiers->robotCount() == robots) {
    const double r = std::max(1.5, cell * 0.3);
    p.setPen(Qt::NoPen);
    for (int k = 0; k < robots; ++k) {
      p.setBrush(qColour(render::robotColour(k)));
      for (int q : frontiers->of(k)) p.drawEllipse(f.toPixel(g.cellCentre(q)), r, r);
    }
  }

  if (has_sel && layers[Layer::Directions]) {
    const int stride = std::max(2, std::max(g.width, g.height) / 40);
    const GeodesicField& field = d.view->field;
    const Vec2 rp = d.view->positions[static_cast<std::size_t>(selected)];
    p.setPen(QPen(qColour(render::hexColour(render::colours::kInk), 200), 1.2));
    for (int y = stride / 2; y < g.height; y += stride)
      for (int x = stride / 2; x < g.width; x += stride) {
        const int q = g.index(Cell{x, y});
        if (field.owner[q] != selected) continue;
        const Vec2 e = firstSegmentDirection(g, rp, d.view->directions, q);
        if (e.x == 0.0 && e.y == 0.0) continue;
        const QPointF a = f.toPixel(g.cellCentre(q));
        // e(p, q) is where a robot at p heads to reach q; drawn at q, as in the paper.
        const double len = 0.7 * stride * cell;
        arrow(p, a, a + QPointF(e.x * len, -e.y * len), std::min(6.0, 0.3 * len));
      }
  }

  if (has_sel && layers[Layer::StarTransform]) {
    const std::span<const int> fr = d.view->frontiers.of(selected);
    const Vec2 rp = d.view->positions[static_cast<std::size_t>(selected)];
    const std::size_t stride = std::max<std::size_t>(1, fr.size() / 400);
    const QColor rc = qColour(render::robotColour(selected));
    const QColor fc = qColour(render::hexColour(render::colours::kFrontier));
    for (std::size_t k = 0; k < fr.size(); k += stride) {
      const int q = fr[k];
      const QPointF qp = f.toPixel(g.cellCentre(q));
      const QPointF sp = f.toPixel(starTransform(g, rp, d.view->field, d.view->directions, q));
      p.setPen(QPen(qColour(render::hexColour(render::colours::kInk), 130), 1.0));
      p.drawLine(qp, sp);
      p.setPen(QPen(fc.darker(130), 1.0));
      p.setBrush(fc);
      p.drawEllipse(qp, 2.5, 2.5);
      p.setPen(Qt::NoPen);
      p.setBrush(rc);
      p.drawEllipse(sp, 3.0, 3.0);
    }
  }

  if (layers[Layer::Headings] && sim->iteration() > 0) {
    const auto decisions = sim->decisions();
    const auto from = sim->decisionPositions();
    const auto now = sim->robots();
    for (int k = 0; k < robots; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      const QColor rc = qColour(render::robotColour(k));
      const QPointF a = f.toPixel(now[ks].position);
      const QPointF goal = f.toPixel(goalPoint(from[ks], decisions[ks]));
      p.setPen(QPen(rc, 1.5, Qt::DashLine));
      p.drawLine(a, goal);
      p.setPen(QPen(rc, 2.5));
      const Vec2 h = unitVector(decisions[ks].heading);
      const double len = std::max(18.0, 0.5 * sim->config().sensor_range / g.resolution * cell);
      arrow(p, a, a + QPointF(h.x * len, -h.y * len), 7.0);
      p.setPen(QPen(qColour(render::hexColour(render::colours::kInk)), 1.0));
      p.setBrush(rc);
      p.drawEllipse(goal, 3.5, 3.5);
    }
  }

  if (has_sel) {
    // Ring around the selected robot.
    const QPointF a = f.toPixel(sim->robots()[static_cast<std::size_t>(selected)].position);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(qColour(render::hexColour(render::colours::kInk)), 2.0));
    const double r = std::max(10.0, 0.6 * cell);
    p.drawEllipse(a, r, r);
  }
  }

}  // namespace

QByteArray renderViewSvg(Document& doc, const LayerSet& layers, int selected,
                         int max_image_px) {
  SceneData d;
  viewScene(doc, layers, selected, max_image_px, true, d);
  Frame f;
  f.geometry = doc.truth().geometry;
  f.layout = render::mapLayout(d.scene, d.style);
  QBuffer buffer;
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(QSize(f.layout.width, f.layout.height));
  svg.setViewBox(QRect(0, 0, f.layout.width, f.layout.height));
  svg.setTitle(QStringLiteral("discoverage studio view"));
  {
    QPainter p(&svg);
    // The cells, partition, trajectories, robots and legend as the render layer's picture (one
    // embedded image: cells are pixels), the overlays on top as vectors.
    p.drawImage(QPointF(0, 0), toQImage(render::renderMapRaster(d.scene, d.style)));
    if (Simulation* sim = doc.simulation()) paintOverlays(p, f, *sim, d, layers, selected);
  }
  return buffer.data();
}

}  // namespace dc::studio
