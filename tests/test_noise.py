"""Noise written once: the three SDKs run the same noisy routed circuit and agree; the calibration
numbers come from the fake backends; an independent Aer run of the device model agrees; bad input
gets a clear error."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.stats import chisquare

from qfp_quantum import Circuit, QuantumError, emit, grover_round, make_op, run
from qfp_quantum.noise import (
    GateNoise,
    NoiseError,
    NoiseModel,
    QubitNoise,
    exact_distribution,
    noise_from_backend,
    relaxation,
    route,
    uniform_noise,
)
from qfp_quantum.noise.calibration import _avg_infidelity, _paulis, _relaxation_kraus

ONE = ["H", "X", "Y", "Z", "S", "SDG", "T", "TDG", "SX", "SXDG"]
SDKS = ("qiskit", "cirq", "braket")


def _tv(p, q):
    return 0.5 * float(np.abs(np.asarray(p) - np.asarray(q)).sum())


@st.composite
def noisy_cases(draw):
    """A random measured circuit of 1- and 2-qubit gates on up to 4 qubits and a random uniform model
    with relaxation (T2 <= 2 T1) and readout error."""
    n = draw(st.integers(1, 4))
    ops = []
    for _ in range(draw(st.integers(1, 14))):
        qs = draw(st.permutations(range(n)))
        kind = draw(st.sampled_from(["one", "rz", "two"] if n > 1 else ["one", "rz"]))
        if kind == "one":
            ops.append(make_op(draw(st.sampled_from(ONE)), qs[0]))
        elif kind == "rz":
            ops.append(make_op("RZ", qs[0], params=(draw(st.floats(-6, 6, allow_nan=False)),)))
        else:
            ops.append(make_op(draw(st.sampled_from(["CX", "CZ", "SWAP"])), (qs[0], qs[1])))
    measured = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True))
    ops += [make_op("MEAS_Z", q, clbit=k) for k, q in enumerate(measured)]
    t1 = draw(st.floats(20e-6, 300e-6))
    noise = uniform_noise(draw(st.floats(0, 0.05)), draw(st.floats(0, 0.2)), draw(st.floats(0, 0.1)), num_qubits=n,
                          t1_s=t1, t2_s=t1 * draw(st.floats(0.1, 2.0)), duration_1q_s=draw(st.floats(0, 1e-6)),
                          duration_2q_s=draw(st.floats(0, 5e-6)))
    return Circuit(n, tuple(ops), num_clbits=len(measured)), noise


@given(noisy_cases())
@settings(max_examples=25, deadline=None)
def test_three_sdks_agree_on_random_noisy_circuits(case):
    circuit, noise = case
    dists = {sdk: exact_distribution(circuit, noise, sdk) for sdk in SDKS}
    for sdk in SDKS:
        assert dists[sdk].sum() == pytest.approx(1.0, abs=1e-9)
        assert _tv(dists[sdk], dists["qiskit"]) < 1e-6, sdk


@pytest.mark.parametrize("seed", range(3))
def test_three_sdks_agree_on_routed_grover_on_quito(seed):
    rng = np.random.default_rng(seed)
    values = np.ones(8)
    values[rng.integers(8)] = 0.0
    r = route(grover_round(values, 0.5, 1), noise_from_backend("fake_quito"), seed=seed)
    assert set(r.circuit.count_ops()) <= {"RZ", "SX", "X", "CX", "MEAS_Z"}
    r.noise.check(r.circuit)  # every op native and on the coupling map
    dists = [exact_distribution(r.circuit, r.noise, sdk) for sdk in SDKS]
    assert max(_tv(d, dists[0]) for d in dists) < 1e-6
    counts = [run(r.circuit, backend=b, shots=500, seed=seed, noise=r.noise) for b in ("cirq-dm", "qiskit-aer-dm",
                                                                                        "braket-dm")]
    assert counts[0] == counts[1] == counts[2]


@pytest.mark.parametrize("iterations", [1, 2])
def test_quito_model_matches_an_independent_aer_run_of_the_device(iterations):
    """Aer's own device model (AerSimulator.from_backend(FakeQuitoV2())) on the same transpiled circuit:
    its counts fit qfp's exact noisy distribution (chi-square, p > 1e-3)."""
    from qiskit import transpile
    from qiskit_aer import AerSimulator
    from qiskit_ibm_runtime.fake_provider import FakeQuitoV2

    c = grover_round([1.0, 1.0, 0.0, 1.0], 0.5, iterations)
    r = route(c, noise_from_backend("fake_quito"), seed=0)
    p = exact_distribution(r.circuit, r.noise, "qiskit")
    qc = transpile(emit(c, "qiskit"), FakeQuitoV2(), optimization_level=1, seed_transpiler=0)
    shots = 20_000
    counts = AerSimulator.from_backend(FakeQuitoV2()).run(qc, shots=shots, seed_simulator=7).result().get_counts()
    observed = np.zeros(4)
    for key, v in counts.items():
        observed[int(key.replace(" ", ""), 2)] += v
    assert chisquare(observed, p * shots).pvalue > 1e-3
    ideal = exact_distribution(r.circuit, uniform_noise(0, 0, 0, num_qubits=r.circuit.num_qubits), "qiskit")
    if iterations == 1:  # one iteration finds the marked index of 4 with certainty; the device's noise shows
        assert ideal[2] == pytest.approx(1.0) and 0.85 < p[2] < 0.95


