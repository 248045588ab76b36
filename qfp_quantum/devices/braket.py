"""Amazon Braket: ``braket:<device ARN>`` through ``braket.aws.AwsDevice``, and
``braket:local:<name>`` (``braket_sv``, ``braket_dm``) through Braket's ``LocalSimulator``, by the
same code. Circuits are lowered by qfp to Clifford+T (clean-ancilla Toffoli ladders: gates every
gate-based Braket QPU accepts; the device's compiler maps them to its natives and topology), sent as
one task per circuit, and read back as ``{outcome: count}``.

A local task finishes inside ``run``, and Braket keeps no store of local tasks, so a local job's
counts are written into its record at submission.
"""

from __future__ import annotations

import re
import tomllib
import warnings
from pathlib import Path

from ..emit import emit
from ..extras import require
from ..gates import GATES
from ..ir import Circuit
from ..noise.routing import lower_for_noise
from .errors import CredentialsError, DeviceError, JobFailedError
from .records import CircuitRecord, JobRecord

ARN = re.compile(r"^arn:aws:braket:([a-z0-9-]*)::device/(qpu|quantum-simulator)/([^/]+)/([^/]+)$")
LOCAL = ("braket_sv", "braket_dm")
#: provider in the ARN -> modality profile for QPU time estimates
PROFILE_OF = {"ionq": "trapped_ion", "iqm": "superconducting", "rigetti": "superconducting"}
ANALOG = {"quera"}  # analog Hamiltonian simulation: no gate circuits
STATE = {"CREATED": "QUEUED", "QUEUED": "QUEUED", "RUNNING": "RUNNING", "COMPLETED": "DONE", "FAILED": "FAILED",
         "CANCELLING": "CANCELLED", "CANCELLED": "CANCELLED"}
PRICES = Path(__file__).with_name("braket_prices.toml")
CREDENTIALS_HELP = ("configure AWS credentials for Braket (aws configure, AWS_PROFILE, or AWS_ACCESS_KEY_ID and "
                    "AWS_SECRET_ACCESS_KEY); without them, run locally on 'braket:local:braket_sv' or "
                    "'braket:local:braket_dm'")


def price_table() -> dict:
    """The cited on-demand price table: {"source", "date", "families": {family: {...}}}."""
    return tomllib.loads(PRICES.read_text())


def price(device_name: str) -> dict | None:
    """{per_task_usd, per_shot_usd, family, source, date} for a QPU name (``Forte-1``, ``Ankaa-3``), or None."""
    table = price_table()
    for family, entry in table["families"].items():
        if device_name.lower().startswith(family.lower()):
            return {**entry, "family": family, "source": table["source"], "date": table["date"]}
    return None


def cost_usd(device_name: str, tasks: int, shots: int) -> float | None:
    """On-demand cost (USD) of ``tasks`` tasks of ``shots`` shots each on a QPU, from the cited table."""
    p = price(device_name)
    return None if p is None else tasks * (p["per_task_usd"] + shots * p["per_shot_usd"])


def parse(name: str) -> tuple[str, str, str | None]:
    """``local:braket_sv`` or an ARN -> (kind "local" | "qpu" | "quantum-simulator", device name, provider)."""
    if name.startswith("local:"):
        local = name.removeprefix("local:")
        if local not in LOCAL:
            raise DeviceError(f"unknown Braket local simulator {local!r}; allowed: {list(LOCAL)}")
        return "local", local, None
    m = ARN.match(name)
    if not m:
        raise DeviceError(f"{name!r} is not a Braket device ARN (arn:aws:braket:REGION::device/qpu/PROVIDER/NAME) "
                          f"nor local:NAME with NAME in {list(LOCAL)}")
    _, kind, provider, device = m.groups()
    if provider in ANALOG:
        raise DeviceError(f"{provider} {device} runs analog Hamiltonian simulation, not gate circuits; choose a "
                          f"gate-based QPU ({sorted(PROFILE_OF)})")
    return kind, device, provider


