"""Time the SUMO engine and the fast engine on the same drivers and trace; print a table.

    /work/venv/bin/python benchmarks/bench_engines.py [--sizes 100 1000 10000] [--sumo-max 1000]
        [--trace data/cycles/udds.csv] [--step 0.1] [--kernel-breakdown 1000]

Drivers are drawn uniformly from the paper's Table 1 ranges (a 0.2-2 m/s^2, b 1-3 m/s^2,
T 0.8-2 s, s0 1-3 m) with a fixed seed. Reported: wall time of one ``simulate`` call (network
building and the fast kernel's compilation excluded, both reported separately), and ns per
driver-step = wall / (N * steps); the fast engine's time is the best of ``--repeat`` calls,
SUMO's a single call. ``fast/reduce`` is :func:`ecosumo.engines.fast.simulate_reduce`
without a reducer (no [N, K] arrays); ``fast`` is :func:`ecosumo.engines.fast.simulate`, run only
while its four [N, K] arrays stay below ``--max-array-gb``. SUMO runs are skipped above
``--sumo-max`` drivers (10,000 pairs would take several minutes at 0.1 s here). Below the
table: issue 22's per-driver-step ratio against its target of 250x, and with
``--kernel-breakdown N`` the fast engine's parts at N drivers in CPU time (the IDM step alone,
its output written into chunks of two sizes, and simulate_reduce with both), then the hot
loop's operations and bytes per driver-step, the floor they set on this machine (each kind of
operation timed here in a vectorised loop) and how far the streamed engine is above it.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

from ecosumo.engines import fast, sumo
from ecosumo.engines.base import LEADER_DEPART_POS_M, EngineConfig
from ecosumo.drivers import Drivers
from ecosumo.engines.network import build_corridor_network
from ecosumo.traces.trace import Trace

ROOT = Path(__file__).resolve().parent.parent


def load_cycle(path: Path, step_s: float) -> Trace:
    t, v = np.loadtxt(path, delimiter=",", skiprows=1, unpack=True)
    n = int(round(t[-1] / step_s))
    grid = np.arange(n + 1) * step_s
    return Trace(path.stem, grid, np.interp(grid, t, v), source=str(path))


def table1_drivers(n: int, seed: int = 0) -> Drivers:
    rng = np.random.default_rng(seed)
    return Drivers(rng.uniform(0.2, 2.0, n), rng.uniform(1.0, 3.0, n), rng.uniform(0.8, 2.0, n),
                   rng.uniform(1.0, 3.0, n), np.arange(n))


def best_of(repeat: int, fn, *args, clock=time.perf_counter):
    """Result and shortest time [s] of ``repeat`` calls by ``clock`` (wall by default; the
    first call also pays the first touch of fresh memory, which is slow in this VM: ~20 ns per
    8-byte value)."""
    best = np.inf
    for _ in range(repeat):
        t0 = clock()
        out = fn(*args)
        best = min(best, clock() - t0)
    return out, best


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000])
    p.add_argument("--sumo-max", type=int, default=1000, help="largest N run with SUMO")
    p.add_argument("--trace", type=Path, default=ROOT / "data" / "cycles" / "udds.csv")
    p.add_argument("--step", type=float, default=0.1)
    p.add_argument("--max-array-gb", type=float, default=2.0)
    p.add_argument("--repeat", type=int, default=2, help="fast engine: best of this many calls")
    p.add_argument("--kernel-breakdown", type=int, default=0, metavar="N",
                   help="also time the fast engine's parts at N drivers in CPU time (issue 22)")
    args = p.parse_args()

    config = EngineConfig(step_s=args.step)
    trace = load_cycle(args.trace, args.step)
    t0 = time.perf_counter()
    fast.simulate(trace, table1_drivers(2), config)
    compile_s = time.perf_counter() - t0
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-nets-") as net_dir:
        for n in args.sizes:
            drivers = table1_drivers(n)
            steps = None
            res = {}
            summary, res["fast/reduce"] = best_of(args.repeat, fast.simulate_reduce, trace,
                                                  drivers, config)
            steps = summary.n_steps - 1
            _, res["fast/reduce cpu"] = best_of(args.repeat, fast.simulate_reduce, trace,
                                                drivers, config, clock=time.process_time)
            if 4 * n * summary.n_steps * 8 / 1e9 <= args.max_array_gb:
                _, res["fast"] = best_of(args.repeat, fast.simulate, trace, drivers, config)
            if n <= args.sumo_max:
                t0 = time.perf_counter()
                network = build_corridor_network(trace, n, start_offset_m=LEADER_DEPART_POS_M,
                                                 net_dir=net_dir)
                net_s = time.perf_counter() - t0
                t0, c0 = time.perf_counter(), time.process_time()
                sumo.simulate(trace, drivers, config, network=network)  # libsumo: in-process
                res["sumo"] = time.perf_counter() - t0
                res["sumo cpu"] = time.process_time() - c0
                res["net"] = net_s
            rows.append((n, steps, res))

    print(f"trace {trace.name}, step {args.step:g} s; fast kernel first call (compile or cache "
          f"load) {compile_s:.2f} s")
    head = (f"{'N':>6} {'steps':>6} | {'sumo s':>8} {'ns/drv-step':>11} | {'fast s':>7} "
            f"{'ns/drv-step':>11} | {'reduce s':>8} {'ns/drv-step':>11} | {'sumo/fast':>9}")
    print(head)
    print("-" * len(head))
    for n, steps, res in rows:
        ds = n * steps

        def cell(key, w):
            if key not in res:
                return f"{'skipped':>{w}} {'-':>11}"
            return f"{res[key]:>{w}.2f} {res[key] / ds * 1e9:>11.1f}"

        ratio = f"{res['sumo'] / res['fast/reduce']:>9.0f}" if "sumo" in res else f"{'-':>9}"
        print(f"{n:>6} {steps:>6} | {cell('sumo', 8)} | {cell('fast', 7)} | "
              f"{cell('fast/reduce', 8)} | {ratio}")
    print("sumo/fast: SUMO wall time over fast/reduce wall time in this run; network building "
          "(netconvert) excluded: " + ", ".join(f"N={n}: {r['net']:.1f} s" for n, _, r in rows
                                                if "net" in r))
    print(f"load average (1 min) at the end: {os.getloadavg()[0]:.1f}")
    for n, steps, res in rows:
        if "sumo" in res:
            ratio = res["sumo"] / res["fast/reduce"]
            print(f"issue 22: SUMO / fast streamed per driver-step at N={n}: {ratio:.0f}x "
                  f"(target >= 250x: {'met' if ratio >= 250 else 'NOT met'}; 250x would be "
                  f"{res['sumo'] / (n * steps) * 1e9 / 250:.1f} ns per driver-step)")
            cpu = res["sumo cpu"] / res["fast/reduce cpu"]
            per = 1e9 / (n * steps)
            print(f"  in CPU time (what a loaded machine does not inflate): SUMO "
                  f"{res['sumo cpu'] * per:.0f} ns, fast streamed {res['fast/reduce cpu'] * per:.1f}"
                  f" ns per driver-step: {cpu:.0f}x ({'met' if cpu >= 250 else 'NOT met'})")
    if args.kernel_breakdown:
        kernel_breakdown(trace, config, args.kernel_breakdown, args.repeat)


def kernel_breakdown(trace: Trace, config: EngineConfig, n: int, repeat: int) -> None:
    """CPU time per driver-step of the fast engine's parts at N drivers (best of ``repeat``):
    the IDM step alone (``_idm_kernel.advance`` writing nothing), the same writing speed and
    position into the default chunks and into 16-row chunks, and ``simulate_reduce`` (advance +
    ``derive_chunk``) with both chunk sizes. CPU time, not wall time: on a shared machine the
    wall time also counts the time other jobs hold the core."""
    drivers = table1_drivers(n)
    setup = fast._setup(trace, drivers, config)
    k_rows = setup.schedule.size
    default_rows = max(1, fast.CHUNK_VALUES // n)

    def cpu_ns(fn) -> float:
        best = np.inf
        for _ in range(repeat):
            t0 = time.process_time()
            fn()
            best = min(best, time.process_time() - t0)
        return best / (n * (k_rows - 1)) * 1e9

    def advance_into(rows: int):
        def go():
            v, x = np.zeros(n), setup.depart_pos_lane.copy()
            colliding, collisions = np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.int64)
            buf_v, buf_x = np.empty((n, rows)), np.empty((n, rows))
            for start in range(1, k_rows, rows or k_rows):
                stop = min(start + (rows or k_rows), k_rows)
                fast.kernel.advance(*setup.args, setup.leader_speed, setup.leader_back_lane,
                                    start, stop, v, x, colliding, collisions, buf_v, buf_x,
                                    0.0, 0, *fast._NO_DERIVE)
        return go

    print(f"fast engine by part, N={n}, CPU ns per driver-step (best of {repeat}):")
    print(f"  IDM step alone (advance, nothing written)      {cpu_ns(advance_into(0)):6.2f}")
    print(f"  advance writing into {default_rows:4d}-row chunks (default) "
          f"{cpu_ns(advance_into(default_rows)):6.2f}")
    print(f"  advance writing into   16-row chunks           {cpu_ns(advance_into(16)):6.2f}")
    streamed = cpu_ns(lambda: fast.simulate_reduce(trace, drivers, config))
    print(f"  simulate_reduce (no reducer), default chunks   {streamed:6.2f}")
    print(f"  simulate_reduce (no reducer), 16-row chunks    "
          f"{cpu_ns(lambda: fast.simulate_reduce(trace, drivers, config, chunk_steps=16)):6.2f}")
    if setup.iters == 1:  # one IDM sub-step: the loop counted in HOT_LOOP_OPS
        arithmetic_floor(streamed)


#: Operations of one driver-step in the streamed engine's hot loop (``_idm_kernel.advance`` at
#: one sub-step with derive), counted from the source: IEEE divisions (``v (v - vL) / 2sqrt(ab)``,
#: ``v / vDes`` for the pow, ``s^2 / g^2``, finalizeSpeed's ``(vMax - v) / dt * dt``); other
#: floating-point arithmetic (add, subtract, multiply, FMA: 11 of them the certified pow's
#: error-free products); min/max/selects; compares, bit operations and the counters' updates.
HOT_LOOP_OPS = {"divide": 4, "add/mul/fma": 43, "min/max/select": 18, "compare/logic": 46}
#: Bytes per driver-step that loop moves: 15 doubles loaded (8 constants, 7 state), 7 stored,
#: all in L1 (a block's state stays there through a chunk); main memory sees the [N] arrays
#: once per chunk (~22 values per driver per 262 steps at N = 1000: under 1 byte).
HOT_LOOP_BYTES = {"L1 load": 120, "L1 store": 56}


@njit(cache=True, error_model="numpy")
def _lane_ops(x, y, rounds):
    """8 independent multiply-adds' worth of vectorisable arithmetic per element, no FMA
    contraction (numba's default): the throughput of plain floating-point operations."""
    for _ in range(rounds):
        for i in range(x.size):
            t = x[i]
            y[i] = (((t * 1.0000001 + 0.5) * 0.9999999 + 0.25) * 1.0000002 + 0.125) * 0.9999998
    return y


@njit(cache=True, error_model="numpy")
def _lane_divs(x, y, rounds):
    """One vectorisable IEEE division per element."""
    for _ in range(rounds):
        for i in range(x.size):
            y[i] = 1.5 / x[i]
    return y


def arithmetic_floor(kernel_ns: float) -> None:
    """Print the hot loop's operation and byte counts, each op class's cost measured here
    (L1-resident loops the compiler vectorises like the kernel's, CPU time), the floor they
    set and how far the kernel's ``kernel_ns`` is above it."""
    x, y = np.linspace(1.0, 2.0, 2048), np.empty(2048)
    rounds = 20000

    def ns_per_lane(fn, ops):
        fn(x, y, 1)
        best = np.inf
        for _ in range(3):
            t0 = time.process_time()
            fn(x, y, rounds)
            best = min(best, time.process_time() - t0)
        return best / (rounds * x.size * ops) * 1e9

    op_ns = ns_per_lane(_lane_ops, 8)
    div_ns = ns_per_lane(_lane_divs, 1)
    other = sum(v for k, v in HOT_LOOP_OPS.items() if k != "divide")
    div_floor = HOT_LOOP_OPS["divide"] * div_ns
    op_floor = other * op_ns
    floor = max(div_floor, op_floor)  # the divider is a unit of its own: they overlap
    print("hot loop per driver-step (counted from the source): "
          + ", ".join(f"{v} {k}" for k, v in HOT_LOOP_OPS.items())
          + "; bytes " + ", ".join(f"{v} {k}" for k, v in HOT_LOOP_BYTES.items())
          + " (main memory < 1)")
    print(f"  measured here: {op_ns:.3f} ns per vectorised add/mul, {div_ns:.3f} ns per "
          f"vectorised division -> floor {floor:.2f} ns (divisions {div_floor:.2f}, the other "
          f"{other} ops {op_floor:.2f}); the kernel's {kernel_ns:.2f} ns is "
          f"{kernel_ns / floor:.1f}x the floor")


if __name__ == "__main__":
    main()
