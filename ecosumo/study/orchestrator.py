"""The orchestrator: scenario -> batches (worker processes) -> results folder -> analysis -> report.

The batches are planned and simulated by :mod:`ecosumo.study.simulate` (one Parquet file per
finished batch under ``DIR/batches/``: what ``--resume`` relies on), merged by
:mod:`ecosumo.study.collect`, analysed by :mod:`ecosumo.study.tables`; the folder's layout and
its one reader are :mod:`ecosumo.study.results`. The manifest records every way a run ends.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import platform
import shlex
import shutil
import sys
import time
from collections.abc import Callable
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import pandas as pd

from ecosumo.atomic import write_json
from ecosumo.errors import (EXIT_INTERRUPTED, EXIT_TERMINATED, EcosumoError, InputError,
                            Interrupted, Terminated, describe)
from ecosumo.progress import progress as progress_report
from ecosumo.resources import shipped_scenarios
from ecosumo.study.batch import run_batch
from ecosumo.study.collect import collect
from ecosumo.study.integrity import (LOCK_FILE, batch_problem, check_writable, json_safe,
                                     make_reserve, record_status, results_lock,
                                     sigterm_as_interrupt, study_identity)
from ecosumo.study.limits import MIN_STATISTICS_DRIVERS, check_study_limits
from ecosumo.study.pool import WorkerPool, process_map, tree_cpu_s
from ecosumo.study.preflight import study_facts
from ecosumo.study.replicates import run_replicates
from ecosumo.study.results import MANIFEST, OUTPUTS, RUN_OUTPUTS, read_manifest
from ecosumo.study.scenario import Scenario
from ecosumo.study.sensitivity import (delta_size_warning, finish_sobol_design,
                                      plan_sobol_design, run_sobol_design,
                                      simulate_design_job)
from ecosumo.study.simulate import BatchTask, build_networks, desired_speeds_m_s, plan_batches
from ecosumo.study.tables import analyze_results


def versions() -> dict:

    out = {"python": platform.python_version(), "platform": platform.platform()}
    for pkg in ("ecosumo", "eclipse-sumo", "libsumo", "sumolib", "numpy", "scipy", "pandas",
                "pyarrow", "dcor", "scikit-learn", "numba", "matplotlib"):
        try:
            out[pkg] = version(pkg)
        except PackageNotFoundError:
            out[pkg] = None
    return out


def _identity(scenario: Scenario, save_trajectories: bool) -> dict:
    """What must match for --resume to continue a run: everything that decides the batches.

    The statistics settings ([analysis], except the size of the test population) are left out:
    they only act after the simulation, so a run can resume with them changed (the manifest
    records the settings of the last run). ``run_study`` adds the contents of the traces, the
    vehicle definitions and the versions that change results (``integrity.study_identity``).
    """
    d = scenario.to_dict()
    for key in ("path", "workers", "analysis", "name", "limits"):
        d.pop(key, None)  # the worker count never changes results
    d["test_drivers"] = scenario.analysis.test_drivers
    d["save_trajectories"] = save_trajectories
    return d


def _write_json(path: Path, data: dict) -> None:
    write_json(path, json_safe(data))


def _prepare(scenario: Scenario, out_dir: Path, resume: bool, identity: dict,
             discard_existing: bool = False) -> dict:
    """The manifest of the run: a new one, or the old one to resume (same study only).

    A folder that holds results but no manifest is refused (they cannot be checked) unless
    ``discard_existing``, which deletes whatever an earlier run wrote there.
    """
    manifest_path = out_dir / MANIFEST
    where = f"--out {out_dir}"
    ours = OUTPUTS if manifest_path.exists() else RUN_OUTPUTS  # never others' "figures"
    found = [name for name in ours if (out_dir / name).exists()]
    if discard_existing and found:
        for name in found:
            target = out_dir / name
            shutil.rmtree(target) if target.is_dir() else target.unlink()
        _say(f"discarded the earlier results in {out_dir} ({', '.join(found)})")
    elif found and not manifest_path.exists():
        raise InputError(where, f"holds results ({', '.join(found)}) but no {MANIFEST}, so "
                         "nothing says which study they belong to",
                         "choose another --out, or pass --discard-existing to delete them")
    if manifest_path.exists():
        old = read_manifest(out_dir)
        if not resume:
            raise InputError(where, f"already holds a run ({old.get('status', '?')})",
                             "continue it with --resume, choose another --out, or start over "
                             "with --discard-existing")
        old_identity = old.get("identity") if isinstance(old.get("identity"), dict) else {}
        if old_identity != identity:
            changed = sorted(k for k in set(identity) | set(old_identity)
                             if k != "study_hash" and old_identity.get(k) != identity.get(k))
            raise InputError(where, f"holds a run of a different study (changed: "
                             f"{', '.join(changed)})", "--resume needs the same scenario, seed, "
                             "engine, driver count, trace contents and vehicle definitions; "
                             "choose another --out or pass --discard-existing")
        manifest = old
        for key in ("error", "failed_during", "interrupted_by", "warnings", "report_error"):
            manifest.pop(key, None)  # of an earlier attempt
        manifest["scenario"] = scenario.to_dict()
        manifest.setdefault("resumed_at", []).append(time.strftime("%Y-%m-%dT%H:%M:%S"))
    else:
        if resume:
            _say(f"--resume: {out_dir} holds no run to continue, so this is a new run")
        manifest = {"scenario": scenario.to_dict(), "identity": identity, "seed": scenario.seed,
                    "engine": scenario.engine, "desired_speed_m_s": desired_speeds_m_s(scenario),
                    "trip_window": dataclasses.asdict(scenario.trip_window),
                    "versions": versions(),
                    "started_at": time.strftime("%Y-%m-%dT%H:%M:%S"), "timings_s": {}}
    manifest["status"] = "running"
    manifest["stage"] = "batches"
    _write_json(manifest_path, manifest)
    make_reserve(out_dir)
    return manifest


def _resume_command(scenario: Scenario, out_dir: Path) -> str:
    """``ecosumo run mids.toml --out m1 --resume``: a shipped scenario by name, a file relative
    to the working folder when it lies inside it; options that changed the study (--drivers,
    --engine, ...) must be given again, and the message says so."""

    path = Path(scenario.path).resolve()
    names = {p.resolve(): name for name, p in shipped_scenarios().items()}
    try:
        given = names.get(path) or str(path.relative_to(Path.cwd().resolve()))
    except ValueError:
        given = str(path)
    return (f"ecosumo run {shlex.quote(given)} --out {shlex.quote(str(out_dir))} --resume "
            "(with the other options of this run)")


def check_out(out_dir: str | os.PathLike) -> None:
    """--out refused before any work, creating nothing: a symbolic link to nothing (mkdir would
    say only "File exists"), a file, a file on the way, or a folder that cannot be written (the
    CLI calls it before it loads the scenario; ``run_study`` again)."""
    out_dir = Path(out_dir)
    where = f"--out {out_dir}"
    if out_dir.is_symlink() and not out_dir.exists():
        raise InputError(where, f"is a symbolic link to {os.readlink(out_dir)}, "
                         "which does not exist", "create the folder it points to, or choose "
                         "another --out")
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(where, "is a file, not a folder", "choose another --out")
    first = out_dir.absolute()
    while not first.exists() and first.parent != first:
        first = first.parent
    if not first.is_dir():
        raise InputError(where, f"{first} is a file, so no folder can be made in it",
                         "choose another --out")
    if not os.access(first, os.W_OK | os.X_OK):
        why = ("Read-only file system" if os.statvfs(first).f_flag & os.ST_RDONLY
               else "Permission denied")
        raise InputError(where, f"cannot be written ({why}: {first})",
                         "choose a folder on a writable file system")


@contextlib.contextmanager
def _created_for_the_run(out_dir: Path):
    """``out_dir`` made (:func:`check_writable`); if the run is refused (InputError) before it
    has written its manifest, the folders it made are removed again: a refused run leaves
    nothing. (Not on Ctrl-C or SIGTERM: a run stopped there may be another's folder by then.)"""
    first = None
    for folder in (out_dir, *out_dir.parents):
        if os.path.lexists(folder):
            break
        first = folder
    check_writable(out_dir)
    try:
        yield
    except InputError:
        left = [] if first is None else [f for f in first.rglob("*") if not f.is_dir()]
        if first is not None and all(f.name == LOCK_FILE for f in left):
            shutil.rmtree(first, ignore_errors=True)
        raise


def _say(message: str) -> None:
    """A note for the user (stderr; never swallowed by --quiet: it says what changed)."""
    print(f"ecosumo: {message}", file=sys.stderr, flush=True)


def _worker_count(scenario: Scenario, workers: int | None) -> int:
    n = workers if workers is not None else scenario.workers
    return n if n and n > 0 else (os.cpu_count() or 1)


def _check_workers(scenario: Scenario, workers: int | None) -> None:
    if workers is not None and workers < 0:
        raise InputError("run_study(workers)", f"must be 0 (one per core) or more, got {workers}")
    if workers is not None and workers > scenario.limits.max_workers:
        raise InputError("run_study(workers)", f"{workers} is above the limit of "
                         f"{scenario.limits.max_workers} processes",
                         "use fewer, or raise [limits] max_workers")


def prepare_worker() -> None:
    """What a study's worker needs before its first batch: this module (and so the batches' and
    the design's modules: unpickling this function imports them; scikit-learn loads with the
    first statistics task, scipy.stats too unless the worker was forked after the Sobol'
    design's plan imported it) and numba's compiler ready (``study/_warm_kernel.py``).
    Together ~1.2-1.4 CPU-s that the first batch paid. On Linux it runs once, in the process
    that forks the workers, before its first batch (``WorkerPool(inherit=True)``); elsewhere in
    each spawned worker as it starts."""
    from ecosumo.study._warm_kernel import one_more

    one_more(1)


def start_workers(scenario: Scenario, workers: int | None = None, *,
                  scheduler: str | None = None) -> WorkerPool | None:
    """The study's worker processes: on Linux forked from this process at the study's first
    batch, once it has planned the study and run :func:`prepare_worker` (they inherit what it
    imported); elsewhere spawned now, their start and imports running while the caller goes on
    (``ecosumo run`` imports the report and plans meanwhile; issue 22). Pass the pool to
    :func:`run_study` (``pool=``) and close it after (it is a context manager). None when the
    study runs in this process (one worker) or on a Dask cluster (``scheduler``).

    Raises
    ------
    InputError
        ``workers`` below 0 or above ``[limits] max_workers``.
    """
    _check_workers(scenario, workers)
    local = _worker_count(scenario, workers)
    if local <= 1 or scheduler:
        return None
    return WorkerPool(local, prepare=prepare_worker, start=True, inherit=True)


def run_study(scenario: Scenario, out_dir: str | os.PathLike, *, workers: int | None = None,
              resume: bool = False, save_trajectories: bool = False, progress: bool = True,
              report: Callable[[Path], object] | None = None, scheduler: str | None = None,
              discard_existing: bool = False, pool: WorkerPool | None = None) -> Path:
    """Run a scenario into ``out_dir`` (finished batches persist; ``resume`` continues).

    Batches run in ``workers`` local processes (default: the scenario's, else one per core), or
    on a Dask cluster when ``scheduler`` is its address (``tcp://host:8786``): the cluster's
    workers must see ``out_dir`` and the data on a shared file system and run one thread each
    (libsumo holds one simulation per process). Results are the same either way.

    One run at a time holds the folder (a lock); every way the run ends is recorded in the
    manifest ("complete", "failed" with the error, "interrupted" by Ctrl-C or SIGTERM), and
    only a run that says "complete" is read by ``report`` and ``advise`` (docs/guarantees.md).

    Parameters
    ----------
    scenario : Scenario
        From :func:`ecosumo.study.scenario.load_scenario` (``with_overrides`` for a variant).
    out_dir : path
        The results folder (created; its layout: :mod:`ecosumo.study.results`).
    workers : int, optional
        Local worker processes; 0 means one per core.
    resume : bool
        Continue an interrupted run of the same study in ``out_dir``.
    save_trajectories : bool
        Also write ``trajectories/<traffic>.npz``.
    progress : bool
        Progress bars.
    report : callable, optional
        The report writer run at the end, once the run is complete (the CLI and
        :func:`ecosumo.run_study` pass :func:`ecosumo.report.html.write_report`; the study room
        sits below the report room, so it is handed in, not imported), called as
        ``report(out_dir, pool=pool, workers=n)``: ``pool`` is the study's
        :class:`~ecosumo.study.pool.WorkerPool` for its figures, or None, and n the study's
        local worker count (with no pool: the processes the report may use; 1 draws the figures
        in this process). None or False: no report.
    scheduler : str, optional
        Address of a Dask scheduler to run the batches on.
    discard_existing : bool
        Replace an earlier run's results in ``out_dir``.
    pool : WorkerPool, optional
        The study's workers, already started (:func:`start_workers`, with the same
        ``workers``); the caller closes it. None: the run starts its own when it needs one.

    Returns
    -------
    pathlib.Path
        ``out_dir``.
    """

    out_dir = Path(out_dir)
    check_study_limits(str(scenario.path), scenario)  # again: --drivers etc. bypass the loader
    _check_workers(scenario, workers)
    check_out(out_dir)
    notes: list[str] = []
    with _created_for_the_run(out_dir), sigterm_as_interrupt(), results_lock(out_dir, notes):
        for note in notes:
            _say(note)
        facts = study_facts(scenario)  # traces as simulated: limits, repairs, contents, power
        for line in facts["messages"]:
            _say(line)
        identity = study_identity(_identity(scenario, save_trajectories), facts["trace_hashes"],
                                  scenario.vehicles)
        manifest = _prepare(scenario, out_dir, resume, identity, discard_existing)
        manifest["traces"] = facts["traces"]
        manifest["warnings"] = list(facts["warnings"])
        for warning in facts["warnings"]:  # not only in manifest.json and the report
            _say(f"warning: {warning}")
        try:
            _execute(scenario, out_dir, manifest, workers=workers,
                     save_trajectories=save_trajectories, progress=progress, report=report,
                     scheduler=scheduler, pool=pool)
        except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM (Terminated)
            sigterm = isinstance(exc, Terminated)
            by = "SIGTERM" if sigterm else "SIGINT (Ctrl-C)"
            if manifest.get("status") == "complete":  # only the report was cut short
                manifest["report_error"] = f"interrupted by {by}: run ecosumo report DIR"
            else:
                manifest["status"] = "interrupted"
                manifest["interrupted_by"] = by
            unsaved = record_status(out_dir, manifest)
            saved = sum(1 for p in (out_dir / "batches").rglob("b*.parquet"))
            raise Interrupted(
                f"interrupted during {manifest.get('stage', '?')}: {saved} batch file(s) are "
                f"saved in {out_dir}" + (f" (the manifest could not be updated: {unsaved})"
                                         if unsaved else "")
                + f"; continue with: {_resume_command(scenario, out_dir)}",
                EXIT_TERMINATED if sigterm else EXIT_INTERRUPTED) from None
        except Interrupted as exc:  # a nested run (a replicate) was interrupted and said so
            by = "SIGTERM" if exc.exit_code == EXIT_TERMINATED else "SIGINT (Ctrl-C)"
            if manifest.get("status") == "complete":
                manifest["report_error"] = f"interrupted by {by}: run ecosumo report DIR"
            else:
                manifest["status"] = "interrupted"
                manifest["interrupted_by"] = by
            unsaved = record_status(out_dir, manifest)
            raise Interrupted(f"{exc}; continue the whole study with: "
                              f"{_resume_command(scenario, out_dir)}"
                              + (f" (the manifest could not be updated: {unsaved})"
                                 if unsaved else ""), exc.exit_code) from None
        except BaseException as exc:  # the manifest must not claim a run is still going
            if manifest.get("status") != "complete":
                manifest["status"] = "failed"
                manifest["failed_during"] = manifest.get("stage", "?")
            manifest["error" if manifest["status"] == "failed" else "report_error"] = describe(exc)
            unsaved = record_status(out_dir, manifest)
            if unsaved:
                _say(f"warning: the manifest could not record the failure ({unsaved}); it "
                     "still says 'running', which no command reads as complete")
            raise
    return out_dir


def _execute(scenario: Scenario, out_dir: Path, manifest: dict, *, workers, save_trajectories,
             progress, report, scheduler, pool=None) -> None:
    """Batches, collect, statistics, report; ``manifest["stage"]`` says where it is."""
    t0 = time.perf_counter()
    tasks = plan_batches(scenario, out_dir, save_trajectories=save_trajectories,
                         study=manifest["identity"]["study_hash"])
    todo, rejected = [], []
    for task in tasks:
        problem = batch_problem(task)
        if problem:
            todo.append(task)
            if problem != "missing":
                rejected.append(f"{task.group}/{task.traffic['name']}/b{task.index:05d}: {problem}")
    if rejected:
        _say(f"recomputing {len(rejected)} batch file(s) that failed the check: "
             + "; ".join(rejected[:5]) + (f"; and {len(rejected) - 5} more" if len(rejected) > 5
                                           else ""))
        manifest.setdefault("recomputed_batches", []).extend(rejected)
    build_networks(scenario, todo)
    n_workers = min(_worker_count(scenario, workers), max(1, len(todo)))
    manifest["workers"] = n_workers
    _write_json(out_dir / MANIFEST, manifest)
    for task in todo:  # a batch that failed the check is redone as a whole
        task.path.unlink(missing_ok=True)
    # One pool of worker processes for the whole study (issue 22): the batches, then the
    # Sobol' design's jobs (they need nothing from the batches, so they queue behind them and
    # fill the workers a batch tail leaves idle), the statistics and the report's figures. A
    # pool per stage paid the process start and imports each time. One worker or Dask: none.
    # The caller's (start_workers, already started), or the run's own.
    with contextlib.ExitStack() as stack:
        if pool is None and not scheduler:
            pool = start_workers(scenario, workers)
            if pool is not None:
                stack.enter_context(pool)
        _stages(scenario, out_dir, manifest, tasks, todo, n_workers, pool, workers=workers,
                progress=progress, report=report, scheduler=scheduler, t0=t0)


def _stages(scenario, out_dir, manifest, tasks, todo, n_workers, pool, *, workers, progress,
            report, scheduler, t0) -> None:
    """The stages after planning, on the study's ``pool`` (None: in this process, or Dask)."""
    cpu = _StageCPU(manifest)
    design = design_frames = None
    if scenario.analysis.sobol_n and pool is not None:
        design = plan_sobol_design(scenario, out_dir)[1]
        design_frames = {}
    bar = _progress(len(tasks), len(tasks) - len(todo), progress, scenario.name)
    t_design = 0.0
    try:
        if scheduler:
            manifest["workers"] = f"dask: {scheduler}"
            _run_on_dask(scheduler, todo, bar)
        elif pool is None:
            for task in todo:
                run_batch(task)
                bar.update(1)
        else:  # a worker that dies (OOM, kill -9) is an error here, not a hang
            items = [("batch", i, task) for i, task in enumerate(todo)]
            items += [("design", i, job) for i, job in enumerate(design.jobs if design else [])]
            left = len(todo)
            if not left:
                t_design = time.perf_counter()
            for kind, i, frame in process_map(_pool_item, items, n_workers, pool=pool,
                                              what="batch or Sobol' design job"):
                if kind == "batch":
                    bar.update(1)
                    left -= 1
                    if not left:
                        t_design = time.perf_counter()
                else:
                    design_frames[i] = frame
            t_design = time.perf_counter() - (t_design or time.perf_counter())
    finally:
        bar.close()
    t_sim = time.perf_counter() - t0 - t_design
    cpu.mark("simulation")  # with the Sobol' design's jobs that ran beside the batches
    manifest["stage"] = "collect"
    t1 = time.perf_counter()
    train = collect(scenario, out_dir, tasks)
    timings = manifest["timings_s"]
    timings["simulation"] = round(timings.get("simulation", 0) + t_sim, 3)
    timings["collect"] = round(time.perf_counter() - t1, 3)  # issue 22: every stage timed
    cpu.mark("collect")
    manifest["kept"] = _check_kept(scenario, train, manifest["warnings"])

    delta_note = delta_size_warning(scenario, manifest["kept"])  # QA F-SENS-1
    if delta_note and delta_note not in manifest["warnings"]:
        manifest["warnings"].append(delta_note)
        _say(f"warning: {delta_note}")
    manifest["stage"] = "statistics"
    _write_json(out_dir / MANIFEST, manifest)
    if design is not None:  # simulated beside the batches: write it
        t1 = time.perf_counter()
        finish_sobol_design(scenario, design, [design_frames[i] for i in range(len(design.jobs))])
        manifest["timings_s"]["sobol_design"] = round(t_design + time.perf_counter() - t1, 3)
        manifest["timings_s"]["sobol_design_beside_batches"] = True
    elif scenario.analysis.sobol_n:  # the Saltelli design of the Sobol' analysis, fast engine

        t1 = time.perf_counter()
        run_sobol_design(scenario, out_dir, workers=_worker_count(scenario, workers),
                         progress=progress)
        manifest["timings_s"]["sobol_design"] = round(time.perf_counter() - t1, 3)
    cpu.mark("sobol_design")
    t1 = time.perf_counter()

    analyze_results(out_dir, scenario, progress=progress, workers=_worker_count(scenario, workers),
                    pool=pool)
    manifest["timings_s"]["analysis"] = round(time.perf_counter() - t1, 3)
    cpu.mark("analysis")
    if scenario.replicates:  # K more driver samples (out/replicates/rK), their spread in tables/

        t1 = time.perf_counter()
        manifest["replicates"] = run_replicates(scenario, out_dir, run_study, workers=workers,
                                                progress=progress, pool=pool)  # unfinished
        # ones continue; on this study's workers
        manifest["timings_s"]["replicates"] = round(time.perf_counter() - t1, 3)
        cpu.mark("replicates")
    manifest["status"] = "complete"
    manifest["stage"] = "report" if report else "done"
    manifest["finished_at"] = time.strftime("%Y-%m-%dT%H:%M:%S")
    _write_json(out_dir / MANIFEST, manifest)
    if report:
        t2 = time.perf_counter()
        # the figures drawn by the study's workers, or (no pool) in as many processes as the
        # study was given: --workers 1 is one process for the report too
        report(out_dir, pool=pool, workers=_worker_count(scenario, workers))
        manifest["timings_s"]["report"] = round(time.perf_counter() - t2, 3)
        cpu.mark("report")
        manifest["stage"] = "done"
        _write_json(out_dir / MANIFEST, manifest)


class _StageCPU:
    """``manifest["cpu_s"]``: CPU seconds of this process and its workers per stage of this
    attempt (``pool.tree_cpu_s``; the workers' time is counted when a stage ends, so work a
    worker does beside the next stage lands in the stage where it is noticed)."""

    def __init__(self, manifest: dict) -> None:
        self.out = manifest["cpu_s"] = {}
        self.last = tree_cpu_s()

    def mark(self, stage: str) -> None:
        now = tree_cpu_s()
        self.out[stage] = round(now - self.last, 3)
        self.last = now


def _pool_item(item):
    """One job of the batch pool: a study batch (written to its file) or a Sobol' design job
    (its frame comes back), as (kind, index, frame or None)."""
    kind, i, job = item
    if kind == "batch":
        run_batch(job)
        return kind, i, None
    return kind, i, simulate_design_job(job)


def _check_kept(scenario: Scenario, train: pd.DataFrame, warnings: list[str]) -> dict:
    """Share of drivers kept per scenario; a warning below ``limits.min_kept_share``, an error
    when a scenario keeps none (its statistics would be empty tables)."""

    kept = train.groupby(["traffic", "vehicle"], sort=False)["kept"].agg(["sum", "size"])
    out = {}
    for (traffic, vehicle), row in kept.iterrows():
        label = f"{traffic}/{vehicle}"
        out[label] = {"kept": int(row["sum"]), "drivers": int(row["size"])}
        share = row["sum"] / row["size"]
        reasons = train[(train["traffic"] == traffic) & (train["vehicle"] == vehicle)
                        & ~train["kept"]]["set_aside"].value_counts()
        why = ", ".join(f"{n} {r}" for r, n in reasons.items())
        if row["sum"] == 0:
            raise EcosumoError(f"{label}: no driver of {int(row['size'])} meets the equal travel "
                               f"time and distance requirement ({why}); the step, desired speed, "
                               "driver ranges or trace make the study meaningless: check them")
        if MIN_STATISTICS_DRIVERS <= row["sum"] < scenario.analysis.gpr_folds:
            raise EcosumoError(f"{label}: only {int(row['sum'])} driver(s) kept, fewer than "
                               f"analysis.gpr_folds = {scenario.analysis.gpr_folds} ({why})")
        if share < scenario.limits.min_kept_share:
            msg = (f"only {int(row['sum'])} of {int(row['size'])} drivers ({share:.0%}) of "
                   f"{label} meet the equal travel time and distance requirement ({why}); "
                   "its statistics describe that subset only")
            warnings.append(msg)
            _say(f"warning: {msg}")
    return out


def _run_on_dask(address: str, tasks: list[BatchTask], bar) -> None:
    try:
        from dask.distributed import Client, as_completed  # optional and heavy: a Dask run only
    except ImportError:
        raise EcosumoError("--scheduler needs Dask: pip install 'ecosumo[dask]'") from None
    try:
        client = Client(address, timeout=30)
    except (OSError, ValueError) as exc:  # unreachable, or not an address (unknown scheme)
        raise EcosumoError(f"cannot reach the Dask scheduler at {address}: {exc}; give its "
                           "address as tcp://host:8786") from None
    with client:
        threads = client.nthreads()
        if not threads:
            raise EcosumoError(f"the Dask cluster at {address} has no workers")
        if any(n != 1 for n in threads.values()):
            raise EcosumoError(f"Dask workers at {address} run {sorted(set(threads.values()))} "
                               "threads; libsumo needs one simulation per process: start them "
                               "with 'dask worker ADDRESS --nthreads 1 --nworkers N'")
        futures = client.map(run_batch, tasks, pure=False)
        for future in as_completed(futures):
            future.result()  # re-raises a worker's error here
            bar.update(1)


def _progress(total: int, done: int, enabled: bool, name: str):
    return progress_report(total=total, initial=done, desc=f"{name}: batches", unit="batch",
                           disable=not enabled)
