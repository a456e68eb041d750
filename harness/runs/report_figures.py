"""The figures of ``sumodrive report``: tables of one or more runs in, PNG bytes out.

Drawing is pure and needs no display: every figure is a ``matplotlib.figure.Figure`` printed by
the Agg canvas (no pyplot, so no global backend or figure state), and the PNG is reduced to a
256-colour palette so that a page with several maps stays a few hundred KB. The same inputs give
the same bytes.

* ``scores_figure`` SR and DS per weather: a bar per run at the mean over seeds, the sample std as
  an error bar, one dot per seed;
* ``infractions_figure`` infractions per driven km by class, a bar per run;
* ``map_figure`` a town's roads and junctions, the planned route of every route with a failed
  episode, and a marker where each infraction happened.
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Polygon
from PIL import Image

from sumodrive.harness.maps.mapinfo import LANE_DRIVE, MapInfo

DPI = 100  # [px per inch]
RUN_COLOURS = ("#4878d0", "#ee854a", "#6acc64", "#d65f5f", "#956cb4", "#8c613c", "#dc7ec0", "#797979")
ROAD, JUNCTION, GROUND = "#c9c9c9", "#b4b4b4", "#f4f4f0"
MAP_MARGIN_M = 12.0  # [m] ground shown around the outermost lane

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
}


@dataclass(frozen=True)
class RunScores:
    """What ``scores_figure`` draws of one run: its ``label``, ``per_seed`` (``per_seed.csv``'s
    columns: weather, seed, sr, ds, ...) and ``summary`` (``summary.csv``'s: weather, sr_mean,
    sr_std, ds_mean, ds_std, ...), both as ``harness.runs.results`` computes them."""

    label: str
    per_seed: pd.DataFrame
    summary: pd.DataFrame


@dataclass(frozen=True)
class FailedRoute:
    """A route with failed episodes: ``route_id``, ``xy`` (N, 2) its planned waypoints [m] and
    ``n_failed`` how many of its episodes failed."""

    route_id: int
    xy: np.ndarray
    n_failed: int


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
                        va="bottom", fontsize=7)  # fmt: skip
        ax.set_xticks(np.arange(len(groups)), groups, fontsize=8)
        ax.set_ylim(0, 110)
        ax.set_title(name, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
        ax.set_axisbelow(True)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=min(len(runs), 4), fontsize=8, frameon=False)
    return png_bytes(fig)


# ------------------------------------------------------------------ infractions per km


def infractions_figure(labels: Sequence[str], per_km: Sequence[Mapping[str, float]], classes: Sequence[str]) -> bytes:
    """Horizontal bars: per class in ``classes`` (keys of ``CLASS_STYLE``), a bar per run of its
    count per driven km, the value written beside it. ``per_km[i]`` is run ``labels[i]``'s."""
    n = max(len(classes), 1)
    fig = Figure(figsize=(7.0, 1.0 + 0.32 * n * max(1, len(labels)) ** 0.7), dpi=DPI, layout="constrained")
    ax = fig.subplots()
    height = 0.8 / max(len(labels), 1)
    top = max([v for d in per_km for v in d.values()] + [1e-9])
    for i, (label, values) in enumerate(zip(labels, per_km, strict=True)):
        y = np.arange(len(classes)) + (i - (len(labels) - 1) / 2) * height
        v = np.array([values.get(c, 0.0) for c in classes], float)
        ax.barh(y, v, height * 0.92, color=run_colour(i), alpha=0.8, label=label)
        for yy, vv in zip(y, v, strict=True):
            ax.text(vv + top * 0.01, yy, f"{vv:.2f}", va="center", fontsize=7)
    ax.set_yticks(np.arange(len(classes)), [CLASS_STYLE[c][0] for c in classes], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, top * 1.15)
    ax.set_xlabel("infractions per km driven", fontsize=9)
    ax.grid(axis="x", alpha=0.3)
    ax.set_axisbelow(True)
    if not classes:
        ax.text(0.5, 0.5, "no infractions", transform=ax.transAxes, ha="center", va="center")
    fig.legend(loc="outside lower center", ncol=min(len(labels), 4), fontsize=8, frameon=False)
    return png_bytes(fig)


