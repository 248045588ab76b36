"""Episode generators (Jumanji style): objects that draw a weighted FlightMesh from a seeded rng.

``FixedRoute`` always flies one route (a fresh perturbation per episode); ``PaperRoutes`` draws
one of the paper's nine routes. Wind is drawn by a ``WindSampler`` (or none).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from qfp_graph import PAPER_ROUTES, FlightMesh, JetStreamWind, UniformWind, build_mesh, load_route
from qfp_graph.errors import QfpGraphError
from qfp_graph.limits import check_int, check_mesh_size
from qfp_graph.mesh import insert_midpoints
from qfp_graph.paper import route_spec
from qfp_graph.routes import Route

from .errors import EnvConfigError


@lru_cache(maxsize=32)
def _route(origin: str, destination: str, waypoints: int | None):
    return load_route(origin, destination, waypoints=waypoints)


@dataclass(frozen=True)
class WindSampler:
    """kind: "none", "uniform" (speed 0..max_kt from any direction) or "jet" (jet stream with peak
    0..max_kt and core latitude 30..55 deg)."""

    kind: str = "none"
    max_kt: float = 120.0

    def __post_init__(self) -> None:
        if self.kind not in ("none", "uniform", "jet"):
            raise EnvConfigError(f"wind kind must be 'none', 'uniform' or 'jet', got {self.kind!r}")
        if not np.isfinite(self.max_kt) or not 0 <= self.max_kt <= 250:
            raise EnvConfigError(f"wind max_kt must be in [0, 250] kt, got {self.max_kt}")

    def __call__(self, rng: np.random.Generator):
        if self.kind == "none":
            return None
        if self.kind == "uniform":
            return UniformWind.from_direction(float(rng.uniform(0, self.max_kt)), float(rng.uniform(0, 360)))
        return JetStreamWind(peak_kt=float(rng.uniform(0, self.max_kt)), core_lat_deg=float(rng.uniform(30, 55)))


class FixedRoute:
    """One route ("New York - Chicago" or "KJFK-KORD"), perturbed anew each episode."""

    def __init__(self, route: str = "New York - Chicago", *, perturbations: int = 5, wind: WindSampler | None = None,
                 waypoints: int | None = None, midpoints: int | None = None) -> None:
        self.perturbations = check_int("perturbations", perturbations, 0, error=EnvConfigError)
        try:
            spec = route_spec(route)
            self.origin, self.destination = spec.origin, spec.destination
            self.waypoints = spec.waypoints if waypoints is None else waypoints
            self.midpoints = spec.midpoints if midpoints is None else midpoints
            self._route = _route(self.origin, self.destination, self.waypoints)
            # Midpoints do not depend on the episode: insert them once, mesh with midpoints=0.
            self._layers = Route(self._route.origin, self._route.destination,
                                 tuple(insert_midpoints(self._route, self.midpoints)))
            check_mesh_size(len(self._layers.waypoints), self.perturbations + 1)
        except QfpGraphError as exc:
            raise EnvConfigError(f"route {route!r}: {exc}") from None
        self.wind = wind or WindSampler()
        self.name = route

    @property
    def max_nodes(self) -> int:
        return (self.perturbations + 1) * (len(self._layers.waypoints) - 2) + 2

    @property
    def max_width(self) -> int:
        return self.perturbations + 1

    def __call__(self, rng: np.random.Generator) -> FlightMesh:
        return build_mesh(self._layers, perturbations=self.perturbations, midpoints=0,
                          seed=int(rng.integers(2**31)), wind=self.wind(rng))


class PaperRoutes:
    """One of the paper's routes per episode, uniformly (or from ``names``)."""

    def __init__(self, names=None, *, perturbations: int = 5, wind: WindSampler | None = None) -> None:
        names = [r.name for r in PAPER_ROUTES] if names is None else list(names)
        if not names:
            raise EnvConfigError("PaperRoutes needs at least one route name")
        self.routes = [FixedRoute(n, perturbations=perturbations, wind=wind) for n in names]

    @property
    def max_nodes(self) -> int:
        return max(r.max_nodes for r in self.routes)

    @property
    def max_width(self) -> int:
        return max(r.max_width for r in self.routes)

    def __call__(self, rng: np.random.Generator) -> FlightMesh:
        return self.routes[int(rng.integers(len(self.routes)))](rng)


def make_generator(route=None, *, perturbations: int = 5, wind: str | WindSampler | None = None):
    """route: None (New York - Chicago), "paper" (all nine), a route name or pair, or a generator."""
    ws = WindSampler(wind) if isinstance(wind, str) else wind
    if route is None:
        return FixedRoute(perturbations=perturbations, wind=ws)
    if route == "paper":
        return PaperRoutes(perturbations=perturbations, wind=ws)
    if isinstance(route, str):
        return FixedRoute(route, perturbations=perturbations, wind=ws)
    if callable(route) and hasattr(route, "max_nodes"):
        return route
    raise EnvConfigError(f"route must be None, 'paper', a route name, or a generator with max_nodes; got {route!r}")
