"""Single-source shortest paths on a FlightMesh: plain functions over one relaxation kernel
(:mod:`qfp_graph.kernel`), one result type.

Methods: ``"array"`` (Dijkstra, unsorted-array queue: the paper's O(V^2) baseline),
``"heap"`` (Dijkstra, binary heap), ``"dag"`` (every node relaxed once in topological order, one
compiled pass over the edges, a layer block at a time on complete meshes: the paper's "parallel
weight update"), ``"minfinder"`` (Dijkstra whose extract-min is any
:class:`~qfp_graph.minfinder.MinFinder`, e.g. quantum minimum finding).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import kernel
from .errors import SolverError
from .kernel import new_state, path_from_pred, relax
from .mesh import FlightMesh
from .minfinder import ClassicalMinFinder, MinFinder

METHODS = ("array", "heap", "dag", "minfinder")


class NegativeWeightError(SolverError):
    """A weight is negative or NaN: Dijkstra and the DAG relaxation need weights >= 0."""


class UnreachableError(SolverError):
    """No path leads from the source to the target."""


@dataclass(frozen=True)
class ShortestPath:
    """Result of every method.

    path: node ids from source to target; cost_kg: total fuel (kg); expansions: nodes settled
    (taken from the queue, or relaxed layer by layer for "dag"); min_finder: summed cost
    counters of the min-finder ("minfinder" method) plus ``non_minimum_extractions`` (times the
    min-finder returned a node that was not a minimum) and ``reopened`` (settled nodes whose
    distance later fell). ``exact`` is False only when a non-minimum was extracted.
    """

    path: np.ndarray
    cost_kg: float
    expansions: int
    method: str
    distances_kg: np.ndarray
    min_finder: dict[str, float] = field(default_factory=dict)
    exact: bool = True

    def __repr__(self) -> str:
        return (f"ShortestPath(method={self.method!r}, cost_kg={self.cost_kg:.3f}, "
                f"expansions={self.expansions}, nodes={len(self.path)})")


def shortest_path(mesh: FlightMesh, method: str = "dag", *, min_finder: MinFinder | None = None) -> ShortestPath:
    """Shortest (least-fuel) path from ``mesh.source`` to ``mesh.target``."""
    if method not in METHODS:
        raise SolverError(f"unknown method {method!r}; allowed: {METHODS}")
    if not isinstance(mesh, FlightMesh):
        raise SolverError(f"shortest_path needs a FlightMesh, got {type(mesh).__name__}")
    _check_weights(mesh)
    if method == "minfinder":
        finder = min_finder if min_finder is not None else ClassicalMinFinder()
        if not callable(getattr(finder, "find_min", None)):
            raise SolverError(f"min_finder must have a find_min(values) method, got {type(finder).__name__}")
        return _dijkstra_minfinder(mesh, finder)
    if min_finder is not None:
        raise SolverError(f"min_finder is only used by method='minfinder', not {method!r}")
    return {"array": _dijkstra_array, "heap": _dijkstra_heap, "dag": _dag}[method](mesh)


def _check_weights(mesh: FlightMesh) -> None:
    i = mesh.first_invalid_weight
    if i is not None:
        raise NegativeWeightError(f"edge {i} ({mesh.edge_src[i]}->{mesh.edge_dst[i]}) has weight "
                                  f"{mesh.weights[i]}; weights must be >= 0 and not NaN")


def dag_distances(mesh: FlightMesh) -> np.ndarray:
    """(V,) least fuel (kg) from ``mesh.source`` to every node, inf where unreachable: the "dag"
    method's forward pass alone (no predecessors, no path)."""
    if not isinstance(mesh, FlightMesh):
        raise SolverError(f"dag_distances needs a FlightMesh, got {type(mesh).__name__}")
    _check_weights(mesh)
    return _dag_state(mesh)[0]