# ------------------------------------------------------------------ the town map


def map_extent(town_map: MapInfo) -> tuple[float, float, float, float]:
    """(xmin, ymin, xmax, ymax) [m] of the drivable lanes, with ``MAP_MARGIN_M`` around them."""
    pts = np.concatenate([ln.shape for ln in town_map.lanes if ln.kind == LANE_DRIVE])
    lo, hi = pts.min(axis=0) - MAP_MARGIN_M, pts.max(axis=0) + MAP_MARGIN_M
    return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])


def map_figure(town_map: MapInfo, routes: Sequence[FailedRoute], events: pd.DataFrame, title: str,
               note: str = "") -> bytes:  # fmt: skip
    """The town from above (x east, y north, metres): roads at their lane widths, junctions, the
    planned route of each of ``routes`` in its own colour with its id and failure count at the
    start (a circle) and a square at the goal, and a marker per row of ``events`` (columns
    ``type``, ``x``, ``y``; types of ``CLASS_STYLE``) at its position; ``note`` is printed
    under the title."""
    xmin, ymin, xmax, ymax = map_extent(town_map)
    kinds = [k for k in CLASS_STYLE if len(events) and (events["type"] == k).any()]
    fig_w, ax_w = 6.4, 0.94  # [in], fraction of the width
    map_h, title_h = fig_w * ax_w * (ymax - ymin) / (xmax - xmin), 0.5  # [in]
    legend_h = 0.15 + 0.17 * max(1, math.ceil(len(kinds) / 2))  # [in]
    fig_h = map_h + title_h + legend_h
    fig = Figure(figsize=(fig_w, fig_h), dpi=DPI)
    ax = fig.add_axes(((1.0 - ax_w) / 2, legend_h / fig_h, ax_w, map_h / fig_h))
    ax.set_facecolor(GROUND)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    pt_per_m = ax_w * fig_w * 72.0 / (xmax - xmin)
    drive = [ln for ln in town_map.lanes if ln.kind == LANE_DRIVE]
    ax.add_collection(LineCollection([ln.shape for ln in drive], colors=ROAD, capstyle="butt", joinstyle="round",
                                     linewidths=[ln.width_m * pt_per_m for ln in drive], zorder=1))  # fmt: skip
    for j in town_map.junctions:
        if len(j.polygon) >= 3:
            ax.add_patch(Polygon(j.polygon, closed=True, facecolor=JUNCTION, edgecolor="none", zorder=1.5))
    cmap = [f"C{k}" for k in range(10)]
    for k, r in enumerate(routes):
        colour = cmap[k % len(cmap)]
        ax.plot(r.xy[:, 0], r.xy[:, 1], color=colour, lw=1.6, alpha=0.8, zorder=2, solid_capstyle="round")
        ax.plot(*r.xy[0], marker="o", ms=4, color=colour, zorder=2.5)
        ax.plot(*r.xy[-1], marker="s", ms=4, color=colour, zorder=2.5)
        ax.annotate(f"r{r.route_id}×{r.n_failed}", r.xy[0], xytext=(3, 3), textcoords="offset points", fontsize=6,
                    color=colour, zorder=4)  # fmt: skip
    for kind in kinds:
        label, marker, colour = CLASS_STYLE[kind]
        rows = events[events["type"] == kind]
        ax.scatter(
            rows["x"].to_numpy(float),
            rows["y"].to_numpy(float),
            marker=marker,
            s=28,
            color=colour,
            edgecolor="black",
            linewidth=0.4,
            alpha=0.85,
            zorder=3,
            label=f"{label} ({len(rows)})",
        )
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(f"{title}\n{note}" if note else title, fontsize=9)
    if kinds:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2, fontsize=7, frameon=False)
    else:
        ax.text(0.5, -0.02, "no infractions", transform=ax.transAxes, ha="center", va="top", fontsize=8)
    return png_bytes(fig)
