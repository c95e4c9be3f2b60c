"""The model test of Sec. III D: test drivers, Eq. (22), and the KL divergence, Eq. (23).

Test drivers
------------
Eq. (22) draws each parameter from N(mid, (0.1 mid)^2), mid = midpoint of its realistic range
(Table 1). The paper does not say what happens outside the range. We *resample* (not clip) every
draw outside [lo, hi], i.e. draw from the normal truncated to the realistic range: clipping would
put point masses on the range ends, while truncation keeps the density shape, keeps every test
driver inside the domain the GPR was trained on (no extrapolation) and guarantees physical
positivity (all lower ends are > 0). For Table 1 the range ends are 4.3 to 8.2 standard deviations
from the mean, so truncation removes at most ~2e-5 of the probability mass (time headway) and the
distribution is Eq. (22)'s for all practical purposes. With ``within_range=False`` only draws
<= 0 are resampled (positivity; mean / sd = 10, so this practically never happens).

Randomness follows the package rule: ``SeedSequence(seed).spawn(n)`` gives driver i its own stream,
so driver i's parameters do not depend on n; the parameters of a driver are drawn in sorted-name
order. Use a different seed from the training drivers'.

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

from collections.abc import Mapping

import numpy as np

from ecosumo.errors import InputError

#: Eq. (22): the standard deviation is 10 % of the mean.
REL_STD_PAPER = 0.1
#: Added to every bin count of both samples before normalising (Jeffreys prior).
PSEUDOCOUNT_DEFAULT = 0.5
#: Give up resampling a driver after this many rejected draws (only a nonsensical range gets here).
MAX_REDRAWS = 10_000


def draw_test_drivers(ranges: Mapping[str, tuple[float, float]], n: int, seed: int, *,
                      rel_std: float = REL_STD_PAPER,
                      within_range: bool = True) -> dict[str, np.ndarray]:
    """Eq. (22): test-driver parameters from N(mid, (rel_std * mid)^2), mid = range midpoint.

    Parameters
    ----------
    ranges : mapping of str to (lo, hi)
        Realistic range of each parameter (Table 1), lo > 0, in its SI unit.
    n : int
        Number of test drivers.
    seed : int
        Root seed; driver i uses child i of ``SeedSequence(seed)``.
    rel_std : float
        Standard deviation as a fraction of the mean (0.1 in Eq. (22)).
    within_range : bool
        Resample draws outside [lo, hi] (default, see module docstring); if False, resample only
        draws <= 0.

    Returns
    -------
    dict of str to ndarray, shape (n,)
        Parameter values per driver, keys in the order of ``ranges``.
    """
    if int(n) < 1:
        raise InputError("draw_test_drivers: n", f"got {n}", "ask for at least one driver")
    if not rel_std > 0:
        raise InputError("draw_test_drivers: rel_std", f"got {rel_std}", "use a positive fraction")
    names = sorted(ranges)
    lo = np.empty(len(names))
    hi = np.empty(len(names))
    for j, name in enumerate(names):
        try:
            lo[j], hi[j] = (float(v) for v in ranges[name])
        except (TypeError, ValueError):
            raise InputError(f"draw_test_drivers: ranges[{name!r}]", f"got {ranges[name]!r}",
                             "give a (lo, hi) pair of numbers") from None
        if not 0 < lo[j] < hi[j]:
            raise InputError(f"draw_test_drivers: ranges[{name!r}]", f"({lo[j]}, {hi[j]})",
                             "need 0 < lo < hi (parameters are positive physical quantities)")
    mean = 0.5 * (lo + hi)  # Eq. (22): mean = average of the realistic range
    std = rel_std * mean  # Eq. (22): sd = 10 % of the mean
    accept_lo = lo if within_range else np.zeros_like(lo)
    accept_hi = hi if within_range else np.full_like(hi, np.inf)
    out = np.empty((int(n), len(names)))
    for i, child in enumerate(np.random.SeedSequence(int(seed)).spawn(int(n))):
        rng = np.random.default_rng(child)
        values = rng.normal(mean, std)
        for _ in range(MAX_REDRAWS):
            bad = (values < accept_lo) | (values > accept_hi) | (values <= 0)
            if not bad.any():
                break
            values[bad] = rng.normal(mean[bad], std[bad])
        else:
            raise InputError("draw_test_drivers", f"driver {i}: could not draw inside the ranges",
                             "check the ranges and rel_std")
        out[i] = values
    by_name = {name: out[:, j] for j, name in enumerate(names)}
    return {name: by_name[name] for name in ranges}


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
