"""The state of one DijkstraExpansion-v0 episode, as one dataclass (Jumanji's ``State``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from qfp_graph import FlightMesh, NegativeWeightError, UnreachableError
from qfp_graph.kernel import dag_distances_rows, new_state

#: Observed distance of an unreached node or of padding (a finite sentinel above every real value).
UNREACHED = 2.0


@dataclass(eq=False)
class EpisodeState:
    """Everything an episode changes or needs, padded to ``capacity`` nodes (C).

    dist (C,) float64 kg (inf: unreached), pred (C,) int64, frontier / settled (C,) int8: the
    search (see :mod:`qfp_graph.kernel`); improved (C,) int64: the kernel's scratch buffer.
    node_mask (C,) int8, position (C, 3) float32 lat_deg, lon_deg, alt_ft, layer (C,) int32: the
    mesh, padded. scale_kg: sum of every layer's heaviest edge, an upper bound of any path's fuel.
    optimum_kg, optimum_expansions: the exact optimum and the nodes Dijkstra itself settles.
    path / path_kg: set when the destination is settled.
    """

    mesh: FlightMesh
    dist: np.ndarray
    pred: np.ndarray
    frontier: np.ndarray
    settled: np.ndarray
    improved: np.ndarray
    node_mask: np.ndarray
    position: np.ndarray
    layer: np.ndarray
    scale_kg: float
    optimum_kg: float
    optimum_expansions: int
    max_steps: int
    steps: int = 0
    reopened: int = 0
    path: np.ndarray | None = None
    path_kg: float | None = None

    @classmethod
    def start(cls, mesh: FlightMesh, capacity: int, max_steps: int | None = None) -> EpisodeState:
        v = mesh.num_nodes
        node_mask = np.zeros(capacity, dtype=np.int8)
        node_mask[:v] = 1
        position = np.zeros((capacity, 3), dtype=np.float32)
        position[:v] = mesh.positions
        layer = np.full(capacity, -1, dtype=np.int32)
        layer[:v] = mesh.layer_of
        scale, optimum, expansions = episode_stats(mesh, mesh.weights[None])
        return cls(mesh, *new_state(v, mesh.source, capacity), node_mask, position, layer, float(scale[0]),
                   float(optimum[0]), int(expansions[0]), max_steps or 4 * v)

    @property
    def regret(self) -> float | None:
        """Relative excess fuel of the path found over the optimum (None before termination)."""
        if self.path_kg is None:
            return None
        return (self.path_kg - self.optimum_kg) / self.optimum_kg if self.optimum_kg > 0 else 0.0

    def observed_distance(self) -> np.ndarray:
        """(C,) float32: dist / scale_kg in [0, 1], UNREACHED where unreached or padding."""
        # Reached distances are <= scale_kg, so scale 0 means every reached distance is 0: any factor works.
        d = self.dist * (1.0 / self.scale_kg if self.scale_kg > 0 else 1.0)
        np.minimum(d, UNREACHED, out=d)  # inf (unreached, padding) -> UNREACHED
        return d.astype(np.float32)


def episode_stats(topology: FlightMesh, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For k weightings (k, E) kg of one topology: scale_kg (k,) (the sum of every layer's heaviest
    edge, an upper bound of any path's fuel), optimum_kg (k,) and optimum_expansions (k,) (the nodes
    Dijkstra settles: every node as close as the destination or closer; ties break by node id)."""
    bad = np.argwhere(~(weights >= 0))
    if bad.size:
        i, e = (int(x) for x in bad[0])
        raise NegativeWeightError(f"edge {e} ({topology.edge_src[e]}->{topology.edge_dst[e]}) of mesh {i} has weight "
                                  f"{weights[i, e]}; weights must be >= 0 and not NaN")
    dist = np.empty((weights.shape[0], topology.num_nodes))
    dag_distances_rows(topology.indptr, topology.edge_dst, topology.layer_ptr, np.ascontiguousarray(weights),
                       topology.complete, dist)
    optimum = dist[:, topology.target]
    if not np.all(np.isfinite(optimum)):
        raise UnreachableError(f"target node {topology.target} cannot be reached from source node {topology.source}")
    # Any path takes one edge per layer: the sum of the layers' heaviest edges bounds its fuel.
    scale = np.maximum.reduceat(weights, topology.edge_layer_ptr[:-1], axis=1).sum(axis=1)
    return scale, optimum, np.count_nonzero(dist <= optimum[:, None], axis=1)
