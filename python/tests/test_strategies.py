"""The registry from Python, and strategies written in Python running inside the C++ loop."""

import math

import discoverage as dc
import numpy as np
import pytest

from conftest import OFFICE, OFFICE_MAP, ROOMS_MAP


def mindist_heading(robot):
    """MinDist in Python: the first-segment heading toward the nearest frontier cell."""
    if len(robot.cells) == 0:
        return None  # the built-in coverage fallback
    nearest = int(np.argmin(robot.distances))  # first minimum = lowest cell index, as MinDist
    heading = robot.headings[nearest]
    return None if math.isnan(heading) else float(heading)


def mindist_goal(robot):
    """The same, answering with the goal cell."""
    return None if len(robot.cells) == 0 else int(robot.cells[np.argmin(robot.distances)])


class Eastward:
    """A class strategy with a tunable: heads east, bending toward the nearest frontier."""

    def __init__(self, bend):
        self.bend = bend
        self.calls = 0

    def decide(self, robot):
        self.calls += 1
        if len(robot.cells) == 0:
            return None
        toward = robot.headings[int(np.argmin(robot.distances))]
        return (self.bend * float(toward), 0.5) if not math.isnan(toward) else 0.0


dc.register_strategy("py_mindist", mindist_heading, citation="test: MinDist in Python")
dc.register_strategy("py_mindist_goal", mindist_goal, field_demand=(1.0, 0.0))
dc.register_strategy("py_eastward", Eastward, parameters=[("bend", 0.5, 0.0, 1.0, "-", "share of the frontier heading")])


def same_run(a, b):
    for key in a.metrics:
        assert np.array_equal(a.metrics[key], b.metrics[key]), key
    for key in ("iteration", "robot", "x", "y", "heading"):
        assert np.array_equal(a.trajectory[key], b.trajectory[key]), key
    assert a.trajectory["mode"] == b.trajectory["mode"]


def test_the_registry_lists_strategies_with_their_parameters():
    listed = {s["name"]: s for s in dc.strategies()}
    assert {"discoverage", "mindist", "py_mindist", "py_eastward"} <= set(listed)
    theta = {p["name"]: p for p in listed["discoverage"]["parameters"]}["theta"]
    assert theta["default"] == 0.5 and theta["unit"] == "rad" and theta["min"] < theta["max"]
    assert listed["py_eastward"]["parameters"][0] == {
        "name": "bend", "default": 0.5, "min": 0.0, "max": 1.0, "unit": "-", "doc": "share of the frontier heading"}
    assert listed["py_mindist"]["citation"] == "test: MinDist in Python"


def test_a_python_mindist_reproduces_the_builtin_mindist():
    # Answering with the goal cell steers as MinDist does, up to its first corner.
    builtin = dc.Simulation(str(OFFICE), strategy="mindist")
    builtin.run()
    python = dc.Simulation(str(OFFICE), strategy="py_mindist_goal")
    python.run()
    assert builtin.status == python.status == "complete"
    same_run(builtin, python)
    assert python.strategy == "py_mindist_goal"


def test_a_python_heading_strategy_takes_full_steps():
    # A bare heading is a direction, not a place: the robot moves the full v along it, so the
    # heading form of MinDist heads where MinDist heads but does not stop at the path's corner.
    builtin = dc.Simulation(str(OFFICE), strategy="mindist")
    python = dc.Simulation(str(OFFICE), strategy="py_mindist")
    builtin.step()
    python.step()
    assert python.trajectory["heading"][1] == builtin.trajectory["heading"][1]
    python.run()
    assert python.status == "complete"
    assert python.strategy == "py_mindist"


def test_a_python_mindist_team_with_coverage_reproduces_mindist():
    kw = dict(map=str(ROOMS_MAP), robots=3, seed=5, max_iterations=400)
    builtin = dc.Simulation(strategy="mindist", **kw)
    builtin.run()
    python = dc.Simulation(strategy="py_mindist_goal", **kw)
    python.run()
    assert "cover" in builtin.trajectory["mode"] or "idle" in builtin.trajectory["mode"]
    same_run(builtin, python)


def test_a_class_strategy_gets_its_parameters_and_drives(tmp_path):
    sim = dc.Simulation(str(OFFICE), strategy="py_eastward", params={"bend": 0.9}, max_iterations=200)
    assert sim.parameters == {"bend": 0.9}
    sim.run()
    assert sim.metrics["explored_fraction"][-1] > sim.metrics["explored_fraction"][0]
    sim.write_outputs(tmp_path)
    assert '"py_eastward"' in (tmp_path / "summary.json").read_text()
    with pytest.raises(ValueError, match="bend"):
        dc.Simulation(str(OFFICE), strategy="py_eastward", params={"bend": 2})


def test_registration_errors():
    with pytest.raises(ValueError, match="py_mindist"):
        dc.register_strategy("py_mindist", mindist_heading)  # taken
    with pytest.raises(ValueError):
        dc.register_strategy("bad name!", mindist_heading)
    with pytest.raises(TypeError):
        dc.register_strategy("not_callable", 42)


def test_exceptions_in_a_strategy_reach_the_caller():
    def broken(robot):
        raise RuntimeError("strategy failed on purpose")

    dc.register_strategy("py_broken", broken)
    sim = dc.Simulation(str(OFFICE), strategy="py_broken")
    with pytest.raises(RuntimeError, match="on purpose"):
        sim.step()
    dc.register_strategy("py_bad_goal", lambda robot: -5)
    with pytest.raises(ValueError, match="goal cell -5"):
        dc.Simulation(str(OFFICE), strategy="py_bad_goal").step()


def test_batch_runs_python_strategies_like_builtin_ones(tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"maps: [{ROOMS_MAP}]\nstrategies: [mindist, py_mindist_goal]\nteam_sizes: [1, 2]\n"
                     "starts: 2\nseed: 3\nlimits: {max_iterations: 600}\n")
    assert dc.batch(sweep, tmp_path / "out", jobs=2) == 8
    runs = dc.read_runs(tmp_path / "out")
    assert len(runs["run_id"]) == 8 and (tmp_path / "out" / "report.md").exists()
    by_key = {}
    for i, label in enumerate(runs["strategy"]):
        key = (int(runs["team_size"][i]), int(runs["start_index"][i]))
        by_key.setdefault(key, {})[label] = (runs["status"][i], int(runs["iterations"][i]),
                                             float(runs["path_length_m"][i]), runs["starts"][i])
    assert len(by_key) == 4
    for pair in by_key.values():
        assert pair["mindist"] == pair["py_mindist_goal"]
    assert dc.batch(sweep, tmp_path / "out", resume=True) == 0  # everything done already
    with pytest.raises(ValueError, match="shard"):
        dc.batch(sweep, tmp_path / "other", shard="3/2")
