import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_graph import (
    METHODS,
    NegativeWeightError,
    SolverError,
    UnreachableError,
    dag_distances,
    dijkstra_expansions,
    shortest_path,
)
from qfp_graph.minfinder import ClassicalMinFinder, MinFound
from tests.strategies import layered_meshes


def _path_cost(mesh, path):
    """Independent of qfp's path_cost_kg: a dict of all edges."""
    lookup = {(u, v): w for u, v, w in zip(mesh.edge_src.tolist(), mesh.edge_dst.tolist(), mesh.weights.tolist())}
    return sum(lookup[(int(u), int(v))] for u, v in zip(path[:-1], path[1:]))


@pytest.mark.parametrize("method", METHODS)
def test_paper_meshes_match_networkx(paper_meshes, method):
    for name, mesh in paper_meshes.items():
        ref = nx.dijkstra_path_length(mesh.to_networkx(), mesh.source, mesh.target)
        res = shortest_path(mesh, method)
        assert res.cost_kg == pytest.approx(ref, rel=1e-12), name
        assert _path_cost(mesh, res.path) == pytest.approx(res.cost_kg, rel=1e-12)
        assert res.path[0] == mesh.source and res.path[-1] == mesh.target
        assert len(res.path) == mesh.num_layers
        assert res.exact


@given(layered_meshes())
@settings(max_examples=150, deadline=None)
def test_random_layered_dags_match_networkx(mesh):
    g = mesh.to_networkx()
    try:
        ref = nx.dijkstra_path_length(g, mesh.source, mesh.target)
    except nx.NetworkXNoPath:
        for method in METHODS:
            with pytest.raises(UnreachableError, match="cannot be reached"):
                shortest_path(mesh, method)
        return
    for method in METHODS:
        res = shortest_path(mesh, method)
        assert res.cost_kg == ref, method
        assert _path_cost(mesh, res.path) == ref, method


@given(layered_meshes(complete=True, weights=st.floats(0, 100, allow_nan=False)))
@settings(max_examples=60, deadline=None)
def test_dag_distances_equal_scipy(mesh):
    from scipy.sparse.csgraph import dijkstra

    ref = dijkstra(mesh.to_csr(), indices=mesh.source)
    res = shortest_path(mesh, "dag")
    np.testing.assert_allclose(res.distances_kg, ref, rtol=1e-12)


@given(layered_meshes())
@settings(max_examples=150, deadline=None)
def test_kernel_breaks_ties_by_lowest_node_id(mesh):
    """Integer weights make ties common. The DAG pass (complete meshes: the layer-block kernel; others:
    the node kernel) keeps, for every reached node, the lowest-id predecessor that attains its distance,
    computed here from the edge arrays alone; heap and array Dijkstra settle nodes in the same order and
    so keep the same predecessors as each other, and the lowest-id rule on the target's path."""
    from qfp_graph import kernel

    d = dag_distances(mesh)
    src, dst, w = mesh.edge_src, mesh.edge_dst, mesh.weights
    tight = np.isfinite(d[src]) & (d[src] + w == d[dst])
    expect = np.full(mesh.num_nodes, -1)
    for u, v in sorted(zip(src[tight].tolist(), dst[tight].tolist()), reverse=True):
        expect[v] = u  # the lowest u is written last
    state = kernel.new_state(mesh.num_nodes, mesh.source)
    kernel.dag_pass(mesh.indptr, mesh.edge_dst, mesh.weights, *state)
    np.testing.assert_array_equal(state[1], expect)
    if mesh.complete:
        state = kernel.new_state(mesh.num_nodes, mesh.source)
        kernel.dag_pass_complete(mesh.indptr, mesh.weights, state[0], state[1], mesh.layer_ptr)
        np.testing.assert_array_equal(state[1], expect)
    if np.isfinite(d[mesh.target]):
        heap, array = shortest_path(mesh, "heap"), shortest_path(mesh, "array")
        assert np.array_equal(heap.path, array.path)
        assert np.array_equal(shortest_path(mesh, "dag").path, kernel.path_from_pred(expect, 0, mesh.target))


