#pragma once
// The studio's document: what is being explored (a truth map and a scenario) and the simulation
// that explores it. No widgets and no Qt: the main window, the undo commands and the tests drive
// it through this interface, and everything it computes comes from the libraries.
//
// Edits (cells, robot starts, scenario keys) change the scenario; the simulation is rebuilt from it
// by reset(). While the simulation is still at iteration 0 every edit resets it at once, so what is
// drawn is what will run; later edits are pending until the next reset() (issue 18, "Run").

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/io/memory_budget.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc::studio {

/// What the document was opened from.
enum class SourceKind : std::uint8_t { New, Map, Scenario, RunDirectory };

/// One cell changed by an edit: its flat index and the values before and after.
struct CellChange {
  int index = 0;
  Truth before = Truth::Free;
  Truth after = Truth::Free;
};

/// A robot's start pose.
struct StartPose {
  Vec2 position;         ///< [m]
  double heading = 0.0;  ///< [rad]
  friend bool operator==(const StartPose&, const StartPose&) = default;
};

class Document {
 public:
  /// An empty 10 m x 10 m map at 0.1 m cells with one robot in its centre.
  Document();

  /// Opens a map (.yaml with an `image:` key, or .txt), a scenario (.yaml, or a run's
  /// summary.json) or a run directory written by `discoverage run` (its summary.json's
  /// configuration is simulated again: runs are deterministic, so this replays it). A map alone
  /// gets the default configuration (one robot at a random seeded start). Throws io::InputError
  /// with the CLI's message ("file:line: key: what"); the document is then unchanged.
  void open(const std::filesystem::path& path);
  /// An empty (all free) map of width x height cells of `resolution` [m], origin (0, 0), with one
  /// robot in its centre. Throws io::InputError, before anything is allocated, when a run on it
  /// would exceed memoryBudget(); the document is then unchanged. Contract: width, height >= 1
  /// and resolution > 0.
  void newMap(int width, int height, double resolution);

  /// The memory a simulation may need [bytes] (0 = no limit; by default a share of physical
  /// memory, as `discoverage run`): open() checks a map's declared size and reset() the loaded map
  /// against it, refusing with the CLI's message. Kept by open().
  void setMemoryBudget(std::uint64_t bytes) { memory_budget_ = bytes; }
  std::uint64_t memoryBudget() const { return memory_budget_; }

  SourceKind source() const { return source_; }
  /// The file or directory the document was opened from (empty for a new map).
  const std::filesystem::path& sourcePath() const { return source_path_; }
  const io::Scenario& scenario() const { return scenario_; }
  const TruthMap& truth() const { return truth_; }
  /// The ground truth as a fully known belief (Void and Obstacle known as obstacle), for drawing
  /// the truth with the belief's colours. Built on first use after a map change, then cached.
  const BeliefMap& truthAsBelief() const;
  /// Whether the map differs from scenario().map_path's file (edited, or never saved).
  bool mapModified() const { return map_modified_; }

  // ---- configuration ----
  /// Sets one scenario key by its dotted name and YAML value text, with the scenario file's
  /// checks (io::setScenarioKey); `where` names the source in messages. Throws io::InputError
  /// and leaves the scenario unchanged on a bad value.
  void setKey(std::string_view key, std::string_view value, std::string_view where = "studio");

  // ---- edits ----
  /// Sets every cell whose centre lies within `radius` [m] of `centre` (at least the cell holding
  /// `centre`) to `value`; returns the cells that changed (empty: nothing changed).
  std::vector<CellChange> paint(Vec2 centre, double radius, Truth value);
  /// Applies changes forward (`after`) or backward (`before`): what undo and redo do.
  void applyCells(std::span<const CellChange> changes, bool forward);

  /// The robots' start poses. Random starts (robots.count) are resolved once, from the seed, on the
  /// first robot edit, and from then on written out as robots.starts.
  std::vector<StartPose> starts() const;
  /// Replaces all starts (undo/redo of robot edits). An empty list is allowed: reset() then
  /// reports that a run needs a robot.
  void setStarts(std::span<const StartPose> starts);
  /// The index of the start within `tolerance` [m] of `p` (the nearest one), or -1.
  int startAt(Vec2 p, double tolerance) const;

  // ---- running ----
  /// Rebuilds the simulation from the scenario and the map at iteration 0. Throws io::InputError
  /// with the CLI's message when the configuration, the strategy or the starts are rejected; the
  /// simulation is then null.
  void reset();
  /// Steps at most `n` iterations; returns how many ran (fewer when the run ended). No-op without
  /// a simulation.
  int step(int n = 1);
  /// Whether a simulation exists and is still running.
  bool running() const;
  /// The simulation (null after a failed reset()).
  Simulation* simulation() { return sim_.get(); }
  const Simulation* simulation() const { return sim_.get(); }
  /// The message of the last failed reset(), empty when the simulation exists.
  const std::string& simulationError() const { return sim_error_; }
  /// Edits made since the simulation was built that it does not show yet.
  bool pendingEdits() const { return pending_; }
  /// Increments whenever the map, the starts or the simulation state change (for caches).
  std::uint64_t revision() const { return revision_; }

  // ---- saving ----
  /// Writes the scenario (io::saveScenario) so that `discoverage run PATH` runs what the studio
  /// runs. When the map was edited or never saved it is first written as a ROS map
  /// `<stem>_map.yaml` + `.pgm` next to the scenario, and the scenario names it. Throws
  /// io::OutputError.
  void saveScenario(const std::filesystem::path& path);
  /// Writes the map as a ROS map_server pair (YAML at `yaml_path`, PGM next to it) and makes it the
  /// scenario's map. Throws io::OutputError.
  void saveMap(const std::filesystem::path& yaml_path);
  /// Writes the run so far as `discoverage run` writes its outputs (metrics.csv, trajectories.csv,
  /// summary.json via io::writeRunOutputs; wall_time_s is 0). Contract: a simulation exists.
  /// Throws io::OutputError.
  void writeRun(const std::filesystem::path& dir) const;
  /// The scenario as YAML text, as saveScenario() would write it next to `base_dir`.
  std::string scenarioText(const std::filesystem::path& base_dir = {}) const;

 private:
  /// Called after every edit: resets at iteration 0 (an error stays in simulationError()),
  /// else marks the edit pending.
  void edited();
  void setMap(TruthMap truth, io::Scenario scenario, SourceKind kind,
              const std::filesystem::path& from, bool modified);

  SourceKind source_ = SourceKind::New;
  std::filesystem::path source_path_;
  io::Scenario scenario_;
  TruthMap truth_;
  bool map_modified_ = true;
  std::unique_ptr<Simulation> sim_;
  mutable std::unique_ptr<BeliefMap> truth_belief_;  // truthAsBelief(); null = stale
  std::string sim_error_;
  std::uint64_t memory_budget_ = io::defaultMemoryBudget();
  bool pending_ = false;
  std::uint64_t revision_ = 0;
};

/// The message `discoverage run` prints for an exception it reports (without its "discoverage:
/// error: " prefix): e.what() of the io::InputError.
std::string cliMessage(const std::exception& e);

}  // namespace dc::studio
