"""Independent replicates of a study: K more driver samples, the spread of every headline number.

``ecosumo run SCENARIO --out DIR --replicates K`` runs the scenario as usual into DIR (its own
seed), then K replicates into ``DIR/replicates/r1 .. rK``, each a complete results folder (its
own manifest, drivers, tables; no HTML report, no Sobol' design and no delta analysis, which are
properties of the model rather than of a driver sample). Replicate k's seed is drawn from the
scenario's seed by ``numpy.random.SeedSequence(seed).spawn(K)[k - 1]``, so the replicates differ
from the main run and from each other only in the drawn drivers (and the seeds of their
permutation tests and bootstraps). The seeds are recorded in DIR/manifest.json.

DIR/tables/replicates.csv holds, per scenario and headline number, the main run's value and
bootstrap interval beside the replicates' mean, standard deviation, minimum and maximum;
DIR/tables/orderings.csv says on how many replicates the main run's dCor^2 ordering held,
DIR/tables/rho_signs.csv on how many the sign of each SUMO model's Spearman rho held.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pandas as pd

from ecosumo.errors import InputError
from ecosumo.study.consumption import of_row
from ecosumo.study.results import MANIFEST, read_manifest, read_results, read_tables
from ecosumo.study.tables import write_table

#: Sub-folder of the replicates.
FOLDER = "replicates"


def replicate_seeds(seed: int, count: int) -> list[int]:
    """The seeds of replicates 1..count, derived from the scenario seed by SeedSequence."""
    return [int(child.generate_state(1)[0])
            for child in np.random.SeedSequence(int(seed)).spawn(int(count))]


def replicate_scenario(scenario, seed: int, k: int):
    """The scenario of replicate k: another seed, nothing else changed but what it skips."""
    analysis = dataclasses.replace(scenario.analysis, sobol_n=0, delta_resamples=0)
    return dataclasses.replace(scenario, seed=int(seed), replicates=0, analysis=analysis,
                               name=f"{scenario.name}-r{k}")


def run_replicates(scenario, out_dir: Path, run_study, *, workers: int | None = None,
                   progress: bool = False, pool=None) -> dict:
    """Run the scenario's replicates into ``out_dir/replicates`` and write the summary tables.

    ``run_study`` runs one study (the orchestrator's, passed in: a replicate is a study of its
    own, and this module sits below the orchestrator), on the main study's worker ``pool``
    when given (its workers have imported everything a study needs; a pool per replicate
    started and imported again each time, beside the main study's idle one). A replicate folder left by an
    interrupted run is continued (``--resume`` semantics; its manifest's identity must match),
    a finished one is read as it is. Returns the manifest entry (count, seeds, folders).
    """
    out_dir = Path(out_dir)
    seeds = replicate_seeds(scenario.seed, scenario.replicates)
    folders = []
    for k, seed in enumerate(seeds, start=1):
        folder = out_dir / FOLDER / f"r{k}"
        try:
            done = read_manifest(folder)
        except InputError:
            done = None  # not started, or cut off before its manifest was written
        if not (done and done.get("status") == "complete" and done.get("seed") == seed):
            run_study(replicate_scenario(scenario, seed, k), folder, workers=workers,
                      resume=(folder / MANIFEST).exists(), progress=progress, report=False,
                      pool=pool)
        folders.append(str(folder.relative_to(out_dir)))
    main = read_tables(out_dir)
    reps = [read_results(out_dir / f).tables for f in folders]
    summary, orderings = summarize_replicates(main, reps)
    write_table(out_dir / "tables" / "replicates.csv", summary)
    write_table(out_dir / "tables" / "orderings.csv", orderings)
    write_table(out_dir / "tables" / "rho_signs.csv", rho_signs(main, reps))
    return {"count": len(seeds), "seeds": seeds, "folders": folders,
            "seed_rule": "numpy.random.SeedSequence(scenario seed).spawn(count)[k - 1]"
                         ".generate_state(1)[0]"}


def headline_values(tables: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Long table (scenario, quantity, value, low, high) of one study's headline numbers
    (``tables``: its tables by name, :func:`ecosumo.study.results.read_tables`)."""
    rows = []

    def read(name):
        return tables.get(name, pd.DataFrame())

    def add(df, quantity_of, value):
        """``value`` is named for litres: an electric car's row has it in kWh (its unit)."""
        for _, r in df.iterrows():
            col = of_row(r).name(value)
            lo, hi = (r.get(f"{col}_low", np.nan), r.get(f"{col}_high", np.nan))
            rows.append({"scenario": r["scenario"], "quantity": quantity_of(r),
                         "value": r[col], "low": lo, "high": hi})

    dc = read("dcor")
    if not dc.empty:
        add(dc, lambda r: f"dcor {r['parameter']}", "dcor")
    q = read("quintic")
    if not q.empty:
        add(q, lambda r: "quintic R2", "r2")
        add(q, lambda r: f"{of_row(r).quantity} spread %", "spread_pct")
    for name, label in (("gpr", "GPR CV"), ("test", "test")):
        df = read(name)
        if df.empty:
            continue
        kernel = df["kernel"] if "kernel" in df else pd.Series("isotropic", index=df.index)
        df = df.assign(kernel=kernel)
        add(df, lambda r, label=label: f"{label} R2 ({r['kernel']})", "r2")
        add(df, lambda r, label=label: f"{label} RMSE {of_row(r).unit} ({r['kernel']})",
            "rmse_l")
        if "kl" in df:
            add(df, lambda r: f"test KL ({r['kernel']})", "kl")
    sm = read("summary")
    if not sm.empty:
        add(sm, lambda r: _mean_label(r), "mean_fuel_l")
    em = read("emissions")
    if not em.empty:
        for col, label in (("spearman_rho", lambda r: "spearman rho"),
                           ("mean_fuel_l", _mean_label),
                           ("ratio_to_paper_model", lambda r: "ratio to paper model")):
            add(em, lambda r, label=label: f"{label(r)} ({r['model']})", col)
    rs = read("route_spread")
    if not rs.empty:  # route level (week.toml): per traffic kind and vehicle
        rs = rs.assign(scenario=rs["kind"] + "/" + rs["vehicle"])
        for col, label in (("day_to_day_pct", "day-to-day %"),
                           ("driver_p5_p95_median_pct", "driver-to-driver p5-p95 %"),
                           ("day_minus_driver_pts", "day minus driver points")):
            if col in rs:
                add(rs, lambda r, label=label: label, col)
    return pd.DataFrame(rows)


def _mean_label(r) -> str:
    """"mean fuel L" or, for an electric car's row, "mean energy kWh"."""
    unit = of_row(r)
    return f"mean {unit.quantity} {unit.unit}"


def rho_signs(main: dict[str, pd.DataFrame], replicates: list[dict[str, pd.DataFrame]]
              ) -> pd.DataFrame:
    """rho_signs.csv: on how many replicates each emission model's Spearman rho kept its sign.

    One row per scenario and SUMO model: the main run's rho, its sign, the share of bootstrap
    resamples with rho < 0, and on how many of the replicates rho < 0 and the sign held.
    """
    em = main.get("emissions", pd.DataFrame())
    if em.empty:
        return pd.DataFrame()
    reps = [t.get("emissions", pd.DataFrame()) for t in replicates]
    reps = [t.set_index(["scenario", "model"]) if not t.empty else t for t in reps]
    rows = []
    for _, r in em.iterrows():
        at = (r["scenario"], r["model"])
        rep = [float(t.loc[at, "spearman_rho"]) for t in reps if not t.empty and at in t.index]
        negative = r["spearman_rho"] < 0
        rows.append({"scenario": r["scenario"], "model": r["model"],
                     "spearman_rho": r["spearman_rho"],
                     "sign": "negative" if negative else "positive",
                     "bootstrap_negative_share": r.get("rho_negative_share", np.nan),
                     "negative_on_replicates": sum(v < 0 for v in rep),
                     "held_on_replicates": sum((v < 0) == negative for v in rep),
                     "replicates": len(rep)})
    return pd.DataFrame(rows)


def dcor_ordering(tables: dict[str, pd.DataFrame]) -> dict[str, list[str]]:
    """The dCor^2 ordering (largest first) of each scenario of a study."""
    dc = tables["dcor"]
    return {label: list(sub.sort_values("dcor", ascending=False)["parameter"])
            for label, sub in dc.groupby("scenario", sort=False)}


def summarize_replicates(main: dict[str, pd.DataFrame], replicates: list[dict[str, pd.DataFrame]]
                         ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The replicates.csv and orderings.csv tables (see the module docstring) from the main
    run's tables and each replicate's."""
    base = headline_values(main)
    reps = [headline_values(t).assign(replicate=k) for k, t in enumerate(replicates, start=1)]
    allrep = pd.concat(reps, ignore_index=True) if reps else pd.DataFrame(
        columns=["scenario", "quantity", "value", "replicate"])
    stats = (allrep.groupby(["scenario", "quantity"], sort=False)["value"]
             .agg(replicates="count", replicate_mean="mean", replicate_sd="std",
                  replicate_min="min", replicate_max="max").reset_index())
    summary = base.rename(columns={"value": "main", "low": "main_low", "high": "main_high"})
    summary = summary.merge(stats, on=["scenario", "quantity"], how="left")
    summary["main_inside_replicate_range"] = ((summary["main"] >= summary["replicate_min"])
                                              & (summary["main"] <= summary["replicate_max"]))
    main_order = dcor_ordering(main)
    rep_orders = [dcor_ordering(t) for t in replicates]
    dc = main["dcor"]
    rows = []
    for label, order in main_order.items():
        held = sum(o.get(label) == order for o in rep_orders)
        top = sum((o.get(label) or [None])[0] == order[0] for o in rep_orders)
        share = dc[dc["scenario"] == label].get("ordering_share")
        rows.append({"scenario": label, "ordering": " > ".join(order),
                     "held_on_replicates": int(held), "replicates": len(rep_orders),
                     "top_held_on_replicates": int(top),
                     "bootstrap_share": float(share.iloc[0]) if share is not None else np.nan})
    return summary, pd.DataFrame(rows)
