"""The HTML report on real (small) results folders: every figure, the paper columns, no NaN."""

import base64
import dataclasses
import io
import json
import math
import re
import shutil
import subprocess
from html import unescape
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ecosumo.analysis.kl import PSEUDOCOUNT_DEFAULT
from ecosumo.cli import main
from ecosumo.errors import InputError
from ecosumo.report import figures as F
from ecosumo.report import html as report_html
from ecosumo.report.html import write_report
from ecosumo.report.paper import (CONSISTENT, NO_PAPER, compare_dcor, compare_test,
                                  headline_rows, load_paper_results, paper_key)
from ecosumo.report.paper_sections import model_test_section
from ecosumo.report.sections import emission_compared
from ecosumo.report.toolkit import (Markup, figure_embedded, fmt, html_table, interval_text,
                                    para, value_interval, with_interval)
from ecosumo.report.uncertainty import DIGITS
from ecosumo.report.writer import Writer
from ecosumo.study.routes import a_groups, route_tables
from ecosumo.study.scenario import load_scenario
from ecosumo.study.tables import write_table
from ecosumo.study.orchestrator import run_study
from ecosumo.study.results import read_results

ROOT = Path(__file__).resolve().parent.parent
ENGINE = "fast" if (ROOT / "ecosumo" / "engines" / "fast.py").exists() else "sumo"
#: [emissions] drivers of the quick study: SUMO's models on drivers 0-14 only, fewer than the 20.
EMISSION_DRIVERS = 15

QUICK_FIGURES = [
    "fig04_speed_time_week.png", "fig05_speed_distance_week.png", "fig06_traffic_speeds.png",
    "fig07_08_envelope_local.png", "fig07_08_envelope_highway.png", "fig09_trip_distances.png",
    "fig10_11_dcor_convergence_local.png", "fig10_11_dcor_convergence_highway.png",
    "fig12_fuel_vs_max_accel.png", "fig14_test_parameters.png",
    "fig15_gpr_predicted_vs_observed.png", "fig16_test_distributions.png",
    "emissions_mean_fuel.png", "emissions_per_driver.png", "routes_fuel.png",
]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _text(page: str) -> str:
    """The visible text of the page (tags and the style sheet removed)."""
    page = re.sub(r"<style>.*?</style>", "", page, flags=re.S)
    return re.sub(r"<[^>]+>", " ", page)


@pytest.fixture(scope="module")
def quick_dir(tmp_path_factory):
    """scenarios/quick.toml with 20 training and 20 test drivers (SUMO models on the first 15)."""
    sc = load_scenario(ROOT / "scenarios" / "quick.toml")
    sc = sc.with_overrides(drivers=20, engine=ENGINE, batch_size=20,
                           emission_drivers=EMISSION_DRIVERS,
                           analysis=dataclasses.replace(sc.analysis, test_drivers=20,
                                                        dcor_resamples=49))
    out = tmp_path_factory.mktemp("quick") / "run"
    run_study(sc, out, workers=1, progress=False, report=False)
    return out


@pytest.fixture(scope="module")
def quick_report(quick_dir):
    path = write_report(quick_dir)
    return path, path.read_text(encoding="utf-8")


@pytest.mark.slow
def test_every_figure_is_written_and_shown(quick_report, quick_dir):
    path, page = quick_report
    assert path == quick_dir / "report.html"
    shown = re.findall(r'<img src="([^"]+)"', page)
    for name in QUICK_FIGURES:
        assert f"figures/{name}" in shown, name
    for src in shown:
        png = quick_dir / src
        assert png.read_bytes()[:8] == PNG_MAGIC, src
        assert png.stat().st_size > 10_000, f"{src} looks empty"  # a real plot is tens of kB


