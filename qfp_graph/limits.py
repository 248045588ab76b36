"""Bounds on every size a user passes, checked before anything is allocated, and the one integer
check the package's validators share."""

from __future__ import annotations

import numpy as np

from .errors import MeshError, QfpGraphError

#: Route waypoints (airports included) and mesh layers (waypoints + midpoints).
MAX_WAYPOINTS = 10_000
MAX_LAYERS = 20_000
#: Mesh edges: the 64 x 1000 benchmark mesh has 4.1 M; 40 M edges take about 6 GiB while weighed.
MAX_EDGES = 40_000_000
#: Peak bytes per edge while a mesh is built and weighed (src, dst, weights, both end positions and
#: the fuel model's temporaries), measured with tracemalloc on the 64 x 1000 mesh, rounded up.
BYTES_PER_EDGE = 160


def check_int(name: str, value, low: int = 0, high: int | None = None, error: type = QfpGraphError) -> int:
    """``value`` as an int if it is an integer in [low, high]; else ``error`` naming both."""
    ok = not isinstance(value, bool) and isinstance(value, int | np.integer) and value >= low
    if not ok or (high is not None and value > high):
        raise error(f"{name} must be an integer in [{low}, {'inf' if high is None else high}], got {value!r}")
    return int(value)


def mesh_edges(layers: int, width: int) -> int:
    """Edges of a complete layered mesh: 1 -> width -> ... -> width -> 1 over ``layers`` layers."""
    return width * width * max(layers - 3, 0) + 2 * width


def check_mesh_size(layers: int, width: int) -> None:
    """Refuse a mesh over :data:`MAX_LAYERS` layers or :data:`MAX_EDGES` edges, naming its memory."""
    edges = mesh_edges(layers, width)
    if layers > MAX_LAYERS or edges > MAX_EDGES:
        raise MeshError(f"a mesh of {layers:,} layers and {width:,} nodes per layer has {edges:,} edges and needs about "
                        f"{edges * BYTES_PER_EDGE / 2**30:.1f} GiB; the limits are {MAX_LAYERS:,} layers and "
                        f"{MAX_EDGES:,} edges")
