"""Per-driver trip results, integrated chunk by chunk as an engine streams its rows.

Both engines feed the same :class:`TripReducer` with the same chunking (the SUMO engine's full
trajectories are cut into chunks by :func:`ecosumo.engines.base.iter_chunks`), so trip fuel
(or an electric car's battery energy), distance and travel time come out bit for bit the same
whichever engine produced the motion.
Memory is O(drivers) plus the envelope [rows] and the few full trajectories that are kept
(sample drivers for figures, the drivers compared with SUMO's emission models).

Where a trip ends is a :class:`TripWindow` (docs/model.md, "Where a trip ends"): by default the
last row at which the follower drives at ``speed_m_s`` (0.1 m/s) or more, so the final creep of
an IDM follower towards its rest gap, up to 17 s below 0.1 m/s on the paper's commutes, is not
part of its trip; ``"at_rest"`` is the earlier rule (until it stops for good).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ecosumo.engines.base import Chunk
from ecosumo.study._reduction_kernel import envelope_columns, trip_scan
from ecosumo.study.consumption import of_vehicle
from ecosumo.traces.trace import Trace

#: Rows per chunk in studies, the same for every engine (bitwise-equal sums).
CHUNK_ROWS = 256
#: Sample drivers whose full speed and position are kept for the figures: the drivers with
#: ids below this, whatever the batching.
N_SAMPLES = 8
#: Envelope sums are exact fixed-point integers: each speed and squared speed is counted in
#: units of 2**-ENV_FRAC_BITS (it is floored to that grid, 4e-25) in three 32-bit limbs, so a
#: sum over drivers is the same integer in whatever order and batches they are added.
ENV_FRAC_BITS = 81
_LIMB_BITS, _LIMBS = 32, 3
#: Values the limbs hold: |x| < 2**(3 * 32 - 81) = 32768 (a speed below 181 m/s, squared).
ENV_MAX = 2.0 ** (_LIMB_BITS * _LIMBS - ENV_FRAC_BITS)
#: Trip-end rules: ``below_speed`` (the default) and ``at_rest`` (the earlier rule).
TRIP_END_RULES = ("below_speed", "at_rest")
#: Drivers whose limbs fixed_point_sum adds exactly (integers below 2**32 each, sums < 2**53).
_MAX_EXACT_ROWS = 2**21
#: Units of the top limb per unit of speed (fixed_point_sum's first scaling).
_ENV_SCALE = 2.0 ** (ENV_FRAC_BITS - _LIMB_BITS * (_LIMBS - 1))
_OUT_OF_RANGE = f"envelope values must be finite and below {ENV_MAX:g} in magnitude"
_TOO_MANY_ROWS = "fixed_point_sum adds at most 2**21 values per column exactly"


@dataclass(frozen=True)
class TripWindow:
    """When a trip ends; fuel, travel time, distance and the requirement all stop there.

    rule : ``"below_speed"`` -- the trip ends at the last row at which the vehicle's speed is at
        least ``speed_m_s``: the creep below it that follows (an IDM follower closing the last
        centimetres to its rest gap) is not part of the trip. ``"at_rest"`` -- the last row in
        which the vehicle moves at all (the earlier rule; it counts the creep).
    speed_m_s : the speed threshold of ``below_speed`` [m/s] (0.1 m/s = 0.36 km/h).
    """

    rule: str = "below_speed"
    speed_m_s: float = 0.1

    def end_row(self, speed_m_s: np.ndarray) -> int:
        """The trip's last row for one speed series [m/s] (row 0 is the start); 0 if none."""
        v = np.asarray(speed_m_s)
        hit = np.nonzero(v[1:] >= self.speed_m_s if self.rule == "below_speed" else v[1:] > 0)[0]
        return int(hit[-1]) + 1 if hit.size else 0


