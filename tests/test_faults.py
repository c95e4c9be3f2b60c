"""Faults during a run and reuse of a results folder: every case ends in a clear error or in the
uninterrupted result, never a traceback, a hang, or a folder that says "complete" and is wrong.

Real processes, real signals, real file systems: read-only and full disks are tmpfs mounts
(skipped where this process may not mount, i.e. not root in a namespace that allows it).
"""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ecosumo.cli import main
from ecosumo.errors import EcosumoError, InputError
from ecosumo.report.html import write_report
from ecosumo.study.orchestrator import run_study
from ecosumo.study.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
NYCC = ROOT / "data" / "cycles" / "nycc.csv"
#: Longest any CLI case may take [s]; a case that hangs fails here instead of stalling CI.
TIMEOUT_S = 240

SCENARIO = """
[study]
name = "faults"
seed = {seed}
drivers = {drivers}
engine = "{engine}"
step_s = {step}
batch_size = 2
vehicles = ["accord_table2"]

[[traffic]]
name = "nycc"
trace = "{trace}"

[requirement]
max_travel_time_excess_pct = {excess}

[emissions]
compare = false

[analysis]
dcor_resamples = {resamples}
test_drivers = 0
"""


def scenario(tmp_path: Path, *, seed=5, drivers=8, engine="fast", step=1.0, trace=NYCC,
             resamples=19, excess=10.0, name="s.toml") -> Path:
    path = tmp_path / name
    path.write_text(SCENARIO.format(seed=seed, drivers=drivers, engine=engine, step=step,
                                    trace=trace, resamples=resamples, excess=excess))
    return path


def run(path: Path, out: Path, **kw) -> Path:
    return run_study(load_scenario(path), out, workers=1, progress=False, report=False, **kw)


def drivers(out: Path) -> pd.DataFrame:
    return pd.read_parquet(out / "drivers.parquet")


def manifest(out: Path) -> dict:
    return json.loads((out / "manifest.json").read_text())


def cli(*args, env=None, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "ecosumo.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=TIMEOUT_S,
                          env={**os.environ, **(env or {})}, **kw)


def assert_clean_error(proc, code, *needles):
    assert proc.returncode == code, proc.stderr
    assert "Traceback" not in proc.stderr and "ecosumo: " in proc.stderr
    for n in needles:
        assert n in proc.stderr, proc.stderr


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    """The uninterrupted run every faulty run must end equal to."""
    tmp = tmp_path_factory.mktemp("reference")
    return run(scenario(tmp), tmp / "ref")


# --- a results folder only ever holds one study's results --------------------------------------


@pytest.mark.slow
def test_batches_without_a_manifest_are_refused_unless_discarded(tmp_path, reference):
    out = tmp_path / "out"
    shutil.copytree(reference / "batches", out / "batches")
    other = scenario(tmp_path, seed=6)
    with pytest.raises(InputError, match="no manifest.json"):
        run(other, out)
    run(other, out, discard_existing=True)
    fresh = run(other, tmp_path / "fresh")
    pd.testing.assert_frame_equal(drivers(out), drivers(fresh), check_exact=True)
    assert not drivers(out)["a_m_s2"].equals(drivers(reference)["a_m_s2"])  # really seed 6


@pytest.mark.slow
def test_a_batch_copied_over_another_is_recomputed(tmp_path, reference, capsys):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    nycc = out / "batches" / "train" / "nycc"
    for suffix in (".parquet", ".envelope.npz"):
        shutil.copy(nycc / f"b00000{suffix}", nycc / f"b00001{suffix}")
    run(scenario(tmp_path), out, resume=True)
    assert "recomputing 1 batch file(s)" in capsys.readouterr().err
    pd.testing.assert_frame_equal(drivers(out), drivers(reference), check_exact=True)
    assert manifest(out)["recomputed_batches"][0].startswith("train/nycc/b00001")


