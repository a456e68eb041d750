"""The study against the paper: ``claims.csv`` and ``claims.md``, written beside ``study.csv``.

The paper (Porres et al., IV 2024) reports its low-data study in Fig. 3: CIL++ with and without the
Attention Loss (λ 10) on 2, 4, 6, 8 and 14 hours of Town01 busy data, driven in Town02 NoCrash busy
under the two new weathers, each point the mean over three training runs with a band of one std.
:data:`PAPER_FIG3` holds those numbers (read off the figure's data). Our cell of the same hours,
method and suite (``nocrash-town02-busy-newweather`` with its own two weathers) is put beside
each; a recipe with on-policy rounds is said so, since the paper trained on the expert hours alone.

A claim is a contrast between groups of training runs, each run's value being the mean over its
evaluation seeds (``summary.csv``'s unit):

* ``gain``: the Attention Loss against CIL++ at the same hours, weathers, recipe and suite, for SR,
  DS and RC (the paper's Fig. 3 shows a gain in each at every size); at the paper's condition it
  is the paper's claim, on the other suites our question (the paper has no number there);
* ``data``: the Attention Loss with the fewer hours against CIL++ with the more ("the dependency on
  large amounts of data diminishes": 2 h with the loss beat 4 h without in SR and DS);
* ``more-hours``: each method with more hours against itself with fewer (SR and DS; for the
  Attention Loss also IS, which the paper calls a clear improvement as data is added);
* ``encoder`` (ours): the gain with a recipe that pretrains the encoder minus the gain with the same
  recipe's counterpart that does not (a recipe named ``<name>-scratch`` beside ``<name>``), both at
  the same hours and weathers.

The verdict of a directional claim (the first three): with fewer than two training runs in a group,
``unclear`` (one run: the direction only); else the difference of means and its 95 % Welch interval
(Welch-Satterthwaite degrees of freedom; runs of different cells are independent trainings):
``holds`` when the interval lies above 0, ``does not hold`` when the difference is not above 0,
``unclear`` when it is above 0 but the interval reaches 0. The encoder contrast has no direction
claimed: ``larger``/``smaller with the pretrained encoder`` when its interval excludes 0, ``no
difference shown`` when it does not.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import pandas as pd

from sumodrive.harness.study.table import METRICS

PAPER_SUITE, PAPER_WEATHERS = "nocrash-town02-busy-newweather", frozenset({"WetSunset", "SoftRainSunset"})
PAPER_ATT_WEIGHT = 10.0

#: Fig. 3 of the paper: hours -> method -> metric -> (mean, std over its three training runs)
PAPER_FIG3: dict[float, dict[str, dict[str, tuple[float, float]]]] = {}
_FIG3 = {  # metric: (method: (means at 2, 4, 6, 8, 14 h), (upper edges of the band: mean + std))
    "SR": {"cilpp": ((1.33, 16.0, 35.33, 30.0, 41.33), (2.49, 19.46, 39.5, 38.72, 49.42)),
           "att-loss": ((34.0, 65.33, 77.33, 68.0, 79.33), (43.17, 74.35, 85.42, 75.21, 92.35))},
    "DS": {"cilpp": ((23.73, 40.4533, 55.425, 52.637, 60.45), (24.5052, 43.5759, 58.8506, 57.3535, 65.0506)),
           "att-loss": ((51.694, 74.295, 83.9777, 76.903, 85.6747), (56.1886, 81.8609, 88.9917, 80.5362, 93.5186))},
    "RC": {"cilpp": ((32.3207, 52.024, 67.5827, 66.6167, 73.033), (34.6803, 54.7209, 71.0906, 69.4192, 77.2117)),
           "att-loss": ((66.0583, 83.9703, 89.1713, 84.6963, 91.129), (67.774, 91.2028, 94.4171, 89.2861, 97.3361))},
    "IS": {"cilpp": ((0.7277, 0.7253, 0.7553, 0.7283, 0.7697), (0.7638, 0.7639, 0.7668, 0.7567, 0.7948)),
           "att-loss": ((0.7163, 0.84, 0.9107, 0.8663, 0.9210), (0.7572, 0.8753, 0.9294, 0.8796, 0.9663))},
}  # fmt: skip
for _metric, _methods in _FIG3.items():
    for _method, (_means, _uppers) in _methods.items():
        for _h, _m, _u in zip((2.0, 4.0, 6.0, 8.0, 14.0), _means, _uppers, strict=True):
            PAPER_FIG3.setdefault(_h, {}).setdefault(_method, {})[_metric] = (_m, round(_u - _m, 4))

GAIN_METRICS = ("SR", "DS", "RC")
DATA_METRICS = ("SR", "DS")
COLUMNS = ("claim", "kind", "suite", "paper_condition", "metric", "hours", "weathers", "recipe", "att_weight",
           "text", "paper", "a", "a_mean", "a_std", "a_n", "b", "b_mean", "b_std", "b_n", "diff", "ci_low",
           "ci_high", "verdict")  # fmt: skip


@dataclass(frozen=True)
class Group:
    """Training runs of one cell setting: their per-run values of one metric."""

    label: str
    values: tuple[float, ...]

    @property
    def n(self) -> int:
        return len(self.values)

    @property
    def mean(self) -> float:
        return sum(self.values) / self.n if self.values else math.nan

    @property
    def std(self) -> float:
        if self.n < 2:
            return math.nan
        m = self.mean
        return math.sqrt(sum((v - m) ** 2 for v in self.values) / (self.n - 1))


def contrast(terms: Sequence[tuple[float, Group]], level: float = 0.95) -> tuple[float, float, float]:
    """``sum(sign * mean)`` over ``terms`` and its ``level`` Welch interval ``(diff, low, high)``
    (NaN bounds when a group has fewer than two runs; the point itself when every spread is 0)."""
    from scipy.stats import t

    diff = sum(s * g.mean for s, g in terms)
    if any(g.n < 2 for _, g in terms):
        return diff, math.nan, math.nan
    parts = [g.std**2 / g.n for _, g in terms]
    se2 = sum(parts)
    if se2 == 0.0:
        return diff, diff, diff
    df = se2**2 / sum(p**2 / (g.n - 1) for p, (_, g) in zip(parts, terms, strict=True))
    half = float(t.ppf(0.5 + level / 2, df)) * math.sqrt(se2)
    return diff, diff - half, diff + half


def directional_verdict(diff: float, low: float) -> str:
    """The verdict of a claim that ``diff`` is above 0 (module docstring)."""
    if math.isnan(diff):
        return "unclear (no runs)"
    if math.isnan(low):
        return "unclear (one training run: direction only)"
    if diff <= 0:
        return "does not hold"
    return "holds" if low > 0 else "unclear (within the spread)"


def encoder_verdict(diff: float, low: float, high: float) -> str:
    """The verdict of the encoder contrast (module docstring): it has no direction claimed."""
    if math.isnan(diff):
        return "unclear (no runs)"
    if math.isnan(low):
        return "unclear (one training run: direction only)"
    if low > 0:
        return "larger with the pretrained encoder"
    if high < 0:
        return "smaller with the pretrained encoder"
    return "no difference shown"


def _weight(x) -> str:
    return "" if x is None or (isinstance(x, float) and math.isnan(x)) or x == "" else f"{float(x):g}"


def per_run(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per training run (cell) and evaluation: each metric's mean over its evaluation seeds."""
    keys = ["suite", "suite_name", "eval_weathers", "method", "att_weight", "hours", "weathers", "recipe",
            "train_seed", "round_hours"]  # fmt: skip
    f = frame.assign(att_weight=frame["att_weight"].map(_weight))
    return f.groupby(keys, sort=False, dropna=False)[list(METRICS)].mean().reset_index()


