// discoverage: command line entry point.

#include <iostream>

#include "commands.hpp"
#include "render_command.hpp"
#include "discoverage/io/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"discoverage: distributed multi-robot exploration of unknown non-convex environments\n"
               "(DisCoverage, Haumann et al. ICRA 2011, and baselines)."};
  app.set_version_flag("--version", std::string("discoverage ") + DISCOVERAGE_VERSION);
  app.require_subcommand(1);
  const auto run = dc::app::addRunCommand(app);
  const auto strategies = dc::app::addStrategiesCommand(app);
  const auto render = dc::app::addRenderCommand(app);
  const auto batch = dc::app::addBatchCommands(app);
  const auto demo = dc::app::addDemoCommand(app);
  const auto bench = dc::app::addBenchCommand(app);
  const auto plot = dc::app::addPlotCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("strategies")) return strategies();
    if (app.got_subcommand("render")) return render();
    if (app.got_subcommand("bench")) return bench();
    if (app.got_subcommand("plot")) return plot();
    if (const int rc = batch(); rc >= 0) return rc;
    if (app.got_subcommand("demo")) return demo();
  } catch (const dc::io::InputError& e) {
    std::cerr << "discoverage: error: " << e.what() << "\n";
    return 2;
  } catch (const dc::io::OutputError& e) {
    std::cerr << "discoverage: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "discoverage: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