def dijkstra_expansions(mesh: FlightMesh, distances_kg=None) -> int:
    """How many nodes Dijkstra (the "heap" and "array" methods) settles on ``mesh``, from the exact
    distances (default: :func:`dag_distances`) instead of running it: every node as close as the
    target or closer. Ties break by node id and the target is the mesh's last node, so every node
    at the target's distance is settled before it."""
    d = dag_distances(mesh) if distances_kg is None else np.asarray(distances_kg, dtype=float)
    if d.shape != (mesh.num_nodes,):
        raise SolverError(f"distances_kg must have shape ({mesh.num_nodes},), got {d.shape}")
    dt = d[mesh.target]
    if not np.isfinite(dt):
        raise UnreachableError(f"target node {mesh.target} cannot be reached from source node {mesh.source}")
    return int(np.count_nonzero(d <= dt))


def _result(mesh, dist, pred, expansions, method, stats=None, exact=True) -> ShortestPath:
    t = mesh.target
    if not np.isfinite(dist[t]):
        raise UnreachableError(f"target node {t} cannot be reached from source node {mesh.source}")
    nodes = path_from_pred(pred, mesh.source, t)
    # After a non-minimum extraction, predecessors may have improved since dist[t] was set:
    # the predecessor chain is then a real path at most dist[t]; report its own cost.
    cost = float(dist[t]) if exact else path_cost_kg(mesh, nodes)
    return ShortestPath(nodes, cost, int(expansions), method, dist, dict(stats or {}), exact)


def path_cost_kg(mesh: FlightMesh, path) -> float:
    """Sum of the edge weights (kg) along a node path; raises if a step is not an edge."""
    indptr, dst, w = mesh.indptr, mesh.edge_dst, mesh.weights
    total = 0.0
    for u, v in zip(np.asarray(path[:-1]).tolist(), np.asarray(path[1:]).tolist()):
        hit = np.flatnonzero(dst[indptr[u]:indptr[u + 1]] == v)
        if hit.size == 0:
            raise SolverError(f"path step {u}->{v} is not an edge of the mesh")
        total += float(w[indptr[u] + hit[0]])
    return total


def _csr(mesh: FlightMesh):
    return mesh.indptr, mesh.edge_dst, mesh.weights


def _dijkstra_array(mesh: FlightMesh) -> ShortestPath:
    state = new_state(mesh.num_nodes, mesh.source)
    expansions = kernel.dijkstra_array(*_csr(mesh), *state, mesh.target)
    return _result(mesh, state[0], state[1], expansions, "array")


def _dijkstra_heap(mesh: FlightMesh) -> ShortestPath:
    state = new_state(mesh.num_nodes, mesh.source)
    expansions = kernel.dijkstra_heap(*_csr(mesh), *state, mesh.target)
    return _result(mesh, state[0], state[1], expansions, "heap")


def _dag_state(mesh: FlightMesh):
    state = new_state(mesh.num_nodes, mesh.source)
    if mesh.complete:
        kernel.dag_pass_complete(mesh.indptr, mesh.weights, state[0], state[1], mesh.layer_ptr)
    else:
        kernel.dag_pass(*_csr(mesh), *state)
    return state


def _dag(mesh: FlightMesh) -> ShortestPath:
    dist, pred, *_ = _dag_state(mesh)
    return _result(mesh, dist, pred, mesh.num_nodes, "dag")


def _dijkstra_minfinder(mesh: FlightMesh, finder: MinFinder) -> ShortestPath:
    dist, pred, frontier, settled, improved = new_state(mesh.num_nodes, mesh.source)
    csr = _csr(mesh)
    stats: dict[str, float] = {"non_minimum_extractions": 0, "reopened": 0}
    expansions = 0
    while True:
        cand = np.flatnonzero(frontier)
        if cand.size == 0:
            break
        values = dist[cand]
        found = finder.find_min(values)
        k = int(found.index)
        if not 0 <= k < cand.size:
            raise SolverError(f"min_finder returned index {k} for {cand.size} values; allowed: 0..{cand.size - 1}")
        for name, val in found.cost.items():
            stats[name] = stats.get(name, 0) + val
        if values[k] > values.min():
            stats["non_minimum_extractions"] += 1
        u = int(cand[k])
        frontier[u] = 0
        settled[u] = 1
        expansions += 1
        if u == mesh.target:
            break
        stats["reopened"] += relax(u, *csr, dist, pred, frontier, settled, improved)[1]
    exact = stats["non_minimum_extractions"] == 0
    return _result(mesh, dist, pred, expansions, "minfinder", stats, exact)