def is_paper_condition(suite_name: str, eval_weathers: str) -> bool:
    return suite_name == PAPER_SUITE and frozenset(str(eval_weathers).split(",")) == PAPER_WEATHERS


def claims_frame(frame: pd.DataFrame, pretrains: Mapping[str, bool]) -> pd.DataFrame:
    """Every claim (module docstring) that ``frame`` (``study.csv``'s rows) can test, in order: per
    evaluation and training setting (weathers, recipe), CIL++'s hours claims, then per λ the gains,
    the data claims, the Attention Loss's hours claims and the encoder contrasts. ``pretrains``:
    recipe name -> whether it pretrains the encoder."""
    if frame.empty:
        return pd.DataFrame(columns=list(COLUMNS))
    runs = per_run(frame)
    rows: list[dict] = []

    def group(sel: pd.DataFrame, hours: float, metric: str, label: str) -> Group:
        sel = sel[sel["hours"] == hours].sort_values("train_seed")
        return Group(f"{label} {hours:g} h", tuple(float(v) for v in sel[metric]))

    def paper(on: bool, hours: float, method: str, metric: str) -> float:
        return PAPER_FIG3.get(float(hours), {}).get(method, {}).get(metric, (math.nan,))[0] if on else math.nan

    def add(kind: str, text: str, where: dict, metric: str, hours: str, paper_diff: float, terms, a: tuple,
            b: tuple, verdict) -> None:
        diff, low, high = contrast(terms)
        rows.append({"claim": len(rows) + 1, "kind": kind, **where, "metric": metric, "hours": hours, "text": text,
                     "paper": paper_diff, "a": a[0], "a_mean": a[1].mean, "a_std": a[1].std, "a_n": a[1].n,
                     "b": b[0], "b_mean": b[1].mean, "b_std": b[1].std, "b_n": b[1].n, "diff": diff,
                     "ci_low": low, "ci_high": high, "verdict": verdict(diff, low, high)})  # fmt: skip

    def directional(diff, low, high):
        return directional_verdict(diff, low)

    def pairs(hours):
        return [(s, lg) for i, s in enumerate(hours) for lg in hours[i + 1:]]

    def more_hours(sel, method, label, where, on, metrics) -> None:
        for small, large in pairs(sorted(set(sel["hours"]))):
            for m in metrics:
                a, b = group(sel, large, m, method), group(sel, small, m, method)
                add("more-hours", f"{label} gains {m} from {small:g} h to {large:g} h", where, m,
                    f"{small:g}/{large:g}", paper(on, large, method, m) - paper(on, small, method, m),
                    [(1.0, a), (-1.0, b)], (a.label, a), (b.label, b), directional)  # fmt: skip

    for ev, er in runs.groupby("suite", sort=False):
        at_paper = is_paper_condition(er["suite_name"].iloc[0], er["eval_weathers"].iloc[0])
        for weathers, recipe in dict.fromkeys(zip(er["weathers"], er["recipe"], strict=True)):
            setting = er[(er["weathers"] == weathers) & (er["recipe"] == recipe)]
            cil = setting[setting["method"] == "cilpp"]
            base = {"suite": ev, "weathers": weathers, "recipe": recipe}
            more_hours(cil, "cilpp", "CIL++", {**base, "paper_condition": at_paper, "att_weight": ""}, at_paper,
                       DATA_METRICS)  # fmt: skip
            for w in dict.fromkeys(setting.loc[setting["method"] == "att-loss", "att_weight"]):
                att = setting[(setting["method"] == "att-loss") & (setting["att_weight"] == w)]
                on = at_paper and float(w) == PAPER_ATT_WEIGHT
                where = {**base, "paper_condition": on, "att_weight": w}
                hours = sorted(set(att["hours"]) & set(cil["hours"]))
                for h in hours:
                    for m in GAIN_METRICS:
                        a, b = group(att, h, m, "att-loss"), group(cil, h, m, "cilpp")
                        add("gain", f"the Attention Loss raises {m} at {h:g} h", where, m, f"{h:g}",
                            paper(on, h, "att-loss", m) - paper(on, h, "cilpp", m), [(1.0, a), (-1.0, b)],
                            (a.label, a), (b.label, b), directional)  # fmt: skip
                for small, large in pairs(hours):
                    for m in DATA_METRICS:
                        a, b = group(att, small, m, "att-loss"), group(cil, large, m, "cilpp")
                        add("data", f"the Attention Loss on {small:g} h beats CIL++ on {large:g} h in {m}", where,
                            m, f"{small:g}/{large:g}", paper(on, small, "att-loss", m) - paper(on, large, "cilpp", m),
                            [(1.0, a), (-1.0, b)], (a.label, a), (b.label, b), directional)  # fmt: skip
                more_hours(att, "att-loss", "the Attention Loss", where, on, (*DATA_METRICS, "IS"))
                # the encoder: this recipe's gain against that of its counterpart without pretraining
                scratch = f"{recipe}-scratch"
                if not (pretrains.get(recipe) and scratch in pretrains and not pretrains[scratch]):
                    continue
                other = er[(er["weathers"] == weathers) & (er["recipe"] == scratch)]
                att_x = other[(other["method"] == "att-loss") & (other["att_weight"] == w)]
                cil_x = other[other["method"] == "cilpp"]
                for h in sorted(set(hours) & set(att_x["hours"]) & set(cil_x["hours"])):
                    for m in DATA_METRICS:
                        terms = [(1.0, group(att, h, m, "att-loss")), (-1.0, group(cil, h, m, "cilpp")),
                                 (-1.0, group(att_x, h, m, "att-loss")), (1.0, group(cil_x, h, m, "cilpp"))]
                        text = f"the Attention Loss's gain in {m} at {h:g} h, with the pretrained encoder or without"
                        add("encoder", text, {**where, "paper_condition": False, "recipe": f"{recipe} vs {scratch}"},
                            m, f"{h:g}", math.nan, terms, (f"gain with {recipe}", _difference(terms[:2])),
                            (f"gain with {scratch}", _difference(terms[2:], -1.0)), encoder_verdict)  # fmt: skip
    return pd.DataFrame(rows, columns=list(COLUMNS))


