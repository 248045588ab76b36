"""IBM Quantum through qiskit-ibm-runtime: ``ibm:<backend>``.

A ``fake_*`` name (``ibm:fake_quito``) is Runtime's local testing mode: the fake backend of
``qiskit_ibm_runtime.fake_provider`` with its calibration noise, run by ``SamplerV2(mode=backend)``
in this process. Any other name is a real backend from ``QiskitRuntimeService()`` (the saved account
or ``QISKIT_IBM_TOKEN`` / ``QISKIT_IBM_INSTANCE``). Both go through the same code: circuits are
transpiled with the backend's own target (``generate_preset_pass_manager``, seeded), sent as one
SamplerV2 job, and read back as ``{outcome: count}``.

Local testing mode keeps no job store: a local job whose process has ended is re-executed from the
record's QPY payload with the recorded seed, which gives the same counts.
"""

from __future__ import annotations

import base64
import difflib
import io
import warnings

from ..emit import emit
from ..extras import require
from ..ir import Circuit
from .errors import CredentialsError, DeviceError, JobFailedError
from .records import CircuitRecord, JobRecord

PROFILE = "superconducting"
#: IBM job states -> qfp's (records.STATES)
STATE = {"INITIALIZING": "QUEUED", "QUEUED": "QUEUED", "VALIDATING": "QUEUED", "RUNNING": "RUNNING",
         "DONE": "DONE", "ERROR": "FAILED", "CANCELLED": "CANCELLED"}
CREDENTIALS_HELP = ("save an IBM Quantum account once with QiskitRuntimeService.save_account(token=..., "
                    "instance=...) or set QISKIT_IBM_TOKEN and QISKIT_IBM_INSTANCE; without one, run locally on a "
                    "fake backend, e.g. 'ibm:fake_quito'")


def _sampler(backend):
    """SamplerV2 (the issue's and Runtime's documented local-mode primitive; deprecated in 0.50 for a
    client-side Sampler, so its warning is silenced here)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        from qiskit_ibm_runtime import SamplerV2

        return SamplerV2(mode=backend)


def _service():
    require("qiskit_ibm_runtime", "IBM Quantum devices")
    from qiskit_ibm_runtime import QiskitRuntimeService
    from qiskit_ibm_runtime.accounts.exceptions import AccountNotFoundError

    try:
        return QiskitRuntimeService()
    except AccountNotFoundError as exc:
        raise CredentialsError(f"no IBM Quantum credentials ({exc}): {CREDENTIALS_HELP}") from None


class IbmDevice:
    """A resolved IBM backend (``backend`` is the vendor's BackendV2 object)."""

    provider = "ibm"
    profile = PROFILE

    def __init__(self, name: str, backend, local: bool):
        self.name, self.backend, self.local = name, backend, local

    @classmethod
    def resolve(cls, name: str) -> IbmDevice:
        require("qiskit_ibm_runtime", "IBM Quantum devices")
        if name.startswith("fake_"):
            from ..noise.calibration import fake_backends

            found = fake_backends()
            if name not in found:
                near = difflib.get_close_matches(name, found, n=3) or sorted(found)[:4]
                raise DeviceError(f"unknown IBM fake backend {name!r}; did you mean {near}? ({len(found)} fake "
                                  "backends in qiskit_ibm_runtime.fake_provider)")
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)  # "properties not intended to be typical"
                return cls(name, found[name](), local=True)
        from qiskit.providers.exceptions import QiskitBackendNotFoundError

        service = _service()
        try:
            return cls(name, service.backend(name), local=False)
        except QiskitBackendNotFoundError:
            names = [b.name for b in service.backends()]
            raise DeviceError(f"IBM Quantum has no backend {name!r} for this account; it has {names}") from None

    @property
    def num_qubits(self) -> int:
        return int(self.backend.num_qubits)

    def offline_reason(self) -> str | None:
        st = self.backend.status()
        if not st.operational:
            return f"IBM backend {self.name} is not operational (status: {st.status_msg!r})"
        return None

    def prepare(self, circuits: list[Circuit], seed: int | None) -> tuple[list[CircuitRecord], list]:
        """Transpile each circuit with the backend's target; the records carry QPY payloads."""
        from qiskit import qpy
        from qiskit.transpiler import generate_preset_pass_manager

        pm = generate_preset_pass_manager(optimization_level=1, backend=self.backend, seed_transpiler=seed or 0)
        records, programs = [], []
        for c in circuits:
            qc = pm.run(emit(c, "qiskit"))
            buf = io.BytesIO()
            qpy.dump(qc, buf)
            two = sum(1 for inst in qc.data if len(inst.qubits) == 2 and inst.operation.name != "barrier")
            records.append(CircuitRecord(c.name, "", c.num_qubits, two, "qpy-base64",
                                         base64.b64encode(buf.getvalue()).decode()))
            programs.append(qc)
        return records, programs

    def _sampler(self, shots: int, seed: int | None, options: dict):
        sampler = _sampler(self.backend)
        sampler.options.default_shots = shots
        if self.local and seed is not None:
            sampler.options.simulator.seed_simulator = seed
        if options:
            sampler.options.update(**options)
        return sampler

    def submit(self, programs: list, record: JobRecord):
        job = self._sampler(record.shots, record.seed, record.options).run(programs)
        return [job.job_id()], job

    def _job(self, record: JobRecord, handle):
        if handle is not None:
            return handle
        if self.local:
            return None
        return _service().job(record.job_ids[0])

    def state(self, record: JobRecord, handle) -> str:
        job = self._job(record, handle)
        if job is None:  # a local job from a process that has ended: fetch re-executes it
            return "QUEUED"
        s = job.status()
        return STATE.get(getattr(s, "name", str(s)).upper(), "RUNNING")

    def counts(self, record: JobRecord, handle, timeout_s: float | None) -> tuple[list[dict[int, int]], bool]:
        """(counts per circuit, whether the job was re-executed locally)."""
        job = self._job(record, handle)
        rerun = job is None
        if rerun:
            from qiskit import qpy

            programs = [qpy.load(io.BytesIO(base64.b64decode(c.payload)))[0] for c in record.circuits]
            job = self.submit(programs, record)[1]
        try:
            result = job.result(timeout=timeout_s) if timeout_s is not None else job.result()
        except Exception as exc:  # the vendor's reason, whatever its class
            state = self.state(record, job)
            if state in ("FAILED", "CANCELLED"):
                raise JobFailedError(f"IBM job {record.job_ids[0]} on {self.name} {state.lower()}: {exc}") from None
            raise
        out = []
        for pub in result:
            regs = list(pub.data.keys())
            if len(regs) != 1:
                raise DeviceError(f"expected one classical register in the result, got {regs}")
            out.append({int(k): int(v) for k, v in getattr(pub.data, regs[0]).get_int_counts().items()})
        return out, rerun
