"""End to end with SUMO: run, outputs, reproducibility across workers, resume after a kill."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ecosumo.study.scenario import load_scenario
from ecosumo.study.orchestrator import run_study, start_workers

ROOT = Path(__file__).resolve().parent.parent

SMALL = """
[study]
name = "small"
seed = 11
drivers = {drivers}
step_s = {step}
batch_size = {batch}
engine = "{engine}"
vehicles = ["accord_table2", "f150_table2"]

[[traffic]]
name = "udds"
kind = "local"
trace = "{root}/data/cycles/udds.csv"

[[traffic]]
name = "thu_pm"
kind = "local"
trace = "{root}/data/commutes/cmap_4107032_1"
date = "2007-05-24"
period = "afternoon"

[emissions]
compare = {compare}

[analysis]
dcor_resamples = 49
test_drivers = {test}
"""


def small_scenario(tmp_path: Path, *, drivers=12, step=1.0, batch=4, engine="sumo",
                   compare="false", test=0, name="small.toml") -> Path:
    path = tmp_path / name
    path.write_text(SMALL.format(drivers=drivers, step=step, batch=batch, engine=engine,
                                 compare=compare, test=test, root=ROOT))
    return path


@pytest.mark.slow
def test_end_to_end_outputs(tmp_path):
    """A small study with SUMO: every promised file and column, and honest numbers."""
    scenario = load_scenario(small_scenario(tmp_path, drivers=16, step=0.1, batch=8,
                                            compare="true", test=8))
    out = run_study(scenario, tmp_path / "out", workers=2, progress=False, report=False,
                    save_trajectories=True)
    df = pd.read_parquet(out / "drivers.parquet")
    for col in ("scenario", "traffic", "vehicle", "driver", "a_m_s2", "b_m_s2", "T_s", "s0_m",
                "fuel_l", "distance_m", "travel_time_s", "collisions", "min_gap_m", "kept"):
        assert col in df.columns
    assert len(df) == 16 * 2 * 2  # drivers x traffic x vehicles
    assert any(c.startswith("fuel_l_hbefa4") for c in df.columns)
    car = df[df["vehicle"] == "accord_table2"]
    assert car.filter(like="fuel_l_phemlight5").notna().all().all()
    # every driver of Table 1 follows both traces without collision
    assert (df["collisions"] == 0).all() and (df["min_gap_m"] > 0).all()
    # fuel per 100 km of the paper's car on these traces: plausible (5-15 L/100 km)
    l100 = car["fuel_l"] / car["distance_m"] * 1e5
    assert l100.between(5, 15).all()
    # the truck burns more than the car for every driver and trace
    pivot = df.pivot_table(index=["traffic", "driver"], columns="vehicle", values="fuel_l")
    assert (pivot["f150_table2"] > pivot["accord_table2"]).all()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "complete" and manifest["seed"] == 11
    assert manifest["versions"]["eclipse-sumo"].startswith("1.28")
    assert manifest["scenario"]["drivers"] == 16
    for table in ("dcor", "quintic", "gpr", "emissions", "requirement"):
        assert (out / "tables" / f"{table}.csv").exists()
    # a table without rows is not written, and the settings say which (report/tables contract)
    settings = json.loads((out / "analysis" / "settings.json").read_text())
    assert "test" in settings["tables"] + settings["tables_without_rows"]
    for table in settings["tables"]:
        assert (out / "tables" / f"{table}.csv").exists(), table
    traj = np.load(out / "trajectories" / "udds.npz")
    assert traj["speed_m_s"].shape == (16, traj["time_s"].size)
    for key in ("leader_speed_m_s", "leader_position_m", "position_m", "gap_m", "a_m_s2",
                "b_m_s2", "T_s", "s0_m"):
        assert key in traj.files
    # trip distance = leader's + initial gap s0 - gap, at the trip's end (Euler sums are exact)
    udds = df[(df["traffic"] == "udds") & (df["vehicle"] == "accord_table2")].sort_values("driver")
    end = np.rint(udds["travel_time_s"].to_numpy() / 0.1).astype(int)  # the trip's last row
    lead = traj["leader_position_m"][end] - traj["leader_position_m"][0]
    expected = lead + traj["s0_m"] - traj["gap_m"][np.arange(end.size), end]
    assert np.allclose(udds["distance_m"].to_numpy(), expected, atol=1e-6)


@pytest.mark.slow
def test_same_results_for_one_and_two_workers_and_any_batching(tmp_path):
    a = run_study(load_scenario(small_scenario(tmp_path, batch=4, name="a.toml")),
                  tmp_path / "a", workers=1, progress=False, report=False)
    b = run_study(load_scenario(small_scenario(tmp_path, batch=5, name="b.toml")),
                  tmp_path / "b", workers=2, progress=False, report=False)
    da, db = (pd.read_parquet(p / "drivers.parquet") for p in (a, b))
    pd.testing.assert_frame_equal(da, db, check_exact=True)


def test_a_study_on_workers_started_by_the_caller_is_the_same_study(tmp_path, monkeypatch):
    """``ecosumo run`` starts the workers before it imports the report (start_workers): the
    study runs on those processes, starts none of its own (nor do its replicates), and its
    results are those of one worker; nothing is started for one worker or a Dask scheduler, or for a refused count."""
    import multiprocessing

    from ecosumo.errors import InputError

    sc = load_scenario(small_scenario(tmp_path, engine="fast", test=12))
    one = run_study(sc, tmp_path / "one", workers=1, progress=False, report=False)
    with start_workers(sc, 2) as pool:
        def more(*args, **kwargs):
            raise AssertionError("a study started workers of its own beside the caller's")

        monkeypatch.setattr("ecosumo.study.orchestrator.start_workers", more)
        two = run_study(sc, tmp_path / "two", workers=2, progress=False, report=False, pool=pool)
        rep = run_study(sc.with_overrides(replicates=1), tmp_path / "rep", workers=2,
                        progress=False, report=False, pool=pool)  # its replicate too
        assert len(pool.pids) == 2  # forked at the first batch (Linux), or spawned at once
        assert {p.pid for p in multiprocessing.active_children()} <= pool.pids  # none beside
    assert json.loads((rep / "replicates" / "r1" / "manifest.json").read_text())[
        "status"] == "complete"
    pd.testing.assert_frame_equal(pd.read_parquet(one / "drivers.parquet"),
                                  pd.read_parquet(two / "drivers.parquet"), check_exact=True)
    for table in sorted((one / "tables").glob("*.csv")):
        assert table.read_bytes() == (two / "tables" / table.name).read_bytes(), table.name
    monkeypatch.undo()
    assert start_workers(sc, 1) is None
    assert start_workers(sc, 2, scheduler="tcp://127.0.0.1:8786") is None
    before = multiprocessing.active_children()
    with pytest.raises(InputError, match="workers"):
        start_workers(sc, -1)
    assert multiprocessing.active_children() == before


@pytest.mark.slow
def test_resume_after_kill_gives_the_uninterrupted_result(tmp_path):
    path = small_scenario(tmp_path, drivers=16, batch=2)
    reference = run_study(load_scenario(path), tmp_path / "ref", workers=1, progress=False,
                          report=False)
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "ecosumo.cli", "run", str(path), "--out", str(out),
           "--workers", "1", "--no-report", "--quiet"]
    proc = subprocess.Popen(cmd, start_new_session=True)
    batches = out / "batches" / "train"
    deadline = time.time() + 120
    while time.time() < deadline and len(list(batches.rglob("*.parquet"))) < 3:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done = len(list(batches.rglob("*.parquet")))
    assert 3 <= done < 16, "the run should have been killed part-way"
    # a plain re-run refuses to overwrite; --resume continues
    again = subprocess.run(cmd, capture_output=True, text=True)
    assert again.returncode != 0 and "--resume" in again.stderr and "Traceback" not in again.stderr
    subprocess.run(cmd + ["--resume"], check=True, capture_output=True)
    pd.testing.assert_frame_equal(pd.read_parquet(reference / "drivers.parquet"),
                                  pd.read_parquet(out / "drivers.parquet"), check_exact=True)
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "complete" and manifest["resumed_at"]


def test_resume_refuses_a_different_study(tmp_path):
    from ecosumo.errors import EcosumoError

    out = run_study(load_scenario(small_scenario(tmp_path, drivers=4, batch=4)),
                    tmp_path / "r", workers=1, progress=False, report=False)
    other = load_scenario(small_scenario(tmp_path, drivers=6, batch=4, name="o.toml"))
    with pytest.raises(EcosumoError, match="drivers"):
        run_study(other, out, resume=True, progress=False, report=False)


@pytest.mark.slow
def test_fast_and_sumo_engines_give_the_same_study(tmp_path):
    """The issue's bar is 1e-9 L per driver; the engines are bit-exact, so ask for equality."""
    runs = {}
    for engine in ("sumo", "fast"):
        path = small_scenario(tmp_path, drivers=10, step=0.1, batch=5, engine=engine,
                              compare="true", name=f"{engine}.toml")
        out = run_study(load_scenario(path), tmp_path / engine, workers=1, progress=False,
                        report=False)
        runs[engine] = pd.read_parquet(out / "drivers.parquet")
    sumo, fast = runs["sumo"], runs["fast"]
    assert np.abs(sumo["fuel_l"] - fast["fuel_l"]).max() <= 1e-9
    pd.testing.assert_frame_equal(sumo, fast, check_exact=True)


