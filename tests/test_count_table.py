import csv
import json
import subprocess
import sys
from pathlib import Path

from qfp_app.count_table import VARIANTS, markdown


def test_compare_counts_quick(tmp_path):
    """The script's CSV, JSON and Markdown hold the same rows; the Markdown is markdown() of them."""
    root = Path(__file__).resolve().parents[1]
    run = subprocess.run([sys.executable, str(root / "scripts" / "compare_counts.py"), "--quick", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=300, cwd=root)
    assert run.returncode == 0, run.stderr
    rows = list(csv.DictReader(open(tmp_path / "t_counts.csv")))
    # 3 sizes x the oracle variants x (2 qfp strategies + 4 Qiskit levels)
    assert len(rows) == 3 * len(VARIANTS) * 6
    assert {(r["N"], r["framework"]) for r in rows} == {(n, f) for n in ("4", "8", "16") for f in (
        "qfp:logical-and", "qfp:clean-ancilla", "qiskit:O0", "qiskit:O1", "qiskit:O2", "qiskit:O3")}
    data = json.loads((tmp_path / "t_counts.json").read_text())
    assert [{k: str(v) for k, v in r.items()} for r in data] == [{k: v for k, v in r.items() if v != ""} for r in rows]
    assert (tmp_path / "t_counts.md").read_text() == markdown(data)
