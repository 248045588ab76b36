"""Static PNG plots (matplotlib, headless): the one module that sets up matplotlib for the app layer."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as pyplot  # noqa: E402  (after selecting the headless backend)
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from qfp_graph import FlightMesh  # noqa: E402


def save_figure(fig, path: str | Path, *, dpi: int = 120) -> Path:
    """Lay out, write and close a figure; returns the path (its folder is created)."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out, dpi=dpi)
    pyplot.close(fig)
    return out


def plot_mesh_png(mesh: FlightMesh, path: str | Path, *, paths: dict[str, np.ndarray] | None = None,
                  title: str | None = None) -> Path:
    """Lat/lon scatter of the nodes coloured by altitude (ft), edges faint, named paths drawn on top."""
    plt = pyplot
    p = mesh.positions
    fig, ax = plt.subplots(figsize=(9, 5.5), dpi=110)
    if mesh.num_edges <= 200_000:
        segs = np.stack([p[mesh.edge_src][:, [1, 0]], p[mesh.edge_dst][:, [1, 0]]], axis=1)
        ax.add_collection(LineCollection(segs, colors="0.8", linewidths=0.3, zorder=1))
    sc = ax.scatter(p[:, 1], p[:, 0], c=p[:, 2], s=10, cmap="viridis", zorder=2)
    fig.colorbar(sc, ax=ax, label="altitude (ft)")
    for (name, nodes), color in zip((paths or {}).items(), ("tab:red", "tab:orange", "tab:green", "tab:blue")):
        q = p[np.asarray(nodes)]
        ax.plot(q[:, 1], q[:, 0], color=color, lw=1.8, label=name, zorder=3)
    if paths:
        ax.legend(loc="best")
    ax.set_xlabel("longitude (deg)")
    ax.set_ylabel("latitude (deg)")
    ax.set_title(title or repr(mesh))
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out
