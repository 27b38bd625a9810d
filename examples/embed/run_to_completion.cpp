// Loads a map, explores it with one DisCoverage robot until no reachable frontier is left, and
// prints the result; with a second argument it also writes metrics.csv, trajectories.csv and
// summary.json there, as `discoverage run --out DIR` does.
//
//   run_to_completion MAP [OUT_DIR]     e.g. run_to_completion data/maps/office.txt runs/office
#include <iomanip>
#include <iostream>
#include <memory>
#include <utility>

#include "discoverage/io/errors.hpp"       // dc::io::InputError, OutputError
#include "discoverage/io/map_loader.hpp"   // dc::io::loadMap
#include "discoverage/io/run_output.hpp"   // dc::io::writeRunOutputs
#include "discoverage/sim/experiment.hpp"  // dc::makeSimulation

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: " << argv[0] << " MAP.txt|MAP.yaml [OUT_DIR]\n";
    return 2;
  }
  try {
    // io throws InputError ("file:line:column: what was expected") for unreadable maps.
    dc::TruthMap truth = dc::io::loadMap(argv[1]);

    dc::SimConfig config;    // defaults: DisCoverage, r = 2 m, v = 0.1 m/iteration
    config.robot_count = 1;  // one random start, drawn from config.seed (same seed, same run)
    config.seed = 1;

    // Everything that can go wrong before the first step comes back as an Error value.
    dc::Result<std::unique_ptr<dc::Simulation>> made = dc::makeSimulation(std::move(truth), config);
    if (!made) {
      std::cerr << made.error().where << ": " << made.error().message << '\n';
      return 1;
    }
    dc::Simulation& sim = *made.value();
    sim.run();  // step() until the run ends: complete, stalled or at max_iterations

    const double explored = sim.history().back().explored_fraction;
    std::cout << "status " << dc::toString(sim.status()) << ", " << sim.iteration()
              << " iterations, explored " << std::fixed << std::setprecision(1) << 100.0 * explored
              << " %\n";

    if (argc == 3) {
      dc::io::writeRunOutputs(argv[2], sim, {.map_path = argv[1], .wall_time_s = 0.0});
      std::cout << "wrote " << argv[2] << "/{metrics.csv,trajectories.csv,summary.json}\n";
    }
    return sim.status() == dc::RunStatus::Complete ? 0 : 1;
  } catch (const dc::io::InputError& e) {  // bad map file
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const dc::io::OutputError& e) {  // output directory not writable
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
