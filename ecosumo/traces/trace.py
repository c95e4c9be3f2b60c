"""The leader: a speed trace on a uniform time grid, with distance and (optionally) elevation.

Readers build a :class:`Trace` from a file in SI units; cleaning and resampling are separate steps
(``ecosumo.traces.clean``, ``ecosumo.traces.resample``) that return new traces.
"""

from __future__ import annotations

import dataclasses
import hashlib
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class Trace:
    """A leader speed trace.

    Attributes
    ----------
    name : str
        Short label (e.g. ``"udds"`` or ``"2007-05-24 15:31:46"``).
    time_s : ndarray [s]
        Sample times; uniform grid starting at 0 (readers of irregular data give the raw times,
        ``resample`` makes them uniform; see :attr:`is_uniform`).
    speed_m_s : ndarray [m/s]
        Speed at each time.
    profile_distance_m, profile_elevation_m : ndarray or None [m]
        Elevation as a function of distance along the trace (increasing distance), where known.
    source : str
        File the trace came from (for messages and the manifest).
    meta : dict
        Reader facts: start timestamp, repairs made by each cleaning step, etc.
    """

    name: str
    time_s: np.ndarray
    speed_m_s: np.ndarray
    profile_distance_m: np.ndarray | None = None
    profile_elevation_m: np.ndarray | None = None
    source: str = ""
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        time_s = np.ascontiguousarray(self.time_s, dtype=float)
        speed = np.ascontiguousarray(self.speed_m_s, dtype=float)
        if time_s.shape != speed.shape or time_s.ndim != 1:
            raise ValueError("time_s and speed_m_s must be 1-D arrays of the same length")
        object.__setattr__(self, "time_s", time_s)
        object.__setattr__(self, "speed_m_s", speed)
        if (self.profile_distance_m is None) != (self.profile_elevation_m is None):
            raise ValueError("give both profile_distance_m and profile_elevation_m, or neither")
        if self.profile_distance_m is not None:
            object.__setattr__(self, "profile_distance_m", np.asarray(self.profile_distance_m, float))
            object.__setattr__(self, "profile_elevation_m", np.asarray(self.profile_elevation_m, float))

    # --- derived quantities -------------------------------------------------------------------
    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1] - self.time_s[0]) if self.time_s.size else 0.0

    @property
    def step_s(self) -> float:
        """The grid step [s] (median spacing; exact on a uniform grid)."""
        return float(np.median(np.diff(self.time_s))) if self.time_s.size > 1 else 0.0

    @property
    def is_uniform(self) -> bool:
        d = np.diff(self.time_s)
        return bool(d.size and np.allclose(d, d[0], rtol=0, atol=1e-9))

    @property
    def distance_m(self) -> np.ndarray:
        """Cumulative distance [m] at each sample: trapezoidal integral of speed over time."""
        inc = 0.5 * (self.speed_m_s[1:] + self.speed_m_s[:-1]) * np.diff(self.time_s)
        return np.concatenate([[0.0], np.cumsum(inc)])

    @property
    def total_distance_m(self) -> float:
        return float(self.distance_m[-1]) if self.time_s.size else 0.0

    @property
    def has_elevation(self) -> bool:
        return self.profile_distance_m is not None

    def elevation_at(self, distance_m: np.ndarray | float) -> np.ndarray:
        """Elevation [m] at distances along the trace (0 where unknown; held beyond the ends)."""
        d = np.asarray(distance_m, dtype=float)
        if not self.has_elevation:
            return np.zeros_like(d)
        return np.interp(d, self.profile_distance_m, self.profile_elevation_m)

    def grade_at(self, distance_m: np.ndarray | float) -> np.ndarray:
        """Road grade (rise/run, a fraction) at distances: slope of the piecewise-linear profile."""
        d = np.asarray(distance_m, dtype=float)
        if not self.has_elevation or self.profile_distance_m.size < 2:
            return np.zeros_like(d)
        x, z = self.profile_distance_m, self.profile_elevation_m
        seg_grade = np.diff(z) / np.maximum(np.diff(x), 1e-9)
        idx = np.clip(np.searchsorted(x, d, side="right") - 1, 0, seg_grade.size - 1)
        return seg_grade[idx]

    def content_hash(self) -> str:
        """Hash of the numbers (not the name): equal traces give equal hashes."""
        h = hashlib.sha256()
        for arr in (self.time_s, self.speed_m_s, self.profile_distance_m, self.profile_elevation_m):
            h.update(b"-" if arr is None else np.ascontiguousarray(arr, dtype="<f8").tobytes())
        return h.hexdigest()[:16]

    def replace(self, **changes) -> "Trace":
        return dataclasses.replace(self, **changes)
