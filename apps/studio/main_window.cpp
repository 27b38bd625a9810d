#include "main_window.hpp"

#include <QActionGroup>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QKeySequence>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "commands.hpp"
#include "discoverage/explore/discoverage_endgame_strategy.hpp"
#include "discoverage/explore/discoverage_strategy.hpp"
#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/render/figures.hpp"
#include "map_view.hpp"
#include "parameter_panel.hpp"

namespace dc::studio {
namespace fs = std::filesystem;

namespace {

constexpr int kRecentCount = 8;
// Stepping on the timer keeps the event loop turning: one tick steps for at most this long.
constexpr std::chrono::milliseconds kTickBudget{40};

QString qs(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}
fs::path toPath(const QString& s) {
  return fs::path(s.toStdString());
}

QPixmap pixmapOf(const render::EncodedImage& png) {
  QPixmap pm;
  pm.loadFromData(png.bytes.data(), static_cast<uint>(png.bytes.size()), "PNG");
  return pm;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("discoverage studio"));
  report_error_ = [this](const QString& message) {
    QMessageBox::critical(this, tr("discoverage studio"), message);
  };
  view_ = new MapView(this);
  setCentralWidget(view_);
  buildActions();
  buildDocks();
  connect(view_, &MapView::hovered, this, [this](double x, double y, bool inside) {
    const Cell c = doc_.truth().geometry.cellAt(Vec2{x, y});
    status_cursor_->setText(inside ? tr("cell (%1, %2)  world (%3, %4) m")
                                         .arg(c.x)
                                         .arg(c.y)
                                         .arg(x, 0, 'f', 2)
                                         .arg(y, 0, 'f', 2)
                                   : QString());
  });
  connect(view_, &MapView::pressed, this,
          [this](double x, double y, Qt::MouseButton b, Qt::KeyboardModifiers m) {
            pressed(Vec2{x, y}, b, m);
          });
  connect(view_, &MapView::dragged, this, [this](double x, double y) { dragged(Vec2{x, y}); });
  connect(view_, &MapView::released, this, [this](double x, double y) { released(Vec2{x, y}); });
  connect(&timer_, &QTimer::timeout, this, &MainWindow::tick);
  timer_.setInterval(15);
  // Undo and redo change the document: show it.
  connect(&undo_, &QUndoStack::indexChanged, this, [this](int) { refresh(); });
  resize(1400, 860);
  documentReplaced();
}

MainWindow::~MainWindow() {
  // The undo stack outlives timer_ (members die in reverse order) and clears itself when it dies,
  // which emits indexChanged; refresh() must not run then on members already gone.
  undo_.disconnect();
  timer_.stop();
  if (worker_.joinable()) worker_.join();
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New map..."), QKeySequence::New, this, &MainWindow::newMap);
  file->addAction(tr("&Open..."), QKeySequence::Open, this, &MainWindow::openDialog);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Save scenario..."), QKeySequence::Save, this,
                  &MainWindow::saveScenarioDialog);
  file->addAction(tr("Save &map as ROS YAML+PGM..."), this, &MainWindow::saveMapDialog);
  file->addSeparator();
  file->addAction(tr("Export view as PNG/SVG..."), this, &MainWindow::exportPicture);
  file->addAction(tr("Export run (metrics.csv, trajectories.csv, summary.json)..."), this,
                  &MainWindow::exportRun);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Undo and redo change the document: first let a running step end.
  QAction* undo = edit->addAction(tr("&Undo"), QKeySequence::Undo, this, [this] {
    settle();
    undo_.undo();
  });
  QAction* redo = edit->addAction(tr("&Redo"), QKeySequence::Redo, this, [this] {
    settle();
    undo_.redo();
  });
  undo->setEnabled(false);
  redo->setEnabled(false);
  connect(&undo_, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(&undo_, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  edit->addSeparator();
  auto* tools = new QActionGroup(this);
  struct ToolName {
    Tool tool;
    QString name;
    QString tip;
  };
  const ToolName tool_names[] = {
      {Tool::Pan, tr("Pan"),
       tr("Drag to pan (also with the middle button in any tool), click a robot to select it")},
      {Tool::Obstacle, tr("Obstacle"), tr("Paint obstacles with the brush")},
      {Tool::Erase, tr("Erase"), tr("Erase obstacles (paint free space) with the brush")},
      {Tool::Robot, tr("Robot"),
       tr("Click to place a robot's start, drag one to move it, right click deletes; "
          "Q/E rotate the selected start")}};
  for (const auto& [tool, name, tip] : tool_names) {
    QAction* a = edit->addAction(name);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    a->setCheckable(true);
    a->setChecked(tool == Tool::Pan);
    tools->addAction(a);
    const Tool t = tool;
    connect(a, &QAction::triggered, this, [this, t] { setTool(t); });
    tool_actions_.push_back(a);
  }
  edit->addSeparator();
  QAction* rotl = edit->addAction(tr("Rotate selected start left"), this,
                                  [this] { rotateSelected(std::numbers::pi / 12); });
  rotl->setShortcut(Qt::Key_Q);
  QAction* rotr = edit->addAction(tr("Rotate selected start right"), this,
                                  [this] { rotateSelected(-std::numbers::pi / 12); });
  rotr->setShortcut(Qt::Key_E);
  QAction* del =
      edit->addAction(tr("Delete selected robot's start"), this, &MainWindow::deleteSelected);
  del->setShortcut(QKeySequence::Delete);

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  play_action_ = run->addAction(tr("Play / pause"), this, [this] {
    setPlaying(!timer_.isActive());
    if (!timer_.isActive()) refresh();  // paused: the exact fields again
  });
  play_action_->setShortcut(Qt::Key_Space);
  QAction* step = run->addAction(tr("Step"), this, [this] { stepNow(1); });
  step->setShortcut(Qt::Key_S);
  QAction* stepn =
      run->addAction(tr("Step N"), this, [this] { setPlaying(true, step_n_->value()); });
  stepn->setShortcut(Qt::Key_N);
  QAction* to_end = run->addAction(tr("Run to end"), this,
                                   [this] { setPlaying(true, std::numeric_limits<int>::max()); });
  to_end->setToolTip(tr("Run to completion without blocking the window"));
  to_end->setShortcut(Qt::Key_C);
  QAction* reset = run->addAction(tr("Reset"), this, &MainWindow::resetSimulation);
  reset->setToolTip(tr("Reset to the starts (applies pending edits)"));
  reset->setShortcut(Qt::Key_R);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* fit = view->addAction(tr("Fit to window"), this, [this] { view_->fit(); });
  fit->setShortcut(Qt::Key_F);
  view->addSeparator();
  for (int i = 0; i < kLayerCount; ++i) {
    const auto layer = static_cast<Layer>(i);
    QAction* a = view->addAction(qs(layerTitle(layer)));
    a->setCheckable(true);
    a->setChecked(layers_[layer]);
    if (i < 9) a->setShortcut(QKeySequence(Qt::Key_1 + i));  // 1..9, then 0; the rest by menu
    if (i == 9) a->setShortcut(QKeySequence(Qt::Key_0));
    connect(a, &QAction::toggled, this, [this, layer](bool on) {
      layers_.set(layer, on);
      refresh();
    });
    layer_actions_.push_back(a);
  }

  QToolBar* bar = addToolBar(tr("Run"));
  bar->setObjectName("run");
  bar->addAction(play_action_);
  bar->addAction(step);
  step_n_ = new QSpinBox(bar);
  step_n_->setRange(1, 1000000);
  step_n_->setValue(100);
  step_n_->setToolTip(tr("iterations of Step N"));
  bar->addAction(stepn);
  bar->addWidget(step_n_);
  bar->addAction(to_end);
  bar->addAction(reset);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" speed "), bar));
  per_frame_ = new QSpinBox(bar);
  per_frame_->setRange(1, 1000);
  per_frame_->setValue(1);
  per_frame_->setSuffix(tr(" it/frame"));
  per_frame_->setToolTip(tr("iterations per drawn frame while playing"));
  bar->addWidget(per_frame_);
  QToolBar* edit_bar = addToolBar(tr("Edit"));
  edit_bar->setObjectName("edit");
  for (QAction* a : tool_actions_) edit_bar->addAction(a);
  bar = edit_bar;
  bar->addWidget(new QLabel(tr(" brush "), bar));
  brush_ = new QDoubleSpinBox(bar);
  brush_->setRange(0.0, 100.0);
  brush_->setValue(0.2);
  brush_->setSingleStep(0.1);
  brush_->setSuffix(" m");
  brush_->setToolTip(tr("brush radius of the obstacle tools"));
  bar->addWidget(brush_);
  bar->addAction(undo);
  bar->addAction(redo);

  status_run_ = new QLabel(this);
  status_cursor_ = new QLabel(this);
  statusBar()->addWidget(status_run_, 1);
  statusBar()->addPermanentWidget(status_cursor_);
}

