"""Device submission through the vendors' own clients, offline: IBM Runtime's local testing mode
(SamplerV2(mode=<fake backend>)) and Braket's LocalSimulator stand in for the devices, and every call
goes through the same submit / record / status / fetch code a real device uses. A guard makes any
network connection in these tests an error."""

import base64
import hashlib
import io
import json
import os
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from qfp_quantum import devices as dv
from qfp_quantum import emit, grover_round, run
from qfp_quantum.backends import success_probability
from qfp_quantum.devices.ibm import IbmDevice
from qfp_quantum.ir import CircuitBuilder
from qfp_quantum.modalities import estimate

from .scripts import load_script

pytest.importorskip("qiskit_ibm_runtime")
ROOT = Path(__file__).resolve().parents[1]
BOGUS_NOISE = {"simulator": {"noise_model": {"errors": [{"type": "qerror", "operations": ["x"], "instructions": [
    [{"name": "bogus", "qubits": [0]}]], "probabilities": [1.0]}]}}}


def _offline_env(tmp_path) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("QISKIT_IBM", "AWS_"))}
    env.update(HOME=str(tmp_path / "home"), QFP_JOBS_DIR=str(tmp_path / "jobs"), AWS_EC2_METADATA_DISABLED="true",
               AWS_SHARED_CREDENTIALS_FILE=str(tmp_path / "none"), AWS_CONFIG_FILE=str(tmp_path / "none"))
    return env


@pytest.fixture(autouse=True)
def offline(tmp_path, monkeypatch):
    """No account, no AWS credentials, records in tmp, and any non-local connection raises."""
    (tmp_path / "home").mkdir()
    for k in [k for k in os.environ if k.startswith(("QISKIT_IBM", "AWS_"))]:
        monkeypatch.delenv(k)
    for k, v in _offline_env(tmp_path).items():
        monkeypatch.setenv(k, v)
    real = socket.socket.connect

    def guarded(sock, address):
        if sock.family == socket.AF_UNIX or (isinstance(address, tuple) and address[0] in ("127.0.0.1", "::1",
                                                                                        "localhost")):
            return real(sock, address)
        raise AssertionError(f"network call in a test: {address}")

    monkeypatch.setattr(socket.socket, "connect", guarded)
    yield tmp_path / "jobs"


def quito(iterations=(1, 2, 3), marked=6):
    values = np.ones(16)
    values[marked] = 0.0
    return [grover_round(values, 0.5, k) for k in iterations]


def _qpy(payload: str):
    from qiskit import qpy

    return qpy.load(io.BytesIO(base64.b64decode(payload)))[0]


def test_ibm_local_submit_record_status_fetch(offline):
    circuits = quito()
    rec = dv.submit(circuits, "ibm:fake_quito", shots=2000, seed=3)
    saved = json.loads(Path(rec.path).read_text())
    assert Path(rec.path).parent == offline and saved["job_ids"] == rec.job_ids and len(rec.job_ids) == 1
    assert saved["backend"] == "ibm:fake_quito" and saved["local"] and saved["shots"] == 2000
    for c, cr in zip(circuits, rec.circuits):
        assert cr.sha256 == hashlib.sha256(emit(c, "qasm3").encode()).hexdigest()
        sent = _qpy(cr.payload)  # the payload is the transpiled circuit: only the backend's gates
        assert set(sent.count_ops()) <= set(dv.resolve("ibm:fake_quito").backend.target.operation_names)
        assert cr.two_qubit_gates == sum(1 for i in sent.data if len(i.qubits) == 2)
    assert dv.job_status(rec.id) in ("QUEUED", "RUNNING", "DONE")
    counts = dv.fetch(rec.id)
    assert [sum(c.values()) for c in counts] == [2000] * 3 and all(0 <= k < 16 for c in counts for k in c)
    again = dv.load(rec.id)
    assert again.state == "DONE" and again.counts == counts and dv.job_status(rec.id) == "DONE"


