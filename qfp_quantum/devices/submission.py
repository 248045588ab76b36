"""Dry run, submit, status and fetch for ``ibm:<backend>`` and ``braket:<ARN | local:NAME>``.

``dry_run`` says what would be sent (circuits, shots, routed two-qubit gates, QPU time from the
modality profile, Braket's cited price); ``submit`` writes a job record first, then sends, and
needs ``confirm=True`` for anything but a local testing device; ``job_status`` and ``fetch`` take
the record (or its id or path) in this process or any later one.
"""

from __future__ import annotations

import hashlib
from dataclasses import asdict, dataclass
from importlib import metadata

from ..emit import emit
from ..ir import Circuit
from ..limits import check_shots
from ..modalities import estimate
from . import braket as braket_mod
from .braket import BraketDevice
from .errors import ConfirmationRequired, DeviceError, JobFailedError
from .ibm import IbmDevice
from .records import JobRecord, load

PROVIDERS = {"ibm": IbmDevice, "braket": BraketDevice}
_HANDLES: dict[str, object] = {}  # record id -> the vendor's job object, while this process holds it


def is_device_backend(backend: str) -> bool:
    return isinstance(backend, str) and backend.split(":", 1)[0] in PROVIDERS and ":" in backend


def resolve(backend):
    """``ibm:NAME`` or ``braket:ARN`` / ``braket:local:NAME`` -> a device object (IbmDevice / BraketDevice);
    a device object passes through."""
    if isinstance(backend, IbmDevice | BraketDevice):
        return backend
    if not is_device_backend(backend):
        raise DeviceError(f"device backend {backend!r} must be 'ibm:NAME' or 'braket:ARN' / 'braket:local:NAME'")
    provider, name = backend.split(":", 1)
    return PROVIDERS[provider].resolve(name.strip())


@dataclass(frozen=True)
class SubmissionPlan:
    """What a submission sends. ``qpu_time_s``: shots x the circuit's critical path on the modality
    profile (gate and readout time only: no reset, repetition delay or queue), None where no profile
    applies. ``cost_usd``: from the cited Braket price table; None where qfp has no price."""

    backend: str
    local: bool
    device_qubits: int
    circuits: int
    shots: int
    num_qubits: tuple[int, ...]
    two_qubit_gates: tuple[int, ...]
    qpu_time_s: float | None
    time_basis: str
    cost_usd: float | None
    cost_basis: str

    def as_dict(self) -> dict:
        return asdict(self)

    def __str__(self) -> str:
        t = "n/a" if self.qpu_time_s is None else f"{self.qpu_time_s:.3g} s"
        c = "n/a" if self.cost_usd is None else f"${self.cost_usd:,.2f}"
        where = "local testing device, nothing leaves this machine" if self.local else "REAL DEVICE"
        return "\n".join([
            f"dry run: {self.backend} ({where}; {self.device_qubits} qubits)",
            f"  circuits: {self.circuits} x {self.shots} shots",
            f"  qubits per circuit: {list(self.num_qubits)}",
            f"  routed two-qubit gates per circuit: {list(self.two_qubit_gates)}",
            f"  estimated QPU time: {t} ({self.time_basis})",
            f"  estimated cost: {c} ({self.cost_basis})"])


def _check(circuits) -> list[Circuit]:
    circuits = [circuits] if isinstance(circuits, Circuit) else list(circuits)
    if not circuits or not all(isinstance(c, Circuit) for c in circuits):
        raise DeviceError("submit takes a Circuit or a non-empty list of Circuits")
    for c in circuits:
        if not c.measured_clbits:
            raise DeviceError(f"circuit {c.name!r} measures nothing; build it with measure=True")
    return circuits


def _prepare(dev, circuits: list[Circuit], seed):
    for c in circuits:
        if c.num_qubits > dev.num_qubits:
            raise DeviceError(f"circuit {c.name!r} needs {c.num_qubits} qubits; {dev.name} has {dev.num_qubits}")
    reason = dev.offline_reason()
    if reason:
        raise DeviceError(f"{reason}; nothing was submitted")
    records, programs = dev.prepare(circuits, seed)
    for rec, c in zip(records, circuits):
        if rec.num_qubits > dev.num_qubits:
            raise DeviceError(f"circuit {c.name!r} lowered for {dev.name} needs {rec.num_qubits} qubits; the device "
                              f"has {dev.num_qubits}")
        rec.sha256 = hashlib.sha256(emit(c, "qasm3").encode()).hexdigest()
    return records, programs