class TripReducer:
    """Integrate each vehicle's trip consumption, trip end, distance, envelopes per chunk.

    A combustion vehicle's consumption is eq. (5) fuel [L], an electric one's its net battery
    energy [kWh] (:mod:`ecosumo.study.consumption`); the sums below ("fuel") hold either.

    Parameters
    ----------
    trace : Trace
        The leader trace (grade and elevation at the follower's position).
    n_drivers, n_rows : int
        Drivers in the batch and rows of the simulation (``leader_schedule`` size).
    vehicles : dict name -> Vehicle
        Catalogue vehicles: ``trip_fuel_l`` or, for an electric one, ``trip_energy_kwh``
        integrates them (:meth:`Consumption.model`).
    keep : bool ndarray [N]
        Drivers whose full speed and position are kept (for the SUMO emission replay).
    envelope : bool
        Also collect the per-row speed envelope and sample trajectories.
    sample : bool ndarray [N], optional
        Drivers whose full speed and position go with the envelope (default: the first
        ``N_SAMPLES``; a study passes its drivers with ids below ``N_SAMPLES``).
    window : TripWindow
        Where each trip ends (default: :class:`TripWindow`'s).
    """

    def __init__(self, trace: Trace, n_drivers: int, n_rows: int, vehicles: dict, *,
                 keep: np.ndarray | None = None, envelope: bool = False,
                 window: TripWindow = TripWindow(), sample: np.ndarray | None = None) -> None:
        self.trace = trace
        self.vehicles = vehicles
        self.models = {name: of_vehicle(v).model() for name, v in vehicles.items()}
        self.window = window
        self.n, self.k = n_drivers, n_rows
        self.fuel_sum = {name: np.zeros(n_drivers) for name in vehicles}  # every step so far
        self.fuel_to_end = {name: np.zeros(n_drivers) for name in vehicles}  # steps 1..end_row
        # a trip end inside a chunk (not at its last column) is "pending": the steps of that
        # chunk up to it are kept and summed only if no later row supersedes it (few drivers)
        self._pending = np.zeros(n_drivers, dtype=bool)
        self._pending_sum = {name: np.zeros(n_drivers) for name in vehicles}
        self._pending_steps = np.zeros(n_drivers, dtype=np.int64)  # steps of the chunk kept
        self._pending_rows: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self.end_row = np.zeros(n_drivers, dtype=np.int64)  # last row that belongs to the trip
        self.max_speed = np.zeros(n_drivers)
        self.final_gap = np.zeros(n_drivers)
        self.final_speed = np.zeros(n_drivers)
        self.first_pos = np.zeros(n_drivers)
        self.end_pos = np.zeros(n_drivers)
        self.final_pos = np.zeros(n_drivers)
        self._prev_pos: np.ndarray | None = None
        self.keep = np.zeros(n_drivers, dtype=bool) if keep is None else np.asarray(keep, bool)
        n_keep = int(self.keep.sum())
        self.kept_speed = np.empty((n_keep, n_rows))
        self.kept_pos = np.empty((n_keep, n_rows))
        self.envelope = envelope
        if envelope:
            self.v_min, self.v_max = np.empty(n_rows), np.empty(n_rows)
            # exact sums of speed and squared speed over the batch (fixed_point_sum)
            self.v_sum = np.empty((_LIMBS, n_rows), dtype=np.int64)
            self.v_sq = np.empty((_LIMBS, n_rows), dtype=np.int64)
            if sample is None:
                sample = np.arange(n_drivers) < N_SAMPLES
            self.sample = np.asarray(sample, bool)
            m = int(self.sample.sum())
            self.sample_speed, self.sample_pos = np.empty((m, n_rows)), np.empty((m, n_rows))
            self.leader_speed, self.leader_pos = np.empty(n_rows), np.empty(n_rows)

    def __call__(self, chunk: Chunk) -> None:
        v, x, a = chunk.speed_m_s, chunk.position_m, chunk.accel_m_s2
        sl = slice(chunk.start, chunk.stop)
        if chunk.start == 0:
            self.first_pos[:] = x[:, 0]
            self.end_pos[:] = x[:, 0]
            self._prev_pos = x[:, 0].copy()
        # the trip rows (in a first chunk row 0, the insertion, is none): at_rest, row j moved
        # since row j-1; below_speed, row j is driven at the threshold speed or faster
        found = np.empty(self.n, dtype=bool)
        last_col = np.empty(self.n, dtype=np.int64)
        row_max = np.empty(self.n)
        trip_scan(v, x, self._prev_pos, chunk.start == 0, self.window.rule == "at_rest",
                  self.window.speed_m_s, found, last_col, row_max)
        self.end_row = np.where(found, chunk.start + last_col, self.end_row)
        self.end_pos = np.where(found, x[np.arange(self.n), last_col], self.end_pos)
        np.maximum(self.max_speed, row_max, out=self.max_speed)
        self._prev_pos = x[:, -1].copy()
        self.final_pos[:] = x[:, -1]
        self.final_speed[:] = v[:, -1]
        self.final_gap[:] = chunk.gap_m[:, -1]
        # Eq. (5) over the steps of this chunk (row 0, the insertion, is no step)
        s = 1 if chunk.start == 0 else 0
        if v.shape[1] > s:
            self._add_fuel(chunk, s, found, last_col - s)
        if self.keep.any():
            self.kept_speed[:, sl] = v[self.keep]
            self.kept_pos[:, sl] = x[self.keep]
        if self.envelope:
            # fixed_point_sum's limbs and v.min/max(axis=0) in one pass over the chunk, with
            # fixed_point_sum's refusals
            if self.n > _MAX_EXACT_ROWS:
                raise ValueError(_TOO_MANY_ROWS)
            if not envelope_columns(v, _ENV_SCALE, ENV_MAX, chunk.start, self.v_min, self.v_max,
                                    self.v_sum, self.v_sq):
                raise ValueError(_OUT_OF_RANGE)
            self.sample_speed[:, sl], self.sample_pos[:, sl] = v[self.sample], x[self.sample]
            self.leader_speed[sl] = chunk.leader_speed_m_s
            self.leader_pos[sl] = chunk.leader_position_m

    def _add_fuel(self, chunk: Chunk, s: int, found: np.ndarray, last_step: np.ndarray) -> None:
        """Add the chunk's steps ``s..`` to the running sums; ``last_step`` is the trip's last
        column of those steps where ``found`` (the trip's fuel then stops there)."""
        vs, as_, xs = chunk.speed_m_s[:, s:], chunk.accel_m_s2[:, s:], chunk.position_m[:, s:]
        grade = self.trace.grade_at(xs) if self.trace.has_elevation else 0.0
        elev = self.trace.elevation_at(xs) if self.trace.has_elevation else 0.0
        width = vs.shape[1]
        partial = np.flatnonzero(found & (last_step < width - 1))
        whole = found.copy()
        whole[partial] = False
        if self.window.rule != "at_rest":
            self._pending[whole] = False
            if partial.size:
                if self._pending_rows is None:
                    # zeros: the columns past a row's pending steps are read (grade_at) but
                    # never summed
                    self._pending_rows = tuple(np.zeros((self.n, chunk.n_rows)) for _ in range(3))
                for buf, rows in zip(self._pending_rows, (vs, as_, xs)):
                    buf[partial, :width] = rows[partial]
                self._pending[partial] = True
                self._pending_steps[partial] = last_step[partial] + 1
        for name, vehicle in self.vehicles.items():
            # the earlier rule ("at_rest") only needs the sum over every step: the idle rows after
            # the last movement are taken off exactly at the end (trip_total below)
            total = self.models[name](vs, as_, chunk.step_s, vehicle=vehicle, grade=grade,
                                      elevation_m=elev)
            if self.window.rule != "at_rest":
                self.fuel_to_end[name][whole] = self.fuel_sum[name][whole] + total[whole]
                self._pending_sum[name][partial] = self.fuel_sum[name][partial]
            self.fuel_sum[name] += total

    def _settle_pending(self, name: str, step_s: float) -> np.ndarray:
        """Consumption to the trip end, with the pending ends summed over their chunk's steps."""
        out = self.fuel_to_end[name].copy()
        pending = np.flatnonzero(self._pending)
        if not pending.size:
            return out
        # each pending row over its first _pending_steps samples in one call, bit for bit the
        # model of each row's slice alone (the ``lengths`` of trip_fuel_l / trip_energy_kwh)
        v, a, x = (buf[pending] for buf in self._pending_rows)
        has = self.trace.has_elevation
        part = self.models[name](v, a, step_s, vehicle=self.vehicles[name],
                                 grade=self.trace.grade_at(x) if has else 0.0,
                                 elevation_m=self.trace.elevation_at(x) if has else 0.0,
                                 lengths=self._pending_steps[pending])
        out[pending] = self._pending_sum[name][pending] + part
        return out

    def arrival_rows(self) -> np.ndarray:
        """Row at which each follower's trip ends; -1 if it has not ended in the last row
        (still moving, or with ``below_speed`` still at the threshold speed or faster)."""
        if self.window.rule == "at_rest":
            running = self.final_speed > 0.0
        else:
            running = self.final_speed >= self.window.speed_m_s
        return np.where(running, -1, self.end_row)

    def trip_end_rows(self) -> np.ndarray:
        """The trip's last row (a driver whose trip has not ended: the last row)."""
        arrival = self.arrival_rows()
        return np.where(arrival >= 0, arrival, self.k - 1)

    def trip_distance_m(self) -> np.ndarray:
        """Distance from the start to the trip's end [m] (to the last row if it has not ended)."""
        ended = self.arrival_rows() >= 0
        return np.where(ended, self.end_pos, self.final_pos) - self.first_pos

    def trip_fuel_l(self, name: str, step_s: float) -> np.ndarray:
        """Fuel over steps 1..trip end [L] of a combustion vehicle (a driver whose trip has not
        ended: to the end)."""
        if self.vehicles[name].is_electric:
            raise ValueError(f"{name} is electric: its trip is energy (trip_total), not fuel")
        return self.trip_total(name, step_s)

    def trip_total(self, name: str, step_s: float) -> np.ndarray:
        """The vehicle's consumption over steps 1..trip end: fuel [L] or, for an electric
        vehicle, net battery energy [kWh] (a driver whose trip has not ended: to the end)."""
        if self.window.rule == "at_rest":
            # After arrival the follower stands still: P = 0, the model gives its idle rate
            # (eq. (5): alpha0; an electric car: its auxiliary power), so the idle rows after
            # arrival are subtracted exactly from the sum over every step.
            last = self.trip_end_rows()
            return self.fuel_sum[name] - self._idle_per_step(name, step_s) * ((self.k - 1) - last)
        ended = self.arrival_rows() >= 0
        return np.where(ended, self._settle_pending(name, step_s), self.fuel_sum[name])

    def _idle_per_step(self, name: str, step_s: float) -> float:
        """One step's consumption standing still on the level."""
        vehicle = self.vehicles[name]
        if not vehicle.is_electric:
            return vehicle.alpha0 * step_s  # eq. (5) at P = 0, as before electric cars
        return float(self.models[name](np.zeros(1), np.zeros(1), step_s, vehicle=vehicle))


