"""Grid views: zero-copy, read-only, equal to the C++ state, alive after the simulation is deleted."""

import gc
import math

import discoverage as dc
import numpy as np
import pytest

from conftest import OFFICE, OFFICE_MAP

VIEWS = ("truth", "belief", "frontier_mask", "traversable", "distance", "owner", "first_corner", "visible")


@pytest.fixture
def sim():
    s = dc.Simulation(str(OFFICE), robots=2, seed=3, max_iterations=2000)
    s.run(max_iterations=60)
    return s


def test_views_are_read_only_and_shaped_like_the_map(sim):
    for name in VIEWS:
        view = getattr(sim, name)
        assert view.shape == sim.shape == (100, 200), name
        assert not view.flags.writeable, name
        with pytest.raises(ValueError):
            view[0, 0] = 1
        with pytest.raises(ValueError):
            view.setflags(write=True)  # NumPy refuses: the base is not a writeable array
    assert sim.distance.dtype == np.float32 and sim.owner.dtype == np.int16


def test_views_share_the_simulations_storage(sim):
    a, b = sim.belief, sim.belief
    assert np.shares_memory(a, b)  # no copy: both show the simulation's own grid
    before = a.copy()
    sim.step()
    assert (a != before).any()  # the same view shows the new belief
    assert (a == sim.belief).all()


def test_truth_is_the_map_and_belief_matches_the_metrics(sim):
    assert (sim.truth == dc.load_map(str(OFFICE_MAP)).cells).all()
    m = sim.metrics
    cell_area = sim.resolution ** 2
    assert (sim.belief == dc.KNOWN_FREE).sum() * cell_area == pytest.approx(m["explored_m2"][-1], rel=1e-12)
    assert int(sim.frontier_mask.sum()) == m["frontier_cells"][-1]
    # Frontier cells are known free with an unknown neighbour.
    ys, xs = np.nonzero(sim.frontier_mask)
    assert (sim.belief[ys, xs] == dc.KNOWN_FREE).all()
    padded = np.pad(sim.belief, 1, constant_values=dc.KNOWN_OBSTACLE)
    unknown_near = np.zeros(sim.shape, bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            unknown_near |= padded[1 + dy:101 + dy, 1 + dx:201 + dx] == dc.UNKNOWN
    assert unknown_near[ys, xs].all()
    # With robot radius 0, traversable is exactly the known free cells.
    assert ((sim.traversable == 1) == (sim.belief == dc.KNOWN_FREE)).all()


def test_fields_match_the_robots_and_their_frontier_targets():
    sim = dc.Simulation(str(OFFICE), robots=2, seed=3, strategy="discoverage")  # complete fields
    sim.run(max_iterations=60)
    assert sim.field_complete
    reached = sim.owner >= 0
    assert (np.isfinite(sim.distance) == reached).all()
    assert set(np.unique(sim.owner[reached])) == {0, 1}
    res, (ox, oy) = sim.resolution, sim.origin
    width = sim.shape[1]
    for robot, (x, y) in enumerate(sim.decisions["position"]):
        cx, cy = int((x - ox) // res), int((y - oy) // res)
        assert sim.owner[cy, cx] == robot
        assert sim.distance[cy, cx] < res
        targets = sim.frontier_targets(robot)
        cells = targets["cell"]
        assert len(cells) > 0
        assert (sim.owner.ravel()[cells] == robot).all()
        # They were frontier cells when the robots decided; the move and sensing since may have
        # closed some, but known free stays known free.
        assert (sim.belief.ravel()[cells] == dc.KNOWN_FREE).all()
        assert sim.frontier_mask.ravel()[cells].mean() > 0.5
        assert (targets["distance"] == sim.distance.ravel()[cells].astype(float)).all()
        # Visible cells are their own first corner and are not moved by the star transform.
        visible = sim.first_corner.ravel()[cells] == cells
        centres = np.stack([ox + (cells % width + 0.5) * res, oy + (cells // width + 0.5) * res], axis=1)
        assert (targets["transformed"][visible] == centres[visible]).all()
        hidden = ~visible
        if hidden.any():
            reach = np.hypot(*(targets["transformed"][hidden] - (x, y)).T)
            assert reach == pytest.approx(targets["distance"][hidden], abs=1e-6)
        assert np.isfinite(targets["heading"]).all()


def test_views_outlive_the_simulation():
    sim = dc.Simulation(str(OFFICE), max_iterations=30)
    sim.run()
    belief, distance, truth = sim.belief, sim.distance, sim.truth
    expected = belief.copy()
    del sim
    gc.collect()
    assert (belief == expected).all()  # still the simulation's memory, kept alive by the view
    assert math.isfinite(float(distance[np.isfinite(distance)].max()))
    assert int(truth.sum()) > 0
    base = belief.base
    while isinstance(base, np.ndarray):
        base = base.base
    assert isinstance(base, dc.Simulation)


def test_robots_and_decisions(sim):
    robots, decisions = sim.robots, sim.decisions
    assert robots["position"].shape == (2, 2) and len(robots["mode"]) == 2
    assert set(robots["mode"]) <= {"explore", "cover", "idle"}
    # Integrator robots exploring move v along the heading they were given.
    for i in range(2):
        if decisions["mode"][i] == "explore":
            step = robots["position"][i] - decisions["position"][i]
            assert np.hypot(*step) == pytest.approx(0.1, abs=1e-9)
            assert math.atan2(step[1], step[0]) == pytest.approx(decisions["heading"][i], abs=1e-9)
    assert (robots["path_length"] > 0).all()


class Tracked:
    """A strategy whose instances report their deletion: the simulation owns its instance."""

    deleted = []

    def __init__(self):
        self.id = len(Tracked.deleted) + 1000

    def __call__(self, robot):
        return None if len(robot.cells) == 0 else int(robot.cells[0])

    def __del__(self):
        Tracked.deleted.append(self.id)


dc.register_strategy("tracked_views", Tracked)


def test_the_last_view_frees_the_simulation():
    sim = dc.Simulation(str(OFFICE), strategy="tracked_views", max_iterations=5)
    sim.run()
    view = sim.distance
    before = len(Tracked.deleted)
    del sim
    gc.collect()
    assert len(Tracked.deleted) == before  # the view keeps the simulation (and its strategy) alive
    assert np.isfinite(view).any()
    del view
    gc.collect()
    assert len(Tracked.deleted) == before + 1  # no leak: gone with the last view
