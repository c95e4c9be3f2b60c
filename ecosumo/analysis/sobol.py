"""Variance-based and moment-independent global sensitivity of trip fuel, with SALib.

Distance correlation (Table 3) says how strongly fuel depends on each parameter, one parameter at
a time. Two established measures answer the neighbouring questions:

* **Sobol' indices** (Sobol' 1993; Saltelli et al. 2010): the first-order index S1_i is the share
  of the fuel variance explained by parameter i alone, the total index ST_i the share that
  involves i in any way (alone or through interactions). They need a dedicated design: SALib's
  Saltelli scheme on a scrambled Sobol' sequence (``SALib.sample.sobol.sample``) with N base
  points and no second-order terms gives N (d + 2) drivers, 6,144 for N = 1,024 and the four IDM
  parameters. Confidence intervals are SALib's bootstrap over the N base rows (normal interval,
  ``S1_conf`` is the half-width at the given level).
* **Borgonovo's delta** (Borgonovo 2007; Plischke et al. 2013): the expected shift of the whole
  fuel distribution when parameter i is fixed, estimated from any sample of independent uniform
  inputs, so the study's own Table 1 drivers serve (``SALib.analyze.delta``); SALib returns the
  first-order Sobol' index S1 from the same given-data estimator beside it.

SALib's estimators are used as published; this module shapes inputs and results, and evaluates
the delta estimator's kernel densities for SALib 1.6 as one array per resample instead of one
``gaussian_kde`` per class (:func:`_raw_delta_and_s1`: SALib's numbers to rounding, with SALib's
own resamples; 3-4x less CPU). Pure numerical code: arrays in, rows (dicts) out.
"""

from __future__ import annotations

import contextlib
import io
import warnings
from collections.abc import Mapping, Sequence

import numpy as np
from threadpoolctl import threadpool_limits

from ecosumo.errors import InputError

#: SALib's default number of bootstrap resamples for the Sobol' confidence intervals.
SOBOL_RESAMPLES = 100
#: Level of every confidence interval here.
CONF_LEVEL = 0.95
#: Fewest drivers SALib's delta method always handles: its "balanced" bootstrap splits each
#: input's range into 10 equal bins, merges bins until each holds min_class_size =
#: max(0.005 n, 10) drivers and then draws n // bins per bin, failing ("Dataset size error")
#: when that is below min_class_size; with n >= 10 x 10 = 100 it never is (bins <= 10). Below,
#: every parameter fails with a ValueError that SALib only warns about (NaN results, QA F-SENS-1).
DELTA_MIN_DRIVERS = 100


def delta_skip_reason(n: int) -> str | None:
    """Why delta is not computed on n drivers (None when it is)."""
    if int(n) >= DELTA_MIN_DRIVERS:
        return None
    return (f"SALib's delta method skipped: it needs at least {DELTA_MIN_DRIVERS} kept drivers "
            f"per scenario (10 bins of at least 10), a scenario here keeps {int(n)}; use --drivers "
            f">= {DELTA_MIN_DRIVERS} or [analysis] delta_resamples = 0")


def check_sobol_n(n: int, where: str = "analysis.sobol_n") -> int:
    """N of the Saltelli design: a power of two (the Sobol' sequence is balanced only then)."""
    n = int(n)
    if n < 4 or n & (n - 1):
        raise InputError(where, f"{n} is not a power of two of at least 4",
                         "use e.g. 512 or 1024 (N (d + 2) drivers are simulated)")
    return n


def problem(ranges: Mapping[str, Sequence[float]], names: Sequence[str]) -> dict:
    """SALib's problem dict: the parameters, uniform on their Table 1 ranges."""
    return {"num_vars": len(names), "names": list(names),
            "bounds": [[float(ranges[p][0]), float(ranges[p][1])] for p in names]}


def saltelli_design(ranges: Mapping[str, Sequence[float]], names: Sequence[str], n: int, *,
                    seed: int) -> np.ndarray:
    """Drivers of the Saltelli design, shape [N (d + 2), d] (columns in ``names`` order).

    The rows come in SALib's order (for each base point: A, the d mixed rows AB_i, B), which
    :func:`sobol_indices` expects back. Scrambled with ``seed``.
    """
    from SALib.sample import sobol as sobol_sample  # SALib (pandas, scipy, ~1 s): here only

    n = check_sobol_n(n)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # SALib's reminders about N and skip_values
        return sobol_sample.sample(problem(ranges, names), n, calc_second_order=False,
                                   scramble=True, seed=int(seed))


