"""Wall time of whole studies and peak memory of the 100k-driver streaming study.

Run by hand (not in CI):  .venv/bin/python benchmarks/bench_study.py [--skip-sumo] [--skip-100k]
    [--skip-cold] [--skip-one-worker] [--skip-ev] [--skip-engines] [--skip-personal]
    [--no-emissions-row] [--repeat N]

Each study runs as its own `ecosumo run` process (workers = 2, one per core), end to end: batches,
statistics and the HTML report (the 100k study without a report). The table gives its wall time,
the phases from its manifest, and the peak resident memory of the process tree (main process and
workers together, sampled from /proc every 0.25 s). "cold numba cache" points NUMBA_CACHE_DIR at an
empty directory, as on a fresh install: every kernel is compiled during that run.

Below the table, issue 22's ratios beside their targets, from the runs of this one invocation:
wall / simulate of the fast paper.toml study, SUMO engine over fast engine end to end, the
fast study on 1 worker over 2, SUMO / fast per driver-step at 1,000 drivers
(``bench_engines.py --sizes 1000``, run after the studies; ``--skip-engines``) and the personal
answer's wall time (``bench_commute.py``'s timing; ``--skip-personal``), each with the
breakdown of the stages (simulate = the study's
batches; the Sobol' design, collect, statistics and report are the other stages; "other" is
the rest of the wall time: process start, trace checks, writing the manifest).

``--repeat N`` runs every study N times, in rounds (each round runs each study once, in the same
order), and gives each ratio per round: its median, its range and in how many of the N rounds
the target held (the machine's noise is several seconds, as large as some of the effects);
the table shows every run.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ECOSUMO = [sys.executable, "-m", "ecosumo.cli"]


def _tree_rss_kb(root: int) -> int:
    """Resident memory of a process and all its descendants [kB], from /proc."""
    children: dict[int, list[int]] = {}
    rss: dict[int, int] = {}
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            status = (d / "status").read_text()
        except OSError:
            continue
        fields = dict(line.split(":", 1) for line in status.splitlines() if ":" in line)
        pid, ppid = int(d.name), int(fields["PPid"])
        children.setdefault(ppid, []).append(pid)
        rss[pid] = int(fields.get("VmRSS", "0 kB").split()[0])
    total, todo = 0, [root]
    while todo:
        pid = todo.pop()
        total += rss.get(pid, 0)
        todo += children.get(pid, [])
    return total


def run(scenario: Path, out: Path, *extra: str, env: dict | None = None,
        workers: int = 2) -> dict:
    """One study as its own process: wall time, CPU time of the process tree, load average
    before and after, peak memory, and the manifest's stage times (``timings_s``, ``cpu_s``)."""
    load0 = os.getloadavg()[0]
    cpu0 = _children_cpu_s()
    t0 = time.perf_counter()
    proc = subprocess.Popen(ECOSUMO + ["run", str(scenario), "--out", str(out), "--quiet",
                                       "--workers", str(workers), *extra],
                            stdout=subprocess.DEVNULL, env=env)
    peak_kb = 0
    while proc.poll() is None:
        peak_kb = max(peak_kb, _tree_rss_kb(proc.pid))
        time.sleep(0.25)
    if proc.returncode:
        raise SystemExit(f"{scenario} failed with exit code {proc.returncode}")
    wall = time.perf_counter() - t0
    manifest = json.loads((out / "manifest.json").read_text())
    return {"wall_s": wall, "cpu_total_s": _children_cpu_s() - cpu0, "peak_mb": peak_kb / 1024,
            "load": (load0, os.getloadavg()[0]), **manifest["timings_s"],
            "cpu_s": manifest.get("cpu_s", {})}


def _children_cpu_s() -> float:
    """User + system CPU seconds of every ended child process of this one (and theirs):
    the ``ecosumo run`` process and all its workers once it has been waited for."""
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


STAGES = ("simulation", "sobol_design", "collect", "analysis", "report")