@pytest.mark.slow
@pytest.mark.parametrize("damage", ["truncate", "zero", "npz", "other_study"])
def test_unreadable_or_foreign_batches_are_recomputed(tmp_path, reference, capsys, damage):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    nycc = out / "batches" / "train" / "nycc"
    target = nycc / "b00002.parquet"
    if damage == "truncate":
        target.write_bytes(target.read_bytes()[: target.stat().st_size // 2])
    elif damage == "zero":
        target.write_bytes(b"")
    elif damage == "npz":
        npz = nycc / "b00002.envelope.npz"
        npz.write_bytes(npz.read_bytes()[:-100])
    else:  # the same batch of a study with another seed
        foreign = run(scenario(tmp_path, seed=99, name="o.toml"), tmp_path / "other")
        shutil.copy(foreign / "batches" / "train" / "nycc" / "b00002.parquet", target)
    run(scenario(tmp_path), out, resume=True)
    err = capsys.readouterr().err
    assert "recomputing 1 batch file(s)" in err and "b00002" in err
    pd.testing.assert_frame_equal(drivers(out), drivers(reference), check_exact=True)


@pytest.mark.slow
def test_resume_refuses_changed_trace_contents(tmp_path):
    trace = tmp_path / "cycle.csv"
    shutil.copy(NYCC, trace)
    path = scenario(tmp_path, trace=trace)
    out = run(path, tmp_path / "out")
    rows = trace.read_text().splitlines()
    halved = [rows[0]] + [f"{t},{float(v) / 2}" for t, v in (r.split(",") for r in rows[1:])]
    trace.write_text("\n".join(halved) + "\n")  # same path, half the speeds
    with pytest.raises(InputError, match="trace_contents"):
        run(path, out, resume=True)


@pytest.mark.slow
def test_resume_refuses_a_changed_vehicle_definition(tmp_path, monkeypatch):
    from ecosumo.vehicles import catalog

    path = scenario(tmp_path)
    out = run(path, tmp_path / "out")
    text = catalog.DEFAULT_VEHICLES_PATH.read_text()
    start = text.index("[vehicles.accord_table2]")
    a0 = text.index("alpha0 = ", start)
    end = text.index("\n", a0)
    value = float(text[a0 + 9:end].split("#")[0])
    changed = text[:a0] + f"alpha0 = {value * 10!r}" + text[end:]
    changed = changed.replace('"cycles/', f'"{catalog.DEFAULT_VEHICLES_PATH.parent}/cycles/')
    (tmp_path / "vehicles.toml").write_text(changed)
    monkeypatch.setattr(catalog, "DEFAULT_VEHICLES_PATH", tmp_path / "vehicles.toml")
    with pytest.raises(InputError, match="vehicle_definitions"):
        run(path, out, resume=True)


def test_batch_checks_on_written_batch_files(tmp_path):
    """The check behind every reuse, on files written by the batch writer itself: a batch of
    this study passes; a copy under another index, another study's file, a truncated, empty
    or headerless file, and a broken companion do not."""
    from ecosumo.atomic import write_npz
    from ecosumo.study.batch import _write_batch_table
    from ecosumo.study.integrity import batch_problem
    from ecosumo.study.simulate import plan_batches

    sc = load_scenario(scenario(tmp_path))
    t0, t1 = plan_batches(sc, tmp_path / "out", study="abc")[:2]

    def write(task, study="abc"):
        task.path.parent.mkdir(parents=True, exist_ok=True)
        ids = np.arange(task.first_driver, task.first_driver + task.n_drivers)
        df = pd.DataFrame({"driver": ids, "vehicle": "accord_table2", "fuel_l": 0.1 * ids})
        _write_batch_table(task.path, df, task)
        write_npz(task.path.with_suffix(".envelope.npz"), n=np.array(2), study=np.array(study))

    write(t0)
    assert batch_problem(t0) is None and batch_problem(t1) == "missing"
    shutil.copy(t0.path, t1.path)
    shutil.copy(t0.path.with_suffix(".envelope.npz"), t1.path.with_suffix(".envelope.npz"))
    assert "index = 0, expected 1" in batch_problem(t1)
    import dataclasses
    assert "another study" in batch_problem(dataclasses.replace(t0, study="xyz"))
    whole = t0.path.read_bytes()
    for broken in (whole[: len(whole) // 2], b"", b"PAR1" * 3):
        t0.path.write_bytes(broken)
        assert batch_problem(t0).startswith("unreadable"), broken[:8]
    t0.path.write_bytes(whole)
    pd.DataFrame({"driver": [0, 1]}).to_parquet(t0.path)  # a Parquet file, but not a batch
    assert "no study identity" in batch_problem(t0)
    write(t0)
    npz = t0.path.with_suffix(".envelope.npz")
    npz.write_bytes(npz.read_bytes()[:-30])
    assert "envelope.npz is unreadable" in batch_problem(t0)


def test_collect_refuses_duplicated_drivers(tmp_path):
    """The last line of defence, should a batch check ever let a copy through."""
    from ecosumo.study.collect import _check_complete

    sc = load_scenario(scenario(tmp_path))
    ids = np.r_[0:5, 0:5, 10:12]  # drivers 0-4 twice, 5-9 missing: 12 rows for 12 drivers
    df = pd.DataFrame({"traffic": "nycc", "vehicle": "accord_table2", "driver": ids})
    with pytest.raises(EcosumoError, match="duplicated or missing"):
        _check_complete(df, "train", 12, sc)


# --- every outcome recorded -----------------------------------------------------------------------


@pytest.mark.slow
def test_no_driver_kept_fails_the_run_and_says_why(tmp_path):
    path = scenario(tmp_path)
    path.write_text(path.read_text().replace('step_s = 1.0', 'step_s = 1.0\nv0_m_s = 0.5')
                    + "\n[limits]\nv0_keeps_up = false\n")  # else refused before simulating
    with pytest.raises(EcosumoError, match="no driver of 8 meets"):
        run(path, tmp_path / "out")
    m = manifest(tmp_path / "out")
    assert m["status"] == "failed" and m["failed_during"] == "collect" and "no driver" in m["error"]


@pytest.mark.slow
def test_few_drivers_kept_is_a_warning_in_terminal_manifest_and_report(tmp_path, capsys):
    """A 0.5 % travel-time tolerance keeps 2 of these 12 drivers (17 %, below the 50 % bar).
    One worker is one process for the report too (issue 22: it started a pool of its own)."""
    calls = []

    def report(out_dir, **how):
        calls.append(how)
        return write_report(out_dir, **how)

    out = run_study(load_scenario(scenario(tmp_path, drivers=12, excess=0.5)), tmp_path / "out",
                    workers=1, progress=False, report=report)
    assert calls == [{"pool": None, "workers": 1}]
    assert "warning: only 2 of 12 drivers (17%)" in capsys.readouterr().err
    m = manifest(out)
    assert m["status"] == "complete" and "only 2 of 12" in m["warnings"][0]
    assert "Warning: only 2 of 12 drivers" in (out / "report.html").read_text()


@pytest.mark.slow
@pytest.mark.parametrize("text", ['{"status": "compl', "[1, 2, 3]", ""])
def test_truncated_or_non_object_manifest(tmp_path, reference, text, capsys):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    (out / "manifest.json").write_text(text)
    path = scenario(tmp_path)
    for args in (["report", out], ["run", path, "--out", out, "--quiet"],
                 ["run", path, "--out", out, "--resume", "--quiet"]):
        assert main([str(a) for a in args]) == 2
        err = capsys.readouterr().err
        assert "manifest.json" in err and "ecosumo: error:" in err and "Traceback" not in err


@pytest.mark.slow
def test_report_and_advise_refuse_a_truncated_drivers_parquet(tmp_path, reference, capsys):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    p = out / "drivers.parquet"
    p.write_bytes(p.read_bytes()[:100])
    assert main(["report", str(out)]) == 2
    assert "drivers.parquet: unreadable" in capsys.readouterr().err
    code = main(["advise", str(out), "--a", "1", "--b", "2", "--T", "1.5", "--s0", "2"])
    err = capsys.readouterr().err
    assert code == 2 and "drivers.parquet: unreadable" in err and "Traceback" not in err


@pytest.mark.slow
def test_report_refuses_deleted_tables_and_resume_rebuilds_them(tmp_path, reference, capsys):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    shutil.rmtree(out / "tables")
    assert main(["report", str(out)]) == 2  # not an empty report with exit 0 (QA F-FLT-2)
    err = capsys.readouterr().err
    assert "requirement.csv: missing" in err and "--resume" in err and "Traceback" not in err
    assert not (out / "report.html").exists()
    assert main(["run", str(scenario(tmp_path)), "--out", str(out), "--resume", "--no-report",
                 "--quiet"]) == 0
    for ref in sorted((reference / "tables").glob("*.csv")):  # the fix the message offers works
        assert (out / "tables" / ref.name).read_bytes() == ref.read_bytes(), ref.name


@pytest.mark.slow
def test_report_refuses_a_deleted_table_the_run_wrote(tmp_path, reference, capsys):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    written = json.loads((out / "analysis" / "settings.json").read_text())["tables"]
    name = next(n for n in written if n not in ("requirement", "summary"))  # e.g. routes
    (out / "tables" / f"{name}.csv").unlink()
    assert main(["report", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"tables/{name}.csv: missing" in err and "--resume" in err and "Traceback" not in err


@pytest.mark.slow
def test_report_and_advise_refuse_an_interrupted_run(tmp_path, reference, capsys):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    m = manifest(out)
    m["status"] = "interrupted"
    (out / "manifest.json").write_text(json.dumps(m))
    assert main(["report", str(out)]) == 2
    assert "was interrupted" in capsys.readouterr().err
    assert main(["advise", str(out), "--a", "1", "--b", "2", "--T", "1.5", "--s0", "2"]) == 2
    assert "was interrupted" in capsys.readouterr().err


@pytest.mark.slow
def test_a_failure_while_collecting_is_recorded(tmp_path, reference):
    out = tmp_path / "out"
    shutil.copytree(reference, out)
    shutil.rmtree(out / "envelopes")
    (out / "envelopes").write_text("a file where a folder belongs")
    with pytest.raises(OSError):
        run(scenario(tmp_path), out, resume=True)
    m = manifest(out)
    assert m["status"] == "failed" and m["failed_during"] == "collect"


def test_manifest_never_holds_infinity():
    from ecosumo.atomic import write_json
    from ecosumo.study.integrity import json_safe

    with pytest.raises(ValueError):  # strict JSON: the writer refuses it outright
        write_json(Path("/nonexistent/never-written.json"), {"x": float("inf")})
    assert json_safe({"a": [1.0, float("nan"), float("-inf")]}) == {"a": [1.0, None, None]}


# --- signals, locks: real processes ---------------------------------------------------------------


def default_sigint() -> None:
    """preexec_fn: the child starts with Ctrl-C at its default. A shell without job control
    starts background jobs (`bash .ci/run &`) with SIGINT ignored, which every child inherits;
    Python then installs no KeyboardInterrupt handler, and a test's Ctrl-C would be lost."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _start(path: Path, out: Path, *extra) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "ecosumo.cli", "run", str(path), "--out",
                             str(out), "--workers", "1", "--no-report", "--quiet", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_sigint)


def _wait_for(cond, what: str, timeout_s: float = 120.0) -> None:
    deadline = time.time() + timeout_s
    while not cond():
        if time.time() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)


def _batches(out: Path) -> int:
    return len(list((out / "batches").rglob("b*.parquet")))


def _pool_workers(pid: int) -> list[int]:
    """The pool workers of ecosumo process ``pid``: its children that are Python, forked (the
    parent's command line) or spawned (``spawn_main``), not netconvert or SUMO."""
    own = Path(f"/proc/{pid}/cmdline").read_bytes()
    children = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True)
    found = []
    for child in children.stdout.split():
        try:
            line = Path(f"/proc/{child}/cmdline").read_bytes()
        except FileNotFoundError:  # ended meanwhile
            continue
        if line == own or b"spawn_main" in line:
            found.append(int(child))
    return found


@pytest.fixture(scope="module")
def slow_reference(tmp_path_factory) -> tuple[Path, Path]:
    """A study slow enough (0.1 s step, 40 batches) to be stopped part-way."""
    tmp = tmp_path_factory.mktemp("slow")
    path = scenario(tmp, drivers=80, step=0.1)
    return path, run(path, tmp / "ref")


@pytest.mark.slow
@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_signal_during_batches_is_recorded_and_resumes_exactly(tmp_path, slow_reference, sig,
                                                               code):
    path, ref = slow_reference
    out = tmp_path / "out"
    proc = _start(path, out)
    _wait_for(lambda: _batches(out) >= 2, "two batches")
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == code, err
    assert "Traceback" not in err and "--resume" in err
    m = manifest(out)
    assert m["status"] == "interrupted" and m["stage"] == "batches"
    assert m["interrupted_by"] == ("SIGTERM" if sig == signal.SIGTERM else "SIGINT (Ctrl-C)")
    assert _batches(out) < 40
    assert cli("report", out).returncode == 2  # an interrupted run is not reported
    done = cli("run", path, "--out", out, "--resume", "--workers", "1", "--no-report", "--quiet")
    assert done.returncode == 0, done.stderr
    pd.testing.assert_frame_equal(drivers(out), drivers(ref), check_exact=True)
    assert manifest(out)["status"] == "complete"


@pytest.mark.slow
def test_a_worker_killed_mid_run_fails_the_run_instead_of_hanging(tmp_path, slow_reference):
    """multiprocessing.Pool waits forever for a worker the OOM killer took; the run must end."""
    path, ref = slow_reference
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "ecosumo.cli", "run", str(path), "--out",
                             str(out), "--workers", "2", "--no-report", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _wait_for(lambda: _batches(out) >= 1, "a batch")
    workers = _pool_workers(proc.pid)
    os.kill(workers[0], signal.SIGKILL)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 1 and "a worker process died" in err and "Traceback" not in err
    assert manifest(out)["status"] == "failed"
    done = cli("run", path, "--out", out, "--resume", "--workers", "2", "--no-report", "--quiet")
    assert done.returncode == 0, done.stderr
    pd.testing.assert_frame_equal(drivers(out), drivers(ref), check_exact=True)


@pytest.mark.slow
def test_workers_die_with_a_parent_killed_by_sigkill(tmp_path):
    """kill -9 of ecosumo mid-batches: its pool workers must not go on simulating (they used
    to, then hung or printed BrokenPipeError tracebacks; QA F-FLT-3) but end at once."""
    path = scenario(tmp_path, drivers=40, step=0.1)  # 20 batches of a few seconds each
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "ecosumo.cli", "run", str(path), "--out",
                             str(out), "--workers", "2", "--no-report", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    _wait_for(lambda: _batches(out) >= 1, "a batch")
    workers = _pool_workers(proc.pid)
    assert len(workers) == 2
    proc.kill()
    proc.wait()
    done = _batches(out)

    def alive(pid: int) -> bool:  # a zombie (dead, not yet reaped by init) counts as ended
        try:
            return Path(f"/proc/{pid}/stat").read_text().split(") ")[1][0] != "Z"
        except FileNotFoundError:
            return False

    try:  # the kernel's SIGKILL follows the parent's death at once; 5 s: a loaded machine
        _wait_for(lambda: not any(alive(p) for p in workers), "the orphaned workers to end", 5.0)
    finally:  # a failing test leaves no orphans behind
        for pid in filter(alive, workers):
            os.kill(pid, signal.SIGKILL)
    # the workers shared the parent's stderr: nothing from them (a traceback) once it is closed
    _, err = proc.communicate(timeout=TIMEOUT_S)
    assert "Traceback" not in err and "BrokenPipeError" not in err, err
    time.sleep(1.0)
    assert _batches(out) == done  # no orphan finished a batch after the parent died


@pytest.mark.slow
@pytest.mark.parametrize("workers, group", [(1, False), (2, True)])
def test_sigterm_during_statistics_is_recorded(tmp_path, workers, group):
    """SIGTERM to the process (or, as GNU timeout does, to its whole group, pool workers
    included: QA F-SIG-1) during the statistics: recorded, exit 143 within seconds."""
    path = scenario(tmp_path, drivers=40, resamples=50_000)  # minutes of permutations
    # two vehicles: two statistics jobs, so with 2 workers they run in a process pool
    path.write_text(path.read_text().replace('["accord_table2"]', '["accord_table2", "f150_table2"]'))
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "ecosumo.cli", "run", str(path), "--out",
                             str(out), "--workers", str(workers), "--no-report", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=group)
    _wait_for(lambda: (out / "manifest.json").exists()
              and manifest(out).get("stage") == "statistics", "the statistics")
    time.sleep(0.5)
    sent = time.monotonic()
    if group:
        os.killpg(proc.pid, signal.SIGTERM)
    else:
        proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    # 0.3-0.7 s normally; pool.end_now skips the pools' shutdown that once blocked; the bound
    # cleanup, plus margin for two cores shared by a loaded machine
    assert time.monotonic() - sent < 15.0
    assert proc.returncode == 143 and "Traceback" not in err, err
    m = manifest(out)
    assert m["status"] == "interrupted" and m["stage"] == "statistics"
    assert m["interrupted_by"] == "SIGTERM"


def test_end_now_ends_a_process_whose_exit_would_hang():
    """The F-SIG-1 hang in miniature: at exit the interpreter joins a thread that never ends
    (as concurrent.futures joins a stuck pool manager thread). end_now must end the process
    with the code it was given, after flushing what was printed."""
    code = ("import threading, sys\n"
            "from ecosumo.study.pool import end_now\n"
            "threading.Thread(target=threading.Event().wait).start()  # never ends\n"
            "print('interrupted', flush=False)\n"
            "end_now(143)\n"
            "sys.exit(143)\n")
    start = time.monotonic()
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 143 and proc.stdout == "interrupted\n", proc
    # interpreter start and the import (about 1 s; 10 s leaves room for a loaded machine)
    assert time.monotonic() - start < 10.0


@pytest.mark.slow
def test_one_writer_per_folder_and_stale_locks(tmp_path, slow_reference):
    path, _ = slow_reference
    out = tmp_path / "out"
    first = _start(path, out)
    _wait_for(lambda: (out / ".ecosumo.lock").exists()
              and (out / ".ecosumo.lock").read_text().strip(), "the lock")
    for extra in ([], ["--resume"]):
        second = cli("run", path, "--out", out, "--workers", "1", "--no-report", "--quiet", *extra)
        assert_clean_error(second, 2, "in use by another ecosumo run", f"pid {first.pid}")
    first.send_signal(signal.SIGTERM)
    first.communicate(timeout=TIMEOUT_S)
    # a lock left by a process that no longer runs (as after kill -9) is stale
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    (out / ".ecosumo.lock").write_text(json.dumps({"pid": gone.pid,
                                                   "host": socket.gethostname()}))
    resumed = cli("run", path, "--out", out, "--resume", "--workers", "1", "--no-report",
                  "--quiet")
    assert resumed.returncode == 0, resumed.stderr
    assert f"stale lock of pid {gone.pid}" in resumed.stderr


# --- file systems: read-only, full, missing ----------------------------------------------------


@pytest.fixture
def mount_tmpfs(tmp_path):
    """mount_tmpfs(name, size, ro=False) -> a tmpfs mount point (unmounted afterwards)."""
    mounted = []

    def do(name: str, size: str, ro: bool = False) -> Path:
        point = tmp_path / name
        point.mkdir()
        opts = f"size={size}" + (",ro" if ro else "")
        proc = subprocess.run(["mount", "-t", "tmpfs", "-o", opts, "tmpfs", str(point)],
                              capture_output=True)
        if proc.returncode != 0:
            pytest.skip("cannot mount a tmpfs here (needs root with CAP_SYS_ADMIN)")
        mounted.append(point)
        return point

    yield do
    for point in mounted:
        subprocess.run(["umount", "-l", str(point)], capture_output=True)


@pytest.mark.slow
def test_out_on_a_read_only_file_system(tmp_path, mount_tmpfs):
    ro = mount_tmpfs("ro", "1m", ro=True)
    proc = cli("run", scenario(tmp_path), "--out", ro / "out", "--quiet")
    assert_clean_error(proc, 2, f"--out {ro / 'out'}", "cannot be written", "Read-only")


@pytest.mark.slow
def test_out_where_no_folder_can_be(tmp_path):
    proc = cli("run", scenario(tmp_path), "--out", "/proc/ecosumo-results", "--quiet")
    assert_clean_error(proc, 2, "--out /proc/ecosumo-results", "cannot be written")


@pytest.mark.slow
def test_network_cache_read_only_and_corrupt(tmp_path, mount_tmpfs):
    path = scenario(tmp_path, drivers=2, engine="sumo")
    ro = mount_tmpfs("ro_nets", "1m", ro=True)
    proc = cli("scenario", "nets", path, env={"ECOSUMO_NET_DIR": str(ro)})
    assert_clean_error(proc, 2, str(ro), "network cache cannot be written", "ECOSUMO_NET_DIR")
    cache = tmp_path / "nets"
    built = cli("scenario", "nets", path, env={"ECOSUMO_NET_DIR": str(cache)})
    assert built.returncode == 0, built.stderr
    (net,) = [Path(p) for p in built.stdout.split()]
    whole = net.read_bytes()
    net.write_bytes(whole[: len(whole) // 2])  # as a killed writer or a full disk leaves it
    proc = cli("run", path, "--out", tmp_path / "out", "--workers", "1", "--no-report",
               "--quiet", env={"ECOSUMO_NET_DIR": str(cache)})
    assert proc.returncode == 0, proc.stderr  # SUMO ran on the rebuilt network
    assert "is truncated or corrupt: rebuilding it" in proc.stderr
    assert net.read_bytes() == whole  # rebuilt byte for byte


@pytest.mark.slow
def test_disk_full_during_batches_fails_cleanly_and_resumes_exactly(tmp_path, slow_reference,
                                                                    mount_tmpfs):
    path, ref = slow_reference
    # the reserve (256 kB) + a few of the 40 batches (each ~0.6 MB: its envelope's exact
    # fixed-point sums over 6,000 steps, tests/test_envelopes.py)
    disk = mount_tmpfs("small", "3m")
    out = disk / "out"
    proc = cli("run", path, "--out", out, "--workers", "1", "--no-report", "--quiet")
    assert_clean_error(proc, 1, "No space left on device", "--resume")
    assert proc.stderr.count("\n") <= 3  # one error line (and the repairs note), no chains
    m = manifest(out)
    assert m["status"] == "failed" and "No space left" in m["error"]
    assert 0 < _batches(out) < 40
    subprocess.run(["mount", "-o", "remount,size=64m", str(disk)], check=True)
    done = cli("run", path, "--out", out, "--resume", "--workers", "1", "--no-report", "--quiet")
    assert done.returncode == 0, done.stderr
    pd.testing.assert_frame_equal(drivers(out), drivers(ref), check_exact=True)


@pytest.mark.parametrize("target, needle", [
    ("missing/trip.png", "does not exist"),
    ("trip.xyz", "unknown image type .xyz"),
    ("/proc/trip.png", "cannot be written"),
])
def test_traces_show_plot_into_a_bad_place(tmp_path, capsys, target, needle):
    png = target if target.startswith("/") else tmp_path / target
    code = main(["traces", "show", str(NYCC), "--plot", str(png)])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and "Traceback" not in err, err


@pytest.mark.slow
def test_sigterm_during_a_replicate_is_recorded_as_interrupted_in_the_main_run(tmp_path):
    """A replicate is a nested run: SIGTERM while it computes its statistics ends the whole study
    with 143, and the main manifest says interrupted (by SIGTERM), not failed (QA)."""
    path = scenario(tmp_path, drivers=40, resamples=50_000)  # minutes of permutations per run
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "ecosumo.cli", "run", str(path), "--out",
                             str(out), "--workers", "1", "--no-report", "--quiet",
                             "--replicates", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    rep = out / "replicates" / "r1"
    _wait_for(lambda: (rep / "manifest.json").exists()
              and manifest(rep).get("stage") == "statistics", "the replicate's statistics",
              timeout_s=600.0)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 143 and "Traceback" not in err, err
    assert manifest(rep)["status"] == "interrupted"
    m = manifest(out)
    assert m["status"] == "interrupted" and m["interrupted_by"] == "SIGTERM", m


@pytest.mark.slow
def test_the_interrupt_message_is_the_real_resume_command_and_it_works(tmp_path):
    """Ctrl-C after two of 20 batches, run from the scenario's folder with relative paths: the
    message is `ecosumo run s.toml --out m1 --resume`, and running exactly that completes."""
    import shlex
    import signal
    import subprocess
    import sys
    import time

    from test_faults import TIMEOUT_S, default_sigint, scenario

    scenario(tmp_path, drivers=40, step=0.1)
    cmd = [sys.executable, "-m", "ecosumo.cli", "run", "s.toml", "--out", "m1", "--workers",
           "1", "--no-report", "--quiet"]
    proc = subprocess.Popen(cmd, cwd=tmp_path, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_sigint)
    deadline = time.time() + TIMEOUT_S
    while len(list((tmp_path / "m1" / "batches").rglob("b*.parquet"))) < 2:
        assert time.time() < deadline and proc.poll() is None, "no two batches"
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    assert proc.returncode == 130, err
    said = err.split("continue with: ")[1].split(" (")[0].strip()
    assert said == "ecosumo run s.toml --out m1 --resume", err
    args = shlex.split(said)[1:] + ["--workers", "1", "--no-report", "--quiet"]
    done = subprocess.run([sys.executable, "-m", "ecosumo.cli", *args], cwd=tmp_path,
                          capture_output=True, text=True, timeout=TIMEOUT_S)
    assert done.returncode == 0, done.stderr