def test_trip_reducer_matches_direct_integration_for_any_chunking():
    """Chunked fuel, arrival and distance equal a direct computation on the full arrays."""
    from ecosumo.traces.io import leader_trace
    from ecosumo.drivers import draw_uniform_drivers
    from ecosumo.engines import fast
    from ecosumo.engines.base import EngineConfig, iter_chunks
    from ecosumo.physics.fuel import trip_fuel_l
    from ecosumo.study.reduction import TripReducer, TripWindow
    from ecosumo.study.scenario import TABLE1_RANGES
    from ecosumo.vehicles.catalog import get_vehicle

    config = EngineConfig(step_s=0.1)
    trace = leader_trace({"name": "udds", "trace": str(ROOT / "data/cycles/udds.csv")}, 0.1)
    drivers = draw_uniform_drivers(TABLE1_RANGES, np.arange(6), seed=3)
    traj = fast.simulate(trace, drivers, config)
    car = get_vehicle("accord_table2")
    moved = np.diff(traj.position_m, axis=1) != 0
    arrival = moved.shape[1] - np.argmax(moved[:, ::-1], axis=1)  # last row that moved
    direct = np.array([trip_fuel_l(traj.speed_m_s[i, 1:arrival[i] + 1],
                                   traj.accel_m_s2[i, 1:arrival[i] + 1], 0.1, vehicle=car)
                       for i in range(6)])
    for chunk_rows in (1, 37, 256, traj.n_steps):
        # the earlier trip end (tests/test_trip_window.py checks the default, below_speed)
        red = TripReducer(trace, 6, traj.n_steps, {"car": car}, window=TripWindow("at_rest"))
        for chunk in iter_chunks(traj, chunk_rows, 0.1):
            red(chunk)
        assert np.array_equal(red.arrival_rows(), arrival)
        # summation order differs from the direct sum: 1e-12 relative is float round-off
        np.testing.assert_allclose(red.trip_fuel_l("car", 0.1), direct, rtol=1e-12)
        np.testing.assert_allclose(red.final_pos - red.first_pos,
                                   traj.position_m[:, -1] - traj.position_m[:, 0], rtol=0)


