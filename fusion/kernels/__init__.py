"""Compiled (numba) kernels of the perception hot paths, bit for bit equal to the numpy code.

The numpy implementations in :mod:`fusion.dynamic_means`, :mod:`fusion.raycast` and
:mod:`fusion.camera` stay the reference; the kernels here do the same arithmetic in the same
order over a whole batch of frames in one call, which removes numpy's per-call overhead
(a Dynamic Means frame is ~100 small numpy calls). Rules that keep their output identical to
the reference, byte for byte:

- Only ``+ - * /``, ``sqrt``, comparisons and ``min``/``max`` inside a kernel: IEEE 754 gives
  these one correctly rounded result. Transcendental functions (``arctan2``, ``arcsin``,
  ``exp``, ``tan``, ``hypot``...) are evaluated by numpy before or after the kernel, because
  numpy's SIMD versions and the C library's differ in the last bit.
- Sums in the reference's order: ``np.bincount`` and ``np.add.at`` accumulate in input order,
  ``np.sum`` pairwise (:func:`fusion.kernels.common.pairwise_sum`), ``np.dot`` through BLAS
  (numba calls the same routine).
- Python's ``x ** 2`` on a float calls the C library's ``pow``, which is not always the
  correctly rounded ``x * x``: where the reference squares Python floats the kernel calls
  ``pow`` too (:func:`fusion.kernels.common.c_pow`).
- No fused multiply-add: numba compiles without fast-math, so ``a * b + c`` rounds twice as
  numpy does.

Every kernel is compiled with ``cache=True``: the first call in a fresh environment compiles
it (seconds, see ``benchmarks/bench_fusion.py``) and stores the machine code next to the
module (``__pycache__``); later processes load it.
"""