@dataclass(frozen=True)
class _Diff:
    """A difference of two groups' means shown as a group: its value and the smaller group's n."""

    mean: float
    n: int
    std: float = math.nan


def _difference(terms, sign: float = 1.0) -> _Diff:
    return _Diff(sign * sum(s * g.mean for s, g in terms), min(g.n for _, g in terms))


# ------------------------------------------------------------------ the markdown


def _fmt(metric: str, x: float) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    digits = 3 if metric == "IS" else 1
    return f"{round(x, digits) + 0.0:.{digits}f}"  # + 0.0: no "-0.0"


def _pm(metric: str, mean: float, std: float, n: int | None = None) -> str:
    if mean is None or (isinstance(mean, float) and math.isnan(mean)):
        return "—"
    text = _fmt(metric, mean) + ("" if std is None or math.isnan(std) else f" ± {_fmt(metric, std)}")
    return text + ("" if n is None else f" (n={n})")


def beside_paper(frame: pd.DataFrame) -> pd.DataFrame:
    """The paper's Fig. 3 beside our cells at the paper's condition: a row per hours (of both),
    recipe, weathers and metric with the paper's and our mean ± std of each method."""
    cols = ["hours", "recipe", "weathers", "round_hours", "metric", "paper_cilpp", "paper_att_loss", "cilpp",
            "att_loss"]  # fmt: skip
    if frame.empty:
        return pd.DataFrame(columns=cols)
    runs = per_run(frame)
    runs = runs[[is_paper_condition(s, w) for s, w in zip(runs["suite_name"], runs["eval_weathers"], strict=True)]]
    runs = runs[(runs["method"] == "cilpp") | (runs["att_weight"] == f"{PAPER_ATT_WEIGHT:g}")]
    rows = []
    for (hours, recipe, weathers), g in runs.groupby(["hours", "recipe", "weathers"], sort=True):
        paper = PAPER_FIG3.get(float(hours), {})
        for m in METRICS:
            row = {"hours": hours, "recipe": recipe, "weathers": weathers,
                   "round_hours": float(g["round_hours"].mean()), "metric": m}  # fmt: skip
            for method, key in (("cilpp", "cilpp"), ("att-loss", "att_loss")):
                p = paper.get(method, {}).get(m)
                row[f"paper_{key}"] = "—" if p is None else _pm(m, *p)
                sel = g[g["method"] == method]
                grp = Group(method, tuple(float(v) for v in sel[m]))
                row[key] = _pm(m, grp.mean, grp.std, grp.n) if grp.n else "—"
            rows.append(row)
    return pd.DataFrame(rows, columns=cols)


