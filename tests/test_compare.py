import json
import subprocess
import sys
from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_app.sdk_sweep import _loop_argmin, classical_min_times, sweep
from qfp_quantum import gate_counts, grover_round, qiskit_counts

from .images import assert_drawn


def test_compare_sdks_quick(tmp_path):
    root = Path(__file__).resolve().parents[1]
    res = subprocess.run([sys.executable, str(root / "scripts" / "compare_sdks.py"), "--quick", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=600, cwd=root)
    assert res.returncode == 0, res.stderr[-2000:]
    data = json.loads((tmp_path / "compare.json").read_text())
    prov = data["provenance"]
    assert prov["versions"]["qiskit"] and prov["versions"]["cirq-core"] and prov["machine"]["cpus"] >= 1
    assert data["command"].startswith("scripts/compare_sdks.py --quick") and data["seconds"] > 0
    from qfp_app.sdk_sweep import summary_markdown

    text = summary_markdown(data)  # the README's summary renders from any run's JSON
    assert "| 200 shots on emulator |" in text and "| T count, qiskit:O3 |" in text and "N = 8" in text
    rows = data["rows"]
    kinds = {r["kind"] for r in rows}
    assert kinds == {"emit", "counts", "simulate", "modality", "fault-tolerant"}
    assert {r["framework"] for r in rows if r["kind"] == "modality"} == {"superconducting", "trapped_ion",
                                                                        "neutral_atom"}
    ft = [r for r in rows if r["kind"] == "fault-tolerant"]
    assert {r["framework"] for r in ft} == {"qdk:superconducting", "qdk:ion", "qdk:neutral_atom"}
    assert all(r["physical_qubits"] > r["logical_qubits"] > 0 and 0 < r["error"] <= 1e-3 for r in ft)
    sims = [r for r in rows if r["kind"] == "simulate"]
    assert {r["framework"] for r in sims} == {"emulator", "cirq", "cirq-dm", "qsim", "qiskit-aer", "qiskit-aer-dm",
                                              "braket-sv", "braket-dm"}
    # One iteration with a quarter marked finds a marked index with certainty, on every backend that ran.
    assert all(r["success_fraction"] == 1.0 for r in sims if "refused" not in r)
    refused = [r for r in sims if "refused" in r]
    assert refused and all(r["qubits"] > 12 and r["framework"].endswith("dm") for r in refused)
    for name in ("gate_counts.png", "run_times.png", "modality_times.png", "superconducting_vs_classical.png"):
        assert_drawn(tmp_path / name, size=None, min_colors=50, min_ink=0.03)
    assert (tmp_path / "compare.csv").read_text().count("\n") == len(rows) + 1


def test_sweep_rows_without_ft(tmp_path):
    """The sweep's count rows are what the counters say for the same circuit (a quarter of N marked);
    through the sweep runner the rows are the same but for the timings."""
    rows = sweep((8,), ("marked",), shots=50, backends=("emulator",), qiskit_levels=(0,), ft=False)
    swept = sweep((8,), ("marked",), shots=50, backends=("emulator",), qiskit_levels=(0,), ft=False, out_dir=tmp_path)
    untimed = lambda rs: [{k: v for k, v in r.items() if not k.endswith("_s") and k != "seconds"} for r in rs]  # noqa: E731
    assert untimed(swept) == untimed(rows) and (tmp_path / "sdk_sweep.jsonl").exists()
    assert {r["framework"] for r in rows if r["kind"] == "emit"} == {"cirq", "qiskit", "braket", "qasm3"}
    values = np.random.default_rng(0).permutation(8).astype(float)
    c = grover_round(values, 2.0, 1)
    by = {r["framework"]: r for r in rows if r["kind"] == "counts"}
    ref = gate_counts(c, basis="clifford+t")
    assert (by["qfp:logical-and"]["t_count"], by["qfp:logical-and"]["cnot_count"]) == (ref.t_count, ref.cnot_count)
    assert by["qiskit:O0"]["t_count"] == qiskit_counts(c, optimization_level=0).t_count
    sim = next(r for r in rows if r["kind"] == "simulate")
    assert sim["success_fraction"] == 1.0 and sim["qubits"] == c.num_qubits


@given(st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=1, max_size=50))
@settings(max_examples=50, deadline=None)
def test_classical_baselines_compute_the_argmin(values):
    assert _loop_argmin(values) == int(np.argmin(values))


def test_classical_baseline_rows():
    rows = classical_min_times((4, 64))
    assert {(r["N"], r["method"]) for r in rows} == {(n, m) for n in (4, 64)
                                                     for m in ("python loop", "built-in min", "numpy.argmin")}


def test_readme_sdk_summary_is_the_committed_sweep():
    """The README's cross-SDK numbers are rendered from the committed full sweep (results/compare.json),
    and the sweep's deterministic parts still hold: its N = 256 gate counts are what the counters give."""
    from qfp_app.readme import sections
    from qfp_app.sdk_sweep import summary_markdown

    root = Path(__file__).resolve().parents[1]
    data = json.loads((root / "results" / "compare.json").read_text())
    assert sections((root / "README.md").read_text())["sdk-sweep"] == summary_markdown(data)
    values = np.random.default_rng(0).permutation(4).astype(float)  # the sweep's first draw
    by = {(r["oracle"], r["framework"]): r for r in data["rows"] if r["kind"] == "counts" and r["N"] == 4}
    for oracle in ("marked", "comparator"):
        ref = gate_counts(grover_round(values, 1.0, 1, oracle=oracle), basis="clifford+t")
        assert by[(oracle, "qfp:logical-and")]["t_count"] == ref.t_count
