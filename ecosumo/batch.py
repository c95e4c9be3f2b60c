"""One batch of one traffic: simulate, reduce to per-driver rows, persist. Runs in a worker.

Everything a worker needs is in a picklable :class:`BatchTask`; the worker loads the trace,
draws its drivers from the seed, simulates with the chosen engine, integrates fuel for every
vehicle of the study and SUMO's emission models, and writes one Parquet file atomically (plus the
per-step envelope of the batch, and full trajectories when asked). A batch file that exists is a
finished batch: that is what ``--resume`` relies on.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ecosumo.drivers import TEST, draw_test_drivers, draw_uniform_drivers
from ecosumo.engines.base import LEADER_DEPART_POS_M, EngineConfig, Trajectories
from ecosumo.traces.trace import Trace


@dataclass(frozen=True)
class BatchTask:
    out_dir: str
    traffic: dict          # TrafficSpec as a dict
    group: str             # "train" (uniform, Table 1) or "test" (eq. 22)
    index: int
    first_driver: int
    n_drivers: int
    seed: int
    ranges: dict
    engine: str
    config: EngineConfig
    vehicles: tuple
    emission_classes: dict  # vehicle -> classes (empty: no comparison)
    network_edges: int
    save_trajectories: bool = False
    emission_drivers: int = 0  # SUMO's models on drivers with id < this (0: all)

    @property
    def path(self) -> Path:
        return batch_path(Path(self.out_dir), self.group, self.traffic["name"], self.index)


def batch_path(out_dir: Path, group: str, traffic: str, index: int) -> Path:
    return out_dir / "batches" / group / traffic / f"b{index:05d}.parquet"


@functools.lru_cache(maxsize=16)
def load_traffic_trace(trace: str, trip: int | None, date: str | None, period: str | None,
                       step_s: float) -> Trace:
    """The leader of a traffic spec: read, brought to rest at both ends, on the simulation grid."""
    from ecosumo.traces.clean import prepare_leader
    from ecosumo.traces.io import select_trace

    return prepare_leader(select_trace(trace, trip=trip, date=date, period=period), step_s=step_s)


def traffic_trace(traffic: dict, step_s: float) -> Trace:
    return load_traffic_trace(str(traffic["trace"]), traffic.get("trip"), traffic.get("date"),
                              traffic.get("period"), step_s)


def arrival_rows(traj: Trajectories) -> np.ndarray:
    """Row at which each follower stops for good (the last row its position changes).

    A follower still moving in the last row has not arrived: its arrival is -1.
    """
    moved = np.diff(traj.position_m, axis=1) != 0.0
    any_moved = moved.any(axis=1)
    last = moved.shape[1] - 1 - np.argmax(moved[:, ::-1], axis=1)
    arrival = np.where(any_moved, last + 1, 0)
    still_moving = traj.speed_m_s[:, -1] > 0.0
    return np.where(still_moving, -1, arrival)


def driver_rows(task: BatchTask, trace: Trace, traj: Trajectories) -> pd.DataFrame:
    """Per-driver results of a batch, one row per driver and vehicle."""
    from ecosumo.physics.fuel import trip_fuel_l
    from ecosumo.vehicles import get_vehicle

    dt = task.config.step_s
    arrival = arrival_rows(traj)
    arrived = arrival >= 0
    last = np.where(arrived, arrival, traj.n_steps - 1)
    rows = np.arange(traj.n_drivers)
    distance = traj.position_m[rows, last] - traj.position_m[:, 0]
    # Fuel is integrated over each driver's own trip, steps 1..arrival (a still-moving driver:
    # to the end of the simulation). Row k stands for the step ending at row k: speed v_k,
    # acceleration (v_k - v_{k-1}) / dt, as SUMO moves it. After arrival a driver stands still,
    # P = 0 and eq. (5) gives alpha0, so the idle rows after arrival are subtracted exactly.
    idle_rows_after = (traj.n_steps - 1) - last
    grade = trace.grade_at(traj.position_m) if trace.has_elevation else 0.0
    elevation = trace.elevation_at(traj.position_m) if trace.has_elevation else 0.0
    drv = traj.drivers
    base = {
        "traffic": task.traffic["name"], "kind": task.traffic.get("kind", ""),
        "group": task.group, "driver": drv.driver_id,
        "a_m_s2": drv.a_m_s2, "b_m_s2": drv.b_m_s2, "T_s": drv.T_s, "s0_m": drv.s0_m,
        "distance_m": distance, "travel_time_s": last * dt, "arrived": arrived,
        "collisions": traj.collisions, "emergency_brakings": traj.emergency_brakings,
        "min_gap_m": traj.min_gap_m, "final_gap_m": traj.gap_m[rows, last],
        "max_speed_m_s": traj.speed_m_s.max(axis=1),
    }
    emissions = {}
    compared = emission_subset(task, drv.driver_id)
    if compared.any():
        from ecosumo.emissions import model_label, sumo_fuel_l

        classes = sorted({c for cs in task.emission_classes.values() for c in cs})
        speed, pos = traj.speed_m_s, traj.position_m
        if not compared.all():
            speed, pos = speed[compared], pos[compared]
        fuel_by_class = sumo_fuel_l((speed, pos), trace, classes, step_s=dt,
                                    until_step=last[compared])
        for c in classes:
            emissions[c] = np.full(traj.n_drivers, np.nan)
            emissions[c][compared] = fuel_by_class[c]
    frames = []
    for name in task.vehicles:
        vehicle = get_vehicle(name)
        fuel = trip_fuel_l(traj.speed_m_s[:, 1:], traj.accel_m_s2[:, 1:], dt, vehicle=vehicle,
                           grade=_rows(grade), elevation_m=_rows(elevation))
        fuel = fuel - vehicle.alpha0 * dt * idle_rows_after
        df = pd.DataFrame({**base, "vehicle": name, "fuel_l": fuel})
        for cls in task.emission_classes.get(name, ()) if emissions else ():
            df[f"fuel_l_{model_label(cls)}"] = emissions[cls]
        frames.append(df)
    return pd.concat(frames, ignore_index=True)


def emission_subset(task: BatchTask, driver_id: np.ndarray) -> np.ndarray:
    """Which drivers of the batch get SUMO's emission models (the others get NaN)."""
    if not task.emission_classes or task.group != "train":
        return np.zeros(driver_id.size, dtype=bool)
    if task.emission_drivers <= 0:
        return np.ones(driver_id.size, dtype=bool)
    return driver_id < task.emission_drivers


