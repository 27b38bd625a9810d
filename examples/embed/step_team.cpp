// Steps a three-robot team by hand and prints what the strategy told each robot in the first
// iterations: its mode, desired heading, intermediate goal point and the distance to it.
//
//   step_team MAP [ITERATIONS]          e.g. step_team data/maps/office.txt 5
#include <cstdlib>
#include <iomanip>
#include <iostream>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/sim/experiment.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: " << argv[0] << " MAP [ITERATIONS (default 5)]\n";
    return 2;
  }
  char* end = nullptr;
  const long iterations = argc == 3 ? std::strtol(argv[2], &end, 10) : 5;
  if (argc == 3 && (*end != '\0' || iterations < 1)) {
    std::cerr << "ITERATIONS must be a whole number >= 1, got '" << argv[2] << "'\n";
    return 2;
  }
  try {
    dc::SimConfig config;
    config.robot_count = 3;  // three distinct random starts in the largest free region
    config.seed = 7;
    auto made = dc::makeSimulation(dc::io::loadMap(argv[1]), config);
    if (!made) {
      std::cerr << made.error().where << ": " << made.error().message << '\n';
      return 1;
    }
    dc::Simulation& sim = *made.value();
    std::cout << std::fixed << std::setprecision(3);
    // step() runs one synchronous iteration (all robots decide from the same state, then all
    // move and sense); it returns false once the run has ended.
    while (sim.iteration() < iterations && sim.step()) {
      for (int i = 0; i < sim.robotCount(); ++i) {
        const dc::Decision& d = sim.decisions()[i];
        const dc::Vec2 from = sim.decisionPositions()[i];  // where the robot decided
        const dc::Vec2 goal = dc::goalPoint(from, d);
        std::cout << "iteration " << sim.iteration() << " robot " << i << ": "
                  << dc::toString(d.mode) << " heading " << d.heading << " rad, goal (" << goal.x
                  << ", " << goal.y << ") m, " << d.goal_distance << " m away; now at ("
                  << sim.robots()[i].position.x << ", " << sim.robots()[i].position.y << ")\n";
      }
    }
    return sim.iteration() == iterations ? 0 : 1;
  } catch (const dc::io::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
