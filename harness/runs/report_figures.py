"""The figures of ``sumodrive report``: tables of one or more runs in, PNG bytes out.

Drawing is pure and needs no display: every figure is a ``matplotlib.figure.Figure`` printed by
the Agg canvas (no pyplot, so no global backend or figure state), and the PNG is reduced to a
256-colour palette so that a page with several maps stays a few hundred KB. The same inputs give
the same bytes.

* ``scores_figure`` SR and DS per weather: a bar per run at the mean over seeds, the sample std as
  an error bar, one dot per seed;
* ``infractions_figure`` infractions per driven km by class, a bar per run;
* ``map_figure`` a town's roads, junctions and buildings, the planned route of every route of a
  run beside the trajectory each of its episodes drove (from the step logs), a marker where each
  infraction happened and where each failed drive ended, a scale bar, and a note on the map of
  what could not be drawn (a run without step logs).

The page shows every figure at its own size (one PNG pixel per CSS pixel), so a font of
``MIN_FONT_PT`` points at ``DPI`` is ``MIN_FONT_PX`` pixels on the page: every text of every figure is
at least that (``tests/harness/runs/test_report.py`` reads them off the figures).
"""

from __future__ import annotations

import io
import math
import textwrap
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from matplotlib import patheffects
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.colors import to_rgb
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar
from PIL import Image

from sumodrive.harness.maps.mapinfo import LANE_DRIVE, MapInfo

DPI = 100  # [px per inch]
MIN_FONT_PT = 8.5  # [pt] the smallest text of any figure: 11.8 px at DPI 100, shown at its own size
MIN_FONT_PX = MIN_FONT_PT * DPI / 72.0
FONT_PT = 9.0  # [pt] axis labels, ticks and legends
TITLE_PT = 10.5  # [pt]
RUN_COLOURS = ("#4878d0", "#ee854a", "#6acc64", "#d65f5f", "#956cb4", "#8c613c", "#dc7ec0", "#797979")
ROAD, JUNCTION, GROUND, BUILDING = "#c9c9c9", "#b4b4b4", "#f4f4f0", "#e2d6c2"
ROUTE_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
                 "#bcbd22", "#393b79")  # fmt: skip
COMPLETED_COLOUR = "#8a8a8a"  # a route whose every episode succeeded
NOTE_COLOUR = "#a00000"
MAP_MARGIN_M = 12.0  # [m] ground shown around the outermost lane
MAP_WIDTH_IN = 7.2  # [in] 720 px: two maps side by side on a page 1500 px wide
MAX_GROW_M = 60.0  # [m] how far beyond the roads a map grows to show a drive that left them

#: How each infraction class is named and drawn on the map: (label, matplotlib marker, colour). An
#: ``outside_route_lanes`` event is recorded once, where the episode ended, with the % it carries.
CLASS_STYLE = {
    "collision_pedestrian": ("collision with a pedestrian", "X", "#d62728"),
    "collision_vehicle": ("collision with a vehicle", "o", "#ff7f0e"),
    "collision_layout": ("collision with the layout", "s", "#8c564b"),
    "red_light": ("red light", "^", "#e377c2"),
    "stop_sign": ("stop sign", "v", "#9467bd"),
    "outside_route_lanes": ("outside route lanes", "D", "#17becf"),
    "route_deviation": ("route deviation", "P", "#1f77b4"),
    "timeout": ("route timeout", "*", "#2ca02c"),
    "agent_blocked": ("agent blocked", "h", "#7f7f7f"),
    "min_speed": ("below the minimum speed", "<", "#bcbd22"),
    "scenario_timeout": ("scenario timeout", ">", "#393b79"),
    "yield_emergency_vehicle": ("yield to an emergency vehicle", "d", "#e7ba52"),
}
#: A class's name where it is counted per driven km: outside route lanes is a distance there.
PER_KM_NAME = {**{k: v[0] for k, v in CLASS_STYLE.items()}, "outside_route_lanes": "km outside route lanes"}