@given(layered_meshes())
@settings(max_examples=150, deadline=None)
def test_forward_pass_and_expansion_count_match_the_solvers(mesh):
    """dag_distances against scipy on any layered mesh (inf where unreachable); the expansion count
    computed from them against Dijkstra actually run (integer weights: ties and zeros are common)."""
    from scipy.sparse.csgraph import dijkstra

    d = dag_distances(mesh)
    np.testing.assert_allclose(d, dijkstra(mesh.to_csr(), indices=mesh.source), rtol=1e-12)
    if not np.isfinite(d[mesh.target]):
        with pytest.raises(UnreachableError, match="cannot be reached"):
            dijkstra_expansions(mesh)
        return
    n = dijkstra_expansions(mesh)
    assert n == shortest_path(mesh, "heap").expansions == shortest_path(mesh, "array").expansions
    assert n == dijkstra_expansions(mesh, d)


def test_forward_pass_errors(nyc_chicago):
    with pytest.raises(SolverError, match="dag_distances needs a FlightMesh"):
        dag_distances("KJFK-KORD")
    with pytest.raises(SolverError, match=r"distances_kg must have shape \(128,\)"):
        dijkstra_expansions(nyc_chicago, np.zeros(3))
    w = nyc_chicago.weights.copy()
    w[2] = np.nan
    with pytest.raises(NegativeWeightError, match="edge 2"):
        dag_distances(nyc_chicago.with_weights(w))


def test_negative_and_nan_weights(nyc_chicago):
    w = nyc_chicago.weights.copy()
    w[5] = -1.0
    for method in METHODS:
        with pytest.raises(NegativeWeightError, match="edge 5 .* has weight -1.0"):
            shortest_path(nyc_chicago.with_weights(w), method)
    w[5] = np.nan
    with pytest.raises(NegativeWeightError, match="not NaN"):
        shortest_path(nyc_chicago.with_weights(w), "dag")


def test_bad_arguments(nyc_chicago):
    with pytest.raises(SolverError, match="unknown method 'bfs'"):
        shortest_path(nyc_chicago, "bfs")
    with pytest.raises(SolverError, match="only used by method='minfinder'"):
        shortest_path(nyc_chicago, "heap", min_finder=ClassicalMinFinder())
    with pytest.raises(SolverError, match="find_min"):
        shortest_path(nyc_chicago, "minfinder", min_finder=object())


class _WrongEveryThirdCall:
    """A min-finder that returns the *largest* value on every third call, like a failed quantum run."""

    def __init__(self):
        self.calls = 0

    def find_min(self, values):
        self.calls += 1
        i = int(np.argmax(values)) if self.calls % 3 == 0 else int(np.argmin(values))
        return MinFound(i, {"calls": 1})


def test_minfinder_counts_statistics(nyc_chicago):
    res = shortest_path(nyc_chicago, "minfinder", min_finder=ClassicalMinFinder())
    assert res.min_finder["calls"] == res.expansions
    assert res.min_finder["non_minimum_extractions"] == 0 and res.exact


def test_minfinder_wrong_minima_are_reported(paper_meshes):
    """A non-minimum extraction is counted and the result is marked inexact; reopening settled
    nodes keeps the cost a real path's cost, never below the optimum."""
    for mesh in paper_meshes.values():
        ref = shortest_path(mesh, "heap").cost_kg
        res = shortest_path(mesh, "minfinder", min_finder=_WrongEveryThirdCall())
        assert res.min_finder["non_minimum_extractions"] > 0 and not res.exact
        assert res.cost_kg >= ref - 1e-9
        assert _path_cost(mesh, res.path) == pytest.approx(res.cost_kg)


def test_minfinder_index_out_of_range(nyc_chicago):
    class Bad:
        def find_min(self, values):
            return MinFound(len(values))

    with pytest.raises(SolverError, match="returned index"):
        shortest_path(nyc_chicago, "minfinder", min_finder=Bad())