def _aws_device(arn: str):
    require("braket.aws", "Amazon Braket devices")
    import boto3
    from botocore.exceptions import ClientError, NoCredentialsError

    if boto3.Session().get_credentials() is None:
        raise CredentialsError(f"no AWS credentials found for Braket: {CREDENTIALS_HELP}")
    from braket.aws import AwsDevice

    try:
        return AwsDevice(arn)
    except NoCredentialsError:
        raise CredentialsError(f"no AWS credentials found for Braket: {CREDENTIALS_HELP}") from None
    except ClientError as exc:
        raise DeviceError(f"Braket has no device {arn!r} for this account: {exc}") from None


class BraketDevice:
    """A resolved Braket device (``device`` is the vendor's AwsDevice or LocalSimulator)."""

    provider = "braket"

    def __init__(self, name: str, device, local: bool, profile: str | None, qpu_name: str):
        self.name, self.device, self.local, self.profile, self.qpu_name = name, device, local, profile, qpu_name

    @classmethod
    def resolve(cls, name: str) -> BraketDevice:
        kind, device, provider = parse(name)
        if kind == "local":
            require("braket.devices", "Braket's local simulators")
            from braket.devices import LocalSimulator

            return cls(name, LocalSimulator(device), True, None, device)
        return cls(name, _aws_device(name), False, PROFILE_OF.get(provider), device)

    @property
    def num_qubits(self) -> int:
        return int(self.device.properties.paradigm.qubitCount)

    def offline_reason(self) -> str | None:
        status = str(self.device.status)
        if status not in ("ONLINE", "AVAILABLE"):
            return f"Braket device {self.name} is {status}"
        return None

    def prepare(self, circuits: list[Circuit], seed: int | None) -> tuple[list[CircuitRecord], list]:
        from braket.circuits.serialization import IRType

        records, programs = [], []
        for c in circuits:
            low = lower_for_noise(c)
            bc = emit(low, "braket")
            meas = [[op.targets[0], op.clbit] for op in low.ops if GATES[op.name].kind == "measure"]
            two = sum(1 for op in low.ops if len(op.qubits) == 2)
            records.append(CircuitRecord(c.name, "", low.num_qubits, two, "openqasm3",
                                         bc.to_ir(IRType.OPENQASM).source, meas))
            programs.append(bc)
        return records, programs

    def submit(self, programs: list, record: JobRecord):
        tasks = []
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "noise-free circuit on the density matrix simulator"
            for bc in programs:
                tasks.append(self.device.run(bc, shots=record.shots))
        return [t.id for t in tasks], tasks

    def _tasks(self, record: JobRecord, handle):
        if handle is not None:
            return handle
        if self.local:
            raise DeviceError(f"local Braket job {record.id} has no counts in its record and Braket keeps no local "
                              "tasks; submit it again")
        from braket.aws import AwsQuantumTask

        return [AwsQuantumTask(arn) for arn in record.job_ids]

    def state(self, record: JobRecord, handle) -> str:
        states = [STATE.get(str(t.state()), "RUNNING") for t in self._tasks(record, handle)]
        for s in ("FAILED", "CANCELLED", "RUNNING", "QUEUED"):
            if s in states:
                return s
        return "DONE"

    def counts(self, record: JobRecord, handle, timeout_s: float | None) -> tuple[list[dict[int, int]], bool]:
        out = []
        for task, circ in zip(self._tasks(record, handle), record.circuits):
            state = STATE.get(str(task.state()), "RUNNING")
            if state in ("FAILED", "CANCELLED"):
                reason = (task.metadata() or {}).get("failureReason", "no reason given")
                raise JobFailedError(f"Braket task {task.id} on {self.name} {state.lower()}: {reason}")
            res = task.result()
            clbit = dict(map(tuple, circ.measure_map))
            qubits = [int(q) for q in res.measured_qubits]
            counts: dict[int, int] = {}
            for bits, n in res.measurement_counts.items():
                k = sum(int(b) << clbit[q] for b, q in zip(bits, qubits) if q in clbit)
                counts[k] = counts.get(k, 0) + int(n)
            out.append(counts)
        return out, False
