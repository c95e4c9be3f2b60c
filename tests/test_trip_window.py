"""Where a trip ends (ecosumo.study.reduction.TripWindow): a follower's final creep is not its trip.

The hand-checked case is a follower profile written down row by row: 10 s up to 10 m/s at
1 m/s^2, 20 s at 10 m/s, 9.5 s down to 0.5 m/s, then a creep at 0.05 m/s for N seconds before it
stands still. Its trip ends (rule "below_speed", 0.1 m/s) at the row of 0.5 m/s, and its fuel is
eq. (5) summed to exactly that row, computed here from the paper's eqs. (3)-(5) by hand.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from ecosumo.drivers import Drivers
from ecosumo.engines.base import Trajectories, iter_chunks
from ecosumo.study.reduction import TripReducer, TripWindow
from ecosumo.traces.trace import Trace
from ecosumo.vehicles.catalog import get_vehicle

ROOT = Path(__file__).resolve().parent.parent
DT = 0.1
CREEP_M_S = 0.05
CREEP_S = (0.0, 4.0, 14.0)  # the issue saw creeps of up to 14 s
ROWS = 1000  # 100 s: every profile stands still at the end


def profile(creep_s: float) -> tuple[np.ndarray, int, int]:
    """Speed by row [m/s], the row of the last 0.5 m/s, the last creep row."""
    up = 0.1 * np.arange(1, 101)                # rows 1..100: 0.1 .. 10 m/s
    cruise = np.full(200, 10.0)                 # rows 101..300
    down = 10.0 - 0.1 * np.arange(1, 96)        # rows 301..395: 9.9 .. 0.5 m/s
    creep = np.full(int(round(creep_s / DT)), CREEP_M_S)
    v = np.concatenate([[0.0], up, cruise, down, creep])
    v = np.concatenate([v, np.zeros(ROWS - v.size)])
    last_drive = 395
    return v, last_drive, last_drive + creep.size


def paper_text() -> str:
    """scenarios/paper.toml with its trace paths made absolute (to be written elsewhere) and
    without its trip_end keys (the tests set their own)."""
    text = (ROOT / "scenarios" / "paper.toml").read_text().replace(
        'trace = "../data/', f'trace = "{ROOT}/data/')
    return re.sub(r"^trip_end\w* = .*$", "", text, flags=re.M)


def hand_power_kw(v_m_s: float, a_m_s2: float, car) -> float:
    """Eqs. (3)-(4) on a flat road at sea level, written out (Ma & Wang, Rakha's constants)."""
    v = v_m_s * 3.6  # km/h
    resist = (1.2256 / 25.92 * car.drag_coefficient * car.frontal_area_m2 * v**2
              + car.mass_kg * 9.8066 * car.rolling_coefficient / 1000 * (car.rolling_c1 * v
                                                                         + car.rolling_c2))
    return (resist + 1.04 * car.mass_kg * a_m_s2) / (3600 * car.driveline_efficiency) * v


def hand_rate_l_s(v_m_s: float, a_m_s2: float, car) -> float:
    p = max(hand_power_kw(v_m_s, a_m_s2, car), 0.0)  # eq. (5)
    return car.alpha0 + car.alpha1 * p + car.alpha2 * p * p


def trajectories(speeds: list[np.ndarray]) -> Trajectories:
    n, k = len(speeds), speeds[0].size
    speed = np.vstack(speeds)
    pos = -7.0 + np.cumsum(speed * DT, axis=1) - speed[:, :1] * DT  # Euler: x_k = x_k-1 + v_k dt
    accel = np.zeros_like(speed)
    accel[:, 1:] = np.diff(speed, axis=1) / DT
    drivers = Drivers(np.ones(n), np.ones(n), np.ones(n), np.full(n, 2.0), np.arange(n))
    zeros = np.zeros(k)
    return Trajectories(time_s=np.arange(k) * DT, leader_speed_m_s=zeros, leader_position_m=zeros,
                        speed_m_s=speed, position_m=pos, gap_m=np.full((n, k), 2.0),
                        accel_m_s2=accel, collisions=np.zeros(n, int),
                        emergency_brakings=np.zeros(n, int), min_gap_m=np.full(n, 2.0),
                        drivers=drivers)


def reduce(traj: Trajectories, window: TripWindow, chunk_rows: int, car) -> TripReducer:
    flat = Trace("flat", traj.time_s, traj.leader_speed_m_s)  # no elevation: grade 0, H = 0
    red = TripReducer(flat, traj.n_drivers, traj.n_steps, {"car": car}, window=window)
    for chunk in iter_chunks(traj, chunk_rows, DT):
        red(chunk)
    return red


@pytest.mark.parametrize("chunk_rows", [1, 7, 256, 10_000])
def test_creeping_follower_trip_ends_at_its_last_row_at_0_1_m_s(chunk_rows):
    car = get_vehicle("accord_table2")
    cases = [profile(c) for c in CREEP_S]
    traj = trajectories([v for v, _, _ in cases])
    new = reduce(traj, TripWindow("below_speed", 0.1), chunk_rows, car)
    old = reduce(traj, TripWindow("at_rest"), chunk_rows, car)
    for i, (v, end, last_creep) in enumerate(cases):
        assert new.trip_end_rows()[i] == end                  # the row of 0.5 m/s
        assert old.trip_end_rows()[i] == last_creep           # the earlier rule counts the creep
        a = np.diff(v) / DT
        hand = sum(hand_rate_l_s(v[k], a[k - 1], car) for k in range(1, end + 1)) * DT
        # two summation orders of ~4000 terms of ~1e-3 L: round-off, far below any fuel effect
        np.testing.assert_allclose(new.trip_fuel_l("car", DT)[i], hand, rtol=1e-12)
        # the creep the new rule leaves out: one braking row (a = -4.5 m/s^2: P < 0, idle) and
        # then rows at 0.05 m/s and a = 0
        n_creep = last_creep - end
        creep_fuel = (0.0 if n_creep == 0 else
                      (car.alpha0 + (n_creep - 1) * hand_rate_l_s(CREEP_M_S, 0.0, car)) * DT)
        left_out = old.trip_fuel_l("car", DT)[i] - new.trip_fuel_l("car", DT)[i]
        # a difference of two ~0.2 L sums: 1e-15 L is a few ulps of them
        assert abs(left_out - creep_fuel) <= 1e-15 + 1e-12 * creep_fuel
        assert new.trip_distance_m()[i] == traj.position_m[i, end] - traj.position_m[i, 0]
        assert old.trip_distance_m()[i] == traj.position_m[i, -1] - traj.position_m[i, 0]
    assert np.all(new.arrival_rows() >= 0) and np.all(old.arrival_rows() >= 0)
    # 14 s of creep at 0.05 m/s is 0.7 m and at least 14 s of idling (alpha0 = 5.9e-4 L/s)
    assert old.trip_fuel_l("car", DT)[2] - new.trip_fuel_l("car", DT)[2] > 13.9 * car.alpha0


def test_a_trip_that_has_not_ended_runs_to_the_last_row():
    """Still at 0.5 m/s in the last row: not arrived, travel time and fuel to the end."""
    car = get_vehicle("accord_table2")
    v, end, _ = profile(0.0)
    v = v[: end + 1]
    traj = trajectories([v])
    red = reduce(traj, TripWindow(), 37, car)
    assert red.arrival_rows()[0] == -1 and red.trip_end_rows()[0] == v.size - 1
    # still creeping (0.05 m/s < 0.1) in the last row: that trip has ended, at rest it has not
    v2, end2, _ = profile(4.0)
    traj2 = trajectories([v2[: end2 + 10]])
    assert reduce(traj2, TripWindow(), 37, car).arrival_rows()[0] == end2
    assert reduce(traj2, TripWindow("at_rest"), 37, car).arrival_rows()[0] == -1


def test_engine_rows_any_chunking_equal_a_direct_sum_to_the_trip_end():
    """SUMO's IDM (the fast engine, bit-identical to it) behind the UDDS: every follower creeps
    below 0.1 m/s at the end; the chunked trip end and fuel equal a direct computation."""
    from ecosumo.drivers import draw_uniform_drivers
    from ecosumo.engines import fast
    from ecosumo.engines.base import EngineConfig
    from ecosumo.physics.fuel import trip_fuel_l
    from ecosumo.study.scenario import TABLE1_RANGES
    from ecosumo.traces.io import leader_trace

    trace = leader_trace({"name": "udds", "trace": str(ROOT / "data/cycles/udds.csv")}, DT)
    drivers = draw_uniform_drivers(TABLE1_RANGES, np.arange(8), seed=5)
    traj = fast.simulate(trace, drivers, EngineConfig(step_s=DT))
    car = get_vehicle("accord_table2")
    fastrows = traj.speed_m_s >= 0.1
    end = traj.n_steps - 1 - np.argmax(fastrows[:, ::-1], axis=1)  # last row at >= 0.1 m/s
    stopped = traj.n_steps - 1 - np.argmax((traj.speed_m_s > 0)[:, ::-1], axis=1)
    assert np.all(stopped > end)  # IDM followers creep: the two rules differ for every driver
    direct = np.array([trip_fuel_l(traj.speed_m_s[i, 1:end[i] + 1],
                                   traj.accel_m_s2[i, 1:end[i] + 1], DT, vehicle=car)
                       for i in range(8)])
    results = []
    for chunk_rows in (7, 37, 256, traj.n_steps):  # chunks of 1 row: the hand-checked test
        flat = Trace("udds", traj.time_s, traj.leader_speed_m_s)
        red = TripReducer(flat, 8, traj.n_steps, {"car": car})
        for chunk in iter_chunks(traj, chunk_rows, DT):
            red(chunk)
        assert np.array_equal(red.trip_end_rows(), end)
        # summation order differs from the direct sum: 1e-12 relative is float round-off
        np.testing.assert_allclose(red.trip_fuel_l("car", DT), direct, rtol=1e-12)
        results.append(red.trip_fuel_l("car", DT))
    # the same chunking and a different batch (drivers 2..5 alone) give the same bits
    sub = TripReducer(Trace("udds", traj.time_s, traj.leader_speed_m_s), 4, traj.n_steps,
                      {"car": car})
    for chunk in iter_chunks(_subset(traj, slice(2, 6)), 256, DT):
        sub(chunk)
    assert np.array_equal(sub.trip_fuel_l("car", DT), results[2][2:6])


def test_trip_ends_inside_chunks_on_a_hilly_road_equal_each_drivers_slice():
    """Trips that end inside a chunk ("pending" ends, summed at the end in one call per
    vehicle) on a road with grade and altitude, for a combustion and an electric car: each
    driver's total is, bit for bit, the model on that driver's own rows 1..end with the grade
    and altitude at its positions, whatever the chunking."""
    from ecosumo.drivers import draw_uniform_drivers
    from ecosumo.engines import fast
    from ecosumo.engines.base import EngineConfig
    from ecosumo.study.consumption import of_vehicle
    from ecosumo.study.scenario import TABLE1_RANGES
    from ecosumo.traces.io import leader_trace
    from ecosumo.vehicles.catalog import load_vehicles

    udds = leader_trace({"name": "udds", "trace": str(ROOT / "data/cycles/udds.csv")}, DT)
    d = np.linspace(0.0, 13_000.0, 60)
    hilly = Trace("hilly", udds.time_s, udds.speed_m_s, profile_distance_m=d,
                  profile_elevation_m=200.0 + 40.0 * np.sin(d / 900.0))
    drivers = draw_uniform_drivers(TABLE1_RANGES, np.arange(12), seed=11)
    traj = fast.simulate(hilly, drivers, EngineConfig(step_s=DT))
    ev = next(n for n, car in load_vehicles().items() if car.electric is not None)
    cars = {"car": get_vehicle("accord_table2"), "ev": get_vehicle(ev)}
    for chunk_rows in (37, 256):
        red = TripReducer(hilly, 12, traj.n_steps, cars)
        for chunk in iter_chunks(traj, chunk_rows, DT):
            red(chunk)
        end = red.trip_end_rows()
        assert np.all(red.arrival_rows() >= 0) and np.unique(end % chunk_rows).size > 1
        for name, car in cars.items():
            model = of_vehicle(car).model()
            for i in range(12):
                rows = slice(1, end[i] + 1)
                x = traj.position_m[i, rows]
                # the reducer's sum runs chunk by chunk: the same terms, other additions
                direct = model(traj.speed_m_s[i, rows], traj.accel_m_s2[i, rows], DT,
                               vehicle=car, grade=hilly.grade_at(x),
                               elevation_m=hilly.elevation_at(x))
                np.testing.assert_allclose(red.trip_total(name, DT)[i], direct, rtol=1e-12)
            # a pending end's own chunk: its rows to the end, alone, give the same bits
            i = int(np.flatnonzero(red._pending)[0])
            rows = slice(max(end[i] // chunk_rows * chunk_rows, 1), end[i] + 1)
            x = traj.position_m[i, rows]
            part = model(traj.speed_m_s[i, rows], traj.accel_m_s2[i, rows], DT, vehicle=car,
                         grade=hilly.grade_at(x), elevation_m=hilly.elevation_at(x))
            assert red.trip_total(name, DT)[i] == red._pending_sum[name][i] + part


def _subset(traj: Trajectories, sl: slice) -> Trajectories:
    return Trajectories(time_s=traj.time_s, leader_speed_m_s=traj.leader_speed_m_s,
                        leader_position_m=traj.leader_position_m,
                        speed_m_s=np.ascontiguousarray(traj.speed_m_s[sl]),
                        position_m=np.ascontiguousarray(traj.position_m[sl]),
                        gap_m=np.ascontiguousarray(traj.gap_m[sl]),
                        accel_m_s2=np.ascontiguousarray(traj.accel_m_s2[sl]),
                        collisions=traj.collisions[sl], emergency_brakings=traj.emergency_brakings[sl],
                        min_gap_m=traj.min_gap_m[sl], drivers=traj.drivers.subset(sl))


def test_requirement_uses_the_same_rule_for_the_leader(tmp_path):
    """The leader's reference travel time ends by the followers' rule: on the highway commute
    its last sample above 0 is 0.056 m/s, one row after its last at >= 0.1 m/s."""
    import pandas as pd

    from ecosumo.study.requirement import apply_requirement
    from ecosumo.study.scenario import load_scenario
    from ecosumo.traces.io import leader_trace

    text = paper_text()
    rows = {}
    for rule in ("below_speed", "at_rest"):
        path = tmp_path / f"{rule}.toml"
        path.write_text(text.replace("settle_s = 60.0", f'settle_s = 60.0\ntrip_end = "{rule}"'))
        scenario = load_scenario(path)
        df = pd.DataFrame({"traffic": ["highway"], "distance_m": [14_000.0],
                           "travel_time_s": [900.0], "collisions": [0], "arrived": [True]})
        rows[rule] = apply_requirement(df, scenario)["leader_travel_time_s"].iloc[0]
    v = leader_trace(scenario.traffic[1].as_dict(), DT).speed_m_s
    assert rows["at_rest"] == np.nonzero(v > 0)[0][-1] * DT
    assert rows["below_speed"] == np.nonzero(v >= 0.1)[0][-1] * DT
    assert rows["at_rest"] - rows["below_speed"] == pytest.approx(DT)  # the 0.056 m/s sample


@pytest.mark.parametrize("line, match", [
    ('trip_end = "stopped"', "study.trip_end 'stopped' unknown"),
    ('trip_end = "at_rest"\ntrip_end_speed_m_s = 0.1', "study.trip_end_speed_m_s is set"),
    ("trip_end_speed_m_s = 0.0", "study.trip_end_speed_m_s = 0.0 is out of range"),
    ("trip_end_speed_m_s = 3.0", "study.trip_end_speed_m_s = 3.0 is out of range"),
])
def test_bad_trip_window_settings_are_refused_naming_the_key(tmp_path, line, match):
    from ecosumo.errors import InputError
    from ecosumo.study.scenario import load_scenario

    text = paper_text()
    path = tmp_path / "bad.toml"
    path.write_text(text.replace("settle_s = 60.0", f"settle_s = 60.0\n{line}"))
    with pytest.raises(InputError, match=match):
        load_scenario(path, check_traces=False)
