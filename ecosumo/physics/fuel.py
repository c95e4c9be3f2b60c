"""Fuel rate and trip fuel of the VT-CPFM-1 model: the paper's eq. (5).

``f = alpha0 + alpha1 P + alpha2 P^2`` for P > 0 and ``f = alpha0`` otherwise, f in L/s and P in
kW (Rakha et al. 2011). Eq. (5) as printed leaves P == 0 to neither branch; here P == 0 takes the
idle branch ``alpha0``, which is also what the first branch gives at P = 0, so the rate is
continuous and the choice changes no number.

The trip fuel is the time integral of the rate, ``sum(f * dt)`` over the samples given, not
``sum(f)``: the two agree only for a 1 s step. Which interval a sample stands for is the caller's
choice: the calibration pairs v_i with the forward difference (v_{i+1} - v_i)/dt on the 1 Hz EPA
schedules (which reproduces the published Accord coefficients); the study pairs each simulated
step's speed v_k with (v_k - v_{k-1})/dt, the step SUMO actually moved (docs/model.md). The two
pairings differ by O(dt) and converge as the step shrinks.

Pure numerical code: arrays in, arrays out; a *vehicle* is any object with the attributes of
:class:`VehicleParameters` (``ecosumo.vehicles.catalog.Vehicle`` is one).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from ._fuel_kernel import fuel_row_sums, kernel_inputs, power_constants, prefix_inputs
from .power import tractive_power_kw

#: Exact conversion: litres per US gallon.
L_PER_US_GAL = 3.785411784
#: Exact conversion: metres per international mile.
M_PER_MILE = 1609.344

#: Rows x steps handled per block in :func:`trip_fuel_l` (about 2 MB of float64 per temporary,
#: small enough to stay in cache, large enough that the Python loop costs nothing).
_BLOCK_ELEMENTS = 1 << 18


class VehicleParameters(Protocol):
    """What the fuel functions read from a vehicle (units as in :func:`tractive_power_kw`)."""

    mass_kg: float
    drag_coefficient: float
    frontal_area_m2: float
    rolling_coefficient: float
    rolling_c1: float
    rolling_c2: float
    driveline_efficiency: float
    alpha0: float
    alpha1: float
    alpha2: float


def fuel_rate_l_s(
    power_kw: np.ndarray | float,
    *,
    alpha0: float,
    alpha1: float,
    alpha2: float,
    out: np.ndarray | None = None,
) -> np.ndarray | float:
    """Instantaneous fuel rate, eq. (5) of Ma & Wang (VT-CPFM-1).

    Parameters
    ----------
    power_kw : array_like [kW]
        Tractive power P.
    alpha0 : float [L/s]
        Idle fuel rate (used for P <= 0).
    alpha1 : float [L/(s kW)]
        Linear coefficient.
    alpha2 : float [L/(s kW^2)]
        Quadratic coefficient.
    out : ndarray, optional
        Preallocated float64 output (may be ``power_kw`` itself to work in place).

    Returns
    -------
    ndarray or float [L/s]
        Fuel rate; P == 0 gives alpha0 (both branches agree there).
    """
    power = np.asarray(power_kw, dtype=np.float64)
    scalar = power.ndim == 0
    # Eq. (5): f = a0 + a1 P+ + a2 P+^2 with P+ = max(P, 0) gives a0 for every P <= 0.
    p_pos = np.maximum(power, 0.0, out=out)
    rate = p_pos  # reuse the buffer: rate = (a2 P+ + a1) P+ + a0
    tmp = p_pos * alpha2
    tmp += alpha1
    rate *= tmp
    rate += alpha0
    return float(rate) if scalar else rate


def vehicle_power_kw(
    speed_m_s: np.ndarray | float,
    accel_m_s2: np.ndarray | float,
    *,
    vehicle: VehicleParameters,
    grade: np.ndarray | float = 0.0,
    elevation_m: np.ndarray | float = 0.0,
    out: np.ndarray | None = None,
) -> np.ndarray | float:
    """Tractive power [kW] of ``vehicle``, eqs. (3)-(4); see :func:`tractive_power_kw`."""
    return tractive_power_kw(
        speed_m_s,
        accel_m_s2,
        mass_kg=vehicle.mass_kg,
        drag_coefficient=vehicle.drag_coefficient,
        frontal_area_m2=vehicle.frontal_area_m2,
        grade=grade,
        elevation_m=elevation_m,
        rolling_coefficient=vehicle.rolling_coefficient,
        rolling_c1=vehicle.rolling_c1,
        rolling_c2=vehicle.rolling_c2,
        driveline_efficiency=vehicle.driveline_efficiency,
        out=out,
    )


def vehicle_fuel_rate_l_s(
    speed_m_s: np.ndarray | float,
    accel_m_s2: np.ndarray | float,
    *,
    vehicle: VehicleParameters,
    grade: np.ndarray | float = 0.0,
    elevation_m: np.ndarray | float = 0.0,
) -> np.ndarray | float:
    """Fuel rate [L/s] of ``vehicle`` at each sample, eqs. (3)-(5).

    Parameters as in :func:`trip_fuel_l`; returns an array of the broadcast shape (float for
    scalars). Use :func:`trip_fuel_l` for totals over large arrays (it works block-wise).
    """
    power = vehicle_power_kw(
        speed_m_s, accel_m_s2, vehicle=vehicle, grade=grade, elevation_m=elevation_m
    )
    out = None if np.ndim(power) == 0 else power
    return fuel_rate_l_s(
        power, alpha0=vehicle.alpha0, alpha1=vehicle.alpha1, alpha2=vehicle.alpha2, out=out
    )


def trip_fuel_l(
    speed_m_s: np.ndarray,
    accel_m_s2: np.ndarray,
    step_s: float,
    *,
    vehicle: VehicleParameters,
    grade: np.ndarray | float = 0.0,
    elevation_m: np.ndarray | float = 0.0,
    mask: np.ndarray | None = None,
    lengths: np.ndarray | None = None,
) -> np.ndarray | float:
    """Trip fuel: time integral of the eq. (5) rate over the last (time) axis.

    ``fuel = sum_i f(P_i) * step_s`` over the samples given, each standing for one step of
    ``step_s`` (pair speeds with :func:`ecosumo.physics.power.accel_forward_difference`, or, as
    the study does, give an engine's rows 1..K with their per-step acceleration). Works in row blocks, so a [1000, 12000] input needs only a few MB of scratch.

    Parameters
    ----------
    speed_m_s : ndarray [m/s], shape [steps] or [drivers, steps]
        Speed on a uniform grid.
    accel_m_s2 : ndarray [m/s^2], broadcastable to ``speed_m_s``
        Acceleration at each sample.
    step_s : float [s]
        Time step dt.
    vehicle : VehicleParameters
        Physical data and coefficients alpha0..alpha2.
    grade : array_like [-], broadcastable to ``speed_m_s``, default 0
        Road grade (rise/run) at each vehicle's position, evaluated by the caller.
    elevation_m : array_like [m], broadcastable to ``speed_m_s``, default 0
        Altitude at each vehicle's position (for C_h).
    mask : bool ndarray, broadcastable to ``speed_m_s``, optional
        Samples that belong to the trip (e.g. before arrival); the others add no fuel, idle
        included. Default: every sample.
    lengths : int ndarray [drivers], optional
        2-D input only, without ``mask``: row ``i``'s trip is its first ``lengths[i]`` samples
        (whatever the rest hold), bit for bit ``trip_fuel_l(speed_m_s[i, :lengths[i]], ...)``.

    Returns
    -------
    float or ndarray [L]
        Fuel per trip: a float for 1-D input, shape [drivers] for 2-D input.
    """
    if lengths is not None:  # one compiled pass, each row's sums stopping at its length
        fused, n = prefix_inputs(speed_m_s, accel_m_s2, grade, elevation_m, mask, lengths)
        return finish_fuel_l(fused, n, vehicle, step_s)
    speed = np.asarray(speed_m_s, dtype=np.float64)
    if speed.ndim not in (1, 2):
        raise ValueError("speed_m_s must have shape [steps] or [drivers, steps]")
    one_d = speed.ndim == 1
    speed2 = speed[None, :] if one_d else speed
    rows, steps = speed2.shape

    def _rows_view(x: np.ndarray | float) -> np.ndarray | float:
        arr = np.asarray(x, dtype=np.float64)
        if arr.ndim == 0:
            return float(arr)
        if one_d:
            arr = arr[None, ...] if arr.ndim == 1 else arr
        return np.broadcast_to(arr, (rows, steps))

    accel2 = _rows_view(accel_m_s2)
    grade2 = _rows_view(grade)
    elev2 = _rows_view(elevation_m)
    if mask is None:
        outside = None
        counts = np.full(rows, float(steps))
    else:
        mask_arr = np.asarray(mask, dtype=bool)
        if one_d and mask_arr.ndim == 1:
            mask_arr = mask_arr[None, :]
        outside = np.broadcast_to(~mask_arr, (rows, steps))
        counts = steps - outside.sum(axis=1, dtype=np.float64)
    sum_p = np.empty(rows, dtype=np.float64)
    sum_p2 = np.empty(rows, dtype=np.float64)
    fused = None if mask is not None or one_d else kernel_inputs(speed2, accel_m_s2, grade,
                                                                  elevation_m)
    if fused is not None:  # one compiled pass per row, the same bits as the blocks below
        return finish_fuel_l(fused, np.full(rows, steps, dtype=np.int64), vehicle, step_s)
    block = max(1, _BLOCK_ELEMENTS // max(steps, 1))
    buffer = np.empty((min(block, rows), steps), dtype=np.float64)
    for start in range(0, rows, block):
        stop = min(start + block, rows)
        out = buffer[: stop - start]

        def _take(x: np.ndarray | float) -> np.ndarray | float:
            return x if isinstance(x, float) else x[start:stop]

        vehicle_power_kw(
            speed2[start:stop],
            _take(accel2),
            vehicle=vehicle,
            grade=_take(grade2),
            elevation_m=_take(elev2),
            out=out,
        )
        np.maximum(out, 0.0, out=out)  # Eq. (5): only P > 0 adds to the idle rate
        if outside is not None:  # samples outside the trip add nothing (NaN-safe)
            np.copyto(out, 0.0, where=outside[start:stop])
        out.sum(axis=1, out=sum_p[start:stop])
        out *= out
        out.sum(axis=1, out=sum_p2[start:stop])
    fuel = _integrated(counts, sum_p, sum_p2, vehicle, step_s)
    return float(fuel[0]) if one_d else fuel


def finish_fuel_l(fused: tuple, lengths: np.ndarray, vehicle: VehicleParameters,
                  step_s: float) -> np.ndarray:
    """The compiled path of :func:`trip_fuel_l`: ``fused`` from ``kernel_inputs``, each row
    summed over its first ``lengths[i]`` samples."""
    sum_p, sum_p2 = np.empty(lengths.size), np.empty(lengths.size)
    fuel_row_sums(*fused[:4], lengths, fused[4],
                  *power_constants(vehicle, vehicle.driveline_efficiency), sum_p, sum_p2)
    return _integrated(lengths, sum_p, sum_p2, vehicle, step_s)


def _integrated(counts, sum_p, sum_p2, vehicle: VehicleParameters, step_s: float) -> np.ndarray:
    """Eq. (5) integrated from its per-row sums: sum_i (a0 + a1 P+_i + a2 P+_i^2) dt, over
    ``counts`` samples per row."""
    return (counts * vehicle.alpha0 + vehicle.alpha1 * sum_p + vehicle.alpha2 * sum_p2) * step_s


def fuel_economy_mpg(distance_m: np.ndarray | float, fuel_l: np.ndarray | float):
    """US miles per gallon from distance [m] and fuel [L]."""
    return (np.asarray(distance_m) / M_PER_MILE) / (np.asarray(fuel_l) / L_PER_US_GAL)
