"""95 % intervals for the headline numbers: a nonparametric bootstrap over drivers.

Every statistic of Section III is a function of the sampled drivers, so its sampling uncertainty
is estimated by drawing the drivers again with replacement (Efron's bootstrap) and recomputing
it, ``resamples`` times; the interval is the percentile interval of the recomputed values
(2.5 % and 97.5 % quantiles for a 95 % level). One set of resampled driver indices serves every
statistic of a scenario, so the intervals are joint in the sense that one resample moves all of
them together (an ordering's share of resamples is therefore meaningful).

What is resampled, per statistic
--------------------------------
* dCor^2 of each parameter with fuel, the quintic's R^2 and its bottom-to-peak spread: the
  training drivers (the whole statistic is recomputed, the quintic refitted on every resample).
* GPR cross-validated R^2 and RMSE: the pooled out-of-fold (observed, predicted) pairs. The GPR is
  *not* refitted per resample (one fit costs seconds); the interval covers the sampling of the
  evaluated drivers, not the variation of the fitted hyperparameters. Independent replicates
  (``ecosumo run --replicates K``) carry that part.
* Test RMSE, R^2 and KL of eq. (23): the test drivers' (simulated, predicted) pairs, with the
  same fixed model. KL is recomputed with the same number of equal bins over each resample's
  range; its interval is the bias-shifted percentile interval (:func:`bias_shifted_interval`),
  because duplicated drivers bias the binned divergence of a resample upwards by more than its
  spread.

dCor^2 is the exception to "drawn with replacement": a driver drawn m times is m coincident
points, whose zero distances in x and in fuel together bias the U-centred estimator upwards by
about as much as its spread (QA F-STAT-1: s0, which has no effect, sat below its own percentile
interval in every scenario; the naive bootstrap of a degenerate U-statistic is inconsistent).
Its intervals are therefore from half-samples: ``resamples`` subsets of n // 2 drivers drawn
*without* replacement (:func:`subsample_counts`), no ties, and the percentile interval of the
half-sample values. For a U-statistic the half-sample values average to the full-sample
estimate, and with m = n/2 their spread about it, sigma^2 (1/m - 1/n) = sigma^2 / n, is the
estimator's own, so no rescaling is needed; under independence (a degenerate U-statistic,
spread O(1/n)) the interval is sqrt(3) too wide, i.e. conservative. (The pivot interval
2 est - quantiles covered a weak dependence, rho = 0.3 at n = 120, only 88 % of the time; the
percentile one 95 %.) tests/test_intervals.py checks coverage on an independent pair
(truth 0) and on the closed-form dCor^2 of a dependent bivariate normal.

Pure numerical code: arrays in, arrays out.
"""

from __future__ import annotations

import os
import zlib
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext
from itertools import islice

import numpy as np
from numpy.polynomial import legendre
from threadpoolctl import threadpool_limits

from ecosumo.analysis.kl import kl_divergence_rows
from ecosumo.analysis.quintic import QUINTIC_DEGREE
from ecosumo.errors import InputError

#: Default number of bootstrap resamples (a 95 % percentile interval's ends move by about
#: 1 % of the interval's width between two sets of 1,000 resamples).
RESAMPLES_DEFAULT = 1000
#: Default two-sided level.
LEVEL_DEFAULT = 0.95


def bootstrap_rng(seed: int, *labels: str) -> np.random.Generator:
    """A stream for one scenario's bootstrap: depends on the seed and the labels only."""
    return np.random.default_rng(np.random.SeedSequence(
        [int(seed), zlib.crc32(b"bootstrap"), *(zlib.crc32(s.encode()) for s in labels)]))


def bootstrap_indices(n: int, resamples: int, rng: np.random.Generator) -> np.ndarray:
    """Driver indices of ``resamples`` bootstrap samples of size n, shape [resamples, n]."""
    _check_bootstrap(n, resamples)
    return rng.integers(0, int(n), size=(int(resamples), int(n)))


def _check_bootstrap(n: int, resamples: int) -> None:
    if int(n) < 2:
        raise InputError("bootstrap_indices: n", f"got {n}", "resample at least 2 drivers")
    if int(resamples) < 1:
        raise InputError("bootstrap_indices: resamples", f"got {resamples}",
                         "use at least 1 (1,000 for a 95 % interval)")


