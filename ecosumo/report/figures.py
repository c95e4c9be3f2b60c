"""The report's figures: one function per paper figure, arrays in, a matplotlib ``Figure`` out.

Nothing here reads result files or decides what to plot; the report's sections
(:mod:`ecosumo.report.sections` and its neighbours) gather the data and hand each figure over as
a :class:`Later` (the function and its arguments), which :func:`render` draws and saves, in the
report's worker processes. Figures are built with ``matplotlib.figure.Figure`` (or
:func:`new_figure`) and rendered by the Agg canvas (:func:`png_bytes`, :func:`save_png`), so no
window opens and no global pyplot state is touched; the driver's page draws its pictures the same
way. matplotlib is imported only where a figure is drawn, so the process that writes the HTML
never loads it. Speeds are drawn in m/s, distances in km, fuel in L (an electric car's battery
energy in kWh: a panel's ``unit``, :func:`said`).
"""

from __future__ import annotations

import math
import os
import struct
import zlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ecosumo.atomic import atomic_file
from ecosumo.drivers import SHORT_NAMES
from ecosumo.study.consumption import UNITS

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

#: Axis labels of the four IDM parameters (Table 1), with units.
PARAMETER_LABELS = {"a_m_s2": "max. acceleration a [m/s²]", "b_m_s2": "desired deceleration b [m/s²]",
                    "T_s": "time headway T [s]", "s0_m": "jam distance s0 [m]"}
#: Line colour of each traffic kind (other kinds: grey).
KIND_COLOURS = {"local": "tab:orange", "highway": "tab:blue"}
#: Resolution of the saved PNGs [dots per inch].
DPI = 110
M_PER_KM = 1000.0


