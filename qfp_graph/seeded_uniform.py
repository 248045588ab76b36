"""``np.random.default_rng(seed).uniform(low, high, n)`` for many integer seeds in one numba call.

A mesh's perturbations come from its own seed; building the ``Generator`` (``SeedSequence``,
``PCG64``) costs about 7 µs a seed, more than drawing the numbers. This is numpy's algorithm
written out, value for value: ``SeedSequence`` mixing one 32-bit entropy word into a pool of four
(numpy/random/bit_generator.pyx), ``generate_state(4, uint64)``, PCG64 seeding and its XSL-RR
output with the 128-bit LCG (numpy/random/src/pcg64), doubles from the top 53 bits, and
``low + (high - low) * u``. ``tests/test_seeded_uniform.py`` checks it against numpy for random
seeds; seeds outside [0, 2**32) are left to numpy (:func:`fast_seeds`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

M32 = np.uint64(0xFFFFFFFF)
INIT_A, MULT_A = np.uint64(0x43B0D7E5), np.uint64(0x931E8875)
INIT_B, MULT_B = np.uint64(0x8B51F9DD), np.uint64(0x58F38DED)
MIX_MULT_L, MIX_MULT_R = np.uint64(0xCA01F9DD), np.uint64(0x4973F715)
XSHIFT = np.uint64(16)
#: PCG64's 128-bit multiplier, high and low words
MULT_HI, MULT_LO = np.uint64(0x2360ED051FC65DA4), np.uint64(0x4385DF649FCCF645)
TWO_POW_M53 = 1.0 / 9007199254740992.0


def fast_seeds(seeds) -> np.ndarray | None:
    """``seeds`` as a uint64 array when every one is a plain integer in [0, 2**32) (one
    SeedSequence entropy word, the case :func:`uniform_rows` implements); else None."""
    out = []
    for s in seeds:
        if isinstance(s, bool) or not isinstance(s, int | np.integer) or not 0 <= int(s) < 2**32:
            return None
        out.append(int(s))
    return np.array(out, dtype=np.uint64)


@njit(cache=True, nogil=True)
def _hashmix(value, hash_const):
    value = (value ^ hash_const) & M32
    hash_const = (hash_const * MULT_A) & M32
    value = (value * hash_const) & M32
    return value ^ (value >> XSHIFT), hash_const


@njit(cache=True, nogil=True)
def _mix(x, y):
    r = (MIX_MULT_L * x - MIX_MULT_R * y) & M32
    return r ^ (r >> XSHIFT)


@njit(cache=True, nogil=True)
def _mul64(a, b):
    """a * b as a 128-bit (hi, lo)."""
    a_lo, a_hi, b_lo, b_hi = a & M32, a >> np.uint64(32), b & M32, b >> np.uint64(32)
    p0, p1, p2, p3 = a_lo * b_lo, a_lo * b_hi, a_hi * b_lo, a_hi * b_hi
    mid = (p0 >> np.uint64(32)) + (p1 & M32) + (p2 & M32)
    lo = (p0 & M32) | (mid << np.uint64(32))
    hi = p3 + (p1 >> np.uint64(32)) + (p2 >> np.uint64(32)) + (mid >> np.uint64(32))
    return hi, lo


@njit(cache=True, nogil=True)
def _step(s_hi, s_lo, inc_hi, inc_lo):
    """PCG64's state * multiplier + inc, mod 2**128."""
    hi, lo = _mul64(s_lo, MULT_LO)
    hi = hi + s_hi * MULT_LO + s_lo * MULT_HI
    lo2 = lo + inc_lo
    carry = np.uint64(1) if lo2 < lo else np.uint64(0)
    return hi + inc_hi + carry, lo2


@njit(cache=True, nogil=True)
def _seed_state(seed):
    """PCG64(seed)'s (state_hi, state_lo, inc_hi, inc_lo) for a seed in [0, 2**32)."""
    pool = np.zeros(4, dtype=np.uint64)
    hc = INIT_A
    for i in range(4):
        pool[i], hc = _hashmix(seed if i == 0 else np.uint64(0), hc)
    for i_src in range(4):
        for i_dst in range(4):
            if i_src != i_dst:
                h, hc = _hashmix(pool[i_src], hc)
                pool[i_dst] = _mix(pool[i_dst], h)
    words = np.zeros(8, dtype=np.uint64)
    hb = INIT_B
    for i in range(8):
        v = (pool[i % 4] ^ hb) & M32
        hb = (hb * MULT_B) & M32
        v = (v * hb) & M32
        words[i] = v ^ (v >> XSHIFT)
    val0 = words[0] | (words[1] << np.uint64(32))
    val1 = words[2] | (words[3] << np.uint64(32))
    val2 = words[4] | (words[5] << np.uint64(32))
    val3 = words[6] | (words[7] << np.uint64(32))
    # pcg_setseq_128_srandom_r(initstate=(val0, val1), initseq=(val2, val3))
    inc_hi = (val2 << np.uint64(1)) | (val3 >> np.uint64(63))
    inc_lo = (val3 << np.uint64(1)) | np.uint64(1)
    s_hi, s_lo = _step(np.uint64(0), np.uint64(0), inc_hi, inc_lo)
    lo = s_lo + val1
    s_hi = s_hi + val0 + (np.uint64(1) if lo < s_lo else np.uint64(0))
    s_hi, s_lo = _step(s_hi, lo, inc_hi, inc_lo)
    return s_hi, s_lo, inc_hi, inc_lo


@njit(cache=True, nogil=True)
def uniform_rows(seeds, low, high, n):
    """(k, n) float64: row i is ``np.random.default_rng(int(seeds[i])).uniform(low, high, n)``
    (``seeds`` (k,) uint64, each below 2**32)."""
    out = np.empty((seeds.size, n))
    span = high - low
    for i in range(seeds.size):
        s_hi, s_lo, inc_hi, inc_lo = _seed_state(seeds[i])
        for j in range(n):
            s_hi, s_lo = _step(s_hi, s_lo, inc_hi, inc_lo)
            x = s_hi ^ s_lo
            rot = s_hi >> np.uint64(58)
            r = (x >> rot) | (x << ((np.uint64(64) - rot) & np.uint64(63)))
            out[i, j] = low + span * (np.float64(r >> np.uint64(11)) * TWO_POW_M53)
    return out