def subsample_counts(n: int, resamples: int, rng: np.random.Generator,
                     size: int | None = None) -> np.ndarray:
    """0/1 membership of ``resamples`` subsets of ``size`` (n // 2) drivers drawn without
    replacement, shape [resamples, n]: the half-samples of the dCor^2 intervals."""
    n, size = int(n), int(n) // 2 if size is None else int(size)
    _check_half(n, resamples, size)
    chosen = np.argsort(rng.random((int(resamples), n)), axis=1)[:, :size]
    counts = np.zeros((int(resamples), n), dtype=np.int64)
    np.put_along_axis(counts, chosen, 1, axis=1)
    return counts


def _check_half(n: int, resamples: int, size: int) -> None:
    if not 4 <= size < n:
        raise InputError("subsample_counts: size", f"{size} of {n} drivers",
                         "draw at least 4 (the U-centred estimator's minimum) and fewer than n")
    if int(resamples) < 1:
        raise InputError("subsample_counts: resamples", f"got {resamples}",
                         "use at least 1 (1,000 for a 95 % interval)")


def counts_from_indices(indices: np.ndarray, n: int) -> np.ndarray:
    """How often each of the n drivers appears in each resample, shape [resamples, n]."""
    b = indices.shape[0]
    flat = (indices + np.arange(b)[:, None] * n).ravel()
    return np.bincount(flat, minlength=b * n).reshape(b, n)


#: Most multiplicities (resamples x drivers) a statistic works on at once. A large study's
#: resamples are drawn and consumed in blocks of rows of this size instead of dense
#: [resamples, n] float64 matrices (800 MB each at 1,000 x 100,000 drivers); with 1,000
#: resamples every study of up to 2,097 drivers is one block, computed exactly as before.
BLOCK_ELEMENTS = 1 << 21