def _plan(backend: str, dev, circuits, records, shots: int) -> SubmissionPlan:
    if dev.profile is None:
        qpu, basis = None, "no QPU: a simulator" if dev.local else "no modality profile for this device"
    else:
        qpu = shots * sum(estimate(c, dev.profile).critical_path_s for c in circuits)
        basis = f"modality profile {dev.profile!r}: shots x critical path, gates and readout only"
    n = len(circuits)
    if dev.local:
        cost, cbasis = 0.0, "local: free"
    elif dev.provider == "braket":
        p = braket_mod.price(dev.qpu_name)
        if p is None:
            cost, cbasis = None, f"no published price for {dev.qpu_name} in qfp's table ({braket_mod.PRICES.name})"
        else:
            cost = braket_mod.cost_usd(dev.qpu_name, n, shots)
            cbasis = (f"Braket {p['family']}: {n} tasks x (${p['per_task_usd']} + {shots} x ${p['per_shot_usd']}); "
                      f"{p['source']}")
    else:
        cost, cbasis = None, "IBM bills QPU time by plan; see your IBM Quantum account"
    return SubmissionPlan(backend, dev.local, dev.num_qubits, n, shots, tuple(c.num_qubits for c in records),
                          tuple(c.two_qubit_gates for c in records), qpu, basis, cost, cbasis)


def _name(dev) -> str:
    return f"{dev.provider}:{dev.name}"


def dry_run(circuits, backend, *, shots: int = 1024, seed: int | None = 0) -> SubmissionPlan:
    """What :func:`submit` would send (the device is resolved and the circuits routed; nothing is sent)."""
    circuits, shots = _check(circuits), check_shots(shots)
    dev = resolve(backend)
    records, _ = _prepare(dev, circuits, seed)
    return _plan(_name(dev), dev, circuits, records, shots)


def _versions() -> dict:
    out = {}
    for pkg in ("qfp", "qiskit", "qiskit-ibm-runtime", "qiskit-aer", "amazon-braket-sdk"):
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = None
    return out


def submit(circuits, backend, *, shots: int = 1024, seed: int | None = 0, confirm: bool = False,
           options: dict | None = None, jobs_dir=None) -> JobRecord:
    """Send ``circuits`` to ``backend``; returns the saved :class:`JobRecord` (its ``path`` on disk).

    A real device needs ``confirm=True`` (else ConfirmationRequired, whose message is the dry run).
    ``options`` go to the vendor (IBM: ``SamplerV2.options.update``). The record is written before
    sending (state SUBMITTING) and again with the job ids."""
    circuits, shots = _check(circuits), check_shots(shots)
    dev = resolve(backend)
    records, programs = _prepare(dev, circuits, seed)
    backend = _name(dev)
    plan = _plan(backend, dev, circuits, records, shots)
    if not dev.local and not confirm:
        raise ConfirmationRequired(f"{plan}\nnothing was sent: pass confirm=True (scripts: --yes) to submit")
    rec = JobRecord.new(backend, dev.provider, dev.name, dev.local, shots, seed, records, plan.as_dict(), options,
                        _versions(), jobs_dir).save()
    try:
        rec.job_ids, handle = dev.submit(programs, rec)
    except Exception as exc:
        rec.state, rec.error = "FAILED", f"submission failed: {type(exc).__name__}: {exc}"
        rec.save()
        raise JobFailedError(f"{backend}: {rec.error} (record {rec.path})") from exc
    rec.state = "QUEUED"
    _HANDLES[rec.id] = handle
    if dev.provider == "braket" and dev.local:  # finished inside run; Braket keeps no local tasks
        rec.counts, _ = dev.counts(rec, handle, None)
        rec.state = "DONE"
    return rec.save()


def job_status(ref, *, jobs_dir=None) -> str:
    """The job's state (records.STATES), asked of the vendor unless the record already says it ended."""
    rec = load(ref, jobs_dir)
    if rec.counts is not None or rec.state in ("FAILED", "CANCELLED"):
        return "DONE" if rec.counts is not None else rec.state
    rec.state = resolve(rec.backend).state(rec, _HANDLES.get(rec.id))
    rec.save()
    return rec.state


def fetch(ref, *, timeout_s: float | None = None, jobs_dir=None) -> list[dict[int, int]]:
    """Counts per circuit (as :func:`qfp_quantum.run` returns them), waiting up to ``timeout_s`` (None:
    until done); saved into the record, so a second fetch asks nobody. A failed job raises JobFailedError."""
    rec = load(ref, jobs_dir)
    if rec.counts is not None:
        return rec.counts
    if rec.state in ("FAILED", "CANCELLED") and rec.error:
        raise JobFailedError(f"job {rec.id} on {rec.backend} {rec.state.lower()}: {rec.error}")
    dev = resolve(rec.backend)  # a failure seen by job_status: the vendor gives the reason
    try:
        rec.counts, rec.reexecuted = dev.counts(rec, _HANDLES.get(rec.id), timeout_s)
    except JobFailedError as exc:
        rec.state, rec.error = "FAILED", str(exc)
        rec.save()
        raise
    rec.state = "DONE"
    rec.save()
    _HANDLES.pop(rec.id, None)
    return rec.counts


def run_on_device(circuit: Circuit, backend: str, *, shots: int, seed: int | None, confirm: bool = False,
                  jobs_dir=None) -> dict[int, int]:
    """Submit one circuit and wait for its counts: what ``run(c, backend="ibm:...")`` does."""
    return fetch(submit(circuit, backend, shots=shots, seed=seed, confirm=confirm, jobs_dir=jobs_dir))[0]
