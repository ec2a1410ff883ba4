"""Type stubs for the pedroute module (python/module.cpp, docs/python.md)."""
from typing import Any, Callable, Optional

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
    def to_dict(self) -> dict[str, Any]: ...
    def validate(self) -> None: ...
    def walkable_wkt(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def areas(self) -> list[str]: ...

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
) -> dict[str, Any]:
    """{'summary': dict, 'trajectories': structured array (frame, time, id, x, y, vx, vy), 'fps': float, 'pedestrians': list[dict]}"""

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
