"""What every engine takes and returns: drivers, settings, and trajectories [drivers, steps]."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: SUMO's default vehicle length [m] (the leader's length enters the bumper-to-bumper gap).
LEADER_LENGTH_M = 5.0
FOLLOWER_LENGTH_M = 5.0
#: SUMO's default emergencyDecel for passenger cars [m/s^2] (limits IDM braking per step).
EMERGENCY_DECEL_M_S2 = 9.0
#: Where the leader's front starts on its edge [m] (room for the follower behind it).
LEADER_DEPART_POS_M = 20.0


@dataclass(frozen=True)
class Drivers:
    """IDM parameters per driver, arrays of shape [N]; ``driver_id`` is the global driver index."""

    a_m_s2: np.ndarray
    b_m_s2: np.ndarray
    T_s: np.ndarray
    s0_m: np.ndarray
    driver_id: np.ndarray

    def __post_init__(self) -> None:
        for name in ("a_m_s2", "b_m_s2", "T_s", "s0_m"):
            object.__setattr__(self, name, np.ascontiguousarray(getattr(self, name), dtype=float))
        object.__setattr__(self, "driver_id", np.ascontiguousarray(self.driver_id, dtype=np.int64))
        n = self.a_m_s2.shape
        if any(getattr(self, k).shape != n for k in ("b_m_s2", "T_s", "s0_m", "driver_id")):
            raise ValueError("all driver parameter arrays must have the same shape [N]")

    def __len__(self) -> int:
        return int(self.a_m_s2.size)

    def subset(self, sl: slice | np.ndarray) -> "Drivers":
        return Drivers(self.a_m_s2[sl], self.b_m_s2[sl], self.T_s[sl], self.s0_m[sl],
                       self.driver_id[sl])

    @classmethod
    def single(cls, a: float, b: float, T: float, s0: float) -> "Drivers":
        return cls(np.array([a]), np.array([b]), np.array([T]), np.array([s0]), np.array([0]))


@dataclass(frozen=True)
class EngineConfig:
    """Settings shared by the engines. One default, stated here.

    v0_m_s : desired speed of every follower [m/s]. 120 km/h... the paper does not state v0; a
        value above every leader speed in the shipped traces (max 35 m/s, CMAP morning trip) means
        followers are limited by the leader, not by v0.
    settle_s : time the leader stands still after the trace ends so followers can arrive.
    """

    step_s: float = 0.1
    v0_m_s: float = 38.0
    delta: float = 4.0
    stepping_s: float = 0.25
    settle_s: float = 60.0
    emergency_decel_m_s2: float = EMERGENCY_DECEL_M_S2


@dataclass
class Trajectories:
    """Leader and follower motion on the simulation grid.

    Shapes: ``time_s``, ``leader_*`` [T]; ``speed_m_s``, ``position_m``, ``gap_m``,
    ``accel_m_s2`` [N, T]. ``position_m`` is the follower's front-bumper distance from where the
    leader's front started (so the leader starts at 0 and the follower at -(length + s0)).
    Row k is the state after k steps (row 0 is the initial state at rest).
    Per driver [N]: ``collisions`` (steps with gap < 0 reported by SUMO/the engine),
    ``emergency_brakings`` (braking events that reached the emergency deceleration),
    ``min_gap_m``.
    """

    time_s: np.ndarray
    leader_speed_m_s: np.ndarray
    leader_position_m: np.ndarray
    speed_m_s: np.ndarray
    position_m: np.ndarray
    gap_m: np.ndarray
    accel_m_s2: np.ndarray
    collisions: np.ndarray
    emergency_brakings: np.ndarray
    min_gap_m: np.ndarray
    drivers: Drivers
    engine: str = ""
    meta: dict = field(default_factory=dict)

    @property
    def n_drivers(self) -> int:
        return int(self.speed_m_s.shape[0])

    @property
    def n_steps(self) -> int:
        return int(self.time_s.size)