class ResampleCounts:
    """Multiplicities of ``resamples`` resamples of n drivers, held compactly, used in blocks.

    Made by :func:`bootstrap_counts` or :func:`half_sample_counts`, equal (as ``dense()``) to
    ``counts_from_indices(bootstrap_indices(...))`` or ``subsample_counts(...)`` of the same
    generator: numpy's streams fill row by row, so drawing a block of rows at a time gives the
    same numbers. The counts are stored as the smallest unsigned integer that holds them
    (1 byte per driver and resample) and handed to the statistics as int64 row blocks of at
    most :data:`BLOCK_ELEMENTS`. Every function here taking ``counts`` accepts one.
    """

    def __init__(self, matrix: np.ndarray, columns: np.ndarray | None = None,
                 block_elements: int = BLOCK_ELEMENTS):
        self._matrix = matrix
        self._columns = columns
        self.block_elements = int(block_elements)

    @property
    def shape(self) -> tuple[int, int]:
        width = self._matrix.shape[1] if self._columns is None else self._columns.size
        return self._matrix.shape[0], width

    @property
    def ndim(self) -> int:
        return 2

    def take(self, columns) -> "ResampleCounts":
        """The same resamples restricted to some drivers (``counts[:, columns]``)."""
        cols = np.asarray(columns, dtype=np.int64)
        cols = cols if self._columns is None else self._columns[cols]
        return ResampleCounts(self._matrix, cols, self.block_elements)

    @property
    def block_rows(self) -> int:
        """Resamples per block: rows * n <= ``block_elements``."""
        return max(1, self.block_elements // max(1, self.shape[1]))

    def blocks(self):
        """int64 row blocks [rows, n] in resample order (``block_rows`` rows each)."""
        rows = self.block_rows
        for start in range(0, self.shape[0], rows):
            part = self._matrix[start:start + rows]
            part = part if self._columns is None else part[:, self._columns]
            yield part.astype(np.int64)

    def dense(self) -> np.ndarray:
        """The whole int64 matrix [resamples, n] (small cases and tests)."""
        return np.concatenate(list(self.blocks()))


def _draw_compact(n: int, resamples: int, block_elements: int, draw) -> ResampleCounts:
    """Fill a compact [resamples, n] matrix block by block from ``draw(rows)``."""
    matrix = np.zeros((int(resamples), int(n)), dtype=np.uint8)
    rows = max(1, int(block_elements) // int(n))
    for start in range(0, int(resamples), rows):
        block = draw(min(rows, int(resamples) - start))
        top = int(block.max())
        if top > np.iinfo(matrix.dtype).max:  # a driver drawn > 255 times: n > 255, never seen
            matrix = matrix.astype(np.min_scalar_type(top))
        matrix[start:start + block.shape[0]] = block
    return ResampleCounts(matrix, block_elements=block_elements)


def bootstrap_counts(n: int, resamples: int, rng: np.random.Generator, *,
                     block_elements: int = BLOCK_ELEMENTS) -> ResampleCounts:
    """Bootstrap multiplicities of n drivers, ``counts_from_indices(bootstrap_indices(...))``
    drawn and stored block by block (:class:`ResampleCounts`)."""
    _check_bootstrap(n, resamples)
    return _draw_compact(n, resamples, block_elements, lambda rows: counts_from_indices(
        bootstrap_indices(n, rows, rng), int(n)))


def half_sample_counts(n: int, resamples: int, rng: np.random.Generator, *,
                       block_elements: int = BLOCK_ELEMENTS) -> ResampleCounts:
    """The half-samples of :func:`subsample_counts`, drawn and stored block by block."""
    _check_half(int(n), resamples, int(n) // 2)
    return _draw_compact(n, resamples, block_elements,
                         lambda rows: subsample_counts(n, rows, rng))


def _blocks(counts):
    """Row blocks of ``counts``: a dense array is one block."""
    if isinstance(counts, ResampleCounts):
        yield from counts.blocks()
    else:
        yield np.asarray(counts)


def _blas_for(counts):
    """One BLAS thread while products run block by block: a block's products are skinny
    (20 x 100,000 times 100,000 x 36 at n = 100,000), and OpenBLAS's threads synchronising on
    each of them made bootstrap_quintic 15 x slower on a busy 2-core machine (77 s against
    4.6 s). One thread also fixes the order of the sums whatever the machine's core count
    (OpenBLAS splits a long product's sum between its threads); one block (a dense array, or
    every study of up to 2,097 drivers) keeps the default and its numbers."""
    if not isinstance(counts, ResampleCounts) or counts.block_rows >= counts.shape[0]:
        return nullcontext()
    return threadpool_limits(1, user_api="blas")


def _map_blocks(func, counts) -> list:
    """``[func(block) for block in _blocks(counts)]``, in order, on one thread per usable CPU
    (for a GIL-free ``func``); a few blocks in flight at a time, so memory stays per block."""
    blocks = _blocks(counts)
    threads = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1
    if threads < 2 or not isinstance(counts, ResampleCounts):
        return [func(c) for c in blocks]
    out = []
    with ThreadPoolExecutor(threads) as pool:
        while batch := list(islice(blocks, threads)):
            out += list(pool.map(func, batch))
    return out


def percentile_interval(values, level: float = LEVEL_DEFAULT) -> tuple[float, float]:
    """Percentile interval of bootstrap values (non-finite values are ignored).

    Returns (nan, nan) when fewer than half of the values are finite.
    """
    if not 0.0 < level < 1.0:
        raise InputError("percentile_interval: level", f"got {level}", "use a level in (0, 1)")
    arr = np.asarray(values, dtype=float).ravel()
    finite = arr[np.isfinite(arr)]
    if finite.size < max(2, arr.size // 2):
        return float("nan"), float("nan")
    tail = 50.0 * (1.0 - level)
    lo, hi = np.percentile(finite, [tail, 100.0 - tail])
    return float(lo), float(hi)


def bias_shifted_interval(values, point: float, level: float = LEVEL_DEFAULT, *,
                          lower_bound: float | None = None) -> tuple[float, float]:
    """Percentile interval of the bootstrap values shifted by their mean bias (mean - point).

    For a statistic whose resamples are biased by more than their spread, where the plain
    percentile interval (and Efron's BC interval, whose quantile levels then run off the end)
    misses the estimate: the binned KL divergence of eq. (23), whose resamples' duplicated
    drivers make both histograms spikier. The interval keeps the bootstrap's spread and centres
    it on the estimate; ``lower_bound`` clips it (0 for a divergence).
    """
    arr = np.asarray(values, dtype=float).ravel()
    finite = arr[np.isfinite(arr)]
    if finite.size < max(2, arr.size // 2) or not np.isfinite(point):
        return float("nan"), float("nan")
    lo, hi = percentile_interval(finite - (finite.mean() - point), level)
    if lower_bound is not None:
        lo = max(lo, lower_bound)
    return float(lo), float(hi)


def bootstrap_dcor(params: Mapping[str, np.ndarray], fuel, counts: np.ndarray) -> np.ndarray:
    """Bias-corrected dCor^2 of each parameter with fuel on every resample, shape [B, p].

    Parameters
    ----------
    params : mapping of str to array_like, each shape (n,)
        Parameter values per driver (column order of the result).
    fuel : array_like, shape (n,)
        Trip fuel per driver.
    counts : ndarray, shape (B, n)
        Multiplicities: 0/1 half-samples from :func:`subsample_counts` (the intervals), or
        bootstrap counts from :func:`counts_from_indices` (biased by ties; the module docstring).
    """
    # numba kernels, loaded here only: percentile_interval's callers (routes, tables) need no numba
    from ecosumo.analysis._dcov_kernel import bootstrap_u_dcor_sqr

    y = np.ascontiguousarray(fuel, dtype=float)
    if y.ndim != 1 or counts.ndim != 2 or counts.shape[1] != y.size:
        raise InputError("bootstrap_dcor", f"fuel shape {y.shape}, counts shape {counts.shape}",
                         "give counts [resamples, n] for n drivers")
    xs = [np.ascontiguousarray(v, dtype=float) for v in params.values()]
    if any(x.shape != y.shape for x in xs):
        raise InputError("bootstrap_dcor: params", "a parameter array has another length",
                         "give one value per driver")
    xcs = np.stack([x - x.mean() for x in xs])
    oxs = np.stack([np.argsort(x, kind="stable") for x in xcs])
    yc = y - y.mean()
    _, ranks = np.unique(yc, return_inverse=True)
    ranks = ranks.astype(np.int64).ravel()
    oy = np.argsort(yc, kind="stable")

    def kernel(c):  # compiled with nogil: the blocks run on threads side by side
        return bootstrap_u_dcor_sqr(xcs, oxs, yc, oy, ranks, int(ranks.max()) + 1,
                                    np.ascontiguousarray(c, np.int64))

    return np.concatenate(_map_blocks(kernel, counts))


def ranking_share(point: Sequence[float], boot: np.ndarray) -> tuple[float, np.ndarray]:
    """How often the bootstrap reproduces the point estimate's ordering.

    Parameters
    ----------
    point : sequence of float, length p
        The statistic of each parameter on the full sample.
    boot : ndarray, shape (B, p)
        The same on each resample.

    Returns
    -------
    full : float
        Share of resamples with the same complete ordering (largest first).
    per_rank : ndarray, shape (p,)
        For each parameter, the share of resamples in which it holds its point-estimate rank.
    """
    point = np.asarray(point, dtype=float)
    order = np.argsort(-point, kind="stable")
    boot_order = np.argsort(-boot, axis=1, kind="stable")
    same = boot_order == order[None, :]
    ranks_point = np.empty(point.size, dtype=int)
    ranks_point[order] = np.arange(point.size)
    ranks_boot = np.argsort(boot_order, axis=1)
    per = (ranks_boot == ranks_point[None, :]).mean(axis=0)
    return float(same.all(axis=1).mean()), per


def bootstrap_quintic(a, fuel, counts: np.ndarray) -> dict[str, np.ndarray]:
    """Quintic R^2 and bottom-to-peak spread [%] refitted on every resample, shape [B] each.

    Eq. (10) is refitted by weighted least squares with the multiplicities ``counts`` [B, n]
    (the same fit as on the expanded resample), in a Legendre basis on a fixed to [-1, 1] so the
    normal equations stay well conditioned; the extrema are found on each resample's sampled range
    of a from the real roots of the derivative, as :meth:`QuinticFit.extrema` does.
    """
    x = np.asarray(a, dtype=float)
    y = np.asarray(fuel, dtype=float)
    lo_x, hi_x = float(x.min()), float(x.max())
    if not hi_x > lo_x or x.shape != y.shape or counts.shape[1] != x.size:
        raise InputError("bootstrap_quintic", "a is constant or the shapes differ",
                         "give one a and one fuel per driver and counts [B, n]")
    t = (2.0 * x - (lo_x + hi_x)) / (hi_x - lo_x)  # a mapped to [-1, 1]
    v = legendre.legvander(t, QUINTIC_DEGREE)  # [n, 6]
    vv = (v[:, :, None] * v[:, None, :]).reshape(x.size, -1)  # [n, 36]: the Gram's terms
    with _blas_for(counts):
        parts = [_quintic_block(t, v, vv, y, c.astype(float)) for c in _blocks(counts)]
    return {"r2": np.concatenate([r2 for r2, _ in parts]),
            "spread_pct": np.concatenate([sp for _, sp in parts])}


def _quintic_block(t: np.ndarray, v: np.ndarray, vv: np.ndarray, y: np.ndarray, w: np.ndarray):
    """(R^2, spread [%]) of the quintic refitted with weights ``w`` [b, n] (bootstrap_quintic)."""
    k = QUINTIC_DEGREE + 1
    gram = (w @ vv).reshape(-1, k, k)
    rhs = (w * y) @ v
    r2 = np.full(w.shape[0], np.nan)
    spread = np.full(w.shape[0], np.nan)
    ok = np.linalg.matrix_rank(gram) == QUINTIC_DEGREE + 1  # >= 6 distinct a in the resample
    coef = np.zeros((w.shape[0], QUINTIC_DEGREE + 1))
    coef[ok] = np.linalg.solve(gram[ok], rhs[ok][..., None])[..., 0]
    pred = coef @ v.T
    n = w.sum(axis=1)
    mean = (w * y).sum(axis=1) / n
    sse = (w * (y - pred) ** 2).sum(axis=1)
    sst = (w * (y - mean[:, None]) ** 2).sum(axis=1)
    r2[ok] = 1.0 - sse[ok] / sst[ok]
    present = w > 0
    t_lo = np.where(present, t, np.inf).min(axis=1)
    t_hi = np.where(present, t, -np.inf).max(axis=1)
    # power-basis coefficients (ascending) and the derivative's, for all resamples at once
    to_power = np.zeros((k, k))  # row j: the Legendre polynomial P_j in the power basis
    for j in range(k):
        c = legendre.leg2poly(np.eye(k)[j])
        to_power[j, :c.size] = c
    power = coef @ to_power
    deriv = power[:, 1:] * np.arange(1, k)  # ascending, degree 4
    rows = np.flatnonzero(ok & (np.abs(deriv[:, -1]) > 0))
    companion = np.zeros((rows.size, k - 2, k - 2))  # roots of the degree-4 derivative
    companion[:, 1:, :-1] = np.eye(k - 3)
    companion[:, :, -1] = -deriv[rows, :-1] / deriv[rows, -1:]
    roots = np.linalg.eigvals(companion) if rows.size else np.empty((0, k - 2))
    real = np.abs(roots.imag) <= 1e-9 * np.maximum(1.0, np.abs(roots).max(axis=1, initial=0))[:, None]
    inside = real & (roots.real > t_lo[rows, None]) & (roots.real < t_hi[rows, None])
    cand = np.column_stack([t_lo[rows], t_hi[rows], np.where(inside, roots.real, t_lo[rows, None])])
    values = np.zeros_like(cand)
    for j in range(k - 1, -1, -1):  # Horner
        values = values * cand + power[rows, j, None]
    bottom, peak = values.min(axis=1), values.max(axis=1)
    good = bottom > 0
    spread[rows[good]] = (peak[good] - bottom[good]) / bottom[good] * 100.0
    return r2, spread


def bootstrap_prediction_metrics(observed, predicted, indices: np.ndarray, *,
                                 kl_bins: int | None = None) -> dict[str, np.ndarray]:
    """R^2, RMSE [units of y] and (if ``kl_bins``) eq. (23) KL on resampled pairs, shape [B] each.

    The model that made ``predicted`` is held fixed (see the module docstring).
    """
    y = np.asarray(observed, dtype=float)
    p = np.asarray(predicted, dtype=float)
    if y.shape != p.shape or y.ndim != 1:
        raise InputError("bootstrap_prediction_metrics", f"shapes {y.shape} and {p.shape}",
                         "give one prediction per observation")
    ys, ps = y[indices], p[indices]
    resid = ys - ps
    sse = np.sum(resid ** 2, axis=1)
    sst = np.sum((ys - ys.mean(axis=1, keepdims=True)) ** 2, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        r2 = np.where(sst > 0, 1.0 - sse / sst, np.nan)
    out = {"r2": r2, "rmse": np.sqrt(sse / y.size)}
    if kl_bins:  # all resamples at once, bit for bit the per-resample kl_divergence
        out["kl"] = np.concatenate([kl_divergence_rows(ys[s:s + 128], ps[s:s + 128],
                                                       bins=int(kl_bins))
                                    for s in range(0, indices.shape[0], 128)])
    return out


def bootstrap_means(values, counts: np.ndarray) -> np.ndarray:
    """Mean of ``values`` [n] on every resample given by multiplicities ``counts`` [B, n]."""
    v = np.asarray(values, dtype=float)
    shape = counts.shape
    if v.ndim != 1 or len(shape) != 2 or shape[1] != v.size:
        raise InputError("bootstrap_means", f"values shape {v.shape}, counts shape {shape}",
                         "give counts [resamples, n] for n values")
    out = []
    with _blas_for(counts), np.errstate(divide="ignore", invalid="ignore"):
        for c in _blocks(counts):
            w = np.asarray(c, dtype=float)
            out.append((w @ v) / w.sum(axis=1))
    return np.concatenate(out)


def _weighted_midranks(values: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """Ranks [B, n] of each value within the resample that holds it counts[b, i] times.

    A value present m times gets the average of its m ranks (midranks, as scipy's rankdata),
    and so do values equal in the sample itself; values absent from a resample get a rank that
    their zero weight then ignores. O(B n) after one sort: the resample is never expanded.
    """
    from ecosumo.analysis._rank_kernel import weighted_midranks  # numba, loaded here only

    order = np.argsort(values, kind="stable")
    sv = values[order]
    starts = np.flatnonzero(np.r_[True, sv[1:] != sv[:-1], True])  # tie groups, and n
    ranks = np.empty(counts.shape, dtype=float)
    weighted_midranks(order, starts, np.ascontiguousarray(counts), ranks)
    return ranks


def bootstrap_spearman(x, y, counts: np.ndarray) -> np.ndarray:
    """Spearman's rank correlation of x and y on every resample, shape [B].

    Parameters
    ----------
    x, y : array_like, shape (n,)
        Paired values per driver (e.g. trip fuel under two fuel models).
    counts : ndarray, shape (B, n)
        Multiplicities of each driver in each resample (:func:`counts_from_indices`).

    Notes
    -----
    Equal to ``scipy.stats.spearmanr`` on the expanded resample (the Pearson correlation of
    midranks; a driver drawn m times is m tied values), computed from the multiplicities
    (weighted midranks and a weighted Pearson correlation) without sorting each resample.
    A resample whose ranks of x or y are all equal gives NaN.
    """
    if isinstance(counts, ResampleCounts):  # block by block
        return np.concatenate([bootstrap_spearman(x, y, c) for c in counts.blocks()])
    xv = np.asarray(x, dtype=float)
    yv = np.asarray(y, dtype=float)
    w = np.asarray(counts)
    if xv.shape != yv.shape or xv.ndim != 1 or w.ndim != 2 or w.shape[1] != xv.size:
        raise InputError("bootstrap_spearman", f"x {xv.shape}, y {yv.shape}, counts {w.shape}",
                         "give x and y of one length n and counts [resamples, n]")
    rx, ry = _weighted_midranks(xv, w), _weighted_midranks(yv, w)
    wf = w.astype(float)
    total = wf.sum(axis=1)
    centre = (total + 1.0) / 2.0  # the mean of midranks 1..N, whatever the ties
    dx, dy = rx - centre[:, None], ry - centre[:, None]
    sxy = (wf * dx * dy).sum(axis=1)
    sxx = (wf * dx * dx).sum(axis=1)
    syy = (wf * dy * dy).sum(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where((sxx > 0) & (syy > 0), sxy / np.sqrt(sxx * syy), np.nan)


def weighted_quantiles(values, counts: np.ndarray, probs) -> np.ndarray:
    """Quantiles of ``values`` [n] within every resample ``counts`` [B, n], shape [B, len(probs)].

    The inverted-CDF quantile (``numpy.quantile(..., method="inverted_cdf")`` on the expanded
    resample): the smallest value whose cumulative count reaches ``p`` times the resample size;
    NaN for a resample that holds none of the values.
    """
    if isinstance(counts, ResampleCounts):  # block by block
        return np.concatenate([weighted_quantiles(values, c, probs) for c in counts.blocks()])
    v = np.asarray(values, dtype=float)
    w = np.asarray(counts)
    order = np.argsort(v, kind="stable")
    cum = np.cumsum(w[:, order], axis=1)  # [B, n]
    total = cum[:, -1]
    out = np.empty((w.shape[0], len(probs)))
    for j, p in enumerate(probs):
        # counts are integers: 0.5 selects the first value present (p = 0)
        target = np.maximum(float(p) * total, 0.5)
        first = np.argmax(cum >= target[:, None], axis=1)
        out[:, j] = np.where(total > 0, v[order][first], np.nan)  # an empty resample: none
    return out
