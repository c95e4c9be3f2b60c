"""Numba pass of :func:`ecosumo.analysis.intervals.bootstrap_spearman`: weighted midranks.

Ranks of each value within every bootstrap resample given by its multiplicities, walking the
values once in sorted order per resample (no [B, n] temporaries). Counts are integers and each
rank a sum of integers plus a half: the same numbers as the numpy version to the bit.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, nogil=True)
def weighted_midranks(order, starts, counts, out):
    """out[b, i]: midrank of value i in resample b; ``order`` sorts the values, ``starts`` [G + 1]
    are the first sorted positions of each tie group (and n), counts [B, n] multiplicities."""
    b_rows = counts.shape[0]
    g_count = starts.size - 1
    for b in range(b_rows):
        below = 0.0  # values of the resample in the groups before this one
        for g in range(g_count):
            m = 0.0
            for s in range(starts[g], starts[g + 1]):
                m += counts[b, order[s]]
            mid = below + (m + 1.0) / 2.0
            for s in range(starts[g], starts[g + 1]):
                out[b, order[s]] = mid
            below += m