def breakdown(r: dict) -> str:
    """``wall 36.8 s = simulation 4.9 + sobol_design 2.1 + ... + other 1.2; CPU 51.0 s = ...``
    (the CPU of each stage from the manifest's ``cpu_s``; "other": process start, imports,
    trace checks), with the load average before and after the run."""
    parts = [(k, r[k]) for k in STAGES if k in r]
    other = r["wall_s"] - sum(v for _, v in parts)
    text = (f"wall {r['wall_s']:.1f} s = " + " + ".join(f"{k} {v:.1f}" for k, v in parts)
            + f" + other {other:.1f}")
    cpu = r.get("cpu_s") or {}
    if "cpu_total_s" in r:
        cparts = [(k, cpu[k]) for k in STAGES if k in cpu]
        text += (f"; CPU {r['cpu_total_s']:.1f} s = " + " + ".join(
            f"{k} {v:.1f}" for k, v in cparts)
            + f" + other {r['cpu_total_s'] - sum(v for _, v in cparts):.1f}")
    if "load" in r:
        text += f"; load {r['load'][0]:.1f} -> {r['load'][1]:.1f}"
    return text


def ratio_values(rows: dict) -> dict[str, float]:
    """The wall-clock ratios of issue 22's study targets in one round of runs (those measured)."""
    out = {}
    fast = rows.get("paper.toml, engine fast")
    sumo = rows.get("paper.toml, engine sumo")
    one = rows.get("paper.toml, engine fast, 1 worker")
    if fast:
        out["fast paper.toml, wall / simulate (target <= 3)"] = fast["wall_s"] / fast["simulation"]
    if sumo and fast:
        out["paper.toml SUMO / fast, end to end (target >= 5)"] = sumo["wall_s"] / fast["wall_s"]
    if one and fast:
        out["fast paper.toml, 1 worker / 2 workers (target >= 1.7)"] = (one["wall_s"]
                                                                        / fast["wall_s"])
    return out


def _met(name: str, value: float) -> bool:
    target = float(re.search(r"target [<>]= ([\d.]+)", name).group(1))
    return value <= target if "<=" in name else value >= target


def repeated_ratios(rounds: list[dict]) -> list[str]:
    """Each ratio over the rounds: median, range, and in how many rounds its target held."""
    import statistics

    per = {}
    for rows in rounds:
        for name, value in ratio_values(rows).items():
            per.setdefault(name, []).append(value)
    out = [f"issue 22 study targets over {len(rounds)} rounds (each ratio from the runs of one "
           "round):"]
    for name, values in per.items():
        held = sum(_met(name, v) for v in values)
        out.append(f"  {name}: median {statistics.median(values):.2f}, "
                   f"{min(values):.2f}-{max(values):.2f}; target held in {held} of "
                   f"{len(values)} rounds ({', '.join(f'{v:.2f}' for v in values)})")
    return out


