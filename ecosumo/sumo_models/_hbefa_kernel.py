"""Numba kernels of SUMO 1.28's HBEFA3/HBEFA4 fuel rate and of the replay vehicle's chord slope.

Pure numerics. The formulas and their provenance are documented in
:mod:`ecosumo.sumo_models.hbefa` and :mod:`ecosumo.sumo_models.geometry`; here they are written
once, as scalar functions in SUMO's order of floating-point operations (``math.sin`` is the C
library's, as in SUMO), and looped over [drivers, steps] without temporaries. Cached on disk.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

GRAVITY_M_S2 = 9.80665
COASTING_GRAVITY_M_S2 = 9.81
COASTING_MIN_SPEED_M_S = 0.5
COASTING_FULL_SPEED_M_S = 10 / 3.6
COAST_INCL_PER_AREA_MASS = -9.05337017
COAST_INCL_OFFSET = -0.00017774
COAST_PER_MASS = 0.00001066
COAST_OFFSET = -0.38347107
COAST_PIVOT_M_S = 20.0
HBEFA3_G_H_PER_MG_S = 3.6
#: POSITION_EPS of SUMO: the smallest geometry length used for the lane-to-shape factor [m].
POSITION_EPS_M = 0.1


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def coasting_decel(v, sin_slope, mass_kg, area_m2):
    """SUMO's coasting threshold [m/s2, <= 0] at speed v and sin(slope)."""
    grad = COASTING_GRAVITY_M_S2 * sin_slope
    incl = area_m2 / mass_kg * COAST_INCL_PER_AREA_MASS + COAST_INCL_OFFSET
    mass_term = COAST_PER_MASS * mass_kg
    pivot_term = COAST_PIVOT_M_S * incl
    s = COASTING_FULL_SPEED_M_S if v < COASTING_FULL_SPEED_M_S else v
    line = min(0.0, incl * s + mass_term + COAST_OFFSET - pivot_term - grad)  # left to right
    if v < COASTING_FULL_SPEED_M_S:
        return v / COASTING_FULL_SPEED_M_S * line
    return line


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def hbefa_rate(model, f, v, a_meas, slope_deg, mass_kg, area_m2):
    """Fuel [mg/s]; ``model`` 3 or 4, ``f`` the class's 6 or 7 coefficients."""
    sin_slope = math.sin(slope_deg * math.pi / 180.0)  # once: coasting rule and grade term
    if v > COASTING_MIN_SPEED_M_S and a_meas < coasting_decel(v, sin_slope, mass_kg, area_m2):
        return 0.0
    a = a_meas + GRAVITY_M_S2 * sin_slope
    if model == 4:
        return (f[0] + f[1] * v + f[2] * a + f[3] * v * v + f[4] * v * v * v + f[5] * a * v
                + f[6] * a * v * v)
    poly = f[0] + f[1] * a * v + f[2] * a * a * v + f[3] * v + f[4] * v * v + f[5] * v * v * v
    return max(poly / HBEFA3_G_H_PER_MG_S, 0.0)


@njit(cache=True, nogil=True, error_model="numpy")
def hbefa_rates(model, f, v, a, slope, mass_kg, area_m2):
    """Element-wise rates of flat arrays."""
    out = np.empty(v.size)
    for i in range(v.size):
        out[i] = hbefa_rate(model, f, v[i], a[i], slope[i], mass_kg, area_m2)
    return out


@njit(cache=True, nogil=True, error_model="numpy")
def hbefa_trip_sums(model, f, v, a, slope, n_steps, mass_kg, area_m2):
    """Per row i of [N, K] arrays: 0.0 + r[i, 0] + ... + r[i, n_steps[i] - 1], in that order."""
    out = np.zeros(v.shape[0])
    for i in range(v.shape[0]):
        s = 0.0
        for k in range(n_steps[i]):
            s += hbefa_rate(model, f, v[i, k], a[i, k], slope[i, k], mass_kg, area_m2)
        out[i] = s
    return out


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _segment(seen, n_seg, geom, start):
    """The segment of geometry offset ``geom``: the last i in [0, n_seg - 1] with
    seen[i] <= geom (numpy's searchsorted 'right' - 1, clipped). Walks forward from ``start``
    (offsets along one trajectory only grow); bisects when ``geom`` lies before it."""
    i = start
    if i > 0 and seen[i] > geom:
        lo, hi = 0, seen.size  # first index with seen[idx] > geom
        while lo < hi:
            mid = (lo + hi) // 2
            if seen[mid] > geom:
                hi = mid
            else:
                lo = mid + 1
        return min(max(lo - 1, 0), n_seg - 1)
    while i + 1 < n_seg and seen[i + 1] <= geom:
        i += 1
    return i


@njit(cache=True, nogil=True, error_model="numpy")
def chord_slopes(x, z, lane_length_m, front_pos, vehicle_length_m):
    """SUMO's vehicle slope [deg] for fronts at lane positions ``front_pos`` [N, K] (rows are
    trajectories: positions non-decreasing along a row make the segment search a walk)."""
    dx = x[1:] - x[:-1]
    dz = z[1:] - z[:-1]
    seg = np.sqrt(dx * dx + dz * dz)
    n_seg = seg.size
    seen = np.zeros(x.size)
    for i in range(n_seg):
        seen[i + 1] = seen[i] + seg[i]
    factor = max(POSITION_EPS_M, seen[-1]) / lane_length_m
    rows, cols = front_pos.shape
    out = np.empty((rows, cols))
    for r in range(rows):
        i_front = 0
        i_back = 0
        for k in range(cols):
            gf = front_pos[r, k] * factor
            gb = (front_pos[r, k] - vehicle_length_m) * factor
            i_front = _segment(seen, n_seg, gf, i_front)
            i_back = _segment(seen, n_seg, gb, i_back)
            tf = (gf - seen[i_front]) / seg[i_front]
            tb = (gb - seen[i_back]) / seg[i_back]
            xf = x[i_front] + (x[i_front + 1] - x[i_front]) * tf
            zf = z[i_front] + (z[i_front + 1] - z[i_front]) * tf
            xb = x[i_back] + (x[i_back + 1] - x[i_back]) * tb
            zb = z[i_back] + (z[i_back + 1] - z[i_back]) * tb
            out[r, k] = math.atan2(zf - zb, abs(xf - xb)) * 180.0 / math.pi
    return out