def sobol_indices(ranges: Mapping[str, Sequence[float]], names: Sequence[str], y, *,
                  seed: int, resamples: int = SOBOL_RESAMPLES,
                  conf_level: float = CONF_LEVEL) -> list[dict]:
    """First-order and total Sobol' indices of y on the Saltelli design, one row per parameter.

    Parameters
    ----------
    ranges, names
        As for :func:`saltelli_design`.
    y : array_like, shape (N (d + 2),)
        Model output (trip fuel) in the design's row order.
    seed : int
        Seed of SALib's bootstrap.

    Returns
    -------
    list of dict
        ``parameter``, ``S1``, ``S1_low``, ``S1_high``, ``ST``, ``ST_low``, ``ST_high``.
    """
    from SALib.analyze import sobol as sobol_analyze  # SALib (pandas, scipy, ~1 s): here only

    y = np.asarray(y, dtype=float)
    d = len(names)
    if y.ndim != 1 or y.size % (d + 2) or not np.all(np.isfinite(y)):
        raise InputError("sobol_indices: y", f"{y.size} values for {d} parameters",
                         f"give one finite output per design row (a multiple of {d + 2})")
    with threadpool_limits(limits=1, user_api="blas"):
        res = sobol_analyze.analyze(problem(ranges, names), y, calc_second_order=False,
                                    num_resamples=int(resamples), conf_level=conf_level,
                                    seed=int(seed))
    rows = []
    for i, name in enumerate(names):
        s1, s1c, st, stc = (float(res[k][i]) for k in ("S1", "S1_conf", "ST", "ST_conf"))
        rows.append({"parameter": name, "S1": s1, "S1_low": s1 - s1c, "S1_high": s1 + s1c,
                     "ST": st, "ST_low": st - stc, "ST_high": st + stc})
    return rows


def delta_indices(ranges: Mapping[str, Sequence[float]], names: Sequence[str], x, y, *,
                  seed: int, resamples: int, conf_level: float = CONF_LEVEL) -> list[dict]:
    """Borgonovo's delta and the given-data S1 of each parameter (SALib), one row per parameter.

    Parameters
    ----------
    x : array_like, shape (n, d)
        Independent uniform inputs (the study's Table 1 drivers), columns in ``names`` order.
    y : array_like, shape (n,)
        Trip fuel.
    resamples : int
        SALib's bootstrap resamples for the confidence intervals.

    Returns
    -------
    list of dict
        ``parameter``, ``delta``, ``delta_low``, ``delta_high``, ``S1``, ``S1_low``, ``S1_high``.
    """
    from SALib.analyze import delta as delta_analyze  # SALib (pandas, scipy, ~1 s): here only

    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.ndim != 2 or x.shape != (y.size, len(names)):
        raise InputError("delta_indices", f"x shape {x.shape}, y shape {y.shape}",
                         "give x [n, d] and one y per row")
    if delta_skip_reason(y.size):
        raise InputError("delta_indices: x", delta_skip_reason(y.size),
                         "check delta_skip_reason before calling")
    # one BLAS thread: SALib's kernel density estimates make thousands of tiny triangular solves,
    # 18x slower with two threads on our 2-core machine (20.4 s vs 1.1 s for n = 1,000).
    # SALib calls warnings.simplefilter("once") and sets warnings.formatwarning itself, so its
    # bin-merge, bias and "Unhandled exception" notices are recorded (not printed) and its
    # formatter is put back afterwards.
    formatter = warnings.formatwarning
    try:
        with warnings.catch_warnings(record=True), contextlib.redirect_stdout(io.StringIO()), \
                contextlib.redirect_stderr(io.StringIO()), \
                threadpool_limits(limits=1, user_api="blas"):
            res = _raw_delta_and_s1(x, y, int(resamples), conf_level, int(seed))
            if res is None:  # a case the fast path does not cover: SALib itself
                res = delta_analyze.analyze(problem(ranges, names), x, y,
                                            num_resamples=int(resamples),
                                            conf_level=conf_level, seed=int(seed))
    finally:
        warnings.formatwarning = formatter
    key = "delta_raw" if "delta_raw" in res else "delta"  # SALib >= 1.6 also has a "balanced" one
    rows = []
    for i, name in enumerate(names):
        dv, dc = float(res[key][i]), float(res[f"{key}_conf"][i])
        s1, s1c = float(res["S1"][i]), float(res["S1_conf"][i])
        rows.append({"parameter": name, "delta": dv, "delta_low": dv - dc, "delta_high": dv + dc,
                     "S1": s1, "S1_low": s1 - s1c, "S1_high": s1 + s1c})
    return rows


