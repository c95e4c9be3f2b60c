"""Numba kernels of the trip sums of :func:`ecosumo.physics.fuel.trip_fuel_l` and
:func:`ecosumo.physics.electric.trip_energy_kwh`, in one pass per row and bit for bit theirs.

Pure numerics: arrays in, arrays out, nothing else from the package. The numpy functions build
the power in a [rows, steps] buffer with one array operation per term of eqs. (3)-(4) and sum
each row with ``ndarray.sum``; here each row's power is formed element by element with the same
operations in the same order (each IEEE-rounded, no FMA: numba contracts nothing without
fastmath), and summed with :func:`pairwise_sum`, numpy's own summation order. numpy's
``maximum(x, 0.0)`` and ``minimum(x, 0.0)`` return the second operand when both compare equal
(-0.0 against 0.0) and propagate NaN; the selects below do the same. ``tests/test_fuel_kernel.py``
checks both paths against each other with ``np.array_equal``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .power import AIR_DENSITY_KG_M3, GRAVITY_M_S2, ROTATING_MASS_FACTOR

#: numpy's pairwise summation: blocks of this many values are summed with 8 accumulators.
PW_BLOCKSIZE = 128


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _pairwise_leaf(a, lo, n):
    """numpy's sum of at most PW_BLOCKSIZE values: below 8 one by one, else eight interleaved
    sums combined as ``((r0+r1)+(r2+r3))+((r4+r5)+(r6+r7))``, then the rest one by one."""
    if n < 8:
        res = 0.0
        for i in range(lo, lo + n):
            res += a[i]
        return res
    r0, r1, r2, r3 = a[lo], a[lo + 1], a[lo + 2], a[lo + 3]
    r4, r5, r6, r7 = a[lo + 4], a[lo + 5], a[lo + 6], a[lo + 7]
    full = n - n % 8
    for i in range(lo + 8, lo + full, 8):
        r0 += a[i]
        r1 += a[i + 1]
        r2 += a[i + 2]
        r3 += a[i + 3]
        r4 += a[i + 4]
        r5 += a[i + 5]
        r6 += a[i + 6]
        r7 += a[i + 7]
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    for i in range(lo + full, lo + n):
        res += a[i]
    return res


@njit(cache=True, nogil=True, error_model="numpy")
def pairwise_sum(a, lo, n):
    """``a[lo:lo+n].sum()`` in numpy's order (``pairwise_sum`` of its loops_utils): up to
    PW_BLOCKSIZE values a leaf (:func:`_pairwise_leaf`), above that the sum of the two halves,
    the first a multiple of 8, each summed the same way. Iterative (numba cannot cache a
    recursive function): a stack of pending ranges, and -1 for "add the last two sums"."""
    if n <= PW_BLOCKSIZE:
        return _pairwise_leaf(a, lo, n)
    half = n // 2
    half -= half % 8
    if n - half <= PW_BLOCKSIZE:  # a study's chunk row (<= 256 values): two leaves
        return _pairwise_leaf(a, lo, half) + _pairwise_leaf(a, lo + half, n - half)
    todo_lo = np.empty(192, dtype=np.int64)
    todo_n = np.empty(192, dtype=np.int64)
    sums = np.empty(96)
    todo_lo[0], todo_n[0] = lo, n
    top, depth = 1, 0
    while top > 0:
        top -= 1
        start, size = todo_lo[top], todo_n[top]
        if size < 0:  # both halves done: left + right
            depth -= 1
            sums[depth - 1] = sums[depth - 1] + sums[depth]
        elif size <= PW_BLOCKSIZE:
            sums[depth] = _pairwise_leaf(a, start, size)
            depth += 1
        else:  # left first, then right, then their sum: pushed in reverse
            half = size // 2
            half -= half % 8
            todo_n[top] = -1
            todo_lo[top + 1], todo_n[top + 1] = start + half, size - half
            todo_lo[top + 2], todo_n[top + 2] = start, half
            top += 3
    return sums[0]


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _power_row(speed, accel, grade, elevation, i, n, flat, aero_n, roll_c1, roll_c2, mg, inertia,
               inv_eta, out):
    """The first ``n`` values of row ``i`` of ``tractive_power_kw`` into ``out``: the operations
    of its array path (``C_h aero``, ``* v``, ``+ roll c1``, ``* v``, ``+ roll c2``, ``+ G m g``,
    ``+ 1.04 m a``, ``* v``, ``* 1/(3600 eta)``, v in km/h). ``flat``: grade 0 and C_h 1
    (elevation 0), as the scalar path computes them."""
    for c in range(n):
        vk = speed[i, c] * 3.6  # KMH_PER_M_S
        if flat:
            ch = 1.0
            g = 0.0
        else:
            ch = 1.0 - 0.085 * (elevation[i, c] * 1e-3)  # power.altitude_correction
            g = grade[i, c]
        f = (ch * aero_n) * vk
        f = f + roll_c1
        f = f * vk
        f = f + roll_c2
        f = f + g * mg
        f = f + accel[i, c] * inertia
        f = f * vk
        out[c] = f * inv_eta


@njit(cache=True, nogil=True, error_model="numpy")
def fuel_row_sums(speed, accel, grade, elevation, lengths, flat, aero_n, roll_c1, roll_c2, mg,
                  inertia, inv_eta, sum_p, sum_p2):
    """Per row of [rows, steps]: ``sum(max(P, 0))`` and ``sum(max(P, 0)**2)`` (eq. (5)'s two
    sums in :func:`ecosumo.physics.fuel.trip_fuel_l`) over the row's first ``lengths[i]``
    samples into ``sum_p``, ``sum_p2`` [rows]."""
    rows, steps = speed.shape
    p = np.empty(steps)
    for i in range(rows):
        n = lengths[i]
        _power_row(speed, accel, grade, elevation, i, n, flat, aero_n, roll_c1, roll_c2, mg,
                   inertia, inv_eta, p)
        for c in range(n):
            x = p[c]
            p[c] = x if not x <= 0.0 else 0.0  # np.maximum(P, 0.0)
        sum_p[i] = pairwise_sum(p, 0, n)
        for c in range(n):
            p[c] = p[c] * p[c]
        sum_p2[i] = pairwise_sum(p, 0, n)


@njit(cache=True, nogil=True, error_model="numpy")
def battery_row_sums(speed, accel, grade, elevation, lengths, flat, aero_n, roll_c1, roll_c2,
                     mg, inertia, inv_eta, max_regen, regen_eff, inv_drive_eff, min_regen_speed,
                     aux, total):
    """Per row of [rows, steps]: the sum of the battery power of eqs. (E1)-(E3) over the wheel
    power (``electric.battery_power_from_wheel_kw``'s operations) over the row's first
    ``lengths[i]`` samples into ``total`` [rows]."""
    rows, steps = speed.shape
    p = np.empty(steps)
    for i in range(rows):
        n = lengths[i]
        _power_row(speed, accel, grade, elevation, i, n, flat, aero_n, roll_c1, roll_c2, mg,
                   inertia, inv_eta, p)
        for c in range(n):
            w = p[c]
            braking = w if not w >= 0.0 else 0.0  # np.minimum(P, 0.0)
            braking = braking if not braking <= -max_regen else -max_regen  # np.maximum
            braking = braking * regen_eff
            out = w if not w <= 0.0 else 0.0  # np.maximum(P, 0.0)
            out = out * inv_drive_eff
            if speed[i, c] >= min_regen_speed:
                out = out + braking
            p[c] = out + aux
        total[i] = pairwise_sum(p, 0, n)


def power_constants(vehicle, driveline_efficiency: float) -> tuple:
    """The constants of ``tractive_power_kw`` for ``vehicle``, computed as it computes them:
    (aero per (km/h)^2, roll c1, roll c2, m g, 1.04 m, 1 / (3600 eta))."""
    aero_n = AIR_DENSITY_KG_M3 / 25.92 * vehicle.drag_coefficient * vehicle.frontal_area_m2
    roll_n = vehicle.mass_kg * GRAVITY_M_S2 * vehicle.rolling_coefficient / 1000.0
    return (aero_n, roll_n * vehicle.rolling_c1, roll_n * vehicle.rolling_c2,
            vehicle.mass_kg * GRAVITY_M_S2, ROTATING_MASS_FACTOR * vehicle.mass_kg,
            1.0 / (3600.0 * driveline_efficiency))


_NONE = np.zeros((1, 1))


def kernel_inputs(speed: np.ndarray, accel, grade, elevation_m):
    """``(speed, accel, grade, elevation, flat)`` as the kernels take them, for [rows, steps]
    float64 ``speed``; None where the kernels do not apply (an acceleration or a profile of
    another shape: the caller's numpy path broadcasts them)."""
    accel = np.asarray(accel, dtype=np.float64)
    grade = np.asarray(grade, dtype=np.float64)
    elev = np.asarray(elevation_m, dtype=np.float64)
    if accel.shape != speed.shape:
        return None
    if grade.ndim == 0 and elev.ndim == 0 and grade == 0.0 and elev == 0.0:
        return speed, accel, _NONE, _NONE, True
    arrays = []
    for x in (grade, elev):
        if x.ndim == 0:
            x = np.full(speed.shape, float(x))
        elif x.shape != speed.shape:
            return None
        arrays.append(x)
    return speed, accel, arrays[0], arrays[1], False


def prefix_inputs(speed, accel, grade, elevation_m, mask, lengths) -> tuple[tuple, np.ndarray]:
    """``kernel_inputs`` for sums over each row's first ``lengths[i]`` samples (the ``lengths``
    of ``trip_fuel_l`` and ``trip_energy_kwh``), broadcasts made whole; and the lengths as
    int64. Refuses 1-D input, a mask, and lengths that are not one count in 0..steps per row."""
    speed = np.asarray(speed, dtype=np.float64)
    if speed.ndim != 2 or mask is not None:
        raise ValueError("lengths needs speed_m_s of shape [drivers, steps] and no mask")
    rows, steps = speed.shape
    n = np.asarray(lengths)
    if n.shape != (rows,) or not np.issubdtype(n.dtype, np.integer) or (
            rows and (n.min() < 0 or n.max() > steps)):
        raise ValueError(f"lengths must be {rows} integers in 0..{steps}, one per row")
    accel = np.broadcast_to(np.asarray(accel, dtype=np.float64), speed.shape)
    grade, elev = (np.asarray(x, dtype=np.float64) for x in (grade, elevation_m))
    if grade.ndim or elev.ndim or grade != 0.0 or elev != 0.0:  # else the flat road
        grade, elev = (np.broadcast_to(x, speed.shape) for x in (grade, elev))
    fused = kernel_inputs(speed, np.ascontiguousarray(accel), *(
        np.ascontiguousarray(x) if x.ndim else x for x in (grade, elev)))
    return fused, n.astype(np.int64)
