"""Dürr-Høyer at N = 256 on the emulator against qiskit-aer and qsim, and quantum-enhanced
Dijkstra (emulator) against the classical heap solver on the nine paper routes, in one run.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_minfind.py --benchmark-only
"""

from __future__ import annotations

import numpy as np
import pytest

from qfp_graph import PAPER_ROUTES, shortest_path
from qfp_quantum import QuantumMinFinder, minimum

VALUES = np.random.default_rng(0).normal(size=256)


@pytest.mark.parametrize("backend", ["emulator", "qsim", "qiskit-aer"])
def test_durr_hoyer_256(benchmark, backend):
    benchmark.group = "durr-hoyer-N256"
    benchmark.extra_info.update(solver=backend, backend=backend, N=256)
    seeds = iter(range(10**6))
    kwargs = {"rounds": 1, "iterations": 1} if backend != "emulator" else {"rounds": 50, "iterations": 1}
    res = benchmark.pedantic(lambda: minimum(VALUES, backend=backend, seed=next(seeds)), **kwargs)
    assert res.value == VALUES.min()


@pytest.fixture(scope="module")
def route_meshes():
    return [r.mesh(seed=0) for r in PAPER_ROUTES]


def test_nine_routes_heap(benchmark, route_meshes):
    benchmark.group = "dijkstra-nine-routes"
    benchmark.extra_info.update(solver="classical-heap")
    benchmark.pedantic(lambda: [shortest_path(m, "heap") for m in route_meshes], rounds=5, iterations=1)


def test_nine_routes_quantum_emulator(benchmark, route_meshes):
    benchmark.group = "dijkstra-nine-routes"
    benchmark.extra_info.update(solver="quantum-emulator")
    out = benchmark.pedantic(
        lambda: [shortest_path(m, "minfinder", min_finder=QuantumMinFinder(seed=0)) for m in route_meshes],
        rounds=3, iterations=1)
    assert all(r.exact for r in out)
