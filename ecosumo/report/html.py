"""The HTML report of a results folder: every table and figure, the paper's numbers beside ours.

:func:`write_report` reads only the results folder, through
:func:`ecosumo.study.results.read_results` (the resolved scenario, the drivers tables, envelopes,
tables, analysis files), plus the trace files the scenario names, and writes ``DIR/figures/*.png``
and ``DIR/report.html`` (figures referenced relatively, tables as HTML). The paper's numbers come
from ``data/paper_results.toml``; every sentence comparing them with ours is generated from the
numbers, never tuned (both in :mod:`ecosumo.report.paper`). The sections are written in
:mod:`ecosumo.report.sections`, :mod:`~ecosumo.report.paper_sections` and
:mod:`~ecosumo.report.uncertainty` with the toolkit of :mod:`ecosumo.report.toolkit` (shared with
the driver's page); plotting lives in :mod:`ecosumo.report.figures`.
"""

from __future__ import annotations

import html
import os
from pathlib import Path

from ecosumo.atomic import write_text
from ecosumo.errors import InputError
from ecosumo.report import figures as F
from ecosumo.report import paper_sections, sections, uncertainty
from ecosumo.report.paper import load_paper_results, paper_key
from ecosumo.report.sections import engine_statement
from ecosumo.report.toolkit import document
from ecosumo.report.writer import Writer
from ecosumo.study.pool import WorkerPool
from ecosumo.study.results import Results, read_results
from ecosumo.vehicles.catalog import load_vehicles

#: At most this many processes draw the report's figures (15 figures: more buy little).
MAX_FIGURE_WORKERS = 4


# --- what the report reads beside the study ----------------------------------------------------


def vehicle_info(res: Results) -> dict[str, dict]:
    """Each vehicle's kind, description and the source of its coefficients (the catalogue's; a
    vehicle no longer in it is said so)."""
    try:
        catalogue = load_vehicles()
    except InputError:
        catalogue = {}
    out = {}
    for v in res.scenario.vehicles:
        veh = catalogue.get(v)
        out[v] = {"kind": veh.kind if veh else "", "description": veh.description if veh
                  else "(not in data/vehicles.toml)",
                  "coefficients": veh.coefficients_from if veh else "",
                  "electric": bool(veh and veh.is_electric)}
    return out


def paper_keys(res: Results, info: dict[str, dict]) -> dict:
    """Each scenario's column of the paper's tables: "traffic/vehicle" -> (kind, category);
    None for an electric car (the paper's cars burn petrol: no counterpart in kWh)."""
    kinds = {t.name: t.kind for t in res.scenario.traffic}
    return {label: None if info[v].get("electric") else paper_key(kinds[traffic], info[v]["kind"])
            for label, traffic, v in res.scenario_labels()}


#: The report's sections in order: (anchor, title, the function writing it from a Writer).
SECTIONS = (
    ("run", "Run", sections.run_section),
    ("headline", "The paper's headline numbers and ours", paper_sections.headline_section),
    ("traffic", "Traffic (Figs. 4-6)", sections.traffic_section),
    ("requirement", "Equal travel time and distance, collisions (Fig. 9)",
     sections.requirement_section),
    ("envelopes", "Speed of all drivers (Figs. 7-8)", sections.envelopes_section),
    ("dcor", "Distance correlation (Table 3, Figs. 10-11)", paper_sections.dcor_section),
    ("quintic", "Fuel against maximum acceleration (Fig. 12, Table 4)",
     paper_sections.quintic_section),
    ("gpr", "GPR cross-validation (Table 5)", paper_sections.gpr_section),
    ("test", "Model test (Figs. 14-16)", paper_sections.model_test_section),
    ("intervals", "Intervals and replicates", uncertainty.intervals_section),
    ("kernels", "GPR: the paper's isotropic kernel and ARD", uncertainty.kernels_section),
    ("sensitivity", "Variance-based sensitivity (Sobol', delta)", uncertainty.sensitivity_section),
    ("emissions", "SUMO's emission models", sections.emissions_section),
    ("routes", "Which route, which behaviour", sections.routes_section),
)


def _figure_pool(workers: int | None):
    """Worker processes that draw the figures (None for one worker: draw in this process).

    On Linux forked from this process at the first figure, after it imported matplotlib
    (``WorkerPool(inherit=True)``): they inherit the results' modules instead of importing
    them each: ``ecosumo report`` on a paper.toml folder 4.59 -> 3.76 s wall, 8.21 -> 6.33
    CPU-s against spawned workers (``benchmarks/bench_report.py DIR --before REV --cli``, the
    smallest of 4 alternating runs; issue 22). Elsewhere, or when another thread runs, spawned
    now, importing matplotlib while this process reads the results.
    """
    if workers is None:
        workers = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (
            os.cpu_count() or 1)
    workers = max(1, min(int(workers), MAX_FIGURE_WORKERS))
    if workers == 1:
        return None
    return WorkerPool(workers, prepare=F.warm_up, start=True, inherit=True)


def write_report(out_dir: Path, *, workers: int | None = None, pool=None) -> Path:
    """Write ``out_dir/figures/*.png`` and ``out_dir/report.html`` from a results folder.

    Parameters
    ----------
    out_dir : path
        A results folder of :func:`ecosumo.study.orchestrator.run_study`.
    workers : int, optional
        Processes drawing the figures in parallel (default: one per core, at most
        ``MAX_FIGURE_WORKERS``; 1 draws them in this process).
    pool : optional
        Worker processes to draw them on instead (the study's ``WorkerPool``, which the
        orchestrator hands in: no pool of the report's own is started; issue 22).

    Returns
    -------
    Path
        ``out_dir/report.html``.
    """
    own = pool is None
    if own:
        pool = _figure_pool(workers)
    else:
        for _ in range(pool.workers):
            pool.submit(F.warm_up)
    ok = False
    try:
        res = read_results(out_dir)  # refuses a failed, interrupted or unreadable run
        info = vehicle_info(res)
        w = Writer(res, load_paper_results(), paper_keys(res, info), info, pool)
        body = []
        for anchor, title, section in SECTIONS:
            body.append(f'<h2 id="{anchor}">{html.escape(title)}</h2>{section(w)}')
        for done in w.pending:
            done.result()  # a figure that failed to draw fails the report
        ok = True
    finally:
        if own and pool is not None:
            pool.close(ok=ok)
    toc = "".join(f'<li><a href="#{a}">{html.escape(t)}</a></li>' for a, t, _ in SECTIONS)
    name = html.escape(res.scenario.name)
    page = document(f"ecosumo: {res.scenario.name}", (
        f"<h1>ecosumo report: {name}</h1>"
        f'<p id="engine"><strong>{html.escape(engine_statement(res))}</strong></p>'
        "<p>Reproduction and extension of Ma &amp; Wang, 'Personalized Driving Behaviors and "
        "Fuel Economy over Realistic Commute Traffic'. Paper numbers from "
        f"data/paper_results.toml.</p><ul>{toc}</ul>{''.join(body)}"))
    return write_text(res.path / "report.html", page)
