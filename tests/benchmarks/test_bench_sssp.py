"""Shortest-path solvers against networkx, scipy.sparse.csgraph and rustworkx, in one run, on the
64 x 1000 mesh and on every one of the nine paper meshes; and one streaming numpy pass over the edge
arrays (reading edge_src, edge_dst and weights once) as the floor a solver can approach.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_sssp.py --benchmark-only
Ratios: .venv/bin/python scripts/bench_ratios.py (reads --benchmark-json output).
"""

from __future__ import annotations

import networkx as nx
import pytest
import rustworkx as rx
from scipy.sparse.csgraph import dijkstra

from qfp_graph import PAPER_ROUTES, shortest_path

from .conftest import _slug

MESHES = ["paris_beijing", "mesh_64x1000"]
PAPER = [_slug(r.name) for r in PAPER_ROUTES]
_peer_cache: dict = {}


def _peers(name, mesh):
    if name not in _peer_cache:
        g = rx.PyDiGraph()
        g.add_nodes_from(range(mesh.num_nodes))
        g.add_edges_from(list(zip(mesh.edge_src.tolist(), mesh.edge_dst.tolist(), mesh.weights.tolist())))
        _peer_cache[name] = {"networkx": mesh.to_networkx(), "csr": mesh.to_csr(), "rustworkx": g}
    return _peer_cache[name]


def _rounds(name):
    # One warm-up round: the first call of a compiled kernel loads it from numba's on-disk cache.
    if name == "mesh_64x1000":
        return {"rounds": 3, "iterations": 1, "warmup_rounds": 1}
    return {"rounds": 20, "iterations": 1, "warmup_rounds": 1}


@pytest.mark.parametrize("mesh_name", MESHES)
@pytest.mark.parametrize("method", ["dag", "heap", "array", "minfinder"])
def test_qfp(benchmark, request, mesh_name, method):
    mesh = request.getfixturevalue(mesh_name)
    benchmark.group = f"sssp-{mesh_name}"
    benchmark.extra_info.update(solver=f"qfp-{method}", V=mesh.num_nodes, E=mesh.num_edges)
    if method in ("array", "minfinder") and mesh_name == "mesh_64x1000":
        res = benchmark.pedantic(shortest_path, args=(mesh, method), rounds=1, iterations=1, warmup_rounds=1)
    else:
        res = benchmark.pedantic(shortest_path, args=(mesh, method), **_rounds(mesh_name))
    assert res.path[-1] == mesh.target


def _peer_call(peer: str, mesh, graphs):
    """(callable, rounds, the target's distance from its result or None) for one peer solver."""
    slow = mesh.num_edges > 1_000_000
    if peer == "scipy-dijkstra":
        return (lambda: dijkstra(graphs["csr"], indices=mesh.source)), None, lambda d: d[mesh.target]
    if peer == "networkx-dijkstra":
        return (lambda: nx.dijkstra_path_length(graphs["networkx"], mesh.source, mesh.target)), 1, lambda d: d
    if peer == "rustworkx-dijkstra":
        return (lambda: rx.digraph_dijkstra_shortest_path_lengths(graphs["rustworkx"], mesh.source, edge_cost_fn=float,
                                                                  goal=mesh.target)), 1 if slow else 5, lambda d: d[mesh.target]
    # one streaming numpy pass over the edge arrays: the floor a solver can approach
    return (lambda: (int(mesh.edge_src.sum()) + int(mesh.edge_dst.sum()), float(mesh.weights.sum()))), None, None


@pytest.mark.parametrize("mesh_name", MESHES)
@pytest.mark.parametrize("peer", ["scipy-dijkstra", "networkx-dijkstra", "rustworkx-dijkstra", "numpy-streaming-pass"])
def test_peer(benchmark, request, mesh_name, peer):
    mesh = request.getfixturevalue(mesh_name)
    fn, rounds, target = _peer_call(peer, mesh, _peers(mesh_name, mesh))
    benchmark.group = f"sssp-{mesh_name}"
    benchmark.extra_info.update(solver=peer, V=mesh.num_nodes, E=mesh.num_edges)
    out = benchmark.pedantic(fn, **(_rounds(mesh_name) if rounds is None else {"rounds": rounds, "iterations": 1}))
    if target is not None:
        assert target(out) == pytest.approx(shortest_path(mesh, "dag").cost_kg)


@pytest.mark.parametrize("route", PAPER)
@pytest.mark.parametrize("solver", ["qfp-dag", "scipy-dijkstra"])
def test_paper_meshes(benchmark, paper_meshes_by_slug, route, solver):
    """qfp's fastest solver against scipy's Dijkstra on each paper mesh (group per route)."""
    mesh = paper_meshes_by_slug[route]
    benchmark.group = f"sssp-paper-{route}"
    benchmark.extra_info.update(solver=solver, V=mesh.num_nodes, E=mesh.num_edges)
    if solver == "qfp-dag":
        res = benchmark.pedantic(shortest_path, args=(mesh, "dag"), rounds=200, iterations=5, warmup_rounds=5)
        assert res.path[-1] == mesh.target
    else:
        csr = mesh.to_csr()
        d = benchmark.pedantic(dijkstra, args=(csr,), kwargs={"indices": mesh.source}, rounds=200, iterations=5,
                               warmup_rounds=5)
        assert d[mesh.target] == pytest.approx(shortest_path(mesh, "dag").cost_kg)
