"""Section III's statistics on a results folder: Tables 3-5, the test set, the emission comparison.

Reads the drivers and test drivers tables (:func:`ecosumo.study.results.read_drivers`; the drivers that meet the equal travel time
and distance requirement), writes ``tables/*.csv`` and ``analysis/*.parquet`` (predictions for the
figures). Pure statistics live in :mod:`ecosumo.analysis`; this module only wires them to files.
Each scenario (traffic x vehicle) is analysed on its own, in parts (:func:`analyze_scenario`)
that worker processes share when there are several; every random draw is seeded from the
scenario seed, so the tables do not depend on the worker count.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from ecosumo.analysis import intervals as iv
from ecosumo.analysis.intervals import percentile_interval
from ecosumo.analysis.kl import histogram_pmfs, kl_divergence
from ecosumo.analysis.quintic import fit_quintic, fuel_spread_pct
from ecosumo.analysis.scores import r_squared, ranking, rmse
from ecosumo.analysis.sobol import delta_indices, delta_skip_reason, sobol_indices
from ecosumo.atomic import atomic_file
from ecosumo.drivers import PARAMETERS
from ecosumo.progress import progress
from ecosumo.study.consumption import FUEL, Consumption, of_frame
from ecosumo.study.pool import Task, WorkerPool
from ecosumo.study.results import SOBOL_DESIGN_FILE, read_drivers
from ecosumo.study.routes import route_tables

TABLES = ("summary", "dcor", "dcor_convergence", "quintic", "gpr", "test", "emissions", "sobol",
          "delta", "test_distributions")
#: The GPR kernels of Table 5: the paper's isotropic eq. (16) and one length scale per input.
GPR_KERNELS = ("isotropic", "ard")
#: From this many training drivers on, the GPR fits of Table 5 start where a cheaper fit says
#: the optimum is, in coordinates its likelihood Hessian makes round (issue 22): the fit on all
#: training drivers from a pilot fit on PILOT_DRIVERS of them, each cross-validation fold from
#: that fit (``fit_gpr(..., pilot=...)``, ``fit_gpr(..., hessian=...)``). The same likelihood,
#: bounds and refits (every fold still re-estimates its hyperparameters), the same maxima to
#: the optimiser's tolerance, in about half the likelihood evaluations (paper.toml: 952 ->
#: ~560). Smaller scenarios fit as before (a fit there costs little), their tables byte for
#: byte.
GPR_WARM_FROM = 500
#: Drivers of each of the two pilot fits (evenly spaced in driver order, sharing one; the
#: full fit starts from the one better on all the drivers, ``gpr._screened_pilot``).
PILOT_DRIVERS = 250


def scenario_groups(df: pd.DataFrame):
    """(traffic, vehicle) groups in a stable order, with only the drivers kept."""
    kept = df[df["kept"]]
    for (traffic, vehicle), sub in kept.groupby(["traffic", "vehicle"], sort=False):
        yield traffic, vehicle, sub.sort_values("driver")


def emission_columns(df: pd.DataFrame, unit: Consumption = FUEL) -> list[str]:
    """The SUMO emission models' columns of a drivers frame in ``unit`` (``fuel_l_<model>``,
    an electric car's ``energy_kwh_<model>``)."""
    return [c for c in df.columns if c.startswith(f"{unit.column}_")]


def write_table(path: Path, frame: pd.DataFrame) -> bool:
    """Write ``frame`` as CSV; a table without rows is not written (an earlier one is removed).

    A CSV without a header cannot be read back, and the columns of a table that was not
    computed (Sobol' off, one trip per kind, ...) are not known, so such a table is left out;
    ``analysis/settings.json`` lists it under ``tables_without_rows``.
    """
    if frame.empty:
        path.unlink(missing_ok=True)
        return False
    with atomic_file(path) as fh:  # a reader sees the old table or the new one, never half
        fh.write(frame.to_csv(index=False).encode())
    return True