@pytest.mark.slow
def test_paper_columns_and_generated_sentences(quick_report, quick_dir):
    _, page = quick_report
    text = _text(page)
    paper = load_paper_results()
    for head in ("paper r_xy (Table 3)", "paper R² (Table 4)", "paper R² (Table 5)",
                 "paper RMSE [L]", "paper KL", "paper spread [%]"):
        assert head in text
    # the paper's own numbers are printed beside ours (Table 3 local car, the model test)
    assert fmt(paper["dcor"]["local"]["car"]["a_m_s2"]) in text
    assert fmt(paper["test"]["local"]["car"]["rmse_l"]) in text
    assert fmt(paper["test"]["local"]["car"]["kl"]) in text
    assert len(re.findall(r"Dominant parameter (agrees|disagrees)", text)) == 4  # 2 traffic x 2 vehicles
    assert "u_distance_correlation_sqr" in text
    # our numbers are the tables' numbers
    dc = pd.read_csv(quick_dir / "tables" / "dcor.csv")
    row = dc[(dc["scenario"] == "local/accord_table2") & (dc["parameter"] == "a_m_s2")].iloc[0]
    assert fmt(row["dcor"]) in text
    test = pd.read_csv(quick_dir / "tables" / "test.csv")
    assert fmt(test.iloc[0]["kl"]) in text
    assert "ecosumo run " in text and "--drivers 20" in text and "--test-drivers 20" in text


@pytest.mark.slow
def test_the_engine_is_stated_before_the_first_section(quick_report, quick_dir):
    _, page = quick_report
    top = _text(page[:page.index("<h2")])  # title, first lines and contents, before any section
    manifest = json.loads((quick_dir / "manifest.json").read_text())
    assert manifest["engine"] == ENGINE
    assert f"Engine: {ENGINE}." in top
    assert manifest["versions"]["eclipse-sumo"] in top
    assert '<p id="engine"><strong>' in page


@pytest.mark.slow
def test_emission_comparison_states_how_many_drivers(quick_report, quick_dir):
    _, page = quick_report
    text = _text(page)
    et = pd.read_csv(quick_dir / "tables" / "emissions.csv")
    drivers = pd.read_parquet(quick_dir / "drivers.parquet")
    assert f"emissions.drivers = {EMISSION_DRIVERS}" in text
    assert "<th>n</th>" in page
    fewer = 0
    for label, sub in et.groupby("scenario"):
        traffic, vehicle = label.split("/")
        kept = drivers[(drivers["traffic"] == traffic) & (drivers["vehicle"] == vehicle)
                       & drivers["kept"]]
        n = int((kept["driver"] < EMISSION_DRIVERS).sum())  # the subset's kept drivers
        assert set(sub["n"]) == {n}, label
        assert f"{label}: {n} of the {len(kept)} kept drivers compared" in text
        compared = emission_compared(kept, sub["model"])  # the drivers drawn in the scatter
        assert len(compared) == n and (compared["driver"] < EMISSION_DRIVERS).all()
        fewer += n < len(kept)
    assert fewer == len(set(et["scenario"]))  # the subset is smaller than the kept drivers everywhere


@pytest.mark.slow
def test_no_nan_printed(quick_report):
    _, page = quick_report
    assert not re.search(r"\b(nan|NaN|inf)\b", _text(page))


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
#: A person's screen: 1,280 px wide (the browser's scroll bar takes some of it).
SCREEN_PX = 1280
#: Written into the page after it has loaded: where each table ends against the body's content
#: box and how wide the document is against the window, read back from the dumped DOM.
WIDTH_PROBE = """<script>window.addEventListener('load', () => {
  const body = document.body.getBoundingClientRect();
  const right = body.right - parseFloat(getComputedStyle(document.body).paddingRight);
  const tables = [...document.querySelectorAll('table')].map(t => ({
    right: t.getBoundingClientRect().right, width: t.scrollWidth,
    head: [...t.querySelectorAll('th')].slice(0, 3).map(th => th.textContent).join(' | ')}));
  const pre = document.createElement('pre');
  pre.id = 'ecosumo-widths';
  pre.textContent = JSON.stringify({window: document.documentElement.clientWidth,
    document: document.documentElement.scrollWidth, body_right: right, tables: tables});
  document.body.appendChild(pre);
});</script>"""
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed "
                                    "(.ci/run installs it: apt-get install -y chromium)")