def test_ibm_local_counts_match_an_independent_aer_run_of_the_sent_circuits():
    """P(marked) from SamplerV2's local mode equals AerSimulator.from_backend on the record's own QPY
    circuits, within sampling error (4000 shots each): the counts' bit order and the circuits are right."""
    from qfp_app.quito_device import aer_check, rows

    rec = dv.submit(quito(), "ibm:fake_quito", shots=4000, seed=0)
    table = rows(rec, dv.fetch(rec))
    for r, p_aer in zip(table, aer_check(dv.load(rec.path))):
        p = r["p_marked"]
        assert abs(p - p_aer) < 5 * np.sqrt(2 * p_aer * (1 - p_aer) / 4000) + 1e-3, (r, p_aer)
    ideal = [success_probability(4, 1, k) for k in (1, 2, 3)]
    assert all(r["p_marked"] < i - 0.2 for r, i in zip(table, ideal))  # Quito's noise is visible


def test_a_job_resumes_after_the_submitting_process_is_killed(offline, tmp_path):
    """A process submits and dies (SIGKILL, no clean-up); a new process fetches from the record. Local
    mode keeps no job store, so the record's QPY is re-executed with its seed: the same counts a
    process that stayed alive gets."""
    code = ("import os, signal; from qfp_app.quito_device import submit_quito; r = submit_quito(shots=500, seed=5); "
            "print(r.id, flush=True); os.kill(os.getpid(), signal.SIGKILL)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=_offline_env(tmp_path),
                         timeout=300)
    assert out.returncode == -9, out.stderr
    rid = out.stdout.split()[0]
    assert dv.load(rid).state == "QUEUED"
    cli = subprocess.run([sys.executable, "-m", "qfp_app.cli", "jobs", "fetch", rid], capture_output=True, text=True,
                         env=_offline_env(tmp_path), timeout=300)
    assert cli.returncode == 0, cli.stderr
    resumed = [{int(k): v for k, v in c.items()} for c in json.loads(cli.stdout)]
    assert dv.load(rid).reexecuted and dv.fetch(rid) == resumed  # the second fetch reads the record
    alive = dv.submit(quito(), "ibm:fake_quito", shots=500, seed=5)
    assert dv.fetch(alive) == resumed


def test_run_goes_through_device_submission(offline):
    c = quito((2,))[0]
    counts = run(c, backend="braket:local:braket_sv", shots=3000)
    p = success_probability(4, 1, 2)
    assert sum(counts.values()) == 3000 and abs(counts.get(6, 0) / 3000 - p) < 5 * np.sqrt(p * (1 - p) / 3000)
    noisy = run(c, backend="ibm:fake_quito", shots=1000, seed=0)
    assert sum(noisy.values()) == 1000
    assert len(dv.list_records()) == 2 and {r.state for r in dv.list_records()} == {"DONE"}
    with pytest.raises(ValueError, match="brings its own noise"):
        run(c, backend="ibm:fake_quito", device="GPU")


def _basis_circuit(n: int, ones: list[int], perm: list[int]):
    """X on ``ones``, then qubit q measured into clbit perm[q]: the outcome is known exactly."""
    b = CircuitBuilder("basis")
    b.add_register("q", n)
    b.add_clbits(n)
    for q in ones:
        b.op("X", q)
    for q in range(n):
        b.op("MEAS_Z", q, clbit=perm[q])
    return b.build(), sum(1 << perm[q] for q in ones)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.integers(1, 4).flatmap(lambda n: st.tuples(st.just(n), st.lists(st.integers(0, n - 1), unique=True),
                                                       st.permutations(range(n)))))
def test_counts_read_clbits_in_order_on_both_vendors(offline, case):
    """Whatever qubit feeds whatever clbit, the outcome integer has clbit k at bit k: exact on Braket's
    local simulator, the most frequent outcome under Quito's noise on IBM's local mode."""
    n, ones, perm = case
    c, expected = _basis_circuit(n, ones, list(perm))
    assert run(c, backend="braket:local:braket_sv", shots=50) == {expected: 50}
    ibm = run(c, backend="ibm:fake_quito", shots=200, seed=1)
    assert max(ibm, key=ibm.get) == expected


def test_braket_local_record_holds_counts_at_submission(offline):
    rec = dv.submit(quito((1,)), "braket:local:braket_dm", shots=400)
    assert rec.state == "DONE" and rec.job_ids and rec.circuits[0].payload_format == "openqasm3"
    assert "OPENQASM 3" in rec.circuits[0].payload and rec.circuits[0].measure_map
    assert dv.fetch(rec.id) == rec.counts and sum(rec.counts[0].values()) == 400


