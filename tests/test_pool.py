"""The study's one worker pool (issue 22): reused across stages, safe when a worker dies, and
the CPU time of its workers counted."""

from __future__ import annotations

import multiprocessing
import os
import signal
import time

import pytest

from ecosumo.errors import EcosumoError
from ecosumo.study.pool import Task, WorkerPool, process_map, tree_cpu_s


def _pid(_item) -> int:
    time.sleep(0.05)  # long enough that both workers take items
    return os.getpid()


def _spin(seconds: float) -> float:
    """Burn CPU in a worker for ``seconds`` of its own CPU time."""
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        pass
    return time.process_time() - t0


def _die(_item) -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def _blas_threads(_item) -> list[tuple[str, int]]:
    """The BLAS libraries a worker has loaded once numpy and scipy's LAPACK are imported, with
    their thread counts (threadpoolctl asks each library itself)."""
    import numpy as np
    import scipy.linalg
    from threadpoolctl import threadpool_info

    scipy.linalg.cho_factor(np.eye(3))  # scipy's own OpenBLAS, loaded after the initializer ran
    return [(i["internal_api"], i["num_threads"]) for i in threadpool_info()
            if i["user_api"] == "blas"]


def _mark_prepared() -> None:
    """A ``prepare`` for the pool: leaves a mark in the worker that ran it."""
    os.environ["ECOSUMO_TEST_PREPARED_BY"] = str(os.getpid())


def _prepared(_item) -> bool:
    return os.environ.get("ECOSUMO_TEST_PREPARED_BY") == str(os.getpid())


def _meet(arg) -> int:
    """Leave this worker's mark in ``directory`` and wait until ``wanted`` workers have left
    theirs or ``deadline`` (CLOCK_MONOTONIC, one clock for every process of the machine) has
    passed: the tasks meet only if that many run at the same time, however slowly the machine
    starts its processes (a loaded CI host once took longer to start the second worker than
    the first took to run six 0.05 s tasks)."""
    directory, wanted, deadline = arg
    (directory / str(os.getpid())).touch()
    while len(os.listdir(directory)) < wanted and time.monotonic() < deadline:
        time.sleep(0.01)
    return os.getpid()


def _started_at(key) -> tuple:
    time.sleep(0.05)
    return key, time.monotonic()  # CLOCK_MONOTONIC: one clock for every process of the machine


def _children() -> set[int]:
    return {p.pid for p in multiprocessing.active_children()}


def test_one_pool_serves_every_stage_with_the_same_processes():
    with WorkerPool(2) as pool:
        first = set(process_map(_pid, range(8), 2, pool=pool))
        started = _children()
        second = set(process_map(_pid, range(8), 2, pool=pool, ordered=True))
        figure = pool.submit(_pid, None).result()
        assert _children() == started  # no process started (or ended) after the first stage
    assert os.getpid() not in first and len(started) == 2
    assert first | second | {figure} <= started


def test_a_started_pool_has_every_worker_prepared_before_its_first_task():
    """``start=True`` (``ecosumo run``: the workers import while the main process reads the
    scenario and imports the report): every worker exists at once, each ran ``prepare`` in its
    own process, and the tasks then run on those same processes."""
    before = _children()
    with WorkerPool(2, prepare=_mark_prepared, start=True) as pool:
        started = _children() - before  # before any task of the caller's was submitted
        assert len(started) == 2
        assert all(pool.map(_prepared, range(6)))
        assert set(pool.map(_pid, range(6))) <= started


@pytest.fixture
def forkable(monkeypatch):
    """``can_fork`` as in ``ecosumo run``'s process, whose only thread is the main one: this
    test process may hold idle threads of earlier tests (Dask's offload thread lives on), which
    ``can_fork`` would rightly count (the next test checks that it does)."""
    import sys

    if not sys.platform.startswith("linux"):
        pytest.skip("workers are forked on Linux only")
    monkeypatch.setattr("ecosumo.study.pool.can_fork", lambda: True)


def _sigterm_is_default(_item) -> bool:
    return signal.getsignal(signal.SIGTERM) == signal.SIG_DFL


def _forked_from(_item) -> tuple[int, str | None]:
    return os.getppid(), os.environ.get("ECOSUMO_TEST_PREPARED_BY")


def test_an_inheriting_pool_forks_its_workers_at_the_first_task_after_preparing_here(
        monkeypatch, forkable):
    """``inherit=True`` (the study's pool, issue 22): nothing starts before the first task;
    then ``prepare`` runs once, in this process, and the workers are forked copies that have
    what it did and what this process imported; each still runs one BLAS thread and ends on
    SIGTERM although this process has a handler of its own (the CLI's)."""
    monkeypatch.delenv("ECOSUMO_TEST_PREPARED_BY", raising=False)

    def handler(signum, frame):
        raise AssertionError("a worker ran the parent's SIGTERM handler")

    old = signal.signal(signal.SIGTERM, handler)
    try:
        before = _children()
        with WorkerPool(2, prepare=_mark_prepared, start=True, inherit=True) as pool:
            assert pool.forked is None and _children() == before and not pool.pids
            assert "ECOSUMO_TEST_PREPARED_BY" not in os.environ
            first = pool.submit(_pid, None).result()
            assert pool.forked
            assert os.environ["ECOSUMO_TEST_PREPARED_BY"] == str(os.getpid())  # ran here
            started = _children() - before
            assert len(started) == 2 and first in started and pool.pids == started
            assert set(pool.map(_forked_from, range(4))) == {(os.getpid(), str(os.getpid()))}
            assert all(pool.map(_sigterm_is_default, range(4)))
            libraries = pool.submit(_blas_threads, None).result()
            assert libraries and all(threads == 1 for _, threads in libraries), libraries
        deadline = time.monotonic() + 5.0
        while _children() & started and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _children() & started  # terminated: SIGTERM ended them
    finally:
        signal.signal(signal.SIGTERM, old)


