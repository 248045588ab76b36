"""Cells per second of the sweep runner: serial against a local Ray with 2 workers, in one run. Cells
are real quantum-Dijkstra runs of the noise-tolerance study (Philadelphia - Boston, depolarized
machine), 24 of them when benchmarking, 4 under --benchmark-disable.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_sweeps.py --benchmark-only
"""

from __future__ import annotations

import itertools

import pytest

from qfp_app.sweeps import Grid, make_executor, run_sweep

_count = itertools.count()


def pytest_generate_tests(metafunc):
    if "n_cells" in metafunc.fixturenames:
        metafunc.parametrize("n_cells", [4 if metafunc.config.getoption("benchmark_disable") else 24])


@pytest.fixture(scope="module")
def ray_executor():
    pytest.importorskip("ray")
    ex = make_executor("ray", workers=2)
    run_sweep(Grid("warm", "qfp_app.noise_tolerance:run_cell", {"route": ["Philadelphia - Boston"],
                                                                 "level": ["depolarized"]}, seeds=2),
              __import__("tempfile").mkdtemp(), executor=ex)  # workers started and imports done: outside the timing
    yield ex
    ex.shutdown()


@pytest.mark.parametrize("engine", ["serial", "ray-2-workers"])
def test_cells_per_second(benchmark, engine, n_cells, tmp_path, request):
    ex = request.getfixturevalue("ray_executor") if engine != "serial" else None
    if ex is None:  # this process's imports and compiled kernels warmed, as the Ray workers' are
        run_sweep(Grid("warm", "qfp_app.noise_tolerance:run_cell", {"route": ["Philadelphia - Boston"],
                                                                    "level": ["depolarized"]}, seeds=2), tmp_path / "warm")
    grid_of = lambda: Grid("noise", "qfp_app.noise_tolerance:run_cell",  # noqa: E731
                           {"route": ["Philadelphia - Boston"], "level": ["depolarized"]}, seeds=n_cells)

    def sweep():
        return run_sweep(grid_of(), tmp_path / f"run{next(_count)}", executor=ex)  # a fresh folder: nothing resumed

    benchmark.group = f"sweep-{n_cells}-cells"
    benchmark.extra_info.update(solver=engine, cells=n_cells)
    rows = benchmark.pedantic(sweep, rounds=2, iterations=1)
    assert len(rows) == n_cells and all(r["optimal"] for r in rows)
