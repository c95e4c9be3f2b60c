"""Section III's statistics on a results folder: Tables 3-5, the test set, the emission comparison.

Reads ``drivers.parquet`` / ``test_drivers.parquet`` (the drivers that meet the equal travel time
and distance requirement), writes ``tables/*.csv`` and ``analysis/*.parquet`` (predictions for the
figures). Pure statistics live in :mod:`ecosumo.analysis`; this module only wires them to files.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import spearmanr

from ecosumo.analysis.dcorr import dcor_convergence, dcor_table, select_features
from ecosumo.analysis.gpr import cross_validate_gpr, feature_matrix, fit_gpr
from ecosumo.analysis.kl import kl_divergence
from ecosumo.analysis.quintic import fit_quintic, fuel_spread_pct
from ecosumo.drivers import PARAMETERS


def scenario_groups(df: pd.DataFrame):
    """(traffic, vehicle) groups in a stable order, with only the drivers kept."""
    kept = df[df["kept"]]
    for (traffic, vehicle), sub in kept.groupby(["traffic", "vehicle"], sort=False):
        yield traffic, vehicle, sub.sort_values("driver")


def emission_columns(df: pd.DataFrame) -> list[str]:
    return [c for c in df.columns if c.startswith("fuel_l_")]


def analyze_results(out_dir: str | Path, scenario, *, progress: bool = False) -> dict:
    out_dir = Path(out_dir)
    tables = out_dir / "tables"
    tables.mkdir(exist_ok=True)
    (out_dir / "analysis").mkdir(exist_ok=True)
    df = pd.read_parquet(out_dir / "drivers.parquet")
    test_path = out_dir / "test_drivers.parquet"
    test_df = pd.read_parquet(test_path) if test_path.exists() else None
    spec = scenario.analysis
    seed = scenario.seed

    requirement = (df.groupby(["traffic", "vehicle"], sort=False)
                   .agg(drivers=("driver", "size"), kept=("kept", "sum"),
                        collisions=("collisions", lambda c: int((c > 0).sum())),
                        leader_distance_m=("leader_distance_m", "first"),
                        leader_travel_time_s=("leader_travel_time_s", "first"))
                   .reset_index())
    reasons = (df[~df["kept"]].groupby(["traffic", "vehicle", "set_aside"]).size()
               .rename("drivers").reset_index())
    requirement.to_csv(tables / "requirement.csv", index=False)
    reasons.to_csv(tables / "set_aside.csv", index=False)

    dcor_rows, conv_rows, quintic_rows, gpr_rows, test_rows, emis_rows, summary_rows = ([] for _ in range(7))
    cv_preds, test_preds = [], []
    groups = list(scenario_groups(df))
    bar = _bar(len(groups), progress, scenario.name)
    for traffic, vehicle, sub in groups:
        key = {"scenario": f"{traffic}/{vehicle}", "traffic": traffic,
               "kind": sub["kind"].iloc[0], "vehicle": vehicle}
        fuel = sub["fuel_l"].to_numpy()
        params = {p: sub[p].to_numpy() for p in PARAMETERS}
        n = fuel.size
        summary_rows.append({**key, "drivers": n, "mean_fuel_l": fuel.mean(),
                             "min_fuel_l": fuel.min(), "max_fuel_l": fuel.max(),
                             "mean_distance_m": sub["distance_m"].mean(),
                             "mean_l_per_100km": float(np.mean(fuel / sub["distance_m"] * 1e5))})
        if n < 10:
            bar.update(1)
            continue
        # Table 3 and Figs 10-11
        rows = dcor_table(params, fuel, num_resamples=spec.dcor_resamples, seed=seed)
        dcor_rows += [{**key, **r} for r in rows]
        sizes = np.unique(np.linspace(min(10, n), n, spec.convergence_points).astype(int))
        for p, values in dcor_convergence(params, fuel, sizes).items():
            conv_rows += [{**key, "parameter": p, "n": int(s), "dcor": float(v)}
                          for s, v in zip(sizes, values)]
        # Table 4 and Fig 12
        fit = fit_quintic(params["a_m_s2"], fuel)
        ext = fit.extrema()
        quintic_rows.append({**key, "r2": fit.r2, "rmse_l": fit.rmse, "rmse_dof_l": fit.rmse_dof,
                             "n": fit.n, "spread_pct": fuel_spread_pct(params["a_m_s2"], fuel),
                             **{f"z{i + 1}": c for i, c in enumerate(fit.coefficients)},
                             **{k: float(v) for k, v in ext.items()}})
        # Table 5 and Fig 15: inputs = parameters with p < alpha
        features = select_features(rows, spec.alpha) or ["a_m_s2"]
        x = feature_matrix(params, features)
        take = np.arange(n)[: spec.gpr_max_train]
        cv = cross_validate_gpr(x[take], fuel[take], folds=spec.gpr_folds, seed=seed,
                                basis=spec.gpr_basis, ard=spec.gpr_kernel == "ard")
        gpr_rows.append({**key, "features": " ".join(features), "basis": spec.gpr_basis,
                         "kernel": spec.gpr_kernel, "folds": spec.gpr_folds, "n": int(take.size),
                         "r2": cv["r2"], "rmse_l": cv["rmse_l"],
                         "fold_r2_min": min(cv["fold_r2"]), "fold_r2_max": max(cv["fold_r2"])})
        cv_preds.append(pd.DataFrame({**key, "driver": sub["driver"].to_numpy()[take],
                                      "observed_l": fuel[take], "predicted_l": cv["predictions"]}))
        # Eq. (22)-(23), Figs 15-16: train on all uniform drivers, predict the test population
        if test_df is not None:
            tsub = test_df[(test_df["traffic"] == traffic) & (test_df["vehicle"] == vehicle)
                           & test_df["kept"]].sort_values("driver")
            if len(tsub) >= 10:
                model = fit_gpr(x[take], fuel[take], basis=spec.gpr_basis,
                                ard=spec.gpr_kernel == "ard", seed=seed, feature_names=features)
                xt = feature_matrix({p: tsub[p].to_numpy() for p in PARAMETERS}, features)
                pred = model.predict(xt)
                true = tsub["fuel_l"].to_numpy()
                kl = kl_divergence(true, pred, bins=spec.kl_bins)
                test_rows.append({**key, "features": " ".join(features), "n": int(true.size),
                                  "rmse_l": float(np.sqrt(np.mean((true - pred) ** 2))),
                                  "r2": float(1 - np.sum((true - pred) ** 2) / np.sum((true - true.mean()) ** 2)),
                                  "kl": float(kl), "kl_bins": spec.kl_bins,
                                  "set_aside": int((~test_df[(test_df["traffic"] == traffic) & (test_df["vehicle"] == vehicle)]["kept"]).sum())})
                test_preds.append(pd.DataFrame({**key, "driver": tsub["driver"].to_numpy(),
                                                "observed_l": true, "predicted_l": pred}))
        # SUMO's emission models on the same trajectories (and the same drivers)
        for col in emission_columns(sub):
            other = sub[col].to_numpy()
            has = np.isfinite(other)  # the drivers compared (scenario [emissions] drivers)
            if has.sum() < 10:
                continue
            ref, other = fuel[has], other[has]
            sub_params = {p: v[has] for p, v in params.items()}
            stats = dcor_convergence(sub_params, other, [int(has.sum())])  # statistic only
            ref_stats = dcor_convergence(sub_params, ref, [int(has.sum())])
            rank_rows = [{"parameter": p, "dcor": float(stats[p][0])} for p in PARAMETERS]
            ranking = _ranking(rank_rows)
            paper_rank = _ranking([{"parameter": p, "dcor": float(ref_stats[p][0])}
                                   for p in PARAMETERS])
            emis_rows.append({**key, "model": col.removeprefix("fuel_l_"), "n": int(has.sum()),
                              "mean_fuel_l": float(other.mean()), "paper_mean_fuel_l": float(ref.mean()),
                              "ratio_to_paper_model": float(other.mean() / ref.mean()),
                              "spearman_rho": float(spearmanr(ref, other).statistic),
                              "dcor_ranking": " > ".join(ranking),
                              "paper_model_ranking": " > ".join(paper_rank),
                              "same_ranking": ranking == paper_rank,
                              "same_dominant": ranking[0] == paper_rank[0],
                              **{f"dcor_{r['parameter']}": r["dcor"] for r in rank_rows},
                              **{f"paper_dcor_{p}": float(ref_stats[p][0]) for p in PARAMETERS}})
        bar.update(1)
    bar.close()
    out = {"summary": summary_rows, "dcor": dcor_rows, "dcor_convergence": conv_rows,
           "quintic": quintic_rows, "gpr": gpr_rows, "test": test_rows, "emissions": emis_rows}
    for name, rows in out.items():
        pd.DataFrame(rows).to_csv(tables / f"{name}.csv", index=False)
    if cv_preds:
        pd.concat(cv_preds).to_parquet(out_dir / "analysis" / "gpr_cv_predictions.parquet", index=False)
    if test_preds:
        pd.concat(test_preds).to_parquet(out_dir / "analysis" / "test_predictions.parquet", index=False)
    (out_dir / "analysis" / "settings.json").write_text(json.dumps(
        {"dcor_estimator": "bias-corrected squared distance correlation (dcor.u_distance_correlation_sqr)",
         "p_value": f"permutation test, {spec.dcor_resamples} resamples",
         "gpr": {"basis": spec.gpr_basis, "kernel": f"Matern 5/2, {spec.gpr_kernel}",
                 "folds": spec.gpr_folds}, "kl_bins": spec.kl_bins}, indent=2))
    return out


def _ranking(rows) -> list[str]:
    return [r["parameter"] for r in sorted(rows, key=lambda r: -r["dcor"])]


def _bar(total: int, enabled: bool, name: str):
    import sys

    from tqdm import tqdm

    return tqdm(total=total, desc=f"{name}: statistics", unit="scenario", disable=not enabled,
                file=sys.stderr, dynamic_ncols=True)
