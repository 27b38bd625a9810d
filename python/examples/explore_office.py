#!/usr/bin/env python3
"""Explores the bundled office with three DisCoverage robots and plots belief and partition.

  PYTHONPATH=build/release/python /usr/bin/python3 python/examples/explore_office.py [--out office.png]

Left: the team's belief after 300 iterations with the robots' paths; right: the geodesic Voronoi
partition of the known free space (which robot is nearest along free paths) and the frontier.
Needs matplotlib (Debian: python3-matplotlib).
"""

import argparse
import pathlib

import discoverage as dc
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="office.png")
    parser.add_argument("--iterations", type=int, default=300)
    args = parser.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sim = dc.Simulation(str(ROOT / "data" / "scenarios" / "office.yaml"), robots=3, seed=2,
                        strategy="discoverage")  # complete fields, for the partition picture
    sim.run(max_iterations=args.iterations)
    print(f"{sim.status} after {sim.iteration} iterations, "
          f"{100 * sim.metrics['explored_fraction'][-1]:.1f} % explored")

    h, w = sim.shape
    ox, oy = sim.origin
    extent = (ox, ox + w * sim.resolution, oy, oy + h * sim.resolution)  # metres
    fig, (left, right) = plt.subplots(1, 2, figsize=(14, 3.8))
    left.imshow(sim.belief, origin="lower", extent=extent, cmap="gray_r", vmin=0, vmax=2)
    t = sim.trajectory
    for robot in range(sim.robot_count):
        mine = t["robot"] == robot
        left.plot(t["x"][mine], t["y"][mine], lw=1.2, label=f"robot {robot}")
    left.legend(loc="upper right", fontsize=7)
    left.set_title("belief (white unknown, grey free, black obstacle) and paths")

    owner = np.ma.masked_less(sim.owner, 0)  # a view: no copy of the field
    right.imshow(owner, origin="lower", extent=extent, cmap="tab10", vmin=0, vmax=9, interpolation="nearest")
    fy, fx = np.nonzero(sim.frontier_mask)
    right.scatter(ox + (fx + 0.5) * sim.resolution, oy + (fy + 0.5) * sim.resolution, s=1, c="k")
    right.scatter(*sim.robots["position"].T, marker="o", facecolors="none", edgecolors="k")
    right.set_title("geodesic Voronoi partition and frontier")
    for axes in (left, right):
        axes.set_xlabel("x [m]")
        axes.set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
