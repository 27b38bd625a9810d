"""Maps in and out of NumPy and files; scenarios; the controller deciding as the simulation does."""

import os

import discoverage as dc
import numpy as np
import pytest

from conftest import OFFICE, OFFICE_MAP


def test_maps_round_trip_through_files_and_arrays(tmp_path):
    office = dc.load_map(OFFICE_MAP)
    assert (office.width, office.height, office.resolution) == (200, 100, 0.1)
    for name in ("office.yaml", "office_copy.txt"):
        office.save(tmp_path / name)
        again = dc.load_map(tmp_path / name)
        assert (again.cells == office.cells).all() and again.resolution == office.resolution
    pgm = dc.load_map(tmp_path / "office.pgm", resolution=0.1, origin=(1.0, 2.0))
    assert (pgm.cells == office.cells).all() and pgm.origin == (1.0, 2.0)
    ros = np.where(office.cells == dc.FREE, 0, np.where(office.cells == dc.OBSTACLE, 100, -1)).astype(np.int8)
    assert (dc.Map.from_array(ros, 0.1).cells == office.cells).all()
    assert (dc.Map.from_array(office.cells, 0.1, convention="cells").cells == office.cells).all()
    # map_server thresholds: > 65 % obstacle, < 19.6 % free, between and -1 not part of the map.
    probe = dc.Map.from_array(np.array([[0, 19, 20, 65, 66, 100, -1]], np.int8), 0.5)
    assert list(probe.cells[0]) == [dc.FREE, dc.FREE, dc.VOID, dc.VOID, dc.OBSTACLE, dc.OBSTACLE, dc.VOID]


def test_a_simulation_runs_on_an_array_map():
    cells = np.zeros((30, 40), np.int8)
    cells[0, :] = cells[-1, :] = cells[:, 0] = cells[:, -1] = 100
    cells[:20, 20] = 100  # a wall with a gap at the top
    sim = dc.Simulation(map=dc.Map.from_array(cells, 0.1), start="0.5,0.5", range=1.0)
    assert sim.run() == "complete"
    assert sim.metrics["explored_fraction"][-1] == pytest.approx(1.0)


def test_scenarios_save_and_load_the_same_configuration(tmp_path):
    s = dc.Scenario(str(OFFICE), robots=3, seed=9, theta=0.25, set={"robots.unicycle.turn_rate": 0.8})
    s.save(tmp_path / "s.yaml")
    again = dc.load_scenario(tmp_path / "s.yaml")
    assert os.path.realpath(again.map_path) == os.path.realpath(s.map_path)
    again.map_path = s.map_path  # the same file, reached through the saved relative path
    assert again.to_yaml() == s.to_yaml()
    assert (again.robot_count, again.seed) == (3, 9)
    assert "turn_rate: 0.8" in again.to_yaml() and "theta: 0.25" in again.to_yaml()
    parsed = dc.parse_scenario(s.to_yaml(), base_dir=tmp_path)
    assert parsed.robot_count == 3


def ros_grid(belief):
    return np.select([belief == dc.KNOWN_FREE, belief == dc.KNOWN_OBSTACLE], [0, 100], -1).astype(np.int8)


def test_the_controller_decides_as_the_simulation():
    sim = dc.Simulation(str(OFFICE), robots=2, seed=4, strategy="discoverage")
    sim.run(max_iterations=25)
    controller = dc.Controller(str(OFFICE), robots=2, seed=4, strategy="discoverage")
    for _ in range(5):
        controller.set_map(ros_grid(sim.belief), sim.resolution, sim.origin)
        poses = np.column_stack([sim.robots["position"], sim.decisions["heading"]])
        commands = controller.decide(poses)
        sim.step()
        assert commands["mode"] == sim.decisions["mode"]
        assert np.array_equal(commands["heading"], sim.decisions["heading"])
        assert np.array_equal(commands["goal_distance"], sim.decisions["goal_distance"])
    assert (controller.belief == sim.belief).any() and controller.has_map
    with pytest.raises(ValueError, match="poses"):
        controller.decide(np.array([[1e9, 1e9, 0.0]]))


def test_the_controller_runs_a_python_strategy():
    dc.register_strategy("py_controller_nearest",
                         lambda robot: int(robot.cells[robot.distances.argmin()]) if len(robot.cells) else None)
    sim = dc.Simulation(str(OFFICE), strategy="mindist")
    sim.run(max_iterations=10)
    controller = dc.Controller(strategy="py_controller_nearest")
    controller.set_map(ros_grid(sim.belief), sim.resolution, sim.origin)
    commands = controller.decide(np.column_stack([sim.robots["position"], sim.decisions["heading"]]))
    sim.step()
    assert commands["mode"] == sim.decisions["mode"] == ["explore"]
    assert commands["heading"][0] == sim.decisions["heading"][0]  # the goal cell steered as MinDist
