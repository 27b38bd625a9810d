#!/usr/bin/env python3
"""A heading rule written in Python against DisCoverage, over 10 seeds of a two-robot office team.

  PYTHONPATH=build/release/python /usr/bin/python3 python/examples/heading_rule_vs_discoverage.py

The rule ("centroid"): head for the weighted mean of the robot's star-transformed frontier points
T_p(q), weights exp(-d^2 / 2 sigma^2) with d the geodesic distance and sigma the nearest frontier's
distance (DisCoverage's adaptive sigma), so it uses the same information as DisCoverage but replaces
its angular objective by a centroid. Each seed gives both strategies the same random starts; the
table lists how many runs completed, the median explored fraction at the end, and how many runs
reached 90 % and 99 % of the reachable free area with the median iteration at which they did. The
centroid can stall where frontier lies on two sides of a robot (the centroid falls between them),
which DisCoverage's angular objective avoids.
"""

import math
import pathlib
import statistics

import discoverage as dc
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
OFFICE = str(ROOT / "data" / "scenarios" / "office.yaml")


def centroid(robot):
    if len(robot.cells) == 0:
        return None  # no frontier in its Voronoi cell: the built-in coverage fallback
    sigma = max(float(robot.distances.min()), robot.resolution)
    weight = np.exp(-robot.distances ** 2 / (2.0 * sigma ** 2))
    target = (weight[:, None] * robot.transformed).sum(axis=0) / weight.sum()
    dx, dy = target[0] - robot.position[0], target[1] - robot.position[1]
    if math.hypot(dx, dy) < 1e-9:  # frontier all around: take the nearest cell's path
        return int(robot.cells[np.argmin(robot.distances)])
    return (math.atan2(dy, dx), sigma)


def iterations_to(sim, fraction):
    reached = np.nonzero(sim.metrics["explored_fraction"] >= fraction - 1e-9)[0]
    return int(reached[0]) if len(reached) else math.nan


def main():
    dc.register_strategy("centroid", centroid, citation="python/examples/heading_rule_vs_discoverage.py")
    rows = {}
    for strategy in ("discoverage", "centroid"):
        for seed in range(1, 11):
            sim = dc.Simulation(OFFICE, robots=2, seed=seed, strategy=strategy, max_iterations=3000)
            sim.run()
            rows.setdefault(strategy, []).append(
                (sim.status, sim.metrics["explored_fraction"][-1], iterations_to(sim, 0.9), iterations_to(sim, 0.99)))
    print("strategy     runs complete  median explored  it90: reached, median  it99: reached, median")
    for strategy, runs in rows.items():
        complete = sum(status == "complete" for status, *_ in runs)
        explored = statistics.median(r[1] for r in runs)
        cells = []
        for k in (2, 3):
            reached = [r[k] for r in runs if not math.isnan(r[k])]
            cells.append(f"{len(reached):2d}, {statistics.median(reached):6.0f}" if reached else " 0,      -")
        print(f"{strategy:12s} {len(runs):4d} {complete:8d} {100 * explored:14.1f} % "
              f"{cells[0]:>18s} {cells[1]:>20s}")

if __name__ == "__main__":
    main()