def _raw_delta_and_s1(x: np.ndarray, y: np.ndarray, resamples: int, conf_level: float,
                      seed: int) -> dict | None:
    """SALib 1.6's ``delta.analyze`` for what :func:`delta_indices` reads ("raw" delta, S1),
    with its kernel density estimates vectorised; None where SALib itself must run.

    SALib 1.6 estimates three deltas per input ("balanced", "raw", "step"; Plischke et al.
    2013, eqs. 26 and 30) on bootstrap resamples drawn from numpy's global generator, with one
    ``scipy.stats.gaussian_kde`` per bin per resample: ~1,200 small KDEs per scenario, ~0.7 s,
    half of them for the "balanced" delta nobody reads. Here the resamples are drawn by SALib's
    own ``obtain_resampled_subset``, ``sobol_first`` and ``sobol_first_conf`` in SALib's order
    (so the "balanced" draws are made and discarded), and each resample's 1 + M densities
    (Silverman's bandwidth, as ``gaussian_kde(..., bw_method="silverman")``) are one [n, 100]
    array: the same numbers to rounding (``tests/test_sobol.py`` compares with SALib). Unlike
    SALib, the seed is applied even when it is 0 (SALib then leaves numpy's global generator
    unseeded: another number each run), and numpy's global generator is put back afterwards.
    Not covered (None): SALib other than 1.6's three-mode layout, an input with enough values
    <= 0 for SALib's "step" delta, or a resample SALib would refuse.
    """
    from SALib.analyze import delta as sd

    if not all(hasattr(sd, f) for f in ("obtain_resampled_subset", "check_specified_bininfo",
                                          "sobol_first", "sobol_first_conf")):
        return None  # SALib 1.5: one mode, another order of draws
    from scipy.stats import norm

    n, d = x.shape
    if np.ptp(y) == 0.0:
        return None
    exp = 2.0 / (7.0 + np.tanh((1500.0 - n) / 500.0))
    m = np.linspace(0, n, int(np.round(min(int(np.ceil(n ** exp)), 48))) + 1)
    grid = np.linspace(np.min(y), np.max(y), 100)
    z_value = norm.ppf(0.5 + conf_level / 2)
    state = np.random.get_state()
    np.random.seed(seed)
    out = {k: np.full(d, np.nan) for k in ("delta_raw", "delta_raw_conf", "S1", "S1_conf")}
    try:
        for i in range(d):
            xi = x[:, i]
            min_class = max(int(n * 0.005), 10)
            if min(np.sum(xi <= 0), np.sum(xi > 0)) >= min_class:
                return None  # SALib would also draw its "step" resamples
            edges, _ = sd.check_specified_bininfo(bininfo=None, Xmin=xi.min(), Xmax=xi.max(),
                                                  paramname=str(i))
            for mode in ("balanced", "raw"):  # "balanced" only for its draws: SALib's order
                draws = [sd.obtain_resampled_subset(xi, n, mode, edges, str(i), min_class)
                         for _ in range(resamples + 1)]  # kept: the "raw" ones
            d_hat = _delta_estimate(y[draws[0]], xi[draws[0]], m, grid)
            boot = 2.0 * d_hat - np.array([_delta_estimate(y[r], xi[r], m, grid)
                                           for r in draws[1:]])
            out["delta_raw"][i] = boot.mean()
            out["delta_raw_conf"][i] = z_value * boot.std(ddof=1)
            ind = np.random.randint(n, size=n)
            out["S1"][i] = sd.sobol_first(y[ind], xi[ind], m)
            out["S1_conf"][i] = sd.sobol_first_conf(y, xi, m, resamples, conf_level, n)
    except Exception:  # noqa: BLE001 - SALib's refusals (AnalysisError, ValueError): SALib's
        return None  # own handling of them, from the start
    finally:
        np.random.set_state(state)
    return out


def _delta_estimate(y: np.ndarray, x: np.ndarray, m: np.ndarray, grid: np.ndarray) -> float:
    """Plischke et al. (2013) eq. (26) as SALib's ``calc_delta``: half the L1 distance between
    the density of y and that of y in each equal-count class of x (by rank), weighted by the
    class's share; Gaussian KDEs with Silverman's bandwidth, classes with one value skipped."""
    n = y.size
    from scipy.stats import rankdata

    cls = np.searchsorted(m, rankdata(x, method="ordinal"), side="left") - 1  # m[j] < rank <= m[j+1]
    order = np.argsort(cls, kind="stable")
    cls_sorted, y_sorted = cls[order], y[order]
    starts = np.flatnonzero(np.r_[True, np.diff(cls_sorted) != 0])
    counts = np.diff(np.r_[starts, n])
    # each class's bandwidth (gaussian_kde: sd with ddof 1 x (3 n / 4)^(-1/5)); 0 where skipped
    means = np.add.reduceat(y_sorted, starts) / counts
    dev = y_sorted - np.repeat(means, counts)
    var = np.add.reduceat(dev * dev, starts) / np.maximum(counts - 1, 1)
    ptp = np.maximum.reduceat(y_sorted, starts) - np.minimum.reduceat(y_sorted, starts)
    keep = ptp != 0.0
    sigma = np.sqrt(var) * (counts * 0.75) ** -0.2
    whole = _gauss_density(y, np.std(y, ddof=1) * (n * 0.75) ** -0.2, grid)
    rows = np.repeat(np.where(keep, sigma, 1.0), counts)
    k = np.exp(-0.5 * ((grid[None, :] - y_sorted[:, None]) / rows[:, None]) ** 2)
    k /= (rows * np.sqrt(2.0 * np.pi) * np.repeat(counts, counts))[:, None]
    per_class = np.add.reduceat(k, starts, axis=0)
    l1 = np.trapezoid(np.abs(whole[None, :] - per_class), grid, axis=1)
    return float(np.sum((counts / (2.0 * n) * l1)[keep]))


def _gauss_density(y: np.ndarray, sigma: float, grid: np.ndarray) -> np.ndarray:
    k = np.exp(-0.5 * ((grid[None, :] - y[:, None]) / sigma) ** 2)
    return k.sum(axis=0) / (y.size * sigma * np.sqrt(2.0 * np.pi))