def _widths(page: Path, tmp_path: Path) -> dict:
    """Lay ``page`` out in headless Chromium at :data:`SCREEN_PX` and measure its tables."""
    probe = page.with_name(page.stem + ".width-probe.html")  # beside it: its figures load
    probe.write_text(page.read_text(encoding="utf-8") + WIDTH_PROBE, encoding="utf-8")
    proc = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                           f"--user-data-dir={tmp_path / 'chromium'}",
                           f"--window-size={SCREEN_PX},900", "--dump-dom", probe.as_uri()],
                          capture_output=True, text=True, timeout=180)
    probe.unlink()
    found = re.search(r'<pre id="ecosumo-widths">(.*?)</pre>', proc.stdout, re.S)
    assert found, f"Chromium wrote no measurement (exit {proc.returncode}): {proc.stderr[-2000:]}"
    return json.loads(unescape(found.group(1)))


def _assert_fits(widths: dict) -> None:
    assert SCREEN_PX - 40 < widths["window"] <= SCREEN_PX  # the window is what was asked for
    # a pixel: layout positions are fractional (the body is centred)
    wide = [t for t in widths["tables"] if t["right"] > widths["body_right"] + 1]
    assert not wide, f"tables wider than the page ({widths['body_right']:.0f} px): {wide}"
    assert widths["document"] <= widths["window"], "the page scrolls sideways"


@pytest.mark.slow
@needs_chromium
def test_no_table_of_the_report_is_wider_than_a_1280_px_screen(quick_report, quick_dir, tmp_path):
    path, page = quick_report
    widths = _widths(path, tmp_path)
    assert len(widths["tables"]) == page.count("<table>")  # every table was measured
    _assert_fits(widths)
    assert str(ROOT) not in page  # no machine path: the shipped scenario by its name
    text = unescape(_text(page))  # the emission tables still show each model's numbers
    for _, r in pd.read_csv(quick_dir / "tables" / "emissions.csv").iterrows():
        assert with_interval(r, "ratio_to_paper_model", ".3f") in text
        assert r["dcor_ranking"] in text


@pytest.mark.slow
@needs_chromium
def test_no_table_of_the_driver_page_is_wider_than_a_1280_px_screen(quick_dir, tmp_path):
    # a hand-written profile of OpenACC follower 3: a and T identified (estimate, low, high)
    given = {"a_m_s2": (1.68, 1.34, 2.44), "b_m_s2": (None, 1.0, 3.0),
             "T_s": (1.34, 1.09, 1.63), "s0_m": (None, 1.0, 3.0)}
    par = {k: {"estimate": e, "low": lo, "high": hi, "identified": e is not None,
               "why": "fit" if e is not None else "no such event"}
           for k, (e, lo, hi) in given.items()}
    errors = dict.fromkeys(("fit", "validation"),
                           {"gap_rmse_m": 2.5, "gap_nrmse": 0.094, "speed_rmse_m_s": 0.64})
    profile = tmp_path / "me.json"
    profile.write_text(json.dumps({
        "ecosumo_profile": 1, "kind": "car-following", "follower": "3", "step_s": 0.1,
        "source": str(ROOT / "ecosumo" / "data" / "carfollowing"
                      / "openacc_zalazone_2019-10-09_human_handling_part40.csv"),  # as fit writes
        "method": "hand-written for the test", "parameters": par, "errors": errors}))
    page = tmp_path / "me.html"
    assert main(["driver", "report", str(profile), str(quick_dir), "--out", str(page)]) == 0
    widths = _widths(page, tmp_path)
    assert len(widths["tables"]) >= 3  # the fit, the parameters, the advice
    _assert_fits(widths)
    text = page.read_text()
    assert str(tmp_path) not in text and str(ROOT) not in text  # the files by name
    assert "fitted on openacc_zalazone_2019-10-09_human_handling_part40.csv" in text


