"""Battery power and trip energy of a battery-electric car on the paper's eqs. (3)-(4).

The wheel power is eq. (3)-(4) of Ma & Wang (Rakha's VT-CPFM power model,
:func:`ecosumo.physics.power.tractive_power_kw`) with the driveline efficiency set to 1, i.e. the
force at the wheels times the speed. The battery sees (docs/electric-model.md)

* motoring, ``P_w > 0``:  ``P_bat = P_w / eta_drive``                                   (E1)
* braking, ``P_w <= 0``:  ``P_bat = eta_regen * max(P_w, -P_regen_max) * [v >= v_min]``    (E2)
* always:                 ``+ P_aux``                                                       (E3)

``eta_drive`` lumps gearbox, motor, inverter and battery discharge (battery -> wheel), ``eta_regen``
the share of braking power that reaches the battery (motor-versus-friction split, motor,
inverter, battery charge); the motor absorbs at most ``P_regen_max`` of braking power at the
wheels, and nothing below the speed ``v_min`` (a stated, hard cut-off). This is the structure of
Fiori, Ahn & Rakha, "Power-based electric vehicle energy consumption model: Model development and
validation", Applied Energy 168 (2016) 257-268 (VT-CPEM), with their deceleration-dependent
regenerative efficiency replaced by a constant calibrated from the EPA label
(:func:`ecosumo.physics.calibration.calibrate_electric_schedules`); an idling car costs ``P_aux``
only.

The trip energy is the time integral ``sum(P_bat dt)`` in kWh with exactly the contract of
:func:`ecosumo.physics.fuel.trip_fuel_l` (1-D -> float, [drivers, steps] -> [drivers], the same
mask); it is the *net* battery energy: recuperated energy is subtracted, and it can be negative
(a long descent). Energy drawn from the grid is ``battery energy / charge_efficiency``
(:func:`grid_energy_kwh`).

Pure numerical code: arrays in, arrays out; a *vehicle* is any object with the attributes of
:class:`ElectricVehicleParameters` (``ecosumo.vehicles.catalog.Vehicle`` with an ``electric``
block is one).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ._fuel_kernel import battery_row_sums, kernel_inputs, power_constants, prefix_inputs
from .power import tractive_power_kw

#: Seconds per hour: kW s -> kWh.
S_PER_H = 3600.0

#: Rows x steps handled per block in :func:`trip_energy_kwh` (as in ``fuel.trip_fuel_l``).
_BLOCK_ELEMENTS = 1 << 18


@dataclass(frozen=True)
class ElectricParameters:
    """The battery side of an electric car (eqs. E1-E3 of docs/electric-model.md).

    Attributes
    ----------
    drive_efficiency : float [-]
        eta_drive, battery -> wheel while motoring (0 < eta <= 1).
    regen_efficiency : float [-]
        eta_regen, wheel braking power -> battery (0 <= eta <= 1).
    max_regen_power_kw : float [kW]
        Largest braking power at the wheels the motor recovers (more is friction braking).
    min_regen_speed_m_s : float [m/s]
        Below this speed nothing is recovered.
    aux_power_kw : float [kW]
        Constant auxiliary draw (electronics, pumps; climate control if included), also at rest.
    charge_efficiency : float [-]
        Grid (AC) -> battery while charging; the EPA label counts grid energy.
    """

    drive_efficiency: float
    regen_efficiency: float
    max_regen_power_kw: float
    min_regen_speed_m_s: float
    aux_power_kw: float
    charge_efficiency: float


class ElectricVehicleParameters(Protocol):
    """What the energy functions read from a vehicle (units as in :func:`tractive_power_kw`)."""

    mass_kg: float
    drag_coefficient: float
    frontal_area_m2: float
    rolling_coefficient: float
    rolling_c1: float
    rolling_c2: float
    electric: ElectricParameters


def wheel_power_kw(
    speed_m_s: np.ndarray | float,
    accel_m_s2: np.ndarray | float,
    *,
    vehicle: ElectricVehicleParameters,
    grade: np.ndarray | float = 0.0,
    elevation_m: np.ndarray | float = 0.0,
    out: np.ndarray | None = None,
) -> np.ndarray | float:
    """Power at the wheels [kW]: eqs. (3)-(4) with the driveline efficiency 1 (v F / 3600)."""
    return tractive_power_kw(
        speed_m_s, accel_m_s2, mass_kg=vehicle.mass_kg,
        drag_coefficient=vehicle.drag_coefficient, frontal_area_m2=vehicle.frontal_area_m2,
        grade=grade, elevation_m=elevation_m, rolling_coefficient=vehicle.rolling_coefficient,
        rolling_c1=vehicle.rolling_c1, rolling_c2=vehicle.rolling_c2,
        driveline_efficiency=1.0,  # the drivetrain is eta_drive of eq. (E1), applied below
        out=out,
    )


def battery_power_from_wheel_kw(
    wheel_power: np.ndarray | float,
    speed_m_s: np.ndarray | float,
    *,
    electric: ElectricParameters,
    out: np.ndarray | None = None,
) -> np.ndarray | float:
    """Battery power [kW] from the wheel power, eqs. (E1)-(E3).

    Parameters
    ----------
    wheel_power : array_like [kW]
        P_w (positive: motoring, negative: braking).
    speed_m_s : array_like [m/s], broadcastable to ``wheel_power``
        Speed, for the regeneration cut-off.
    electric : ElectricParameters
    out : ndarray, optional
        Float64 output of the broadcast shape (may be ``wheel_power`` itself).

    Returns
    -------
    ndarray or float [kW]
        P_bat; negative while the battery is charged by braking.
    """
    p = np.asarray(wheel_power, dtype=np.float64)
    v = np.asarray(speed_m_s, dtype=np.float64)
    scalar = p.ndim == 0 and v.ndim == 0
    shape = np.broadcast_shapes(p.shape, v.shape)
    # (E2): the braking power the motor takes (at most its limit), times eta_regen
    braking = np.maximum(np.minimum(p, 0.0), -electric.max_regen_power_kw)
    braking *= electric.regen_efficiency
    if out is None:
        out = np.empty(shape, dtype=np.float64)
    np.maximum(p, 0.0, out=out)
    out *= 1.0 / electric.drive_efficiency  # (E1)
    np.copyto(out, out + braking, where=v >= electric.min_regen_speed_m_s)  # (E2) above v_min
    out += electric.aux_power_kw  # (E3)
    return float(out) if scalar else out


def battery_power_kw(
    speed_m_s: np.ndarray | float,
    accel_m_s2: np.ndarray | float,
    *,
    vehicle: ElectricVehicleParameters,
    grade: np.ndarray | float = 0.0,
    elevation_m: np.ndarray | float = 0.0,
) -> np.ndarray | float:
    """Battery power [kW] of ``vehicle`` at each sample, eqs. (3)-(4) and (E1)-(E3).

    Parameters as in :func:`trip_energy_kwh`; returns an array of the broadcast shape (float for
    scalars). Use :func:`trip_energy_kwh` for totals over large arrays (it works block-wise).
    """
    wheel = wheel_power_kw(speed_m_s, accel_m_s2, vehicle=vehicle, grade=grade,
                           elevation_m=elevation_m)
    out = None if np.ndim(wheel) == 0 else wheel  # wheel has the broadcast shape already
    return battery_power_from_wheel_kw(wheel, speed_m_s, electric=vehicle.electric, out=out)


def trip_energy_kwh(
    speed_m_s: np.ndarray,
    accel_m_s2: np.ndarray,
    step_s: float,
    *,
    vehicle: ElectricVehicleParameters,
    grade: np.ndarray | float = 0.0,
    elevation_m: np.ndarray | float = 0.0,
    mask: np.ndarray | None = None,
    lengths: np.ndarray | None = None,
) -> np.ndarray | float:
    """Net battery energy of a trip [kWh]: ``sum_i P_bat,i * step_s / 3600`` over the last axis.

    The contract of :func:`ecosumo.physics.fuel.trip_fuel_l`: each sample stands for one step of
    ``step_s``; works in row blocks.

    Parameters
    ----------
    speed_m_s : ndarray [m/s], shape [steps] or [drivers, steps]
        Speed on a uniform grid.
    accel_m_s2 : ndarray [m/s^2], broadcastable to ``speed_m_s``
        Acceleration at each sample.
    step_s : float [s]
        Time step dt.
    vehicle : ElectricVehicleParameters
        Physical data and the ``electric`` block.
    grade : array_like [-], broadcastable to ``speed_m_s``, default 0
        Road grade (rise/run) at each vehicle's position.
    elevation_m : array_like [m], broadcastable to ``speed_m_s``, default 0
        Altitude (for C_h).
    mask : bool ndarray, broadcastable to ``speed_m_s``, optional
        Samples that belong to the trip; the others add nothing, auxiliaries included.
    lengths : int ndarray [drivers], optional
        2-D input only, without ``mask``: row ``i``'s trip is its first ``lengths[i]`` samples,
        bit for bit ``trip_energy_kwh(speed_m_s[i, :lengths[i]], ...)``.

    Returns
    -------
    float or ndarray [kWh]
        Net battery energy per trip (recuperation subtracted): a float for 1-D input, shape
        [drivers] for 2-D input.
    """
    if lengths is not None:  # one compiled pass, each row's sum stopping at its length
        fused, n = prefix_inputs(speed_m_s, accel_m_s2, grade, elevation_m, mask, lengths)
        return finish_energy_kwh(fused, n, vehicle, step_s)
    speed = np.asarray(speed_m_s, dtype=np.float64)
    if speed.ndim not in (1, 2):
        raise ValueError("speed_m_s must have shape [steps] or [drivers, steps]")
    one_d = speed.ndim == 1
    speed2 = speed[None, :] if one_d else speed
    rows, steps = speed2.shape

    def _rows(x, dtype=np.float64) -> np.ndarray:
        arr = np.asarray(x, dtype=dtype)
        if one_d and arr.ndim == 1:
            arr = arr[None, :]
        return np.broadcast_to(arr, (rows, steps))

    accel2, grade2, elev2 = _rows(accel_m_s2), _rows(grade), _rows(elevation_m)
    inside = None if mask is None else _rows(mask, bool)
    total = np.empty(rows, dtype=np.float64)
    fused = None if mask is not None or one_d else kernel_inputs(speed2, accel_m_s2, grade,
                                                                  elevation_m)
    if fused is not None:  # one compiled pass per row, the same bits as the blocks below
        return finish_energy_kwh(fused, np.full(rows, steps, dtype=np.int64), vehicle, step_s)
    block = max(1, _BLOCK_ELEMENTS // max(steps, 1))
    buffer = np.empty((min(block, rows), steps), dtype=np.float64)
    for start in range(0, rows, block):
        rs = slice(start, min(start + block, rows))
        out = buffer[: rs.stop - start]
        wheel_power_kw(speed2[rs], accel2[rs], vehicle=vehicle, grade=grade2[rs],
                       elevation_m=elev2[rs], out=out)
        battery_power_from_wheel_kw(out, speed2[rs], electric=vehicle.electric, out=out)
        if inside is not None:  # samples outside the trip add nothing (NaN-safe)
            np.copyto(out, 0.0, where=~inside[rs])
        out.sum(axis=1, out=total[rs])
    energy = total * (step_s / S_PER_H)
    return float(energy[0]) if one_d else energy


def finish_energy_kwh(fused: tuple, lengths: np.ndarray, vehicle: ElectricVehicleParameters,
                      step_s: float) -> np.ndarray:
    """The compiled path of :func:`trip_energy_kwh`: ``fused`` from ``kernel_inputs``, each row
    summed over its first ``lengths[i]`` samples."""
    e = vehicle.electric
    total = np.empty(lengths.size, dtype=np.float64)
    battery_row_sums(*fused[:4], lengths, fused[4], *power_constants(vehicle, 1.0),
                     e.max_regen_power_kw, e.regen_efficiency, 1.0 / e.drive_efficiency,
                     e.min_regen_speed_m_s, e.aux_power_kw, total)
    return total * (step_s / S_PER_H)


def grid_energy_kwh(battery_energy_kwh: np.ndarray | float, *,
                    electric: ElectricParameters) -> np.ndarray | float:
    """Energy drawn from the grid [kWh] to put ``battery_energy_kwh`` back into the battery
    (``E / charge_efficiency``); what the EPA label and an electricity bill count."""
    grid = np.asarray(battery_energy_kwh, dtype=np.float64) / electric.charge_efficiency
    return float(grid) if grid.ndim == 0 else grid
