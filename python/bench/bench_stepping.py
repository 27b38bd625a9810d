#!/usr/bin/env python3
"""Cost of driving the engine from Python, on the bundled office (paper Fig. 4 setting).

  1. the C++ loop: `discoverage run` (its own ms/iteration line) and Simulation.run() (the loop runs
     inside C++ with the GIL released);
  2. stepping from Python: `while sim.step(): pass`, one Python call per iteration;
  3. a strategy written in Python: MinDist in Python against the built-in MinDist, the difference
     per robot per iteration is the call overhead (building the robot's arrays, the call, reading
     the answer).

Every figure is the median of --repeats runs of the whole exploration (same run every time: same
scenario and seed), the variants interleaved; on a machine shared with other jobs single runs
drift by tens of percent, so use enough repeats. Usage, from the repository root after building build/release:

  PYTHONPATH=build/release/python /usr/bin/python3 python/bench/bench_stepping.py [--repeats 5]
"""

import argparse
import math
import pathlib
import re
import statistics
import subprocess
import tempfile
import time

import discoverage as dc
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
OFFICE = str(ROOT / "data" / "scenarios" / "office.yaml")


def cli_ms_per_iteration(program, strategy):
    with tempfile.TemporaryDirectory() as out:
        line = subprocess.run([program, "run", OFFICE, "--strategy", strategy, "--out", out],
                              capture_output=True, text=True, check=True).stdout
    return float(re.search(r"\(([0-9.]+) ms/iteration\)", line).group(1))


def python_run(strategy, per_step):
    sim = dc.Simulation(OFFICE, strategy=strategy)
    t0 = time.perf_counter()
    if per_step:
        while sim.step():
            pass
    else:
        sim.run()
    return 1000.0 * (time.perf_counter() - t0) / sim.iteration, sim.iteration, sim.robot_count


def py_mindist(robot):
    if len(robot.cells) == 0:
        return None
    heading = robot.headings[int(np.argmin(robot.distances))]
    return None if math.isnan(heading) else float(heading)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--cli", default=str(ROOT / "build" / "release" / "apps" / "discoverage"))
    args = parser.parse_args()
    dc.register_strategy("bench_py_mindist", py_mindist)
    dc.register_strategy("bench_py_mindist_bounded", py_mindist, field_demand=(1.0, 0.0))

    print(f"office, {args.repeats} repeats, median ms/iteration")
    have_cli = pathlib.Path(args.cli).exists()
    for strategy in ("discoverage", "mindist"):
        # Interleaved, so that a load change on the machine hits all three alike.
        cli, loop, stepped = [], [], []
        for _ in range(args.repeats):
            cli.append(cli_ms_per_iteration(args.cli, strategy) if have_cli else float("nan"))
            loop.append(python_run(strategy, per_step=False)[0])
            stepped.append(python_run(strategy, per_step=True)[0])
        cli, loop, stepped = (statistics.median(x) for x in (cli, loop, stepped))
        print(f"  {strategy:12s} discoverage run {cli:7.4f}   Simulation.run() {loop:7.4f}   "
              f"while sim.step() {stepped:7.4f}   stepping vs C++ loop {100.0 * (stepped / loop - 1.0):+5.1f} %")

    # What one step() call from Python adds, without the iteration itself: step() on a finished run
    # returns at once, so this is the call, the GIL release and re-acquisition, and the clock.
    done = dc.Simulation(OFFICE, strategy="mindist")
    done.run()
    calls = 200000
    t0 = time.perf_counter()
    for _ in range(calls):
        done.step()
    per_call_us = 1e6 * (time.perf_counter() - t0) / calls
    print(f"  one step() call from Python on a finished run: {per_call_us:.2f} us "
          f"({100.0 * per_call_us / (1000.0 * loop):.2f} % of a MinDist office iteration)")

    # Bounded like the built-in MinDist (its field demand), so only the call differs; and on the
    # complete field (the default of register_strategy), which adds the rest of the geodesic search.
    # Runs alternate with the built-in one and the paired differences are taken (the machine is
    # shared: single timings drift by more than the overhead).
    _, iterations, robots = python_run("bench_py_mindist", per_step=True)
    for name, what in (("bench_py_mindist_bounded", "field_demand=(1, 0)"), ("bench_py_mindist", "complete field")):
        diffs, pys, builtins = [], [], []
        for _ in range(2 * args.repeats):
            builtin = python_run("mindist", per_step=True)[0]
            python = python_run(name, per_step=True)[0]
            diffs.append(python - builtin)
            pys.append(python)
            builtins.append(builtin)
        overhead_us = 1000.0 * statistics.median(diffs) / robots
        print(f"  Python MinDist ({what}): {statistics.median(pys):.4f} vs built-in {statistics.median(builtins):.4f} "
              f"ms/iteration over {iterations} iterations -> {overhead_us:+.1f} us per robot per iteration "
              f"(median of {len(diffs)} paired runs)")
    calls = []

    def timed(robot):
        t0 = time.perf_counter()
        answer = py_mindist(robot)
        calls.append(time.perf_counter() - t0)
        return answer

    dc.register_strategy("bench_py_timed", timed, field_demand=(1.0, 0.0))
    python_run("bench_py_timed", per_step=True)
    print(f"  of which inside the Python function (argmin, NaN check): {1e6 * statistics.median(calls):.1f} us per call")

if __name__ == "__main__":
    main()