@pytest.mark.slow
def test_dask_cluster_gives_the_same_results(tmp_path):
    """Batches on a real (local, multi-process) Dask cluster equal the local run."""
    from dask.distributed import LocalCluster

    path = small_scenario(tmp_path, drivers=8, batch=4)
    local = run_study(load_scenario(path), tmp_path / "local", workers=1, progress=False,
                      report=False)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        remote = run_study(load_scenario(path), tmp_path / "dask", progress=False, report=False,
                           scheduler=cluster.scheduler_address)
    pd.testing.assert_frame_equal(pd.read_parquet(local / "drivers.parquet"),
                                  pd.read_parquet(remote / "drivers.parquet"), check_exact=True)
    manifest = json.loads((remote / "manifest.json").read_text())
    assert manifest["workers"].startswith("dask")


def test_resume_redoes_a_batch_with_a_missing_companion_and_allows_new_statistics(tmp_path):
    import shutil

    path = small_scenario(tmp_path, drivers=12, batch=6)
    reference = run_study(load_scenario(path), tmp_path / "ref", workers=1, progress=False,
                          report=False)
    copy = tmp_path / "copy"
    shutil.copytree(reference, copy)
    (copy / "batches" / "train" / "udds" / "b00000.envelope.npz").unlink()
    changed = small_scenario(tmp_path, drivers=12, batch=6, name="changed.toml")
    changed.write_text(changed.read_text().replace("dcor_resamples = 49", "dcor_resamples = 99"))
    run_study(load_scenario(changed), copy, resume=True, workers=1, progress=False, report=False)
    pd.testing.assert_frame_equal(pd.read_parquet(reference / "drivers.parquet"),
                                  pd.read_parquet(copy / "drivers.parquet"), check_exact=True)
    dcor = pd.read_csv(copy / "tables" / "dcor.csv")
    assert (dcor["num_resamples"] == 99).all()