def test_an_inheriting_pool_spawns_when_this_process_runs_other_threads(monkeypatch):
    """A fork copies the locks of the other threads but not the threads (a notebook's kernel
    has some): then the workers are spawned and each runs ``prepare`` itself."""
    import threading

    monkeypatch.delenv("ECOSUMO_TEST_PREPARED_BY", raising=False)
    stop = threading.Event()
    other = threading.Thread(target=stop.wait)
    other.start()
    try:
        with WorkerPool(2, prepare=_mark_prepared, start=True, inherit=True) as pool:
            assert pool.forked is False and len(pool.pids) == 2  # spawned, and started now
            assert "ECOSUMO_TEST_PREPARED_BY" not in os.environ  # not here
            assert all(pool.map(_prepared, range(4)))  # in each worker
    finally:
        stop.set()
        other.join()


def test_an_unstarted_pool_starts_its_workers_with_the_first_tasks():
    before = _children()
    with WorkerPool(2) as pool:
        assert _children() == before
        assert not any(pool.map(_prepared, range(2)))  # no prepare given: no mark


def test_an_inheriting_pool_that_never_had_a_task_closes_without_starting_workers(forkable):
    before = _children()
    with WorkerPool(2, start=True, inherit=True) as pool:
        pass
    assert pool.forked is None and _children() == before


def test_schedule_runs_the_lowest_priority_first_and_the_tasks_each_result_adds():
    """One worker: the waiting task of the lowest priority runs next, whenever it was added
    (the statistics: GPR fits before the short rests, each fit added when its head ends)."""
    def then(key, result):
        assert result[0] == key
        return [Task(0, "added by b", _started_at, "added by b")] if key == "b" else []

    with WorkerPool(1) as pool:
        done = pool.schedule([Task(p, k, _started_at, k) for p, k in ((3, "c"), (1, "a"),
                                                                      (2, "b"))], then)
    assert sorted(done, key=lambda k: done[k][1]) == ["a", "b", "added by b", "c"]


def test_schedule_keeps_every_worker_busy_and_says_when_one_died(tmp_path):
    with WorkerPool(2) as pool:
        deadline = time.monotonic() + 60.0  # one for all six tasks: a failure costs <= 60 s
        done = pool.schedule([Task(0, i, _meet, (tmp_path, 2, deadline)) for i in range(6)],
                             lambda k, r: [])
        assert len(set(done.values())) == 2  # the first two ran side by side
        assert time.monotonic() < deadline  # and met (one task at a time waits it out)
    with pytest.raises(EcosumoError, match="a worker process died during a statistic"):
        with WorkerPool(2) as pool:
            pool.schedule([Task(0, i, _die, i) for i in range(2)], lambda k, r: [],
                          what="statistic")


def test_a_worker_runs_one_blas_thread():
    """The pool runs one worker per core, so each worker's BLAS runs one thread (issue 22: the
    default thread per core spun against the other workers): numpy's library, loaded before the
    initializer, and scipy's, loaded after it."""
    with WorkerPool(2) as pool:
        libraries = pool.submit(_blas_threads, None).result()
    assert libraries, "no BLAS library found in the worker"
    assert all(threads == 1 for _, threads in libraries), libraries


def test_close_terminates_the_workers_at_once_and_leaves_no_thread_behind():
    """On an error (``ok=False``) a worker in the middle of a long task is terminated, not
    left to finish it; after a normal close no worker process and no pool thread is left (the
    next pool may fork; the program may exit without joining anything). The pool used to read
    the executor's processes after ``shutdown()``, which drops them: nothing was terminated."""
    import threading

    pool = WorkerPool(2)
    pids = set(pool.map(_pid, range(4)))
    pool.submit(_spin, 30.0)  # 30 s of CPU
    time.sleep(0.5)  # under way
    t0 = time.monotonic()
    pool.close(ok=False)
    while _children() & pids and time.monotonic() - t0 < 10.0:
        time.sleep(0.05)
    assert not _children() & pids, "a worker went on with its task after close(ok=False)"
    before = {t.ident for t in threading.enumerate()}  # an earlier test's may live on (Dask's)
    with WorkerPool(2) as pool:
        pids = set(pool.map(_pid, range(4)))
    assert not _children() & pids
    assert {t.ident for t in threading.enumerate()} <= before, threading.enumerate()


def test_a_worker_that_dies_is_an_error_not_a_hang():
    with pytest.raises(EcosumoError, match="a worker process died during a statistic"):
        with WorkerPool(2) as pool:
            list(pool.map(_die, range(2), what="statistic"))


def test_cpu_of_living_and_ended_workers_is_counted():
    before = tree_cpu_s()
    with WorkerPool(1) as pool:
        spent = pool.submit(_spin, 0.3).result()
        living = tree_cpu_s() - before  # the worker still runs: read from /proc
    ended = tree_cpu_s() - before  # the worker has ended: from getrusage
    # The worker's own clock says it spent `spent`; /proc counts in clock ticks (10 ms) and
    # this process spends a little too, so at least spent minus two ticks.
    assert living >= spent - 0.02
    assert ended >= spent - 0.02