class _Capture(Writer):
    """The report's writer, keeping each figure (a ``Later``) instead of drawing it."""

    def __init__(self, res):
        info = report_html.vehicle_info(res)
        super().__init__(res, load_paper_results(), report_html.paper_keys(res, info), info)
        self.drawn = {}

    def figure(self, fig, name, caption):
        self.drawn[name] = fig
        return ""


@pytest.mark.slow
def test_fig16_draws_the_bins_the_kl_divergence_is_computed_on(quick_dir):
    """The stairs Fig. 16 draws are, by a hand histogram of the test predictions, eq. (23)'s P
    and Q on kl_bins equal bins over the pooled range, and they give the table's KL."""
    w = _Capture(read_results(quick_dir))
    model_test_section(w)
    later = w.drawn["fig16_test_distributions.png"]
    fig = later.function(*later.args, **later.kwargs)
    test = pd.read_csv(quick_dir / "tables" / "test.csv").drop_duplicates("scenario")
    pred = pd.read_parquet(quick_dir / "analysis" / "test_predictions.parquet")
    panels = [ax for ax in fig.axes if ax.get_visible()]
    assert sorted(ax.get_title() for ax in panels) == sorted(test["scenario"])  # one per scenario
    for ax in panels:
        r = test.set_index("scenario").loc[ax.get_title()]
        r["scenario"] = ax.get_title()
        sub = pred[pred["scenario"] == r["scenario"]]
        obs, prd = sub["observed_l"].to_numpy(), sub["predicted_l"].to_numpy()
        pooled = np.r_[obs, prd]
        edges = np.linspace(pooled.min(), pooled.max(), int(r["kl_bins"]) + 1)
        hand = []
        for x in (obs, prd):  # counts plus the pseudo-count, normalised
            counts = np.histogram(x, bins=edges)[0] + PSEUDOCOUNT_DEFAULT
            hand.append(counts / counts.sum())
        (p_drawn, p_edges, _), (q_drawn, q_edges, _) = (s.get_data() for s in ax.patches[:2])
        # 1e-12: the same sums in another order (the edges to 1e-12 of the fuel range)
        np.testing.assert_allclose(p_edges, edges, rtol=1e-12)
        np.testing.assert_allclose(q_edges, edges, rtol=1e-12)
        np.testing.assert_allclose(p_drawn, hand[0], rtol=1e-12)
        np.testing.assert_allclose(q_drawn, hand[1], rtol=1e-12)
        kl = float(np.sum(hand[0] * np.log(hand[0] / hand[1])))  # eq. (23) by hand
        assert kl == pytest.approx(r["kl"], rel=1e-10)  # summation order only


@pytest.fixture(scope="module")
def week_dir(tmp_path_factory):
    """A week-type study: three commute trips (one without a kind), no test set, no SUMO models."""
    sc = load_scenario(ROOT / "scenarios" / "week.toml")
    traffic = sc.traffic[:2] + (dataclasses.replace(sc.traffic[2], kind=""),)
    sc = sc.with_overrides(drivers=12, engine=ENGINE, batch_size=12, traffic=traffic,
                           compare_emissions=False,
                           analysis=dataclasses.replace(sc.analysis, dcor_resamples=49))
    out = tmp_path_factory.mktemp("week") / "run"
    run_study(sc, out, workers=1, progress=False, report=False)
    return out


