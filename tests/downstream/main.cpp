// A program outside the project, built against an installed discoverage (see check.sh): loads a
// map, runs one robot for a few iterations and draws the result.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "discoverage/io/map_loader.hpp"
#include "discoverage/render/map_picture.hpp"
#include "discoverage/sim/experiment.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MAP\n", argv[0]);
    return 2;
  }
  try {
    dc::SimConfig config;
    config.robot_count = 1;
    config.max_iterations = 100;
    dc::Result<std::unique_ptr<dc::Simulation>> made =
        dc::makeSimulation(dc::io::loadMap(argv[1]), config);
    if (!made) {
      std::fprintf(stderr, "makeSimulation: %s: %s\n", made.error().where.c_str(),
                   made.error().message.c_str());
      return 1;
    }
    dc::Simulation& sim = *made.value();
    sim.run();
    const double first = sim.history().front().explored_fraction;
    const double last = sim.history().back().explored_fraction;
    std::printf("%s after %d iterations: explored %.1f %% (%.1f %% at the start)\n",
                std::string(dc::toString(sim.status())).c_str(), sim.iteration(), 100.0 * last,
                100.0 * first);
    if (sim.iteration() < 1 || !(last > first) || last > 1.0) return 1;

    dc::render::MapScene scene;  // render links Cairo and giflib: the package must bring them
    scene.belief = &sim.belief();
    scene.truth = &sim.truth().cells;
    scene.trajectory = sim.trajectory();
    scene.robot_count = sim.robotCount();
    scene.sensor_range = config.sensor_range;
    const dc::render::EncodedImage png = dc::render::renderMap(scene, dc::render::ImageFormat::Png);
    const bool is_png = png.bytes.size() > 8 && png.bytes[0] == 0x89 && png.bytes[1] == 'P';
    std::printf("map picture: %d x %d px, %zu bytes of PNG\n", png.width, png.height,
                png.bytes.size());
    return is_png && png.width > 0 && png.height > 0 ? 0 : 1;
  } catch (const std::exception& e) {  // dc::io::InputError for a bad map
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
