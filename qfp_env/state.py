"""The state of one DijkstraExpansion-v0 episode, as one dataclass (Jumanji's ``State``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from qfp_graph import FlightMesh, dag_distances, dijkstra_expansions
from qfp_graph.kernel import new_state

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
        # Any path takes one edge per layer: the sum of the layers' heaviest edges bounds its fuel.
        scale = float(np.maximum.reduceat(mesh.weights, mesh.edge_layer_ptr[:-1]).sum())
        exact = dag_distances(mesh)
        return cls(mesh, *new_state(v, mesh.source, capacity), node_mask, position, layer, scale,
                   float(exact[mesh.target]), dijkstra_expansions(mesh, exact), max_steps or 4 * v)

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