def new_figure(**kwargs) -> Figure:
    """``matplotlib.figure.Figure(**kwargs)`` on the Agg canvas, so that ``fig.canvas.draw()``
    lays it out and renders it as :func:`png_bytes` will (the bare canvas of a ``Figure``
    draws nothing, so its legends and layout would stay where they were first put)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # matplotlib: only to draw
    from matplotlib.figure import Figure  # matplotlib: only to draw

    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig


def png_bytes(fig: Figure) -> bytes:
    """Render ``fig`` with the Agg canvas into a PNG, drawing it once.

    ``Figure.savefig`` draws a figure with a layout engine twice (a pass without output to lay
    it out, then the real one); one ``canvas.draw()`` lays out and renders in the same pass, and
    its buffer is the same image, pixel for pixel (checked on every figure of a paper.toml
    report), for about 17 % less time. Text is drawn with :data:`TEXT_HINTING`; the pixels are
    encoded by :func:`encode_png`.
    """
    import matplotlib  # matplotlib: only to draw
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # matplotlib: only to draw

    fig.set_dpi(DPI)
    canvas = FigureCanvasAgg(fig)
    with matplotlib.rc_context({"text.hinting": TEXT_HINTING}):
        canvas.draw()
    return encode_png(np.asarray(canvas.buffer_rgba()))


#: FreeType hinting of the figures' text: none. Unhinted glyphs are drawn about 11 % faster
#: (build, draw and PNG of a paper.toml report's 16 figures, interleaved runs, issue 22); they
#: look the same at 110 dpi, their outlines a little softer, a line of text up to a few pixels
#: wider or narrower (matplotlib's default, FreeType's own hinting, snaps outlines to pixels).
TEXT_HINTING = "no_hinting"


#: zlib level of the PNGs: 3 of 9 compresses a paper.toml report's 16 figures in 0.4 of the
#: time of level 6, the files 7 % larger (measured for issue 22: benchmarks/bench_report.py).
PNG_COMPRESS_LEVEL = 3
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
M_PER_INCH = 0.0254


def encode_png(rgba: np.ndarray) -> bytes:
    """An Agg buffer (rows x columns x RGBA, uint8) as PNG bytes, at :data:`DPI`.

    An opaque image (every figure on its white background) is written as 8-bit RGB: the same
    pixels in three quarters of the data; one with any transparency keeps its alpha channel
    (RGBA). Every row is filtered with the PNG "Up" filter (each byte minus the one above it,
    modulo 256: one numpy subtraction) and the whole compressed by zlib at
    :data:`PNG_COMPRESS_LEVEL`; the pHYs chunk says the resolution. Pillow, which imsave used,
    tries the five filters on every row and keeps the best: 0.32 of its 0.41 CPU-s for the 16
    figures of a paper.toml report went to that choice, against 0.19 s for the whole of this
    at 1 % larger files (issue 22). tests/test_report.py decodes the result with Pillow.
    """
    opaque = bool((rgba[..., 3] == 255).all())
    pixels = np.ascontiguousarray(rgba[..., :3] if opaque else rgba, dtype=np.uint8)
    height, width, channels = pixels.shape
    rows = pixels.reshape(height, width * channels)
    filtered = np.empty((height, rows.shape[1] + 1), np.uint8)
    filtered[:, 0] = 2  # filter type 2, Up; the first row's "above" is zeros
    filtered[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=filtered[1:, 1:])  # uint8: modulo 256, as PNG wants
    per_m = round(DPI / M_PER_INCH)
    chunks = ((b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2 if opaque else 6, 0, 0, 0)),
              (b"pHYs", struct.pack(">IIB", per_m, per_m, 1)),  # 1: pixels per metre
              (b"IDAT", zlib.compress(filtered.tobytes(), PNG_COMPRESS_LEVEL)),
              (b"IEND", b""))
    return PNG_SIGNATURE + b"".join(struct.pack(">I", len(data)) + kind + data
                                    + struct.pack(">I", zlib.crc32(kind + data))
                                    for kind, data in chunks)


def save_png(fig: Figure, path: str | os.PathLike) -> None:
    """:func:`png_bytes` of ``fig`` written to ``path`` atomically (:func:`ecosumo.atomic.atomic_file`:
    a figure is never half a PNG)."""
    png = png_bytes(fig)
    with atomic_file(path) as fh:
        fh.write(png)


@dataclass(frozen=True)
class Later:
    """A figure to draw later, perhaps in another process: ``function(*args, **kwargs)`` returns
    the ``Figure`` (a module-level function, so the whole is picklable)."""

    function: Callable[..., Figure]
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)


def later(function: Callable[..., Figure], *args, **kwargs) -> Later:
    """``function(*args, **kwargs)`` as a :class:`Later`."""
    return Later(function, args, kwargs)


def render(figure: Figure | Later, path: str | os.PathLike) -> str:
    """Draw ``figure`` (a ``Figure``, or a :class:`Later` to build first) into the PNG ``path``."""
    fig = figure.function(*figure.args, **figure.kwargs) if isinstance(figure, Later) else figure
    save_png(fig, path)
    return os.fspath(path)


def warm_up() -> None:
    """Import what drawing needs (run once per worker process while the report gathers data)."""
    import matplotlib.backends.backend_agg  # noqa: F401 (matplotlib: only where figures are drawn)
    import matplotlib.figure  # noqa: F401 (matplotlib: only where figures are drawn)


#: Fixed margins of a panel grid [in]: the y label and tick labels (left), the x label and tick
#: labels (bottom), each panel's title, and the figure's title (top). Laying a figure out by
#: these costs nothing; matplotlib's constrained layout measures every text first (31 % of the
#: drawing time of a paper.toml report's figures, measured for issue 9: docs/architecture.md).
MARGIN_LEFT_IN, MARGIN_RIGHT_IN, MARGIN_BOTTOM_IN = 0.8, 0.25, 0.6
MARGIN_PANEL_TITLE_IN, MARGIN_FIGURE_TITLE_IN = 0.35, 0.45


def _grid(n: int, ncols: int, *, panel_w: float = 5.0, panel_h: float = 3.4,
          title: str = "", sharex: bool = False, constrained: bool = False):
    """A figure with ``n`` panels on ``ncols`` columns (unused panels hidden); flat axes list.

    Laid out with the fixed margins above, or by matplotlib's constrained layout if
    ``constrained`` (for content outside the panels, such as a legend below them).
    """
    from matplotlib.figure import Figure  # matplotlib: only to draw

    ncols = max(1, min(ncols, n))
    nrows = max(1, math.ceil(n / ncols))
    width_in, height_in = panel_w * ncols, panel_h * nrows + 0.6
    fig = Figure(figsize=(width_in, height_in), constrained_layout=constrained)
    if not constrained:
        top_in = MARGIN_FIGURE_TITLE_IN + MARGIN_PANEL_TITLE_IN
        gap_w, gap_h = MARGIN_LEFT_IN + MARGIN_RIGHT_IN, MARGIN_BOTTOM_IN + MARGIN_PANEL_TITLE_IN
        axes_w = (width_in - gap_w - (ncols - 1) * gap_w) / ncols
        axes_h = (height_in - top_in - MARGIN_BOTTOM_IN - (nrows - 1) * gap_h) / nrows
        fig.subplots_adjust(left=MARGIN_LEFT_IN / width_in, right=1 - MARGIN_RIGHT_IN / width_in,
                            bottom=MARGIN_BOTTOM_IN / height_in, top=1 - top_in / height_in,
                            wspace=gap_w / axes_w, hspace=gap_h / axes_h)
    axes = np.atleast_1d(fig.subplots(nrows, ncols, squeeze=False, sharex=sharex)).ravel()
    for ax in axes[n:]:
        ax.set_visible(False)
    if title:
        fig.suptitle(title)
    return fig, list(axes[:n])


def _title(ax, text: str, **kwargs) -> None:
    """``ax.set_title(text, **kwargs)`` at the height matplotlib gives it, 1.0 (the panel's top,
    plus its pad), stated rather than searched for.

    Without ``y`` matplotlib looks at every draw whether tick labels above the panel (none here:
    the x ticks are at the bottom) or the y axis's offset text push the title up, measuring every
    y tick label once more for each title: 14 % of the drawing time of a paper.toml report's
    figures, which come out pixel for pixel the same with ``y`` given (issue 22). (An offset
    text, "1e-5" above a y axis whose values span far less than their size, is not avoided.)
    """
    ax.set_title(text, y=1.0, **kwargs)


def speed_panels(panels: Mapping[str, Sequence[tuple[str, np.ndarray, np.ndarray]]], *,
                 x_label: str, title: str) -> Figure:
    """Figs. 4-5: speed against time or distance, one panel per group of traces.

    Parameters
    ----------
    panels : mapping of panel title to list of (label, x, speed_m_s)
        x in the unit of ``x_label`` (s or km), speed [m/s].
    """
    fig, axes = _grid(len(panels), 1, panel_w=11.0, panel_h=3.6, title=title)
    for ax, (name, lines) in zip(axes, panels.items()):
        for label, x, v in lines:
            ax.plot(x, v, lw=0.8, label=label)
        _title(ax, name)
        ax.set_xlabel(x_label)
        ax.set_ylabel("speed [m/s]")
        ax.grid(alpha=0.3)
        if 0 < len(lines) <= 12:
            ax.legend(fontsize="small", ncol=2, loc="upper right")
    return fig


def traffic_comparison(traces: Sequence[tuple[str, str, np.ndarray, np.ndarray, np.ndarray]], *,
                       title: str) -> Figure:
    """Fig. 6: the leader speed of every traffic against time (top) and distance (bottom).

    Parameters
    ----------
    traces : list of (label, kind, time_s, speed_m_s, distance_m)
    """
    fig, (ax_t, ax_d) = _grid(2, 1, panel_w=11.0, panel_h=3.6, title=title)
    styles = ("-", "--", ":", "-.")
    seen: dict[str, int] = {}
    for label, kind, t, v, d in traces:
        k = seen.get(kind, 0)
        seen[kind] = k + 1
        colour = KIND_COLOURS.get(kind, f"C{(len(seen) + 1) % 10}")
        style = dict(color=colour, ls=styles[k % len(styles)], lw=0.9,
                     label=f"{label} ({kind})" if kind else label)
        ax_t.plot(t, v, **style)
        ax_d.plot(d / M_PER_KM, v, **style)
    ax_t.set_xlabel("time [s]")
    ax_d.set_xlabel("distance [km]")
    for ax in (ax_t, ax_d):
        ax.set_ylabel("speed [m/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small", ncol=2, loc="upper right")
    return fig


def envelope(time_s: np.ndarray, v_min: np.ndarray, v_max: np.ndarray, v_mean: np.ndarray,
             leader_speed_m_s: np.ndarray, samples: Sequence[tuple[str, np.ndarray]], *,
             title: str) -> Figure:
    """Figs. 7-8: all drivers' speed range (grey), their mean, a few drivers, the leader (red)."""
    fig, (ax,) = _grid(1, 1, panel_w=11.0, panel_h=4.2, title=title)
    ax.fill_between(time_s, v_min, v_max, color="0.6", alpha=0.5, lw=0,
                    label="range of all drivers (min-max)")
    ax.plot(time_s, v_mean, color="k", lw=0.8, label="mean of all drivers")
    for i, (label, v) in enumerate(samples):
        ax.plot(time_s, v, lw=0.6, color=f"C{(i + 2) % 10}", alpha=0.9, label=label)
    ax.plot(time_s, leader_speed_m_s, color="red", lw=1.0, label="leader (traffic trace)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("speed [m/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", ncol=2, loc="upper right")
    return fig


def trip_distances(panels: Sequence[dict], *, title: str, ncols: int = 2) -> Figure:
    """Fig. 9: histogram of each driver's trip distance minus the leader's, kept and set aside.

    Each panel dict: ``title``, ``distance_m`` (array), ``kept`` (bool array),
    ``leader_m`` (float), ``tolerance_pct`` (float). The requirement's band is drawn where it
    falls inside the plotted range and written in the legend.
    """
    fig, axes = _grid(len(panels), ncols, panel_w=5.5, title=title)
    for ax, p in zip(axes, panels):
        dev = np.asarray(p["distance_m"], float) - p["leader_m"]
        kept = np.asarray(p["kept"], bool)
        tol = p["leader_m"] * p["tolerance_pct"] / 100.0
        lo, hi = float(dev.min()), float(dev.max())
        if hi - lo < 1e-3:
            lo, hi = lo - 0.5, hi + 0.5
        edges = np.linspace(lo, hi, 31)
        ax.hist([dev[kept], dev[~kept]], bins=edges, stacked=True, color=["tab:blue", "tab:red"],
                label=[f"kept ({kept.sum()})", f"set aside ({(~kept).sum()})"])
        ax.axvline(0.0, color="k", lw=1.0, label=f"leader: {p['leader_m'] / M_PER_KM:.2f} km")
        for x in (-tol, tol):
            if lo <= x <= hi:
                ax.axvline(x, color="k", ls="--", lw=0.8)
        ax.plot([], [], color="k", ls="--", lw=0.8,
                label=f"requirement ±{p['tolerance_pct']:g} % = ±{tol:.0f} m")
        _title(ax, p["title"])
        ax.set_xlabel("trip distance − leader's [m]")
        ax.set_ylabel("drivers")
        ax.legend(fontsize="small")
    return fig


def dcor_against_drivers(panels: Sequence[tuple[str, Mapping[str, tuple[np.ndarray, np.ndarray]]]], *,
                     title: str) -> Figure:
    """Figs. 10-11: distance correlation of each parameter with fuel against the driver count.

    Parameters
    ----------
    panels : list of (panel title, {parameter: (n, dcor)})
    """
    fig, axes = _grid(len(panels), 2, panel_w=5.5, title=title)
    for ax, (name, curves) in zip(axes, panels):
        for p, (n, r) in curves.items():
            ax.plot(n, r, marker=".", lw=1.0, label=SHORT_NAMES.get(p, p))
        ax.axhline(0.0, color="k", lw=0.5)
        _title(ax, name)
        ax.set_xlabel("number of drivers")
        ax.set_ylabel("bias-corrected dCor² [-]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    return fig


def said(unit: str | None, text: str) -> str:
    """``text`` written for litres of fuel, said in ``unit`` ("L", the default, or "kWh")."""
    return UNITS[unit or "L"].say(text)


def fuel_vs_acceleration(panels: Sequence[dict], *, title: str, ncols: int) -> Figure:
    """Fig. 12: trip fuel of every driver against its maximum acceleration, with the quintic.

    Each panel dict: ``title``, ``a_m_s2``, ``fuel_l`` (arrays), ``coefficients`` (z1..z6 or
    None), ``note`` (text drawn in the corner).
    """
    fig, axes = _grid(len(panels), ncols, panel_w=5.0, panel_h=3.4, title=title)
    for ax, p in zip(axes, panels):
        a = np.asarray(p["a_m_s2"], float)
        ax.scatter(a, p["fuel_l"], s=6, alpha=0.6, color="tab:blue", label="drivers")
        if p.get("coefficients") is not None and a.size:
            x = np.linspace(a.min(), a.max(), 200)
            ax.plot(x, np.polyval(p["coefficients"], x), color="red", lw=1.2,
                    label="quintic, eq. (10)")
        _title(ax, p["title"])
        ax.set_xlabel(PARAMETER_LABELS["a_m_s2"])
        ax.set_ylabel(said(p.get("unit"), "trip fuel [L]"))
        ax.grid(alpha=0.3)
        _note(ax, p.get("note"))
        ax.legend(fontsize="small", loc="lower right")
    return fig


def population_parameters(values: Mapping[str, np.ndarray], ranges: Mapping[str, tuple[float, float]],
                    relative_sd: float, *, title: str) -> Figure:
    """Fig. 14: histograms of the test drivers' parameters with the eq. (22) normal density."""
    fig, axes = _grid(len(values), 2, panel_w=5.0, title=title)
    for ax, (p, v) in zip(axes, values.items()):
        v = np.asarray(v, float)
        lo, hi = ranges[p]
        mid = 0.5 * (lo + hi)
        sd = relative_sd * mid
        ax.hist(v, bins=20, density=True, color="tab:blue", alpha=0.6, label=f"test drivers ({v.size})")
        x = np.linspace(mid - 4 * sd, mid + 4 * sd, 200)
        ax.plot(x, np.exp(-0.5 * ((x - mid) / sd) ** 2) / (sd * math.sqrt(2 * math.pi)),
                color="red", lw=1.2, label=f"N({mid:g}, ({relative_sd:g}·{mid:g})²), eq. (22)")
        ax.axvline(lo, color="k", ls=":", lw=0.8, label="Table 1 range")
        ax.axvline(hi, color="k", ls=":", lw=0.8)
        ax.set_xlabel(PARAMETER_LABELS.get(p, p))
        ax.set_ylabel("probability density [1/unit]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    return fig


def predicted_vs_observed(panels: Sequence[dict], *, title: str, ncols: int) -> Figure:
    """Fig. 15: GPR-predicted against simulated trip fuel, cross-validation and test set.

    Each panel dict: ``title``, ``cv`` and ``test`` as (observed, predicted) arrays or None,
    ``note``.
    """
    fig, axes = _grid(len(panels), ncols, panel_w=4.6, panel_h=4.0, title=title)
    for ax, p in zip(axes, panels):
        pts = []
        if p.get("cv") is not None:
            obs, pred = p["cv"]
            ax.scatter(obs, pred, s=6, alpha=0.5, color="0.45", label="5-fold CV (training drivers)")
            pts += [obs, pred]
        if p.get("test") is not None:
            obs, pred = p["test"]
            ax.scatter(obs, pred, s=7, alpha=0.7, color="red", label="model test, eq. (22) drivers")
            pts += [obs, pred]
        if pts:
            allv = np.concatenate([np.asarray(x, float) for x in pts])
            lo, hi = allv.min(), allv.max()
            ax.plot([lo, hi], [lo, hi], color="tab:blue", lw=1.2, label="perfect prediction")
        _title(ax, p["title"])
        ax.set_xlabel(said(p.get("unit"), "simulated trip fuel [L]"))
        ax.set_ylabel(said(p.get("unit"), "GPR-predicted trip fuel [L]"))
        ax.grid(alpha=0.3)
        _note(ax, p.get("note"))
        ax.legend(fontsize="small", loc="lower right")
    return fig


def _note(ax, note: str | None) -> None:
    """A small boxed text in the panel's top-left corner (R^2, spread, KL...)."""
    if note:
        ax.text(0.02, 0.97, note, transform=ax.transAxes, va="top", fontsize="small",
                bbox=dict(facecolor="white", alpha=0.7, lw=0))


def predicted_distributions(panels: Sequence[dict], *, title: str, ncols: int) -> Figure:
    """Fig. 16: binned true and predicted fuel distributions (the P and Q of eq. (23)).

    Each panel dict: ``title``, ``edges``, ``p``, ``q`` (from
    :func:`ecosumo.analysis.kl.histogram_pmfs`), ``note``.
    """
    fig, axes = _grid(len(panels), ncols, panel_w=5.0, panel_h=3.4, title=title)
    for ax, p in zip(axes, panels):
        edges = np.asarray(p["edges"], float)
        ax.stairs(p["p"], edges, color="tab:blue", lw=1.4, label="true P (simulated)")
        ax.stairs(p["q"], edges, color="red", lw=1.2, ls="--", label="predicted Q (GPR)")
        _title(ax, p["title"])
        ax.set_xlabel(said(p.get("unit"), "trip fuel [L]"))
        ax.set_ylabel("probability per bin [-]")
        ax.grid(alpha=0.3)
        _note(ax, p.get("note"))
        ax.legend(fontsize="small", loc="upper right")
    return fig


def emission_means(scenarios: Sequence[str], models: Sequence[str], mean_l: np.ndarray, *,
                   title: str, unit: str = "L") -> Figure:
    """Mean trip fuel of each scenario under the paper's model and each SUMO model (bars).

    ``mean_l`` has shape (len(scenarios), len(models)); NaN where a model does not apply (those
    bars are left out and the others of the scenario close up). Model 0 is drawn in black.
    """
    mean_l = np.asarray(mean_l, float)
    per = max(1, int(np.isfinite(mean_l).sum(axis=1).max(initial=1)))
    fig, (ax,) = _grid(1, 1, panel_w=min(18.0, max(8.0, 0.45 * per * len(scenarios) + 3.0)),
                       panel_h=4.8, title=title, constrained=True)  # the legend is below
    step = 0.8 / per
    labelled: set[int] = set()
    for i in range(len(scenarios)):
        cols = [j for j in range(len(models)) if np.isfinite(mean_l[i, j])]
        for k, j in enumerate(cols):
            x = i - 0.5 * step * len(cols) + step * (k + 0.5)
            ax.bar(x, mean_l[i, j], width=step, color="k" if j == 0 else f"C{j % 10}",
                   label=None if j in labelled else models[j])
            labelled.add(j)
    ax.set_xticks(np.arange(len(scenarios)), list(scenarios), rotation=15, ha="right",
                  fontsize="small")
    ax.set_ylabel(said(unit, "mean trip fuel [L]"))
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize="small", ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.18))
    return fig


def emission_scatter(panels: Sequence[dict], *, title: str, ncols: int) -> Figure:
    """Per driver: each SUMO model's trip fuel against the paper model's, both relative to mean.

    Drawn as the deviation from each model's own mean [%], so that drivers are compared across
    models whose levels differ (the levels are in :func:`emission_means`); on the 1:1 line a
    model ranks and spaces the drivers exactly as the paper's does.
    Each panel dict: ``title``, ``paper_l`` (array), ``models`` {label: array}.
    """
    fig, axes = _grid(len(panels), ncols, panel_w=4.8, panel_h=4.0, title=title)
    for ax, p in zip(axes, panels):
        x = np.asarray(p["paper_l"], float)
        xr = (x / x.mean() - 1.0) * 100.0
        allv = [xr]
        for j, (label, y) in enumerate(p["models"].items()):
            y = np.asarray(y, float)
            yr = (y / y.mean() - 1.0) * 100.0
            ax.scatter(xr, yr, s=6, alpha=0.6, color=f"C{(j + 1) % 10}", label=label)
            allv.append(yr)
        v = np.concatenate(allv)
        ax.plot([v.min(), v.max()], [v.min(), v.max()], color="k", lw=0.8, label="1:1")
        _title(ax, p["title"])
        ref = "ecosumo's electric model" if p.get("unit") == "kWh" else "paper model eq. (5)"
        ax.set_xlabel(said(p.get("unit"), f"{ref}: fuel − its mean [%]"))
        ax.set_ylabel(said(p.get("unit"), "SUMO model: fuel − its mean [%]"))
        ax.grid(alpha=0.3)
        ax.legend(fontsize="x-small")
    return fig


def route_fuel(vehicles: Sequence[str], per_vehicle: Mapping[str, Sequence[tuple[str, np.ndarray, np.ndarray]]],
               *, title: str, units: Mapping[str, str] | None = None) -> Figure:
    """Route level: trip fuel and fuel per distance per traffic (box over drivers), per vehicle.

    ``per_vehicle[v]`` is a list of (traffic label, fuel_l array, l_per_100km array), in
    ``units[v]`` ("L", the default, or an electric car's "kWh").
    """
    from matplotlib.figure import Figure  # matplotlib: only to draw

    n_traffic = max((len(per_vehicle[v]) for v in vehicles), default=1)
    fig = Figure(figsize=(max(6.0, 0.9 * n_traffic + 2.5) * len(vehicles), 7.6),
                 constrained_layout=True)
    axes = fig.subplots(2, len(vehicles), squeeze=False)
    fig.suptitle(title)
    for j, v in enumerate(vehicles):
        rows = per_vehicle[v]
        labels = [r[0] for r in rows]
        for i, (col, label) in enumerate(((1, "trip fuel [L]"),
                                          (2, "fuel per distance [L/100 km]"))):
            ax = axes[i, j]
            ax.boxplot([r[col] for r in rows], tick_labels=labels)
            ax.set_ylabel(said((units or {}).get(v), label))
            _title(ax, v if i == 0 else f"{v}: per distance")
            ax.tick_params(axis="x", labelrotation=30, labelsize="small")
            ax.grid(alpha=0.3, axis="y")
    return fig


def route_spreads(rows: Sequence[dict], *, title: str) -> Figure:
    """Day-to-day against driver-to-driver spread per traffic kind and vehicle, with intervals.

    Each row dict: ``label``; ``day`` and ``driver``, (value, low, high) [%] (NaN ends: no bar);
    ``drop``, (min, max) [%] of the day-to-day spread with one trip left out (NaN: not drawn).
    """
    from matplotlib.figure import Figure  # matplotlib: only to draw

    fig = Figure(figsize=(8.0, 1.0 + 0.8 * len(rows)), constrained_layout=True)
    ax = fig.subplots()
    fig.suptitle(title)
    y = np.arange(len(rows))[::-1].astype(float)
    for key, dy, colour, name in (("day", 0.12, "C3", "day-to-day (95 %: driver sample only)"),
                                  ("driver", -0.12, "C0", "driver-to-driver, 5-95 % (95 %)")):
        v, lo, hi = (np.array([r[key][i] for r in rows], float) for i in range(3))
        err = np.vstack([np.where(np.isfinite(lo), v - lo, 0), np.where(np.isfinite(hi), hi - v, 0)])
        err = np.maximum(err, 0.0)  # an interval of no width can end 1 ulp inside its value
        ax.errorbar(v, y + dy, xerr=err, fmt="o", color=colour, capsize=3, label=name)
    drop = np.array([r["drop"] for r in rows], float)
    ok = np.isfinite(drop).all(axis=1)
    ax.hlines(y[ok] + 0.25, drop[ok, 0], drop[ok, 1], color="C3", alpha=0.4, lw=4,
              label="day-to-day with one trip left out (range)")
    ax.set_yticks(y, [r["label"] for r in rows])
    ax.set_xlabel("spread of trip fuel [%]")
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3, axis="x")
    ax.legend(fontsize="small", loc="lower right")
    return fig


def sensitivity_bars(panels: Sequence[dict], *, title: str, ncols: int) -> Figure:
    """Distance correlation beside the variance-based and moment-independent indices.

    Each panel dict: ``title`` and ``measures``, a list of (label, {parameter: (value, low, high)})
    drawn as grouped bars per parameter with their 95 % intervals as error bars (low/high NaN:
    no bar end).
    """
    fig, axes = _grid(len(panels), ncols, panel_w=5.5, title=title)
    for ax, p in zip(axes, panels):
        measures = p["measures"]
        params = list(measures[0][1]) if measures else []
        width = 0.8 / max(1, len(measures))
        for k, (label, values) in enumerate(measures):
            x = np.arange(len(params)) + (k - (len(measures) - 1) / 2) * width
            v = np.array([values[q][0] for q in params], float)
            lo = np.array([values[q][1] for q in params], float)
            hi = np.array([values[q][2] for q in params], float)
            err = np.vstack([np.where(np.isfinite(lo), v - lo, 0.0),
                             np.where(np.isfinite(hi), hi - v, 0.0)])
            ax.bar(x, v, width, label=label, yerr=np.clip(err, 0.0, None), capsize=2)
        ax.set_xticks(np.arange(len(params)), [SHORT_NAMES.get(q, q) for q in params])
        ax.axhline(0.0, color="k", lw=0.5)
        _title(ax, p["title"], fontsize="medium")
        ax.set_ylabel("index [-]")
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize="small")
    return fig
