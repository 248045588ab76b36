"""The noisy emulator: exact where its model is exact, within 0.05 TV of Aer's density matrix on the
validation grid, refusing what it was not validated on; noisy minimum finding on it and on the SDKs."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_quantum import QuantumMinFinder, grover_round, minimum
from qfp_quantum.backends import success_probability
from qfp_quantum.errors import QuantumError
from qfp_quantum.ir import Circuit, make_op
from qfp_quantum.noise import NoiseError, exact_distribution, noise_from_backend, uniform_noise
from qfp_quantum.noise.emulator import (
    MAX_NOISY_EMULATED_VALUES,
    NoisyRounds,
    _apply_pauli_channel,
    _Frame,
)
from qfp_quantum.noise.pauli_frame import block_errors
from qfp_quantum.sim import unitary

CLIFFORD_1Q = ("H", "S", "SDG", "X", "Y", "Z", "SX")


@st.composite
def clifford_circuits(draw, n=3):
    ops = []
    for _ in range(draw(st.integers(1, 12))):
        if draw(st.booleans()):
            ops.append(make_op(draw(st.sampled_from(CLIFFORD_1Q)), draw(st.integers(0, n - 1))))
        else:
            a, b = draw(st.lists(st.integers(0, n - 1), min_size=2, max_size=2, unique=True))
            ops.append(make_op(draw(st.sampled_from(("CX", "CZ", "SWAP"))), (a, b)))
    return Circuit(n, tuple(ops))


@settings(max_examples=25, deadline=None)
@given(clifford_circuits(), st.sampled_from([1e-3, 3e-2]))
def test_pauli_frame_is_exact_for_pauli_noise_on_clifford_circuits(c, p2):
    """Through Cliffords a Pauli error stays one Pauli and Pauli channels compose exactly: the frame's
    channel after the ideal circuit equals the noisy density matrix (diagonal, vs Aer)."""
    noise = uniform_noise(p2 / 3, p2, 0.0, num_qubits=3)
    locations, coherent = block_errors(c, noise, 3)
    assert not coherent
    u = unitary(c)
    rho = np.zeros((8, 8), complex)
    rho[0, 0] = 1.0
    rho = _apply_pauli_channel(u @ rho @ u.conj().T, _Frame(3).eigenvalues(locations), 3)
    meas = Circuit(3, c.ops + tuple(make_op("MEAS_Z", q, clbit=q) for q in range(3)), num_clbits=3)
    assert np.allclose(np.real(np.diag(rho)), exact_distribution(meas, noise, "qiskit"), atol=1e-10)


def test_zero_noise_rounds_are_the_ideal_emulators():
    rounds = NoisyRounds(uniform_noise(0, 0, 0), 32)
    for marked in ([3], [1, 8, 30], list(range(0, 32, 4))):
        probs = rounds.distributions(marked, 6)
        for k in range(7):
            assert probs[k][marked].sum() == pytest.approx(success_probability(5, len(marked), k), abs=1e-12)


@pytest.mark.parametrize("rows", ["quick"], indirect=True)
def test_emulator_within_tolerance_of_aer_on_the_quick_grid(rows):
    from qfp_app.emulator_validation import TOLERANCE

    assert {r["oracle"] for r in rows} == {"marked", "comparator"}
    assert {r["kind"] for r in rows} == {"depolarizing", "relaxation"}
    worst = max(rows, key=lambda r: r["tv"])
    assert worst["tv"] <= TOLERANCE, worst
    # and the global-depolarizing estimate it replaces is off by more somewhere on the same grid
    assert max(r["tv_global_depolarizing"] for r in rows) > 2 * worst["tv"]


@pytest.mark.parametrize("rows", ["quick"], indirect=True)
def test_validation_through_the_sweep_runner_gives_the_same_rows(rows, tmp_path):
    from qfp_app.emulator_validation import validate

    swept = validate(quick=True, out_dir=tmp_path)
    untimed = lambda rs: [{k: v for k, v in r.items() if not k.endswith("_s")} for r in rs]  # noqa: E731
    assert untimed(swept) == untimed(rows) and (tmp_path / "emulator_validation.jsonl").exists()


@pytest.fixture(scope="module")
def rows(request):
    """The validation grid's rows (computed once for the module's tests that read them)."""
    from qfp_app.emulator_validation import validate

    return validate(quick=request.param == "quick")


def test_the_emulator_refuses_what_it_was_not_validated_on():
    with pytest.raises(NoiseError, match="coupling map or native basis.*density-matrix backend"):
        NoisyRounds(noise_from_backend("fake_quito"), 16)
    with pytest.raises(NoiseError, match=f"at most {MAX_NOISY_EMULATED_VALUES} values.*257 were given"):
        NoisyRounds(uniform_noise(1e-4, 1e-3), MAX_NOISY_EMULATED_VALUES + 1, unvalidated=True)
    with pytest.raises(NoiseError, match=r"within 0.05 TV of Aer's density matrix up to 64 values; 65 were given.*"
                                         r"unvalidated=True"):
        NoisyRounds(uniform_noise(1e-4, 1e-3), 65)
    assert NoisyRounds(uniform_noise(1e-4, 1e-3), 65, unvalidated=True).n == 7
    rounds = NoisyRounds(uniform_noise(1e-4, 1e-3), 16)
    with pytest.raises(NoiseError, match=r"k_max=5 iterations; the noisy emulator runs 0..4"):
        rounds.distributions([3], 5)
    with pytest.raises(NoiseError, match="comparator oracle is validated at N = 4 only.*8 values were given"):
        minimum(np.arange(8.0), oracle="comparator", noise=uniform_noise(1e-4, 1e-3))
    assert minimum(np.arange(4.0)[::-1], oracle="comparator", noise=uniform_noise(1e-4, 1e-3), seed=0).index == 3
    with pytest.raises(NoiseError, match="pass values="):
        NoisyRounds(uniform_noise(1e-4, 1e-3), 4, oracle="comparator")
    with pytest.raises(NoiseError, match=r"uses qubit\(s\) \[4\]; noise model .* has 4 qubits"):
        NoisyRounds(uniform_noise(1e-4, 1e-3, num_qubits=4), 32)


def test_noisy_minimum_errors():
    v = np.arange(8.0)
    with pytest.raises(QuantumError, match=r"backend 'cirq' cannot take noise; noisy backends: \['emulator', 'braket-dm'"):
        minimum(v, backend="cirq", noise=uniform_noise(0, 1e-3))
    with pytest.raises(QuantumError, match="noise must be a qfp_quantum.noise.NoiseModel.*got float"):
        minimum(v, noise=0.01)
    with pytest.raises(NoiseError, match="up to 64 values; 100 were given"):
        QuantumMinFinder(noise=uniform_noise(0, 1e-3)).find_min(np.arange(100.0))


@settings(max_examples=20, deadline=None)
@given(st.integers(2, 16), st.integers(0, 2**31), st.sampled_from([1e-3, 1e-2, 5e-2]))
def test_noisy_minimum_never_returns_a_value_above_its_start(n, seed, p2):
    """Noise only slows the search: every accepted index was checked classically against the threshold."""
    v = np.random.default_rng(seed).random(n)
    noise = uniform_noise(p2 / 10, p2, p2)
    res = minimum(v, noise=noise, seed=seed)
    assert res.index == res.history[-1] and res.value == v[res.index] <= v[res.history[0]]
    assert res.noise == noise.name
    assert all(v[b] < v[a] for a, b in zip(res.history, res.history[1:]))


def test_noise_slows_the_search_and_the_emulator_tracks_aer():
    """More noise, fewer correct minima in the same budget; the density-matrix path runs the routed circuits."""
    v = np.random.default_rng(4).random(16)
    found = {p2: np.mean([minimum(v, noise=uniform_noise(p2 / 10, p2, p2), seed=s, budget=12).index == v.argmin()
                          for s in range(60)]) for p2 in (1e-4, 3e-2)}
    assert found[1e-4] > found[3e-2] + 0.1, found
    res = minimum(v[:8], backend="qiskit-aer-dm", noise=uniform_noise(1e-4, 1e-3, 1e-3), shots=32, seed=1,
                  method="paper")
    assert res.noise.startswith("uniform") and res.value == v[:8].min()


def test_quantum_dijkstra_and_the_env_run_on_a_noisy_machine():
    import gymnasium as gym

    from qfp_env import QuantumPolicy, run_episode
    from qfp_graph import paper_route, shortest_path

    mesh = paper_route("Philadelphia - Boston").mesh(seed=0)
    best = shortest_path(mesh).cost_kg
    finder = QuantumMinFinder(noise=uniform_noise(1e-5, 1e-4, 1e-4), seed=0)
    assert "noise='uniform" in repr(finder)
    sp = shortest_path(mesh, "minfinder", min_finder=finder)
    assert sp.cost_kg >= best - 1e-6 and math.isfinite(sp.cost_kg)
    env = gym.make("qfp/DijkstraExpansion-v0", route="Philadelphia - Boston")
    out = run_episode(env, QuantumPolicy(noise=uniform_noise(1e-5, 1e-4, 1e-4), seed=0), seed=0)
    assert out["info"]["path_kg"] >= shortest_path(env.unwrapped.mesh).cost_kg - 1e-6


def test_grover_circuit_under_noise_routes_to_the_lowering_every_sdk_runs():
    from qfp_quantum.noise import route

    c = grover_round(np.arange(16.0), 2.5, 1)
    r = route(c, uniform_noise(1e-4, 1e-3))
    assert "clean-ancilla" in r.method and r.circuit.num_qubits == 5  # 4 index qubits, 1 ladder ancilla
    assert {op.name for op in r.circuit.ops} <= {"H", "X", "CX", "T", "TDG", "MEAS_Z"}
    with pytest.raises(NoiseError, match="lowered circuit has 5 qubits; noise model .* has 4"):
        route(c, uniform_noise(1e-4, 1e-3, num_qubits=4))
