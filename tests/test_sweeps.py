"""The sweep runner (qfp_app.sweeps): identical rows serially, on a process pool and on a real local Ray;
a sweep killed midway resumes with every cell exactly once; a worker killed during a cell is retried by
Ray and nothing is lost; the errors."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from qfp_app.sweeps import Grid, SweepError, cell_key, make_executor, run_sweep

from .scripts import load_script

ROOT = Path(__file__).resolve().parents[1]
CALLS = Grid("calls", "qfp_app.scaling:calls_cell", {"N": [16, 64, 256]}, seeds=3)


@pytest.fixture(scope="module")
def ray_executor():
    pytest.importorskip("ray")
    ex = make_executor("ray", workers=2)
    yield ex
    ex.shutdown()


def _lines(path: Path) -> list[dict]:
    return [json.loads(x) for x in path.read_text().splitlines() if x.strip()]


def test_same_rows_serially_on_a_pool_and_on_ray(tmp_path, ray_executor):
    serial = run_sweep(CALLS, tmp_path / "serial")
    with make_executor("process", workers=2) as pool:
        pooled = run_sweep(CALLS, tmp_path / "pool", executor=pool)
    on_ray = run_sweep(CALLS, tmp_path / "ray", executor=ray_executor)
    assert len(serial) == len(CALLS.cells()) == 9
    assert serial == pooled == on_ray  # pure, seeded cells: the engine changes nothing
    assert [{k: r[k] for k in ("N", "seed")} for r in serial] == CALLS.cells()  # grid order
    manifest = json.loads((tmp_path / "ray" / "calls.manifest.json").read_text())
    assert manifest["grid"] == CALLS.spec() and manifest["cells"] == 9 and manifest["provenance"]["versions"]
    assert (tmp_path / "ray" / "calls.csv").read_text().count("\n") == 10


def test_a_sweep_killed_midway_resumes_with_every_cell_once(tmp_path):
    grid = Grid("slow", "qfp_app.sweep_checks:slow_square", {"x": list(range(8)), "delay_s": [0.3]}, seeds=1)
    code = ("import sys; from qfp_app.sweeps import Grid, run_sweep; "
            f"run_sweep(Grid('slow', 'qfp_app.sweep_checks:slow_square', {{'x': list(range(8)), 'delay_s': [0.3]}}, "
            f"seeds=1), {str(tmp_path)!r})")
    proc = subprocess.Popen([sys.executable, "-c", code], cwd=ROOT)
    stream = tmp_path / "slow.jsonl"
    deadline = time.time() + 120
    while time.time() < deadline and (not stream.exists() or len(_lines(stream)) < 3):
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = sum(1 for x in stream.read_text().splitlines() if x.endswith("}"))
    assert 3 <= partial < 8
    with open(stream, "a") as fh:  # a row cut short by the kill: dropped, its cell recomputed
        fh.write('{"x": 7, "delay')
    seen = []
    rows = run_sweep(grid, tmp_path, progress=lambda done, failed, left: seen.append((done, failed, left)))
    assert [r["x"] for r in rows] == list(range(8))
    keys = [cell_key({"x": r["x"], "delay_s": r["delay_s"], "seed": r["seed"]}) for r in _lines(stream)]
    assert len(keys) == len(set(keys)) == 8  # every cell exactly once in the stream
    assert seen[0] == (partial + 1, 0, 8 - partial - 1) and seen[-1] == (8, 0, 0)
    assert run_sweep(grid, tmp_path) == rows  # a finished sweep recomputes nothing


def test_a_killed_worker_is_retried_on_ray(tmp_path, ray_executor):
    grid = Grid("crash", "qfp_app.sweep_checks:crash_once", {"x": [1, 2, 3], "marker": [str(tmp_path / "m")]})
    rows = run_sweep(grid, tmp_path / "out", executor=ray_executor)
    assert [r["value"] for r in rows] == [1, 4, 9]
    assert all((tmp_path / f"m-{x}").read_text() == "crashed" for x in (1, 2, 3))  # each worker did die once
    assert not (tmp_path / "out" / "crash.failed.jsonl").exists()


def test_failed_cells_are_recorded_and_retried_by_the_next_run(tmp_path):
    grid = Grid("bad", "qfp_app.sweep_checks:slow_square", {"x": [2, "two"]}, seeds=1)
    rows = run_sweep(grid, tmp_path)
    assert [r["x"] for r in rows] == [2] and not (tmp_path / "bad.csv").exists()  # not finished: no CSV yet
    failed = _lines(tmp_path / "bad.failed.jsonl")
    assert failed[0]["cell"] == {"x": "two", "seed": 0} and "TypeError" in failed[0]["error"]
    run_sweep(grid, tmp_path)
    assert len(_lines(tmp_path / "bad.failed.jsonl")) == 2 and len(_lines(tmp_path / "bad.jsonl")) == 1


def test_errors_are_specific(tmp_path):
    with pytest.raises(SweepError, match=r"unknown engine 'dask'; allowed: \('serial', 'process', 'ray'\)"):
        make_executor("dask")
    with pytest.raises(SweepError, match="workers must be an integer >= 1, got 0"):
        make_executor("process", workers=0)
    with pytest.raises(SweepError, match="address is for engine 'ray'"):
        make_executor("process", address="auto")
    with pytest.raises(SweepError, match="address must be 'auto', 'ray://host:port'"):
        make_executor("ray", address="cluster")
    with pytest.raises(SweepError, match="grid name must be"):
        Grid("a b", "m:f")
    with pytest.raises(SweepError, match="fn must be 'module:function'"):
        Grid("a", "m.f")
    with pytest.raises(SweepError, match="axis 'x' needs a non-empty list"):
        Grid("a", "m:f", {"x": []})
    with pytest.raises(SweepError, match="cannot be imported"):
        run_sweep(Grid("a", "qfp_app.nowhere:f", {"x": [1]}), tmp_path)
    run_sweep(Grid("same", "qfp_app.sweep_checks:slow_square", {"x": [1]}, seeds=1), tmp_path)
    with pytest.raises(SweepError, match="belongs to another sweep"):
        run_sweep(Grid("same", "qfp_app.sweep_checks:slow_square", {"x": [1, 2]}, seeds=1), tmp_path)


def test_scaling_script_runs_through_the_runner(tmp_path):
    script = load_script("minfind_scaling")
    assert script.main(["--quick", "--runs", "4", "--out", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "minfind_scaling.json").read_text())
    assert [r["N"] for r in data["rows"]] == [4, 16, 64, 256] and all(r["runs"] == 4 for r in data["rows"])
    assert len(_lines(tmp_path / "sweeps" / "minfind_scaling.jsonl")) == 16


def test_run_cells_in_process_gives_the_sweeps_rows_and_raises_at_once(tmp_path):
    from qfp_app.sweeps import run_cells

    grid = Grid("inproc", "qfp_app.sweep_checks:slow_square", {"x": [3, 1, 2]}, seeds=2)
    seen = []
    local = run_cells(grid, progress=lambda done, failed, left: seen.append((done, failed, left)))
    strip = lambda rows: [{k: v for k, v in r.items() if k != "pid"} for r in rows]  # noqa: E731
    assert strip(local) == strip(run_sweep(grid, tmp_path)) == strip(run_cells(grid, tmp_path))
    assert seen[-1] == (6, 0, 0) and not list(Path.cwd().glob("inproc.*"))
    with pytest.raises(TypeError):  # in process, a failing cell raises; it is not recorded for a rerun
        run_cells(Grid("bad", "qfp_app.sweep_checks:slow_square", {"x": ["two"]}, seeds=1))


def test_engine_arguments_and_their_executor_is_shut_down():
    import argparse

    from qfp_app.sweeps import add_engine_arguments, engine_from

    ap = argparse.ArgumentParser()
    add_engine_arguments(ap)
    with engine_from(ap.parse_args([])) as serial:
        assert serial is None
    with engine_from(ap.parse_args(["--engine", "process", "--workers", "1"])) as pool:
        assert pool.submit(abs, -3).result() == 3
    with pytest.raises(RuntimeError, match="shutdown"):
        pool.submit(abs, -1)
    with pytest.raises(SweepError, match="address is for engine 'ray'"):
        with engine_from(ap.parse_args(["--engine", "process", "--address", "auto"])):
            pass
