"""The SUMO engine (SUMO really runs) and the fast engine's agreement with it.

Traces: the EPA UDDS (data/cycles/udds.csv) and the CMAP commute of Thursday 2007-05-24 that
departs 15:31:46 (data/commutes/cmap_4107032_1), read with the package's readers and resampled
onto the step; two synthetic leaders for edge cases (a leader that drives away at 50 m/s, one
that stops from 30 m/s in one step). Drivers: the 16 corners of the paper's Table 1 ranges
(a 0.2-2 m/s^2, b 1-3 m/s^2, T 0.8-2 s, s0 1-3 m, read from scenarios/paper.toml), the middle,
and seven uniform draws. Each SUMO run is made once per module and shared by the tests.
"""

from __future__ import annotations

import functools
import itertools
import multiprocessing as mp
import tomllib
from pathlib import Path

import numpy as np
import pytest

from ecosumo.engines import fast, sumo
from ecosumo.drivers import Drivers
from ecosumo.engines.base import (FOLLOWER_LENGTH_M, LEADER_LENGTH_M, EngineConfig,
                                  Trajectories)
from ecosumo.errors import EcosumoError
from ecosumo.traces.io import load_traces
from ecosumo.traces.resample import resample
from ecosumo.traces.trace import Trace

ROOT = Path(__file__).resolve().parent.parent
UDDS = ROOT / "data" / "cycles" / "udds.csv"
CMAP = ROOT / "data" / "commutes" / "cmap_4107032_1"
COMMUTE_TRIP = "2007-05-24 15:31"
STEPS_S = (0.1, 1.0)
#: SUMO's NUMERICAL_EPS: a collision is a bumper gap below -1e-3 m.
COLLISION_GAP_M = -1e-3
#: Parity contract of the fast engine (the brief's): speeds to 1e-9 m/s, positions to 1e-6 m.
SPEED_TOL_M_S = 1e-9
POSITION_TOL_M = 1e-6


def table1_ranges() -> dict[str, tuple[float, float]]:
    with open(ROOT / "scenarios" / "paper.toml", "rb") as fh:
        ranges = tomllib.load(fh)["drivers"]["ranges"]
    return {k: tuple(map(float, v)) for k, v in ranges.items()}


def table1_drivers() -> Drivers:
    r = table1_ranges()
    keys = ("a_m_s2", "b_m_s2", "T_s", "s0_m")
    rows = list(itertools.product(*(r[k] for k in keys)))        # the 16 corners
    rows.append(tuple(0.5 * (r[k][0] + r[k][1]) for k in keys))  # the middle
    rng = np.random.default_rng(20070524)
    rows += [tuple(rng.uniform(*r[k]) for k in keys) for _ in range(7)]
    cols = np.array(rows).T
    return Drivers(*cols, driver_id=np.arange(cols.shape[1]))


def hardest_index(drivers: Drivers) -> int:
    """The corner the brief calls hardest: a = 0.2, b = 1, T = 0.8 (s0 = 1)."""
    r = table1_ranges()
    hit = ((drivers.a_m_s2 == r["a_m_s2"][0]) & (drivers.b_m_s2 == r["b_m_s2"][0])
           & (drivers.T_s == r["T_s"][0]) & (drivers.s0_m == r["s0_m"][0]))
    return int(np.flatnonzero(hit)[0])


def real_trace(name: str, step_s: float) -> Trace:
    if name == "udds":
        (trace,) = load_traces(UDDS)
    else:
        (trace,) = load_traces(CMAP, trip=COMMUTE_TRIP)
    return resample(trace, step_s)


def synthetic(name: str, speed_m_s: np.ndarray, step_s: float) -> Trace:
    return Trace(name, np.arange(speed_m_s.size) * step_s, speed_m_s, source="synthetic")


def hard_brake_trace(step_s: float) -> Trace:
    """2 m/s^2 up to 30 m/s, 120 s cruise, 30 -> 0 in one step, 30 s stop; twice."""
    accel = np.arange(0.0, 15.0, step_s) * 2.0
    cycle = np.concatenate([accel, np.full(int(round(120 / step_s)), 30.0),
                            np.zeros(int(round(30 / step_s)))])
    return synthetic("hard_brake", np.concatenate([[0.0], cycle, cycle, [0.0]]), step_s)


def collision_onsets(gap_m: np.ndarray) -> np.ndarray:
    """Per driver, how often the bumper gap falls below SUMO's collision threshold."""
    hit = gap_m < COLLISION_GAP_M
    return hit[:, 0] + (hit[:, 1:] & ~hit[:, :-1]).sum(axis=1)


