"""Does a GPR fit from its pilot reach the optimum of the fit without one? (issue 22)

Run by hand (not in CI):  .venv/bin/python benchmarks/bench_gpr_pilot.py [FOLDER]
    [--sizes 150:500:25]

FOLDER is a results folder of paper.toml (default: a fast-engine run made here, ~20 s). Its
statistics are run once in this process to capture the inputs of every Table 5 fit that starts
from a pilot (the fits on all training drivers, >= ``tables.GPR_WARM_FROM`` of them); then each
is fitted without a pilot (the default start, as MATLAB's ``fitrgp``: the reference) and from
pilots of each size, two ways: one pilot subset (``PILOT_SHIFTS = (0.0,)``: the code before the
eighth round) and the screen of two subsets (``gpr.PILOT_SHIFTS``, shipped). The table gives,
per pilot size, the fits whose Eq. (19) ends more than 1e-3 from the reference's, the worst
difference, and the mean CPU time of a fit; a last line sums over the sizes. Single-threaded
BLAS, as in a worker.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: |Eq. (19) - the reference's| above this counts as another optimum (the optimiser's
#: tolerance is ~1e-6 here; two basins differ by 100 or more).
OFF = 1e-3


def capture(folder: Path) -> list[dict]:
    """The inputs of every Table 5 fit from a pilot in ``folder``'s statistics (run again in a
    copy, in this process)."""
    from ecosumo.analysis import gpr
    from ecosumo.study import tables
    from ecosumo.study.results import read_results

    calls, label = [], {}
    fit, scenario_gpr = gpr.fit_gpr, tables.scenario_gpr

    def recording_fit(x, y, **kw):
        if kw.get("pilot"):
            calls.append({"x": x, "y": y, "basis": kw["basis"], "ard": kw["ard"], **label})
        return fit(x, y, **kw)

    def labelled(job, features, kernel):
        label.update(fit=f"{job[0]}/{job[1]}/{kernel}")
        return scenario_gpr(job, features, kernel)

    gpr.fit_gpr, tables.scenario_gpr = recording_fit, labelled
    try:
        with tempfile.TemporaryDirectory() as tmp:
            copy = Path(tmp) / "copy"
            shutil.copytree(folder, copy)
            tables.analyze_results(copy, read_results(folder).scenario, workers=1)
    finally:
        gpr.fit_gpr, tables.scenario_gpr = fit, scenario_gpr
    return calls


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folder", nargs="?", type=Path)
    parser.add_argument("--sizes", default="150:500:25", help="start:stop:step of pilot sizes")
    args = parser.parse_args()
    from threadpoolctl import threadpool_limits

    from ecosumo.analysis import gpr

    with tempfile.TemporaryDirectory() as tmp:
        folder = args.folder
        if folder is None:
            folder = Path(tmp) / "paper"
            print("running paper.toml with the fast engine ...", flush=True)
            subprocess.run([sys.executable, "-m", "ecosumo.cli", "run", "paper", "--engine",
                            "fast", "--out", str(folder), "--quiet", "--no-report"], check=True)
        calls = capture(folder)
    if not calls:
        sys.exit(f"{folder}: no Table 5 fit starts from a pilot (fewer than 500 drivers?)")
    start, stop, step = (int(v) for v in args.sizes.split(":"))
    sizes = list(range(start, stop, step))
    shipped = gpr.PILOT_SHIFTS
    with threadpool_limits(1, user_api="blas"):
        reference = [gpr.fit_gpr(c["x"], c["y"], basis=c["basis"],
                                 ard=c["ard"]).log_marginal_likelihood for c in calls]
        print(f"{len(calls)} fits from a pilot in {folder}: " + ", ".join(c["fit"] for c in calls))
        print(f"\n{'pilot':>6} | {'one subset: off':>15} {'worst':>9} {'CPU s':>6} | "
              f"{'screened: off':>13} {'worst':>9} {'CPU s':>6}")
        total = {"one": [], "two": []}
        for size in sizes:
            cells = []
            for way, shifts in (("one", (0.0,)), ("two", shipped)):
                gpr.PILOT_SHIFTS = shifts
                diffs, cpu = [], 0.0
                for c, ref in zip(calls, reference):
                    t0 = time.process_time()
                    model = gpr.fit_gpr(c["x"], c["y"], basis=c["basis"], ard=c["ard"],
                                        pilot=size)
                    cpu += time.process_time() - t0
                    diffs.append(model.log_marginal_likelihood - ref)
                gpr.PILOT_SHIFTS = shipped
                off = [(size, c["fit"], d) for c, d in zip(calls, diffs) if abs(d) > OFF]
                total[way] += off
                cells.append(f"{len(off):>9} of {len(calls):<3} {min(diffs):>9.3g} "
                             f"{cpu / len(calls):>6.2f}")
            print(f"{size:>6} | {cells[0]} | {cells[1]}", flush=True)
    n = len(sizes) * len(calls)
    for way, name in (("one", "one subset"), ("two", "screened")):
        where = "; ".join(f"{f} at {s}: {d:.1f}" for s, f, d in total[way]) or "none"
        print(f"{name}: {len(total[way])} of {n} fits off the no-pilot optimum ({where})")


if __name__ == "__main__":
    main()