def analyze_results(out_dir: str | Path, scenario, *, progress: bool = False,
                    workers: int = 1, pool=None) -> dict:
    """Write every table of the study; ``workers`` processes share the scenarios (the study's
    ``pool``, a :class:`~ecosumo.study.pool.WorkerPool`, when given: no pool of its own)."""
    out_dir = Path(out_dir)
    tables = out_dir / "tables"
    tables.mkdir(exist_ok=True)
    (out_dir / "analysis").mkdir(exist_ok=True)
    df, test_df = read_drivers(out_dir)

    requirement = (df.groupby(["traffic", "vehicle"], sort=False)
                   .agg(drivers=("driver", "size"), kept=("kept", "sum"),
                        collisions=("collisions", lambda c: int((c > 0).sum())),
                        leader_distance_m=("leader_distance_m", "first"),
                        leader_travel_time_s=("leader_travel_time_s", "first"))
                   .reset_index())
    reasons = (df[~df["kept"]].groupby(["traffic", "vehicle", "set_aside"]).size()
               .rename("drivers").reset_index())

    first = [("requirement", requirement), ("set_aside", reasons), *route_tables(
        df, seed=scenario.seed, resamples=scenario.analysis.bootstrap_resamples).items()]
    names = [name for name, _ in first] + list(TABLES)
    no_rows = [name for name, frame in first if not write_table(tables / f"{name}.csv", frame)]

    design_path = out_dir / SOBOL_DESIGN_FILE
    design = (pd.read_parquet(design_path) if scenario.analysis.sobol_n and design_path.exists()
              else None)
    jobs = []
    for traffic, vehicle, sub in scenario_groups(df):
        tsub = dsub = None
        if test_df is not None:
            tsub = test_df[(test_df["traffic"] == traffic) & (test_df["vehicle"] == vehicle)]
        if design is not None:
            dsub = design[(design["traffic"] == traffic) & (design["vehicle"] == vehicle)]
        jobs.append((traffic, vehicle, sub, tsub, scenario.analysis, scenario.seed, dsub,
                     {p: tuple(scenario.ranges[p]) for p in PARAMETERS}))
    bar = _bar(len(jobs), progress, scenario.name)
    if pool is not None and len(jobs) > 1:
        results = _parts_on(pool, jobs, bar)
    elif workers > 1 and len(jobs) > 1:
        with WorkerPool(min(workers, len(jobs) * (len(GPR_KERNELS) + 2))) as own:
            results = _parts_on(own, jobs, bar)
    else:
        results = []
        for job in jobs:
            results.append(analyze_scenario(job))
            bar.update(1)
    bar.close()
    out = {name: [row for r in results for row in r[name]] for name in TABLES}
    no_rows += [name for name, rows in out.items()
                if not write_table(tables / f"{name}.csv", pd.DataFrame(rows))]
    for name in ("gpr_cv_predictions", "test_predictions"):
        frames = [r[name] for r in results if r[name] is not None]
        if frames:
            with atomic_file(out_dir / "analysis" / f"{name}.parquet") as fh:
                pd.concat(frames).to_parquet(fh, index=False)
    spec = scenario.analysis
    with atomic_file(out_dir / "analysis" / "settings.json") as fh:
        fh.write(json.dumps(
        {"dcor_estimator": "bias-corrected squared distance correlation (dcor.u_distance_correlation_sqr)",
         "p_value": f"permutation test, {spec.dcor_resamples} resamples",
         "gpr": {"basis": spec.gpr_basis, "kernel": f"Matern 5/2, {spec.gpr_kernel}",
                 "kernels": list(GPR_KERNELS), "folds": spec.gpr_folds}, "kl_bins": spec.kl_bins,
         "intervals": interval_note(spec), "tables": [n for n in names if n not in no_rows],
         "tables_without_rows": no_rows}, indent=2).encode())
    return out


def analyze_scenario(job) -> dict:
    """Every statistic of one scenario (traffic x vehicle): rows for each table.

    Its parts one after another: :func:`scenario_head` (the summary and Table 3, whose dCor^2
    p-values choose the GPR's inputs), :func:`scenario_gpr` per kernel (Table 5, the test
    set) and :func:`scenario_rest` (everything else). ``analyze_results`` runs the parts as
    separate pool tasks; each part draws its own random numbers from the scenario seed, so the
    rows are the same either way.
    """
    first = scenario_head(job)
    return _assembled(job, first, lambda part: scenario_rest(job, first[2]) if part == "rest"
                      else scenario_gpr(job, first[1], part))


