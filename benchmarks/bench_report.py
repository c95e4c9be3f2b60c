"""CPU time of the HTML report of one results folder, part by part (issue 22).

Run by hand (not in CI):
    .venv/bin/python benchmarks/bench_report.py DIR [--before REV] [--repeats 3] [--pool 2] [--cli]

DIR is a finished results folder, e.g. of ``ecosumo run paper --engine fast --out DIR``. The
report of a copy of DIR (DIR itself is not touched) is written with
``write_report(copy, workers=1)`` in a fresh process, so that every part is paid in that one
process and its CPU time (``time.process_time``: user + system) is the report's whole cost.
With ``--before REV`` the package as it was at git revision REV (extracted with ``git archive``)
is measured too, the two alternating run by run, so that both see the same load.

Rows: importing the report's modules (``ecosumo.report.html``: in a study they are already
imported), importing what drawing needs (``figures.warm_up``: matplotlib, paid once per worker
process), reading the CMAP commute traces (every call of ``read_cmap_trips``, for Figs. 4-6),
each figure whole (built, drawn, encoded, written; for Figs. 4-6 with its share of the trace
reading), the figures' total split into building (the figure functions, traces left out),
drawing (matplotlib's ``FigureCanvasAgg.draw``) and the PNG (encoding and writing), the rest
(reading the results folder, the tables, the HTML) and the total. Each cell is the smallest
over the repeats (the machine is shared: the least disturbed run). PNG sizes are this
checkout's. The last row is the report as a study writes it, on the study's worker pool
(``--pool N``, CHILD_POOL): each worker imports matplotlib and reads the traces it draws.
With ``--cli``, two rows more: the command ``ecosumo report DIR`` as a user runs it, its wall
time and the CPU of its process tree (its own figure workers included).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: The measurement, run in a fresh process with the version's package first on the path. It
#: wraps only what both the current and an older package have (figures.render, which draws a
#: Figure or builds a Later first; the CMAP reader, wherever a module imported it by name) and
#: matplotlib's own canvas draw.
CHILD = r"""
import json, sys, time
from pathlib import Path
clock = time.process_time
t0 = clock()
from ecosumo.report import figures as F
from ecosumo.report import html
t_import = clock() - t0
t0 = clock()
F.warm_up()
t_warm = clock() - t0
from matplotlib.backends.backend_agg import FigureCanvasAgg
import ecosumo.report.traffic_figures, ecosumo.traces.io, ecosumo.traces.logger
spent = {"traces": 0.0, "draw": 0.0}
def timed(key, function):
    def wrapper(*args, **kwargs):
        t = clock()
        try:
            return function(*args, **kwargs)
        finally:
            spent[key] += clock() - t
    return wrapper
reader = ecosumo.traces.logger.read_cmap_trips
for module in (ecosumo.traces.logger, ecosumo.traces.io, ecosumo.report.traffic_figures):
    if getattr(module, "read_cmap_trips", None) is reader:
        module.read_cmap_trips = timed("traces", reader)
FigureCanvasAgg.draw = timed("draw", FigureCanvasAgg.draw)
per = {}
render = F.render
def timed_render(figure, path):
    before = dict(spent)
    t = clock()
    fig = figure.function(*figure.args, **figure.kwargs) if isinstance(figure, F.Later) else figure
    built = clock()
    out = render(fig, path)
    end = clock()
    d = {k: spent[k] - before[k] for k in spent}
    per[Path(path).name] = {"total": end - t, "traces": d["traces"],
                            "build": built - t - d["traces"], "draw": d["draw"],
                            "png": end - built - d["draw"]}
    return out
F.render = timed_render
t0 = clock()
html.write_report(Path(sys.argv[1]), workers=1)
total = clock() - t0
import ecosumo
print(json.dumps({"package": ecosumo.__file__, "import_report_s": t_import,
                  "warm_up_s": t_warm, "figures": per,
                  "traces_s": spent["traces"], "write_report_s": total}))
"""

#: The report as a study writes it (``--pool N``): on a ``WorkerPool`` of N workers that have
#: imported what a study's workers import before its report stage (the orchestrator and the
#: tables, whose functions they ran), its CPU time the manifest's way (``tree_cpu_s``: this
#: process and its workers), as ``manifest["cpu_s"]["report"]`` records it.
CHILD_POOL = r"""
import importlib, json, sys, time
from pathlib import Path
def warm(seconds):
    for name in ("ecosumo.study.orchestrator", "ecosumo.study.tables"):
        importlib.import_module(name)
    time.sleep(seconds)  # so that each worker gets one of these
if __name__ == "__main__":  # (the spawned workers import this file to find warm)
    import ecosumo
    from ecosumo.report import html
    from ecosumo.study.pool import WorkerPool, tree_cpu_s
    with WorkerPool(int(sys.argv[2])) as pool:
        for f in [pool.submit(warm, 1.0) for _ in range(pool.workers)]:
            f.result()
        t0 = tree_cpu_s()
        html.write_report(Path(sys.argv[1]), pool=pool)
        cpu = tree_cpu_s() - t0
    print(json.dumps({"package": ecosumo.__file__, "pool_s": cpu}))
