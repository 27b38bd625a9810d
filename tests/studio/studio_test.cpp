// QtTest suite of discoverage-studio (issue 18): the document model and its undo commands, the
// equality of the studio's runs with the library's and with `discoverage run`, bad input, every
// layer on a stepped state, and the headless screenshot. Run off screen (QT_QPA_PLATFORM=offscreen,
// set by ctest).
#include <QLabel>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/run_reader.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/render/colours.hpp"
#include "discoverage/sim/experiment.hpp"
#include "discoverage/sim/replay.hpp"
#include "document.hpp"
#include "frame.hpp"
#include "main_window.hpp"
#include "map_view.hpp"

namespace fs = std::filesystem;
using namespace dc;
using namespace dc::studio;

namespace {

const fs::path kData = DISCOVERAGE_DATA_DIR;
const fs::path kOffice = kData / "scenarios" / "office.yaml";

struct ProcessResult {
  int exit_code = -1;
  QString out;
  QString err;
};

// Runs a program to its end (killed, by its own handle, if it takes longer than two minutes).
ProcessResult runProgram(const QString& program, const QStringList& args) {
  QProcess p;
  p.start(program, args);
  if (!p.waitForStarted(10000)) return {};
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished(5000);
    return {};
  }
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

QString q(const fs::path& p) {
  return QString::fromStdString(p.string());
}

// The CLI's run of `scenario` for `iterations` iterations, read back from its output directory.
io::RunOutputs cliRun(const fs::path& scenario, const fs::path& out, int iterations) {
  const ProcessResult r =
      runProgram(DISCOVERAGE_CLI, {"run", q(scenario), "--out", q(out), "--max-iterations",
                                   QString::number(iterations), "--quiet"});
  if (r.exit_code != 0) qWarning() << "discoverage run failed:" << r.exit_code << r.err;
  return io::loadRunOutputs(out);
}

bool samePositions(std::span<const RobotState> a, std::span<const RobotState> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].position.x != b[i].position.x || a[i].position.y != b[i].position.y ||
        a[i].heading != b[i].heading)
      return false;
  return true;
}

// Pixels of colour 0xRRGGBB inside `area` (default: the whole image).
int countPixels(const QImage& image, std::uint32_t rgb, QRect area = {}) {
  if (area.isNull()) area = image.rect();
  int n = 0;
  for (int y = area.top(); y <= area.bottom(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = area.left(); x <= area.right(); ++x) n += (line[x] & 0xFFFFFFu) == rgb;
  }
  return n;
}

QRect mapArea(const Frame& f) {
  return QRect(f.layout.map_left, f.layout.map_top, f.layout.map_width, f.layout.map_height);
}

}  // namespace

class StudioTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
  }  // recent files stay out of ~/.config

  // Painting, erasing and robot edits through the undo commands, undone and redone exactly.
  void editsUndoAndRedo() {
    Document doc;
    doc.open(kOffice);
    const Grid<Truth> original = doc.truth().cells;
    QUndoStack stack;
    std::vector<CellChange> ch = doc.paint(Vec2{10.0, 5.0}, 0.25, Truth::Obstacle);
    QVERIFY(ch.size() >= 9);  // a disk of radius 2.5 cells
    stack.push(new PaintCommand(doc, ch, "paint", true));
    const Grid<Truth> painted = doc.truth().cells;
    QVERIFY(!(painted == original));
    QCOMPARE(doc.truth().cells.at(doc.truth().geometry.cellAt(Vec2{10.0, 5.0})), Truth::Obstacle);
    QVERIFY(doc.mapModified());
    stack.undo();
    QVERIFY(doc.truth().cells == original);
    stack.redo();
    QVERIFY(doc.truth().cells == painted);
    // Erasing the same spot again is another command.
    std::vector<CellChange> erased = doc.paint(Vec2{10.0, 5.0}, 0.25, Truth::Free);
    QCOMPARE(erased.size(), ch.size());
    stack.push(new PaintCommand(doc, erased, "erase", true));
    QVERIFY(doc.truth().cells == original);
    stack.undo();
    QVERIFY(doc.truth().cells == painted);

    // Robots: place, move, rotate, delete; the simulation at iteration 0 follows each edit.
    const std::vector<StartPose> one = doc.starts();
    QCOMPARE(one.size(), std::size_t{1});
    std::vector<StartPose> two = one;
    two.push_back({Vec2{15.0, 5.0}, 0.5});
    stack.push(new StartsCommand(doc, one, two, "place", false));
    QCOMPARE(doc.starts(), two);
    QVERIFY(doc.simulation() != nullptr);
    QCOMPARE(doc.simulation()->robotCount(), 2);
    QCOMPARE(doc.simulation()->robots()[1].position.x, 15.0);
    std::vector<StartPose> moved = two;
    moved[1].position = Vec2{16.0, 4.0};
    moved[1].heading = -1.0;
    stack.push(new StartsCommand(doc, two, moved, "move", false));
    QCOMPARE(doc.startAt(Vec2{16.05, 4.0}, 0.2), 1);
    QCOMPARE(doc.startAt(Vec2{12.0, 4.0}, 0.2), -1);
    stack.push(new StartsCommand(doc, moved, one, "delete", false));
    QCOMPARE(doc.simulation()->robotCount(), 1);
    stack.undo();
    QCOMPARE(doc.starts(), moved);
    stack.undo();
    QCOMPARE(doc.starts(), two);
    stack.undo();
    QCOMPARE(doc.starts(), one);
    stack.redo();
    QCOMPARE(doc.starts(), two);
  }

  // Degenerate documents are reported, not fatal: tiny maps, no robots, a map painted full.
  void degenerateDocumentsDoNotCrash() {
    LayerSet all;
    all.on.fill(true);
    Document doc;
    for (const auto& [w, h] : {std::pair{1, 1}, std::pair{3, 2}, std::pair{40, 7}}) {
      doc.newMap(w, h, 0.5);
      QCOMPARE(doc.truth().geometry.width, w);
      QVERIFY(!renderFrame(doc, all, 0).image.isNull());
      doc.step(5);
    }
    QVERIFY(doc.simulation() != nullptr);  // 40 x 7 leaves room for the robot
    doc.setStarts({});
    QVERIFY(doc.pendingEdits());  // stepped: the edit waits for reset
    QVERIFY_THROWS_EXCEPTION(io::InputError, doc.reset());
    QVERIFY(doc.simulation() == nullptr);
    QVERIFY(doc.simulationError().find("robot") != std::string::npos);
    QCOMPARE(doc.step(3), 0);
    QVERIFY(!renderFrame(doc, all, 0).image.isNull());
    // A start inside an obstacle: the CLI's starts message names the robot.
    doc.setStarts(std::vector<StartPose>{{Vec2{10.0, 1.75}, 0.0}});
    QVERIFY(doc.simulation() != nullptr);
    QCOMPARE(doc.paint(Vec2{10.0, 1.75}, 1e9, Truth::Obstacle).size(), std::size_t{40 * 7});
    QVERIFY(doc.paint(Vec2{-1e12, 1e12}, 0.0, Truth::Free).empty());  // far outside: nothing
    QVERIFY(doc.simulation() == nullptr);
    QVERIFY2(doc.simulationError().find("robot") != std::string::npos,
             doc.simulationError().c_str());
    QVERIFY(!renderFrame(doc, all, 0).image.isNull());
  }

  // A map or a run over the memory budget is refused with the CLI's message, before anything
  // large is allocated; the budget is the document's and kept when it opens another file.
  void aSimulationOverTheMemoryBudgetIsRefused() {
    Document doc;
    doc.setMemoryBudget(1024);
    QVERIFY_THROWS_EXCEPTION(io::InputError, doc.open(kOffice));
    const std::uint64_t gib = std::uint64_t{1} << 30;
    doc.setMemoryBudget(gib);
    doc.open(kOffice);
    QCOMPARE(doc.memoryBudget(), gib);
    QVERIFY(doc.simulation() != nullptr);
    doc.setMemoryBudget(1024);
    QVERIFY_THROWS_EXCEPTION(io::InputError, doc.reset());
    QVERIFY(doc.simulation() == nullptr);
    QVERIFY2(doc.simulationError().find("more than the memory limit 1.00 KiB; raise the limit "
                                        "with --memory-limit SIZE") != std::string::npos,
             doc.simulationError().c_str());
  }

  // File > New is checked before the map is allocated: over the budget the document stays as it
  // was, with the CLI's message; within it the new map replaces it.
  void aNewMapOverTheMemoryBudgetIsRefusedBeforeItIsMade() {
    Document doc;
    doc.open(kOffice);
    const int width = doc.truth().geometry.width;
    const std::uint64_t revision = doc.revision();
    doc.setMemoryBudget(std::uint64_t{64} << 20);
    try {
      doc.newMap(20000, 20000, 0.05);  // 4e8 cells: gigabytes
      QFAIL("a new map over the memory budget was made");
    } catch (const io::InputError& e) {
      const std::string m = e.what();
      QVERIFY2(m.find("new map") != std::string::npos &&
                   m.find("20000 x 20000 cells") != std::string::npos &&
                   m.find("more than the memory limit 64") != std::string::npos &&
                   m.find("raise the limit with --memory-limit SIZE") != std::string::npos,
               m.c_str());
    }
    QCOMPARE(doc.truth().geometry.width, width);
    QCOMPARE(doc.revision(), revision);
    QVERIFY(doc.simulation() != nullptr);
    doc.newMap(100, 50, 0.1);
    QCOMPARE(doc.truth().geometry.width, 100);
    QVERIFY(doc.simulation() != nullptr);
  }

  // After steps, an edit waits for reset; reset runs the edited scenario from iteration 0.
  void editsWhileRunningTakeEffectOnReset() {
    Document doc;
    doc.open(kOffice);
    QCOMPARE(doc.step(5), 5);
    doc.setKey("robots.range", "3");
    QVERIFY(doc.pendingEdits());
    QCOMPARE(doc.simulation()->config().sensor_range, 2.0);
    doc.reset();
    QVERIFY(!doc.pendingEdits());
    QCOMPARE(doc.simulation()->iteration(), 0);
    QCOMPARE(doc.simulation()->config().sensor_range, 3.0);
    // A rejected value names the key as the scenario reader does and changes nothing.
    try {
      doc.setKey("robots.range", "-1", "test");
      QFAIL("a negative range was accepted");
    } catch (const io::InputError& e) {
      QVERIFY(std::string(e.what()).find("robots.range") != std::string::npos);
    }
    QCOMPARE(doc.scenario().config.sensor_range, 3.0);
  }

  // The studio's 200 iterations of the office scenario equal the library's and `discoverage run`'s:
  // belief and robot states bit for bit.
  void steppingEqualsLibraryAndCli() {
    Document doc;
    doc.open(kOffice);
    QCOMPARE(doc.step(200), 200);
    const Simulation& studio = *doc.simulation();

    const io::Scenario scenario = io::loadScenario(kOffice);
    auto made = makeSimulation(io::loadMap(scenario.map_path), scenario.config);
    QVERIFY(made.ok());
    Simulation& lib = *made.value();
    for (int i = 0; i < 200; ++i) lib.step();
    QVERIFY(studio.belief().knowledge() == lib.belief().knowledge());
    QVERIFY(samePositions(studio.trajectory(), lib.trajectory()));

    QTemporaryDir tmp;
    const io::RunOutputs cli = cliRun(kOffice, fs::path(tmp.path().toStdString()) / "run", 200);
    QCOMPARE(cli.robot_count, 1);
    QCOMPARE(cli.trajectory.size(), studio.trajectory().size());
    QVERIFY(samePositions(cli.trajectory, studio.trajectory()));
    const BeliefMap replayed =
        replayBelief(doc.truth(), scenario.config.sensor_range, scenario.config.robot_radius,
                     cli.trajectory, cli.robot_count, 200);
    QVERIFY(replayed.knowledge() == studio.belief().knowledge());
  }

  // An edited scenario saved by the studio reads back as the same scenario, and `discoverage run`
  // of it gives the trajectories of the studio's own simulation.
  void savedScenarioRunsIdenticallyUnderTheCli() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.path().toStdString();
    Document doc;
    doc.open(kOffice);
    QVERIFY(!doc.paint(Vec2{6.0, 3.0}, 0.4, Truth::Obstacle).empty());
    std::vector<StartPose> starts = doc.starts();
    starts.push_back({Vec2{18.0, 5.0}, 2.0});
    doc.setStarts(starts);
    doc.setKey("strategy.theta", "0.4");
    doc.setKey("seed", "7");
    QVERIFY(doc.simulation() != nullptr);
    doc.saveScenario(dir / "edited.yaml");
    QVERIFY(fs::exists(dir / "edited_map.yaml"));
    QVERIFY(fs::exists(dir / "edited_map.pgm"));
    QVERIFY(!doc.mapModified());

    Document back;
    back.open(dir / "edited.yaml");
    QVERIFY(back.truth().cells == doc.truth().cells);
    QVERIFY(back.truth().geometry == doc.truth().geometry);
    QCOMPARE(back.scenarioText(dir), doc.scenarioText(dir));
    QCOMPARE(back.starts(), starts);
    // The map alone (ROS YAML + PGM) opens as a map with the default configuration.
    Document map_only;
    map_only.open(dir / "edited_map.yaml");
    QCOMPARE(map_only.source(), SourceKind::Map);
    QVERIFY(map_only.truth().cells == doc.truth().cells);
    QVERIFY(map_only.simulation() != nullptr);

    QCOMPARE(doc.step(150), 150);
    const io::RunOutputs cli = cliRun(dir / "edited.yaml", dir / "run", 150);
    QCOMPARE(cli.robot_count, 2);
    QVERIFY(samePositions(cli.trajectory, doc.simulation()->trajectory()));
    QVERIFY(doc.step(0) == 0);
  }

  // A bad file is reported with the message `discoverage run` prints, and the studio goes on with
  // what it had.
  void badFileShowsTheCliMessage() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.path().toStdString();
    const fs::path bad_map = dir / "bad.txt";
    std::ofstream(bad_map) << "resolution 0.1\n#..#\n#.x#\n";
    const fs::path bad_scenario = dir / "bad.yaml";
    std::ofstream(bad_scenario) << "map: ../nowhere/office.txt\nrobots:\n  range: -2\n";

    MainWindow window;
    QStringList shown;
    window.setErrorHandler([&shown](const QString& m) { shown << m; });
    QVERIFY(window.openPath(q(kOffice)));
    window.stepNow(3);
    const std::uint64_t before = window.document().revision();

    const ProcessResult map_cli =
        runProgram(DISCOVERAGE_CLI, {"run", "--map", q(bad_map), "--quiet", "--out", q(dir / "x")});
    QCOMPARE(map_cli.exit_code, 2);
    QVERIFY(!window.openPath(q(bad_map)));
    QCOMPARE(shown.size(), 1);
    QCOMPARE("discoverage: error: " + shown.back() + "\n", map_cli.err);

    const ProcessResult sc_cli =
        runProgram(DISCOVERAGE_CLI, {"run", q(bad_scenario), "--quiet", "--out", q(dir / "y")});
    QCOMPARE(sc_cli.exit_code, 2);
    QVERIFY(!window.openPath(q(bad_scenario)));
    QCOMPARE(shown.size(), 2);
    QCOMPARE("discoverage: error: " + shown.back() + "\n", sc_cli.err);
    QVERIFY(shown.back().contains("robots.range"));

    QVERIFY(!window.openPath(q(dir / "missing.txt")));
    QVERIFY(!window.openPath(q(dir)));  // a directory without summary.json
    QCOMPARE(shown.size(), 4);

    // Unchanged, and it still runs.
    QCOMPARE(window.document().revision(), before);
    QCOMPARE(window.document().simulation()->iteration(), 3);
    window.stepNow(2);
    QCOMPARE(window.document().simulation()->iteration(), 5);
  }

  // The studio's export of a run is what `discoverage run` writes: metrics.csv and
  // trajectories.csv byte for byte, summary.json apart from the wall time.
  void exportedRunEqualsTheCliOutputs() {
    QTemporaryDir tmp;
    const fs::path dir = tmp.path().toStdString();
    Document doc;
    doc.open(kOffice);
    doc.setKey("limits.max_iterations", "90");
    doc.step(1000);
    QCOMPARE(doc.simulation()->iteration(), 90);
    doc.writeRun(dir / "studio");
    cliRun(kOffice, dir / "cli", 90);
    const auto text = [](const fs::path& p) {
      std::ifstream in(p);
      return std::string(std::istreambuf_iterator<char>(in), {});
    };
    for (const char* name : {"metrics.csv", "trajectories.csv"}) {
      const std::string a = text(dir / "studio" / name);
      QVERIFY(a.size() > 1000);
      QVERIFY2(a == text(dir / "cli" / name), name);
    }
    // summary.json: equal once the wall time is left out.
    const auto withoutVarying = [&](const fs::path& p) {
      std::string s = text(p);
      for (const char* key : {"\"wall_time_s\""}) {
        const std::size_t at = s.find(key);
        if (at != std::string::npos) s.erase(at, s.find_first_of(",\n}", at) - at);
      }
      return s;
    };
    const std::string studio_summary = withoutVarying(dir / "studio" / "summary.json");
    QVERIFY(studio_summary.size() > 200);
    QCOMPARE(studio_summary, withoutVarying(dir / "cli" / "summary.json"));
  }

  // A run directory written by `discoverage run` opens and replays that run.
  void runDirectoryReplaysTheRun() {
    QTemporaryDir tmp;
    const fs::path dir = fs::path(tmp.path().toStdString()) / "run";
    const io::RunOutputs cli = cliRun(kOffice, dir, 120);
    Document doc;
    doc.open(dir);
    QCOMPARE(doc.source(), SourceKind::RunDirectory);
    doc.step(1000);
    QVERIFY(samePositions(cli.trajectory, doc.simulation()->trajectory()));
  }

  // Every layer toggles on a stepped three-robot state without a crash, and the picture holds the
  // frontier and robot colours of the render layer.
  void everyLayerTogglesAndTheFrameShowsTheState() {
    MainWindow window;
    window.setErrorHandler([](const QString& m) { QFAIL(qPrintable(m)); });
    window.resize(1200, 800);
    QVERIFY(window.openPath(q(kOffice)));
    window.document().setKey("robots.count", "3");
    window.resetSimulation();
    window.stepNow(60);
    window.selectRobot(1);
    QCOMPARE(window.document().simulation()->robotCount(), 3);
    for (int i = 0; i < kLayerCount; ++i) {
      const auto layer = static_cast<Layer>(i);
      const bool was = window.layers()[layer];
      window.setLayer(layer, !was);
      QVERIFY(!window.currentFrame().image.isNull());
      window.setLayer(layer, was);
    }
    for (int i = 0; i < kLayerCount; ++i)
      window.setLayer(static_cast<Layer>(i), i != static_cast<int>(Layer::Truth));
    const QImage all = window.currentFrame().image;
    QVERIFY(all.width() > 400 && all.height() > 200);
    QVERIFY(countPixels(all, render::colours::kFrontier) > 20);
    for (int r = 0; r < 3; ++r)
      QVERIFY(countPixels(all, render::toHex(render::robotColour(r))) > 20);

    // While playing, the partition and frontiers come from the last step's fields: the same robots'
    // colours, drawn without a new search.
    const Frame fast = renderFrame(window.document(), window.layers(), -1, 1600, false);
    QCOMPARE(fast.image.size(), all.size());
    for (int r = 0; r < 3; ++r)
      QVERIFY(countPixels(fast.image, render::toHex(render::robotColour(r))) > 20);

    // The truth layer shows obstacles the team has not seen yet: more black pixels.
    const int seen = countPixels(all, render::colours::kObstacle);
    window.setLayer(Layer::Truth, true);
    QVERIFY(countPixels(window.currentFrame().image, render::colours::kObstacle) > seen);
    // ... and no unknown cells (the legend below the map still has its grey swatch).
    QCOMPARE(countPixels(window.currentFrame().image, render::colours::kUnknown,
                         mapArea(window.currentFrame())),
             0);

    // The selected-robot layers draw robot 2's colour over a picture without the partition tint.
    for (int i = 0; i < kLayerCount; ++i) window.setLayer(static_cast<Layer>(i), false);
    const int plain =
        countPixels(window.currentFrame().image, render::toHex(render::robotColour(1)));
    window.setLayer(Layer::StarTransform, true);
    QVERIFY(countPixels(window.currentFrame().image, render::toHex(render::robotColour(1))) >
            plain);
  }

  // The chart of the selected robot's objective H(δ): discoverage and discoverage-endgame (on its
  // own distance scale) have one, MinDist has none and the chart says so.
  void objectiveChartOfTheSelectedRobot() {
    MainWindow window;
    window.setErrorHandler([](const QString& m) { QFAIL(qPrintable(m)); });
    QVERIFY(window.openPath(q(kOffice)));
    Document& doc = window.document();
    auto* chart = window.findChild<QLabel*>("objective");
    QVERIFY(chart != nullptr);
    for (const char* name : {"discoverage", "discoverage-endgame", "mindist"}) {
      doc.setKey("strategy", name);
      doc.reset();  // an edit after steps waits for a reset
      QCOMPARE(doc.step(5), 5);
      window.selectRobot(-1);
      QVERIFY(chart->pixmap().isNull());
      window.selectRobot(0);
      const bool has_objective = std::string_view(name) != "mindist";
      QCOMPARE(!chart->pixmap().isNull(), has_objective);
      QCOMPARE(chart->text().contains("this strategy has none"), !has_objective);
    }
  }

  // The mouse tools of the window: a brush stroke and a placed robot are undoable commands, a
  // click with the pan tool selects the robot under it.
  void mouseEditsGoThroughTheUndoStack() {
    MainWindow window;
    window.setErrorHandler([](const QString& m) { QFAIL(qPrintable(m)); });
    window.resize(1200, 800);
    window.show();
    QVERIFY(window.openPath(q(kOffice)));
    QApplication::processEvents();
    Document& doc = window.document();
    MapView* view = window.mapView();
    const auto widgetAt = [&](Vec2 p) {
      return view->toWidget(window.currentFrame().toPixel(p)).toPoint();
    };
    const Cell target = doc.truth().geometry.cellAt(Vec2{10.0, 5.0});
    QCOMPARE(doc.truth().cells.at(target), Truth::Free);

    window.setTool(Tool::Obstacle);
    QTest::mousePress(view, Qt::LeftButton, {}, widgetAt(Vec2{10.0, 5.0}));
    QTest::mouseMove(view, widgetAt(Vec2{10.5, 5.0}));
    QTest::mouseRelease(view, Qt::LeftButton, {}, widgetAt(Vec2{11.0, 5.0}));
    QCOMPARE(window.undoStack().count(), 1);
    QCOMPARE(doc.truth().cells.at(target), Truth::Obstacle);
    QCOMPARE(doc.truth().cells.at(doc.truth().geometry.cellAt(Vec2{11.0, 5.0})), Truth::Obstacle);
    window.undoStack().undo();
    QCOMPARE(doc.truth().cells.at(target), Truth::Free);

    window.setTool(Tool::Robot);
    QTest::mouseClick(view, Qt::LeftButton, {}, widgetAt(Vec2{15.0, 5.0}));
    QCOMPARE(doc.starts().size(), std::size_t{2});
    QVERIFY(std::abs(doc.starts()[1].position.x - 15.0) < 0.1);
    QCOMPARE(doc.simulation()->robotCount(), 2);
    // Dragging it moves its start.
    QTest::mousePress(view, Qt::LeftButton, {}, widgetAt(doc.starts()[1].position));
    QTest::mouseMove(view, widgetAt(Vec2{16.0, 4.0}));
    QTest::mouseRelease(view, Qt::LeftButton, {}, widgetAt(Vec2{16.0, 4.0}));
    QVERIFY(std::abs(doc.starts()[1].position.x - 16.0) < 0.1);
    // Shift+drag turns it toward the mouse without moving it; undo turns it back.
    const double heading_before = doc.starts()[1].heading;
    const Vec2 at = doc.starts()[1].position;
    const Vec2 above{at.x, at.y + 2.0};
    QTest::mousePress(view, Qt::LeftButton, Qt::ShiftModifier, widgetAt(at));
    QTest::mouseMove(view, widgetAt(above));
    QTest::mouseRelease(view, Qt::LeftButton, Qt::ShiftModifier, widgetAt(above));
    QVERIFY(std::abs(doc.starts()[1].heading - std::numbers::pi / 2) < 0.05);
    QVERIFY(doc.starts()[1].position == at);
    QCOMPARE(window.undoStack().undoText(), QString("rotate robot"));
    window.undoStack().undo();
    QCOMPARE(doc.starts()[1].heading, heading_before);
    window.undoStack().undo();
    QVERIFY(std::abs(doc.starts()[1].position.x - 15.0) < 0.1);
    window.undoStack().undo();
    QCOMPARE(doc.starts().size(), std::size_t{1});

    window.setTool(Tool::Pan);
    QCOMPARE(window.selectedRobot(), -1);
    QTest::mouseClick(view, Qt::LeftButton, {}, widgetAt(doc.simulation()->robots()[0].position));
    QCOMPARE(window.selectedRobot(), 0);
  }

  // Limited communication: the selected robot's own map, the links in range and its last heard
  // positions are layers. Out of range from the start, a robot's own map lacks what the others
  // saw: more unknown cells than the union; in range, the links are drawn in their colour.
  void limitedCommunicationLayers() {
    MainWindow window;
    window.setErrorHandler([](const QString& m) { QFAIL(qPrintable(m)); });
    window.resize(1200, 800);
    QVERIFY(window.openPath(q(kOffice)));
    Document& doc = window.document();
    doc.setKey("robots.count", "3");
    doc.setKey("comm.model", "limited");
    doc.setKey("comm.range", "0.05");
    window.resetSimulation();
    QVERIFY(doc.simulation() != nullptr && doc.simulation()->knowledge() != nullptr);
    window.stepNow(80);
    window.selectRobot(0);
    for (int i = 0; i < kLayerCount; ++i) window.setLayer(static_cast<Layer>(i), false);
    const Frame unionFrame = window.currentFrame();
    const int union_unknown =
        countPixels(unionFrame.image, render::colours::kUnknown, mapArea(unionFrame));
    window.setLayer(Layer::OwnMap, true);
    const Frame own = window.currentFrame();
    QVERIFY(countPixels(own.image, render::colours::kUnknown, mapArea(own)) > union_unknown);
    window.setLayer(Layer::Heard, true);
    QVERIFY(!window.currentFrame().image.isNull());

    doc.setKey("comm.range", "inf");
    window.resetSimulation();
    window.stepNow(20);
    window.setLayer(Layer::Links, false);
    QCOMPARE(countPixels(window.currentFrame().image, render::colours::kLink,
                         mapArea(window.currentFrame())),
             0);
    window.setLayer(Layer::Links, true);
    QVERIFY(countPixels(window.currentFrame().image, render::colours::kLink,
                        mapArea(window.currentFrame())) > 10);
  }

  // Step N runs on the timer: the event loop turns while it steps, and it stops after N iterations
  // with the state of N synchronous steps.
  void stepNRunsOnTheTimer() {
    MainWindow window;
    window.setErrorHandler([](const QString& m) { QFAIL(qPrintable(m)); });
    QVERIFY(window.openPath(q(kOffice)));
    window.runBatch(600);
    QVERIFY(window.busy());
    std::vector<int> seen;
    for (int k = 0; k < 60000 && window.busy(); ++k) {
      QTest::qWait(1);
      seen.push_back(window.shownIteration());  // the simulation itself belongs to the worker
    }
    QVERIFY(!window.busy());
    QCOMPARE(window.document().simulation()->iteration(), 600);
    QVERIFY(std::any_of(seen.begin(), seen.end(), [](int i) { return i > 0 && i < 600; }));
    Document sync;
    sync.open(kOffice);
    sync.step(600);
    QVERIFY(samePositions(sync.simulation()->trajectory(),
                          window.document().simulation()->trajectory()));
  }

  // The SVG of the view holds the map picture and, as vectors, every overlay that is on.
  void svgExportHasEveryOverlay() {
    MainWindow window;
    window.setErrorHandler([](const QString& m) { QFAIL(qPrintable(m)); });
    QVERIFY(window.openPath(q(kOffice)));
    window.stepNow(40);
    Document& doc = window.document();
    LayerSet none;
    for (int i = 0; i < kLayerCount; ++i) none.set(static_cast<Layer>(i), false);
    const QByteArray bare = renderViewSvg(doc, none, 0);
    const Frame frame = renderFrame(doc, none, 0);
    QVERIFY(bare.contains("<svg"));
    QVERIFY(bare.contains("<image"));
    QVERIFY(bare.contains(QString("viewBox=\"0 0 %1 %2\"")
                              .arg(frame.image.width())
                              .arg(frame.image.height())
                              .toUtf8()));
    for (Layer layer : {Layer::Frontiers, Layer::Headings, Layer::Distance, Layer::StarTransform,
                        Layer::Directions}) {
      LayerSet one = none;
      one.set(layer, true);
      const QByteArray svg = renderViewSvg(doc, one, 0);
      QVERIFY2(svg.count('<') > bare.count('<') + 10, layerName(layer).data());
    }
  }

  // The headless mode writes a picture of the window and exits 0; bad input exits 2 with the
  // message.
  void headlessScreenshot() {
    QTemporaryDir tmp;
    const QString png = tmp.filePath("studio.png");
    const ProcessResult ok =
        runProgram(DISCOVERAGE_STUDIO, {q(kOffice), "--steps", "40", "--screenshot", png,
                                        "--select-robot", "1", "--size", "1500x900"});
    QCOMPARE(ok.exit_code, 0);
    QImage shot(png);
    QCOMPARE(shot.size(), QSize(1500, 900));
    QVERIFY(countPixels(shot, render::colours::kFrontier) > 0);

    const QString bad = tmp.filePath("bad.txt");
    std::ofstream(bad.toStdString()) << "not a map\n";
    const ProcessResult fail =
        runProgram(DISCOVERAGE_STUDIO, {bad, "--screenshot", tmp.filePath("x.png")});
    QCOMPARE(fail.exit_code, 2);
    QVERIFY2(fail.err.contains("discoverage-studio: error: " + bad + ":1:"), qPrintable(fail.err));
    QVERIFY(!QFile::exists(tmp.filePath("x.png")));
  }
};

QTEST_MAIN(StudioTest)
#include "studio_test.moc"
