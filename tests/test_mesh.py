import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_graph import PAPER_ROUTES, FlightMesh, MeshError, build_mesh, load_route, synthetic_mesh
from qfp_graph.geo import great_circle_m
from qfp_graph.mesh import complete_edges, insert_midpoints


@pytest.mark.parametrize("pr", PAPER_ROUTES, ids=lambda r: r.name)
def test_paper_formula(paper_meshes, pr):
    mesh = paper_meshes[pr.name]
    layers = pr.waypoints + pr.midpoints
    assert mesh.num_layers == layers
    assert mesh.num_nodes == 6 * (layers - 2) + 2
    assert mesh.num_edges == 36 * (layers - 3) + 12
    assert mesh.complete


def test_paper_table_rows_that_disagree_with_formula():
    """Two pairs of rows in Table I carry each other's node/edge counts."""
    wrong = {r.name for r in PAPER_ROUTES if (r.paper_nodes, r.paper_edges) != (r.expected_nodes(), r.expected_edges())}
    assert wrong == {"New York - Chicago", "Los Angeles - Denver", "Paris - Beijing", "Mumbai - Sydney"}
    by = {r.name: r for r in PAPER_ROUTES}
    for a, b in (("New York - Chicago", "Los Angeles - Denver"), ("Paris - Beijing", "Mumbai - Sydney")):
        assert (by[a].paper_nodes, by[a].paper_edges) == (by[b].expected_nodes(), by[b].expected_edges())


@given(st.integers(3, 12), st.integers(0, 9), st.integers(0, 2**32 - 1))
@settings(max_examples=25, deadline=None)
def test_structure_matches_networkx(n_wp, p, seed):
    route = load_route("KLAX", "KDEN", waypoints=n_wp)
    mesh = build_mesh(route, perturbations=p, midpoints=2, seed=seed)
    c = p + 1
    assert mesh.num_nodes == c * (mesh.num_layers - 2) + 2
    assert mesh.num_edges == c * c * (mesh.num_layers - 3) + 2 * c
    g = mesh.to_networkx()
    assert nx.is_directed_acyclic_graph(g)
    assert g.number_of_edges() == mesh.num_edges
    layer = mesh.layer_of
    assert all(layer[v] == layer[u] + 1 for u, v in g.edges)
    assert np.all(mesh.weights > 0)
    # The original route (waypoints and midpoints, unperturbed) is the first node of every layer.
    wps = insert_midpoints(route, 2)
    expect = np.array([[w.lat_deg, w.lon_deg, w.alt_ft] for w in wps])
    np.testing.assert_array_equal(mesh.positions[mesh.original_path], expect)
    assert [mesh.idents[i] for i in mesh.original_path] == [w.ident for w in wps]


def test_perturbations_are_seeded_and_bounded():
    route = load_route("KJFK", "KORD", waypoints=8)
    a = build_mesh(route, seed=3, midpoints=0)
    b = build_mesh(route, seed=3, midpoints=0)
    c = build_mesh(route, seed=4, midpoints=0)
    np.testing.assert_array_equal(a.positions, b.positions)
    assert not np.array_equal(a.positions, c.positions)
    base = route.positions[1:-1]
    for i in range(1, a.num_layers - 1):
        layer = a.positions[a.layer_ptr[i]:a.layer_ptr[i + 1]]
        np.testing.assert_array_equal(layer[0], base[i - 1])
        assert np.all(np.abs(layer[:, 0] - base[i - 1, 0]) <= 0.2 + 1e-12)
        assert np.all(np.abs(layer[:, 2] - base[i - 1, 2]) <= 2000 + 1e-9)
        assert np.all((layer[:, 2] >= 0) & (layer[:, 2] <= 41_000))


def _legs_m(wps):
    p = np.array([[w.lat_deg, w.lon_deg] for w in wps])
    return great_circle_m(p[:-1, 0], p[:-1, 1], p[1:, 0], p[1:, 1])


