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
  deceleration (``_hbefa_kernel.coasting_decel``), a line in v fitted by SUMO's authors to a reference
  vehicle model and scaled down proportionally below 10 km/h.

The floating-point operations are done in SUMO's order so the results are identical, not just
close. The coefficients are data (``data/sumo_emission_models.toml``), read from the installed
libsumo by :mod:`ecosumo.sumo_models.extract`.
"""

from __future__ import annotations

import numpy as np

from ecosumo.sumo_models import _hbefa_kernel as _k

#: Number of fuel coefficients of each model.
N_COEFFICIENTS = {3: 6, 4: 7}


def front_area_m2(width_m: float, height_m: float) -> float:
    """Frontal area SUMO's coasting rule uses for a vType without one: the inscribed ellipse [m2]."""
    return width_m * height_m * np.pi / 4.0


class HBEFAModel:
    """One HBEFA3 or HBEFA4 class: its fuel coefficients and the vType constants of coasting."""

    def __init__(self, model: int, coefficients, *, mass_kg: float, front_area_m2: float):
        if model not in N_COEFFICIENTS:
            raise ValueError(f"HBEFA model must be 3 or 4, got {model!r}")
        f = np.asarray(coefficients, dtype=float)
        if f.shape != (N_COEFFICIENTS[model],):
            raise ValueError(f"HBEFA{model} wants {N_COEFFICIENTS[model]} fuel coefficients, "
                             f"got {f.shape}")
        self.model, self.coefficients = model, f
        self.mass_kg, self.front_area_m2 = float(mass_kg), float(front_area_m2)

    def fuel_mg_s(self, speed_m_s, accel_m_s2, slope_deg) -> np.ndarray:
        """Fuel rate [mg/s] at speed [m/s], measured acceleration [m/s2] and slope [deg]."""
        v, a, s = np.broadcast_arrays(*(np.asarray(x, dtype=float)
                                        for x in (speed_m_s, accel_m_s2, slope_deg)))
        flat = [np.ascontiguousarray(x).ravel() for x in (v, a, s)]
        return _k.hbefa_rates(self.model, self.coefficients, *flat, self.mass_kg,
                              self.front_area_m2).reshape(v.shape)

    def trip_sum_mg_s(self, speed_m_s, accel_m_s2, slope_deg, n_steps) -> np.ndarray:
        """Per driver (rows of [N, K] arrays): the rates of columns 0..n_steps-1 summed in time
        order from 0.0, as the SUMO replay accumulates them [mg/s summed over steps]."""
        arrays = [np.ascontiguousarray(x, dtype=float) for x in (speed_m_s, accel_m_s2, slope_deg)]
        n = np.ascontiguousarray(n_steps, dtype=np.int64)
        return _k.hbefa_trip_sums(self.model, self.coefficients, *arrays, n, self.mass_kg,
                                  self.front_area_m2)
