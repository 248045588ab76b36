"""Episode generators (Jumanji style): objects that draw a weighted FlightMesh from a seeded rng.

``FixedRoute`` always flies one route (a fresh perturbation per episode); ``PaperRoutes`` draws
one of the paper's nine routes. Wind is drawn by a ``WindSampler`` (or none).
``generator(rng)`` draws one mesh; :func:`draw_meshes` draws one per rng for the vector
environments, as stacked arrays grouped by topology, the same meshes value for value.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from qfp_graph import PAPER_ROUTES, FlightMesh, JetStreamWind, UniformWind, load_route
from qfp_graph.errors import QfpGraphError
from qfp_graph.limits import check_int, check_mesh_size
from qfp_graph.mesh import MeshBatch, build_meshes, insert_midpoints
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

    @property
    def max_edges(self) -> int:
        w, inner = self.perturbations + 1, len(self._layers.waypoints) - 2
        return 2 * w + (inner - 1) * w * w

    def __call__(self, rng: np.random.Generator) -> FlightMesh:
        return self.draw_batch([rng])[0][1].mesh(0)

    def draw_batch(self, rngs) -> list[tuple[list[int], MeshBatch]]:
        """One mesh per rng (each rng draws its mesh seed, then its wind), as one MeshBatch."""
        seeds, winds = [], []
        for rng in rngs:
            seeds.append(int(rng.integers(2**31)))
            winds.append(self.wind(rng))
        batch = build_meshes(self._layers, seeds, perturbations=self.perturbations, midpoints=0, winds=winds)
        return [(list(range(len(seeds))), batch)]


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

    @property
    def max_edges(self) -> int:
        return max(r.max_edges for r in self.routes)

    def __call__(self, rng: np.random.Generator) -> FlightMesh:
        return self.routes[int(rng.integers(len(self.routes)))](rng)

    def draw_batch(self, rngs) -> list[tuple[list[int], MeshBatch]]:
        """Each rng draws its route, then that route's mesh; one MeshBatch per route drawn."""
        rngs = list(rngs)
        picks: dict[int, list[int]] = {}
        for i, rng in enumerate(rngs):
            picks.setdefault(int(rng.integers(len(self.routes))), []).append(i)
        return [(rows, self.routes[r].draw_batch([rngs[i] for i in rows])[0][1]) for r, rows in picks.items()]


def draw_meshes(generator, rngs) -> list[tuple[list[int], MeshBatch]]:
    """One mesh per rng, as ``generator(rng)`` draws it: (positions in ``rngs``, MeshBatch) groups of
    one topology. A generator without ``draw_batch`` is called once per rng."""
    if hasattr(generator, "draw_batch"):
        return generator.draw_batch(rngs)
    groups = []
    for i, rng in enumerate(rngs):
        mesh = generator(rng)
        if not isinstance(mesh, FlightMesh):
            raise EnvConfigError(f"the generator must return a FlightMesh, got {type(mesh).__name__}")
        groups.append(([i], MeshBatch(mesh, mesh.positions[None], mesh.weights[None], mesh.route, mesh.idents)))
    return groups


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
