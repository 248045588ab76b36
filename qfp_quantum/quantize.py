"""Quantization of real values to b-bit integers for the comparator oracle.

Rule (affine, computed from the list alone, no sorting): q_i = round((v_i - v_min) / (v_max - v_min)
* (2^b - 2)), so real values use codes 0 .. 2^b - 2 and the top code 2^b - 1 is reserved for
padded indices, which are then never below any threshold code. The rule must keep the order of
distinct values (v_i < v_j implies q_i < q_j); where it does not, an error names the smallest b
that does. A threshold t is coded as the smallest code of a value >= t (2^b - 1 when none is),
so that q_i < code(t) exactly when v_i < t.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import OracleError
from .limits import is_int

MAX_BITS = 24


def check_values(values, *, what: str = "values") -> np.ndarray:
    """A 1-D float array of finite values, at least one."""
    v = np.asarray(values, dtype=float)
    if v.ndim != 1 or v.size == 0:
        raise OracleError(f"{what} must be a non-empty 1-D list of numbers, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        i = int(np.flatnonzero(~np.isfinite(v))[0])
        raise OracleError(f"{what}[{i}] is {v[i]}; all values must be finite (no NaN or infinity)")
    return v


def check_threshold(threshold) -> float:
    t = float(threshold)
    if np.isnan(t):
        raise OracleError("threshold is NaN; it must be a number (infinity allowed: +inf marks every value)")
    return t


@dataclass(frozen=True)
class Quantized:
    """codes: (N,) ints in [0, 2^b - 2]; bits: b; vmin, scale: code = round((v - vmin) * scale)."""

    codes: np.ndarray
    bits: int
    vmin: float
    scale: float
    values: np.ndarray

    @property
    def pad_code(self) -> int:
        return 2**self.bits - 1

    def threshold_code(self, threshold: float) -> int:
        above = self.codes[self.values >= threshold]
        return int(above.min()) if above.size else self.pad_code


def _codes(v: np.ndarray, bits: int) -> tuple[np.ndarray, float, float]:
    vmin, span = float(v.min()), float(v.max() - v.min())
    scale = (2**bits - 2) / span if span > 0 else 0.0
    return np.rint((v - vmin) * scale).astype(np.int64), vmin, scale


def _order_kept(v: np.ndarray, codes: np.ndarray) -> bool:
    order = np.argsort(v, kind="stable")
    sv, sc = v[order], codes[order]
    distinct = np.diff(sv) > 0
    return bool(np.all(np.diff(sc)[distinct] > 0))


def min_bits(values) -> int:
    """The smallest b (>= 1) for which the affine rule keeps the order of distinct values."""
    v = check_values(values)
    for b in range(1, MAX_BITS + 1):
        if _order_kept(v, _codes(v, b)[0]):
            return b
    raise OracleError(f"values need more than {MAX_BITS} bits to keep their order")


def quantize(values, bits: int | None = None) -> Quantized:
    """Quantize with ``bits`` (None: :func:`min_bits`). Raises if order would be lost."""
    v = check_values(values)
    b = min_bits(v) if bits is None else bits
    if not is_int(b, 1) or b > MAX_BITS:
        raise OracleError(f"bits must be an integer in [1, {MAX_BITS}], got {bits!r}")
    codes, vmin, scale = _codes(v, int(b))
    if not _order_kept(v, codes):
        raise OracleError(f"{b} bits lose the order of distinct values; the affine rule needs bits >= {min_bits(v)}")
    return Quantized(codes, int(b), vmin, scale, v)
