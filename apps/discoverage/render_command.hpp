#pragma once
// Pictures on the command line: the --render/--snapshots/--animate options of `run` (hooks the
// run loop calls between steps) and the `render` subcommand. Wiring only.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "discoverage/io/file_stream.hpp"
#include "discoverage/render/animation_encoder.hpp"
#include "discoverage/render/image.hpp"
#include "discoverage/render/map_picture.hpp"
#include "discoverage/sim/simulation.hpp"

namespace dc::app {

/// The picture options of `run` and what they produce while the simulation steps.
class RunRenderHooks {
 public:
  struct Options {
    bool render = false;
    std::string format = "png";
    int snapshots = 0;
    std::string animate;    ///< file name of the animation in the output directory ("" = none)
    int animate_every = 0;  ///< 0 = automatic
  };
  Options options;

  /// Before the first step: creates the output directory when snapshots or an animation are
  /// wanted and writes their iteration-0 picture.
  void begin(const Simulation& sim, const std::filesystem::path& out_dir);
  /// After every successful step.
  void afterStep(const Simulation& sim);
  /// After the run's outputs are written: final snapshot/frame, map and progress pictures.
  /// Returns a line naming what was written ("" when nothing).
  std::string finish(const Simulation& sim);

 private:
  void addFrame(const render::Raster& frame, int iteration, int delay_cs);
  std::filesystem::path out_dir_;
  render::ImageFormat format_ = render::ImageFormat::Png;
  int stride_ = 1;
  bool auto_stride_ = false;
  int last_frame_iteration_ = -1;
  int last_snapshot_iteration_ = -1;
  render::MapCellCache frame_cells_;  // the animation's map cells as last drawn
  std::unique_ptr<io::AtomicFileStream> animation_file_;
  std::unique_ptr<render::AnimationEncoder> animation_;  // --animate=NAME.gif|NAME.mp4
};

/// Registers the picture options on the `run` subcommand.
std::shared_ptr<RunRenderHooks> addRunRenderOptions(CLI::App* run);
/// Registers `render` (redraws pictures from a finished run's output directory).
std::function<int()> addRenderCommand(CLI::App& app);

}  // namespace dc::app
