"""Worker processes that cannot hang the run: :func:`process_map`.

``multiprocessing.Pool`` waits forever for the result of a worker that died mid-task (the
kernel's OOM killer, ``kill -9``): the run hangs with its manifest saying "running".
``concurrent.futures.ProcessPoolExecutor`` notices and raises ``BrokenProcessPool``, which this
turns into an :class:`~ecosumo.errors.EcosumoError` saying what probably happened. Workers ignore
Ctrl-C (the parent stops them and records the interruption); on any error or interruption the
workers are terminated at once instead of finishing their tasks; workers die with the parent
(:func:`worker_init`), and an interrupted program cannot hang on its way out
(:func:`end_now`).
"""

from __future__ import annotations

import heapq
import itertools
import multiprocessing
import os
import resource
import signal
import sys
import threading
import time
from collections.abc import Callable, Hashable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import NamedTuple

from ecosumo.errors import EcosumoError
from ecosumo.study.integrity import ignore_sigint

def worker_init(parent_pid: int, prepare: Callable[[], object] | None = None) -> None:
    """Pool initializer: leave Ctrl-C to the parent (``integrity.ignore_sigint``), die with
    the parent (QA F-FLT-3: after ``kill -9`` of ``ecosumo`` its workers went on simulating,
    then hung or printed BrokenPipeError tracebacks), then ``prepare()`` when given (what the
    pool's tasks will need, imported before the first task arrives: :class:`WorkerPool`).

    SIGTERM ends the worker (a forked one inherited the parent's handler, which would turn it
    into the parent's interruption). On Linux the kernel sends SIGKILL when the thread that
    started the worker ends
    (``prctl(PR_SET_PDEATHSIG)``; process_map's pools are started by the thread that iterates
    them); elsewhere a daemon thread checks the parent every second. A parent that died before
    this ran is noticed at once.
    """
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # a forked worker has the parent's handler
    ignore_sigint()
    one_blas_thread()
    _die_with(parent_pid)
    if prepare is not None:
        prepare()


def _die_with(parent_pid: int) -> None:
    """This process ends when the parent does (:func:`worker_init`)."""
    if sys.platform.startswith("linux"):
        import ctypes  # Linux only: where prctl exists

        try:
            libc = ctypes.CDLL(None, use_errno=True)
            armed = libc.prctl(1, int(signal.SIGKILL), 0, 0, 0) == 0  # 1: PR_SET_PDEATHSIG
        except (OSError, AttributeError):  # no libc symbol (an unusual libc)
            armed = False
        if armed:
            if os.getppid() != parent_pid:
                os._exit(0)
            return

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(1.0)
        os._exit(0)

    threading.Thread(target=watch, daemon=True, name="ecosumo-parent-watch").start()


#: What OpenBLAS, MKL and OpenMP read when they are loaded: one thread each in a worker.
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS")


def one_blas_thread() -> None:
    """One BLAS thread in a worker process: the pool already runs one worker per core.

    With the default (one thread per core) every worker's numpy and scipy each start an OpenBLAS
    thread per core, which spin after each call while the other workers hold the cores. On
    paper.toml's fast study without its report, three alternating pairs on 2 cores: 34.8, 40.6,
    35.4 CPU-s against 37.9, 40.0, 41.7 (wall 19.3, 22.0, 19.9 s against 20.7, 21.8, 22.6), the
    same tables byte for byte (issue 22). The variables cover libraries loaded later (scipy's
    own OpenBLAS), threadpoolctl the ones already loaded.
    """
    for name in BLAS_THREAD_VARIABLES:
        os.environ[name] = "1"
    from threadpoolctl import threadpool_limits  # loaded here only: a worker's first task

    threadpool_limits(limits=1)


def tree_cpu_s() -> float:
    """CPU seconds (user + system) of this process and its worker processes so far: the living
    workers from ``/proc`` (Linux; elsewhere they count once they end), the ended ones from
    ``getrusage``. What the manifest's ``cpu_s`` records per stage (issue 22: on a shared
    machine a stage's wall time says little, its CPU time more)."""
    me = resource.getrusage(resource.RUSAGE_SELF)
    ended = resource.getrusage(resource.RUSAGE_CHILDREN)
    total = me.ru_utime + me.ru_stime + ended.ru_utime + ended.ru_stime
    tick = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
    for proc in multiprocessing.active_children():
        try:
            fields = Path(f"/proc/{proc.pid}/stat").read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):  # not Linux, or just ended (then in RUSAGE_CHILDREN)
            continue
        total += (int(fields[11]) + int(fields[12])) / tick  # utime, stime (fields 14, 15)
    return total