@pytest.mark.slow
def test_week_type_study_renders(week_dir):
    page = write_report(week_dir).read_text(encoding="utf-8")
    text = _text(page)
    shown = set(re.findall(r'<img src="figures/([^"]+)"', page))
    assert {"routes_fuel.png", "fig12_fuel_vs_max_accel.png", "fig04_speed_time_week.png"} <= shown
    # one envelope per traffic: the fixture's three trips
    assert len([s for s in shown if s.startswith("fig07_08_envelope_")]) == 3
    assert not any(s.startswith(("fig14", "fig15", "fig16", "emissions_")) for s in shown)
    assert "No test population" in text and "No SUMO emission-model comparison" in text
    assert "Which route, which behaviour" in text and "best a-group" in text
    routes = pd.read_csv(week_dir / "tables" / "routes.csv")  # the report prints the table's
    assert len(routes) == 6  # 3 trips x 2 vehicles of week.toml
    for _, r in routes.iterrows():
        assert fmt(r["mean_fuel_l"]) in text and fmt(r["worst_over_best_pct"]) in text
    assert NO_PAPER in text  # the traffic without a kind has no paper column
    assert not re.search(r"\b(nan|NaN|inf)\b", text)


def test_not_a_results_folder(tmp_path):
    with pytest.raises(InputError, match="manifest.json"):
        write_report(tmp_path)


def test_paper_key():
    assert paper_key("local", "passenger_car") == ("local", "car")
    assert paper_key("Highway", "light_duty_truck") == ("highway", "truck")
    assert paper_key("", "passenger_car") is None
    assert paper_key("urban", "passenger_car") is None
    assert paper_key("local", "bus") is None


def test_compare_dcor_on_the_papers_own_numbers():
    paper = load_paper_results()
    ours = paper["dcor"]["local"]["car"]
    p_values = {p: (0.001 if p in paper["significant"]["local"] else 0.5) for p in ours}
    s = compare_dcor(ours, p_values, 0.05, ours, paper["significant"]["local"])
    assert "Dominant parameter agrees" in s and "full order agrees" in s
    assert "significant set agrees" in s and "holds in ours" in s
    swapped = dict(ours, a_m_s2=0.001, T_s=0.5)
    s = compare_dcor(swapped, p_values, 0.05, ours, paper["significant"]["local"])
    assert "Dominant parameter disagrees" in s and "full order differs" in s
    assert NO_PAPER in compare_dcor(ours, p_values, 0.05, None, None)


def test_compare_test_on_the_papers_own_numbers():
    paper = load_paper_results()["test"]["local"]["car"]
    row = pd.Series({"rmse_l": paper["rmse_l"], "kl": paper["kl"]})
    s = compare_test("local/accord", row, paper, 30)
    assert "(×1.00)" in s and "(equal)" in s and "30 equal bins" in s
    assert "reports its model test only" in compare_test("local/f150", row, None, 30)


def test_a_groups_are_deciles_of_a():
    a = np.linspace(0.2, 2.0, 100)[::-1]  # given in decreasing a: the groups sort it
    fuel = 1.0 + (a - 0.65) ** 2
    g = a_groups(a, fuel)
    assert len(g) == 10 and (g["drivers"] == 10).all()  # 100 drivers in 10 equal groups
    a_up, fuel_up = a[::-1], fuel[::-1]
    for k, row in g.iterrows():  # group k: the k-th ten drivers by a, by hand
        assert (row["a_min_m_s2"], row["a_max_m_s2"]) == (a_up[10 * k], a_up[10 * k + 9])
        assert row["mean_fuel_l"] == pytest.approx(fuel_up[10 * k:10 * k + 10].mean(), rel=1e-15)
    assert len(a_groups(a[:7], fuel[:7])) == 7  # fewer drivers than groups: one each


