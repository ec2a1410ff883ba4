"""Type stubs for the pedroute module (python/module.cpp, docs/python.md)."""
import os
from typing import Any, Callable, Iterator, Optional

import numpy as np
import numpy.typing as npt

class ScenarioError(ValueError):
    file: str
    pointer: str
    reason: str

class Scenario:
    @staticmethod
    def load(path: str) -> "Scenario": ...
    @staticmethod
    def from_dict(d: dict[str, Any]) -> "Scenario": ...
    @staticmethod
    def from_wkt(
        walkable_wkt: str | Any,
        areas: dict[str, tuple[str, str | Any]] = {},
        obstacles: list[str | Any] = [],
        lines: dict[str, tuple[tuple[float, float], tuple[float, float]]] = {},
        stairs: dict[str, tuple[str | Any, tuple[float, float], float, float]] = {},
        **sections: Any,
    ) -> "Scenario":
        """Walkable POLYGON/MULTIPOLYGON (holes = obstacles), areas {name: (kind, wkt)}, stairs {name: (wkt,
        (ux, uy), up_factor, down_factor)}; WKT text or shapely geometries; other sections as the scenario
        file's keys. Raises ScenarioError (pointer, reason)."""
    def to_dict(self) -> dict[str, Any]: ...
    def validate(self) -> None: ...
    def walkable_wkt(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def areas(self) -> list[str]: ...

class RunResult:
    """One run. Also readable as the first cut's dict: r["summary"], r["trajectories"], r["fps"], r["pedestrians"]."""
    @property
    def summary(self) -> dict[str, Any]: ...
    @property
    def trajectories(self) -> npt.NDArray[np.void]:
        """Read-only structured array (frame, time, id, x, y, vx, vy), rows in (frame, id) order."""
    @property
    def fps(self) -> float: ...
    @property
    def pedestrians(self) -> list[dict[str, Any]]:
        """One dict per pedestrian: id, group, type, route, v0, radius, scheduled_s, created_s,
        entry_delay_s, premovement_s, measurement_entry_s, arrival_s, exit (area name or None);
        the columns of pedestrians.csv."""
    def __getitem__(self, key: str) -> Any: ...
    def __contains__(self, key: str) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def keys(self) -> list[str]: ...
    def to_sqlite(self, path: str) -> None:
        """Writes trajectories.sqlite as `pedroute simulate` does (JuPedSim layout, PedPy reads it): the same bytes."""

class Simulation:
    """A run stepped from Python; stepping to the end gives the RunResult simulate() gives."""
    def __init__(self, scenario: Scenario, seed: int = 1, dynamic_potential: bool = False, threads: int = 1,
                 fps: float = 0.0) -> None: ...
    def step(self, n: int = 1) -> bool:
        """Up to n time steps; whether anyone is still walking or still to come (and time is left)."""
    @property
    def time(self) -> float: ...
    def agents(self) -> dict[str, npt.NDArray[Any]]:
        """Arrays id, group, x, y, vx, vy, route, target (index into target_names), v0, radius."""
    @property
    def target_names(self) -> list[str]: ...
    def add_agent(self, x: float, y: float, group: int | str = 0, route: Optional[int] = None, v0: float = 0.0,
                  radius: float = 0.0) -> int:
        """Adds a walking pedestrian now; its id. ValueError (reason) for a bad spot, group, route, v0, radius."""
    def set_route(self, agent_id: int, route_index: int) -> None:
        """Sends a walking pedestrian along another route of its group, from that route's first area."""
    def result(self) -> RunResult: ...

def distance_field(scenario: Scenario, target: str, wall_penalty: bool = True, order: int = 2) -> dict[str, Any]:
    """{'values': (ny, nx) float array, 'walkable': (ny, nx) bool array, 'grid': {x0, y0, cell_size, nx, ny}, 'target': str}"""

def routes(scenario: Scenario) -> list[dict[str, Any]]:
    """[{'name', 'origin', 'destination', 'areas', 'length_m', 'intermediate_areas': [{'name', 'downstream', 'level_m', 'wkt', 'outline'}]}]"""

def with_routes(scenario: Scenario) -> Scenario: ...

def simulate(
    scenario: Scenario,
    seed: int = 1,
    dynamic_potential: bool = False,
    threads: int = 1,
    fps: float = 0.0,
    callback: Optional[Callable[[int, float, int], None]] = None,
    callback_every: int = 0,
) -> RunResult: ...

def assign(
    scenario: Scenario,
    method: str = "",
    init: str = "equal",
    replications: int = 0,
    max_iterations: int = 0,
    seed: int = 1,
    threads: int = 0,
    group: str = "",
) -> dict[str, Any]:
    """Iterations as arrays: shares, counts, mean_travel_time_s (iterations × routes), relative_gap, spread_s, overall_mean_s."""

def verify(
    out: Optional[str | os.PathLike[str]] = None,
    quick: bool = False,
    model: Optional[str | os.PathLike[str] | dict[str, Any]] = None,
    threads: int = 0,
    dynamic_potential: bool = False,
) -> dict[str, Any]:
    """`pedroute verify [--quick] [--model] [--dynamic-potential]` into `out` (temporary when None): {'results': results.json as a dict,
    'passed': int, 'failed': int, 'not_applicable': int, 'out': str | None}. Ctrl-C raises KeyboardInterrupt."""

def study(
    scenario: Scenario,
    replications: int = 100,
    seed: int = 1,
    out: Optional[str | os.PathLike[str]] = None,
    threads: int = 0,
    assignment_replications: int = 0,
    config: Optional[str | os.PathLike[str] | dict[str, Any]] = None,
) -> dict[str, Any]:
    """`pedroute study [--config]` into `out` (temporary when None): {'table1': dict, 'runs': {column: {field: array}},
    'assignment': {start: dict}, 'out': str | None}. Ctrl-C raises KeyboardInterrupt."""
