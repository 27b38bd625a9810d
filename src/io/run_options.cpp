#include "discoverage/io/run_options.hpp"

#include <algorithm>

namespace dc::io {
namespace {

constexpr RunOption kRunOptions[] = {
    {"--strategy", "strategy", "NAME", "Exploration strategy (see `discoverage strategies`)"},
    {"--robots", "robots.count", "N", "Number of robots at random seeded starts"},
    {"--start", "robots.starts", "STARTS", "Start positions \"x,y;x,y\" [m] (optional heading: x,y,h [rad])"},
    {"--range", "robots.range", "METRES", "Sensing radius r [m] (default 2)"},
    {"--speed", "robots.speed", "METRES", "Speed v [m/iteration] (default 0.1)"},
    {"--robot-radius", "robots.radius", "METRES", "Robot radius [m]; obstacles are inflated by it (default 0)"},
    {"--dynamics", "robots.dynamics", "KIND", "integrator (default) or unicycle"},
    {"--theta", "strategy.theta", "RADIANS", "DisCoverage angular standard deviation theta [rad] (default 0.5)"},
    {"--sigma", "strategy.sigma", "METRES|auto", "DisCoverage distance standard deviation sigma [m] or 'auto' (default auto)"},
    {"--geodesic", "geodesic", "MODE", "Geodesic distances: octile (default) or any-angle"},
    {"--seed", "seed", "SEED", "Seed for random starts and noise, 0 to 2^64-1 (default 1)"},
    {"--max-iterations", "limits.max_iterations", "N", "Iteration cap; 0 = auto, 50 times the optimum bound's iterations for the map's explorable area, at least 20000 (default 0)"},
    {"--stall-iterations", "limits.stall_iterations", "N",
     "Stop as stalled when the explored area has not grown this long; 0 = auto (default)"},
    {"--coverage-iterations", "limits.coverage_iterations", "N",
     "Iterations of coverage after exploration completes (default 0)"},
    {"--period", "robots.period", "N|[N,...]",
     "Each robot decides every N iterations, one value or one per robot (default 1)"},
    {"--random-phase", "robots.random_phase", "BOOL", "Seeded phase offsets of the decisions (default false)"},
    {"--comm", "comm.model", "MODEL", "Communication: ideal (one shared map, default) or limited (own maps)"},
    {"--comm-range", "comm.range", "METRES|inf", "Communication range [m] under limited (default inf)"},
    {"--line-of-sight", "comm.line_of_sight", "BOOL", "Links need a clear line of sight (default false)"},
    {"--relay", "comm.relay", "BOOL", "Multi-hop contact over the connected team (default false)"},
    {"--latency", "comm.latency", "N", "Message delay [iterations] (default 0)"},
    {"--loss", "comm.loss", "P", "Message loss probability in [0, 1] (default 0)"},
    {"--bandwidth", "comm.bandwidth", "CELLS", "Map cells per iteration per link, 0 = unlimited (default 0)"},
    {"--forget-after", "comm.forget_after", "N",
     "Leave robots unheard for longer than N iterations out of the partition; 0 = auto, ceil(r/v) (default 0)"},
};

}  // namespace

std::span<const RunOption> runOptions() { return kRunOptions; }

std::string keywordOf(const RunOption& option) {
  std::string name(option.flag.substr(option.flag.find_first_not_of('-')));
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace dc::io
