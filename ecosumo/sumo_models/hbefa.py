"""SUMO 1.28's HBEFA3 and HBEFA4 fuel models, vectorised (a re-implementation, checked bit for bit).

SUMO's ``vehicle.getFuelConsumption`` for an HBEFA class is a polynomial in the vehicle's speed
and a slope-corrected acceleration, set to zero while the vehicle coasts. What these functions
compute was established by reading SUMO's sources and then measured against libsumo 1.28 itself on
followers of real traces (tests/test_sumo_models.py): every step agrees bit for bit.

- Acceleration seen by the polynomial: ``a + g sin(slope)`` with g = 9.80665 m/s2 and the slope in
  degrees converted as ``slope * pi / 180`` (the grade makes the engine work as if accelerating).
- HBEFA4: ``f0 + f1 v + f2 a + f3 v^2 + f4 v^3 + f5 a v + f6 a v^2`` [mg/s], not clipped.
- HBEFA3: ``max((f0 + f1 a v + f2 a^2 v + f3 v + f4 v^2 + f5 v^3) / 3.6, 0)`` [mg/s] (the HBEFA3
  fits are in g/h).
- Coasting: zero fuel when ``v > 0.5 m/s`` and the *measured* acceleration is below SUMO's coasting
  deceleration (:func:`coasting_decel_m_s2`), a line in v fitted by SUMO's authors to a reference
  vehicle model and scaled down proportionally below 10 km/h.

The floating-point operations are done in SUMO's order so the results are identical, not just
close. The coefficients are data (``data/sumo_emission_models.toml``), read from the installed
libsumo by :mod:`ecosumo.sumo_models.extract`.
"""

from __future__ import annotations

import numpy as np

#: Standard gravity SUMO's HBEFA models use for the slope correction of the acceleration [m/s2].
GRAVITY_M_S2 = 9.80665
#: Gravity in SUMO's coasting rule [m/s2] (PHEMlight's constant; 9.80665 misclassifies a step of
#: the Bremen test trace, 9.81 none).
COASTING_GRAVITY_M_S2 = 9.81
#: Below this speed SUMO never treats a vehicle as coasting [m/s] (PHEMlight's ZERO_SPEED_ACCURACY).
COASTING_MIN_SPEED_M_S = 0.5
#: Speed below which the coasting deceleration is scaled down linearly to 0 [m/s] (10 km/h).
COASTING_FULL_SPEED_M_S = 10 / 3.6
#: Slope factor of SUMO's coasting line: area/mass * this + the next [1/s].
_COAST_INCL_PER_AREA_MASS = -9.05337017
_COAST_INCL_OFFSET = -0.00017774
#: Mass term and constant of SUMO's coasting line [m/s2 per kg], [m/s2]; the line pivots at 20 m/s.
_COAST_PER_MASS = 0.00001066
_COAST_OFFSET = -0.38347107
_COAST_PIVOT_M_S = 20.0
#: The HBEFA3 fits give g/h; SUMO divides by this to get mg/s.
HBEFA3_G_H_PER_MG_S = 3.6


def front_area_m2(width_m: float, height_m: float) -> float:
    """Frontal area SUMO's coasting rule uses for a vType without one: the inscribed ellipse [m2]."""
    return width_m * height_m * np.pi / 4.0


def slope_corrected_accel_m_s2(accel_m_s2, slope_deg):
    """The acceleration SUMO's HBEFA polynomials see: ``a + g sin(slope)`` [m/s2]."""
    return accel_m_s2 + GRAVITY_M_S2 * np.sin(np.asarray(slope_deg) * np.pi / 180.0)


def coasting_decel_m_s2(speed_m_s, slope_deg, *, mass_kg: float, front_area_m2: float):
    """SUMO's coasting threshold [m/s2, <= 0]: below it an HBEFA vehicle burns no fuel.

    ``min(0, incl * v + c_m * mass + c - 20 * incl - 9.81 sin(slope))`` with
    ``incl = area / mass * k1 + k2``, evaluated at 10 km/h and scaled by ``v / (10 km/h)`` below
    that speed. ``mass_kg`` and ``front_area_m2`` are the vType's energy parameters (SUMO's
    defaults for a passenger vType when none are set).
    """
    v = np.asarray(speed_m_s, dtype=float)
    grad = COASTING_GRAVITY_M_S2 * np.sin(np.asarray(slope_deg) * np.pi / 180.0)
    incl = front_area_m2 / mass_kg * _COAST_INCL_PER_AREA_MASS + _COAST_INCL_OFFSET
    mass_term = _COAST_PER_MASS * mass_kg
    pivot_term = _COAST_PIVOT_M_S * incl

    def line(speed):  # summed left to right, as SUMO does
        return np.minimum(0.0, incl * speed + mass_term + _COAST_OFFSET - pivot_term - grad)

    low = v < COASTING_FULL_SPEED_M_S
    return np.where(low, v / COASTING_FULL_SPEED_M_S * line(COASTING_FULL_SPEED_M_S), line(v))


def hbefa4_fuel_mg_s(speed_m_s, accel_m_s2, slope_deg, *, coefficients, mass_kg: float,
                     front_area_m2: float):
    """SUMO 1.28's HBEFA4 fuel rate [mg/s] at speed [m/s], acceleration [m/s2], slope [deg].

    ``coefficients``: the class's 7 fuel coefficients (f0..f6, see the module docstring).
    """
    f, v, a_meas, a = _inputs("HBEFA4", 7, coefficients, speed_m_s, accel_m_s2, slope_deg)
    rate = f[0] + f[1] * v + f[2] * a + f[3] * v * v + f[4] * v * v * v + f[5] * a * v \
        + f[6] * a * v * v
    return _unless_coasting(rate, v, a_meas, slope_deg, mass_kg, front_area_m2)


def hbefa3_fuel_mg_s(speed_m_s, accel_m_s2, slope_deg, *, coefficients, mass_kg: float,
                     front_area_m2: float):
    """SUMO 1.28's HBEFA3 fuel rate [mg/s] at speed [m/s], acceleration [m/s2], slope [deg].

    ``coefficients``: the class's 6 fuel coefficients (f0..f5, see the module docstring).
    """
    f, v, a_meas, a = _inputs("HBEFA3", 6, coefficients, speed_m_s, accel_m_s2, slope_deg)
    poly = f[0] + f[1] * a * v + f[2] * a * a * v + f[3] * v + f[4] * v * v + f[5] * v * v * v
    rate = np.maximum(poly / HBEFA3_G_H_PER_MG_S, 0.0)
    return _unless_coasting(rate, v, a_meas, slope_deg, mass_kg, front_area_m2)


def _inputs(model: str, k: int, coefficients, speed_m_s, accel_m_s2, slope_deg):
    f = [float(c) for c in coefficients]
    if len(f) != k:
        raise ValueError(f"{model} wants {k} fuel coefficients, got {len(f)}")
    v = np.asarray(speed_m_s, dtype=float)
    a_meas = np.asarray(accel_m_s2, dtype=float)
    return f, v, a_meas, slope_corrected_accel_m_s2(a_meas, slope_deg)


def _unless_coasting(rate, v, a_meas, slope_deg, mass_kg: float, front_area_m2: float):
    """Zero where SUMO treats the vehicle as coasting (compared with the measured acceleration)."""
    coasting = (v > COASTING_MIN_SPEED_M_S) & (
        a_meas < coasting_decel_m_s2(v, slope_deg, mass_kg=mass_kg, front_area_m2=front_area_m2))
    return np.where(coasting, 0.0, rate)
