"""Building blocks of the kernels that reproduce numpy's and Python's rounding exactly."""

from __future__ import annotations

import math

import numba
import numpy as np

#: Block size of numpy's pairwise summation (``PW_BLOCKSIZE`` in numpy's loops): runs of up
#: to this many elements are summed with eight interleaved accumulators.
_PW_BLOCK = 128
#: Accumulators of numpy's unrolled block sum.
_PW_UNROLL = 8

#: Options of every kernel: compiled once per environment and cached on disk; no fast-math
#: (which would allow reassociation and fused multiply-adds, changing the rounding).
JIT = {"cache": True, "fastmath": False, "nogil": True}


@numba.njit(**JIT)
def _block_sum(a: np.ndarray, lo: int, n: int) -> float:
    """numpy's sum of a run of at most ``_PW_BLOCK`` elements."""
    if n < _PW_UNROLL:
        res = 0.0
        for i in range(lo, lo + n):
            res += a[i]
        return res
    r0 = a[lo]
    r1 = a[lo + 1]
    r2 = a[lo + 2]
    r3 = a[lo + 3]
    r4 = a[lo + 4]
    r5 = a[lo + 5]
    r6 = a[lo + 6]
    r7 = a[lo + 7]
    i = _PW_UNROLL
    end = n - (n % _PW_UNROLL)
    while i < end:
        r0 += a[lo + i]
        r1 += a[lo + i + 1]
        r2 += a[lo + i + 2]
        r3 += a[lo + i + 3]
        r4 += a[lo + i + 4]
        r5 += a[lo + i + 5]
        r6 += a[lo + i + 6]
        r7 += a[lo + i + 7]
        i += _PW_UNROLL
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@numba.njit(**JIT)
def pairwise_sum(a: np.ndarray, lo: int, n: int) -> float:
    """``np.sum(a[lo:lo + n])`` of a contiguous float64 array, summed in numpy's order.

    numpy sums a contiguous run of fewer than eight elements left to right, a run of up to
    128 in eight interleaved partial sums combined as ``((r0 + r1) + (r2 + r3)) + ((r4 + r5)
    + (r6 + r7))`` plus the remainder left to right, and a longer run as the sum of its two
    halves (the first a multiple of eight long). The halving is walked with an explicit
    stack: numba's on-disk cache does not support recursive functions.
    """
    if n <= _PW_BLOCK:
        return _block_sum(a, lo, n)
    # Depth-first over the halving tree; stage 0: left half pending, 1: right half pending.
    depth = 64
    s_lo = np.empty(depth, np.int64)
    s_n = np.empty(depth, np.int64)
    s_stage = np.zeros(depth, np.int64)
    s_left = np.empty(depth)
    sp = 0
    s_lo[0] = lo
    s_n[0] = n
    while True:
        m = s_n[sp]
        half = m // 2
        half -= half % _PW_UNROLL
        if s_stage[sp] == 0:
            child_lo, child_n = s_lo[sp], half
        else:
            child_lo, child_n = s_lo[sp] + half, m - half
        if child_n > _PW_BLOCK:
            sp += 1
            s_lo[sp] = child_lo
            s_n[sp] = child_n
            s_stage[sp] = 0
            continue
        v = _block_sum(a, child_lo, child_n)
        # Hand the value up until a node still waits for its right half.
        while True:
            if s_stage[sp] == 0:
                s_left[sp] = v
                s_stage[sp] = 1
                break
            v = s_left[sp] + v
            if sp == 0:
                return v
            sp -= 1
        continue


@numba.njit(**JIT)
def c_pow(x: float, y: float) -> float:
    """The C library's ``pow(x, y)``, as Python's ``x ** y`` on floats computes it.

    Pass ``y`` as a run-time value (an argument from Python): with a literal ``2.0`` the
    compiler replaces ``pow(x, 2.0)`` by ``x * x``, which differs from the library's ``pow``
    in the last bit for about one argument in a thousand.
    """
    return math.pow(x, y)
