"""device="GPU" on the simulators that have a GPU build, and scripts/gpu_check.py on the CPU path
(and on the GPU path too where a GPU build sees one)."""

import csv
from pathlib import Path

import numpy as np
import pytest

from qfp_quantum import grover_round, run
from qfp_quantum.backends import BACKENDS, GPU_BACKENDS, check_device, gpu_available

from .scripts import load_script

ROOT = Path(__file__).resolve().parents[1]
C = grover_round(np.r_[1.0, 0.0, 1.0, 1.0], 0.5, 1)


@pytest.mark.parametrize("backend", sorted(GPU_BACKENDS))
def test_gpu_runs_where_present_and_says_so_where_not(backend):
    if gpu_available(backend):
        gpu = run(C, backend=backend, shots=200, seed=0, device="GPU")
        assert gpu == {1: 200}  # N = 4, one marked, one iteration: certain
    else:
        with pytest.raises(ValueError, match=f"no GPU present for '{backend}'.*device='CPU'"):
            run(C, backend=backend, shots=10, device="GPU")
    assert run(C, backend=backend, shots=200, seed=0, device="CPU") == {1: 200}


@pytest.mark.parametrize("backend", sorted(set(BACKENDS) - set(GPU_BACKENDS)))
def test_backends_without_a_gpu_build_refuse_gpu(backend):
    with pytest.raises(ValueError, match=f"backend '{backend}' has no GPU build; GPU-capable backends"):
        run(C, backend=backend, shots=10, device="GPU")


def test_device_must_be_cpu_or_gpu():
    with pytest.raises(ValueError, match=r"device 'TPU'; allowed: \('CPU', 'GPU'\)"):
        check_device("qiskit-aer", "TPU")


def test_gpu_check_script_quick(tmp_path, capsys):
    script = load_script("gpu_check")
    assert script.main(["--quick", "--out", str(tmp_path)]) == 0
    rows = list(csv.DictReader(open(tmp_path / "gpu_check.csv")))
    from qfp_app.gpu_check import METHODS, devices_for

    expect = {(b, d, n) for b in METHODS for d in devices_for(b) for n in ("4", "16")}
    assert {(r["backend"], r["device"], r["n_values"]) for r in rows} == expect
    for r in rows:
        assert float(r["seconds_median"]) > 0
        p, ideal = float(r["p_marked"]), float(r["p_marked_ideal"])
        assert abs(p - ideal) < 5 * np.sqrt(ideal * (1 - ideal) / 1024) + 1e-9, r
    assert (tmp_path / "gpu_check.png").stat().st_size > 0
