#pragma once
// The studio's main window: menus and tool bar (open, recent files, save, export, run controls,
// edit tools, layers), the map view, the settings panel, the progress and objective charts and the
// status bar. It owns the document and the undo stack and wires them to the widgets; everything
// it shows is computed by the libraries (see document.hpp and frame.hpp).

#include <QMainWindow>
#include <QTimer>
#include <QUndoStack>
#include <atomic>
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include "document.hpp"
#include "frame.hpp"

class QAction;
class QLabel;
class QMenu;
class QSpinBox;
class QDoubleSpinBox;

namespace dc::studio {

class MapView;
class ParameterPanel;

enum class Tool : std::uint8_t { Pan, Obstacle, Erase, Robot };

class MainWindow final : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document& document() { return doc_; }
  QUndoStack& undoStack() { return undo_; }
  MapView* mapView() { return view_; }

  /// Opens a map, scenario or run directory; false (after reporting the message) on a bad file,
  /// the document is then unchanged.
  bool openPath(const QString& path);
  /// Where error messages go: a modal dialog by default; tests and the headless mode replace it.
  void setErrorHandler(std::function<void(const QString&)> handler) {
    report_error_ = std::move(handler);
  }

  void setLayer(Layer layer, bool on);
  const LayerSet& layers() const { return layers_; }
  /// Robot whose fields the selected-robot layers and the objective chart show (-1 = none).
  void selectRobot(int robot);
  int selectedRobot() const { return selected_; }
  void setTool(Tool tool);

  /// Synchronous steps (the headless mode and tests); the window's buttons step on a timer.
  void stepNow(int iterations);
  /// Steps `iterations` on the timer, as the Step N button does (the window stays responsive).
  void runBatch(int iterations) { setPlaying(true, iterations); }
  /// Whether the timer is stepping (Play, Step N or Run to end), or a step is still running.
  bool busy() const { return timer_.isActive() || worker_.joinable(); }
  /// The iteration the window shows (the simulation's after the last finished step); unlike
  /// document().simulation()->iteration() it may be read while a step runs.
  int shownIteration() const { return shown_iteration_; }
  /// Rebuilds the simulation from the scenario; reports a rejected configuration.
  void resetSimulation();
  /// Shows the document's settings in the panel again (after changing them through document()).
  void reloadSettings();
  /// Re-renders the view, the charts and the status bar.
  void refresh();
  /// Plays `frames` iterations one per frame as Play does (step, render, paint the window) and
  /// returns each frame's wall time [ms]: the studio's frame-rate figure. Stops early when the run
  /// ends.
  /// `stepping_ms`, when given, receives the total time spent in the simulation steps [ms].
  std::vector<double> timeFrames(int frames, double* stepping_ms = nullptr);
  /// The last rendered picture of the map view.
  const Frame& currentFrame() const;

 private:
  void buildActions();
  void buildDocks();
  void reportError(const QString& message);
  void documentReplaced();
  void setKey(const QString& key, const QString& value);
  void updateStatus(double ms_per_iteration);
  void updateCharts();
  void tick();
  /// The worker's steps are done: takes their result (in the window's thread) and draws.
  void stepsDone(std::uint64_t worker);
  /// Waits for a running step to end and takes its result: before anything reads or changes the
  /// document while Play, Step N or Run to end is on (the simulation steps in a worker thread).
  void settle();
  /// Starts or stops the timer. `batch` > 0: step that many iterations (Step N, Run to end) as fast
  /// as the tick budget allows, drawing a few frames a second; 0: play `per_frame_` per frame.
  void setPlaying(bool playing, int batch = 0);
  void addRecent(const QString& path);
  void rebuildRecentMenu();

  // Edit tools, from the map view's mouse signals [m].
  void pressed(Vec2 p, Qt::MouseButton button, Qt::KeyboardModifiers modifiers);
  void dragged(Vec2 p);
  void released(Vec2 p);
  void rotateSelected(double by);
  void deleteSelected();

  // File actions.
  void newMap();
  void openDialog();
  void saveScenarioDialog();
  void saveMapDialog();
  void exportPicture();
  void exportRun();

  Document doc_;
  QUndoStack undo_;
  LayerSet layers_;
  int selected_ = -1;
  Tool tool_ = Tool::Pan;

  MapView* view_ = nullptr;
  ParameterPanel* panel_ = nullptr;
  QLabel* progress_chart_ = nullptr;
  QLabel* objective_chart_ = nullptr;
  QLabel* robot_info_ = nullptr;
  QLabel* status_run_ = nullptr;
  QLabel* status_cursor_ = nullptr;
  QSpinBox* per_frame_ = nullptr;
  QSpinBox* step_n_ = nullptr;
  QDoubleSpinBox* brush_ = nullptr;
  QAction* play_action_ = nullptr;
  std::vector<QAction*> layer_actions_;
  std::vector<QAction*> tool_actions_;
  QMenu* recent_menu_ = nullptr;

  render::MapCellCache cells_;  // the view's map cells as last drawn
  QTimer timer_;
  int batch_left_ = 0;      // iterations left of Step N / Run to end; 0 = playing (or stopped)
  bool animating_ = false;  // timeFrames() is playing
  double last_ms_per_iteration_ = 0.0;
  std::chrono::steady_clock::time_point last_chart_;
  std::chrono::steady_clock::time_point last_draw_;

  // An edit in progress (a brush stroke or a robot drag).
  std::vector<CellChange> stroke_;
  bool stroking_ = false;
  std::vector<StartPose> drag_before_;
  int dragging_ = -1;
  int rotating_ = -1;  // a start turned by Shift+drag with the Robot tool

  // The simulation steps in `worker_` (Play, Step N, Run to end), so that the window answers
  // input while it runs; the window's thread touches the document only when no step runs.
  std::thread worker_;
  std::uint64_t worker_id_ = 0;  // of the latest worker: a late stepsDone of an older one is stale
  int worker_done_ = 0;        // iterations the worker ran (read after join)
  double worker_ms_ = 0.0;     // their wall time [ms]
  int shown_iteration_ = 0;

  std::function<void(const QString&)> report_error_;
};

}  // namespace dc::studio