def _assembled(job, first: tuple, part_of) -> dict:
    """One scenario's rows from its head's result (:func:`scenario_head`) and ``part_of(part)``
    for each further part (a GPR kernel, then "rest"), in table order."""
    head, features, _ = first
    parts = [head]
    if features is not None:
        parts += [part_of(kernel) for kernel in gpr_kernels(job[4])] + [part_of("rest")]
    return merge_parts(parts)


def _parts_on(pool: WorkerPool, jobs: list, bar) -> list[dict]:
    """:func:`analyze_scenario` of every job, its parts as separate tasks on ``pool``: the
    heads first (their dCor^2 chooses the GPR inputs), then the GPR fits as the heads end (ARD
    first, the longest), and the rests last (the shortest: they fill the end, where a scenario
    per task left one worker idle while the other finished the last scenario)."""
    # (job, part) -> result; part: "head", a kernel, "rest"
    order = {"ard": 1, "isotropic": 2}

    def then(key, result):
        i, part = key
        if part != "head":
            left[i] -= 1
            if not left[i]:
                bar.update(1)
            return []
        features, dcor = result[1], result[2]
        if features is None:
            bar.update(1)
            return []
        kernels = gpr_kernels(jobs[i][4])
        left[i] = len(kernels) + 1
        return ([Task(order.get(k, 1), (i, k), _gpr_part, (jobs[i], features, k))
                 for k in kernels] + [Task(3, (i, "rest"), _rest_part, (jobs[i], dcor))])

    left = {}
    done = pool.schedule([Task(0, (i, "head"), scenario_head, job) for i, job in enumerate(jobs)],
                         then, what="statistic")
    return [_assembled(job, done[(i, "head")], lambda part, i=i: done[(i, part)])
            for i, job in enumerate(jobs)]  # in job order: stable tables


def _gpr_part(args) -> dict:
    return scenario_gpr(*args)


def _rest_part(args) -> dict:
    return scenario_rest(*args)


def gpr_kernels(spec) -> list[str]:
    """Table 5's kernels, the headline one first: its predictions feed the figures and its
    rows come first."""
    return sorted(GPR_KERNELS, key=lambda k: k != spec.gpr_kernel)


def merge_parts(parts: list[dict]) -> dict:
    """One scenario's rows from its parts, in the order given (each table's rows come from one
    kind of part; Table 5's kernel by kernel)."""
    out = {name: [row for part in parts for row in part.get(name, [])] for name in TABLES}
    for name in ("gpr_cv_predictions", "test_predictions"):
        frames = [part[name] for part in parts if part.get(name) is not None]
        out[name] = frames[0] if frames else None
    return out


def _scenario_data(job):
    """What every part of a scenario starts from: the key of its rows, the consumption unit,
    trip consumption ("fuel": litres, or an electric car's kWh; rows are written with litre
    names and renamed to the unit's at the end, _in_unit) and the drivers' parameters."""
    traffic, vehicle, sub = job[0], job[1], job[2]
    unit = of_frame(sub)
    key = {"scenario": f"{traffic}/{vehicle}", "traffic": traffic,
           "kind": sub["kind"].iloc[0], "vehicle": vehicle, "unit": unit.unit}
    fuel = sub[unit.column].to_numpy()
    params = {p: sub[p].to_numpy() for p in PARAMETERS}
    return key, unit, fuel, params


