"""The mesh page for a route: original, classical and quantum paths, written as self-contained HTML."""

from __future__ import annotations

from pathlib import Path

from qfp_graph import FlightMesh, shortest_path
from qfp_graph.viz import mesh_figure

from .browser import screenshot as shoot


def route_paths(mesh: FlightMesh, min_finder=None, label: str = "quantum Dijkstra") -> dict:
    """{"original route", "classical Dijkstra", and with a MinFinder (e.g. qfp_quantum's
    QuantumMinFinder) ``label``}: node ids."""
    paths = {"original route": mesh.original_path,
             "classical Dijkstra": shortest_path(mesh, "heap").path}
    if min_finder is not None:
        q = shortest_path(mesh, "minfinder", min_finder=min_finder)
        paths[label + ("" if q.exact else " (inexact)")] = q.path
    return paths


def write_mesh_html(fig, path: str | Path) -> Path:
    """Self-contained HTML: plotly.js is embedded, so the page opens with no network."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.write_html(out, include_plotlyjs=True, full_html=True, div_id="qfp-mesh")
    return out


def write_mesh_page(mesh: FlightMesh, html: str | Path, *, wind=None, min_finder=None,
                    screenshot: str | Path | None = None) -> list[Path]:
    """Write the page (and, if asked, a PNG screenshot of it taken by headless Chromium)."""
    fig = mesh_figure(mesh, route_paths(mesh, min_finder), wind=wind)
    out = [write_mesh_html(fig, html)]
    if screenshot is not None:
        out.append(shoot(out[0], screenshot))
    return out