def test_calibration_numbers_come_from_the_fake_backend():
    from qiskit_ibm_runtime.fake_provider import FakeQuitoV2

    b = FakeQuitoV2()
    m = noise_from_backend("FakeQuitoV2")
    assert m.name == "fake_quito" and m.num_qubits == 5 and set(m.coupling_map) == set(b.coupling_map.get_edges())
    for q in range(5):
        assert m.qubits[q].t1_s == b.target.qubit_properties[q].t1
        assert m.qubits[q].readout_p01 == m.qubits[q].readout_p10 == b.target["measure"][(q,)].error
    asym = noise_from_backend("fake_quito", readout="asymmetric")
    assert asym.qubits[0].readout_p10 == b.properties().qubit_property(0)["prob_meas0_prep1"][0]
    for (name, qs), gn in m.gates.items():
        ibm = {"CX": "cx", "SX": "sx", "SXDG": "sx", "X": "x", "RZ": "rz", "PREP_Z": "reset"}[name]
        ip = b.target[ibm][qs]
        assert gn.duration_s == ip.duration
        if name in ("CX", "SX", "X") and gn.depolarizing > 0:
            # depolarizing + relaxation reproduce the reported average gate infidelity
            d = 2 ** len(qs)
            dep = [np.sqrt(1 - gn.depolarizing) * np.eye(d)]
            dep += [np.sqrt(gn.depolarizing / (d * d - 1)) * P for P in _paulis(len(qs))[1:]]
            relax = [np.eye(1)]
            for q in qs:
                relax = [np.kron(r, k) for k in relax for r in _relaxation_kraus(m.qubits[q], gn.duration_s)]
            total = [r @ k for k in dep for r in relax]
            assert _avg_infidelity(total) == pytest.approx(ip.error, rel=1e-9), (name, qs)
    for name in ("fake_sherbrooke", "fake_torino"):
        big = noise_from_backend(name)
        assert big.num_qubits in (127, 133) and len(big.coupling_map) > 100
        assert {"CX", "CZ"} & set(big.basis)


def test_relaxation_gives_the_t1_and_t2_decays():
    """Amplitude then phase damping: population exp(-t/T1), coherence exp(-t/T2) (Cirq's own channels)."""
    import cirq

    q = QubitNoise(50e-6, 70e-6)
    t = 3e-6
    gamma, lam = relaxation(q, t)
    rho = np.array([[0.5, 0.5], [0.5, 0.5]], dtype=complex)  # |+>
    rho1 = np.array([[0, 0], [0, 1]], dtype=complex)
    for ch in (cirq.amplitude_damp(gamma), cirq.phase_damp(lam)):
        k = cirq.kraus(ch)
        rho = sum(a @ rho @ a.conj().T for a in k)
        rho1 = sum(a @ rho1 @ a.conj().T for a in k)
    assert abs(rho[0, 1]) == pytest.approx(0.5 * math.exp(-t / 70e-6), rel=1e-12)
    assert rho1[1, 1].real == pytest.approx(math.exp(-t / 50e-6), rel=1e-12)


