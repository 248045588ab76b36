import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

from qfp_app.quito import findings, quito_markdown
from qfp_app.reproduce import run_routes
from qfp_graph import PAPER_ROUTES
from qfp_quantum import QuantumMinFinder, grover_round, minimum
from qfp_quantum.modalities import available_profiles

from .images import assert_drawn


def test_reproduce_paper_quick(tmp_path):
    root = Path(__file__).resolve().parents[1]
    res = subprocess.run([sys.executable, str(root / "scripts" / "reproduce_paper.py"), "--quick", "--out",
                          str(tmp_path)], capture_output=True, text=True, timeout=300, cwd=root)
    assert res.returncode == 0, res.stderr
    md = (tmp_path / "report.md").read_text()
    assert_drawn(tmp_path / "route_times.png", size=(495, 990), min_colors=50, min_ink=0.05)
    table1 = [line for line in md.splitlines() if re.search(r"\| [A-Z]{4}-[A-Z]{4} \|", line)]
    assert len(table1) == 9
    assert len([line for line in md.splitlines() if "formula's value for" in line]) == 4  # the marked rows
    t3 = [line for line in md.splitlines() if line.startswith("| Short Domestic") or line.startswith("| International")]
    assert len(t3) == 2 * len(available_profiles()) and all(line.count("/") >= 4 for line in t3)  # qfp / paper
    assert not any("n/a" in line for line in t3)  # every bundled modality has the paper's column beside it
    times = [line for line in md.splitlines() if line.startswith("| ") and " ms | " in line and "Category" not in line]
    assert len(times) == 3  # quick mode: one route per category
    # Figure 6: the report's table and findings are what quito.json's rows say
    rows = json.loads((tmp_path / "quito.json").read_text())["rows"]
    assert quito_markdown(rows) in md and all(f"- {line}" in md for line in findings(rows))
    assert_drawn(tmp_path / "quito.png", min_colors=20, min_ink=0.03)
    by = {(r["iterations"], r["setup"]): r for r in rows}
    for k in (1, 2):
        exact = [by[(k, "noisy")][f"exact_{s}"] for s in ("qiskit", "cirq", "braket")]
        assert max(exact) - min(exact) < 1e-9  # the three SDKs agree
        aer = by[(k, "aer-from-backend")]  # Aer's own device model, sampled: qfp's exact value lies in its interval
        assert aer["ci_low"] <= exact[0] <= aer["ci_high"]


def test_recorded_rounds_are_the_rounds_run():
    v = np.random.default_rng(3).normal(size=20)
    rec: list = []
    res = minimum(v, seed=1, record=rec)
    assert len(rec) == res.circuits and sum(k for _, k, _ in rec) == res.oracle_calls
    thresholds = [v[i] for i in res.history]
    for n, _k, marked in rec:  # each marked set is exactly the values below one of the guesses
        assert n == 20
        assert any(set(marked) == set(np.flatnonzero(v < t).tolist()) for t in thresholds)
    finder = QuantumMinFinder(seed=0, record=True)
    finder.find_min(v)
    assert len(finder.rounds) > 0
    n, k, marked = finder.rounds[0]
    c = grover_round(np.where(np.isin(np.arange(n), marked), 0.0, 1.0), 0.5, k)
    assert c.meta["marked"] == len(marked)


def test_gate_totals_scale_with_rounds():
    from qfp_graph import PAPER_ROUTES

    run = run_routes([PAPER_ROUTES[0]])[0]
    assert run.exact and run.rounds > 0 and run.gate_counts["H"] > 0
    assert 0 < run.critical_path_s["superconducting"] <= run.serial_s["superconducting"]
    assert run.serial_s["superconducting"] < run.serial_s["neutral_atom"] < run.serial_s["trapped_ion"]


def test_routes_through_the_sweep_runner_match_in_process_and_resume(tmp_path):
    from dataclasses import asdict

    swept = run_routes([PAPER_ROUTES[0]], out_dir=tmp_path)
    local = run_routes([PAPER_ROUTES[0]])
    strip = lambda r: {k: v for k, v in asdict(r).items() if k != "classical_s"}  # noqa: E731 (a timing)
    assert [strip(r) for r in swept] == [strip(r) for r in local]
    again = run_routes([PAPER_ROUTES[0]], out_dir=tmp_path)  # resumed: the stored cell, not a new timing
    assert again == swept and len((tmp_path / "paper_routes.jsonl").read_text().splitlines()) == 1
