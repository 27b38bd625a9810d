"""Views that outlive their simulation, run under valgrind by ctest (python_views_memcheck):
no read of freed memory while the views are used after `del sim`, none when they go."""

import gc
import discoverage as dc
sim = dc.Simulation(robots=2, seed=3, max_iterations=20)
sim.run()
views = [sim.belief, sim.distance, sim.owner, sim.truth, sim.frontier_mask, sim.first_corner]
expected = [v.copy() for v in views]
del sim
gc.collect()
assert all((v == e).all() for v, e in zip(views, expected))
del views
gc.collect()
print("done")
