"""The model test of Sec. III D: the KL divergence of Eq. (23).

The eq. (22) test drivers themselves are drawn with the study's other drivers, one stream per
driver, in :func:`ecosumo.drivers.draw_test_drivers` (a normal truncated to the Table 1 range).

KL divergence
-------------
Eq. (23) is a sum over discrete events, so both samples are binned on *common* bin edges spanning
the union of their ranges (default: Freedman-Diaconis width from the pooled sample,
``numpy.histogram_bin_edges(..., bins="fd")``; an integer gives that many equal bins; an array gives
the edges). Empty bins would give log(P / 0) = inf, so each bin count of both samples gets a
pseudo-count (default 0.5, the Krichevsky-Trofimov / Jeffreys prior) before normalising. Natural
log (nats). Identical samples give exactly 0. The value depends on the binning: report it with
the result.
"""

from __future__ import annotations

import numpy as np

from ecosumo.errors import InputError

#: Added to every bin count of both samples before normalising (Jeffreys prior).
PSEUDOCOUNT_DEFAULT = 0.5


def histogram_pmfs(p_samples, q_samples, *, bins: int | str | np.ndarray = "fd",
                   pseudocount: float = PSEUDOCOUNT_DEFAULT
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Discretise two samples on common bins (the P and Q of Eq. (23)); also for Fig. 16.

    Parameters
    ----------
    p_samples, q_samples : array_like, 1-D
        Samples of the reference (true) and the approximating (predicted) distribution.
    bins : int, str or ndarray
        Number of equal bins over the union range, a ``numpy.histogram_bin_edges`` rule computed
        on the pooled samples ("fd", "auto", "sturges", ...), or explicit increasing edges.
    pseudocount : float
        Added to every bin count of both samples (> 0 keeps the divergence finite).

    Returns
    -------
    edges : ndarray, shape (k + 1,)
    p, q : ndarray, shape (k,)
        Probabilities per bin, each summing to 1.
    """
    p_arr = np.asarray(p_samples, dtype=float).ravel()
    q_arr = np.asarray(q_samples, dtype=float).ravel()
    for where, arr in (("p_samples", p_arr), ("q_samples", q_arr)):
        if arr.size == 0 or not np.all(np.isfinite(arr)):
            raise InputError(f"kl_divergence: {where}", "empty or non-finite sample",
                             "give finite values")
    if pseudocount < 0:
        raise InputError("kl_divergence: pseudocount", f"got {pseudocount}", "use >= 0")
    pooled = np.concatenate([p_arr, q_arr])
    if isinstance(bins, np.ndarray) or isinstance(bins, (list, tuple)):
        edges = np.asarray(bins, dtype=float)
        if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0):
            raise InputError("kl_divergence: bins", "edges must increase", "give sorted edges")
        if pooled.min() < edges[0] or pooled.max() > edges[-1]:
            raise InputError("kl_divergence: bins", "samples fall outside the edges",
                             "extend the edges to cover both samples")
    else:
        edges = np.histogram_bin_edges(pooled, bins=bins)  # common bins over the union range
    p_counts = np.histogram(p_arr, bins=edges)[0] + pseudocount
    q_counts = np.histogram(q_arr, bins=edges)[0] + pseudocount
    return edges, p_counts / p_counts.sum(), q_counts / q_counts.sum()


def kl_divergence(p_samples, q_samples, *, bins: int | str | np.ndarray = "fd",
                  pseudocount: float = PSEUDOCOUNT_DEFAULT) -> float:
    """Eq. (23): D_KL(P || Q) of two samples after common binning [nats].

    Parameters
    ----------
    p_samples : array_like, 1-D
        Samples of the true distribution P (e.g. simulated trip fuel of the test drivers [L]).
    q_samples : array_like, 1-D
        Samples of the approximating distribution Q (e.g. GPR-predicted trip fuel [L]).
    bins, pseudocount
        See :func:`histogram_pmfs` and the module docstring.

    Returns
    -------
    float
        ``sum_i P_i log(P_i / Q_i)`` with the natural log, >= 0; inf only if ``pseudocount = 0``
        and Q has an empty bin where P has mass.
    """
    _, p, q = histogram_pmfs(p_samples, q_samples, bins=bins, pseudocount=pseudocount)
    mask = p > 0  # 0 log 0 = 0
    with np.errstate(divide="ignore"):
        return float(np.sum(p[mask] * np.log(p[mask] / q[mask])))  # Eq. (23)


def kl_divergence_rows(p_rows: np.ndarray, q_rows: np.ndarray, *, bins: int,
                       pseudocount: float = PSEUDOCOUNT_DEFAULT) -> np.ndarray:
    """:func:`kl_divergence` with ``bins`` equal bins of every row pair, shape [B].

    ``p_rows`` and ``q_rows`` [B, n] are B pairs of samples (the bootstrap resamples of
    eq. (23)); row r gives ``kl_divergence(p_rows[r], q_rows[r], bins=bins)`` bit for bit
    (tested): the same edges (``numpy.linspace`` over the row's pooled range, as
    ``histogram_bin_edges``), the same integer counts (bin i holds e_i <= v < e_i+1, the last
    also v = e_k, as ``numpy.histogram``), the same sums (half-integer counts, exact) and the
    same row sums of P log(P / Q), without B calls of ``numpy.histogram`` (sorting each row).
    """
    # the numba kernel, loaded here only: kl_divergence's and intervals' other callers need none
    from ecosumo.analysis._kl_kernel import row_bin_counts

    p_arr = np.asarray(p_rows, dtype=float)
    q_arr = np.asarray(q_rows, dtype=float)
    k = int(bins)
    if p_arr.ndim != 2 or p_arr.shape != q_arr.shape or k < 1 or pseudocount <= 0:
        raise InputError("kl_divergence_rows", f"shapes {p_arr.shape}, {q_arr.shape}, bins "
                         f"{bins}, pseudocount {pseudocount}",
                         "give two [B, n] arrays, bins >= 1 and a positive pseudocount")
    if not (np.all(np.isfinite(p_arr)) and np.all(np.isfinite(q_arr))):
        raise InputError("kl_divergence_rows", "non-finite samples", "give finite values")
    b = p_arr.shape[0]
    first = np.minimum(p_arr.min(axis=1), q_arr.min(axis=1))
    last = np.maximum(p_arr.max(axis=1), q_arr.max(axis=1))
    same = first == last  # histogram_bin_edges widens an empty range by 0.5 each way
    first, last = np.where(same, first - 0.5, first), np.where(same, last + 0.5, last)
    edges = np.linspace(first, last, k + 1, endpoint=True, axis=1)  # [B, k + 1]
    out = []
    for arr in (p_arr, q_arr):
        counts = np.zeros((b, k), dtype=np.int64)  # bin of each value: inner edges <= it
        row_bin_counts(np.ascontiguousarray(arr), edges, counts)
        counts = counts + pseudocount
        out.append(counts / counts.sum(axis=1, keepdims=True))
    p, q = out
    return np.sum(p * np.log(p / q), axis=1)  # pseudocount > 0: no empty bin to mask
