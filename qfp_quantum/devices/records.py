"""Job records: one JSON file per submission, written before anything is sent and updated as the
job moves, so that a process that dies between submit and fetch loses nothing.

A record holds the backend, the vendor's job ids, each circuit's SHA-256 (of its OpenQASM 3) and
the exact payload sent (QPY for IBM, OpenQASM 3 for Braket), shots, seed, the dry-run plan, the
state, and once fetched the counts (``{outcome: count}`` per circuit, as :func:`qfp_quantum.run`
returns them). Records live in ``$QFP_JOBS_DIR`` or ``~/.qfp/jobs``.
"""

from __future__ import annotations

import json
import os
import uuid
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path

from .errors import JobRecordError

SCHEMA = 1
STATES = ("SUBMITTING", "QUEUED", "RUNNING", "DONE", "FAILED", "CANCELLED")


def jobs_dir(path: str | Path | None = None) -> Path:
    """The folder records go to: ``path``, else ``$QFP_JOBS_DIR``, else ``~/.qfp/jobs``."""
    if path is not None:
        return Path(path)
    env = os.environ.get("QFP_JOBS_DIR")
    return Path(env) if env else Path.home() / ".qfp" / "jobs"


@dataclass
class CircuitRecord:
    """One submitted circuit: its name, SHA-256 of its OpenQASM 3, width, the routed two-qubit gate
    count, the payload sent (``payload_format``: ``qpy-base64`` or ``openqasm3``) and, for Braket,
    which device qubit each classical bit reads (``measure_map``: [[qubit, clbit], ...])."""

    name: str
    sha256: str
    num_qubits: int
    two_qubit_gates: int
    payload_format: str
    payload: str
    measure_map: list = field(default_factory=list)


@dataclass
class JobRecord:
    """A submission: ``backend`` as given (``ibm:fake_quito``), ``job_ids`` from the vendor (one IBM
    job for all circuits, one Braket task per circuit), ``state`` one of STATES, ``counts`` once
    fetched. ``path`` is where it is saved."""

    id: str
    backend: str
    provider: str
    device: str
    local: bool
    shots: int
    seed: int | None
    submitted_at: str
    circuits: list[CircuitRecord]
    plan: dict
    options: dict = field(default_factory=dict)
    job_ids: list[str] = field(default_factory=list)
    state: str = "SUBMITTING"
    counts: list[dict[int, int]] | None = None
    error: str | None = None
    reexecuted: bool = False
    versions: dict = field(default_factory=dict)
    schema: int = SCHEMA
    path: str = ""

    @staticmethod
    def new(backend: str, provider: str, device: str, local: bool, shots: int, seed, circuits, plan, options,
            versions, directory: str | Path | None = None) -> JobRecord:
        now = datetime.now(UTC)
        rid = f"{now:%Y%m%dT%H%M%SZ}-{provider}-{uuid.uuid4().hex[:8]}"
        path = jobs_dir(directory) / f"{rid}.json"
        return JobRecord(rid, backend, provider, device, local, shots, seed, now.isoformat(timespec="seconds"),
                         list(circuits), plan, dict(options or {}), versions=versions, path=str(path))

    def save(self) -> JobRecord:
        """Write atomically (a temporary file, then rename): a crash never leaves half a record."""
        p = Path(self.path)
        p.parent.mkdir(parents=True, exist_ok=True)
        data = asdict(self)
        data.pop("path")
        if self.counts is not None:
            data["counts"] = [{str(k): v for k, v in c.items()} for c in self.counts]
        tmp = p.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(data, indent=1, sort_keys=True))
        os.replace(tmp, p)
        return self


def load(ref: str | Path | JobRecord, directory: str | Path | None = None) -> JobRecord:
    """A record by path, by id (looked up in :func:`jobs_dir`), or the record itself."""
    if isinstance(ref, JobRecord):
        return ref
    p = Path(ref)
    if not p.suffix:
        p = jobs_dir(directory) / f"{ref}.json"
    if not p.exists():
        known = sorted(x.stem for x in p.parent.glob("*.json")) if p.parent.exists() else []
        raise JobRecordError(f"no job record {str(ref)!r} at {p}; records there: {known[-5:] or 'none'}")
    try:
        data = json.loads(p.read_text())
        if data.get("schema") != SCHEMA:
            raise JobRecordError(f"job record {p} has schema {data.get('schema')!r}; this qfp reads schema {SCHEMA}")
        data["circuits"] = [CircuitRecord(**c) for c in data["circuits"]]
        if data.get("counts") is not None:
            data["counts"] = [{int(k): int(v) for k, v in c.items()} for c in data["counts"]]
        return JobRecord(**data, path=str(p))
    except (json.JSONDecodeError, KeyError, TypeError) as exc:
        raise JobRecordError(f"job record {p} is not a qfp job record: {exc}") from None


def list_records(directory: str | Path | None = None) -> list[JobRecord]:
    """Every readable record in the folder, oldest first."""
    d = jobs_dir(directory)
    return [load(p) for p in sorted(d.glob("*.json"))] if d.exists() else []
