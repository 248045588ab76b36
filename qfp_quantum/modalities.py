"""Gate-time profiles per qubit modality (data files with a cited source for every number) and
time estimates of circuits in the paper's basis: the serial sum of gate times (the paper's upper
bound) and the critical path of an as-soon-as-possible schedule (gates on disjoint qubits overlap).

Profiles live in ``qfp_quantum/profiles/*.toml``; a user's own file is loaded by path. Each gate
entry has ``time``, ``unit`` (s, ms, us, ns) and ``source``. Looking up a gate a profile lacks is an
error, never a zero. An optional ``[errors.NAME]`` table (two_qubit, one_qubit, readout) gives
published error probabilities, each with ``value`` and ``source``.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .errors import QuantumError
from .ir import Circuit, asap_schedule
from .lower import BASES, lower

PROFILE_DIR = Path(__file__).parent / "profiles"
UNITS = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9}
ALIASES = {"SDG": "S", "TDG": "T"}
ERROR_KINDS = ("two_qubit", "one_qubit", "readout")  # the paper counts S-dagger and T-dagger as S and T


class ModalityError(QuantumError):
    """Unknown profile, malformed profile file, or a gate the profile has no time for."""


@dataclass(frozen=True)
class Profile:
    """A modality: gate name -> duration (s) and gate name -> cited source."""

    name: str
    description: str
    gate_time_s: dict[str, float]
    source: dict[str, str]
    error: dict[str, float] = field(default_factory=dict)  # published error probabilities by kind
    error_source: dict[str, str] = field(default_factory=dict)

    def time_s(self, gate: str) -> float:
        g = ALIASES.get(gate, gate)
        if g not in self.gate_time_s:
            raise ModalityError(f"profile {self.name!r} has no time for gate {gate}; it has {sorted(self.gate_time_s)}")
        return self.gate_time_s[g]


def available_profiles() -> list[str]:
    return sorted(p.stem for p in PROFILE_DIR.glob("*.toml"))


def load_profile(name_or_path: str | Path) -> Profile:
    """A bundled profile by name (see :func:`available_profiles`) or a TOML file by path."""
    path = Path(name_or_path)
    if not path.suffix:
        path = PROFILE_DIR / f"{name_or_path}.toml"
        if not path.exists():
            raise ModalityError(f"unknown profile {name_or_path!r}; bundled: {available_profiles()} (or a .toml path)")
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ModalityError(f"profile file {path} does not exist") from None
    except tomllib.TOMLDecodeError as exc:
        raise ModalityError(f"profile file {path} is not valid TOML: {exc}") from None
    gates = data.get("gates")
    if not isinstance(gates, dict) or not gates:
        raise ModalityError(f"profile file {path} needs a [gates.NAME] table per gate")
    times, sources = {}, {}
    for g, entry in gates.items():
        missing = [k for k in ("time", "unit", "source") if k not in entry]
        if missing:
            raise ModalityError(f"profile {path.name}: gate {g} lacks {missing}")
        if entry["unit"] not in UNITS:
            raise ModalityError(f"profile {path.name}: gate {g} unit {entry['unit']!r}; allowed: {sorted(UNITS)}")
        t = float(entry["time"]) * UNITS[entry["unit"]]
        if not t >= 0:
            raise ModalityError(f"profile {path.name}: gate {g} time must be >= 0, got {entry['time']}")
        if not str(entry["source"]).strip():
            raise ModalityError(f"profile {path.name}: gate {g} needs a cited source")
        times[g.upper()], sources[g.upper()] = t, str(entry["source"])
    errors, error_sources = {}, {}
    for kind, entry in data.get("errors", {}).items():
        if kind not in ERROR_KINDS:
            raise ModalityError(f"profile {path.name}: error kind {kind!r}; allowed: {ERROR_KINDS}")
        if not isinstance(entry, dict) or "value" not in entry or not str(entry.get("source", "")).strip():
            raise ModalityError(f"profile {path.name}: errors.{kind} needs a value and a cited source")
        v = float(entry["value"])
        if not 0.0 <= v <= 1.0:
            raise ModalityError(f"profile {path.name}: errors.{kind} must be a probability in [0, 1], got {v}")
        errors[kind], error_sources[kind] = v, str(entry["source"])
    return Profile(str(data.get("name", path.stem)), str(data.get("description", "")), times, sources, errors,
                   error_sources)


@dataclass(frozen=True)
class TimeEstimate:
    """serial_s: sum of all gate times; critical_path_s: ASAP schedule length (both seconds)."""

    profile: str
    serial_s: float
    critical_path_s: float
    gates: int


def estimate(circuit: Circuit, profile: Profile | str, *, strategy: str = "logical-and") -> TimeEstimate:
    """Time of ``circuit`` on a modality, after lowering it to the paper's basis."""
    prof = load_profile(profile) if isinstance(profile, str | Path) else profile
    c = circuit if {op.name for op in circuit.ops} <= BASES["paper"] else lower(circuit, strategy=strategy,
                                                                                basis="paper")
    serial, span = asap_schedule(c.ops, lambda op: prof.time_s(op.name))
    return TimeEstimate(prof.name, serial, span, len(c.ops))