@pytest.mark.parametrize("route_pair,waypoints", [(("KPHL", "KBOS"), 3), (("KJFK", "EGLL"), 6)])
def test_midpoints_split_the_longest_leg(route_pair, waypoints):
    """Inserting one midpoint at a time: it halves the leg that was longest (great circle, both halves
    equal) and leaves every other leg as it was."""
    route = load_route(*route_pair, waypoints=waypoints)
    for m in range(1, 6):
        before, after = insert_midpoints(route, m - 1), insert_midpoints(route, m)
        legs = _legs_m(before)
        i = int(np.argmax(legs))
        assert after[:i + 1] == before[:i + 1] and after[i + 2:] == before[i + 1:]
        mid = after[i + 1]
        assert mid.kind == "midpoint" and mid.alt_ft == (before[i].alt_ft + before[i + 1].alt_ft) / 2
        halves = _legs_m(after[i:i + 3])
        np.testing.assert_allclose(halves, legs[i] / 2, rtol=1e-9)
    with pytest.raises(MeshError, match=r"midpoints must be an integer in \[0, "):
        insert_midpoints(route, -1)


def test_complete_edges_against_loops():
    ptr = np.array([0, 1, 4, 6, 7])
    src, dst = complete_edges(ptr)
    ref = [(u, v) for i in range(4 - 1) for u in range(ptr[i], ptr[i + 1]) for v in range(ptr[i + 1], ptr[i + 2])]
    assert list(zip(src.tolist(), dst.tolist())) == ref


def test_large_mesh_builds():
    mesh = synthetic_mesh(1000, 64)
    assert mesh.num_nodes == 64 * 998 + 2
    assert mesh.num_edges == 64 * 64 * 997 + 128
    assert np.all(mesh.weights > 0) and mesh.complete


def test_with_weights_keeps_topology(nyc_chicago):
    w = np.arange(nyc_chicago.num_edges, dtype=float)
    m2 = nyc_chicago.with_weights(w)
    assert m2.num_nodes == nyc_chicago.num_nodes and np.array_equal(m2.edge_dst, nyc_chicago.edge_dst)
    np.testing.assert_array_equal(m2.weights, w)
    with pytest.raises(MeshError, match=r"weights must have shape \(732,\)"):
        nyc_chicago.with_weights(w[:-1])


def test_topology_arrays_are_shared_between_episodes_and_right(nyc_chicago):
    """Meshes of one shape share their (read-only) topology-derived arrays; the values are what
    the edges say, recomputed here without the cache."""
    route = nyc_chicago.route
    a, b = build_mesh(route, midpoints=7, seed=1), build_mesh(route, midpoints=7, seed=2)
    assert not np.array_equal(a.positions, b.positions) and a.idents == b.idents == nyc_chicago.idents
    for name in ("layer_of", "indptr", "edge_layer_ptr"):
        assert getattr(a, name) is getattr(b, name) and not getattr(a, name).flags.writeable
    src = a.edge_src
    assert np.array_equal(a.indptr, [np.count_nonzero(src < u) for u in range(a.num_nodes + 1)])
    assert np.array_equal(a.layer_of, [int(np.searchsorted(a.layer_ptr, u, side="right")) - 1
                                       for u in range(a.num_nodes)])
    assert np.array_equal(a.edge_layer_ptr, [np.count_nonzero(a.layer_of[src] < i) for i in range(a.num_layers)])


def test_arrays_are_read_only(nyc_chicago):
    with pytest.raises(ValueError):
        nyc_chicago.weights[0] = 1.0


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"perturbations": -1}, r"perturbations must be an integer in \[0, inf\], got -1"),
        ({"perturbations": 2.0}, r"perturbations must be an integer in \[0, inf\], got 2.0"),
        ({"midpoints": None}, r"midpoints must be an integer in \[0, inf\], got None"),
        ({"lat_step_deg": float("nan")}, "lat_step_deg must be a finite number >= 0"),
        ({"alt_step_ft": -5}, "alt_step_ft must be a finite number >= 0"),
    ],
)
def test_build_mesh_errors(kwargs, match):
    with pytest.raises(MeshError, match=match):
        build_mesh(load_route("KPHL", "KBOS", waypoints=4), **kwargs)