def test_route_tables_by_hand():
    """Two trips of one kind: the day-to-day spread of their mean fuel against the drivers'."""
    rows = []
    for traffic, fuels in (("mon", [1.0, 1.2, 1.1]), ("tue", [1.3, 1.5, 1.4])):
        for i, f in enumerate(fuels):
            rows.append({"traffic": traffic, "kind": "local", "vehicle": "car", "driver": i,
                         "kept": True, "a_m_s2": 0.5 + i, "fuel_l": f, "distance_m": 10_000.0,
                         "leader_distance_m": 10_000.0})
    rows.append({**rows[0], "driver": 9, "kept": False, "fuel_l": 99.0})  # set aside: not counted
    t = route_tables(pd.DataFrame(rows))
    routes = t["routes"].set_index("traffic")
    assert routes.loc["mon", "mean_fuel_l"] == pytest.approx(1.1)
    assert routes.loc["mon", "driver_spread_pct"] == pytest.approx(20.0)  # 1.2 / 1.0
    assert routes.loc["tue", "mean_l_per_100km"] == pytest.approx(14.0)  # 1.4 L per 10 km
    # three kept drivers on "mon": three a-groups of one, the dearest is the 1.2 L driver
    assert routes.loc["mon", "worst_mean_fuel_l"] == 1.2 and routes.loc["mon", "a_groups"] == 3
    spread = t["route_spread"].iloc[0]
    assert (spread["lowest_trip"], spread["highest_trip"]) == ("mon", "tue")
    assert spread["day_to_day_pct"] == pytest.approx((1.4 - 1.1) / 1.1 * 100)
    # median of 20 % (mon) and 1.5 / 1.3 - 1 = 15.4 % (tue)
    assert spread["driver_to_driver_median_pct"] == pytest.approx((20.0 + 0.2 / 1.3 * 100) / 2)


def test_fmt_never_prints_nan():
    assert fmt(float("nan")) == "—" and fmt(None) == "—" and fmt(math.inf) == "—"
    assert fmt(13960.3) == "13960" and fmt(-0.0008) == "−0.0008" and fmt(True) == "yes"


def test_headline_rows_state_the_interval_and_say_lower_only_outside_it():
    # QA F-RPT-2's row of tables/quintic.csv (tiny.toml, local car): spread 4.279 [2.453, 5.607] %
    q = pd.Series({"spread_pct": 4.279, "spread_pct_low": 2.453, "spread_pct_high": 5.607})
    t = pd.Series({"rmse_l": 0.0043, "rmse_l_low": 0.0030, "rmse_l_high": 0.0050,
                   "kl": 0.30, "kl_low": 0.20, "kl_high": 0.40})
    rows = headline_rows("local/accord", q, t, load_paper_results(), ("local", "car"))
    spread, rmse, kl = rows
    assert spread[2] == "4.279 [2.453, 5.607]" and spread[3] == 14
    # by hand: 14 - 5.607 = 8.393 and 14 - 2.453 = 11.547 points, the interval lies below 14
    assert spread[4] == "ours lower by 9.7 [8.4, 11.5] points"
    # the paper's 0.0043 L is inside [0.0030, 0.0050]: a ratio with its interval, no verdict
    assert rmse[4] == f"ours ×1.00 [0.70, 1.16]; {CONSISTENT}"  # 0.0030 / 0.0043 = 0.698
    assert kl[2] == "0.3 [0.2, 0.4]" and kl[4].startswith("ours higher")  # 0.0823 < 0.20
    inside = pd.Series({"spread_pct": 12.0, "spread_pct_low": 9.0, "spread_pct_high": 16.0})
    assert headline_rows("local/accord", inside, None, load_paper_results(),
                         ("local", "car"))[0][4] == CONSISTENT
    bare = pd.Series({"spread_pct": 12.0})  # an older table without intervals: the value alone
    assert headline_rows("local/accord", bare, None, load_paper_results(),
                         ("local", "car"))[0][2:] == ["12", 14, "ours lower by 2.0 points"]


@pytest.mark.slow
def test_the_headline_table_prints_the_csvs_interval(quick_report, quick_dir):
    _, page = quick_report
    q = pd.read_csv(quick_dir / "tables" / "quintic.csv")
    r = q[q["scenario"] == "local/accord_table2"].iloc[0]
    cell = f"<td>{fmt(r['spread_pct'])} [{fmt(r['spread_pct_low'])}, {fmt(r['spread_pct_high'])}]</td>"
    headline = page[page.index('id="headline"'):]
    assert cell in headline[:headline.index("<h2")]


