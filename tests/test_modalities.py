"""Gate-time profiles: every number traced back to its source, and the two time estimates."""

import json
import re

import networkx as nx
import numpy as np
import pytest

from qfp_quantum import Circuit, grover_round, lower, make_op
from qfp_quantum.lower import BASES
from qfp_quantum.modalities import ModalityError, available_profiles, estimate, load_profile


def test_bundled_profiles_cover_the_paper_basis():
    assert {"superconducting", "trapped_ion", "neutral_atom"} <= set(available_profiles())
    for name in available_profiles():
        p = load_profile(name)
        for gate in BASES["paper"]:
            assert p.time_s(gate) >= 0, (name, gate)
            assert p.source[{"SDG": "S", "TDG": "T"}.get(gate, gate)]


def test_superconducting_numbers_come_from_the_fake_backend():
    from qiskit import QuantumCircuit, transpile
    from qiskit_ibm_runtime.fake_provider import FakeSherbrooke

    backend = FakeSherbrooke()
    p = load_profile("superconducting")

    def scheduled(build):
        qc = QuantumCircuit(2)
        build(qc)
        tq = transpile(qc, backend, initial_layout=[0, 1], optimization_level=0, scheduling_method="asap")
        return tq.estimate_duration(backend.target, unit="s")

    gates = {"H": lambda q: q.h(0), "X": lambda q: q.x(0), "Y": lambda q: q.y(0), "Z": lambda q: q.z(0),
             "S": lambda q: q.s(0), "T": lambda q: q.t(0), "CX": lambda q: q.cx(0, 1), "SWAP": lambda q: q.swap(0, 1)}
    for g, build in gates.items():
        assert p.time_s(g) == pytest.approx(scheduled(build), rel=1e-9, abs=1e-15), g
    t = backend.target
    assert p.time_s("MEAS_Z") == pytest.approx(t["measure"][(0,)].duration)
    assert p.time_s("PREP_Z") == pytest.approx(t["reset"][(0,)].duration)
    assert p.time_s("MEAS_X") == pytest.approx(p.time_s("H") + p.time_s("MEAS_Z"))
    assert p.time_s("PREP_X") == pytest.approx(p.time_s("PREP_Z") + p.time_s("H"))
    # its published error rates: medians of the same calibration
    medians = {kind: float(np.median([v.error for v in t[g].values() if v is not None and v.error is not None]))
               for kind, g in (("two_qubit", "ecr"), ("one_qubit", "sx"), ("readout", "measure"))}
    for kind, m in medians.items():
        assert p.error[kind] == pytest.approx(m, rel=1e-3), kind


def test_every_bundled_profile_cites_a_two_qubit_error_rate():
    for name in available_profiles():
        p = load_profile(name)
        assert 0 < p.error["two_qubit"] < 0.05 and p.error_source["two_qubit"].strip(), name


def test_trapped_ion_numbers_come_from_the_braket_schema():
    from braket.device_schema.ionq.ionq_provider_properties_v1 import IonqProviderProperties

    doc = IonqProviderProperties.__doc__
    timing = json.loads("{" + re.search(r'"timing": \{(.*?)\}', doc, re.S).group(1).replace("...", "") + "}")
    p = load_profile("trapped_ion")
    for g in ("H", "X", "Y", "Z", "S", "T"):
        assert p.time_s(g) == pytest.approx(timing["1Q"])
    assert p.time_s("CX") == pytest.approx(timing["2Q"] + 4 * timing["1Q"])
    assert p.time_s("SWAP") == pytest.approx(3 * p.time_s("CX"))
    assert p.time_s("MEAS_Z") == pytest.approx(timing["readout"])
    assert p.time_s("PREP_Z") == pytest.approx(timing["reset"])
    assert p.time_s("MEAS_X") == pytest.approx(timing["1Q"] + timing["readout"])
    assert p.time_s("PREP_X") == pytest.approx(timing["reset"] + timing["1Q"])