@pytest.mark.parametrize("bad,match", [
    (lambda: uniform_noise(1.5, 0.0), r"p1 must be a probability in \[0, 1\], got 1.5"),
    (lambda: uniform_noise(0.0, -0.1), r"p2 must be a probability in \[0, 1\], got -0.1"),
    (lambda: uniform_noise(0.0, 0.0, readout=float("nan")), "readout must be a probability"),
    (lambda: QubitNoise(50e-6, 150e-6), r"T2 = 0.00015 s exceeds 2 T1 = 0.0001 s"),
    (lambda: QubitNoise(-1.0, 1.0), "T1 and T2 must be > 0 s"),
    (lambda: GateNoise(0.1, -1e-9), "duration_s must be a finite number >= 0"),
    (lambda: noise_from_backend("fake_nowhere"), r"unknown backend 'fake_nowhere'; allowed: the fake backends"),
    (lambda: noise_from_backend("fake_quito", readout="best"), "readout must be one of"),
])
def test_bad_noise_input(bad, match):
    with pytest.raises(NoiseError, match=match):
        bad()


def test_circuits_the_model_cannot_run_are_refused():
    quito = noise_from_backend("fake_quito")
    c = grover_round([1.0, 0.0, 1.0, 1.0], 0.5, 1)
    with pytest.raises(NoiseError, match=r"no data for H on qubits \(0,\).*route the circuit to the device first"):
        exact_distribution(c, quito, "qiskit")
    off_map = Circuit(3, (make_op("CX", (0, 2)), make_op("MEAS_Z", 0, clbit=0)), num_clbits=1)
    with pytest.raises(NoiseError, match=r"CX on \(0, 2\)\) is not on the coupling map of 'fake_quito'"):
        exact_distribution(off_map, quito, "cirq")
    ccx = Circuit(3, (make_op("CCX", (0, 1, 2)), make_op("MEAS_Z", 2, clbit=0)), num_clbits=1)
    with pytest.raises(NoiseError, match="CCX acts on 3 qubits; noise is defined for 1- and 2-qubit gates"):
        exact_distribution(ccx, uniform_noise(0.01, 0.01, num_qubits=3), "braket")
    with pytest.raises(QuantumError, match=r"backend 'qsim' cannot take noise; noisy backends: \['braket-dm'"):
        run(route(c, quito).circuit, backend="qsim", noise=quito)
    with pytest.raises(NoiseError, match="unknown SDK 'pennylane'"):
        exact_distribution(route(c, quito).circuit, route(c, quito).noise, "pennylane")
    assert isinstance(quito, NoiseModel)


def test_reset_relaxes_alike_in_aer_and_cirq_and_braket_refuses_it():
    """A mid-circuit reset carries the device's reset duration (relaxation) in both Aer and Cirq."""
    from qfp_quantum.noise.routing import restrict

    model = restrict(noise_from_backend("fake_quito"), (0, 1))
    c = Circuit(2, (make_op("X", 0), make_op("PREP_Z", 0), make_op("SX", 0), make_op("CX", (0, 1)),
                    make_op("MEAS_Z", 0, clbit=0), make_op("MEAS_Z", 1, clbit=1)), num_clbits=2)
    assert _tv(exact_distribution(c, model, "qiskit"), exact_distribution(c, model, "cirq")) < 1e-9
    assert model.gates[("PREP_Z", (0,))].duration_s > 0
    with pytest.raises(NoiseError, match="Braket circuits have no reset"):
        exact_distribution(c, model, "braket")
