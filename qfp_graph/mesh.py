"""The layered flight mesh: a DAG stored as numpy arrays.

Layer 0 is the origin airport and layer L-1 the destination (one node each). Every
intermediate layer holds the route's node plus ``perturbations`` perturbed copies, and each
node is connected to every node of the next layer. Edges are sorted by source node.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property, lru_cache

import networkx as nx
import numpy as np
from scipy.sparse import csr_array

from .errors import MeshError
from .fuel import PaperCruiseModel, edges_fuel_kg, fuel_model
from .geo import M_PER_DEG_LAT, great_circle_m, intermediate_points
from .limits import MAX_LAYERS, check_int, check_mesh_size
from .routes import Route, Waypoint
from .seeded_uniform import fast_seeds, uniform_rows
from .units import A320_CEILING_FT
from .wind import StackedWind

#: Default perturbation steps (the "granularity" of the paper's perturbation).
DEFAULT_LAT_STEP_DEG = 0.2
DEFAULT_LON_STEP_DEG = 0.2
DEFAULT_ALT_STEP_FT = 2_000.0


#: Meshes per pass of :func:`build_meshes`'s fuel computation.
FUEL_CHUNK_MESHES = 32

#: FlightMesh's cached arrays that depend on the topology alone (shared by ``_same_topology``)
TOPOLOGY_CACHE = ("layer_of", "indptr", "edge_layer_ptr")


@dataclass(frozen=True, eq=False)
class FlightMesh:
    """A layered DAG as arrays.

    positions: (V, 3) float, lat_deg, lon_deg, alt_ft per node.
    layer_ptr: (L+1,) int, nodes of layer i are ``layer_ptr[i]:layer_ptr[i+1]``.
    edge_src, edge_dst: (E,) int64, sorted by source; every edge goes from layer i to i+1.
    weights: (E,) float, kg of fuel per edge (non-negative for the solvers).
    """

    positions: np.ndarray
    layer_ptr: np.ndarray
    edge_src: np.ndarray
    edge_dst: np.ndarray
    weights: np.ndarray
    route: Route | None = None
    idents: tuple[str, ...] = ()
    complete: bool = field(init=False)

    def __post_init__(self) -> None:
        pos = _frozen(self.positions, float)
        ptr = _frozen(self.layer_ptr, np.int64)
        src = _frozen(self.edge_src, np.int64)
        dst = _frozen(self.edge_dst, np.int64)
        w = _frozen(self.weights, float)
        if pos.ndim != 2 or pos.shape[1] != 3:
            raise MeshError(f"positions must have shape (V, 3), got {pos.shape}")
        v = pos.shape[0]
        if ptr.ndim != 1 or ptr.size < 3 or ptr[0] != 0 or ptr[-1] != v or np.any(np.diff(ptr) < 1):
            raise MeshError(
                f"layer_ptr must rise strictly from 0 to V={v} over at least 2 layers, got {ptr[:8]}..."
            )
        if ptr[1] != 1 or ptr[-1] - ptr[-2] != 1:
            raise MeshError("the first and last layers must hold exactly one node (the airports)")
        if not (src.shape == dst.shape == w.shape) or src.ndim != 1:
            raise MeshError(f"edge_src, edge_dst, weights must be 1-D of one length, got {src.shape}, {dst.shape}, {w.shape}")
        if src.size and (src.min() < 0 or dst.min() < 0 or src.max() >= v or dst.max() >= v):
            raise MeshError(f"edge endpoints must be node ids in [0, {v})")
        if np.any(np.diff(src) < 0):
            raise MeshError("edges must be sorted by source node (edge_src non-decreasing)")
        layer = np.repeat(np.arange(ptr.size - 1), np.diff(ptr))
        if np.any(layer[dst] != layer[src] + 1):
            bad = int(np.flatnonzero(layer[dst] != layer[src] + 1)[0])
            raise MeshError(f"edge {bad} ({src[bad]}->{dst[bad]}) does not go from one layer to the next")
        complete = _is_complete(ptr, src, dst)
        if not complete and src.size:
            keys = src * v + dst
            if np.unique(keys).size != keys.size:
                raise MeshError("duplicate edges (same source and destination) are not allowed")
        for name, arr in (("positions", pos), ("layer_ptr", ptr), ("edge_src", src), ("edge_dst", dst), ("weights", w)):
            object.__setattr__(self, name, arr)
        object.__setattr__(self, "complete", complete)
        object.__setattr__(self, "idents", tuple(self.idents))

    # --- sizes and endpoints ---
    @property
    def num_nodes(self) -> int:
        return int(self.positions.shape[0])

    @property
    def num_edges(self) -> int:
        return int(self.edge_src.shape[0])

    @property
    def num_layers(self) -> int:
        return int(self.layer_ptr.size - 1)

    @property
    def source(self) -> int:
        """Node id of the origin airport (always 0)."""
        return 0

    @property
    def target(self) -> int:
        """Node id of the destination airport (always V-1)."""
        return self.num_nodes - 1

    # Topology-derived arrays: computed once per mesh (read-only) and shared by the meshes
    # ``_same_topology`` makes, since they depend on the edges alone.
    @cached_property
    def layer_of(self) -> np.ndarray:
        """(V,) layer index of every node."""
        return _frozen(np.repeat(np.arange(self.num_layers), np.diff(self.layer_ptr)), np.int64)

    @property
    def original_path(self) -> np.ndarray:
        """(L,) node ids of the unperturbed route: the first node of every layer (the route's own
        waypoints and midpoints; the perturbed copies follow it in its layer)."""
        return self.layer_ptr[:-1].copy()

    @property
    def layer_sizes(self) -> np.ndarray:
        return np.diff(self.layer_ptr)

    @cached_property
    def indptr(self) -> np.ndarray:
        """CSR row pointer (V+1,): out-edges of u are ``indptr[u]:indptr[u+1]``."""
        return _frozen(np.searchsorted(self.edge_src, np.arange(self.num_nodes + 1)), np.int64)

    @cached_property
    def edge_layer_ptr(self) -> np.ndarray:
        """(L,) edge offsets: edges leaving layer i are ``edge_layer_ptr[i]:edge_layer_ptr[i+1]``."""
        return _frozen(np.searchsorted(self.edge_src, self.layer_ptr[:-1]), np.int64)

    @cached_property
    def first_invalid_weight(self) -> int | None:
        """Index of the first negative or NaN weight, or None (computed once: weights are immutable)."""
        bad = np.flatnonzero(~(self.weights >= 0))
        return int(bad[0]) if bad.size else None

    @cached_property
    def layer_blocks(self) -> list[np.ndarray]:
        """For a complete mesh: per layer i, the (n_i, n_{i+1}) weight matrix (views, no copy)."""
        if not self.complete:
            raise MeshError("layer_blocks needs a complete mesh (every layer fully connected to the next)")
        sizes = self.layer_sizes.tolist()
        eptr = self.edge_layer_ptr.tolist() + [self.num_edges]
        return [self.weights[eptr[i]:eptr[i + 1]].reshape(sizes[i], sizes[i + 1]) for i in range(len(sizes) - 1)]

    # --- derived meshes and views ---
    def with_weights(self, weights: np.ndarray) -> FlightMesh:
        """Same topology, new per-edge weights (kg)."""
        return self._same_topology(self.positions, weights, self.route, self.idents)

    def _same_topology(self, positions, weights, route, idents) -> FlightMesh:
        """A mesh sharing this one's validated (read-only) topology: only the new arrays are checked."""
        pos, w = _frozen(positions, float), _frozen(weights, float)
        if pos.shape != self.positions.shape:
            raise MeshError(f"positions must have shape {self.positions.shape}, got {pos.shape}")
        if w.shape != (self.num_edges,):
            raise MeshError(f"weights must have shape ({self.num_edges},), got {w.shape}")
        new = object.__new__(FlightMesh)
        for name, value in (("positions", pos), ("layer_ptr", self.layer_ptr), ("edge_src", self.edge_src),
                            ("edge_dst", self.edge_dst), ("weights", w), ("route", route), ("idents", tuple(idents)),
                            ("complete", self.complete)):
            object.__setattr__(new, name, value)
        for name in TOPOLOGY_CACHE:
            new.__dict__[name] = getattr(self, name)
        return new

    def to_networkx(self):
        """A networkx.DiGraph with node attributes lat_deg, lon_deg, alt_ft, layer and edge 'weight' (kg)."""
        g = nx.DiGraph()
        layer = self.layer_of
        for i, (la, lo, h) in enumerate(self.positions):
            g.add_node(i, lat_deg=float(la), lon_deg=float(lo), alt_ft=float(h), layer=int(layer[i]))
        g.add_weighted_edges_from(zip(self.edge_src.tolist(), self.edge_dst.tolist(), self.weights.tolist()))
        return g

    def to_csr(self):
        """scipy.sparse.csr_array (V x V) of the weights (explicit zeros kept)."""
        return csr_array((self.weights, self.edge_dst, self.indptr), shape=(self.num_nodes, self.num_nodes))

    def __repr__(self) -> str:
        name = f"{self.route.origin}-{self.route.destination}, " if self.route else ""
        return f"FlightMesh({name}V={self.num_nodes}, E={self.num_edges}, L={self.num_layers})"