@pytest.fixture(scope="module")
def net_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("nets")


@pytest.fixture(scope="module")
def drivers() -> Drivers:
    return table1_drivers()


@pytest.fixture(scope="module")
def runs(net_dir, drivers):
    """SUMO and fast results per (trace, step), each computed once."""
    cache: dict = {}

    def get(name: str, step_s: float, config: EngineConfig | None = None):
        config = config or EngineConfig(step_s=step_s)
        key = (name, step_s, config)
        if key not in cache:
            trace = hard_brake_trace(step_s) if name == "hard_brake" else real_trace(name, step_s)
            cache[key] = (trace, sumo.simulate(trace, drivers, config, net_dir=net_dir),
                          fast.simulate(trace, drivers, config))
        return cache[key]

    return get


# --- the SUMO engine ---------------------------------------------------------------------------

def test_sumo_from_rest_accelerates_at_a(net_dir):
    """A leader that leaves at 50 m/s: the follower first holds still (at rest s0 behind a
    standing leader the IDM gives exactly zero), then accelerates at a once the road is free.
    The fast engine agrees bit for bit; faster than the lane limit and kilometres ahead, this
    leader makes it evaluate SUMO's arrival free-speed bound every step."""
    step = 0.1
    trace = synthetic("drive_away", np.concatenate([[0.0], np.full(1000, 50.0), [0.0]]), step)
    config = EngineConfig(step_s=step, settle_s=1.0)
    r = table1_ranges()
    a = np.array([r["a_m_s2"][0], 0.5, 1.0, r["a_m_s2"][1]])
    drv = Drivers(a, np.full(4, 2.0), np.array([1.2, 1.2, 1.2, r["T_s"][1]]),
                  np.array([r["s0_m"][1]] * 3 + [r["s0_m"][0]]), np.arange(4))
    traj = sumo.simulate(trace, drv, config, net_dir=net_dir)
    assert np.all(traj.speed_m_s[:, :2] == 0.0)  # rows 0 and 1: equilibrium at rest
    prev_gap, prev_v = traj.gap_m[:, :-1], traj.speed_m_s[:, :-1]
    accel = traj.accel_m_s2[:, 1:]
    # Far behind a faster leader the desired gap is s0, so the IDM gives
    # acc = a (1 - (v/v0)^4 - (s0/gap)^2): short of a by that bound, never above a.
    bound = (prev_v / config.v0_m_s) ** 4 + (drv.s0_m[:, None] / prev_gap) ** 2
    free = (bound < 2e-3) & (traj.leader_speed_m_s[:-1] == 50.0)  # not once the leader stops
    assert free.sum(axis=1).min() >= 20
    shortfall = (a[:, None] - accel) / a[:, None]
    # 1e-12: rounding of (v_k - v_k-1) / dt.
    assert np.all(shortfall[free] >= -1e-12)
    assert np.all(shortfall[free] <= bound[free] + 1e-12)
    assert np.all(accel <= a[:, None] + 1e-12)
    # Beyond the gap where the fast engine starts evaluating the arrival bound (fast.py).
    assert np.any(traj.gap_m.max(axis=1) > 1e5 * drv.s0_m / (config.v0_m_s * drv.T_s))
    got = fast.simulate(trace, drv, config)
    np.testing.assert_array_equal(got.speed_m_s, traj.speed_m_s)
    np.testing.assert_array_equal(got.position_m, traj.position_m)


@pytest.mark.parametrize("step_s", STEPS_S)
@pytest.mark.parametrize("name", ["udds", "commute"])
def test_sumo_table1_drivers_follow_real_traces_safely(runs, name, step_s):
    trace, traj, _ = runs(name, step_s)
    assert np.all(traj.collisions == 0)
    assert np.all(traj.gap_m > 0.0), "a follower reached or passed its leader"
    assert traj.min_gap_m.min() > 0.0
    # Nobody in Table 1 has to brake at the emergency deceleration on these traces.
    assert np.all(traj.emergency_brakings == 0)
    assert np.all(traj.speed_m_s >= 0.0)