def test_a_table_without_rows_is_not_written(tmp_path):
    path = tmp_path / "sobol.csv"
    path.write_text("\n")  # what an earlier version wrote: no header, pandas cannot read it
    assert not write_table(path, pd.DataFrame()) and not path.exists()
    frame = pd.DataFrame({"scenario": ["local/a"], "S1": [0.5]})
    assert write_table(path, frame)
    pd.testing.assert_frame_equal(pd.read_csv(path), frame)


@pytest.mark.slow
def test_every_written_table_reads_back_with_rows(quick_dir):
    settings = json.loads((quick_dir / "analysis" / "settings.json").read_text())
    left_out = settings["tables_without_rows"]
    assert {"sobol", "delta"} <= set(left_out)  # quick.toml computes neither (QA F-TBL-1)
    for name in left_out:
        assert not (quick_dir / "tables" / f"{name}.csv").exists(), name
    for path in (quick_dir / "tables").glob("*.csv"):
        assert len(pd.read_csv(path)) > 0, path.name
    assert {p.stem for p in (quick_dir / "tables").glob("*.csv")} == set(settings["tables"])


def test_a_figure_is_replaced_whole(tmp_path):
    # QA on issue 12 (then the driver page's pictures, now every figure of the report): a kill
    # or a full disk mid-write must not leave half a PNG. A reader that opened the old file
    # before the new one was written still reads it whole (a rewrite in place truncates the
    # inode that reader holds), and no temporary file stays behind.
    png = tmp_path / "fig.png"

    def picture(width_in):
        fig = F.new_figure(figsize=(width_in, 2))
        fig.subplots().plot([0, 1], [0, 1])
        F.save_png(fig, png)

    picture(3)
    with open(png, "rb") as reader:
        picture(6)
        held = reader.read()
    now = png.read_bytes()
    # PNG: signature, then the IHDR chunk whose first field is the width in pixels (F.DPI)
    assert held[:8] == now[:8] == PNG_MAGIC
    assert int.from_bytes(held[16:20], "big") == 3 * F.DPI
    assert int.from_bytes(now[16:20], "big") == 6 * F.DPI
    assert held.endswith(b"IEND\xaeB`\x82") and now.endswith(b"IEND\xaeB`\x82")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig.png"]


def test_a_png_decodes_to_the_pixels_drawn():
    # encode_png writes the PNG itself (Up filter, zlib; issue 22): Pillow, an independent
    # decoder, must read back every pixel, the channels and the resolution, for a figure (opaque:
    # RGB), the same with transparency (RGBA) and random pixels (the filter's differences wrap
    # around modulo 256 everywhere).
    from PIL import Image

    fig = F.new_figure(figsize=(3, 2))
    ax = fig.subplots()
    ax.plot([0, 1], [0, 1])
    ax.set_title("a title")
    fig.canvas.draw()
    drawn = np.asarray(fig.canvas.buffer_rgba()).copy()
    see_through = drawn.copy()
    see_through[:10, :20, 3] = 128
    noise = np.random.default_rng(22).integers(0, 256, (7, 5, 4), dtype=np.uint8)
    for rgba, mode in ((drawn, "RGB"), (see_through, "RGBA"), (noise, "RGBA")):
        png = F.encode_png(rgba)
        assert png[:8] == PNG_MAGIC
        with Image.open(io.BytesIO(png)) as image:
            image.load()  # checks every chunk's CRC and the zlib stream
            assert image.mode == mode and image.size == (rgba.shape[1], rgba.shape[0])
            np.testing.assert_array_equal(np.asarray(image), rgba[..., :3] if mode == "RGB"
                                          else rgba)
            # pHYs holds whole pixels per metre: 4331 for 110 dpi is 110.007 dpi
            assert image.info["dpi"] == pytest.approx((F.DPI, F.DPI), abs=0.01)