def scenario_head(job) -> tuple[dict, list[str] | None, dict[str, float]]:
    """The summary row and Table 3 (dCor^2 with permutation p-values and intervals); the GPR
    inputs they select (None below 10 drivers: no further statistic) and dCor^2 by parameter."""
    from ecosumo.analysis.dcorr import dcor_table, select_features  # numba: workers only

    traffic, vehicle, sub, tsub, spec, seed, design, ranges = job
    key, unit, fuel, params = _scenario_data(job)
    out = {name: [] for name in TABLES}
    n = fuel.size
    out["summary"].append({**key, "drivers": n, "mean_fuel_l": fuel.mean(),
                           "min_fuel_l": fuel.min(), "max_fuel_l": fuel.max(),
                           "mean_distance_m": sub["distance_m"].mean(),
                           "mean_l_per_100km": float(np.mean(fuel / sub["distance_m"] * 1e5))})
    if n < 10:
        return _in_unit(out, unit), None, {}
    # Table 3 and Figs 10-11
    rows = dcor_table(params, fuel, num_resamples=spec.dcor_resamples, seed=seed)
    n_boot = spec.bootstrap_resamples
    if n_boot:  # one set of resampled drivers for every training-set statistic of the scenario
        counts = iv.bootstrap_counts(n, n_boot, iv.bootstrap_rng(seed, traffic, vehicle))
        out["summary"][0]["mean_fuel_l_low"], out["summary"][0]["mean_fuel_l_high"] = (
            iv.percentile_interval(iv.bootstrap_means(fuel, counts)))
        del counts  # 1 byte per driver and resample: scenario_rest draws the same again
        # dCor^2: half-samples without replacement (ties bias it; intervals.py docstring)
        boot = iv.bootstrap_dcor(params, fuel, iv.half_sample_counts(
            n, n_boot, iv.bootstrap_rng(seed, traffic, vehicle, "half")))  # freed once used
        full, per = iv.ranking_share([r["dcor"] for r in rows], boot)
        order = ranking({r["parameter"]: r["dcor"] for r in rows})
        for j, r in enumerate(rows):
            r["dcor_low"], r["dcor_high"] = iv.percentile_interval(boot[:, j])
            r["rank"] = order.index(r["parameter"]) + 1
            r["rank_share"] = float(per[j])
            r["ordering_share"] = full
            r["bootstrap_resamples"] = n_boot
    out["dcor"] = [{**key, **r} for r in rows]
    # Table 5's inputs: the parameters with p < alpha
    features = select_features(rows, spec.alpha) or ["a_m_s2"]
    return _in_unit(out, unit), features, {r["parameter"]: r["dcor"] for r in rows}


