"""Circuit packing: exact against brute force on small graphs, the heavy-hex rule against Eagle's map."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import rustworkx as rx
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_quantum import grover_round
from qfp_quantum.ir import Circuit, make_op
from qfp_quantum.noise import noise_from_backend, route
from qfp_quantum.packing import (
    PackingError,
    device_graph,
    footprint,
    greedy_copies,
    heavy_hex,
    max_copies,
    placements,
)


def _brute(device, sets, gap):
    nbr = {q: set() for q in range(device[0])}
    for a, b in device[1]:
        nbr[a].add(b)
        nbr[b].add(a)
    for k in range(len(sets), 0, -1):
        for combo in itertools.combinations(sets, k):
            ok = all(set(s).isdisjoint(t) and (not gap or not any(nbr[q] & set(t) for q in s))
                     for s, t in itertools.combinations(combo, 2))
            if ok:
                return k
    return 0


@st.composite
def small_devices(draw):
    n = draw(st.integers(3, 9))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), min_size=2, max_size=14))
    edges = sorted({tuple(sorted(e)) for e in edges if e[0] != e[1]})
    return n, edges


@settings(max_examples=60, deadline=None)
@given(small_devices(), st.sampled_from([(2, [(0, 1)]), (3, [(0, 1), (1, 2)]), (3, [(0, 1), (1, 2), (0, 2)])]),
       st.booleans())
def test_max_copies_is_the_brute_force_optimum_and_greedy_a_lower_bound(device, fp, gap):
    try:
        sets = placements(device, fp)
    except PackingError:
        return  # the footprint does not embed: nothing to pack
    exact = max_copies(device, fp, gap=gap)
    assert exact.copies == _brute(device, sets, gap)
    assert greedy_copies(device, fp, gap=gap).copies <= exact.copies
    chosen = [set(s) for s in exact.placements]
    assert all(a.isdisjoint(b) for a, b in itertools.combinations(chosen, 2))
    if gap:  # no coupling joins two copies
        assert not any((a in s and b in t) or (b in s and a in t) for s, t in itertools.combinations(chosen, 2)
                       for a, b in device[1])


def test_heavy_hex_rule_is_eagles_map_and_gives_osprey_size():
    assert heavy_hex(7, 15) == device_graph("fake_sherbrooke")  # edge for edge, IBM's numbering
    n, edges = heavy_hex(13, 27)
    g = rx.PyGraph()
    g.add_nodes_from(range(n))
    g.add_edges_from_no_data(edges)
    assert n == 433 and rx.is_connected(g) and max(g.degree(q) for q in range(n)) == 3
    with pytest.raises(PackingError, match="row_length = 3 mod 4"):
        heavy_hex(7, 16)


def test_the_four_qubit_grover_footprint_on_eagle():
    v = np.ones(16)
    v[3] = 0.0
    r = route(grover_round(v, 0.5, 1), noise_from_backend("fake_sherbrooke"), seed=0)
    fp = footprint(r.circuit)
    assert fp[0] == 4
    eagle = device_graph("fake_sherbrooke")
    p = max_copies(eagle, fp)
    assert p.copies >= greedy_copies(eagle, fp).copies and p.copies * 4 <= 127
    assert max_copies(eagle, fp, gap=True).copies <= p.copies


def test_packing_errors():
    eagle = device_graph("fake_sherbrooke")
    with pytest.raises(PackingError, match="footprint has 200 qubits; the device has 127"):
        placements(eagle, (200, []))
    with pytest.raises(PackingError, match="does not embed"):
        placements(eagle, (4, [(0, 1), (0, 2), (0, 3), (1, 2)]))  # a triangle: heavy-hex has none
    with pytest.raises(PackingError, match="MCZ acts on 3 qubits: route the circuit"):
        footprint(Circuit(3, (make_op("MCZ", 2, (0, 1)),)))
    with pytest.raises(PackingError, match="unknown fake backend 'fake_osprey'"):
        device_graph("fake_osprey")


def test_readme_packing_table_is_the_committed_run_and_its_eagle_rows_recompute():
    from qfp_app import packing_study as ps
    from qfp_app.readme import SECTIONS, load_results, sections
    from tests.test_readme import README

    assert sections(README.read_text())["packing"] == SECTIONS["packing"]()
    stored = [r for r in load_results("packing")["rows"] if r["device"].startswith("Eagle") and r["n_values"] == 16]
    again = ps.study((16,), [stored[0]["device"]])
    assert [(r["copies"], r["greedy_copies"], r["placements"], r["gap"]) for r in again] == \
        [(r["copies"], r["greedy_copies"], r["placements"], r["gap"]) for r in stored]
    packed = next(d for d in load_results("packing")["packed"] if d["backend"] == "fake_sherbrooke")
    now = ps.packed_execution("fake_sherbrooke")
    assert now["copies"] == packed["copies"] and np.allclose(now["p_marked"], packed["p_marked"], atol=1e-9)
    from qfp_quantum.backends import success_probability

    assert now["p_best"] < success_probability(4, 1, 1) and now["gain_vs_best_alone"] > 1


def test_copies_in_one_circuit_are_independent_under_the_calibration_model():
    """No crosstalk in the model: two copies run together give each copy's distribution alone."""
    from qfp_app import packing_study as ps
    from qfp_quantum.ir import Circuit
    from qfp_quantum.noise import exact_distribution, noise_from_backend
    from qfp_quantum.noise.routing import restrict

    eagle = device_graph("fake_sherbrooke")
    a, b = max_copies(eagle, ps.routed_footprint(16, "fake_sherbrooke")).placements[:2]
    ra, rb = ps.copy_on("fake_sherbrooke", a), ps.copy_on("fake_sherbrooke", b)
    pa, pb = (exact_distribution(r.circuit, r.noise, "qiskit") for r in (ra, rb))
    k = ra.circuit.num_qubits  # copy B after copy A: qubits shifted by k, its 4 index bits to clbits 4..7
    both_ops = ra.circuit.ops + tuple(make_op(op.name, [q + k for q in op.targets], params=op.params,
                                              clbit=None if op.clbit is None else op.clbit + 4) for op in rb.circuit.ops)
    both_ops = tuple(op for op in both_ops if op.clbit is None) + tuple(op for op in both_ops if op.clbit is not None)
    both = Circuit(k + rb.circuit.num_qubits, both_ops, (), 8)  # both bodies, then every measurement
    joint = exact_distribution(both, restrict(noise_from_backend("fake_sherbrooke"),
                                              tuple(a[q] for q in ra.physical) + tuple(b[q] for q in rb.physical)),
                               "qiskit").reshape(16, 16)  # outcome = copy A's 4 bits + copy B's << 4
    assert np.allclose(joint.sum(axis=1), pb[:16], atol=1e-9) and np.allclose(joint.sum(axis=0), pa[:16], atol=1e-9)