@pytest.mark.parametrize("step_s", STEPS_S)
@pytest.mark.parametrize("name", ["udds", "commute"])
def test_sumo_trip_distance(runs, drivers, name, step_s):
    trace, traj, _ = runs(name, step_s)
    follower_m = traj.position_m[:, -1] - traj.position_m[:, 0]
    leader_m = traj.leader_position_m[-1]
    # Bookkeeping: follower distance = leader distance - final gap + initial s0 (the initial
    # gap), up to rounding of positions of ~10 km (1e-9 m is ~1e5 ulp).
    np.testing.assert_allclose(follower_m, leader_m - traj.gap_m[:, -1] + drivers.s0_m,
                               rtol=0, atol=1e-9)
    # The leader covers the trace (Euler sum = trapezoid for a trace at rest at both ends,
    # 1e-6 m of rounding over ~1e5 steps).
    assert leader_m == pytest.approx(trace.total_distance_m, abs=1e-6)
    # After the 60 s settle every follower stands near s0 behind the leader: within a few metres
    # of the leader's distance (the IDM stops a little beyond s0 when it approaches slowly).
    assert np.all(np.abs(follower_m - leader_m) < 3.0)
    assert np.all(traj.speed_m_s[:, -1] == 0.0)


def test_sumo_collisions_of_hard_braking_are_kept_as_overlaps(runs):
    trace, traj, _ = runs("hard_brake", 0.1)
    onsets = collision_onsets(traj.gap_m)
    assert onsets.max() > 0 and onsets.min() == 0  # short-headway drivers hit, others do not
    # The pair is kept (collision.action warn): the follower goes on braking at its emergency
    # deceleration, 9 m/s^2, inside the leader.
    em = np.maximum(9.0, traj.drivers.b_m_s2)
    assert np.all(traj.accel_m_s2.min(axis=1) >= -em - 1e-9)
    assert np.all(traj.emergency_brakings[onsets > 0] > 0)


def test_sumo_collision_count_is_onsets(runs):
    _, traj, _ = runs("hard_brake", 0.1)
    np.testing.assert_array_equal(traj.collisions, collision_onsets(traj.gap_m))


def _fields(traj: Trajectories) -> dict[str, np.ndarray]:
    return {k: getattr(traj, k) for k in (
        "time_s", "leader_speed_m_s", "leader_position_m", "speed_m_s", "position_m", "gap_m",
        "accel_m_s2", "collisions", "emergency_brakings", "min_gap_m")}


def test_sumo_identical_for_one_and_two_workers(net_dir, drivers):
    """Each worker process starts its own SUMO (spawn); splitting the drivers changes nothing."""
    config = EngineConfig(step_s=1.0)
    trace = real_trace("udds", 1.0)
    run = functools.partial(sumo.simulate, net_dir=net_dir)
    half = len(drivers) // 2
    parts = [drivers.subset(slice(0, half)), drivers.subset(slice(half, None))]
    ctx = mp.get_context("spawn")
    with ctx.Pool(1) as pool:
        (whole,) = pool.starmap(run, [(trace, drivers, config)])
    with ctx.Pool(2) as pool:
        split = pool.starmap(run, [(trace, p, config) for p in parts])
    assert whole.n_drivers == len(drivers)
    for key, value in _fields(whole).items():
        if value.ndim == 2 or key in ("collisions", "emergency_brakings", "min_gap_m"):
            joined = np.concatenate([getattr(s, key) for s in split], axis=0)
        else:
            joined = getattr(split[0], key)
            np.testing.assert_array_equal(getattr(split[1], key), joined, err_msg=key)
        np.testing.assert_array_equal(value, joined, err_msg=key)


# --- parity of the fast engine -----------------------------------------------------------------

@pytest.mark.parametrize("step_s", STEPS_S)
@pytest.mark.parametrize("name", ["udds", "commute", "hard_brake"])
def test_fast_matches_sumo(runs, drivers, name, step_s):
    _, ref, got = runs(name, step_s)
    assert got.engine == "fast" and ref.speed_m_s.shape == got.speed_m_s.shape
    dv = np.abs(got.speed_m_s - ref.speed_m_s)
    dx = np.abs(got.position_m - ref.position_m)
    assert dv.max() <= SPEED_TOL_M_S
    assert dx.max() <= POSITION_TOL_M
    worst = hardest_index(drivers)
    assert dv[worst].max() <= SPEED_TOL_M_S and dx[worst].max() <= POSITION_TOL_M
    np.testing.assert_array_equal(got.leader_position_m, ref.leader_position_m)
    np.testing.assert_array_equal(got.emergency_brakings, ref.emergency_brakings)
    # Collision onsets as SUMO's own gaps show them (sumo.py's count: see the xfail above).
    np.testing.assert_array_equal(got.collisions, collision_onsets(ref.gap_m))


