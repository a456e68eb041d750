"""The study's figures, like the paper's: PNG bytes from ``study.csv``'s rows and the cells' checkpoints.

* ``metrics_figure`` (``metrics_vs_hours.png``): SR, DS, RC and IS (rows) against the expert hours,
  one panel per evaluation (columns), a line per method (and λ, weather set and recipe where the
  grid has several) at the mean over training seeds with the sample std as error bars; each
  training seed's value is its mean over its evaluation seeds. A single seed draws no bar. On the
  panel of the paper's condition (Town02 NoCrash busy, new weathers) the paper's Fig. 3 is drawn
  too, grey and dashed, at the hours of the study that it has (``harness.study.claims.PAPER_FIG3``).
* ``attention_png`` (``attention.png``): the last layer's attention of each method's checkpoint on
  the same frames of the expert collection (``model.attention_fig.comparison_figure_array``), with
  the target from the saliency mask below.

Drawing needs no display (the Agg canvas, no pyplot); the same inputs give the same bytes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import pandas as pd

from sumodrive.harness.study.claims import PAPER_FIG3, is_paper_condition
from sumodrive.harness.study.table import METRICS, summary

METRIC_LABELS = {"SR": "success rate (%)", "DS": "driving score", "RC": "route completion (%)",
                 "IS": "infraction score"}  # fmt: skip


def _line_label(row: dict, varying: set[str]) -> str:
    parts = [row["method"]]
    if "att_weight" in varying and row["att_weight"]:
        parts.append(f"λ {row['att_weight']}")
    for k in ("weathers", "recipe"):
        if k in varying:
            parts.append(str(row[k]))
    return " ".join(parts)


def metrics_figure(frame: pd.DataFrame, evaluations: Sequence[str], methods: Sequence[str]) -> bytes:
    """The figure of the module docstring, as PNG bytes."""
    from matplotlib.figure import Figure

    from sumodrive.harness.runs.report_figures import DPI, RUN_COLOURS, png_bytes

    table = summary(frame)
    paper_panels = {s for s, n, w in zip(frame["suite"], frame["suite_name"], frame["eval_weathers"], strict=True)
                    if is_paper_condition(n, w)}  # fmt: skip
    evaluations = [e for e in evaluations if not table.empty and e in set(table["suite"])] or list(evaluations)
    n = max(len(evaluations), 1)
    fig = Figure(figsize=(3.6 * n + 1.2, 2.6 * len(METRICS) + 0.6), dpi=DPI, layout="constrained")
    axes = fig.subplots(len(METRICS), n, squeeze=False, sharex=True)
    hours = sorted(set(table["hours"])) if not table.empty else []
    span = (hours[-1] - hours[0] if len(hours) > 1 else hours[0]) if hours else 1.0
    keys = ["method", "att_weight", "weathers", "recipe"]
    varying = {k for k in keys[1:] if not table.empty and table[k].nunique() > 1}
    lines = [] if table.empty else table[keys].drop_duplicates().to_dict("records")
    rank = {m: i for i, m in enumerate(methods)}
    lines.sort(key=lambda r: (rank.get(r["method"], len(rank)), str(r["att_weight"]), r["weathers"], r["recipe"]))
    for j, ev in enumerate(evaluations):
        for i, metric in enumerate(METRICS):
            ax = axes[i][j]
            for k, line in enumerate(lines):
                sel = table[(table["suite"] == ev) & (table[keys] == pd.Series(line)).all(axis=1)]
                sel = sel.sort_values("hours")
                if sel.empty:
                    continue
                std = [0.0 if math.isnan(s) else s for s in sel[f"{metric}_std"]]
                dodge = (k - (len(lines) - 1) / 2) * 0.015 * span  # the lines' error bars side by side
                ax.errorbar(sel["hours"] + dodge, sel[f"{metric}_mean"], yerr=std, marker="o", capsize=3, lw=1.5,
                            color=RUN_COLOURS[k % len(RUN_COLOURS)], label=_line_label(line, varying))  # fmt: skip
            if i == 0:
                ax.set_title(ev + ("\n(grey: the paper's Fig. 3)" if ev in paper_panels else ""), fontsize=10)
            if j == 0:
                ax.set_ylabel(METRIC_LABELS[metric], fontsize=9)
            if i == len(METRICS) - 1:
                ax.set_xlabel("expert hours", fontsize=9)
            if hours:
                ax.set_xticks(hours, [f"{h:g}" for h in hours])
                pad = 0.1 * (hours[-1] - hours[0]) if len(hours) > 1 else 0.5 * hours[0]
                ax.set_xlim(hours[0] - pad, hours[-1] + pad)
            if ev in paper_panels:
                _paper_lines(ax, metric, [h for h in hours if h in PAPER_FIG3])
            ax.set_ylim(*((-0.05, 1.05) if metric == "IS" else (-5, 105)))
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=8)
    if lines:
        legend: dict[str, object] = {}
        for ax in axes.flat:
            for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
                legend.setdefault(label, handle)
        fig.legend(list(legend.values()), list(legend), loc="outside upper center", ncol=min(len(legend), 4),
                   fontsize=9, frameon=False)  # fmt: skip
    return png_bytes(fig)


PAPER_STYLE = {"cilpp": ("paper: CIL++", "s", "0.55"), "att-loss": ("paper: w/ L_att (λ 10)", "D", "0.25")}


def _paper_lines(ax, metric: str, hours: Sequence[float]) -> None:
    """The paper's Fig. 3 at ``hours``: a grey dashed line per method, its band of one std as bars."""
    if not hours:
        return
    for method, (label, marker, grey) in PAPER_STYLE.items():
        mean = [PAPER_FIG3[h][method][metric][0] for h in hours]
        std = [PAPER_FIG3[h][method][metric][1] for h in hours]
        ax.errorbar(hours, mean, yerr=std, marker=marker, mfc="none", ls="--", lw=1.0, capsize=2, color=grey,
                    label=label)  # fmt: skip


def attention_png(checkpoints: Sequence[tuple[str, str]], data_dir, frames: Sequence[str]) -> bytes:
    """The attention figure of the module docstring, as PNG bytes."""
    from sumodrive.model.attention_fig import comparison_figure_array, png_bytes

    return png_bytes(comparison_figure_array(checkpoints, data_dir, frames))
