"""Dürr-Høyer and the paper's minimum finding: success rates, costs, reproducibility, Dijkstra."""

import zlib

import numpy as np
import pytest

from qfp_app.scaling import fit, scaling_rows
from qfp_graph import shortest_path
from qfp_graph.minfinder import MinFinder
from qfp_quantum import BACKENDS, QuantumError, QuantumMinFinder, minimum
from qfp_quantum.minfind import durr_hoyer_budget


def _random_list(rng):
    """N = 4 ... 256 (often not a power of two: padding), integers with ties and negatives."""
    n = int(rng.integers(4, 257))
    return rng.integers(-40, 40, n).astype(float)


def test_emulator_success_rate_1000_lists():
    rng = np.random.default_rng(2024)
    ok = sum(bool(v[minimum(v, seed=s).index] == v.min()) for s, v in ((s, _random_list(rng)) for s in range(1000)))
    assert ok >= 998  # 1000 of 1000 measured; Dürr-Høyer's budget leaves a failure rate near 0


def test_emulator_general_sampler_path_agrees():
    """shots > 1 takes the per-round sampler path (the same one SDK backends use)."""
    rng = np.random.default_rng(5)
    ok = sum(bool(v[minimum(v, shots=3, seed=s).index] == v.min()) for s, v in ((s, _random_list(rng)) for s in range(150)))
    assert ok >= 148


@pytest.mark.parametrize("backend", [b for b in BACKENDS if b != "emulator"])
def test_sdk_backends_success_rate(backend):
    rng = np.random.default_rng(zlib.crc32(backend.encode()))
    runs = 20
    ok = 0
    for s in range(runs):
        v = rng.integers(-5, 5, int(rng.integers(3, 9))).astype(float)
        ok += bool(v[minimum(v, backend=backend, seed=s).index] == v.min())
    assert ok >= 0.95 * runs


def test_paper_method_on_sdk_and_emulator():
    v = np.array([5.0, 3.0, 8.0, 1.0, 9.0, 2.0, 7.0, 6.0])
    for backend in ("emulator", "qsim"):
        r = minimum(v, backend=backend, method="paper", shots=64, seed=1)
        assert r.index == 3 and r.circuits == r.rounds and r.shots == 64 * r.circuits


def test_paper_method_success_rate_is_measured():
    """The paper's rule (most common of the shots, stop at the first non-improvement) fails more
    often than Dürr-Høyer; its rate here is recorded, not assumed."""
    rng = np.random.default_rng(9)
    ok = sum(bool(v[minimum(v, method="paper", seed=s).index] == v.min()) for s, v in ((s, _random_list(rng)) for s in range(300)))
    assert 235 <= ok <= 283  # 259 of 300 measured (86 %); the band is 4 binomial standard deviations


@pytest.mark.parametrize("shots", [1, 2])  # the inline emulator loop and the per-round sampler path
def test_costs_and_reproducibility(shots):
    v = np.random.default_rng(0).normal(size=100)
    rounds: list = []
    a, b = minimum(v, seed=7, shots=shots, record=rounds), minimum(v, seed=7, shots=shots)
    assert a == b
    # Each recorded round is (N, k, marked set): its k iterations are its oracle calls.
    assert a.oracle_calls == sum(k for _, k, _ in rounds) == durr_hoyer_budget(100)  # last round cut to fit
    assert a.circuits == len(rounds) and a.shots == shots * a.circuits
    assert a.rounds == len(a.history) - 1
    assert a.calls_to_best <= a.oracle_calls and a.history[-1] == a.index
    assert all(v[j] < v[i] for i, j in zip(a.history, a.history[1:]))  # strictly improving guesses
    small = minimum(v, seed=7, budget=5)
    assert small.oracle_calls == 5


def test_singleton_and_errors():
    assert minimum([4.2]).index == 0
    with pytest.raises(QuantumError, match="unknown backend 'aws'"):
        minimum([1.0, 2.0], backend="aws")
    with pytest.raises(QuantumError, match="unknown method 'grover'"):
        minimum([1.0, 2.0], method="grover")
    with pytest.raises(QuantumError, match="budget must be >= 0"):
        minimum([1.0, 2.0], budget=-1)
    with pytest.raises(ValueError, match="finite"):
        minimum([1.0, float("nan")])


def test_scaling_grows_like_sqrt_n():
    """From N = 256 to 4096 (300 runs each) the calls to the minimum grow by N^0.66 here (k = 0 rounds
    cost nothing and help small lists most); a linear scan would give exponent 1. The band is about
    5 standard errors of the measured ratio."""
    rows = scaling_rows((256, 4096), runs=300, seed=1)
    f = fit(rows)
    assert 0.55 <= f["exponent"] <= 0.77
    assert 1.0 <= f["max_calls_per_sqrt_n"] <= 2.5  # 2.0 measured; Dürr-Høyer's bound is 22.5
    assert all(r["success_rate"] == 1.0 for r in rows)


def test_quantum_min_finder_is_a_min_finder():
    assert isinstance(QuantumMinFinder(), MinFinder)


def test_quantum_dijkstra_on_every_paper_route(paper_meshes):
    for name, mesh in paper_meshes.items():
        ref = shortest_path(mesh, "heap")
        finder = QuantumMinFinder(seed=0, record=True)
        q = shortest_path(mesh, "minfinder", min_finder=finder)
        assert q.cost_kg == pytest.approx(ref.cost_kg, rel=1e-12), name
        assert q.exact and q.min_finder["non_minimum_extractions"] == 0
        assert q.expansions == ref.expansions and q.min_finder["calls"] == q.expansions
        # The solver's summed costs are the rounds the finder ran: k oracle calls each.
        assert q.min_finder["oracle_calls"] == sum(k for _, k, _ in finder.rounds)
        assert q.min_finder["circuits"] == len(finder.rounds)


@pytest.mark.parametrize("backend", ["qiskit-aer", "qsim", "braket-sv"])
def test_quantum_dijkstra_philadelphia_boston_on_sdks(paper_meshes, backend):
    mesh = paper_meshes["Philadelphia - Boston"]
    q = shortest_path(mesh, "minfinder", min_finder=QuantumMinFinder(backend, seed=0))
    assert q.cost_kg == pytest.approx(shortest_path(mesh, "dag").cost_kg, rel=1e-12)


def test_starved_budget_gives_reported_non_minima(paper_meshes):
    """With a budget of one oracle call the finder often returns a non-minimum: the solver says so."""
    mesh = paper_meshes["New York - Chicago"]
    q = shortest_path(mesh, "minfinder", min_finder=QuantumMinFinder(seed=0, budget=1))
    assert q.min_finder["non_minimum_extractions"] > 0 and not q.exact
    assert q.cost_kg >= shortest_path(mesh, "dag").cost_kg - 1e-9
