// discoverage-studio: the interactive program, and its headless mode for documentation and checks:
//   discoverage-studio [SCENARIO|MAP|RUN_DIR] --steps N --screenshot FILE.png [--layers a,b,...]
//                      [--select-robot K] [--size WxH]
// opens the window (QT_QPA_PLATFORM=offscreen works), steps N iterations, writes the window's
// picture and exits 0; bad input exits 2 with the message the CLI prints.
#include <QApplication>
#include <QCommandLineParser>
#include <QPixmap>
#include <QRegularExpression>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "main_window.hpp"
#include "map_view.hpp"

namespace {

int fail(const QString& message) {
  std::cerr << "discoverage-studio: error: " << message.toStdString() << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("discoverage-studio");
  QCommandLineParser parser;
  parser.setApplicationDescription("Watch, steer and edit DisCoverage explorations.");
  parser.addHelpOption();
  parser.addPositionalArgument("input",
                               "a map (.yaml/.txt), a scenario (.yaml) or a run directory");
  const QCommandLineOption steps({"n", "steps"}, "iterations to step before the screenshot", "N",
                                 "0");
  const QCommandLineOption shot("screenshot", "write the window's picture to FILE.png and exit",
                                "FILE");
  const QCommandLineOption layers("layers",
                                  "layers to show, comma separated (replaces the default set): "
                                  "truth, frontiers, partition, disks, trajectories, headings, "
                                  "distance, star, directions, own-map, links, heard",
                                  "LIST");
  const QCommandLineOption robot("select-robot",
                                 "select robot K (1-based) for the selected-robot layers", "K");
  const QCommandLineOption size("size", "window size in pixels", "WxH", "1400x860");
  const QCommandLineOption time_frames("time-frames",
                                       "play N iterations one per frame as Play does, print "
                                       "the frame times and exit",
                                       "N");
  const QCommandLineOption set("set",
                               "set a scenario key before running, as `discoverage run --set` "
                               "(repeatable), e.g. robots.count=3",
                               "KEY=VALUE");
  const QCommandLineOption memory_limit(
      "memory-limit",
      "refuse a simulation whose estimated memory exceeds SIZE, e.g. 4G or 512M (default: 75 % "
      "of physical memory), as `discoverage run --memory-limit`",
      "SIZE");
  parser.addOptions({steps, shot, layers, robot, size, time_frames, set, memory_limit});
  parser.process(app);

  dc::studio::MainWindow window;
  const bool headless = parser.isSet(shot);
  // Headless, a message goes to stderr with exit code 2 instead of a dialog.
  QString error;
  const QRegularExpressionMatch wh =
      QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(size));
  if (!wh.hasMatch()) return fail("--size: expected WxH, got '" + parser.value(size) + "'");
  window.resize(wh.captured(1).toInt(), wh.captured(2).toInt());

  if (parser.isSet(memory_limit)) {
    try {
      window.document().setMemoryBudget(
          dc::io::parseMemorySize(parser.value(memory_limit).toStdString(), "--memory-limit"));
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(dc::studio::cliMessage(e)));
    }
  }

  QStringList inputs = parser.positionalArguments();
  if (inputs.size() > 1)
    return fail("expected at most one input, got " + QString::number(inputs.size()));
  // Without an input, the bundled office scenario, as `discoverage run` does.
  const char* data_env = std::getenv("DISCOVERAGE_DATA_DIR");
  const std::filesystem::path office =
      std::filesystem::path(data_env ? data_env : DISCOVERAGE_DATA_DIR) / "scenarios" /
      "office.yaml";
  if (inputs.isEmpty() && std::filesystem::exists(office))
    inputs << QString::fromStdString(office.string());
  const bool batch = headless || parser.isSet(time_frames);
  if (batch) window.setErrorHandler([&error](const QString& message) { error = message; });
  if (!inputs.isEmpty() && !window.openPath(inputs.front()) && batch) return fail(error);
  for (const QString& kv : parser.values(set)) {
    const qsizetype eq = kv.indexOf('=');
    if (eq <= 0)
      return fail("--set: expected KEY=VALUE, e.g. robots.unicycle.turn_rate=0.8, got '" + kv +
                  "'");
    try {
      window.document().setKey(kv.left(eq).toStdString(), kv.mid(eq + 1).toStdString(), "--set");
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(dc::studio::cliMessage(e)));
    }
  }
  if (!parser.values(set).isEmpty()) {
    window.reloadSettings();
    window.resetSimulation();
    if (window.document().simulation() == nullptr && batch)
      return fail(QString::fromStdString(window.document().simulationError()));
  }
  if (parser.isSet(layers)) {
    for (int i = 0; i < dc::studio::kLayerCount; ++i)
      window.setLayer(static_cast<dc::studio::Layer>(i), false);
    for (const QString& name : parser.value(layers).split(',', Qt::SkipEmptyParts)) {
      const auto layer = dc::studio::parseLayer(name.trimmed().toStdString());
      if (!layer) return fail("--layers: unknown layer '" + name + "'");
      window.setLayer(*layer, true);
    }
  }
  bool ok = true;
  const int n = parser.value(steps).toInt(&ok);
  if (!ok || n < 0)
    return fail("--steps: expected a number >= 0, got '" + parser.value(steps) + "'");
  if (parser.isSet(robot)) {
    const int k = parser.value(robot).toInt(&ok);
    if (!ok || k < 1) return fail("--select-robot: expected a robot number >= 1");
    window.selectRobot(k - 1);
  }
  window.show();
  if (n > 0) window.stepNow(n);
  if (parser.isSet(time_frames)) {
    const int frames = parser.value(time_frames).toInt(&ok);
    if (!ok || frames < 1) return fail("--time-frames: expected a number >= 1");
    QApplication::processEvents();
    double stepping = 0.0;
    std::vector<double> ms = window.timeFrames(frames, &stepping);
    if (ms.empty()) return fail("--time-frames: the run has already ended");
    std::sort(ms.begin(), ms.end());
    double sum = 0.0;
    for (double m : ms) sum += m;
    const double mean = sum / static_cast<double>(ms.size());
    std::printf(
        "%zu frames (one iteration each): mean %.2f ms (%.1f frames/s), median %.2f ms, p95 %.2f "
        "ms, max %.2f ms; stepping %.2f ms of the mean\n",
        ms.size(), mean, 1000.0 / mean, ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.back(),
        stepping / static_cast<double>(ms.size()));
    if (!headless) return 0;
  }
  if (!headless) return QApplication::exec();

  window.refresh();
  QApplication::processEvents();
  window.mapView()->fit();
  QApplication::processEvents();
  const QPixmap picture = window.grab();
  if (!picture.save(parser.value(shot), "PNG"))
    return fail(parser.value(shot) + ": could not be written");
  return 0;
}