def issue22_ratios(rows: dict) -> list[str]:
    """Issue 22's targets, each with the measured ratio (or why it is not measured here)."""
    out = ["issue 22 targets (ratios of runs of this invocation):"]
    fast = rows.get("paper.toml, engine fast")
    if fast:
        ratio = fast["wall_s"] / fast["simulation"]
        out.append(f"  fast paper.toml, wall / simulate: {ratio:5.2f} (target <= 3)   "
                   f"{'met' if ratio <= 3 else 'NOT met'}; {breakdown(fast)}")
        cpu = fast.get("cpu_s") or {}
        if cpu.get("simulation"):
            ratio = fast["cpu_total_s"] / cpu["simulation"]
            out.append(f"  fast paper.toml, CPU / CPU of simulate (with the design beside it): "
                       f"{ratio:5.2f} (the same target, in CPU time: <= 3)   "
                       f"{'met' if ratio <= 3 else 'NOT met'}")
    sumo = rows.get("paper.toml, engine sumo")
    if sumo and fast:
        ratio = sumo["wall_s"] / fast["wall_s"]
        out.append(f"  paper.toml SUMO / fast, end to end: {ratio:5.2f} (target >= 5)   "
                   f"{'met' if ratio >= 5 else 'NOT met'}; SUMO {breakdown(sumo)}")
        ratio = sumo["cpu_total_s"] / fast["cpu_total_s"]
        out.append(f"  paper.toml SUMO / fast, CPU end to end: {ratio:5.2f} (target >= 5)   "
                   f"{'met' if ratio >= 5 else 'NOT met'}")
    else:
        out.append("  paper.toml SUMO / fast, end to end: not measured (--skip-sumo)")
    one = rows.get("paper.toml, engine fast, 1 worker")
    if one and fast:
        ratio = one["wall_s"] / fast["wall_s"]
        out.append(f"  fast paper.toml, 1 worker / 2 workers: {ratio:5.2f} (target >= 1.7)   "
                   f"{'met' if ratio >= 1.7 else 'NOT met'}; 1 worker {breakdown(one)}")
        out.append(f"    (CPU of 1 worker / CPU of 2: {one['cpu_total_s'] / fast['cpu_total_s']:.2f}"
                   "; a wall-clock ratio on a machine whose load is above 1 does not measure the "
                   "workers: run it on a quiet machine)")
    else:
        out.append("  fast paper.toml, 1 worker / 2 workers: not measured (--skip-one-worker)")
    engines = rows.get("bench_engines")
    if engines:
        out += ["  " + line.strip() for line in engines.splitlines()
                if line.startswith("issue 22") or "in CPU time" in line]
    else:
        out.append("  SUMO / fast per driver-step at 1,000 drivers (target >= 250): not measured "
                   "(--skip-engines; benchmarks/bench_engines.py)")
    personal = rows.get("bench_commute")
    if personal:
        stages = re.findall(r"^\| (fit[^|]*|advise[^|]*) \| ([\d.]+) \|$", personal, re.M)
        total = sum(float(v) for _, v in stages)
        out.append(f"  personal answer, a week of 8 commutes x 100 drivers: {total:5.1f} s wall "
                   f"(target <= 30 s)   {'met' if stages and total <= 30 else 'NOT met'}; "
                   + " + ".join(f"{k.strip()} {float(v):.1f}" for k, v in stages))
    else:
        out.append("  personal answer, a week of 8 commutes x 100 drivers (target <= 30 s): not "
                   "measured (--skip-personal; benchmarks/bench_commute.py)")
    return out