@dataclass(frozen=True)
class RunScores:
    """What ``scores_figure`` draws of one run: its ``label``, ``per_seed`` (``per_seed.csv``'s
    columns: weather, seed, sr, ds, ...) and ``summary`` (``summary.csv``'s: weather, sr_mean,
    sr_std, ds_mean, ds_std, ...), both as ``harness.runs.results`` computes them."""

    label: str
    per_seed: pd.DataFrame
    summary: pd.DataFrame


def png_bytes(fig: Figure) -> bytes:
    """The figure as a palette PNG (256 colours), with no timestamp in it."""
    buf = io.BytesIO()
    FigureCanvasAgg(fig).print_png(buf, metadata={"Software": None})
    rgb = Image.open(io.BytesIO(buf.getvalue())).convert("RGB")
    out = io.BytesIO()
    rgb.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(out, "PNG", optimize=True)
    return out.getvalue()


def run_colour(i: int) -> str:
    return RUN_COLOURS[i % len(RUN_COLOURS)]


# ------------------------------------------------------------------ SR and DS per seed and weather


def weather_groups(runs: Sequence[RunScores]) -> list[str]:
    """The weathers on the x axis: ``all`` first, then every weather of any run in first-seen order."""
    seen = dict.fromkeys(w for r in runs for w in r.summary["weather"])
    return ["all", *[w for w in seen if w != "all"]] if "all" in seen else list(seen)


def scores_figure(runs: Sequence[RunScores]) -> bytes:
    """SR (%) and DS (0-100) side by side; per weather a bar per run (mean over seeds, the sample
    std as error bar) with its seeds as dots, the mean written above the bar."""
    return png_bytes(draw_scores(runs))


def draw_scores(runs: Sequence[RunScores]) -> Figure:
    """The figure of ``scores_figure``."""
    groups = weather_groups(runs)
    width = min(0.8 / max(len(runs), 1), 0.35)
    fig = Figure(figsize=(max(7.0, 2.2 + 1.6 * len(groups) * max(1, len(runs)) ** 0.5), 3.8), dpi=DPI,
                 layout="constrained")  # fmt: skip
    axes = fig.subplots(1, 2)
    for ax, metric, name in zip(axes, ("sr", "ds"), ("success rate SR (%)", "driving score DS"), strict=True):
        for i, run in enumerate(runs):
            summary = run.summary.set_index("weather")
            x0 = np.arange(len(groups)) + (i - (len(runs) - 1) / 2) * width
            label = run.label  # on the run's first bar only
            for x, g in zip(x0, groups, strict=True):
                if g not in summary.index:
                    continue
                mean, std = float(summary.at[g, f"{metric}_mean"]), float(summary.at[g, f"{metric}_std"])
                ax.bar(x, mean, width * 0.92, color=run_colour(i), alpha=0.55, label=label)
                label = None
                if not math.isnan(std):
                    ax.errorbar(x, mean, yerr=std, color="black", capsize=3, lw=1)
                seeds = run.per_seed[run.per_seed["weather"] == g][metric].to_numpy(float)
                offsets = np.linspace(-0.3, 0.3, len(seeds)) * width if len(seeds) > 1 else np.zeros(len(seeds))
                ax.scatter(x + offsets, seeds, s=12, color=run_colour(i), edgecolor="black", linewidth=0.5, zorder=3)
                ax.text(x, min(mean + (0 if math.isnan(std) else std) + 2.0, 103.0), f"{mean:.1f}", ha="center",
                        va="bottom", fontsize=MIN_FONT_PT)  # fmt: skip
        ax.set_xticks(np.arange(len(groups)), groups, fontsize=FONT_PT)
        ax.tick_params(axis="y", labelsize=FONT_PT)
        ax.set_ylim(0, 112)
        ax.set_title(name, fontsize=TITLE_PT)
        ax.grid(axis="y", alpha=0.3)
        ax.set_axisbelow(True)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=min(len(runs), 4), fontsize=FONT_PT, frameon=False)
    return fig


# ------------------------------------------------------------------ infractions per km


def infractions_figure(labels: Sequence[str], per_km: Sequence[Mapping[str, float]], classes: Sequence[str]) -> bytes:
    """Horizontal bars: per class in ``classes`` (keys of ``CLASS_STYLE``), a bar per run of its
    count per driven km, the value written beside it. ``per_km[i]`` is run ``labels[i]``'s."""
    return png_bytes(draw_infractions(labels, per_km, classes))


