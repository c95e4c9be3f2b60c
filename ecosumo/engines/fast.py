"""A compiled re-implementation of SUMO 1.28's IDM, step for step: same inputs, same outputs.

Each driver's follower replays the SUMO engine's pair (``ecosumo.engines.sumo``): inserted at
rest ``s0`` behind the leader (row 0), then in step k the leader moves with ``schedule[k]`` while
the follower's IDM plans from the leader's speed and back position of row k-1 (SUMO plans every
vehicle before moving any). The arithmetic is SUMO's own, operation for operation
(:mod:`ecosumo.engines._idm_kernel`): IDM sub-steps, the 1e-3 clamps, ``finalizeSpeed`` with
comfortable and emergency deceleration, the ``NUMERICAL_EPS_SPEED`` clamp and the Euler position
update, all in SUMO's lane coordinates (leader front at ``LEADER_DEPART_POS_M``), shifted to the
engines' common frame at the end exactly as the SUMO engine does.

Agreement with the SUMO engine (``tests/test_engines.py``): **bit-exact** -- speed, position,
gap and acceleration differ by 0.0 -- on the CMAP afternoon commute of 2007-05-24 and the EPA
UDDS at step 0.1 s and 1 s for drivers spanning Table 1 (a 0.2-2, b 1-3, T 0.8-2, s0 1-3, the 16
corners included), on a leader that stops from 30 m/s in one step (emergency braking, and
collisions, which SUMO keeps as overlaps), and with delta = 2.5. Exactness needs libm's pow
(SUMO calls it); the kernel reproduces it without paying for it on every call
(:func:`ecosumo._intrinsics.pow_libm`). ``collisions`` counts collision onsets (bumper
gap below -1e-3 m, SUMO's test, counted in the step it begins, as SUMO reports new collisions).

Where the traces do not reach, the kernel still follows SUMO: the arrival bound of the final edge
(``MSCFModel_IDM::freeSpeed`` with a gap of 1e6 m) never binds while the leader is below the lane
limit and the bumper gap below ``1e5 * s0 / (v_lane * T)`` (1.3 km at s0 = 1 m, T = 2 s): its
interaction term is then at least 100 times smaller than the leader's, so it is evaluated only
beyond that gap or when the leader is faster (both in the test's drive-away leader).

Cost on one core of this 2-core VM (``benchmarks/bench_engines.py``, UDDS, 1,000 drivers, CPU
time at load 2.4-4.6): without a reducer, the streamed engine, 5.0-7.5 ns per driver-step at
step 0.1 s and 17-19 ns at 1 s (four IDM sub-steps): the step and the per-driver summary
(brakings, minimum gap) are one pass that writes no chunk, 300-460 times less than the quiet
machine's SUMO engine (issue 22: >= 250x; docs/statistics.md counts the operations and the
floor they set, ~3 ns). With a reducer the chunk is written and derived in a second pass (9.0 and 27
ns with a reducer that does nothing; deriving inside the step while writing four arrays was
slower). :func:`simulate` costs more for its [N, K] arrays (18-20 ns in wall time in that run,
60-120 ns in earlier ones: fresh memory is slow to touch in this VM). The kernel releases the
GIL. The first call in a fresh environment compiles the kernel (about 2 s); the compiled code
is cached on disk (numba ``cache=True``), later processes load it in about 0.3 s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ecosumo.engines import _idm_kernel as kernel
from ecosumo.drivers import Drivers
from ecosumo.engines.base import (LEADER_DEPART_POS_M, LEADER_LENGTH_M, Chunk,
                                  EngineConfig, Trajectories, assemble, follower_depart_pos,
                                  leader_schedule)
from ecosumo.errors import EcosumoError
from ecosumo.engines.network import EDGE_SPEED_M_S, edge_length_for
from ecosumo.traces.trace import Trace

NAME = "fast"
#: Values per block array handed to a reducer by default (2**18 doubles = 2 MB each).
CHUNK_VALUES = 2**18
#: Tolerance of the emergency-braking test on the acceleration [m/s^2] (as in ``base.assemble``).
_EMERGENCY_TOL_M_S2 = 1e-6


#: advance's derive arguments when it only steps (``simulate``: ``base.assemble`` derives;
#: ``simulate_reduce`` with a reducer: ``derive_chunk`` on the written chunk).
_NO_DERIVE = (False, np.empty(0), np.empty(0), np.empty(0, dtype=np.int64), np.empty(0),
              np.empty(0, dtype=np.bool_))


@dataclass(frozen=True)
class _Setup:
    """Everything the kernel needs, in SUMO's lane coordinates."""

    schedule: np.ndarray
    leader_speed: np.ndarray
    leader_pos_lane: np.ndarray
    leader_back_lane: np.ndarray
    depart_pos_lane: np.ndarray
    args: tuple
    dt: float
    iters: int