def can_fork() -> bool:
    """Whether :class:`WorkerPool` may fork its workers (``inherit``): on Linux (macOS's system
    libraries are not fork-safe; Windows has no fork), from a process whose only Python thread
    is this one (a fork copies the other threads' locks but not the threads: a lock held at
    that moment would stay held in the worker; a notebook's kernel, for one, has threads)."""
    return (sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()
            and threading.active_count() == 1)


def _ready() -> None:
    """The task that starts a worker (``WorkerPool(start=True)``): nothing to do."""


def end_now(code: int) -> None:
    """End the process at once with exit status ``code``: kill the children left, flush stdout
    and stderr, ``os._exit``.

    For the interrupt path, once the status is recorded and the message printed. The
    interpreter's own shutdown would now join each pool's manager thread and wake it through
    its pipe: in Python 3.11 that can wait forever for a queue feeder thread stuck writing to a
    pipe whose readers died (seen once after a SIGTERM to the whole process group under heavy
    load: the process asleep in a futex for minutes), or print an "Exception ignored ...
    Bad file descriptor" traceback when the pipe is already closed (seen in CI). Nothing is left
    to write at this point (every output is atomic and the manifest is recorded), so the
    process does not go through that shutdown.
    """
    for proc in multiprocessing.active_children():
        proc.kill()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # closed, or a broken pipe
            pass
    os._exit(code)


def _died(what: str) -> EcosumoError:
    return EcosumoError(f"a worker process died during a {what} (killed, or out of memory: try "
                        "a smaller study.batch_size or fewer --workers); finished work is kept: "
                        "continue with --resume")


#: Longest wait [s] for a closed pool's manager thread (it ends within milliseconds once the
#: workers are terminated; a thread stuck on a pipe whose readers died is left behind).
JOIN_S = 5.0


class Task(NamedTuple):
    """A task of :meth:`WorkerPool.schedule`: ``fn(arg)``, its result stored under ``key``."""

    priority: float
    key: Hashable
    fn: Callable
    arg: object


