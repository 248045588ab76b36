"""The comparator oracle at issue 15's state: the chain comparator, the measured QROM uncompute, their
cost formulas (qfp_quantum.oracle_costs) against the counted lowered circuits, and equivalence checked
three independent ways (qfp's basis / state-vector simulators, each SDK's simulator, MQT QCEC)."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_quantum import (
    basis_simulate,
    emit,
    gate_counts,
    grover_round,
    lower,
    marking_oracle,
    quantize,
    run,
    simulate,
)
from qfp_quantum import oracle_costs as oc
from qfp_quantum.backends import success_probability
from qfp_quantum.errors import EmitError, OracleError
from qfp_quantum.gates import GATES
from qfp_quantum.ir import CircuitBuilder
from qfp_quantum.library import comparator_ops

from .deferred import defer_measurements
from .scripts import load_script

VARIANTS = [("chain", "unitary"), ("textbook", "unitary"), ("chain", "measure")]


def _values(n: int, seed: int, repeats: bool) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.integers(0, max(2, n // 2), n).astype(float) if repeats else rng.permutation(n).astype(float)


def _formula(v: np.ndarray, t: float, comparator: str, uncompute: str, k: int, block: int = 1) -> oc.Cost:
    q = quantize(v)
    stored = sum(q.bits - bin(int(c)).count("1") for c in q.codes)
    orc = oc.comparator_oracle(len(v), q.bits, q.threshold_code(t), stored, comparator_style=comparator,
                               uncompute=uncompute, qroam_block=block)
    return oc.grover_round(len(v), k, orc)


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 1024), st.integers(0, 2**16), st.booleans(), st.floats(0.0, 1.0), st.sampled_from(VARIANTS),
       st.integers(1, 2), st.integers(0, 4))
def test_cost_formulas_equal_the_counted_lowered_circuit(n, seed, repeats, quantile, variant, k, log_block):
    """T, Toffoli (AND + CCX) and CNOT of a comparator round, from the formulas, equal the counts of
    the logical-AND lowering into Clifford+T, for N = 2 ... 1024 (powers of two or not), with the unary
    or a select-swap load of block size 2^0 ... 2^4."""
    v = _values(n, seed, repeats)
    t = float(np.quantile(v, quantile)) + 0.5
    block = 1 << min(log_block, oc.index_bits(n))
    c = grover_round(v, t, k, oracle="comparator", comparator=variant[0], uncompute=variant[1], qroam_block=block)
    f = _formula(v, t, *variant, k, block)
    g = gate_counts(c, basis="clifford+t", strategy="logical-and")
    ands = lower(c, strategy="logical-and", basis=None).count_ops()
    assert (g.t_count, g.cnot_count) == (f.t_count, f.cx)
    assert ands["AND"] + ands.get("CCX", 0) == f.toffolis


@pytest.mark.parametrize("n", [2, 3, 4, 5, 16, 100, 256, 1000])
def test_marked_oracle_and_diffusion_formulas(n):
    m = max(1, n // 4)
    v = np.ones(n)
    v[:m] = 0.0
    g = gate_counts(grover_round(v, 0.5, 1), basis="clifford+t", strategy="logical-and")
    f = oc.grover_round(n, 1, oc.marked_oracle(n, m))
    assert (g.t_count, g.cnot_count) == (f.t_count, f.cx)


def test_formula_pieces_match_the_issue_arithmetic():
    """QROM load over L = 2^n: 4 (L - 2) T; L = 100: 101 ANDs (the padding overhead issue 15 names);
    chain comparator: 4 (b - 1 - tz(code)) T whatever the set bits; textbook: 2 (4 (b - 2) + 7 w)."""
    assert oc.qrom_load(256, 0).t_count == 4 * 254 and oc.qrom_load(100, 0).ands == 101
    assert oc.comparator(8, 0b10110110, "chain").t_count == 4 * (8 - 1 - 1)
    assert oc.comparator(8, 0b00000001, "chain").t_count == 4 * 7
    assert oc.comparator(8, 0b10110110, "textbook").t_count == 2 * (4 * 6 + 7 * 4)
    assert oc.comparator(8, 0, "chain") == oc.Cost() == oc.comparator(8, 256, "chain")
    m = oc.best_low_bits(256, 16)
    assert m == 4 and oc.measured_unload(256, m).toffolis == 28  # Qualtran's QROAMClean adjoint: 28 at L = 256


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 6).flatmap(lambda b: st.tuples(st.just(b), st.integers(0, 1 << b))),
       st.sampled_from(["chain", "textbook"]))
def test_comparator_on_every_input(bc, style):
    """flag ^= [x < code] on every x with every ancilla back to 0 (basis simulation), and the phase form
    maps each clean-ancilla |x> to (-1)^[x < code] |x> (state vector)."""
    b, code = bc
    bld = CircuitBuilder("cmp")
    data = bld.add_register("data", b).qubits
    eq = bld.add_register("eq", max(b - 1, 0)).qubits
    flag = bld.add_register("flag", 1).qubits[0]
    bld.extend(comparator_ops(data, eq, flag, code, style=style))
    x = np.arange(1 << b)
    out = basis_simulate(bld.build(), x)
    assert np.array_equal(out, x | ((x < code).astype(np.int64) << flag))
    ph = CircuitBuilder("cmp_phase")
    data = ph.add_register("data", b).qubits
    eq = ph.add_register("eq", max(b - 1, 0)).qubits
    flag = ph.add_register("flag", 1).qubits[0]
    ph.extend(comparator_ops(data, eq, flag, code, phase=True, style=style))
    c = ph.build()
    for xi in x.tolist():  # each clean-ancilla basis state goes to (-1)^[x < code] times itself
        out, _ = simulate(c, initial=xi)
        want = np.zeros_like(out)
        want[xi] = -1.0 if xi < code else 1.0
        assert np.allclose(out, want)


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 64), st.integers(0, 6), st.integers(0, 2**16), st.booleans(), st.floats(0.0, 1.0))
def test_select_swap_load_marks_exactly_on_every_index(n, log_block, seed, repeats, quantile):
    """The flip form with a select-swap load of any block size sets the flag exactly for the marked
    indices, padded ones never, every ancilla back to 0 (basis simulation over all 2^n indices)."""
    v = _values(n, seed, repeats)
    t = float(np.quantile(v, quantile)) + 0.5
    block = 1 << min(log_block, oc.index_bits(n))
    c = marking_oracle(v, t, oracle="comparator", phase=False, qroam_block=block)
    ni = oc.index_bits(n)
    x = np.arange(1 << ni)
    marked = np.array([i < n and v[i] < t for i in x.tolist()], dtype=np.int64)
    assert np.array_equal(basis_simulate(c, x), x | (marked << c.register("flag").qubits[0]))


def test_qroam_tradeoff_table_is_the_code_and_saves_t():
    from pathlib import Path

    from qfp_app.count_table import qroam_markdown, qroam_rows
    from qfp_app.readme import sections

    rows = qroam_rows()
    assert all(r["t_count"] == r["t_formula"] for r in rows)
    best = min(rows, key=lambda r: r["t_count"])
    assert best["block"] == oc.best_qroam_block(256, 9) and best["t_count"] < rows[0]["t_count"] / 2
    assert [r["qubits"] - rows[0]["qubits"] for r in rows] == [r["extra_qubits"] for r in rows]
    assert oc.best_qroam_block(256, 9, max_extra_qubits=10) == 2 and oc.best_qroam_block(256, 9, max_extra_qubits=0) == 1
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    assert sections(readme)["qroam"] == qroam_markdown(rows)


def test_unknown_variants_are_refused():
    with pytest.raises(OracleError, match=r"unknown comparator style 'fast'; allowed: \('chain', 'textbook'\)"):
        grover_round([1.0, 2.0], 1.5, 1, oracle="comparator", comparator="fast")
    with pytest.raises(OracleError, match=r"unknown QROM uncompute 'magic'; allowed: \('unitary', 'measure'\)"):
        marking_oracle([1.0, 2.0], 1.5, oracle="comparator", uncompute="magic")
    with pytest.raises(OracleError, match=r"qroam_block must be a power of two from 1 to 2\^2 = 4 for 3 values, got 3"):
        grover_round([1.0, 2.0, 3.0], 1.5, 1, oracle="comparator", qroam_block=3)
    with pytest.raises(OracleError, match="got 8"):
        marking_oracle([1.0, 2.0, 3.0], 1.5, oracle="comparator", qroam_block=8)
    with pytest.raises(OracleError, match="uncompute='measure' needs phase=True"):
        marking_oracle([1.0, 2.0], 1.5, oracle="comparator", phase=False, uncompute="measure")


def _index_state(n_index: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    psi = rng.normal(size=1 << n_index) + 1j * rng.normal(size=1 << n_index)
    return psi / np.linalg.norm(psi)


@pytest.mark.parametrize("n, block", [(2, 1), (3, 1), (4, 1), (5, 1), (7, 1), (8, 1), (4, 2), (5, 2), (3, 4)])
def test_measured_uncompute_is_exact_for_every_outcome(n, block):
    """For every pattern of the X-measurement outcomes, the measured-uncompute oracle (unary or select-swap
    load) maps a random index state to the phase-marked one with every ancilla clean (state vector,
    outcomes forced)."""
    v = _values(n, n, repeats=False)
    t = float(n // 2) + 0.5
    c = marking_oracle(v, t, oracle="comparator", uncompute="measure", qroam_block=block)
    ni = max(1, int(np.ceil(np.log2(n))))
    psi = _index_state(ni, n)
    full = np.zeros(1 << c.num_qubits, complex)
    full[: 1 << ni] = psi
    want = psi * np.array([-1.0 if i < n and v[i] < t else 1.0 for i in range(1 << ni)])
    meas = [k for k, op in enumerate(c.ops) if GATES[op.name].kind == "measure"]
    assert len(meas) == quantize(v).bits * block
    for bits in itertools.product((0, 1), repeat=len(meas)):
        out, _ = simulate(c, initial=full, forced=dict(zip(meas, bits)))
        got = out[: 1 << ni]
        assert np.isclose(np.linalg.norm(got), 1.0) and np.isclose(abs(np.vdot(want, got)), 1.0)


@pytest.mark.parametrize("n", [5, 8])
def test_lowered_measured_round_keeps_the_grover_distribution(n):
    """Lowered (logical-AND, Clifford+T: more mid-circuit measurements), a measured-uncompute round
    gives the ideal index distribution on every seeded run of the reference simulator."""
    v = _values(n, 1, repeats=False)
    t = float(n // 4) + 0.5
    c = lower(grover_round(v, t, 1, oracle="comparator", uncompute="measure", measure=False),
              strategy="logical-and", basis="clifford+t")
    ni = int(np.ceil(np.log2(n)))
    marked = np.flatnonzero(v < t)
    p_ideal = success_probability(ni, marked.size, 1)
    for seed in range(3):
        psi, _ = simulate(c, seed=seed)
        probs = np.abs(psi.reshape(-1, 1 << ni)[0]) ** 2  # ancillas clean: all weight on their |0>
        assert np.isclose(probs.sum(), 1.0) and np.isclose(probs[marked].sum(), p_ideal)


def test_measured_round_on_the_sdks_and_braket_refuses():
    v = _values(8, 2, repeats=False)
    c = grover_round(v, 2.5, 1, oracle="comparator", uncompute="measure")
    assert c.measured_clbits == (0, 1, 2)  # the X measurements feed forward: not outputs
    p = success_probability(3, int((v < 2.5).sum()), 1)
    for backend in ("qiskit-aer", "cirq"):
        counts = run(c, backend=backend, shots=2000, seed=3)
        hit = sum(counts.get(int(i), 0) for i in np.flatnonzero(v < 2.5)) / 2000
        assert set(counts) <= set(range(8)) and abs(hit - p) < 5 * np.sqrt(p * (1 - p) / 2000)
    with pytest.raises(EmitError, match="braket"):
        run(c, backend="braket-sv", shots=10)


qcec = pytest.importorskip("mqt.qcec")


def _with_ancillas(qc, n_index: int):
    """The same circuit with every qubit past the index in a Qiskit AncillaRegister (QCEC assumes |0>)."""
    from qiskit import AncillaRegister, QuantumCircuit, QuantumRegister

    out = QuantumCircuit(QuantumRegister(n_index, "idx"), AncillaRegister(qc.num_qubits - n_index, "anc"))
    out.compose(qc.remove_final_measurements(inplace=False), qubits=range(qc.num_qubits), inplace=True)
    return out


@pytest.mark.parametrize("n, variant", [(n, v) for n in (4, 6, 8, 16) for v in VARIANTS]
                         + [(n, v) for n in (4, 6, 8) for v in (("chain", "unitary", 4), ("chain", "measure", 2))])
def test_qcec_comparator_oracle_equals_the_marked_oracle(n, variant):
    """MQT QCEC: the clean-ancilla lowering of the comparator oracle (the measured uncompute deferred into
    controlled gates by tests/deferred.py) equals the marked oracle built from the classical marked set;
    a one-step-off threshold is caught."""
    v = _values(n, n + 1, repeats=False)
    ni = int(np.ceil(np.log2(n)))
    for t, ok in ((float(n // 4) + 0.5, True), (float(n // 4) + 1.5, False)):
        ref = emit(marking_oracle(v, float(n // 4) + 0.5, oracle="marked"), "qiskit")
        block = min(variant[2] if len(variant) > 2 else 1, 1 << ni)
        c = lower(marking_oracle(v, t, oracle="comparator", comparator=variant[0], uncompute=variant[1],
                                 qroam_block=block), strategy="clean-ancilla", basis="clifford+t")
        if variant[1] == "measure":
            c = defer_measurements(c)
        res = qcec.verify(ref, _with_ancillas(emit(c, "qiskit"), ni))
        assert (str(res.equivalence) in ("EquivalenceCriterion.equivalent",
                                         "EquivalenceCriterion.equivalent_up_to_global_phase")) == ok, (t, res)


def test_headline_comparator_round_at_256(t_cnot_rows):
    """Issue 15's target: the comparator round at N = 256 (a quarter marked) costs at least 5x fewer T than
    Qiskit O3 makes of the same oracle, and the marked oracle is no worse than before (1560 T)."""
    pick = {(r["N"], r["oracle"], r["framework"]): r["t_count"] for r in t_cnot_rows}
    best = pick[(256, "comparator-measured", "qfp:logical-and")]
    assert pick[(256, "comparator", "qiskit:O3")] >= 5 * best
    assert best < pick[(256, "comparator", "qfp:logical-and")] < pick[(256, "comparator-textbook", "qfp:logical-and")]
    assert pick[(256, "comparator-qroam", "qfp:logical-and")] < best / 2
    assert pick[(256, "marked", "qfp:logical-and")] <= 1560


QUALTRAN = __import__("json").loads((__import__("pathlib").Path(__file__).parent / "data" / "qualtran_costs.json")
                                    .read_text())


@pytest.mark.parametrize("row", QUALTRAN["rows"], ids=lambda r: f"L{r['L']}")
def test_costs_against_qualtrans_own_bloqs(row):
    """Against Qualtran 0.7's QECGatesCost of the equivalent bloqs (recorded by scripts/qualtran_costs.py in
    its own venv: its pins clash with mitiq's): the chain comparator needs fewer ANDs than LessThanConstant
    for every code; the unary QROM load and the measured uncompute cost exactly Qualtran's QROM and
    QROAMClean adjoint at powers of two. Off powers of two qfp pays for its padded indices, which sit in
    the Grover superposition and must stay unmarked (Qualtran's QROM assumes indices < L)."""
    L, b = row["L"], row["b"]
    for code, cost in row["less_than_constant"].items():
        assert oc.comparator(b, int(code), "chain").ands < cost["and_bloq"] == b
    n = oc.index_bits(L)
    unlimited = min(oc.measured_unload(L, m).toffolis for m in range(n + 1))
    if L & (L - 1) == 0:
        assert oc.qrom_load(L, 0).ands == row["qrom"]["and_bloq"] == row["qroam_clean_k1"]["and_bloq"]
        assert unlimited == row["qroam_clean_adjoint"]["toffoli"]
        k, q = row["qroam_clean_default_block"], row["qroam_clean_default"]  # select-swap at Qualtran's block
        assert oc.qrom_load(L, 0, k, b).t_count == q["t"] + 4 * q["and_bloq"]
    else:
        assert 0 < oc.qrom_load(L, 0).ands - row["qrom"]["and_bloq"] <= n - 2


def test_oracle_at_256_costs_no_more_than_qualtrans_construction():
    """Done-when of issue 15: at N = 256 (b = 9, threshold code N / 4) qfp's oracle, load + comparator +
    clean uncompute, costs at most Qualtran's QROM + LessThanConstant + its adjoint + QROAMClean adjoint."""
    row = next(r for r in QUALTRAN["rows"] if r["L"] == 256)
    q = row["qrom"]["and_bloq"] + row["less_than_constant"]["64"]["and_bloq"] \
        + row["less_than_constant_adjoint"]["and_bloq"] + row["qroam_clean_adjoint"]["toffoli"]
    ours = oc.comparator_oracle(256, 9, 64, 0, uncompute="measure")
    assert ours.t_count <= 4 * q and ours.toffolis == 254 + 2 + 28
    assert (ours.t_count, 4 * q) == (1136, 1200)  # the README's numbers


def test_crossover_counts_are_the_counted_circuits():
    """The crossover's per-iteration T, measurements and logical qubits (formulas, used up to 2^30) equal
    the counted lowered circuit wherever it can be built, and qdk's estimate from those counts equals its
    estimate of the circuit itself."""
    from qfp_app import crossover as cx
    from qfp_quantum.ft_estimate import estimate_from_counts, fault_tolerant_estimate

    for n in (4, 16, 64, 256):
        v = np.arange(n, dtype=float)
        c = lower(grover_round(v, 0.5, 1, oracle="comparator", uncompute="measure", measure=False),
                  strategy="logical-and", basis="clifford+t")
        ops = c.count_ops()
        it = cx.iteration_counts(n, code=quantize(v).threshold_code(0.5))
        assert quantize(v).bits == it["bits"]
        assert (ops["T"] + ops["TDG"], ops["MEAS_X"], c.num_qubits) == (it["t_count"], it["measurements"], it["qubits"])
        if n == 16:
            a = fault_tolerant_estimate(c, "superconducting")
            b = estimate_from_counts(c.num_qubits, ops["T"] + ops["TDG"], ops["MEAS_X"])
            assert (a.physical_qubits, a.logical_qubits) == (b.physical_qubits, b.logical_qubits)
            assert a.runtime_s == pytest.approx(b.runtime_s)


def test_crossover_quick_and_the_committed_run(tmp_path):
    import json
    from pathlib import Path

    from qfp_app import crossover as cx
    from qfp_app.readme import SECTIONS, sections

    root = Path(__file__).resolve().parents[1]
    script = load_script("crossover")
    assert script.main(["--quick", "--out", str(tmp_path)]) == 0
    quick = json.loads((tmp_path / "crossover.json").read_text())
    assert {r["N"] for r in quick["rows"]} == set(cx.SIZES[:6]) and (tmp_path / "crossover.png").exists()
    assert all(r["quantum_s"] > r["classical_s"] for r in quick["rows"])
    committed = json.loads((root / "results" / "crossover.json").read_text())
    assert {r["N"] for r in committed["rows"]} == set(cx.SIZES)
    calls = {**committed["calls"], "measured": {int(k): v for k, v in committed["calls"]["measured"].items()}}
    for r in committed["rows"]:
        if r["N"] == 256 and r["construction"] == "unary":  # recompute qdk's cells from the committed calls
            again = cx.quantum_row(256, "unary", r["preset"], calls, {}, committed["max_error"])
            assert again["quantum_s"] == pytest.approx(r["quantum_s"]) and again["t_total"] == r["t_total"]
    assert sections((root / "README.md").read_text())["crossover"] == SECTIONS["crossover"]()
    with pytest.raises(ValueError, match="unknown construction 'magic'"):
        cx.iteration_counts(16, "magic")