def _setup(trace: Trace, drivers: Drivers, config: EngineConfig) -> _Setup:
    if len(drivers) == 0:
        raise EcosumoError("no drivers to simulate")
    schedule = leader_schedule(trace, config)
    # SUMO's TS is DELTA_T (integer milliseconds) / 1000.
    dt = round(config.step_s * 1000.0) / 1000.0
    iters = max(1, int(dt / config.stepping_s + 0.5))
    lead_v, lead_x = kernel.leader_lane_motion(schedule, LEADER_DEPART_POS_M, dt)
    a, b, tau, s0 = drivers.a_m_s2, drivers.b_m_s2, drivers.T_s, drivers.s0_m
    emergency = np.maximum(config.emergency_decel_m_s2, b)
    comfort = np.maximum(b, np.minimum(emergency, 1.5))
    lane_max = min(config.v0_m_s, EDGE_SPEED_M_S)  # MSLane::getVehicleMaxSpeed, speedFactor 1
    with np.errstate(divide="ignore"):
        free_gap_guard = 1e5 * s0 / (lane_max * tau)
    lane_end = edge_length_for(trace, LEADER_DEPART_POS_M)
    two_sqrt_ab = 2.0 * np.sqrt(a * b)
    args = (a, tau, s0, two_sqrt_ab, comfort, emergency, free_gap_guard,
            float(config.v0_m_s), float(lane_max), float(lane_end), float(config.delta), dt, iters)
    depart = np.array([follower_depart_pos(float(s)) for s in s0])
    return _Setup(schedule, lead_v, lead_x, lead_x - LEADER_LENGTH_M, depart, args, dt, iters)


def simulate(trace: Trace, drivers: Drivers, config: EngineConfig = EngineConfig()) -> Trajectories:
    """Simulate every driver behind the trace; the same result as ``sumo.simulate``.

    Parameters
    ----------
    trace : Trace
        Leader trace on the simulation grid (``config.step_s``), at rest at both ends.
    drivers : Drivers
        IDM parameters (a [m/s^2], b [m/s^2], T [s], s0 [m]).
    config : EngineConfig

    Returns
    -------
    Trajectories
        Rows 0..K: row 0 at insertion (all at rest), row k after k steps; arrays [N, K+1].
        ``collisions`` counts collision onsets (bumper gap below -1e-3 m, SUMO's rule).
        Memory: four [N, K+1] float arrays; use :func:`simulate_reduce` for large studies.
    """
    s = _setup(trace, drivers, config)
    n, k_rows = len(drivers), s.schedule.size
    speed = np.empty((n, k_rows))
    pos = np.empty((n, k_rows))
    speed[:, 0] = 0.0
    pos[:, 0] = s.depart_pos_lane - LEADER_DEPART_POS_M
    state_v = np.zeros(n)
    state_x = s.depart_pos_lane.copy()
    colliding = np.zeros(n, dtype=np.bool_)
    collisions = np.zeros(n, dtype=np.int64)
    kernel.advance(*s.args, s.leader_speed, s.leader_back_lane, 1, k_rows, state_v, state_x,
                   colliding, collisions, speed, pos, LEADER_DEPART_POS_M, 1, *_NO_DERIVE)
    traj = assemble(s.schedule, s.leader_pos_lane - LEADER_DEPART_POS_M, speed, pos, collisions,
                    drivers, config, engine=NAME)
    traj.meta["substeps"] = s.iters
    return traj


@dataclass
class StreamSummary:
    """Per-driver results of :func:`simulate_reduce` [N] (as in :class:`Trajectories`)."""

    n_steps: int
    step_s: float
    collisions: np.ndarray
    emergency_brakings: np.ndarray
    min_gap_m: np.ndarray
    final_speed_m_s: np.ndarray
    final_position_m: np.ndarray
    drivers: Drivers
    engine: str = NAME
    meta: dict = field(default_factory=dict)