def test_neutral_atom_numbers_come_from_the_qdk_model():
    from qdk.qre import ISAContext, instruction_name
    from qdk.qre.models import NeutralAtom

    model = NeutralAtom()
    ns = {instruction_name(i.id): i.expect_time() * 1e-9 for i in model.provided_isa(ISAContext(model))}
    p = load_profile("neutral_atom")
    assert p.time_s("H") == pytest.approx(ns["H"])
    for g in ("X", "Y"):
        assert p.time_s(g) == pytest.approx(2 * ns["SQRT_X"])
    for g in ("Z", "S", "T"):
        assert p.time_s(g) == ns["RZ"] == 0
    assert p.time_s("CX") == pytest.approx(ns["CNOT"]) == pytest.approx(ns["CZ"] + 2 * ns["H"])
    assert p.time_s("SWAP") == pytest.approx(3 * ns["CNOT"])
    assert p.time_s("MEAS_Z") == pytest.approx(ns["MEAS_Z"])
    assert p.time_s("PREP_Z") == pytest.approx(ns["MEAS_RESET_Z"])
    assert p.time_s("MEAS_X") == pytest.approx(ns["H"] + ns["MEAS_Z"])
    assert p.time_s("PREP_X") == pytest.approx(ns["MEAS_RESET_Z"] + ns["H"])


def test_serial_and_critical_path():
    c = Circuit(3, (make_op("H", 0), make_op("H", 1), make_op("X", 2), make_op("CX", (0, 1))))
    p = load_profile("trapped_ion")
    e = estimate(c, p)
    assert e.serial_s == pytest.approx(3 * 11e-6 + 254e-6)
    assert e.critical_path_s == pytest.approx(11e-6 + 254e-6)  # H on 0 and 1 and X on 2 run together


def test_estimates_of_grover_rounds():
    v = np.random.default_rng(0).normal(size=32)
    c = grover_round(v, float(np.quantile(v, 0.25)), 2)
    low = lower(c, strategy="logical-and", basis="paper")
    for name in available_profiles():
        prof = load_profile(name)
        e = estimate(c, name)
        assert e.gates == len(low.ops)
        assert e.serial_s == pytest.approx(sum(n * prof.time_s(g) for g, n in low.count_ops().items()), rel=1e-12)
        # Independent critical path: the longest path through networkx's DAG of ops, each op after the last
        # one on each of its qubits and classical bits, weighted by the op's duration.
        g = nx.DiGraph()
        last: dict = {}
        for k, op in enumerate(low.ops):
            g.add_node(k)
            for w in list(op.qubits) + [("c", b) for b in (op.clbit, op.condition) if b is not None]:
                if w in last:
                    g.add_edge(last[w], k, weight=prof.time_s(low.ops[last[w]].name))
                last[w] = k
        sink = len(low.ops)
        g.add_edges_from((k, sink, {"weight": prof.time_s(op.name)}) for k, op in enumerate(low.ops))
        assert e.critical_path_s == pytest.approx(nx.dag_longest_path_length(g), rel=1e-12)
    sc, na, ion = (estimate(c, n).serial_s for n in ("superconducting", "neutral_atom", "trapped_ion"))
    assert sc < na < ion


def test_user_profile_and_errors(tmp_path):
    f = tmp_path / "mine.toml"
    f.write_text('name = "mine"\n[gates.H]\ntime = 1\nunit = "ns"\nsource = "my lab notebook p. 3"\n')
    p = load_profile(f)
    assert p.time_s("H") == pytest.approx(1e-9)
    with pytest.raises(ModalityError, match="profile 'mine' has no time for gate CX"):
        p.time_s("CX")
    with pytest.raises(ModalityError, match="no time for gate CX"):
        estimate(Circuit(2, (make_op("CX", (0, 1)),)), p)
    with pytest.raises(ModalityError, match="unknown profile 'photonic'"):
        load_profile("photonic")
    bad = tmp_path / "bad.toml"
    bad.write_text('[gates.H]\ntime = 1\nunit = "fortnight"\nsource = "x"\n')
    with pytest.raises(ModalityError, match="unit 'fortnight'"):
        load_profile(bad)
    bad.write_text('[gates.H]\ntime = 1\nunit = "ns"\n')
    with pytest.raises(ModalityError, match=r"lacks \['source'\]"):
        load_profile(bad)
    bad.write_text('[gates.H]\ntime = 1\nunit = "ns"\nsource = "x"\n[errors.two_qubit]\nvalue = 2\nsource = "x"\n')
    with pytest.raises(ModalityError, match=r"errors.two_qubit must be a probability in \[0, 1\], got 2.0"):
        load_profile(bad)
    bad.write_text('[gates.H]\ntime = 1\nunit = "ns"\nsource = "x"\n[errors.crosstalk]\nvalue = 0.1\nsource = "x"\n')
    with pytest.raises(ModalityError, match="error kind 'crosstalk'"):
        load_profile(bad)
    bad.write_text("not = [toml")
    with pytest.raises(ModalityError, match="not valid TOML"):
        load_profile(bad)