def test_dry_run_reports_circuits_shots_gates_time_and_cost():
    circuits = quito()
    plan = dv.dry_run(circuits, "ibm:fake_quito", shots=4000)
    assert (plan.circuits, plan.shots, plan.device_qubits, plan.local) == (3, 4000, 5, True)
    assert plan.num_qubits == (4, 4, 4) and plan.two_qubit_gates[0] < plan.two_qubit_gates[1] < plan.two_qubit_gates[2]
    assert plan.qpu_time_s == pytest.approx(4000 * sum(estimate(c, "superconducting").critical_path_s
                                                       for c in circuits))
    assert plan.cost_usd == 0.0 and "dry run: ibm:fake_quito" in str(plan) and "4000 shots" in str(plan)
    braket = dv.dry_run(circuits, "braket:local:braket_sv", shots=100)
    assert braket.qpu_time_s is None and braket.two_qubit_gates[0] > 0
    assert not dv.list_records()  # a dry run writes nothing


def test_braket_price_table_and_cost():
    table = dv.price_table()
    assert table["source"].startswith("https://aws.amazon.com/braket/pricing") and table["date"]
    forte = dv.price("Forte-1")
    assert forte["family"] == "Forte" and dv.cost_usd("Forte-1", 3, 4000) == pytest.approx(3 * (0.30 + 4000 * 0.08))
    assert dv.price("Ankaa-3")["per_shot_usd"] < dv.price("Aria-1")["per_shot_usd"]
    assert dv.price("SV1") is None and dv.cost_usd("SV1", 1, 10) is None


def test_real_devices_need_confirmation(offline):
    """A device that is not a local testing mode is only sent to with confirm=True; without it the error
    is the dry run and nothing is written. (The device here is Quito's fake backend declared
    non-local, so that the confirmed path runs offline too.)"""
    from qiskit_ibm_runtime.fake_provider import FakeQuitoV2

    real = IbmDevice("fake_quito", FakeQuitoV2(), local=False)
    with pytest.raises(dv.ConfirmationRequired, match=r"(?s)REAL DEVICE.*3 x 100 shots.*confirm=True"):
        dv.submit(quito(), real, shots=100)
    assert not dv.list_records()
    rec = dv.submit(quito(), real, shots=100, confirm=True)
    assert not rec.local and dv.load(rec.id).job_ids == rec.job_ids


def test_no_credentials_give_clear_errors():
    with pytest.raises(dv.CredentialsError, match="save_account.*QISKIT_IBM_TOKEN.*ibm:fake_quito"):
        dv.dry_run(quito(), "ibm:ibm_brisbane")
    with pytest.raises(dv.CredentialsError, match="AWS credentials.*braket:local:braket_sv"):
        dv.submit(quito(), "braket:arn:aws:braket:us-east-1::device/qpu/ionq/Forte-1", shots=10, confirm=True)
    assert not dv.list_records()


@pytest.mark.parametrize("backend, message", [
    ("ibm:fake_quitto", r"unknown IBM fake backend 'fake_quitto'; did you mean \['fake_quito'"),
    ("braket:local:braket_xx", r"unknown Braket local simulator 'braket_xx'; allowed: \['braket_sv', 'braket_dm'\]"),
    ("braket:arn:aws:braket:::nope", "is not a Braket device ARN"),
    ("braket:arn:aws:braket:us-east-1::device/qpu/quera/Aquila", "analog Hamiltonian simulation"),
    ("ionq:forte", "must be 'ibm:NAME' or 'braket:ARN'"),
])
def test_unknown_devices(backend, message):
    with pytest.raises(dv.DeviceError, match=message):
        dv.resolve(backend)


def test_unknown_backend_string_in_run_names_device_forms():
    with pytest.raises(ValueError, match="'ibm:NAME', 'braket:ARN'"):
        run(quito((1,))[0], backend="ionq:forte")


def test_offline_devices_refuse_before_sending(monkeypatch):
    from braket.devices import LocalSimulator
    from qiskit_ibm_runtime.fake_provider import FakeQuitoV2
    from qiskit_ibm_runtime.models import BackendStatus

    down = BackendStatus(backend_name="fake_quito", backend_version="1.1", operational=False, pending_jobs=0,
                         status_msg="maintenance")
    monkeypatch.setattr(FakeQuitoV2, "status", lambda self: down)
    with pytest.raises(dv.DeviceError, match="fake_quito is not operational.*maintenance.*nothing was submitted"):
        dv.submit(quito(), "ibm:fake_quito", shots=10)
    monkeypatch.setattr(LocalSimulator, "status", property(lambda self: "OFFLINE"))
    with pytest.raises(dv.DeviceError, match="local:braket_sv is OFFLINE"):
        dv.submit(quito(), "braket:local:braket_sv", shots=10)
    assert not dv.list_records()