void MainWindow::buildDocks() {
  panel_ = new ParameterPanel(this);
  connect(panel_, &ParameterPanel::keyChanged, this, &MainWindow::setKey);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(panel_->sizeHint().width() + 24);
  auto* settings = new QDockWidget(tr("Settings"), this);
  settings->setObjectName("settings");
  settings->setWidget(scroll);
  addDockWidget(Qt::LeftDockWidgetArea, settings);

  auto* charts = new QWidget(this);
  auto* layout = new QVBoxLayout(charts);
  progress_chart_ = new QLabel(charts);
  objective_chart_ = new QLabel(charts);
  objective_chart_->setObjectName("objective");
  robot_info_ = new QLabel(charts);
  robot_info_->setWordWrap(true);
  layout->addWidget(progress_chart_);
  layout->addWidget(robot_info_);
  layout->addWidget(objective_chart_);
  layout->addStretch(1);
  auto* dock = new QDockWidget(tr("Progress and objective"), this);
  dock->setObjectName("charts");
  dock->setWidget(charts);
  addDockWidget(Qt::RightDockWidgetArea, dock);
}

void MainWindow::reportError(const QString& message) {
  statusBar()->showMessage(message, 10000);
  if (report_error_) report_error_(message);
}

bool MainWindow::openPath(const QString& path) {
  settle();
  setPlaying(false);
  try {
    doc_.open(toPath(path));
  } catch (const io::InputError& e) {
    reportError(QString::fromStdString(cliMessage(e)));
    return false;
  } catch (const std::exception& e) {
    // E.g. a directory that cannot be listed: reported like the CLI's internal errors, not fatal.
    reportError(tr("internal error: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  addRecent(path);
  documentReplaced();
  return true;
}

void MainWindow::documentReplaced() {
  undo_.clear();
  selected_ = -1;
  stroking_ = false;
  dragging_ = -1;
  panel_->load(doc_.scenario(), true);
  const QString name = doc_.sourcePath().empty()
                           ? tr("new map")
                           : QString::fromStdString(doc_.sourcePath().string());
  setWindowTitle(tr("%1 - discoverage studio").arg(name));
  if (!doc_.simulationError().empty())
    statusBar()->showMessage(QString::fromStdString(doc_.simulationError()));
  refresh();
  view_->fit();
}

void MainWindow::setKey(const QString& key, const QString& value) {
  settle();
  try {
    doc_.setKey(key.toStdString(), value.toStdString());
  } catch (const io::InputError& e) {
    reportError(QString::fromStdString(cliMessage(e)));
  }
  // Show what the document now holds (a rejected value reverts its widget); queued because the
  // tunables' widgets may be rebuilt and one of them may be the sender.
  QTimer::singleShot(0, this, [this] {
    panel_->load(doc_.scenario());
    refresh();
  });
}

void MainWindow::setLayer(Layer layer, bool on) {
  layer_actions_[static_cast<std::size_t>(layer)]->setChecked(on);
  layers_.set(layer, on);
  refresh();
}

void MainWindow::selectRobot(int robot) {
  selected_ = robot;
  refresh();
}

void MainWindow::setTool(Tool tool) {
  tool_ = tool;
  tool_actions_[static_cast<std::size_t>(tool)]->setChecked(true);
  view_->setPanTool(tool == Tool::Pan);
}

void MainWindow::stepNow(int iterations) {
  settle();
  const auto t0 = std::chrono::steady_clock::now();
  const int done = doc_.step(iterations);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (done > 0) last_ms_per_iteration_ = ms / done;
  refresh();
}

void MainWindow::resetSimulation() {
  setPlaying(false);
  settle();
  try {
    doc_.reset();
  } catch (const io::InputError& e) {
    reportError(QString::fromStdString(cliMessage(e)));
  }
  refresh();
}

void MainWindow::setPlaying(bool playing, int batch) {
  batch_left_ = playing ? batch : 0;
  if (playing && doc_.running()) {
    timer_.start();
  } else {
    timer_.stop();
  }
  play_action_->setText(timer_.isActive() ? tr("Pause") : tr("Play"));
}

void MainWindow::tick() {
  if (worker_.joinable()) return;  // the last steps still run; the window goes on answering
  if (!doc_.running()) {
    setPlaying(false);
    refresh();
    return;
  }
  const int batch = batch_left_;
  const int per_frame = per_frame_->value();
  const std::uint64_t id = ++worker_id_;
  worker_ = std::thread([this, batch, per_frame, id] {
    // The document is the worker's until stepsDone() joins it.
    const auto t0 = std::chrono::steady_clock::now();
    int done = 0;
    if (batch > 0) {
      // Step N and Run to end: as many iterations as fit in the budget, then a picture.
      while (done < batch && doc_.running() && std::chrono::steady_clock::now() - t0 < kTickBudget)
        done += doc_.step(1);
    } else {
      done = doc_.step(per_frame);
    }
    worker_done_ = done;
    worker_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    QMetaObject::invokeMethod(this, [this, id] { stepsDone(id); }, Qt::QueuedConnection);
  });
}

void MainWindow::stepsDone(std::uint64_t worker) {
  if (worker != worker_id_ || !worker_.joinable()) return;  // settle() took this one already
  worker_.join();
  const int done = worker_done_;
  if (done > 0) last_ms_per_iteration_ = worker_ms_ / done;
  const bool batch = batch_left_ > 0;
  if (batch) batch_left_ = std::max(0, batch_left_ - done);
  const bool finished = !doc_.running() || (batch && batch_left_ == 0);
  if (finished) setPlaying(false);
  shown_iteration_ = doc_.simulation() ? doc_.simulation()->iteration() : 0;
  // A batch draws a few frames a second (large maps take long to draw); playing draws every frame.
  const auto now = std::chrono::steady_clock::now();
  if (batch && !finished && now - last_draw_ < std::chrono::milliseconds(250)) {
    updateStatus(last_ms_per_iteration_);
    return;
  }
  last_draw_ = now;
  refresh();
}

void MainWindow::settle() {
  if (worker_.joinable()) stepsDone(worker_id_);
}

const Frame& MainWindow::currentFrame() const {
  return view_->frame();
}

std::vector<double> MainWindow::timeFrames(int frames, double* stepping_ms) {
  settle();
  std::vector<double> ms;
  double stepping = 0.0;
  animating_ = true;
  for (int k = 0; k < frames && doc_.running(); ++k) {
    // What one tick of Play does with one iteration per frame, plus painting the window now.
    const auto t0 = std::chrono::steady_clock::now();
    doc_.step(1);
    stepping +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    refresh();
    repaint();
    QApplication::processEvents();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  animating_ = false;
  if (stepping_ms) *stepping_ms = stepping;
  return ms;
}

void MainWindow::reloadSettings() {
  panel_->load(doc_.scenario(), true);
}

void MainWindow::refresh() {
  settle();
  // Undoing a placement can remove the selected robot.
  const int robots =
      doc_.simulation() ? doc_.simulation()->robotCount() : static_cast<int>(doc_.starts().size());
  if (selected_ >= robots) selected_ = -1;
  shown_iteration_ = doc_.simulation() ? doc_.simulation()->iteration() : 0;
  const bool playing = timer_.isActive() || animating_;
  view_->setFrame(renderFrame(doc_, layers_, selected_, 1600, !playing, &cells_));
  updateStatus(last_ms_per_iteration_);
  // The charts are pictures of the render layer; while playing, redraw them a few times a second.
  const auto now = std::chrono::steady_clock::now();
  if (!(timer_.isActive() || animating_) || now - last_chart_ > std::chrono::milliseconds(300)) {
    last_chart_ = now;
    updateCharts();
  }
}

void MainWindow::updateStatus(double ms) {
  const Simulation* sim = doc_.simulation();
  if (!sim) {
    status_run_->setText(
        tr("not runnable: %1").arg(QString::fromStdString(doc_.simulationError())));
    return;
  }
  const IterationMetrics& m = sim->history().back();
  QString text = tr("iteration %1   explored %2 %   frontier cells %3   %4 ms/iteration   %5")
                     .arg(sim->iteration())
                     .arg(100.0 * m.explored_fraction, 0, 'f', 2)
                     .arg(m.frontier_cells)
                     .arg(ms, 0, 'f', 2)
                     .arg(qs(toString(sim->status())));
  if (doc_.pendingEdits()) text += tr("   (edits pending: R resets)");
  status_run_->setText(text);
}

void MainWindow::updateCharts() {
  Simulation* sim = doc_.simulation();
  if (!sim) {
    progress_chart_->clear();
    objective_chart_->clear();
    robot_info_->clear();
    return;
  }
  const render::PlotStyle style{380, 240, 10.0};
  const render::ProgressRun run{sim->config().strategy, sim->history()};
  progress_chart_->setPixmap(pixmapOf(render::renderLinePlot(
      render::progressPlot(std::span(&run, 1)), render::ImageFormat::Png, style)));

  if (selected_ < 0 || selected_ >= sim->robotCount()) {
    robot_info_->setText(
        tr("Select a robot (click it with the pan tool) to see its objective H(δ)."));
    objective_chart_->clear();
    return;
  }
  const auto sel = static_cast<std::size_t>(selected_);
  const RobotState& r = sim->robots()[sel];
  const TeamView view = sim->currentView();
  const std::size_t own = view.frontiers.of(selected_).size();
  robot_info_->setText(
      tr("robot %1 at (%2, %3) m: %4, %5 frontier cells in its Voronoi cell%6")
          .arg(selected_ + 1)
          .arg(r.position.x, 0, 'f', 2)
          .arg(r.position.y, 0, 'f', 2)
          .arg(r.mode == RobotMode::Explore ? tr("exploring")
                                            : tr("unemployed (%1)").arg(qs(toString(r.mode))))
          .arg(own)
          .arg(sim->iteration() > 0
                   ? tr(", last chosen heading %1 rad (marked; the curve is H(δ) at its "
                        "current position)")
                         .arg(sim->decisions()[sel].heading, 0, 'f', 3)
                   : QString()));
  // discoverage-endgame steers by the same objective on its own distance scale (or by a rule).
  const auto* endgame = dynamic_cast<const DisCoverageEndgameStrategy*>(&sim->strategy());
  const auto* dis = endgame ? &endgame->objective() : dynamic_cast<const DisCoverageStrategy*>(&sim->strategy());
  std::vector<HeadingTerm> terms;
  if (dis) dis->objectiveTerms(view, selected_, terms);
  if (terms.empty()) {
    objective_chart_->setText(
        dis ? tr("No frontier cells: no objective.")
            : tr("The objective H(δ) is that of discoverage and discoverage-endgame; this strategy has "
                 "none."));
    return;
  }
  const double chosen = sim->decisions()[sel].heading;
  objective_chart_->setPixmap(pixmapOf(render::renderLinePlot(
      render::objectivePlot(terms, dis->theta(), chosen,
                            "H(δ) of robot " + std::to_string(selected_ + 1), 361),
      render::ImageFormat::Png, style)));
}

// ---- editing ----

void MainWindow::pressed(Vec2 p, Qt::MouseButton button, Qt::KeyboardModifiers modifiers) {
  settle();
  const GridGeometry& g = doc_.truth().geometry;
  const double pick =
      std::max(3.0 * g.resolution,
               8.0 / std::max(view_->zoom() * currentFrame().layout.cell_px, 1e-9) * g.resolution);
  if (tool_ == Tool::Pan) {
    // Select the robot nearest to the click (current positions of the simulation).
    const Simulation* sim = doc_.simulation();
    int best = -1;
    double best_d = pick;
    if (sim)
      for (int i = 0; i < sim->robotCount(); ++i) {
        const Vec2 d = sim->robots()[static_cast<std::size_t>(i)].position - p;
        if (std::hypot(d.x, d.y) <= best_d) {
          best_d = std::hypot(d.x, d.y);
          best = i;
        }
      }
    selectRobot(best);
    return;
  }
  if (tool_ == Tool::Obstacle || tool_ == Tool::Erase) {
    if (button != Qt::LeftButton) return;
    stroking_ = true;
    stroke_.clear();
    dragged(p);
    return;
  }
  // Robot tool.
  const int hit = doc_.startAt(p, pick);
  if (button == Qt::RightButton) {
    if (hit < 0) return;
    selected_ = hit;
    deleteSelected();
    return;
  }
  if (button != Qt::LeftButton) return;
  std::vector<StartPose> before = doc_.starts();
  if (hit >= 0 && (modifiers & Qt::ShiftModifier)) {
    // Shift+drag turns the start toward the mouse.
    rotating_ = hit;
    drag_before_ = std::move(before);
    selected_ = hit;
    refresh();
    return;
  }
  if (hit >= 0) {
    dragging_ = hit;
    drag_before_ = std::move(before);
    selected_ = hit;
    refresh();
    return;
  }
  std::vector<StartPose> after = before;
  after.push_back({p, 0.0});
  selected_ = static_cast<int>(after.size()) - 1;
  undo_.push(
      new StartsCommand(doc_, std::move(before), std::move(after), tr("place robot"), false));
}

void MainWindow::dragged(Vec2 p) {
  settle();
  if (stroking_) {
    const Truth value = tool_ == Tool::Obstacle ? Truth::Obstacle : Truth::Free;
    std::vector<CellChange> ch = doc_.paint(p, brush_->value(), value);
    stroke_.insert(stroke_.end(), ch.begin(), ch.end());
    if (!ch.empty()) refresh();
    return;
  }
  if (rotating_ >= 0) {
    std::vector<StartPose> now = doc_.starts();
    if (rotating_ >= static_cast<int>(now.size())) return;
    StartPose& s = now[static_cast<std::size_t>(rotating_)];
    const Vec2 d = p - s.position;
    if (std::hypot(d.x, d.y) < 1e-9) return;
    s.heading = std::atan2(d.y, d.x);
    doc_.setStarts(now);
    refresh();
    return;
  }
  if (dragging_ >= 0) {
    std::vector<StartPose> now = doc_.starts();
    if (dragging_ >= static_cast<int>(now.size())) return;
    now[static_cast<std::size_t>(dragging_)].position = p;
    doc_.setStarts(now);
    refresh();
  }
}

void MainWindow::released(Vec2 p) {
  settle();
  if (stroking_) {
    dragged(p);
    stroking_ = false;
    if (!stroke_.empty())
      undo_.push(new PaintCommand(doc_, std::move(stroke_),
                                  tool_ == Tool::Obstacle ? tr("paint") : tr("erase"), true));
    stroke_.clear();
    return;
  }
  if (rotating_ >= 0) {
    dragged(p);
    rotating_ = -1;
    std::vector<StartPose> after = doc_.starts();
    if (after != drag_before_)
      undo_.push(new StartsCommand(doc_, drag_before_, std::move(after), tr("rotate robot"), true));
    return;
  }
  if (dragging_ >= 0) {
    dragging_ = -1;
    std::vector<StartPose> after = doc_.starts();
    if (after != drag_before_)
      undo_.push(new StartsCommand(doc_, drag_before_, std::move(after), tr("move robot"), true));
  }
}

void MainWindow::rotateSelected(double by) {
  settle();
  std::vector<StartPose> before = doc_.starts();
  if (selected_ < 0 || selected_ >= static_cast<int>(before.size())) return;
  std::vector<StartPose> after = before;
  double& h = after[static_cast<std::size_t>(selected_)].heading;
  h = std::remainder(h + by, 2.0 * std::numbers::pi);
  undo_.push(
      new StartsCommand(doc_, std::move(before), std::move(after), tr("rotate robot"), false));
}

void MainWindow::deleteSelected() {
  settle();
  std::vector<StartPose> before = doc_.starts();
  if (selected_ < 0 || selected_ >= static_cast<int>(before.size())) return;
  std::vector<StartPose> after = before;
  after.erase(after.begin() + selected_);
  selected_ = -1;
  undo_.push(
      new StartsCommand(doc_, std::move(before), std::move(after), tr("delete robot"), false));
}

// ---- files ----

void MainWindow::newMap() {
  settle();
  QDialog dialog(this);
  dialog.setWindowTitle(tr("New map"));
  auto* form = new QFormLayout(&dialog);
  auto* w = new QSpinBox(&dialog);
  w->setRange(1, 20000);
  w->setValue(200);
  auto* h = new QSpinBox(&dialog);
  h->setRange(1, 20000);
  h->setValue(100);
  auto* res = new QDoubleSpinBox(&dialog);
  res->setRange(0.001, 100.0);
  res->setDecimals(3);
  res->setValue(0.1);
  res->setSuffix(" m");
  form->addRow(tr("width [cells]"), w);
  form->addRow(tr("height [cells]"), h);
  form->addRow(tr("resolution"), res);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  setPlaying(false);
  try {
    doc_.newMap(w->value(), h->value(), res->value());
  } catch (const io::InputError& e) {
    reportError(QString::fromStdString(cliMessage(e)));
    return;
  }
  documentReplaced();
}

void MainWindow::openDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open a map, scenario or run's summary.json"), QString(),
      tr("Maps and scenarios (*.yaml *.yml *.txt *.json);;All files (*)"));
  if (path.isEmpty()) return;
  // A run directory is opened through its summary.json, so that one dialog serves all three.
  const QFileInfo info(path);
  const bool run_dir = info.fileName() == "summary.json" &&
                       QFileInfo::exists(info.dir().filePath("trajectories.csv"));
  openPath(run_dir ? info.absolutePath() : path);
}

void MainWindow::saveScenarioDialog() {
  settle();
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save scenario"), QString(), tr("Scenario (*.yaml)"));
  if (path.isEmpty()) return;
  try {
    doc_.saveScenario(toPath(path));
    statusBar()->showMessage(tr("saved %1").arg(path), 5000);
    addRecent(path);
  } catch (const io::OutputError& e) {
    reportError(QString::fromStdString(e.what()));
  }
}

void MainWindow::saveMapDialog() {
  settle();
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save map"), QString(), tr("ROS map (*.yaml)"));
  if (path.isEmpty()) return;
  try {
    doc_.saveMap(toPath(path));
    statusBar()->showMessage(tr("saved %1 and its .pgm").arg(path), 5000);
  } catch (const io::OutputError& e) {
    reportError(QString::fromStdString(e.what()));
  }
}

void MainWindow::exportPicture() {
  settle();
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export view"), QString(), tr("PNG (*.png);;SVG (*.svg)"));
  if (path.isEmpty()) return;
  try {
    if (path.endsWith(".svg", Qt::CaseInsensitive)) {
      const QByteArray svg = renderViewSvg(doc_, layers_, selected_);
      io::writeFileAtomic(toPath(path), std::string_view(svg.constData(), static_cast<std::size_t>(svg.size())));
    } else if (!currentFrame().image.save(path, "PNG")) {
      reportError(tr("%1: could not be written").arg(path));
    }
  } catch (const io::OutputError& e) {
    reportError(QString::fromStdString(e.what()));
  }
}

void MainWindow::exportRun() {
  settle();
  const Simulation* sim = doc_.simulation();
  if (!sim) return;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export run to directory"));
  if (dir.isEmpty()) return;
  try {
    doc_.writeRun(toPath(dir));
    statusBar()->showMessage(
        tr("wrote metrics.csv, trajectories.csv and summary.json to %1").arg(dir), 5000);
  } catch (const io::OutputError& e) {
    reportError(QString::fromStdString(e.what()));
  }
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings("discoverage", "studio");
  QStringList files = settings.value("recentFiles").toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  files.removeAll(abs);
  files.prepend(abs);
  while (files.size() > kRecentCount) files.removeLast();
  settings.setValue("recentFiles", files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList files = QSettings("discoverage", "studio").value("recentFiles").toStringList();
  for (const QString& f : files) recent_menu_->addAction(f, this, [this, f] { openPath(f); });
  recent_menu_->setEnabled(!files.isEmpty());
}

}  // namespace dc::studio