@pytest.mark.parametrize("kwargs,match", [
    ({"perturbations": 10**6}, r"1,000,001 nodes per layer has .* edges and needs about .* GiB; the limits are"),
    ({"midpoints": 10**6}, r"1,000,004 layers .* the limits are 20,000 layers"),
])
def test_oversized_mesh_is_refused_before_allocating(kwargs, match):
    """The size check comes before any array: tracemalloc sees under 1 MiB allocated."""
    import tracemalloc

    route = load_route("KPHL", "KBOS", waypoints=4)
    tracemalloc.start()
    try:
        with pytest.raises(MeshError, match=match):
            build_mesh(route, **kwargs)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 2**20


def test_mesh_needs_an_intermediate_layer():
    with pytest.raises(MeshError, match="at least 3 layers"):
        build_mesh(load_route("KPHL", "KBOS", waypoints=2), midpoints=0)


def test_flightmesh_validation():
    pos = np.zeros((4, 3))
    ptr = np.array([0, 1, 3, 4])
    ok = dict(positions=pos, layer_ptr=ptr, edge_src=np.array([0, 0, 1, 2]), edge_dst=np.array([1, 2, 3, 3]),
              weights=np.ones(4))
    FlightMesh(**ok)
    with pytest.raises(MeshError, match="does not go from one layer to the next"):
        FlightMesh(**{**ok, "edge_dst": np.array([1, 3, 3, 3])})
    with pytest.raises(MeshError, match="sorted by source"):
        FlightMesh(**{**ok, "edge_src": np.array([0, 1, 0, 2]), "edge_dst": np.array([1, 3, 2, 3])})
    with pytest.raises(MeshError, match="duplicate edges"):
        FlightMesh(**{**ok, "edge_src": np.array([0, 0, 1, 1]), "edge_dst": np.array([1, 1, 3, 3])})
    with pytest.raises(MeshError, match="exactly one node"):
        FlightMesh(**{**ok, "layer_ptr": np.array([0, 2, 3, 4])})
    with pytest.raises(MeshError, match=r"positions must have shape \(V, 3\)"):
        FlightMesh(**{**ok, "positions": np.zeros((4, 2))})


@settings(max_examples=15, deadline=None)
@given(seeds=st.lists(st.integers(0, 2**31 - 1), min_size=1, max_size=5),
       winds=st.lists(st.sampled_from(["none", "uniform", "jet"]), min_size=5, max_size=5),
       perturbations=st.integers(0, 3))
def test_build_meshes_equals_build_mesh_mesh_by_mesh(seeds, winds, perturbations):
    """The batched builder (one fuel pass over every mesh's edges, chunked, with a wind field per
    mesh) gives exactly the meshes build_mesh gives one at a time."""
    from qfp_graph import JetStreamWind, UniformWind
    from qfp_graph.mesh import build_meshes

    route = load_route("KPHL", "KBOS", waypoints=4)
    kinds = {"none": None, "uniform": UniformWind.from_direction(60.0, 250.0), "jet": JetStreamWind(peak_kt=110.0)}
    fields = [kinds[w] for w in winds[:len(seeds)]]
    batch = build_meshes(route, seeds, perturbations=perturbations, midpoints=2, winds=fields)
    assert len(batch) == len(seeds)
    for i, (s, w) in enumerate(zip(seeds, fields)):
        one = build_mesh(route, seed=s, perturbations=perturbations, midpoints=2, wind=w)
        assert np.array_equal(batch.positions[i], one.positions) and np.array_equal(batch.weights[i], one.weights)
        assert np.array_equal(batch.mesh(i).weights, one.weights)