"""


def run_pool(package_root: Path, folder: Path, workers: int) -> float:
    """Tree CPU seconds of one report written on a fresh pool of ``workers`` (CHILD_POOL)."""
    return _child(CHILD_POOL, package_root, folder, str(workers))["pool_s"]


def _child(code: str, package_root: Path, folder: Path, *args: str) -> dict:
    """Run ``code`` in a fresh process with the package at ``package_root``; its JSON line."""
    env = {**os.environ, "PYTHONPATH": str(package_root)}
    script = folder.parent / "child.py"  # a file: spawned workers import their __main__
    script.write_text(code)
    proc = subprocess.run([sys.executable, str(script), str(folder), *args], env=env,
                          cwd=package_root, capture_output=True, text=True, check=False)
    if proc.returncode:
        raise SystemExit(f"the report of {package_root} failed:\n{proc.stderr[-3000:]}")
    r = json.loads(proc.stdout.strip().splitlines()[-1])
    if not Path(r["package"]).is_relative_to(package_root):
        raise SystemExit(f"measured {r['package']}, not the package in {package_root}")
    return r


def run_cli(package_root: Path, folder: Path) -> tuple[float, float]:
    """Wall and tree CPU seconds of the command ``ecosumo report folder`` with the package at
    ``package_root`` (its own figure pool: forked workers since issue 22's sixth round)."""
    def tree_cpu() -> float:
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        return r.ru_utime + r.ru_stime

    env = {**os.environ, "PYTHONPATH": str(package_root)}
    c0, t0 = tree_cpu(), time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "ecosumo.cli", "report", str(folder)], env=env,
                          cwd=package_root, capture_output=True, text=True, check=False)
    wall, cpu = time.perf_counter() - t0, tree_cpu() - c0
    if proc.returncode:
        raise SystemExit(f"ecosumo report with {package_root} failed:\n{proc.stderr[-3000:]}")
    return wall, cpu


def run_once(package_root: Path, folder: Path) -> dict:
    """One fresh process writing the report of ``folder`` with the package at ``package_root``
    (CHILD): CPU seconds per part."""
    r = _child(CHILD, package_root, folder)
    figs = r["figures"]
    return {
        "import ecosumo.report": r["import_report_s"],
        "import matplotlib (warm_up)": r["warm_up_s"],
        "read CMAP traces (Figs. 4-6)": r["traces_s"],
        **{n: f["total"] for n, f in figs.items()},
        "figures: building (no traces)": sum(f["build"] for f in figs.values()),
        "figures: drawing (canvas.draw)": sum(f["draw"] for f in figs.values()),
        "figures: PNG (encode, write)": sum(f["png"] for f in figs.values()),
        "figures, all": sum(f["total"] for f in figs.values()),
        "rest (results, tables, HTML)": r["write_report_s"] - sum(f["total"] for f in figs.values()),
        "report, total (warm_up + write_report)": r["warm_up_s"] + r["write_report_s"],
    }


def checkout(rev: str, into: Path) -> Path:
    """The package ``ecosumo/`` as it was at git revision ``rev``, extracted under ``into``."""
    into.mkdir(parents=True)
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "ecosumo"],
                             capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    return into


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="a finished results folder")
    parser.add_argument("--before", metavar="REV", help="git revision to compare with")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--pool", type=int, default=2, metavar="N",
                        help="also write it on a study's pool of N workers (0: not)")
    parser.add_argument("--cli", action="store_true",
                        help="also time the command `ecosumo report DIR` (wall and tree CPU)")
    args = parser.parse_args()
    if not (args.folder / "manifest.json").exists():
        raise SystemExit(f"{args.folder} is not a results folder (no manifest.json): run "
                         "`ecosumo run paper --engine fast --out DIR` first")
    with tempfile.TemporaryDirectory(prefix="bench-report-") as tmp:
        versions = {}
        if args.before:
            versions[f"at {args.before}"] = checkout(args.before, Path(tmp) / "before")
        versions["this checkout"] = ROOT
        copies = {}
        for k, label in enumerate(versions):
            copies[label] = Path(tmp) / f"results-{k}"
            shutil.copytree(args.folder, copies[label])
        runs: dict[str, list[dict]] = {label: [] for label in versions}
        for i in range(args.repeats):  # alternating, so that both versions see the same load
            for label, root in versions.items():
                runs[label].append(run_once(root, copies[label]))
                if args.pool:
                    runs[label][-1][f"report on a study's pool of {args.pool} (tree CPU)"] = (
                        run_pool(root, copies[label], args.pool))
                if args.cli:
                    wall, cpu = run_cli(root, copies[label])
                    runs[label][-1]["`ecosumo report DIR` (WALL s)"] = wall
                    runs[label][-1]["`ecosumo report DIR` (tree CPU)"] = cpu
                print(f"run {i + 1}/{args.repeats}, {label}: "
                      f"{runs[label][-1]['report, total (warm_up + write_report)']:.2f} CPU s",
                      file=sys.stderr)
        png_kb = {p.name: p.stat().st_size / 1024
                  for p in (copies["this checkout"] / "figures").glob("*.png")}
    labels = list(versions)
    best = {lab: {k: min(r[k] for r in runs[lab] if k in r) for k in runs[lab][0]}
            for lab in labels}
    rows = list(dict.fromkeys(k for lab in labels for k in best[lab]))
    head = " | ".join(f"{lab}: CPU s" for lab in labels)
    ratio = len(labels) == 2
    print(f"| part | {head} |" + (" ratio |" if ratio else "") + " PNG kB |")
    print("|---" * (2 + len(labels) + ratio) + "|")
    for k in rows:
        values = [best[lab].get(k, float("nan")) for lab in labels]
        cells = " | ".join(f"{v:.3f}" for v in values)
        r = f" {values[1] / values[0]:.2f} |" if ratio and values[0] > 0 else (
            " |" if ratio else "")
        size = f"{png_kb[k]:.0f}" if k in png_kb else (
            f"{sum(png_kb.values()):.0f}" if k == "figures, all" else "")
        print(f"| {k} | {cells} |{r} {size} |")
    print(f"\nCPU s: time.process_time in a fresh process writing the report with "
          f"write_report(DIR, workers=1), the smallest of {args.repeats} runs per row; "
          f"load average now {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