def fixed_point_sum(x: np.ndarray) -> np.ndarray:
    """Exact column sums of ``x`` [drivers, rows] in fixed point: int64 limbs [3, rows].

    Each value is floored to the grid 2**-ENV_FRAC_BITS and split exactly into three 32-bit
    limbs (scaling by powers of two and taking fractional parts are exact in binary floating
    point); the limbs are integers below 2**32, so their sums are exact in float64 for up to
    2**21 values per column (below 2**53), and do not depend on the order or grouping of the
    drivers. See :func:`fixed_point_value`.

    Raises
    ------
    ValueError
        A value is not finite or ``|x| >= ENV_MAX``.
    """
    t = np.asarray(x, dtype=float)
    if not np.all(np.abs(t) < ENV_MAX):  # also NaN
        raise ValueError(_OUT_OF_RANGE)
    if t.shape[0] > _MAX_EXACT_ROWS:
        raise ValueError(_TOO_MANY_ROWS)
    t = t * _ENV_SCALE  # units of the top limb
    out = np.empty((_LIMBS,) + t.shape[1:], dtype=np.int64)
    for j in range(_LIMBS):
        limb = np.floor(t)
        out[j] = limb.sum(axis=0)  # integers below 2**32 each: an exact float sum
        t -= limb
        t *= 2.0 ** _LIMB_BITS
    return out


def fixed_point_value(limbs: np.ndarray) -> list[int]:
    """The exact integers (in units of 2**-ENV_FRAC_BITS) that limbs [3, rows] stand for."""
    rows = np.asarray(limbs, dtype=np.int64).T.tolist()
    return [sum(int(q) << (_LIMB_BITS * (_LIMBS - 1 - j)) for j, q in enumerate(r)) for r in rows]


def envelope_mean_std(v_sum: np.ndarray, v_sq: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Mean and standard deviation [m/s] per row from exact sums (summed limbs) of ``n`` speeds.

    Both are computed in integers and rounded once (the variance n*S2 - S1**2 over n**2 is
    exact, so no cancellation), hence identical for any batching of the drivers.
    """
    scale = 1 << ENV_FRAC_BITS
    s1, s2 = fixed_point_value(v_sum), fixed_point_value(v_sq)
    mean = np.array([q / (n * scale) for q in s1])
    var = np.array([max(n * q2 * scale - q1 * q1, 0) / (n * n * scale * scale)
                    for q1, q2 in zip(s1, s2)])
    return mean, np.sqrt(var)
