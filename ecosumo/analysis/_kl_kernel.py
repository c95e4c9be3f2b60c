"""Numba pass of :func:`ecosumo.analysis.kl.kl_divergence_rows`: histogram counts of many rows.

Each value's bin is the number of the row's inner edges at or below it (``numpy.histogram``'s
rule: bin i holds e_i <= v < e_i+1, the last bin also v = e_k): a guess from the row's equal
bin width, then moved until the row's own edges agree, instead of one comparison of the whole
[B, n] array per edge. Integer counts: the same numbers whatever the order of work.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, nogil=True)
def row_bin_counts(values, edges, out):
    """out[r, i] += number of values[r, :] in bin i of row r, whose k + 1 edges (ascending,
    about equally spaced) are edges[r, :]; out is [B, k]."""
    b, n = values.shape
    k = edges.shape[1] - 1
    for r in range(b):
        first = edges[r, 0]
        scale = k / (edges[r, k] - first)
        for j in range(n):
            v = values[r, j]
            i = int((v - first) * scale)  # the bin if the edges were exact
            i = min(max(i, 0), k - 1)
            while i > 0 and edges[r, i] > v:  # inner edge i (edges[r, i], i >= 1) above v
                i -= 1
            while i < k - 1 and edges[r, i + 1] <= v:  # inner edge i + 1 at or below v
                i += 1
            out[r, i] += 1
