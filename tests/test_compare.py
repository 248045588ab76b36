import json
import subprocess
import sys
from pathlib import Path

from qfp_quantum.compare import classical_min_times, sweep


def test_compare_sdks_quick(tmp_path):
    root = Path(__file__).resolve().parents[1]
    res = subprocess.run([sys.executable, str(root / "scripts" / "compare_sdks.py"), "--quick", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=600, cwd=root)
    assert res.returncode == 0, res.stderr[-2000:]
    data = json.loads((tmp_path / "compare.json").read_text())
    assert data["versions"]["qiskit"] and data["versions"]["cirq-core"] and data["machine"]["cpus"] >= 1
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
        assert (tmp_path / name).read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "compare.csv").read_text().count("\n") == len(rows) + 1


def test_sweep_rows_without_ft():
    rows = sweep((4,), ("marked",), shots=50, backends=("emulator",), qiskit_levels=(0,), ft=False)
    assert {r["framework"] for r in rows if r["kind"] == "emit"} == {"cirq", "qiskit", "braket", "qasm3"}
    assert all(r["seconds"] > 0 for r in rows if r["kind"] == "emit")


def test_classical_baseline_rows():
    rows = classical_min_times((4, 64))
    assert {r["method"] for r in rows} == {"python loop", "built-in min", "numpy.argmin"}
    assert all(r["seconds"] > 0 for r in rows)