def _frozen(x, dtype) -> np.ndarray:
    """A read-only contiguous array: shared when it already is one (another mesh's), else a copy,
    so that a caller's own array is never frozen or aliased."""
    if isinstance(x, np.ndarray) and not x.flags.writeable and x.flags.c_contiguous and x.dtype == dtype:
        return x
    arr = np.array(x, dtype=dtype, copy=True, order="C")
    arr.setflags(write=False)
    return arr


def _is_complete(ptr: np.ndarray, src: np.ndarray, dst: np.ndarray) -> bool:
    """True when each layer is fully connected to the next, edges in (src, dst) row-major order."""
    sizes = np.diff(ptr)
    if src.size != int(np.sum(sizes[:-1] * sizes[1:])):
        return False
    ref_src, ref_dst = complete_edges(ptr)
    return bool(np.array_equal(src, ref_src) and np.array_equal(dst, ref_dst))


def complete_edges(layer_ptr: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edges of a fully connected layered DAG, sorted by (src, dst): vectorized, O(E)."""
    ptr = np.asarray(layer_ptr, dtype=np.int64)
    sizes = np.diff(ptr)
    n_from, n_to = sizes[:-1], sizes[1:]
    src = np.repeat(np.arange(ptr[-2], dtype=np.int64), np.repeat(n_to, n_from))
    # For each source node, the destinations are the whole next layer, in order.
    per_src_first = np.repeat(ptr[1:-1], n_from)  # first dst node for every source
    per_src_count = np.repeat(n_to, n_from)
    offsets = np.arange(src.size, dtype=np.int64) - np.repeat(np.cumsum(per_src_count) - per_src_count, per_src_count)
    dst = np.repeat(per_src_first, per_src_count) + offsets
    return src, dst


def insert_midpoints(route: Route, midpoints: int) -> list[Waypoint]:
    """Split the longest leg at its great-circle midpoint, ``midpoints`` times (ties: first leg)."""
    midpoints = check_int("midpoints", midpoints, 0, max(MAX_LAYERS - len(route.waypoints), 0), MeshError)
    wps = list(route.waypoints)
    count = 0
    for _ in range(int(midpoints)):
        p = np.array([[w.lat_deg, w.lon_deg] for w in wps])
        legs = great_circle_m(p[:-1, 0], p[:-1, 1], p[1:, 0], p[1:, 1])
        i = int(np.argmax(legs))
        a, b = wps[i], wps[i + 1]
        lat, lon = intermediate_points(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, [0.5])
        count += 1
        mid = Waypoint(f"MID{count:03d}", float(lat[0]), float(lon[0]), (a.alt_ft + b.alt_ft) / 2.0, "midpoint")
        wps.insert(i + 1, mid)
    return wps


def build_mesh(
    route: Route,
    *,
    perturbations: int = 5,
    midpoints: int = 0,
    lat_step_deg: float = DEFAULT_LAT_STEP_DEG,
    lon_step_deg: float = DEFAULT_LON_STEP_DEG,
    alt_step_ft: float = DEFAULT_ALT_STEP_FT,
    seed: int | np.random.Generator | None = 0,
    fuel=None,
    wind=None,
) -> FlightMesh:
    """Mesh a route and weight every edge with kg of fuel.

    midpoints: how many to insert (the paper's count for its routes is ``PaperRoute.midpoints``;
    :meth:`qfp_graph.paper.PaperRoute.mesh` passes it). Perturbed copy j of a node is offset by
    ``step * u`` with u uniform in [-1, 1] per axis, drawn from ``seed``; altitudes are clipped to
    [0, A320_CEILING_FT] ft. Sizes are checked (:mod:`qfp_graph.limits`) before anything is built.
    fuel: a fuel model (default :class:`qfp_graph.fuel.PaperCruiseModel`); wind: a wind field or None.
    The mesh is :func:`build_meshes` with one seed.
    """
    return build_meshes(route, [seed], perturbations=perturbations, midpoints=midpoints, lat_step_deg=lat_step_deg,
                        lon_step_deg=lon_step_deg, alt_step_ft=alt_step_ft, fuel=fuel, winds=[wind]).mesh(0)


@dataclass(frozen=True, eq=False)
class MeshBatch:
    """k meshes of one route and topology, as stacked arrays (no per-mesh objects).

    topology: the shared FlightMesh (only its structure is read: layers, edges); positions (k, V, 3)
    lat_deg, lon_deg, alt_ft; weights (k, E) kg. ``mesh(i)`` is mesh i as a FlightMesh.
    """

    topology: FlightMesh
    positions: np.ndarray
    weights: np.ndarray
    route: Route
    idents: tuple[str, ...]

    def __len__(self) -> int:
        return int(self.weights.shape[0])

    def mesh(self, i: int) -> FlightMesh:
        return self.topology._same_topology(self.positions[i], self.weights[i], self.route, self.idents)


def build_meshes(
    route: Route,
    seeds,
    *,
    perturbations: int = 5,
    midpoints: int = 0,
    lat_step_deg: float = DEFAULT_LAT_STEP_DEG,
    lon_step_deg: float = DEFAULT_LON_STEP_DEG,
    alt_step_ft: float = DEFAULT_ALT_STEP_FT,
    fuel=None,
    winds=None,
) -> MeshBatch:
    """:func:`build_mesh` for many seeds at once (one wind field or None per seed): mesh i equals
    ``build_mesh(route, seed=seeds[i], wind=winds[i], ...)`` value for value, with the fuel of all
    k meshes computed in one pass over k x E edges."""
    perturbations = check_int("perturbations", perturbations, 0, error=MeshError)
    midpoints = check_int("midpoints", midpoints, 0, error=MeshError)
    check_mesh_size(len(route.waypoints) + midpoints, perturbations + 1)
    for name, v in (("lat_step_deg", lat_step_deg), ("lon_step_deg", lon_step_deg), ("alt_step_ft", alt_step_ft)):
        if not np.isfinite(v) or v < 0:
            raise MeshError(f"{name} must be a finite number >= 0, got {v!r}")
    seeds = list(seeds)
    winds = [None] * len(seeds) if winds is None else list(winds)
    if not seeds or len(winds) != len(seeds):
        raise MeshError(f"build_meshes needs at least one seed and one wind (or None) per seed, "
                        f"got {len(seeds)} seeds and {len(winds)} winds")
    c = perturbations + 1
    base, idents = _route_layers(route, midpoints, c)
    n_layers = base.shape[0]
    if n_layers < 3:
        raise MeshError(f"a mesh needs at least 3 layers (an intermediate one), got {n_layers}")
    k, inner = len(seeds), base[1:-1]  # (L-2, 3)
    steps = np.array([lat_step_deg, lon_step_deg, alt_step_ft])
    shape = (inner.shape[0], c - 1, 3)
    ints = fast_seeds(seeds)
    if ints is not None:  # default_rng(s).uniform(-1, 1, shape) for each, without building k Generators
        offsets = uniform_rows(ints, -1.0, 1.0, math.prod(shape)).reshape(k, *shape)
    else:
        offsets = np.stack([np.random.default_rng(s).uniform(-1.0, 1.0, size=shape) for s in seeds])
    copies = inner[None, :, None, :] + np.concatenate([np.zeros((k, inner.shape[0], 1, 3)), offsets * steps], axis=2)
    copies[..., 0] = np.clip(copies[..., 0], -90.0, 90.0)
    copies[..., 1] = (copies[..., 1] + 180.0) % 360.0 - 180.0
    copies[..., 2] = np.clip(copies[..., 2], 0.0, A320_CEILING_FT)
    positions = np.concatenate([np.broadcast_to(base[:1], (k, 1, 3)), copies.reshape(k, -1, 3),
                                np.broadcast_to(base[-1:], (k, 1, 3))], axis=1)
    topology = _complete_topology(n_layers, c)
    src, dst = topology.edge_src, topology.edge_dst
    model = fuel_model(fuel) if isinstance(fuel, str) else fuel or PaperCruiseModel()
    weights = np.empty((k, src.size))
    calm = [i for i, w in enumerate(winds) if w is None]
    windy = [i for i, w in enumerate(winds) if w is not None]
    columns = np.moveaxis(positions, 2, 0)  # (3, k, V)
    for rows in (calm, windy):
        # In chunks whose temporaries stay in cache (measured: 32 meshes of 732 edges run 1.6x faster
        # per mesh than 1 024 at once).
        for c0 in range(0, len(rows), FUEL_CHUNK_MESHES):
            part = rows[c0:c0 + FUEL_CHUNK_MESHES]
            wind = StackedWind(tuple(winds[i] for i in part)) if winds[part[0]] is not None else None
            weights[part] = edges_fuel_kg(columns[:, part], src, dst, model, wind=wind)
    return MeshBatch(topology, positions, weights, route, idents)


@lru_cache(maxsize=64)
def _route_layers(route: Route, midpoints: int, width: int) -> tuple[np.ndarray, tuple[str, ...]]:
    """A route's layer centres ((L, 3) lat_deg, lon_deg, alt_ft; read-only) after inserting midpoints,
    and the node identifiers of its ``width``-wide mesh; built once per route (an episode's mesh
    differs from the last only in its perturbations)."""
    wps = insert_midpoints(route, midpoints)
    base = _frozen([[w.lat_deg, w.lon_deg, w.alt_ft] for w in wps], float)
    idents = [wps[0].ident]
    for w in wps[1:-1]:
        idents.extend([w.ident] + [f"{w.ident}~{j}" for j in range(1, width)])
    idents.append(wps[-1].ident)
    return base, tuple(idents)


@lru_cache(maxsize=64)
def _complete_topology(n_layers: int, width: int) -> FlightMesh:
    """The validated topology of a complete mesh (1, width, ..., width, 1 nodes), built once per shape."""
    sizes = np.concatenate([[1], np.full(n_layers - 2, width), [1]])
    layer_ptr = np.concatenate([[0], np.cumsum(sizes)])
    src, dst = complete_edges(layer_ptr)
    return FlightMesh(np.zeros((int(layer_ptr[-1]), 3)), layer_ptr, src, dst, np.zeros(src.size))


def synthetic_mesh(
    layers: int, width: int, *, seed: int = 0, lat0_deg: float = 40.0, lon0_deg: float = -100.0,
    fuel=None,
) -> FlightMesh:
    """A large benchmark mesh: ``width`` nodes in each of ``layers - 2`` intermediate layers.

    Route: a straight eastbound line of ``layers`` points 5 km apart at FL350 from
    (lat0_deg, lon0_deg); perturbations = width - 1.
    """
    layers = check_int("layers", layers, 3, MAX_LAYERS, MeshError)
    width = check_int("width", width, 1, error=MeshError)
    check_mesh_size(layers, width)
    lon = lon0_deg + np.arange(layers) * 5_000.0 / (M_PER_DEG_LAT * np.cos(np.radians(lat0_deg)))
    wps = tuple(
        Waypoint(f"S{i:05d}", lat0_deg, float((x + 180.0) % 360.0 - 180.0), 35_000.0 if 0 < i < layers - 1 else 0.0,
                 "airport" if i in (0, layers - 1) else "gc")
        for i, x in enumerate(lon)
    )
    route = Route("SYN0", "SYN1", wps)
    return build_mesh(route, perturbations=width - 1, midpoints=0, seed=seed, fuel=fuel)
