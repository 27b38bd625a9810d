// discoverage-studio: the interactive program, and its headless mode for documentation and checks:
//   discoverage-studio [SCENARIO|MAP|RUN_DIR] --steps N --screenshot FILE.png [--layers a,b,...]
//                      [--select-robot K] [--size WxH]
// opens the window (QT_QPA_PLATFORM=offscreen works), steps N iterations, writes the window's
// picture and exits 0; bad input exits 2 with the message the CLI prints.
#include <iostream>

#include <QApplication>
#include <QCommandLineParser>
#include <QPixmap>
#include <QRegularExpression>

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
  parser.addPositionalArgument("input", "a map (.yaml/.txt), a scenario (.yaml) or a run directory");
  const QCommandLineOption steps({"n", "steps"}, "iterations to step before the screenshot", "N", "0");
  const QCommandLineOption shot("screenshot", "write the window's picture to FILE.png and exit", "FILE");
  const QCommandLineOption layers("layers", "layers to show, comma separated (replaces the default set): "
                                            "truth, frontiers, partition, disks, trajectories, headings, "
                                            "distance, star, directions", "LIST");
  const QCommandLineOption robot("select-robot", "select robot K (1-based) for the selected-robot layers", "K");
  const QCommandLineOption size("size", "window size in pixels", "WxH", "1400x860");
  parser.addOptions({steps, shot, layers, robot, size});
  parser.process(app);

  dc::studio::MainWindow window;
  const bool headless = parser.isSet(shot);
  // Headless, a message goes to stderr with exit code 2 instead of a dialog.
  QString error;
  if (headless) window.setErrorHandler([&error](const QString& message) { error = message; });
  const QRegularExpressionMatch wh = QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(size));
  if (!wh.hasMatch()) return fail("--size: expected WxH, got '" + parser.value(size) + "'");
  window.resize(wh.captured(1).toInt(), wh.captured(2).toInt());

  const QStringList inputs = parser.positionalArguments();
  if (inputs.size() > 1) return fail("expected at most one input, got " + QString::number(inputs.size()));
  if (!inputs.isEmpty()) {
    if (!window.openPath(inputs.front()) && headless) return fail(error);
  }
  if (parser.isSet(layers)) {
    for (int i = 0; i < dc::studio::kLayerCount; ++i) window.setLayer(static_cast<dc::studio::Layer>(i), false);
    for (const QString& name : parser.value(layers).split(',', Qt::SkipEmptyParts)) {
      const auto layer = dc::studio::parseLayer(name.trimmed().toStdString());
      if (!layer) return fail("--layers: unknown layer '" + name + "'");
      window.setLayer(*layer, true);
    }
  }
  bool ok = true;
  const int n = parser.value(steps).toInt(&ok);
  if (!ok || n < 0) return fail("--steps: expected a number >= 0, got '" + parser.value(steps) + "'");
  if (parser.isSet(robot)) {
    const int k = parser.value(robot).toInt(&ok);
    if (!ok || k < 1) return fail("--select-robot: expected a robot number >= 1");
    window.selectRobot(k - 1);
  }
  window.show();
  if (n > 0) window.stepNow(n);
  if (!headless) return QApplication::exec();

  window.refresh();
  QApplication::processEvents();
  window.mapView()->fit();
  QApplication::processEvents();
  const QPixmap picture = window.grab();
  if (!picture.save(parser.value(shot), "PNG")) return fail(parser.value(shot) + ": could not be written");
  return 0;
}