def test_failed_start_is_recorded_and_resume_continues(tmp_path):
    """A scheduler address that is not one: a clear error, the manifest says failed (not
    running), and --resume then runs the study."""
    from ecosumo.errors import EcosumoError

    scenario = load_scenario(small_scenario(tmp_path, drivers=4, engine="fast"))
    out = tmp_path / "out"
    with pytest.raises(EcosumoError, match="cannot reach the Dask scheduler at nope://x"):
        run_study(scenario, out, progress=False, report=False, scheduler="nope://x")
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "failed" and "nope" in manifest["error"]
    run_study(scenario, out, resume=True, workers=1, progress=False, report=False)
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "complete" and "error" not in manifest


def test_out_that_is_a_file_is_refused(tmp_path):
    from ecosumo.errors import EcosumoError

    afile = tmp_path / "afile"
    afile.write_text("x")
    with pytest.raises(EcosumoError, match="is a file"):
        run_study(load_scenario(small_scenario(tmp_path, drivers=4)), afile, progress=False,
                  report=False)


@pytest.mark.slow
def test_gps_track_with_elevation_end_to_end(tmp_path):
    """Bremen's GPX (GPS altitude 39-68 m): SUMO's slope follows the trace, fuel sees the grade,
    and the native emission models give the libsumo replay's drivers.parquet bit for bit."""
    text = SMALL.format(drivers=4, step=1.0, batch=4, engine="sumo", compare="true", test=0,
                        root=ROOT)
    text = text.replace('trace = "{root}/data/cycles/udds.csv"'.format(root=ROOT),
                        'trace = "{root}/data/gps/bremen_2020-03-25.gpx"'.format(root=ROOT))
    text = text[:text.index("[[traffic]]\nname = \"thu_pm\"")] + text[text.index("[emissions]"):]
    runs = {}
    for backend in ("sumo", "auto"):
        path = tmp_path / f"bremen_{backend}.toml"
        path.write_text(text.replace("[emissions]\n", f'[emissions]\nbackend = "{backend}"\n'))
        out = run_study(load_scenario(path), tmp_path / backend, workers=1, progress=False,
                        report=False)  # both check the network's slope against the trace
        runs[backend] = pd.read_parquet(out / "drivers.parquet")
    pd.testing.assert_frame_equal(runs["sumo"], runs["auto"], check_exact=True)
    df = runs["auto"]
    car = df[df["vehicle"] == "accord_table2"]
    assert len(car) == 4 and car["fuel_l_hbefa4_pc_petrol_euro_4"].notna().all()
    assert (car["distance_m"] > 42_000).all() and (df["collisions"] == 0).all()