@pytest.mark.parametrize("step_s", STEPS_S)
@pytest.mark.parametrize("name", ["udds", "commute", "hard_brake"])
def test_fast_is_bit_exact(runs, name, step_s):
    """Achieved and kept: every float equal, not just within tolerance (libm pow reproduced)."""
    _, ref, got = runs(name, step_s)
    for key in ("speed_m_s", "position_m", "gap_m", "accel_m_s2", "min_gap_m"):
        np.testing.assert_array_equal(getattr(got, key), getattr(ref, key), err_msg=key)


@pytest.mark.parametrize("name, step_s, delta", [("udds", 0.1, 4.0), ("udds", 1.0, 4.0),
                                                  ("hard_brake", 0.1, 4.0), ("udds", 0.1, 2.5),
                                                  ("udds", 1.0, 2.5)])
def test_fast_is_bit_exact_in_every_lane_of_a_block(runs, drivers, name, step_s, delta):
    """The kernel sweeps drivers in blocks of 64 (one bit each in a mask of the drivers to
    recompute): 150 drivers, the SUMO-checked ones repeated in a shuffled order, so each sits
    in many lanes of full and partial blocks, give each the rows it has in the SUMO-checked
    run, and the streamed summary agrees. With delta = 2.5 every driver is recomputed in
    every step (the sweep's x**4 is not the IDM's term then), so a lane the mask missed would
    show."""
    config = EngineConfig(step_s=step_s, delta=delta)
    trace, ref, got = runs(name, step_s, config)
    np.testing.assert_array_equal(got.speed_m_s, ref.speed_m_s)
    order = np.random.default_rng(64).permutation(np.resize(np.arange(len(drivers)), 150))
    many = drivers.subset(order)
    wide = fast.simulate(trace, many, config)
    for key in ("speed_m_s", "position_m", "accel_m_s2", "min_gap_m", "emergency_brakings",
                "collisions"):
        np.testing.assert_array_equal(getattr(wide, key), getattr(got, key)[order], err_msg=key)
    summary = fast.simulate_reduce(trace, many, config)
    np.testing.assert_array_equal(summary.final_speed_m_s, got.speed_m_s[order, -1])
    np.testing.assert_array_equal(summary.emergency_brakings, got.emergency_brakings[order])
    np.testing.assert_array_equal(summary.min_gap_m, got.min_gap_m[order])


def test_hard_braking_reaches_the_emergency_limit(runs):
    """The case exercises finalizeSpeed's emergency bound in both engines."""
    for step_s in STEPS_S:
        _, ref, got = runs("hard_brake", step_s)
        em = np.maximum(9.0, got.drivers.b_m_s2)
        limited = np.abs(got.accel_m_s2 + em[:, None]) < 1e-9
        assert limited.sum() > 10
        np.testing.assert_array_equal(got.accel_m_s2[limited], ref.accel_m_s2[limited])


def test_fast_matches_sumo_with_other_delta(runs):
    """delta != 4 takes the plain pow path."""
    config = EngineConfig(step_s=1.0, delta=2.5)
    _, ref, got = runs("udds", 1.0, config)
    np.testing.assert_array_equal(got.speed_m_s, ref.speed_m_s)
    np.testing.assert_array_equal(got.position_m, ref.position_m)


# --- the fast engine on its own ----------------------------------------------------------------

@pytest.mark.parametrize("chunk_steps", [1, 7, None])
def test_simulate_reduce_streams_the_same_rows(drivers, chunk_steps):
    trace = hard_brake_trace(0.1)
    config = EngineConfig(step_s=0.1)
    full = fast.simulate(trace, drivers, config)
    keys = ("time_s", "leader_speed_m_s", "leader_position_m", "speed_m_s", "accel_m_s2",
            "position_m", "gap_m")
    parts: dict[str, list] = {k: [] for k in keys}
    starts = []

    def reducer(chunk: fast.Chunk) -> None:
        starts.append((chunk.start, chunk.stop))
        for k in keys:
            parts[k].append(np.array(getattr(chunk, k), copy=True))  # buffers are reused

    summary = fast.simulate_reduce(trace, drivers, config, reducer, chunk_steps=chunk_steps)
    assert starts[0][0] == 0 and starts[-1][1] == full.n_steps
    assert all(a[1] == b[0] for a, b in zip(starts, starts[1:]))
    for k in keys:
        np.testing.assert_array_equal(np.concatenate(parts[k], axis=-1), getattr(full, k),
                                      err_msg=k)
    assert summary.n_steps == full.n_steps
    np.testing.assert_array_equal(summary.collisions, full.collisions)
    np.testing.assert_array_equal(summary.emergency_brakings, full.emergency_brakings)
    np.testing.assert_array_equal(summary.min_gap_m, full.min_gap_m)
    np.testing.assert_array_equal(summary.final_position_m, full.position_m[:, -1])
    np.testing.assert_array_equal(summary.final_speed_m_s, full.speed_m_s[:, -1])