def _md_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def claims_markdown(frame: pd.DataFrame, claims: pd.DataFrame, title: str) -> str:
    """``claims.md``: the paper's Fig. 3 beside ours, then every claim with its verdict."""
    out = [f"# {title}: against the paper", "",
           "Written by `sumodrive study` from `study.csv` (`harness/study/claims.py` has the rules). Each "
           "value is the mean ± sample std over training runs (n), each run the mean over its evaluation seeds.",
           ""]  # fmt: skip
    side = beside_paper(frame)
    out += ["## Beside the paper's Fig. 3 (Town02 NoCrash busy, new weathers)", ""]
    if side.empty:
        out += ["No cell has finished an evaluation of the paper's condition yet.", ""]
    else:
        out += ["The paper trained on the expert hours alone; a cell whose recipe adds on-policy rounds says how "
                "many hours it drove itself (rounds).", ""]  # fmt: skip
        rows = [[f"{r['hours']:g} h", f"{r['recipe']} (rounds {r['round_hours']:.2f} h)", r["weathers"], r["metric"],
                 r["paper_cilpp"], r["paper_att_loss"], r["cilpp"], r["att_loss"]]
                for r in side.to_dict("records")]  # fmt: skip
        out += [_md_table(["expert hours", "recipe", "training weathers", "metric", "paper CIL++",
                           "paper w/ L_att", "ours cilpp", "ours att-loss"], rows), ""]  # fmt: skip
    out += ["## Claims", ""]
    if claims.empty:
        out += ["No claim can be tested yet: the table needs finished cells of both methods.", ""]
        return "\n".join(out)
    out += ["Verdicts: with two or more training runs per group, the difference of means and its 95 % Welch "
            "interval; *holds* when the interval lies above 0, *does not hold* when the difference is not above 0, "
            "*unclear* otherwise. With one run a group gives the direction only. *paper*: the same difference in "
            "the paper's Fig. 3 (— where the paper has no number).", ""]  # fmt: skip
    rows = []
    for r in claims.to_dict("records"):
        m = r["metric"]
        where = r["suite"] + (" (paper's condition)" if r["paper_condition"] else "")
        ours = f"{_pm(m, r['a_mean'], r['a_std'], r['a_n'])} vs {_pm(m, r['b_mean'], r['b_std'], r['b_n'])}"
        ci = "—" if math.isnan(r["ci_low"]) else f"[{_fmt(m, r['ci_low'])}, {_fmt(m, r['ci_high'])}]"
        rows.append([r["claim"], r["text"], where, f"{r['recipe']}, {r['weathers']}", _fmt(m, r["paper"]), ours,
                     _fmt(m, r["diff"]), ci, f"**{r['verdict']}**"])  # fmt: skip
    out += [_md_table(["#", "claim", "suite", "recipe, weathers", "paper", "ours (a vs b)", "difference",
                       "95 % interval", "verdict"], rows), ""]  # fmt: skip
    return "\n".join(out)
