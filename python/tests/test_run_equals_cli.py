"""A Python run equals `discoverage run` of the same scenario and seed, file for file."""

import json
import math

import discoverage as dc
import numpy as np
import pytest

from conftest import OFFICE, ROOMS_MAP


def read(path):
    return path.read_bytes()


def compare_runs(cli_dir, py_dir):
    for name in ("metrics.csv", "trajectories.csv"):
        assert read(py_dir / name) == read(cli_dir / name), name
    a = json.loads(read(cli_dir / "summary.json"))
    b = json.loads(read(py_dir / "summary.json"))
    a.pop("wall_time_s")
    b.pop("wall_time_s")
    assert a == b


def test_office_run_equals_the_cli(cli, tmp_path):
    cli("run", OFFICE, "--out", tmp_path / "cli", "--quiet")
    sim = dc.Simulation(str(OFFICE))
    # Fields looked at before the first step are computed for the starts: the run is unchanged.
    assert sim.distance.shape == sim.shape
    assert sim.run() == "complete"
    sim.write_outputs(tmp_path / "py")
    compare_runs(tmp_path / "cli", tmp_path / "py")
    assert sim.iteration > 500  # the whole exploration of the office, not a stub


def test_stepped_team_with_options_equals_the_cli(cli, tmp_path):
    cli("run", "--map", ROOMS_MAP, "--robots", 3, "--seed", 7, "--strategy", "mindist", "--range", 1.5,
        "--max-iterations", 60, "--out", tmp_path / "cli", "--quiet")
    sim = dc.Simulation(map=str(ROOMS_MAP), robots=3, seed=7, strategy="mindist", range=1.5, max_iterations=60)
    steps = 0
    while sim.step():
        steps += 1
        _ = sim.belief, sim.decisions  # looking does not change the run
    sim.write_outputs(tmp_path / "py")
    compare_runs(tmp_path / "cli", tmp_path / "py")
    assert sim.status == "max_iterations" and steps == 60 and sim.iteration_cap == 60


def test_the_automatic_iteration_cap_is_the_summarys():
    # The office with a short range: 50 times the optimum bound's iterations is above the minimum.
    sim = dc.Simulation(str(OFFICE), range=0.25, max_iterations=0)
    assert sim.scenario.max_iterations == 0
    area_per_iteration = 2 * 0.1 * 0.25
    expected = math.ceil(50 * sim.explorable_area / area_per_iteration)
    assert expected > 20000 and sim.iteration_cap == expected
    small = dc.Simulation(map=str(ROOMS_MAP), range=1.5)  # auto by default; a small map gets the minimum
    assert small.scenario.max_iterations == 0 and small.iteration_cap == 20000


def test_run_with_callback_and_cap_matches_step_by_step():
    a = dc.Simulation(str(OFFICE), max_iterations=120)
    seen = []
    status = a.run(max_iterations=50, callback=lambda s: seen.append(s.iteration))
    assert status == "running" and a.iteration == 50 and seen == list(range(1, 51))
    assert a.run() == "max_iterations" and a.iteration == 120
    b = dc.Simulation(str(OFFICE), max_iterations=120)
    while b.step():
        pass
    for key, column in a.metrics.items():
        assert list(column) == list(b.metrics[key]), key
    stopped = dc.Simulation(str(OFFICE))
    assert stopped.run(callback=lambda s: s.iteration < 10) == "running" and stopped.iteration == 10


def test_metrics_and_trajectory_are_the_csv_columns(tmp_path):
    sim = dc.Simulation(str(OFFICE), max_iterations=40)
    sim.run()
    sim.write_outputs(tmp_path)
    lines = (tmp_path / "metrics.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert list(sim.metrics) == header
    assert len(lines) - 1 == len(sim.metrics["iteration"]) == 41
    last = lines[-1].split(",")
    for name, text in zip(header, last):
        assert float(text) == pytest.approx(float(sim.metrics[name][-1]), rel=1e-12, abs=1e-12)
    traj = (tmp_path / "trajectories.csv").read_text().splitlines()
    assert list(sim.trajectory) == traj[0].split(",")
    assert len(traj) - 1 == len(sim.trajectory["x"])
    assert traj[-1].split(",")[-1] == sim.trajectory["mode"][-1]


def test_saved_scenario_of_a_run_repeats_it(tmp_path):
    first = dc.Simulation(str(OFFICE), robots=2, seed=11, max_iterations=80)
    first.run()
    first.scenario.save(tmp_path / "again.yaml")
    again = dc.Simulation(tmp_path / "again.yaml")
    again.run()
    assert np.array_equal(first.trajectory["x"], again.trajectory["x"])
    assert np.array_equal(first.metrics["explored_m2"], again.metrics["explored_m2"])


def test_simulations_step_in_parallel_threads_without_interference():
    import threading

    def make():
        return dc.Simulation(map=str(ROOMS_MAP), robots=2, seed=4, max_iterations=300)

    alone = make()
    alone.run()
    sims = [make(), make()]
    threads = [threading.Thread(target=s.run) for s in sims]  # run() releases the GIL
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in sims:
        assert np.array_equal(s.metrics["explored_m2"], alone.metrics["explored_m2"])
        assert np.array_equal(s.trajectory["y"], alone.trajectory["y"])
