"""DisCoverage multi-robot exploration from Python.

The C++ engine of discoverage (Haumann et al., ICRA 2011, "DisCoverage for non-convex environments")
as a module: maps, scenarios, simulations stepped in C++ with read-only NumPy views of their grids,
the robot-in-the-loop controller, the strategy registry (including strategies written in Python)
and batch sweeps. Units: metres, radians, iterations. Grids are indexed [y, x] with row 0 at the
bottom (plot with ``origin="lower"``).

    import discoverage as dc
    sim = dc.Simulation(max_iterations=300)      # the bundled office, DisCoverage, seed 1
    sim.run()
    print(sim.status, sim.metrics["explored_fraction"][-1])
"""

from ._discoverage import (  # noqa: F401
    FREE,
    KNOWN_FREE,
    KNOWN_OBSTACLE,
    OBSTACLE,
    UNKNOWN,
    VOID,
    Controller,
    Map,
    RobotView,
    Scenario,
    Simulation,
    batch,
    load_map,
    load_scenario,
    parse_scenario,
    read_runs,
    register_strategy,
    strategies,
)

__all__ = [
    "FREE", "OBSTACLE", "VOID", "UNKNOWN", "KNOWN_FREE", "KNOWN_OBSTACLE",
    "Controller", "Map", "RobotView", "Scenario", "Simulation",
    "batch", "load_map", "load_scenario", "parse_scenario", "read_runs", "register_strategy",
    "strategies",
]
__version__ = "0.1.0"
