#!/usr/bin/env python3
"""A heading rule written in Python against DisCoverage, over 10 seeds of a two-robot office team.

  PYTHONPATH=build/release/python /usr/bin/python3 python/examples/heading_rule_vs_discoverage.py

The rule ("centroid"): head for the weighted mean of the robot's star-transformed frontier points
T_p(q), weights exp(-d^2 / 2 sigma^2) with d the geodesic distance and sigma the nearest frontier's
distance (DisCoverage's adaptive sigma), so it uses the same information as DisCoverage but replaces
its angular objective by a centroid. Each seed gives both strategies the same random starts; the
table lists iterations to 90 % and 99 % of the reachable free area.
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
            rows.setdefault(strategy, []).append((sim.status, iterations_to(sim, 0.9), iterations_to(sim, 0.99)))
    print("strategy      seeds complete  median it90  median it99")
    for strategy, runs in rows.items():
        complete = sum(status == "complete" for status, _, _ in runs)
        it90 = statistics.median(r[1] for r in runs)
        it99 = statistics.median(r[2] for r in runs)
        print(f"{strategy:12s} {len(runs):6d} {complete:8d} {it90:12.0f} {it99:12.0f}")


if __name__ == "__main__":
    main()