def test_one_interval_formatter_for_every_table():
    # paper.py's with_interval (4 digits) and uncertainty.py's (3 digits) are one function; each
    # table asks for the digits it printed before (QA F-RPT-2's spread row of tables/quintic.csv)
    row = pd.Series({"spread_pct": 4.2789, "spread_pct_low": 2.4531, "spread_pct_high": 5.6071})
    assert with_interval(row, "spread_pct") == "4.279 [2.453, 5.607]"
    assert with_interval(row, "spread_pct", DIGITS) == "4.28 [2.45, 5.61]"
    assert value_interval(-0.5, -1.25, 0.25, ".2f") == "−0.50 [−1.25, 0.25]"  # a true minus
    # no interval, or half of one, or a NaN end: the value alone; no value: a dash
    assert with_interval({"x": 2.5}, "x") == "2.5"
    assert with_interval({"x": 2.5, "x_low": float("nan"), "x_high": 3.0}, "x") == "2.5"
    assert with_interval({"x": 2.5, "x_low": 2.0}, "x") == "2.5"
    assert with_interval({}, "x") == "—"
    assert interval_text("1.34", "2.44") == "[1.34, 2.44]"  # ends already rounded: kept as text


def test_a_table_escapes_text_but_not_markup():
    cells = html_table(["a<b", "check"], [["x & y", Markup("<span class='ok'>checked</span>")]],
                       left=(0,))
    assert "<th class='left'>a&lt;b</th><th>check</th>" in cells
    assert "<td class='left'>x &amp; y</td><td><span class='ok'>checked</span></td>" in cells
    assert para("a < b", "note") == "<p class='note'>a &lt; b</p>" and para("x") == "<p>x</p>"


def test_an_embedded_figure_is_the_png_inside_the_page():
    fig = F.new_figure(figsize=(2, 1))
    fig.subplots().plot([0, 1], [1, 0])
    img = figure_embedded(fig, 'a "quoted" picture')
    src = re.fullmatch(r'<img src="data:image/png;base64,([A-Za-z0-9+/=]+)" '
                       r'alt="a &quot;quoted&quot; picture">', img)
    assert src is not None, img[:80]
    png = base64.b64decode(src.group(1))
    assert png == F.png_bytes(fig)  # the same drawing as a figure file of the report
    assert png[:8] == PNG_MAGIC and int.from_bytes(png[16:20], "big") == 2 * F.DPI


@pytest.mark.slow
def test_forked_figure_workers_draw_the_pictures_this_process_draws(quick_dir, tmp_path,
                                                                    monkeypatch):
    """``ecosumo report``'s own pool forks its workers from the report's process (they inherit
    its modules; the test process may hold other threads, so can_fork is pinned as in the CLI's
    one-thread process): every figure is the same PNG, byte for byte, as drawn in-process."""
    import shutil

    from ecosumo.report import html

    monkeypatch.setattr("ecosumo.study.pool.can_fork", lambda: True)
    pools = []
    figure_pool = html._figure_pool
    monkeypatch.setattr(html, "_figure_pool", lambda n: pools.append(figure_pool(n)) or pools[-1])
    drawn = {}
    for workers in (1, 2):
        folder = tmp_path / f"w{workers}"
        shutil.copytree(quick_dir, folder)
        shutil.rmtree(folder / "figures", ignore_errors=True)
        write_report(folder, workers=workers)
        drawn[workers] = {p.name: p.read_bytes() for p in (folder / "figures").glob("*.png")}
    assert pools[0] is None and pools[1].forked is True  # 1: in this process; 2: forked
    assert drawn[1] and drawn[1].keys() == drawn[2].keys()
    for name in drawn[1]:
        assert drawn[1][name] == drawn[2][name], name