@pytest.mark.parametrize("chunk_steps", [1, None])
def test_simulate_reduce_without_a_reducer_gives_the_full_run_summary(drivers, chunk_steps):
    """Without a reducer no chunk is written (issue 22): brakings, minimum gap, collisions and
    the final state still equal those of the full arrays (base.assemble derives them)."""
    trace = hard_brake_trace(0.1)
    config = EngineConfig(step_s=0.1)
    full = fast.simulate(trace, drivers, config)
    summary = fast.simulate_reduce(trace, drivers, config, chunk_steps=chunk_steps)
    assert full.emergency_brakings.sum() > 0 and full.collisions.sum() > 0  # both exercised
    np.testing.assert_array_equal(summary.collisions, full.collisions)
    np.testing.assert_array_equal(summary.emergency_brakings, full.emergency_brakings)
    np.testing.assert_array_equal(summary.min_gap_m, full.min_gap_m)
    np.testing.assert_array_equal(summary.final_position_m, full.position_m[:, -1])
    np.testing.assert_array_equal(summary.final_speed_m_s, full.speed_m_s[:, -1])


def test_simulate_reduce_integrates_without_full_arrays(drivers):
    """A fuel-like per-driver integral (here distance) needs only the chunks."""
    trace = real_trace("commute", 1.0)
    config = EngineConfig(step_s=1.0)
    total = np.zeros(len(drivers))

    def distance(chunk: fast.Chunk) -> None:
        total[:] += chunk.speed_m_s.sum(axis=1) * chunk.step_s

    summary = fast.simulate_reduce(trace, drivers, config, distance, chunk_steps=100)
    start = -(LEADER_LENGTH_M + drivers.s0_m)  # the follower's front at insertion
    # Euler positions are running sums of v*dt: equal up to summation order (1e-9 m of 15 km).
    np.testing.assert_allclose(total, summary.final_position_m - start, rtol=0, atol=1e-9)
    assert FOLLOWER_LENGTH_M == LEADER_LENGTH_M  # the frame of position_m assumes it


def test_fast_rejects_bad_input(drivers):
    trace = real_trace("udds", 1.0)
    with pytest.raises(EcosumoError, match="not on the simulation grid"):
        fast.simulate(trace, drivers, EngineConfig(step_s=0.1))
    with pytest.raises(EcosumoError, match="no drivers"):
        fast.simulate(trace, drivers.subset(slice(0, 0)), EngineConfig(step_s=1.0))
    with pytest.raises(EcosumoError, match="chunk_steps"):
        fast.simulate_reduce(trace, drivers, EngineConfig(step_s=1.0), chunk_steps=0)


def test_braking_threshold_decides_as_the_division_does():
    """The streamed step tests ``dv <= division_thresholds(limit, dt)`` where derive_chunk
    tests ``dv / dt <= limit``: the same answer for every dv, checked at the threshold's
    neighbouring floats (where a rounding could flip it) and on random speed changes."""
    rng = np.random.default_rng(5)
    limits = np.concatenate([-rng.uniform(1.0, 10.0, 500), [-7.499999, -9.0, 0.0, -0.0,
                                                            np.inf, -np.inf, np.nan]])
    for dt in (0.1, 1.0, 0.05, 0.3, 0.001):
        drop = fast.kernel.division_thresholds(limits, dt)
        ulps = np.arange(-40, 41)
        for lim, d in zip(limits, drop):
            dv = np.concatenate([d + ulps * np.spacing(d) if np.isfinite(d) else [d],
                                 rng.uniform(-12.0, 1.0, 40) * dt, [np.nan, np.inf, -np.inf]])
            with np.errstate(over="ignore"):  # the huge dv of limit -inf overflow to -inf
                assert np.array_equal(dv / dt <= lim, dv <= d), (lim, dt)