def simulate_reduce(trace: Trace, drivers: Drivers, config: EngineConfig = EngineConfig(),
                    reducer: Callable[[Chunk], None] | None = None, *,
                    chunk_steps: int | None = None) -> StreamSummary:
    """Simulate like :func:`simulate` without keeping [N, K] arrays: stream time chunks.

    ``reducer(chunk)`` is called once per chunk, in time order, with a :class:`Chunk` of
    ``chunk_steps`` rows (the last may be shorter); the first chunk starts with row 0. Integrate
    fuel and similar per-driver sums there, e.g.::

        total = np.zeros(len(drivers))
        def fuel(chunk):
            total += fuel_rate(chunk.speed_m_s, chunk.accel_m_s2).sum(axis=1) * chunk.step_s
        summary = simulate_reduce(trace, drivers, config, fuel)

    Parameters
    ----------
    trace, drivers, config : as for :func:`simulate`.
    reducer : callable, optional
        Called with each :class:`Chunk`; its return value is ignored.
    chunk_steps : int, optional
        Rows per chunk (default: ``CHUNK_VALUES // N``, at least 1: about 2 MB per block).

    Returns
    -------
    StreamSummary
        Collision onsets, emergency brakings and minimum gap per driver (equal to those of
        :func:`simulate`), and the final speed [m/s] and position [m].
    """
    s = _setup(trace, drivers, config)
    n, k_rows, dt = len(drivers), s.schedule.size, config.step_s
    if chunk_steps is None:
        chunk_steps = max(1, CHUNK_VALUES // n)
    if chunk_steps < 1:
        raise EcosumoError(f"chunk_steps must be at least 1, got {chunk_steps}")
    chunk_steps = min(chunk_steps, k_rows)
    emergency = np.maximum(config.emergency_decel_m_s2, drivers.b_m_s2)
    limit = -(emergency - _EMERGENCY_TOL_M_S2)  # as base.assemble
    brake_drop = kernel.division_thresholds(limit, dt)  # dv / dt <= limit iff dv <= brake_drop
    leader_pos = s.leader_pos_lane - LEADER_DEPART_POS_M
    leader_gap_pos = leader_pos - LEADER_LENGTH_M  # derive_chunk's (leader_pos - length)
    cols = chunk_steps if reducer is not None else 1  # without a reducer only row 0 is kept
    buf_v = np.empty((n, cols))
    buf_x = np.empty((n, cols))
    buf_a = np.empty((n, cols))
    buf_g = np.empty((n, cols))
    none = np.empty((n, 0))
    state_v = np.zeros(n)
    state_x = s.depart_pos_lane.copy()
    colliding = np.zeros(n, dtype=np.bool_)
    collisions = np.zeros(n, dtype=np.int64)
    brakings = np.zeros(n, dtype=np.int64)
    min_gap = np.full(n, np.inf)
    prev_v = np.zeros(n)
    prev_limit = np.zeros(n, dtype=np.bool_)
    for start in range(0, k_rows, chunk_steps):
        stop = min(start + chunk_steps, k_rows)
        t = stop - start
        first = 0
        if start == 0:
            buf_v[:, 0] = 0.0
            buf_x[:, 0] = s.depart_pos_lane - LEADER_DEPART_POS_M
            first = 1
        if reducer is None:  # one pass, nothing written (issue 22): derive_chunk's work on
            if first:  # the values just computed; row 0 as derive_chunk does it
                kernel.derive_chunk(buf_v, buf_x, 1, leader_pos[:1], LEADER_LENGTH_M, prev_v,
                                    prev_limit, True, limit, dt, buf_a, buf_g, brakings,
                                    min_gap)
            kernel.advance(*s.args, s.leader_speed, s.leader_back_lane, start + first, stop,
                           state_v, state_x, colliding, collisions, none, none,
                           LEADER_DEPART_POS_M, first, True, leader_gap_pos, brake_drop,
                           brakings, min_gap, prev_limit)
            continue
        # With a reducer the chunk is written and then derived in a second pass: deriving in
        # the step's loop, writing four arrays there, was slower (21.5 against 17.2 ns per
        # driver-step at 1,000 drivers, CPU time, docs/statistics.md).
        kernel.advance(*s.args, s.leader_speed, s.leader_back_lane, start + first, stop,
                       state_v, state_x, colliding, collisions, buf_v, buf_x,
                       LEADER_DEPART_POS_M, first, *_NO_DERIVE)
        kernel.derive_chunk(buf_v, buf_x, t, leader_pos[start:stop], LEADER_LENGTH_M, prev_v,
                            prev_limit, start == 0, limit, dt, buf_a, buf_g, brakings, min_gap)
        reducer(Chunk(start=start, stop=stop, step_s=dt, time_s=np.arange(start, stop) * dt,
                      leader_speed_m_s=s.schedule[start:stop],
                      leader_position_m=leader_pos[start:stop], speed_m_s=buf_v[:, :t],
                      accel_m_s2=buf_a[:, :t], position_m=buf_x[:, :t], gap_m=buf_g[:, :t],
                      drivers=drivers))
    return StreamSummary(n_steps=k_rows, step_s=dt, collisions=collisions,
                         emergency_brakings=brakings, min_gap_m=min_gap,
                         final_speed_m_s=state_v.copy(),
                         final_position_m=state_x - LEADER_DEPART_POS_M, drivers=drivers,
                         meta={"substeps": s.iters, "chunk_steps": chunk_steps})