def _rows(x):
    return x[:, 1:] if isinstance(x, np.ndarray) else x


def run_batch(task: BatchTask) -> str:
    """Simulate one batch and persist it; returns the batch file path."""
    from ecosumo.engines import get_engine
    from ecosumo.network import build_corridor_network

    trace = traffic_trace(task.traffic, task.config.step_s)
    ids = np.arange(task.first_driver, task.first_driver + task.n_drivers)
    draw = draw_test_drivers if task.group == "test" else draw_uniform_drivers
    drivers = draw(task.ranges, ids, task.seed)
    engine = get_engine(task.engine)
    kwargs = {}
    if task.engine == "sumo":
        kwargs["network"] = build_corridor_network(trace, task.network_edges,
                                                   start_offset_m=LEADER_DEPART_POS_M)
    traj = engine.simulate(trace, drivers, task.config, **kwargs)
    table = driver_rows(task, trace, traj)
    path = task.path
    path.parent.mkdir(parents=True, exist_ok=True)
    if task.group == "train":
        _write_envelope(path.with_suffix(".envelope.npz"), traj)
        if task.save_trajectories:
            _atomic_savez(path.with_suffix(".traj.npz"), time_s=traj.time_s,
                          leader_speed_m_s=traj.leader_speed_m_s,
                          leader_position_m=traj.leader_position_m, speed_m_s=traj.speed_m_s,
                          position_m=traj.position_m, gap_m=traj.gap_m,
                          a_m_s2=drivers.a_m_s2, b_m_s2=drivers.b_m_s2, T_s=drivers.T_s,
                          s0_m=drivers.s0_m, driver=drivers.driver_id)
    tmp = path.with_suffix(".parquet.tmp")
    table.to_parquet(tmp, index=False)
    os.replace(tmp, path)  # the batch exists only once it is complete
    return str(path)


def _write_envelope(path: Path, traj: Trajectories) -> None:
    """Per-step min / max / sum / sum of squares of follower speed: mergeable across batches."""
    v = traj.speed_m_s
    keep = min(8, traj.n_drivers)
    _atomic_savez(path, time_s=traj.time_s, leader_speed_m_s=traj.leader_speed_m_s,
                  leader_position_m=traj.leader_position_m, v_min=v.min(axis=0),
                  v_max=v.max(axis=0), v_sum=v.sum(axis=0), v_sq=(v * v).sum(axis=0),
                  n=np.array(traj.n_drivers), sample_speed=v[:keep],
                  sample_position=traj.position_m[:keep], sample_driver=traj.drivers.driver_id[:keep])


def _atomic_savez(path: Path, **arrays) -> None:
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez(tmp, **arrays)
    os.replace(tmp, path)
