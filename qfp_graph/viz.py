"""Interactive 3-D view of a mesh (Plotly): nodes at real lat/lon/altitude (kft, as in the paper),
edges as one trace with NaN separators, each named path its own coloured trace, optional wind cones."""

from __future__ import annotations

import numpy as np

from .errors import QfpGraphError
from .mesh import FlightMesh
from .sssp import shortest_path

PATH_COLORS = ("#2ca02c", "#d62728", "#ff7f0e", "#1f77b4", "#9467bd")  # paper: green original, red classical, orange quantum
MAX_EDGES_DRAWN = 150_000


class MissingExtraError(QfpGraphError, ImportError):
    """Plotly is not installed: ``pip install 'qfp[viz]'``."""


def require_plotly():
    try:
        import plotly.graph_objects as go
    except ImportError:
        raise MissingExtraError("mesh_figure needs plotly, which is not installed: pip install 'qfp[viz]'") from None
    return go


def _edge_xyz(mesh: FlightMesh, edges: np.ndarray):
    p = mesh.positions
    n = edges.size
    xyz = np.full((n * 3, 3), np.nan)
    xyz[0::3] = p[mesh.edge_src[edges]]
    xyz[1::3] = p[mesh.edge_dst[edges]]
    return xyz[:, 1], xyz[:, 0], xyz[:, 2] / 1000.0


def mesh_figure(mesh: FlightMesh, paths: dict[str, np.ndarray] | None = None, wind=None, *,
                distances_kg: np.ndarray | None = None, max_edges: int = MAX_EDGES_DRAWN, seed: int = 0,
                title: str | None = None):
    """A plotly Figure. ``paths`` maps a legend name to node ids; ``wind`` is a WindField drawn as
    cones at up to 150 nodes; ``distances_kg`` (default: the least-fuel distances) shows in hover
    text. Meshes with more than ``max_edges`` edges draw a seeded sample of them (the legend says so)."""
    go = require_plotly()

    if distances_kg is None:
        distances_kg = shortest_path(mesh, "dag").distances_kg
    p = mesh.positions
    layer = mesh.layer_of
    idents = mesh.idents or tuple(str(i) for i in range(mesh.num_nodes))
    if mesh.num_edges > max_edges:
        edges = np.sort(np.random.default_rng(seed).choice(mesh.num_edges, max_edges, replace=False))
        edge_name = f"edges (sample of {max_edges:,} / {mesh.num_edges:,})"
    else:
        edges = np.arange(mesh.num_edges)
        edge_name = f"edges ({mesh.num_edges:,})"
    ex, ey, ez = _edge_xyz(mesh, edges)
    traces = [go.Scatter3d(x=ex, y=ey, z=ez, mode="lines", name=edge_name,
                           line={"color": "rgba(120,120,120,0.25)", "width": 1}, hoverinfo="skip")]
    hover = [f"{idents[i]}<br>layer {layer[i]}<br>tentative fuel {distances_kg[i]:.1f} kg" for i in range(mesh.num_nodes)]
    traces.append(go.Scatter3d(x=p[:, 1], y=p[:, 0], z=p[:, 2] / 1000.0, mode="markers", name=f"nodes ({mesh.num_nodes:,})",
                               marker={"size": 2.5, "color": p[:, 2] / 1000.0, "colorscale": "Viridis",
                                       "colorbar": {"title": "kft", "x": 1.0}},
                               text=hover, hoverinfo="text"))
    for k, (name, nodes) in enumerate((paths or {}).items()):
        q = p[np.asarray(nodes, dtype=np.int64)]
        traces.append(go.Scatter3d(x=q[:, 1], y=q[:, 0], z=q[:, 2] / 1000.0, mode="lines+markers", name=name,
                                   # Decreasing widths keep coinciding paths (classical = quantum) visible.
                                   line={"color": PATH_COLORS[k % len(PATH_COLORS)], "width": max(10 - 3 * k, 3)},
                                   marker={"size": 3, "color": PATH_COLORS[k % len(PATH_COLORS)]}))
    if wind is not None:
        pick = np.linspace(0, mesh.num_nodes - 1, min(150, mesh.num_nodes)).astype(int)
        u, v = wind.wind_uv_ms(p[pick, 0], p[pick, 1], p[pick, 2])
        traces.append(go.Cone(x=p[pick, 1], y=p[pick, 0], z=p[pick, 2] / 1000.0, u=u, v=v, w=np.zeros_like(u),
                              name="wind (m/s)", showscale=False, sizemode="scaled", sizeref=0.6,
                              colorscale="Blues", showlegend=True))
    fig = go.Figure(traces)
    route = f"{mesh.route.origin} - {mesh.route.destination}" if mesh.route else "mesh"
    fig.update_layout(title=title or f"{route}: {mesh.num_nodes:,} nodes, {mesh.num_edges:,} edges",
                      scene={"xaxis_title": "longitude (deg)", "yaxis_title": "latitude (deg)",
                             "zaxis_title": "altitude (kft)", "aspectmode": "manual",
                             "aspectratio": {"x": 2.0, "y": 1.0, "z": 0.6}},
                      legend={"x": 0.0, "y": 1.0}, margin={"l": 0, "r": 0, "t": 40, "b": 0})
    return fig

