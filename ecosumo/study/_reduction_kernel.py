"""Numba kernels of :class:`ecosumo.study.reduction.TripReducer`'s per-chunk work: each reads
a chunk once where the numpy code made a temporary per operation (issue 22).

Pure numerics, nothing else from the package. The results are the numpy code's, bit for bit:
the trip-end scan and the row maxima are comparisons; the envelope's fixed-point limbs are exact
(scaling by powers of two, floor and subtraction of the floor are exact in binary floating
point, so each limb is the same integer however it is formed, and integer sums do not depend on
their order); numpy's ``minimum``/``maximum`` return the second operand when both compare equal,
as the selects below do. ``tests/test_envelopes.py`` and ``tests/test_trip_window.py`` check
them against the numpy reference (:func:`ecosumo.study.reduction.fixed_point_sum`).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def trip_scan(speed, pos, prev_pos, first, at_rest, threshold, found, last_col, row_max):
    """Per row of a chunk [N, t]: whether a trip row is in it (``found``), the last one
    (``last_col``) and the row's top speed (``row_max``, ``speed.max(axis=1)``).

    A trip row is one driven at ``threshold`` or faster, or (``at_rest``) one whose position
    differs from the row before (``prev_pos`` [N] for the chunk's first column); in the run's
    first chunk (``first``) column 0, the insertion, is none.
    """
    n, t = speed.shape
    for i in range(n):
        last = -1
        top = speed[i, 0]
        before = prev_pos[i]
        for c in range(t):
            v = speed[i, c]
            top = top if top > v else v
            x = pos[i, c]
            moved = (x != before) if at_rest else (v >= threshold)
            if moved and not (first and c == 0):
                last = c
            before = x
        found[i] = last >= 0
        last_col[i] = last if last >= 0 else t - 1  # as argmax over no trip row
        row_max[i] = top


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _add_limbs(x, scale, limbs, col):
    """Add ``x``'s three fixed-point limbs (``reduction.fixed_point_sum``) to ``limbs[:, col]``."""
    y = x * scale
    for j in range(3):
        limb = np.floor(y)
        limbs[j, col] += np.int64(limb)
        y = (y - limb) * 4294967296.0  # 2**32, the limb width


@njit(cache=True, nogil=True, error_model="numpy")
def envelope_columns(speed, scale, env_max, col0, v_min, v_max, v_sum, v_sq):
    """Per column c of a chunk [N, t]: the minimum and maximum speed over the drivers into
    ``v_min``, ``v_max`` [rows] and the exact fixed-point sums of the speed and of its square
    into ``v_sum``, ``v_sq`` [3, rows] (int64), at row ``col0 + c``. ``scale`` is
    ``2**(ENV_FRAC_BITS - 64)``. Returns False where a value or its square is not finite or
    not below ``env_max`` in magnitude (the outputs are then incomplete)."""
    n, t = speed.shape
    ok = True
    for c in range(t):
        v_min[col0 + c] = speed[0, c]
        v_max[col0 + c] = speed[0, c]
        for j in range(3):
            v_sum[j, col0 + c] = 0
            v_sq[j, col0 + c] = 0
    for i in range(n):
        for c in range(t):
            col = col0 + c
            v = speed[i, c]
            sq = v * v
            ok &= (abs(v) < env_max) & (abs(sq) < env_max)
            lo = v_min[col]
            v_min[col] = lo if lo < v else v
            hi = v_max[col]
            v_max[col] = hi if hi > v else v
            _add_limbs(v, scale, v_sum, col)
            _add_limbs(sq, scale, v_sq, col)
    return ok