def test_a_failed_job_is_recorded_with_its_reason():
    """A job the vendor's runtime fails (here: Aer given a noise model it cannot build) is FAILED in its
    record with the vendor's reason; later fetches raise the same without asking again."""
    rec = dv.submit(quito((1,)), "ibm:fake_quito", shots=10, options=BOGUS_NOISE)
    with pytest.raises(dv.JobFailedError, match=f"IBM job {rec.job_ids[0]} on fake_quito failed"):
        dv.fetch(rec.id)
    saved = dv.load(rec.id)
    assert saved.state == "FAILED" and "failed" in saved.error and saved.counts is None
    assert dv.job_status(rec.id) == "FAILED"
    with pytest.raises(dv.JobFailedError, match="failed"):
        dv.fetch(rec.id)


def test_circuits_too_wide_for_the_device():
    wide = grover_round(np.r_[np.ones(63), 0.0], 0.5, 1)
    with pytest.raises(dv.DeviceError, match="needs 6 qubits; fake_quito has 5"):
        dv.submit(wide, "ibm:fake_quito", shots=10)
    big = grover_round(np.r_[np.ones(2**12 - 1), 0.0], 0.5, 1)
    with pytest.raises(dv.DeviceError, match="lowered for local:braket_dm needs 21 qubits; the device has 13"):
        dv.dry_run(big, "braket:local:braket_dm")


def test_bad_input_and_records(offline):
    with pytest.raises(dv.DeviceError, match="non-empty list of Circuits"):
        dv.submit([], "ibm:fake_quito")
    b = CircuitBuilder("nomeas")
    b.add_register("q", 1)
    b.op("X", 0)
    with pytest.raises(dv.DeviceError, match="measures nothing"):
        dv.submit(b.build(), "ibm:fake_quito")
    with pytest.raises(ValueError, match="shots"):
        dv.submit(quito((1,)), "ibm:fake_quito", shots=0)
    with pytest.raises(dv.JobRecordError, match="no job record 'nope'"):
        dv.fetch("nope")
    offline.mkdir(parents=True, exist_ok=True)
    (offline / "broken.json").write_text("{not json")
    with pytest.raises(dv.JobRecordError, match="is not a qfp job record"):
        dv.load("broken")
    (offline / "future.json").write_text(json.dumps({"schema": 99}))
    with pytest.raises(dv.JobRecordError, match="schema 99"):
        dv.load("future")


def test_cli_lists_status_and_errors(offline, capsys):
    from qfp_app.cli import main

    rec = dv.submit(quito((1,)), "braket:local:braket_sv", shots=20)
    assert main(["jobs", "list"]) == 0 and rec.id in capsys.readouterr().out
    assert main(["jobs", "status", rec.id]) == 0 and capsys.readouterr().out.strip() == "DONE"
    assert main(["jobs", "fetch", rec.id]) == 0
    assert json.loads(capsys.readouterr().out) == [{str(k): v for k, v in sorted(rec.counts[0].items())}]
    assert main(["jobs", "fetch", "missing"]) == 2 and "no job record 'missing'" in capsys.readouterr().err


def test_quito_script_dry_run_and_confirmation(offline, tmp_path, capsys):
    script = load_script("quito_on_device")
    assert script.main(["--dry-run"]) == 0 and "dry run: ibm:fake_quito" in capsys.readouterr().out
    assert not dv.list_records()
    assert script.main(["--shots", "300", "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    assert "3 iteration(s): P(marked)" in out and (tmp_path / "out" / "quito_device.csv").exists()
    assert script.main(["--backend", "ibm:ibm_brisbane", "--yes"]) == 2
    assert "no IBM Quantum credentials" in capsys.readouterr().err


def test_braket_cost_table_in_readme_is_the_code():
    from qfp_app.readme import SECTIONS, sections

    copy = sections((ROOT / "README.md").read_text())
    assert copy["braket-cost"] == SECTIONS["braket-cost"]()
