"""Resampling a trace to the simulation step, keeping its distance.

The distance a trace covers is the trapezoidal integral of its speed (:attr:`Trace.distance_m`).
Linear interpolation onto a grid that contains every original sample time reproduces the same
piecewise-linear speed, so the integral is unchanged: this holds when the new step divides the
original step (1 s -> 0.1 s) and also for irregular raw times that are multiples of the new step
(GPS fixes every 4-6 s). Otherwise the interpolated samples miss the corners of the original
speed curve and the integral drifts by a little; the speeds are then rescaled by one factor so the
distance is again the original one (``meta["resample"]["distance_scale"]`` records it).
"""

from __future__ import annotations

import numpy as np

from ecosumo.traces.trace import Trace

#: Original times within this fraction of a step of a grid point count as on the grid.
ON_GRID_TOL = 1e-6


def uniform_grid(duration_s: float, step_s: float) -> np.ndarray:
    """Times 0, step, 2 step, ... [s] covering ``duration_s`` (one step past it if it is not a
    whole number of steps)."""
    n = int(np.floor(duration_s / step_s + ON_GRID_TOL))
    if n * step_s < duration_s - ON_GRID_TOL * step_s:
        n += 1
    return step_s * np.arange(n + 1)


def resample(trace: Trace, step_s: float = 0.1) -> Trace:
    """The trace on a uniform grid of ``step_s`` starting at 0, with the same distance.

    Parameters
    ----------
    trace : Trace
        Any trace (uniform or irregular times).
    step_s : float
        New step [s]; the simulation's step (0.1 s by default).

    Returns
    -------
    Trace
        Speeds interpolated linearly onto ``0, step_s, ...`` (the last speed held if the grid ends
        after the trace), rescaled if needed so that ``total_distance_m`` equals the original's.
        The profile is unchanged (it is a function of distance, and the distance is kept).
        ``meta["resample"]`` holds ``step_s``, ``from_step_s``, ``exact`` (all original times on
        the new grid and none past its end) and ``distance_scale``.

    Raises
    ------
    ValueError
        If ``step_s`` is not positive or the trace has fewer than two samples.
    """
    if not step_s > 0:
        raise ValueError(f"step_s must be positive, got {step_s}")
    if trace.time_s.size < 2:
        raise ValueError("cannot resample a trace with fewer than two samples")
    t = trace.time_s - trace.time_s[0]
    grid = uniform_grid(float(t[-1]), step_s)
    v = np.interp(grid, t, trace.speed_m_s)
    if abs(grid[-1] - t[-1]) < ON_GRID_TOL * step_s:
        v[-1] = trace.speed_m_s[-1]  # not a rounding error's worth of the one before: at rest is 0
    k = t / step_s
    exact = bool(np.all(np.abs(k - np.round(k)) < ON_GRID_TOL)
                 and abs(grid[-1] - t[-1]) < ON_GRID_TOL * step_s)
    original = trace.total_distance_m
    inc = 0.5 * (v[1:] + v[:-1]) * step_s
    new = float(inc.sum())
    scale = original / new if new > 0 else 1.0
    if not exact:
        v = v * scale
    meta = dict(trace.meta)
    meta["resample"] = {"step_s": float(step_s), "from_step_s": trace.step_s, "exact": exact,
                        "distance_scale": float(scale) if not exact else 1.0}
    return trace.replace(time_s=grid, speed_m_s=v, meta=meta)