class WorkerPool:
    """Worker processes kept for a whole study (issue 22): one pool, started once, runs the
    batches, the Sobol' design, the statistics and the report's figures, instead of a pool per
    stage (each paid ~1-2.6 s of process start and imports; the workers keep what they
    imported). ``map`` is :func:`process_map` on these workers; ``submit`` is the executor's
    (the report's figures). As a context manager: on an error, Ctrl-C or SIGTERM the workers
    are terminated at once; on a normal exit they finish their tasks and are stopped
    (:meth:`close`).

    ``prepare``, a picklable function of no arguments, runs once in each worker as it starts
    (the study's: :func:`ecosumo.study.orchestrator.prepare_worker`); ``start`` starts every
    worker at once instead of at the first tasks, so that process start and ``prepare`` run
    while the caller still reads its inputs (issue 22: ``ecosumo run`` imports the report
    meanwhile).

    ``inherit``: on Linux the workers are forked from this process at the first task, once it
    has run ``prepare`` itself, so they start with everything it imported by then instead of
    importing it each (issue 22: the study's modules, numba's setup, the Sobol' design's SALib
    and scipy.stats: ~2 CPU-s per worker, paid twice on 2 workers and once in a 1-worker study).
    A fork is instant, so ``start`` waits for that first task. Where :func:`can_fork` says no
    (at that moment), or without ``inherit``, the workers are spawned (a fresh interpreter
    each) and run ``prepare`` themselves.
    """

    def __init__(self, workers: int, *, prepare: Callable[[], object] | None = None,
                 start: bool = False, inherit: bool = False) -> None:
        self.workers = max(1, int(workers))
        self._futures: list[Future] = []  # submitted and not seen done (close waits for them)
        self._prepare = prepare
        #: True once the workers are forked, False once spawned, None until the first task
        #: decides (``inherit`` on a system that can fork).
        self.forked: bool | None = None
        self._executor: ProcessPoolExecutor | None = None
        if not (inherit and can_fork()):
            self._start("spawn")
            if start:  # every worker now (the executor starts one per task submitted to it,
                for _ in range(self.workers):  # until it has them all): their start and
                    self.submit(_ready)  # ``prepare`` run beside what the caller does next

    def _start(self, method: str) -> None:
        prepare = self._prepare
        if method == "fork" and prepare is not None:
            prepare()  # here, once: the workers are copies of this process
            prepare = None
        self.forked = method == "fork"
        self._executor = ProcessPoolExecutor(self.workers,
                                             mp_context=multiprocessing.get_context(method),
                                             initializer=worker_init,
                                             initargs=(os.getpid(), prepare))
        # (no max_tasks_per_child: in Python 3.11 a worker killed while the executor replaces
        # another one is never noticed, and the run hangs - the very thing this module prevents)

    def submit(self, fn: Callable, *args) -> Future:
        if self._executor is None:  # an inheriting pool's first task: fork now if still sound
            self._start("fork" if can_fork() else "spawn")
        future = self._executor.submit(fn, *args)
        self._futures = [f for f in self._futures if not f.done()] + [future]
        return future

    def _processes(self) -> dict:
        """pid -> process of the workers: the executor's private map, the only handle (None
        once it is shut down, and before an inheriting pool's first task: then empty)."""
        return getattr(self._executor, "_processes", None) or {}

    @property
    def pids(self) -> set[int]:
        """The worker processes' ids (none before an inheriting pool's first task)."""
        return set(self._processes())

    def map(self, fn: Callable, items: Iterable, *, ordered: bool = False,
            what: str = "task") -> Iterator:
        """``fn(item)`` for every item, yielding the results as they finish (``ordered``: in
        the order of ``items``); a worker that died is an :class:`EcosumoError`."""
        try:
            futures = [self.submit(fn, item) for item in items]
            if ordered:
                for future in futures:
                    yield future.result()
            else:
                pending = set(futures)
                while pending:
                    done, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for future in done:
                        yield future.result()
        except BrokenProcessPool:
            raise _died(what) from None

    def schedule(self, tasks: Iterable[Task], then: Callable[[Hashable, object], Iterable[Task]],
                 *, what: str = "task") -> dict:
        """Run ``tasks`` and those that ``then(key, result)`` adds as each one ends; the
        results by key.

        At most one task per worker runs at a time, and a worker that ends one gets the waiting
        task of the lowest ``priority`` (then the earliest added): the caller decides the order
        (long tasks first, short ones to fill the end), which a queue of every task at once
        would not keep. A worker that died is an :class:`EcosumoError`.
        """
        waiting: list = []
        added = itertools.count()

        def add(batch: Iterable[Task]) -> None:
            for task in batch:
                heapq.heappush(waiting, (task.priority, next(added), task))

        add(tasks)
        running: dict[Future, Hashable] = {}
        results = {}
        try:
            while waiting or running:
                while waiting and len(running) < self.workers:
                    task = heapq.heappop(waiting)[2]
                    running[self.submit(task.fn, task.arg)] = task.key
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in done:
                    key = running.pop(future)
                    results[key] = future.result()
                    add(then(key, results[key]))
        except BrokenProcessPool:
            raise _died(what) from None
        return results

    def close(self, *, ok: bool) -> None:
        """End the workers: after their tasks when ``ok``, else at once.

        Once their tasks have ended the workers are terminated rather than asked to exit: an
        exit runs a spawned worker's interpreter shutdown, 0.45 s with the statistics and figure
        modules imported, in the last, serial, moment of every study (issue 22); they hold
        nothing to write by then (every output is written, atomically, inside its task). Then
        the executor's manager thread is joined (for at most :data:`JOIN_S`), so that no thread
        of the pool outlives it: the next pool may fork, and the program's quick exit
        (``cli._end_program``) does not race it. Not after an error or an interruption: there
        the manager may wait on a pipe whose readers were just terminated (Python 3.11), and
        the program is ending anyway (``end_now``; the quick exit needs no other thread left).
        """
        if self._executor is None:  # never given a task: no worker started
            return
        if ok:
            wait(self._futures)  # the caller's tasks it did not wait for itself
        # taken first: ``shutdown`` drops both (an earlier version read the processes after
        # it, found none, and so never terminated a worker: each was left to exit on the
        # manager thread's sentinel, after the caller's own exit had begun)
        procs = list(self._processes().values())
        manager = getattr(self._executor, "_executor_manager_thread", None)  # private too
        self._executor.shutdown(wait=False, cancel_futures=True)
        for proc in procs:
            proc.terminate()
        if manager is not None and ok:  # (after an error the program is ending: no wait)
            manager.join(timeout=JOIN_S)

    def __enter__(self) -> "WorkerPool":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close(ok=exc_type is None)


def process_map(fn: Callable, items: Iterable, workers: int, *, ordered: bool = False,
                what: str = "task", pool: WorkerPool | None = None) -> Iterator:
    """``fn(item)`` for every item in ``workers`` spawned processes (or the study's ``pool``),
    yielding the results as they finish (``ordered``: in the order of ``items``).

    Raises
    ------
    EcosumoError
        A worker process died without an answer (killed, out of memory).
    """
    items = list(items)
    if pool is not None:
        yield from pool.map(fn, items, ordered=ordered, what=what)
        return
    with WorkerPool(min(workers, len(items) or 1)) as own:
        yield from own.map(fn, items, ordered=ordered, what=what)
