"""Type stub of discoverage (the extension discoverage._discoverage). Units: metres [m], radians
[rad], iterations; grids are [y, x] with row 0 at the bottom."""

import os
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

PathLike = Union[str, os.PathLike]
Option = Union[bool, int, float, str, Sequence[Any]]

FREE: int  # truth cell states
OBSTACLE: int
VOID: int
UNKNOWN: int  # belief cell states
KNOWN_FREE: int
KNOWN_OBSTACLE: int
__version__: str

class Map:
    """Ground-truth map: cell states on a grid of `resolution` m, lower-left corner `origin` [m]."""
    @staticmethod
    def from_array(cells: npt.ArrayLike, resolution: float, origin: Tuple[float, float] = (0.0, 0.0),
                   convention: str = "ros") -> "Map":
        """cells [y, x]: "ros" int8 (-1 unknown, 0..100 % occupied) or "cells" (0 free, 1 obstacle, 2 void)."""
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def resolution(self) -> float:
        """cell edge [m]"""
    @property
    def origin(self) -> Tuple[float, float]:
        """lower-left corner of cell (0, 0) [m]"""
    @property
    def path(self) -> str: ...
    @property
    def free_cells(self) -> int: ...
    @property
    def cells(self) -> npt.NDArray[np.uint8]:
        """read-only view [y, x] of the cell states"""
    def save(self, path: PathLike) -> None:
        """.yaml: map_server YAML + PGM; .txt: text map."""

def load_map(path: PathLike, resolution: Optional[float] = None,
             origin: Tuple[float, float] = (0.0, 0.0)) -> Map:
    """.yaml/.yml, .txt, or a bare .pgm/.png (needs resolution [m])."""