def draw_infractions(labels: Sequence[str], per_km: Sequence[Mapping[str, float]], classes: Sequence[str]) -> Figure:
    """The figure of ``infractions_figure``."""
    n = max(len(classes), 1)
    fig = Figure(figsize=(7.2, 1.2 + 0.36 * n * max(1, len(labels)) ** 0.7), dpi=DPI, layout="constrained")
    ax = fig.subplots()
    height = 0.8 / max(len(labels), 1)
    top = max([v for d in per_km for v in d.values()] + [1e-9])
    for i, (label, values) in enumerate(zip(labels, per_km, strict=True)):
        y = np.arange(len(classes)) + (i - (len(labels) - 1) / 2) * height
        v = np.array([values.get(c, 0.0) for c in classes], float)
        ax.barh(y, v, height * 0.92, color=run_colour(i), alpha=0.8, label=label)
        for yy, vv in zip(y, v, strict=True):
            ax.text(vv + top * 0.01, yy, f"{vv:.2f}", va="center", fontsize=MIN_FONT_PT)
    ax.set_yticks(np.arange(len(classes)), [PER_KM_NAME[c] for c in classes], fontsize=FONT_PT)
    ax.tick_params(axis="x", labelsize=FONT_PT)
    ax.invert_yaxis()
    ax.set_xlim(0, top * 1.18)
    ax.set_xlabel("per km driven", fontsize=FONT_PT)
    ax.grid(axis="x", alpha=0.3)
    ax.set_axisbelow(True)
    if not classes:
        ax.text(0.5, 0.5, "no infractions", transform=ax.transAxes, ha="center", va="center", fontsize=FONT_PT)
    fig.legend(loc="outside lower center", ncol=min(len(labels), 4), fontsize=FONT_PT, frameon=False)
    return fig


# ------------------------------------------------------------------ the town map


def map_extent(town_map: MapInfo) -> tuple[float, float, float, float]:
    """(xmin, ymin, xmax, ymax) [m] of the drivable lanes, with ``MAP_MARGIN_M`` around them."""
    pts = np.concatenate([ln.shape for ln in town_map.lanes if ln.kind == LANE_DRIVE])
    lo, hi = pts.min(axis=0) - MAP_MARGIN_M, pts.max(axis=0) + MAP_MARGIN_M
    return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])


def scale_length_m(width_m: float) -> int:
    """The scale bar's length: the longest of 10, 20, 50, 100, 200, 500, 1000 m within a quarter of
    the map's width."""
    return max([n for n in (10, 20, 50, 100, 200, 500, 1000) if n <= width_m / 4] or [10])


def drive_extent(town_map: MapInfo, drives: Sequence) -> tuple[float, float, float, float]:
    """``map_extent``, grown to hold the drives (one that left the roads), by at most
    ``MAP_MARGIN_M`` beyond them and ``MAX_GROW_M`` beyond the roads' extent."""
    xmin, ymin, xmax, ymax = map_extent(town_map)
    pts = [d.xy for d in drives if len(d.xy)]
    if not pts:
        return xmin, ymin, xmax, ymax
    lo, hi = np.concatenate(pts).min(axis=0) - MAP_MARGIN_M, np.concatenate(pts).max(axis=0) + MAP_MARGIN_M
    return (max(min(xmin, float(lo[0])), xmin - MAX_GROW_M), max(min(ymin, float(lo[1])), ymin - MAX_GROW_M),
            min(max(xmax, float(hi[0])), xmax + MAX_GROW_M), min(max(ymax, float(hi[1])), ymax + MAX_GROW_M))


def route_colours(routes: Sequence, drives: Sequence) -> dict[int, str]:
    """A colour per route id: the routes with a failed episode in ``ROUTE_COLOURS`` (cycled, by
    id), the others ``COMPLETED_COLOUR``."""
    failed = sorted({r.route_id for r in routes if r.n_failed} | {d.route_id for d in drives if d.failed})
    ids = sorted({r.route_id for r in routes} | {d.route_id for d in drives})
    colour = {i: ROUTE_COLOURS[k % len(ROUTE_COLOURS)] for k, i in enumerate(failed)}
    return {i: colour.get(i, COMPLETED_COLOUR) for i in ids}


