// discoverage: command line entry point.

#include <iostream>
#include <regex>
#include <string>
#include <vector>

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
  const auto generate = dc::app::addGenerateCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    // CLI11 reports an unknown command as a missing one.
    if (what == "A subcommand is required" && argc > 1 && argv[1][0] != '-')
      what = std::string("unknown command '") + argv[1] + "'";
    else if (what == "A subcommand is required")
      what = "a command is required";
    // "--range: 1 required METRES missing"
    if (std::smatch found; std::regex_match(what, found, std::regex(R"((\S+): \d+ required (\S+) missing)")))
      what = found[1].str() + ": expected a value (" + found[2].str() + ")";
    std::cerr << "discoverage: error: " << what << "\n";
    if (const std::vector<CLI::App*> given = app.get_subcommands(); !given.empty()) {
      std::cerr << "(`discoverage " << given.front()->get_name() << " --help` lists its options)\n";
    } else {
      std::string commands;
      for (const CLI::App* sub : app.get_subcommands({})) commands += (commands.empty() ? "" : ", ") + sub->get_name();
      std::cerr << "(commands: " << commands << "; `discoverage COMMAND --help` describes each)\n";
    }
    return 2;
  }
  try {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("strategies")) return strategies();
    if (app.got_subcommand("render")) return render();
    if (app.got_subcommand("bench")) return bench();
    if (app.got_subcommand("plot")) return plot();
    if (app.got_subcommand("generate")) return generate();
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