class Scenario:
    """A run's configuration; keys set through the scenario reader (the CLI's checks and messages)."""
    def __init__(self, path: Optional[PathLike] = None, *, map: Optional[PathLike] = None,
                 **options: Option) -> None:
        """options: strategy, robots, start, range [m], speed [m/it], robot_radius [m], dynamics,
        theta [rad], sigma [m] | "auto", geodesic, seed, max_iterations, stall_iterations,
        coverage_iterations, period [iterations] | [per robot], random_phase, comm ("ideal" |
        "limited"), comm_range [m], line_of_sight, relay, latency [iterations], loss [0, 1],
        bandwidth [cells/iteration/link],
        forget_after [iterations], params={name: value}, set={"dotted.key": value}."""
    def set(self, key: str, value: Option) -> None: ...
    def save(self, path: PathLike) -> None: ...
    def to_yaml(self) -> str: ...
    map_path: str
    @property
    def strategy(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def robot_count(self) -> int: ...
    @property
    def sensor_range(self) -> float:
        """r [m]"""
    @property
    def speed(self) -> float:
        """v [m/iteration]"""
    @property
    def max_iterations(self) -> int: ...

def load_scenario(path: PathLike) -> Scenario: ...
def parse_scenario(text: str, name: str = "<string>", base_dir: Optional[PathLike] = None) -> Scenario: ...

class Simulation:
    """One run, stepped exactly as `discoverage run`. Grid properties are read-only zero-copy views
    that keep the simulation alive while they exist and change with every step()."""
    def __init__(self, scenario: Union[None, PathLike, Scenario] = None, *,
                 map: Union[None, PathLike, Map] = None, memory_limit: Optional[str] = None,
                 **options: Option) -> None:
        """memory_limit: "4G", "512M", ... (default 75 % of physical memory); over it, ValueError."""
    def step(self) -> bool:
        """One iteration (GIL released); False once the run has ended."""
    def run(self, max_iterations: Optional[int] = None,
            callback: Optional[Callable[["Simulation"], Optional[bool]]] = None) -> str:
        """Steps to the end (or max_iterations steps); callback after each step, False stops."""
    def frontier_targets(self, robot: int) -> dict[str, np.ndarray]:
        """cell, distance [m], transformed (n, 2) T_p(q) [m], heading [rad] of the robot's frontier cells."""
    def write_outputs(self, dir: PathLike, wall_time_s: Optional[float] = None) -> None:
        """metrics.csv, trajectories.csv, summary.json as `discoverage run` writes them."""
    @property
    def status(self) -> str:
        """'running' | 'complete' | 'max_iterations' | 'stalled'"""
    @property
    def iteration(self) -> int: ...
    @property
    def completed_at(self) -> int: ...
    @property
    def robot_count(self) -> int: ...
    @property
    def reachable_free_area(self) -> float:
        """[m^2]"""
    @property
    def explorable_area(self) -> float:
        """[m^2]"""
    @property
    def iteration_cap(self) -> int:
        """limits.max_iterations, or the automatic cap when that is 0"""
    @property
    def wall_time_s(self) -> float: ...
    @property
    def scenario(self) -> Scenario:
        """the resolved configuration (starts, strategy, tunables); save() it to repeat the run"""
    @property
    def strategy(self) -> str: ...
    @property
    def parameters(self) -> dict[str, float]: ...
    @property
    def resolution(self) -> float:
        """[m]"""
    @property
    def origin(self) -> Tuple[float, float]:
        """[m]"""
    @property
    def shape(self) -> Tuple[int, int]:
        """(rows, columns)"""
    @property
    def robots(self) -> dict[str, Any]:
        """position (n, 2) [m], heading [rad], path_length [m], mode"""
    @property
    def decisions(self) -> dict[str, Any]:
        """mode, heading [rad], goal_distance [m], position (n, 2) [m], goal (n, 2) [m]"""
    @property
    def metrics(self) -> dict[str, np.ndarray]:
        """the columns of metrics.csv"""
    @property
    def trajectory(self) -> dict[str, Any]:
        """the columns of trajectories.csv"""
    @property
    def truth(self) -> npt.NDArray[np.uint8]: ...
    @property
    def belief(self) -> npt.NDArray[np.uint8]: ...
    @property
    def frontier_mask(self) -> npt.NDArray[np.uint8]: ...
    @property
    def traversable(self) -> npt.NDArray[np.uint8]: ...
    @property
    def distance(self) -> npt.NDArray[np.float32]:
        """geodesic distance [m], inf where unreached"""
    @property
    def owner(self) -> npt.NDArray[np.int16]: ...
    @property
    def first_corner(self) -> npt.NDArray[np.int32]: ...
    @property
    def visible(self) -> npt.NDArray[np.uint8]: ...
    @property
    def field_complete(self) -> bool: ...

class RobotView:
    """What a Python strategy sees of one robot in one iteration (copies)."""
    robot: int
    robot_count: int
    position: Tuple[float, float]
    cells: npt.NDArray[np.int64]
    distances: npt.NDArray[np.float64]
    transformed: npt.NDArray[np.float64]
    headings: npt.NDArray[np.float64]
    parameters: dict[str, float]
    origin: Tuple[float, float]
    heading: float
    speed: float
    sensor_range: float
    resolution: float
    width: int
    height: int

Answer = Union[None, float, int, Tuple[float, float]]

def strategies() -> list[dict[str, Any]]: ...
def register_strategy(name: str, strategy: Union[Callable[[RobotView], Answer], type], *,
                      citation: str = "", parameters: Iterable[Union[Sequence[Any], Mapping[str, Any]]] = (),
                      field_demand: Optional[Tuple[float, float]] = None) -> None:
    """Returns per robot: heading [rad], (heading, goal_distance [m]), goal cell index, or None (coverage)."""

class Controller:
    """Robot-in-the-loop controller: ROS occupancy grid + poses in, commands out."""
    def __init__(self, scenario: Union[None, PathLike, Scenario] = None, **options: Option) -> None: ...
    def set_map(self, cells: npt.ArrayLike, resolution: float, origin: Tuple[float, float] = (0.0, 0.0)) -> None: ...
    def update_map(self, x0: int, y0: int, cells: npt.ArrayLike) -> None: ...
    def decide(self, poses: npt.ArrayLike) -> dict[str, Any]:
        """poses (n, 3) x [m], y [m], heading [rad] -> mode, heading, goal_distance, goal, step, turning, forward, turn"""
    @property
    def exploration_complete(self) -> bool: ...
    @property
    def has_map(self) -> bool: ...
    @property
    def belief(self) -> npt.NDArray[np.uint8]: ...

def batch(sweep: PathLike, out: PathLike, *, jobs: int = 0, resume: bool = False,
          shard: Optional[str] = None, memory_limit: Optional[str] = None) -> int: ...
def read_runs(path: PathLike) -> dict[str, Any]: ...