def darker(colour: str, f: float = 0.6) -> tuple[float, float, float]:
    return tuple(c * f for c in to_rgb(colour))  # type: ignore[return-value]


def map_figure(town_map: MapInfo, routes: Sequence, drives: Sequence, events: pd.DataFrame, title: str,
               note: str = "") -> bytes:  # fmt: skip
    """The town from above (x east, y north, metres), as ``draw_map`` draws it, as PNG bytes."""
    return png_bytes(draw_map(town_map, routes, drives, events, title, note))


def draw_map(town_map: MapInfo, routes: Sequence, drives: Sequence, events: pd.DataFrame, title: str,
             note: str = "") -> Figure:  # fmt: skip
    """The town from above (x east, y north, metres): roads at their lane widths, junctions and
    building footprints; each of ``routes`` (``report.MapRoute``: ``route_id``, ``xy`` (N, 2) planned
    waypoints [m], ``n_failed``, ``n_episodes``) as a wide translucent band along its planned waypoints
    (a circle at its start, a square at its goal, ``r<id> ×<failed>/<episodes>`` beside the start),
    in its own colour where an episode failed and grey where none did; each of ``drives`` as a thin
    line of its route's colour, darker, along the trajectory it drove (``report.Drive``:
    ``route_id``, ``xy`` (T, 2) [m], ``failed``), with a hollow circle where a
    failed one ended; a marker per row of ``events`` (columns ``type``, ``x``, ``y``; types of
    ``CLASS_STYLE``); a scale bar; and ``note`` (what could not be drawn) in a box on the map."""
    xmin, ymin, xmax, ymax = drive_extent(town_map, drives)
    kinds = [k for k in CLASS_STYLE if len(events) and (events["type"] == k).any()]
    colours = route_colours(routes, drives)
    handles = [
        Line2D([], [], color=ROUTE_COLOURS[0], lw=5, alpha=0.35, label="planned route (grey: no episode failed)"),
        Line2D([], [], color=darker(ROUTE_COLOURS[0]), lw=1.4, label="driven trajectory (step log)"),
        Line2D([], [], ls="none", marker="o", ms=6, mfc="white", mec=darker(ROUTE_COLOURS[0]), mew=1.3,
               label="where a failed drive ended"),
        Line2D([], [], ls="none", marker="o", ms=5, color="#555555", label="route start"),
        Line2D([], [], ls="none", marker="s", ms=5, color="#555555", label="route goal"),
    ]  # fmt: skip
    for kind in kinds:
        label, marker, colour = CLASS_STYLE[kind]
        handles.append(Line2D([], [], ls="none", marker=marker, ms=7, color=colour, mec="black", mew=0.4,
                              label=f"{label} ({int((events['type'] == kind).sum())})"))  # fmt: skip
    fig_w, ax_w = MAP_WIDTH_IN, 0.96  # [in], fraction of the width
    title_lines = _wrap(title, 84).count("\n") + 1
    map_h, title_h = fig_w * ax_w * (ymax - ymin) / (xmax - xmin), 0.12 + 0.21 * title_lines  # [in]
    legend_h = 0.14 + 0.2 * math.ceil(len(handles) / 2)  # [in]
    fig_h = map_h + title_h + legend_h
    fig = Figure(figsize=(fig_w, fig_h), dpi=DPI)
    ax = fig.add_axes(((1.0 - ax_w) / 2, legend_h / fig_h, ax_w, map_h / fig_h))
    ax.set_facecolor(GROUND)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    pt_per_m = ax_w * fig_w * 72.0 / (xmax - xmin)
    footprints = [np.asarray(b[0], float) for b in town_map.scenery.buildings]
    if footprints:
        ax.add_collection(PolyCollection(footprints, facecolors=BUILDING, edgecolors="#c4b59c", linewidths=0.5,
                                         zorder=0.5))  # fmt: skip
    drive_lanes = [ln for ln in town_map.lanes if ln.kind == LANE_DRIVE]
    ax.add_collection(LineCollection([ln.shape for ln in drive_lanes], colors=ROAD, capstyle="butt",
                                     joinstyle="round", linewidths=[ln.width_m * pt_per_m for ln in drive_lanes],
                                     zorder=1))  # fmt: skip
    for j in town_map.junctions:
        if len(j.polygon) >= 3:
            ax.add_patch(Polygon(j.polygon, closed=True, facecolor=JUNCTION, edgecolor="none", zorder=1.5))
    halo = [patheffects.withStroke(linewidth=2.5, foreground="white")]
    right = xmax - 0.2 * (xmax - xmin)  # a label starting right of this goes to the left of its point

    def name(text: str, xy, colour) -> None:
        left = xy[0] > right
        ax.annotate(text, xy, xytext=(-4 if left else 4, 4), textcoords="offset points", ha="right" if left else "left",
                    fontsize=MIN_FONT_PT, color=colour, zorder=4, path_effects=halo)  # fmt: skip

    labelled = set()
    for r in sorted(routes, key=lambda r: (r.n_failed > 0, r.route_id)):  # failed routes on top
        colour, z = colours[r.route_id], 2.2 if r.n_failed else 2.0
        ax.plot(r.xy[:, 0], r.xy[:, 1], color=colour, lw=5, alpha=0.35, zorder=z, solid_capstyle="round")
        ax.plot(*r.xy[0], marker="o", ms=5, color=colour, zorder=z + 0.1)
        ax.plot(*r.xy[-1], marker="s", ms=5, color=colour, zorder=z + 0.1)
        name(f"r{r.route_id} ×{r.n_failed}/{r.n_episodes}" if r.n_failed else f"r{r.route_id}", r.xy[0],
             darker(colour, 0.8))
        labelled.add(r.route_id)
    for d in sorted(drives, key=lambda d: (d.failed, d.route_id)):
        if len(d.xy) == 0:
            continue
        colour = darker(colours[d.route_id])
        ax.plot(d.xy[:, 0], d.xy[:, 1], color=colour, lw=1.4, zorder=2.6 if d.failed else 2.4,
                solid_capstyle="round", solid_joinstyle="round")  # fmt: skip
        if d.failed:
            ax.plot(*d.xy[-1], marker="o", ms=6, mfc="white", mec=colour, mew=1.3, zorder=2.7)
        if d.route_id not in labelled:  # no planned route drawn: name the drive at its start
            name(f"r{d.route_id}", d.xy[0], colour)
            labelled.add(d.route_id)
    for kind in kinds:
        _label, marker, colour = CLASS_STYLE[kind]
        rows = events[events["type"] == kind]
        ax.scatter(rows["x"].to_numpy(float), rows["y"].to_numpy(float), marker=marker, s=42, color=colour,
                   edgecolor="black", linewidth=0.4, alpha=0.9, zorder=3)  # fmt: skip
    length = scale_length_m(xmax - xmin)
    ax.add_artist(AnchoredSizeBar(ax.transData, length, f"{length} m", "lower right", pad=0.4, borderpad=0.5,
                                  sep=3, frameon=True, size_vertical=(ymax - ymin) / 250, color="black",
                                  fontproperties=FontProperties(size=MIN_FONT_PT)))  # fmt: skip
    if note:
        ax.text(0.01, 0.99, _wrap(note, 92), transform=ax.transAxes, ha="left", va="top", fontsize=MIN_FONT_PT,
                color=NOTE_COLOUR, zorder=5, bbox={"facecolor": "white", "edgecolor": NOTE_COLOUR, "alpha": 0.9,
                                                   "boxstyle": "round,pad=0.3"})  # fmt: skip
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(_wrap(title, 84), fontsize=TITLE_PT)
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2, fontsize=MIN_FONT_PT,
              frameon=False, handlelength=2.2)  # fmt: skip
    return fig


def _wrap(text: str, width: int) -> str:
    return "\n".join(textwrap.fill(part, width) for part in text.split("\n"))
