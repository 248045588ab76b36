"""Bounds on every size a user passes to qfp_quantum (values, shots), checked before anything is
allocated, each with the memory it would take in the error."""

from __future__ import annotations

import numpy as np

from .errors import CapacityError, QuantumError

#: Shots per circuit. Simulators hold every shot's outcome before counting (Cirq: shots x qubits
#: bytes; the emulator and the Braket path: 8 bytes a shot), about 32 bytes a shot at most.
MAX_SHOTS = 10_000_000
BYTES_PER_SHOT = 32
#: Values a circuit is built for. Measured with tracemalloc (N = 1024, 4096): a comparator-oracle
#: round holds about 8 KiB of IR per value, a marked-oracle round about 0.5 KiB.
MAX_CIRCUIT_VALUES = 2**18
BYTES_PER_VALUE = {"comparator": 8 * 2**10, "marked": 2**9}
#: Values the exact emulator searches (its marked set is a Python list: about 40 bytes a value).
MAX_EMULATED_VALUES = 2**24
BYTES_PER_EMULATED_VALUE = 40


def is_int(value, low: int) -> bool:
    """True for an integer (not a bool) >= low: the one integer check of qfp_quantum's validators."""
    return not isinstance(value, bool) and isinstance(value, int | np.integer) and value >= low


def check_shots(shots) -> int:
    """``shots`` as an int in [1, MAX_SHOTS], or a QuantumError naming the limit and the memory."""
    if not is_int(shots, 1):
        raise QuantumError(f"shots must be an integer >= 1, got {shots!r}")
    if shots > MAX_SHOTS:
        raise CapacityError(f"shots={shots:,} would hold about {shots * BYTES_PER_SHOT / 2**30:.1f} GiB of outcomes; "
                            f"the limit is {MAX_SHOTS:,} shots per circuit (run several circuits for more)")
    return int(shots)


def check_circuit_values(n_values: int, oracle: str) -> None:
    if n_values > MAX_CIRCUIT_VALUES:
        need = n_values * BYTES_PER_VALUE.get(oracle, BYTES_PER_VALUE["comparator"])
        raise CapacityError(f"a {oracle}-oracle circuit over {n_values:,} values would hold about {need / 2**30:.1f} GiB "
                            f"of IR; the limit is {MAX_CIRCUIT_VALUES:,} values (the emulator runs larger lists "
                            "without circuits)")


def check_emulated_values(n_values: int) -> None:
    if n_values > MAX_EMULATED_VALUES:
        need = n_values * BYTES_PER_EMULATED_VALUE
        raise CapacityError(f"minimum finding over {n_values:,} values needs about {need / 2**30:.1f} GiB for its "
                            f"marked sets; the limit is {MAX_EMULATED_VALUES:,} values")