def scenario_gpr(job, features: list[str], kernel: str) -> dict:
    """Table 5 and Fig 15 for one kernel: the GPR on ``features`` with its cross-validation,
    and (Eqs. 22-23, Figs 15-16) its predictions of the test population."""
    from ecosumo.analysis.gpr import fit_gpr, fold_hessian  # scikit-learn: workers only
    from ecosumo.analysis.gpr_cv import cross_validate_gpr, feature_matrix

    traffic, vehicle, sub, tsub, spec, seed, design, ranges = job
    key, unit, fuel, params = _scenario_data(job)
    out = {name: [] for name in TABLES}
    out["gpr_cv_predictions"] = out["test_predictions"] = None
    n, n_boot = fuel.size, spec.bootstrap_resamples
    # The fit on all training drivers predicts the test population and is the start point of
    # every fold's optimisation.
    x = feature_matrix(params, features)
    take = np.arange(n)[: spec.gpr_max_train]
    kept_test = None
    if tsub is not None:
        kept_test = tsub[tsub["kept"]].sort_values("driver")
        if len(kept_test) < 10:
            kept_test = None
    cv_idx = (iv.bootstrap_indices(take.size, n_boot, iv.bootstrap_rng(seed, traffic, vehicle,
                                                                       "cv")) if n_boot else None)
    test_idx = (iv.bootstrap_indices(len(kept_test), n_boot, iv.bootstrap_rng(
        seed, traffic, vehicle, "test")) if n_boot and kept_test is not None else None)
    gpr_kw = {"basis": spec.gpr_basis, "ard": kernel == "ard", "seed": seed}
    warm = take.size >= GPR_WARM_FROM
    model = fit_gpr(x[take], fuel[take], feature_names=features,
                    pilot=PILOT_DRIVERS if warm else None, **gpr_kw)
    cv = cross_validate_gpr(x[take], fuel[take], folds=spec.gpr_folds,
                            theta0=model.kernel.theta, hessian=(
                                fold_hessian(model, fuel[take]) if warm else None),
                            **gpr_kw)
    g_iv = {}
    if cv_idx is not None:
        mb = iv.bootstrap_prediction_metrics(fuel[take], cv["predictions"], cv_idx)
        g_iv = _interval_columns(mb, {"r2": "r2", "rmse": "rmse_l"})
    out["gpr"].append({**key, "features": " ".join(features), "basis": spec.gpr_basis,
                       "kernel": kernel, "headline": kernel == spec.gpr_kernel,
                       "folds": spec.gpr_folds, "n": int(take.size),
                       "r2": cv["r2"], "rmse_l": cv["rmse_l"], **g_iv,
                       "fold_r2_min": min(cv["fold_r2"]), "fold_r2_max": max(cv["fold_r2"]),
                       "sigma_f_l": model.sigma_f, "sigma_noise_l": model.sigma_noise,
                       "log_marginal_likelihood": model.log_marginal_likelihood,
                       "length_scale": " ".join(f"{v:.4g}" for v in model.length_scale)})
    if kernel == spec.gpr_kernel:
        out["gpr_cv_predictions"] = pd.DataFrame({
            **key, "driver": sub["driver"].to_numpy()[take], "observed_l": fuel[take],
            "predicted_l": cv["predictions"]})
    if kept_test is None:
        return _in_unit(out, unit)
    # Eqs. (22)-(23), Figs 15-16: predict the test population
    xt = feature_matrix({p: kept_test[p].to_numpy() for p in PARAMETERS}, features)
    pred = model.predict(xt)
    true = kept_test[unit.column].to_numpy()
    t_iv = {}
    if test_idx is not None:
        mb = iv.bootstrap_prediction_metrics(true, pred, test_idx, kl_bins=spec.kl_bins)
        t_iv = _interval_columns(mb, {"r2": "r2", "rmse": "rmse_l"})
    kl = float(kl_divergence(true, pred, bins=spec.kl_bins))
    if test_idx is not None:
        t_iv["kl_low"], t_iv["kl_high"] = iv.bias_shifted_interval(mb["kl"], kl, lower_bound=0.0)
    out["test"].append({**key, "features": " ".join(features), "kernel": kernel,
                        "headline": kernel == spec.gpr_kernel, "n": int(true.size),
                        "rmse_l": rmse(true, pred), "r2": r_squared(true, pred),
                        "kl": kl, **t_iv,
                        "kl_bins": spec.kl_bins, "set_aside": int((~tsub["kept"]).sum())})
    if kernel == spec.gpr_kernel:
        out["test_predictions"] = pd.DataFrame({**key, "driver": kept_test["driver"].to_numpy(),
                                                "observed_l": true, "predicted_l": pred})
        # Fig. 16: the binned P and Q the KL divergence above is computed on
        edges, p_bin, q_bin = histogram_pmfs(true, pred, bins=spec.kl_bins)
        out["test_distributions"] += [
            {**key, "bin": i, "fuel_low_l": edges[i], "fuel_high_l": edges[i + 1],
             "p_simulated": p_bin[i], "q_predicted": q_bin[i]} for i in range(p_bin.size)]
    return _in_unit(out, unit)


