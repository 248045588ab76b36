"""Each simulator backend per N against the emulator (one Grover round, 1000 shots), and mesh build.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_backends.py --benchmark-only
"""

from __future__ import annotations

import numpy as np
import pytest

from qfp_graph import build_mesh, paper_route, synthetic_mesh
from qfp_quantum import BACKENDS, grover_round, run


@pytest.mark.parametrize("n", [4, 16, 64])
@pytest.mark.parametrize("backend", BACKENDS)
def test_backend_round(benchmark, backend, n):
    values = np.random.default_rng(n).permutation(n).astype(float)
    c = grover_round(values, float(n // 4), 1)
    run(c, backend=backend, shots=10, seed=0)  # imports outside the timing
    benchmark.group = f"simulate-N{n}"
    benchmark.extra_info.update(solver=backend, backend=backend, N=n, shots=1000)
    counts = benchmark.pedantic(run, args=(c,), kwargs={"backend": backend, "shots": 1000, "seed": 0},
                                rounds=3, iterations=1)
    assert sum(counts.values()) == 1000


@pytest.mark.parametrize("which", ["paris-beijing", "64x1000"])
def test_mesh_build(benchmark, which):
    benchmark.group = "mesh-build"
    benchmark.extra_info.update(solver=which)
    if which == "64x1000":
        mesh = benchmark.pedantic(synthetic_mesh, args=(1000, 64), rounds=1, iterations=1)
    else:
        r = paper_route("Paris - Beijing")
        route = r.route()
        mesh = benchmark.pedantic(build_mesh, args=(route,), kwargs={"midpoints": r.midpoints, "seed": 0}, rounds=5)
    assert mesh.num_edges == {"64x1000": 64 * 64 * 997 + 128, "paris-beijing": 36 * (72 - 3) + 12}[which]