def side_benchmark(script: str, *args: str) -> str:
    """stdout of another benchmark script of this folder, run as its own process."""
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / script), *args],
                          capture_output=True, text=True)
    if proc.returncode:
        raise SystemExit(f"{script} failed with exit code {proc.returncode}:\n{proc.stderr}")
    return proc.stdout


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skip-sumo", action="store_true")
    parser.add_argument("--skip-100k", action="store_true")
    parser.add_argument("--skip-cold", action="store_true",
                        help="leave out the cold numba cache run")
    parser.add_argument("--skip-one-worker", action="store_true",
                        help="leave out the fast study on 1 worker (issue 22's 2-vs-1 ratio)")
    parser.add_argument("--skip-ev", action="store_true",
                        help="leave out paper_ev.toml (the paper's design with two electric cars "
                             "beside its two, issue 24) on the fast engine")
    parser.add_argument("--skip-engines", action="store_true",
                        help="leave out bench_engines.py at 1,000 drivers (the per-driver-step ratio)")
    parser.add_argument("--skip-personal", action="store_true",
                        help="leave out bench_commute.py's timing (the personal answer's wall time)")
    parser.add_argument("--no-emissions-row", action="store_true",
                        help="also time paper.toml without the SUMO emission comparison")
    parser.add_argument("--repeat", type=int, default=1, metavar="N",
                        help="run every study N times, in rounds; each ratio per round, with "
                             "in how many rounds its target held")
    args = parser.parse_args()
    if args.repeat < 1:
        parser.error(f"--repeat must be at least 1, got {args.repeat}")
    rows = []
    rounds: list[dict] = [{} for _ in range(args.repeat)]
    with tempfile.TemporaryDirectory(prefix="ecosumo-bench-") as tmp:
        tmp = Path(tmp)
        cases = []
        if not args.skip_sumo:
            cases.append(("paper.toml, engine sumo", ROOT / "scenarios" / "paper.toml", ("--engine", "sumo")))
        cases.append(("paper.toml, engine fast", ROOT / "scenarios" / "paper.toml", ("--engine", "fast")))
        if not args.skip_one_worker:
            cases.append(("paper.toml, engine fast, 1 worker", ROOT / "scenarios" / "paper.toml",
                          ("--engine", "fast"), "", 1))
        if not args.skip_cold:
            cases.append(("paper.toml, engine fast, cold numba cache",
                          ROOT / "scenarios" / "paper.toml", ("--engine", "fast"), "cold"))
        if not args.skip_ev:
            cases.append(("paper_ev.toml, engine fast", ROOT / "scenarios" / "paper_ev.toml",
                          ("--engine", "fast")))
        if args.no_emissions_row:
            cases.append(("paper.toml, engine fast, --no-emissions",
                          ROOT / "scenarios" / "paper.toml", ("--engine", "fast", "--no-emissions")))
        if not args.skip_100k:
            cases.append(("100,000 drivers streaming, engine fast",
                          ROOT / "benchmarks" / "scenarios" / "stream100k.toml", ("--no-report",)))
        for k in range(args.repeat):
            for i, (label, scenario, extra, *more) in enumerate(cases):
                out = tmp / f"run{i}"
                env = None
                if more and more[0] == "cold":  # a new empty cache in every round
                    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp / f"numba-cache{i}-{k}")}
                r = run(scenario, out, *extra, env=env, workers=more[1] if len(more) > 1 else 2)
                rows.append((label if args.repeat == 1 else f"{label} [{k + 1}]", r))
                rounds[k][label] = r
                shutil.rmtree(out)
                print(f"done: {label}: {r['wall_s']:.1f} s", file=sys.stderr)
    print(f"{'study':<48} {'wall s':>8} {'CPU s':>7} {'cores':>5} {'load':>5} {'simulate s':>11} {'design s':>9} {'collect s':>10} "
          f"{'analyse s':>10} {'report s':>9} {'report %':>9} {'peak MB':>8}")
    for label, r in rows:
        report_s = r.get("report", float("nan"))
        print(f"{label:<48} {r['wall_s']:8.1f} {r['cpu_total_s']:7.1f} "
              f"{r['cpu_total_s'] / r['wall_s']:5.2f} {max(r['load']):5.1f} "
              f"{r.get('simulation', float('nan')):11.1f} "
              f"{r.get('sobol_design', float('nan')):9.1f} {r.get('collect', float('nan')):10.1f} "
              f"{r.get('analysis', float('nan')):10.1f} {report_s:9.1f} "
              f"{report_s / r['wall_s'] * 100:9.1f} {r['peak_mb']:8.0f}")
    print("CPU s: user + system time of the study's process and all its workers; cores: CPU s / "
          "wall s, the cores the study kept busy on average (at most 2 here); load: the "
          "1-minute load average, the higher of before and after the run")
    print("report %: the HTML report's share of the study's wall time (issue 9: at most 15 %)")
    print("peak MB: resident memory of the whole process tree (main + workers), sampled every 0.25 s")
    side = {}
    if not args.skip_engines:
        side["bench_engines"] = side_benchmark("bench_engines.py", "--sizes", "1000")
        print("done: bench_engines.py --sizes 1000", file=sys.stderr)
    if not args.skip_personal:
        side["bench_commute"] = side_benchmark("bench_commute.py")
        print("done: bench_commute.py", file=sys.stderr)
    print()
    print("\n".join(issue22_ratios({**rounds[-1], **side})))
    if args.repeat > 1:
        print("  (the lines above: the last round)")
        print()
        print("\n".join(repeated_ratios(rounds)))


if __name__ == "__main__":
    main()