def scenario_rest(job, dcor: dict[str, float]) -> dict:
    """The scenario's other statistics: dCor^2 convergence, Table 4 (the quintic), Sobol' and
    delta, and SUMO's emission models on the same drivers; ``dcor`` is Table 3's dCor^2 by
    parameter (the Sobol' ranking is compared with it)."""
    from scipy.stats import spearmanr  # scipy.stats: workers only (1.6 s of imports)

    from ecosumo.analysis.dcorr import dcor_convergence

    traffic, vehicle, sub, tsub, spec, seed, design, ranges = job
    key, unit, fuel, params = _scenario_data(job)
    out = {name: [] for name in TABLES}
    n, n_boot = fuel.size, spec.bootstrap_resamples
    sizes = np.unique(np.linspace(min(10, n), n, spec.convergence_points).astype(int))
    for p, values in dcor_convergence(params, fuel, sizes).items():
        out["dcor_convergence"] += [{**key, "parameter": p, "n": int(s), "dcor": float(v)}
                                    for s, v in zip(sizes, values)]
    # Table 4 and Fig 12
    fit = fit_quintic(params["a_m_s2"], fuel)
    q_iv = {}
    if n_boot:  # the scenario's resampled drivers (scenario_head's mean interval)
        counts = iv.bootstrap_counts(n, n_boot, iv.bootstrap_rng(seed, traffic, vehicle))
        qb = iv.bootstrap_quintic(params["a_m_s2"], fuel, counts)
        del counts
        q_iv = {f"{k}_{end}": v for k in ("r2", "spread_pct")
                for end, v in zip(("low", "high"), iv.percentile_interval(qb[k]))}
    out["quintic"].append({**key, "r2": fit.r2, "rmse_l": fit.rmse, "rmse_dof_l": fit.rmse_dof,
                           "n": fit.n, "spread_pct": fuel_spread_pct(params["a_m_s2"], fuel),
                           **q_iv,
                           **{f"z{i + 1}": c for i, c in enumerate(fit.coefficients)},
                           **{k: float(v) for k, v in fit.extrema().items()}})
    _sensitivity(out, key, spec, seed, ranges, params, fuel, design, traffic, vehicle, unit)
    if out["sobol"]:  # does Sobol' ST rank the parameters as dCor^2 does? (the report's sentence)
        st_rank = ranking({r["parameter"]: r["ST"] for r in out["sobol"]})
        dc_rank = ranking(dcor)
        for r in out["sobol"]:
            r.update(st_ranking=" > ".join(st_rank), dcor_ranking=" > ".join(dc_rank),
                     same_ranking_as_dcor=st_rank == dc_rank,
                     same_top_as_dcor=st_rank[0] == dc_rank[0])
    # SUMO's emission models on the same trajectories (and the same drivers)
    for col in emission_columns(sub, unit):
        other = sub[col].to_numpy()
        has = np.isfinite(other)  # the drivers compared (scenario [emissions] drivers)
        if has.sum() < 10:
            continue
        ref, other = fuel[has], other[has]
        sub_params = {p: v[has] for p, v in params.items()}
        stats = dcor_convergence(sub_params, other, [int(has.sum())])  # statistic only
        ref_stats = dcor_convergence(sub_params, ref, [int(has.sum())])
        model_rank = ranking({p: stats[p][0] for p in PARAMETERS})
        paper_rank = ranking({p: ref_stats[p][0] for p in PARAMETERS})
        e_iv = {}
        if n_boot:  # the scenario's resamples, or the compared subset's own
            e_counts = iv.bootstrap_counts(  # every driver: the scenario's resamples again
                n, n_boot, iv.bootstrap_rng(seed, traffic, vehicle)) if has.all() else (
                iv.bootstrap_counts(int(has.sum()), n_boot,
                                    iv.bootstrap_rng(seed, traffic, vehicle, "emissions")))
            e_iv = emission_intervals(ref, other, e_counts)
        out["emissions"].append({
            **key, "model": col.removeprefix(f"{unit.column}_"), "n": int(has.sum()),
            "mean_fuel_l": float(other.mean()), "paper_mean_fuel_l": float(ref.mean()),
            "ratio_to_paper_model": float(other.mean() / ref.mean()),
            "spearman_rho": float(spearmanr(ref, other).statistic), **e_iv,
            "dcor_ranking": " > ".join(model_rank), "paper_model_ranking": " > ".join(paper_rank),
            "same_ranking": model_rank == paper_rank, "same_dominant": model_rank[0] == paper_rank[0],
            **{f"dcor_{p}": float(stats[p][0]) for p in PARAMETERS},
            **{f"paper_dcor_{p}": float(ref_stats[p][0]) for p in PARAMETERS}})
    return _in_unit(out, unit)




