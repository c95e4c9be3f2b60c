"""O(n log n) bias-corrected (U-centred) distance covariance of two 1-D samples, in numba.

Why our own: ``import dcor`` spends ~5 s per process JIT-compiling numba kernels it cannot cache
(a generated closure misses numba's cache on every import, dcor 0.7), and the study imports it
in every statistics worker. These kernels are cached on disk after the first run, and the
permutation test reuses one sort of x and the ranks of y for every permutation (~50 us per
permutation at n = 1000 instead of dcor's ~0.6 ms). ``dcor`` stays the reference: the tests check
equality to ``dcor.u_distance_covariance_sqr`` to rounding.

Estimator (Szekely & Rizzo 2014, Huo & Szekely 2016), with a_ij = |x_i - x_j|, b_ij = |y_i - y_j|,
a_i. the row sums and a.. the total::

    Omega = S1 / (n (n-3)) - 2 S2 / (n (n-2) (n-3)) + S3 / (n (n-1) (n-2) (n-3))
    S1 = sum_{i != j} a_ij b_ij,  S2 = sum_i a_i. b_i.,  S3 = a.. b..

Row sums come from one sort and prefix sums. S1 = 2 sum_{i<j in x order} (x_j - x_i)|y_j - y_i|,
split by the sign of y_j - y_i and accumulated with a Fenwick tree over the ranks of y holding
(count, sum x, sum y, sum xy). Inputs are centred first (distances do not change) so the
expanded products do not cancel catastrophically.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def row_sums(values, order):
    """a_i. = sum_j |v_i - v_j| for every i (``order`` sorts ``values`` ascending)."""
    n = values.size
    total = 0.0
    for k in range(n):
        total += values[order[k]]
    out = np.empty(n)
    prefix = 0.0  # sum of the k smallest values
    for k in range(n):
        v = values[order[k]]
        below = prefix
        prefix += v
        # (k v - below) + ((total - prefix) - (n - 1 - k) v)
        out[order[k]] = (k * v - below) + ((total - prefix) - (n - 1 - k) * v)
    return out


@njit(cache=True, nogil=True)
def _fenwick_add(tree, i, c, x, y, xy):
    n = tree.shape[0]
    i += 1
    while i <= n:
        tree[i - 1, 0] += c
        tree[i - 1, 1] += x
        tree[i - 1, 2] += y
        tree[i - 1, 3] += xy
        i += i & (-i)


@njit(cache=True, nogil=True)
def _fenwick_prefix(tree, i, out):
    """Sums of the first i ranks (ranks 0..i-1) into out[0:4]."""
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    out[3] = 0.0
    while i > 0:
        out[0] += tree[i - 1, 0]
        out[1] += tree[i - 1, 1]
        out[2] += tree[i - 1, 2]
        out[3] += tree[i - 1, 3]
        i -= i & (-i)


@njit(cache=True, nogil=True)
def cross_sum(xs, ys, ranks, n_ranks):
    """S1 / 2 = sum_{i<j} (x_j - x_i) |y_j - y_i| for x ascending (``xs``), ``ys`` in the same
    order and ``ranks`` their dense ranks in 0..n_ranks-1."""
    tree = np.zeros((n_ranks, 4))
    below = np.empty(4)
    upto = np.empty(4)
    tot_c = 0.0
    tot_x = 0.0
    tot_y = 0.0
    tot_xy = 0.0
    s = 0.0
    for j in range(xs.size):
        x, y, r = xs[j], ys[j], ranks[j]
        _fenwick_prefix(tree, r, below)  # y_i < y_j
        _fenwick_prefix(tree, r + 1, upto)  # y_i <= y_j
        # pairs with y_i < y_j: + sum (x_j - x_i)(y_j - y_i)
        s += below[0] * x * y - x * below[2] - y * below[1] + below[3]
        # pairs with y_i > y_j: - sum (x_j - x_i)(y_j - y_i)
        c, sx, sy, sxy = tot_c - upto[0], tot_x - upto[1], tot_y - upto[2], tot_xy - upto[3]
        s -= c * x * y - x * sy - y * sx + sxy
        _fenwick_add(tree, r, 1.0, x, y, x * y)
        tot_c += 1.0
        tot_x += x
        tot_y += y
        tot_xy += x * y
    return s


@njit(cache=True, nogil=True)
def u_dcov_from_terms(s1, s2, s3, n):
    nf = float(n)
    return (s1 / (nf * (nf - 3.0)) - 2.0 * s2 / (nf * (nf - 2.0) * (nf - 3.0))
            + s3 / (nf * (nf - 1.0) * (nf - 2.0) * (nf - 3.0)))


def u_dcov(x, y):
    """Bias-corrected squared distance covariance of 1-D x and y (centred internally)."""
    identity = np.arange(x.size).reshape(1, x.size)
    return u_dcov_permuted(x, y, identity)[0]


def u_dcov_permuted(x, y, perms):
    """u_dcov(x, y[p]) for each row p of ``perms`` [R, n]: x is sorted once, y ranked once.

    The sorts and ranks are numpy's (stable); the loops are compiled. (Sorting inside numba cost
    ~3 s of compilation per fresh install for nothing.)"""
    x = np.ascontiguousarray(x, dtype=float)
    y = np.ascontiguousarray(y, dtype=float)
    xc = x - x.mean()
    yc = y - y.mean()
    ox = np.argsort(xc, kind="stable")
    oy = np.argsort(yc, kind="stable")
    _, ranks_of = np.unique(yc, return_inverse=True)  # dense ranks of y, 0..n_ranks-1
    ranks_of = ranks_of.astype(np.int64).ravel()
    return _permuted(xc, yc, ox, oy, ranks_of, int(ranks_of.max()) + 1,
                     np.ascontiguousarray(perms, dtype=np.int64))


@njit(cache=True, nogil=True)
def _permuted(xc, yc, ox, oy, ranks_of, n_ranks, perms):
    ax = row_sums(xc, ox)
    by = row_sums(yc, oy)
    xs = xc[ox]
    s3 = ax.sum() * by.sum()
    out = np.empty(perms.shape[0])
    ys = np.empty(xc.size)
    rs = np.empty(xc.size, dtype=np.int64)
    for r in range(perms.shape[0]):
        p = perms[r]
        s2 = 0.0
        for i in range(xc.size):
            s2 += ax[i] * by[p[i]]
        for k in range(xc.size):
            src = p[ox[k]]
            ys[k] = yc[src]
            rs[k] = ranks_of[src]
        out[r] = u_dcov_from_terms(2.0 * cross_sum(xs, ys, rs, n_ranks), s2, s3, xc.size)
    return out
