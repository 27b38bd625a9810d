// A strategy of your own: "eastward" heads for the frontier cell of the robot's geodesic Voronoi
// cell with the largest x minus `distance_weight` times its geodesic distance. Registered by name,
// a scenario (YAML text here) picks it like a built-in one; the run's summary names it and its
// parameter.   Usage: custom_strategy MAP      e.g. custom_strategy tests/data/maps/two_rooms.txt
#include <iostream>
#include <memory>
#include <vector>

#include "discoverage/explore/coverage_fallback.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/map_loader.hpp"
#include "discoverage/io/run_output.hpp"
#include "discoverage/io/scenario.hpp"
#include "discoverage/sim/experiment.hpp"

// A pure function of the view and its tunable: no I/O, no randomness, no hidden state.
class Eastward final : public dc::Strategy {
 public:
  static constexpr dc::ParameterSpec kWeight{
      "distance_weight", 1.0, 0.0, 100.0, "-", "metres of x given up per metre of path"};
  explicit Eastward(double weight) : weight_(weight) {}
  std::string_view name() const override { return "eastward"; }
  std::span<const dc::ParameterSpec> parameters() const override { return {&kWeight, 1}; }
  dc::ParameterValues parameterValues() const override { return {weight_}; }

  void decide(const dc::TeamView& view, std::span<dc::Decision> decisions) override {
    needs_cover_.assign(decisions.size(), 0);  // reuses its capacity: no allocation per iteration
    for (int i = 0; i < view.robotCount(); ++i) {
      int best = -1;  // best frontier cell index of robot i's Voronoi cell (sorted by index)
      double best_score = 0.0;
      for (int q : view.frontiers.of(i)) {
        if (view.isOwnCell(i, q)) continue;
        const double score = view.geometry.cellCentre(q).x - weight_ * view.field.distance[q];
        if (best < 0 || score > best_score) {
          best = q;
          best_score = score;
        }
      }
      const dc::Vec2 p = view.positions[i];  // head along the geodesic path's first segment
      const dc::Vec2 e =
          best < 0 ? dc::Vec2{} : firstSegmentDirection(view.geometry, p, view.directions, best);
      if (dc::squaredNorm(e) == 0.0) {  // nothing to explore: geodesic Voronoi coverage instead
        needs_cover_[i] = 1;
        continue;
      }
      const dc::Vec2 corner = view.geometry.cellCentre(view.directions.first_corner[best]);
      decisions[i] = {dc::RobotMode::Explore, dc::angleOf(e), dc::distance(p, corner)};
    }
    dc::coverageDecisions(view, needs_cover_, 0.5 * view.speed, decisions, coverage_);
  }

 private:
  double weight_;
  std::vector<std::uint8_t> needs_cover_;
  dc::CoverageScratch coverage_;
};

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " MAP\n";
    return 2;
  }
  // The factory gets one value per declared parameter, already range-checked by the registry.
  const dc::Status registered = dc::registerStrategy(
      {.name = "eastward",  // then usable in SimConfig::strategy, scenario files and sweeps
       .citation = "examples/embed/custom_strategy.cpp",
       .parameters = {Eastward::kWeight},
       .factory = [](const dc::ParameterValues& v) { return std::make_unique<Eastward>(v[0]); }});
  if (!registered) {
    std::cerr << registered.error().message << '\n';
    return 1;
  }
  try {
    const dc::io::Scenario scenario = dc::io::parseScenario(
        "robots: {count: 2, range: 1.0}\nstrategy: {name: eastward, distance_weight: 0.5}\n",
        "inline scenario", ".");  // throws InputError naming the line on a bad key or value
    auto made = dc::makeSimulation(dc::io::loadMap(argv[1]), scenario.config);
    if (!made) {
      std::cerr << made.error().where << ": " << made.error().message << '\n';
      return 1;
    }
    dc::Simulation& sim = *made.value();
    sim.run();
    std::cout << "status " << dc::toString(sim.status()) << " after " << sim.iteration()
              << " iterations\n";
    const std::string summary = dc::io::summaryJson(sim, {argv[1], 0.0});
    const std::size_t at = summary.find("\"strategy\"");
    std::cout << summary.substr(at, summary.find('}', at) - at + 1) << '\n';
    return sim.status() == dc::RunStatus::Complete ? 0 : 1;
  } catch (const dc::io::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