def _in_unit(out: dict, unit: Consumption) -> dict:
    """Every row and frame of :func:`analyze_scenario` with its columns named in ``unit``
    (``mean_fuel_l`` -> ``mean_energy_kwh`` for an electric car; litres unchanged)."""
    if not unit.electric:
        return out
    renamed = {}
    for name, rows in out.items():
        if isinstance(rows, pd.DataFrame):
            renamed[name] = rows.rename(columns=unit.name)
        elif rows is None:
            renamed[name] = None
        else:
            renamed[name] = [{unit.name(k): v for k, v in r.items()} for r in rows]
    return renamed


def emission_intervals(ref, other, counts: np.ndarray) -> dict:
    """95 % intervals of an emission comparison's columns from drivers resampled by ``counts``.

    ``mean_fuel_l`` (the SUMO model's), ``ratio_to_paper_model`` (ratio of the two means on the
    same resample) and ``spearman_rho`` get ``_low`` / ``_high`` (percentile); the sign of rho, an
    ordering-like claim, gets ``rho_negative_share``: the share of resamples with rho < 0.
    """
    mean_other = iv.bootstrap_means(other, counts)
    rho = iv.bootstrap_spearman(ref, other, counts)
    out = _interval_columns({"mean": mean_other, "ratio": mean_other / iv.bootstrap_means(
        ref, counts), "rho": rho}, {"mean": "mean_fuel_l", "ratio": "ratio_to_paper_model",
                                    "rho": "spearman_rho"})
    finite = rho[np.isfinite(rho)]  # a resample of one repeated driver has no ranks
    out["rho_negative_share"] = float(np.mean(finite < 0)) if finite.size else float("nan")
    return out


def _interval_columns(boot: dict, names: dict) -> dict:
    """``{name}_low`` / ``{name}_high`` columns from bootstrap arrays (percentile, 95 %)."""
    out = {}
    for k, col in names.items():
        out[f"{col}_low"], out[f"{col}_high"] = percentile_interval(boot[k])
    return out


def interval_note(spec) -> str:
    """How the intervals of the tables were made (settings.json, the report)."""
    if not spec.bootstrap_resamples:
        return "no intervals (analysis.bootstrap_resamples = 0)"
    return (f"95 % percentile bootstrap over drivers, {spec.bootstrap_resamples} resamples: "
            "the quintic recomputed on each resample; dCor^2 on as many half-samples drawn "
            "without replacement (duplicated drivers bias it upwards); GPR R^2 / RMSE and "
            "the test "
            "RMSE / R^2 / KL resample the (observed, predicted) pairs of a fixed model; KL's "
            "interval is the bootstrap percentile interval shifted by its mean bias; mean fuel, "
            "the SUMO models' mean fuel, ratio and Spearman rho on the same resampled drivers; "
            "route numbers on one set of resampled drivers shared by every trip (no interval "
            "over the days)")


def _sensitivity(out, key, spec, seed, ranges, params, fuel, design, traffic, vehicle,
                 unit: Consumption) -> None:
    """Sobol' indices on the Saltelli design and SALib's delta on the study's drivers."""
    if design is not None and len(design):
        fuel_design = design.sort_values("driver")[unit.column].to_numpy()
        rows = sobol_indices(ranges, PARAMETERS, fuel_design, seed=seed)
        share = float(1.0 - design["kept"].mean())
        out["sobol"] += [{**key, **r, "n_base": spec.sobol_n, "drivers": int(fuel_design.size),
                          "engine": "fast", "set_aside_share": share} for r in rows]
    if spec.delta_resamples and not delta_skip_reason(fuel.size):  # the run warned (manifest)
        x = np.column_stack([params[p] for p in PARAMETERS])
        rows = delta_indices(ranges, PARAMETERS, x, fuel, seed=seed,
                             resamples=spec.delta_resamples)
        out["delta"] += [{**key, **r, "n": int(fuel.size), "resamples": spec.delta_resamples}
                         for r in rows]


def _bar(total: int, enabled: bool, name: str):
    return progress(total=total, desc=f"{name}: statistics", unit="scenario",
                    disable=not enabled)
