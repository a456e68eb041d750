"""``sumodrive report``: one self-contained HTML page of figures over one or more run folders.

``read_run(folder)`` reads what ``sumodrive evaluate`` wrote (``episodes.csv``, ``infractions.csv``,
``manifest.json`` where there is one) into a ``RunTables``: the per-seed and summary figures come
from the episode table through the same functions that wrote ``per_seed.csv`` and ``summary.csv``
(``harness.runs.results``) and are checked against ``summary.csv``; infractions per km are the
Leaderboard 2.x's definition (``harness.eval.scoring.infractions_per_km``: the total count over the
total driven km, whatever the run's scoring version); the
planned route of every route with a failed episode comes from the run's suite file through
``harness.maps.mapinfo.plan_route``, as the episode planned it (only when the suite file is the
run's: same sha256).

``write_report(runs, out)`` draws the figures (``harness.runs.report_figures``) and writes
``index.html`` with every figure embedded as a base64 PNG, so the one file is the whole report, and
``report.json`` (what went into it), both atomically. Several runs are drawn side by side: a bar
per run in the score and infraction figures, a map per run. A small script in the page sets
``data-figures-loaded`` / ``data-figures-total`` on ``<body>`` once every image has decoded (a
headless browser reads them back in the tests).
"""

from __future__ import annotations

import base64
import html
import json
import math
import os
import re
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from pandas.api.types import is_numeric_dtype

from sumodrive.harness.core.atomic import atomic_write_bytes, atomic_write_text
from sumodrive.harness.core.config import Suite, parse_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import DATASET, REPORT, RUN, folder_kind, prepare_out
from sumodrive.harness.eval.criteria import EVENT_TYPES
from sumodrive.harness.eval.scoring import infractions_per_km
from sumodrive.harness.runs.leaderboard import LB_KEY
from sumodrive.harness.runs.results import (
    SUMMARY_COLUMNS,
    per_seed_frame,
    read_episodes,
    read_infractions,
    summary_frame,
)
from sumodrive.sumo_scenarios import SUITES_DIR

REPORT_VERSION = 1
REPORT_KIND = "report"
PAGE, MARKER = "index.html", "report.json"
#: The infraction classes counted per km: the event types the Leaderboard counts that this harness
#: records, less outside route lanes (a distance, shown as a % in the tables).
INFRACTION_CLASSES = tuple(k for k in LB_KEY if k in EVENT_TYPES and k != "outside_route_lanes")
#: Columns of ``episodes.csv`` the report reads.
NEEDED_COLUMNS = ("route_id", "weather", "seed", "status", "success", "route_completion", "infraction_score",
                  "driving_score", "route_length_m")  # fmt: skip
SUMMARY_TOLERANCE = 1e-9  # relative: summary.csv against the figures recomputed from episodes.csv


@dataclass(frozen=True)
class RunTables:
    """One run folder as the report reads it.

    ``episodes`` / ``infractions`` the folder's tables; ``per_seed`` / ``summary`` computed from
    ``episodes`` as ``evaluate`` computes them; ``per_km`` infractions per driven km by class of
    ``INFRACTION_CLASSES``; ``routes`` (route id, (N, 2) planned waypoints [m], failed episodes) of
    every route with a failed episode (empty when the suite file is not the run's); ``town`` None
    when unknown; ``notes`` what the page should say about the folder (missing manifest, ...)."""

    folder: Path
    label: str
    suite: str
    town: str | None
    agent: str
    scoring: str
    weathers: tuple[str, ...]
    n_planned: int | None
    commit: str
    episodes: pd.DataFrame
    infractions: pd.DataFrame
    per_seed: pd.DataFrame
    summary: pd.DataFrame
    per_km: dict[str, float]
    routes: tuple[tuple[int, np.ndarray, int], ...]
    notes: tuple[str, ...]

    @property
    def n_failed(self) -> int:
        return int((self.episodes["success"] == 0).sum())


@dataclass(frozen=True)
class ReportResult:
    """What ``write_report`` wrote: the page, its size [bytes] and the number of figures in it."""

    page: Path
    size_bytes: int
    n_figures: int


# ------------------------------------------------------------------ reading run folders


def not_a_run(folder: Path) -> SumodriveError:
    """The one-line error for a folder with no ``episodes.csv``, naming run folders inside it if any."""
    if folder_kind(folder) == DATASET:
        return SumodriveError(f"{folder} is a dataset (sumodrive collect), not a run folder; pass the --out of "
                              "sumodrive evaluate")  # fmt: skip
    inside = sorted(p.parent for p in folder.glob("*/episodes.csv"))
    inside = inside or sorted(p.parent for p in folder.glob("*/*/episodes.csv"))
    if inside:
        names = " ".join(str(p) for p in inside[:6]) + (" ..." if len(inside) > 6 else "")
        return SumodriveError(f"{folder} is not a run folder (no episodes.csv) but holds {len(inside)}: pass those, "
                              f"e.g. sumodrive report {names}")  # fmt: skip
    return SumodriveError(f"{folder} is not a run folder (no episodes.csv); pass the --out of sumodrive evaluate")


def read_manifest_of(folder: Path) -> dict | None:
    """The run's ``manifest.json``, None where the folder holds only tables."""
    if not (folder / "manifest.json").is_file() or folder_kind(folder) != RUN:
        return None
    return json.loads((folder / "manifest.json").read_text())


def resolve_suite(name: str, manifest: dict | None) -> tuple[Suite | None, str]:
    """The run's suite file: the manifest's path, else the packaged suite of that name, accepted
    only with the manifest's sha256 (without a manifest, the packaged file as it is). Returns
    (suite or None, a note for the page when none is accepted or it could not be checked)."""
    want = manifest["suite"].get("sha256") if manifest else None
    paths = [Path(manifest["suite"]["path"])] if manifest and manifest["suite"].get("path") else []
    paths.append(SUITES_DIR / f"{name}.yaml")
    found = [p for p in dict.fromkeys(paths) if p.is_file()]
    for path in found:
        try:
            suite = parse_suite(path)
        except SumodriveError:
            continue
        if want is None or suite.sha256 == want:
            return suite, "" if want else f"no manifest: routes drawn from {path} as it is now"
    if found:
        return None, f"suite file {name} changed since the run (sha256 differs): routes not drawn"
    return None, f"suite {name!r} not found: routes not drawn"


def read_run(folder: str | os.PathLike, label: str | None = None) -> RunTables:
    """Read a run folder written by ``sumodrive evaluate``; a folder that is not one, or whose
    tables are damaged or disagree, is a one-line ``SumodriveError`` naming it and the fix."""
    folder = Path(folder)
    if not folder.exists():
        raise SumodriveError(f"run folder {folder} does not exist; pass the --out of sumodrive evaluate")
    if not folder.is_dir():
        raise SumodriveError(f"{folder} is a file, not a run folder; pass the --out of sumodrive evaluate")
    if not (folder / "episodes.csv").is_file() or folder_kind(folder) == DATASET:
        raise not_a_run(folder)
    manifest = read_manifest_of(folder)
    episodes = read_episodes(folder)
    check_columns(folder, episodes)
    infractions = read_infractions(folder)
    facts = run_facts(folder, manifest, episodes)
    per_seed = per_seed_frame(episodes, facts.weathers)
    summary = summary_frame(per_seed)
    check_summary(folder, summary)
    counts = infractions["type"].value_counts() if len(infractions) else pd.Series(dtype=int)
    per_km = infractions_per_km({c: int(counts.get(c, 0)) for c in INFRACTION_CLASSES},
                                episodes["route_length_m"].tolist(), episodes["route_completion"].tolist())  # fmt: skip
    notes = [] if manifest else ["no manifest.json: suite, agent and scoring read from episodes.csv"]
    suite, note = resolve_suite(facts.suite, manifest)
    notes += [note] if note else []
    town = facts.town or (suite.town if suite else None)
    notes += [] if town else ["town unknown: no map"]
    routes, missing = failed_routes(suite, episodes) if suite else ((), [])
    notes += [f"route {i} is not in suite {facts.suite}: not drawn" for i in missing]
    if facts.n_planned is not None and len(episodes) < facts.n_planned:
        notes.append(f"partial run: {len(episodes)} of {facts.n_planned} episodes recorded")
    return RunTables(folder, label or folder.name, facts.suite, town, facts.agent, facts.scoring,
                     facts.weathers, facts.n_planned, facts.commit, episodes, infractions, per_seed, summary,
                     per_km, routes, tuple(notes))  # fmt: skip


def check_columns(folder: Path, episodes: pd.DataFrame) -> None:
    """``episodes.csv`` has the ``NEEDED_COLUMNS``, numbers where numbers belong, and a row."""
    fix = "run the same evaluate again (it rewrites the tables from episodes/*.json)"
    missing = [c for c in NEEDED_COLUMNS if c not in episodes.columns]
    if missing:
        raise SumodriveError(f"{folder / 'episodes.csv'} has no column {', '.join(missing)}; {fix}")
    if episodes.empty:
        raise SumodriveError(f"{folder} holds no recorded episode yet; run its evaluate to the end first")
    text = [c for c in NEEDED_COLUMNS if c not in ("weather", "status") and not is_numeric_dtype(episodes[c])]
    if text:
        raise SumodriveError(f"{folder / 'episodes.csv'}: column {text[0]} holds a value that is not a number; {fix}")


@dataclass(frozen=True)
class RunFacts:
    """What a run was: ``suite`` name, ``town`` (None: unknown), ``agent`` and ``scoring`` names,
    ``weathers`` in the suite's order, ``n_planned`` episodes (None: unknown), git ``commit``."""

    suite: str
    town: str | None
    agent: str
    scoring: str
    weathers: tuple[str, ...]
    n_planned: int | None
    commit: str


def run_facts(folder: Path, manifest: dict | None, episodes: pd.DataFrame) -> RunFacts:
    """A run's facts from its manifest, else (a folder of tables alone) from ``episodes.csv``."""
    if manifest is None:

        def names(col: str) -> str:
            return ",".join(dict.fromkeys(episodes[col].astype(str))) if col in episodes else "?"

        weathers = tuple(dict.fromkeys(episodes["weather"]))
        return RunFacts(names("suite"), None, names("agent"), names("scoring"), weathers, None, "")
    try:
        return RunFacts(str(manifest["suite"]["name"]), manifest["suite"].get("town"), str(manifest["agent"]["name"]),
                        str(manifest["scoring"]), tuple(manifest["weathers"]), manifest.get("n_planned"),
                        str(manifest.get("git", {}).get("commit", ""))[:10])  # fmt: skip
    except (KeyError, TypeError, AttributeError) as exc:
        raise SumodriveError(f"{folder / 'manifest.json'} lacks {exc}; it is not a manifest of sumodrive evaluate "
                             "(repair it, or delete it to report the tables alone)") from None  # fmt: skip


def failed_routes(suite: Suite, episodes: pd.DataFrame) -> tuple[tuple[tuple[int, np.ndarray, int], ...], list[int]]:
    """((route id, (N, 2) planned waypoints [m], failed episodes) of every route of ``suite`` with
    a failed episode, planned as the episode planned it; route ids that ``suite`` lacks)."""
    from sumodrive.harness.maps.mapinfo import plan_route

    routes, missing = [], []
    for route_id, n in episodes[episodes["success"] == 0].groupby("route_id").size().items():
        if not 0 <= int(route_id) < len(suite.routes):
            missing.append(int(route_id))
            continue
        spec = suite.routes[int(route_id)]
        route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
        routes.append((int(route_id), route.xy, int(n)))
    return tuple(routes), missing


def check_summary(folder: Path, summary: pd.DataFrame) -> None:
    """``summary.csv`` (where there is one) must hold the figures ``summary`` recomputed from
    ``episodes.csv``; else a one-line error naming the first that differs."""
    path = folder / "summary.csv"
    if not path.is_file():
        return
    try:
        written = pd.read_csv(path, dtype={"weather": str}, keep_default_na=False, na_values=[""])
    except (OSError, ValueError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise SumodriveError(f"{path} is damaged ({type(exc).__name__}); run the same evaluate again") from None
    fix = "run the same evaluate again (it rewrites the tables from episodes/*.json)"
    if list(written.columns) != list(SUMMARY_COLUMNS) or list(written["weather"]) != list(summary["weather"]):
        raise SumodriveError(f"{path} does not match {folder / 'episodes.csv'} (other columns or weathers); {fix}")
    for col in SUMMARY_COLUMNS[1:]:
        a, b = written[col].to_numpy(float), summary[col].to_numpy(float)
        bad = ~(np.isclose(a, b, rtol=SUMMARY_TOLERANCE, atol=1e-12) | (np.isnan(a) & np.isnan(b)))
        if bad.any():
            k = int(np.argmax(bad))
            raise SumodriveError(f"{path}: {col} of weather {summary['weather'].iloc[k]} is {a[k]:g}, but "
                                 f"{folder / 'episodes.csv'} gives {b[k]:g}; {fix}")  # fmt: skip


def run_labels(folders: Sequence[Path]) -> list[str]:
    """The shortest distinct trailing parts of the folders' paths (``cilpp``, ``att-loss``;
    ``seeds-10-12/nocrash-town01-dense`` beside ``expert/nocrash-town01-dense``)."""
    parts = [Path(os.path.abspath(f)).parts for f in folders]
    for n in range(1, max(len(p) for p in parts) + 1):
        labels = ["/".join(p[-n:]) for p in parts]
        if len(set(labels)) == len(labels):
            return labels
    return [str(f) for f in folders]


def read_runs(folders: Sequence[str | os.PathLike], labels: Sequence[str] | None = None) -> list[RunTables]:
    """Read every folder, refusing one named twice, and a ``labels`` list of another length or
    with a repeat."""
    paths = [Path(f) for f in folders]
    resolved = [os.path.realpath(p) for p in paths]
    if len(set(resolved)) != len(resolved):
        twice = next(str(p) for p, r in zip(paths, resolved, strict=True) if resolved.count(r) > 1)
        raise SumodriveError(f"run folder {twice} is given twice; name each once")
    if labels is not None:
        if len(labels) != len(paths):
            raise SumodriveError(f"--labels names {len(labels)} run(s) but {len(paths)} run folder(s) are given; "
                                 "give one label per folder")  # fmt: skip
        if len(set(labels)) != len(labels) or not all(labels):
            raise SumodriveError("--labels must be distinct non-empty names, one per run folder")
    names = list(labels) if labels is not None else run_labels(paths)
    return [read_run(p, name) for p, name in zip(paths, names, strict=True)]


# ------------------------------------------------------------------ the output folder


def is_report_folder(folder: Path) -> bool:
    """A folder a previous ``sumodrive report`` wrote (its ``report.json`` says so)."""
    try:
        return json.loads((folder / MARKER).read_text()).get("kind") == REPORT_KIND
    except (OSError, UnicodeDecodeError, ValueError, AttributeError):
        return False


def prepare_report_out(out: str | os.PathLike, force: bool = False) -> Path:
    """Make ``out`` ready: a new or empty folder, or a previous report (rewritten); a non-empty
    other folder only with ``force`` (then only ``index.html`` and ``report.json`` are written in
    it); never a run folder or dataset."""
    if not str(out).strip():
        raise SumodriveError("--out is an empty string; name a folder, e.g. --out results/runs/report")
    out = Path(out)
    if out.is_dir() and any(out.iterdir()) and not is_report_folder(out) and folder_kind(out) is None and not force:
        raise SumodriveError(f"--out {out} is not empty and holds no report ({MARKER}); pass a new or empty folder, "
                             f"or --force to write {PAGE} and {MARKER} into it")  # fmt: skip
    return prepare_out(out, REPORT, foreign_ok=force)


# ------------------------------------------------------------------ the page


def fmt_pm(mean: float, std: float, digits: int = 1) -> str:
    """``mean ± std`` (``mean`` alone where the std is undefined: one seed)."""
    return f"{mean:.{digits}f}" if math.isnan(std) else f"{mean:.{digits}f} ± {std:.{digits}f}"


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def _cell(text: str) -> str:
    """A table cell; numbers (``8.5 ± 0.5``, ``150 / 150``) right-aligned."""
    numeric = re.fullmatch(r"[0-9][0-9.,/± -]*", text) is not None
    return f'<td class="n">{_e(text)}</td>' if numeric else f"<td>{_e(text)}</td>"


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    head = "".join(f"<th>{_e(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(_cell(c) for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _figure(png: bytes, alt: str, caption: str) -> str:
    data = base64.b64encode(png).decode("ascii")
    return (f'<figure><img alt="{_e(alt)}" src="data:image/png;base64,{data}">'
            f"<figcaption>{_e(caption)}</figcaption></figure>")  # fmt: skip


def runs_table(runs: Sequence[RunTables]) -> str:
    rows = []
    for r in runs:
        seeds = ",".join(str(s) for s in sorted(set(r.episodes["seed"])))
        planned = f"{len(r.episodes)} / {r.n_planned}" if r.n_planned is not None else str(len(r.episodes))
        rows.append((r.label, str(r.folder), r.suite, r.town or "?", r.agent, r.scoring, seeds, planned,
                     str(r.n_failed), r.commit))  # fmt: skip
    return _table(("run", "folder", "suite", "town", "agent", "scoring", "seeds", "episodes", "failed", "commit"), rows)


def summary_table(runs: Sequence[RunTables]) -> str:
    """Per weather (``all`` first), a row per run: seeds, episodes, SR, DS, RC, IS (mean ± std over seeds)."""
    from sumodrive.harness.runs.report_figures import RunScores, weather_groups

    rows = []
    for w in weather_groups([RunScores(r.label, r.per_seed, r.summary) for r in runs]):
        for r in runs:
            s = r.summary[r.summary["weather"] == w]
            if s.empty:
                continue
            s = s.iloc[0]
            scores = [fmt_pm(s[f"{m}_mean"], s[f"{m}_std"], 3 if m == "is" else 1) for m in ("sr", "ds", "rc", "is")]
            rows.append((w, r.label, str(int(s.n_seeds)), str(int(s.n_episodes)), *scores))
    return _table(("weather", "run", "seeds", "episodes", "SR", "DS", "RC", "IS"), rows)


def per_km_table(runs: Sequence[RunTables], classes: Sequence[str]) -> str:
    from sumodrive.harness.runs.report_figures import CLASS_STYLE

    rows = [(CLASS_STYLE[c][0], *(f"{r.per_km[c]:.3f}" for r in runs)) for c in classes]
    return _table(("infractions per km", *(r.label for r in runs)), rows)


def details(run: RunTables) -> str:
    """Per-seed figures and the failed episodes of one run, folded."""
    ps = [(r.weather, str(r.seed), str(r.n_episodes), f"{r.sr:.1f}", f"{r.ds:.1f}", f"{r.rc:.1f}", f"{r['is']:.3f}")
          for _, r in run.per_seed.iterrows()]  # fmt: skip
    n_events = run.infractions[run.infractions["type"].isin(INFRACTION_CLASSES)].groupby(
        ["route_id", "weather", "seed"]).size() if len(run.infractions) else pd.Series(dtype=int)  # fmt: skip
    failed = [(str(e.route_id), e.weather, str(e.seed), e.status, f"{e.route_completion:.1f}", f"{e.driving_score:.1f}",
               str(int(n_events.get((e.route_id, e.weather, e.seed), 0))))
              for e in run.episodes[run.episodes["success"] == 0].itertuples(index=False)]  # fmt: skip
    return (f"<details><summary>{_e(run.label)}: per seed ({len(ps)} rows), failed episodes ({len(failed)})</summary>"
            + _table(("weather", "seed", "episodes", "SR", "DS", "RC", "IS"), ps)
            + _table(("route", "weather", "seed", "status", "RC", "DS", "infractions"), failed)
            + "</details>")  # fmt: skip


CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1500px;padding:0 1em;color:#222;background:#fff}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.6em 0;font-size:.85em}
th,td{border:1px solid #ddd;padding:.2em .5em;text-align:left}th{background:#f2f2f2}
td.n{text-align:right}
figure{margin:.6em 0}img{max-width:100%;height:auto}figcaption{font-size:.8em;color:#555}
.maps{display:grid;grid-template-columns:repeat(auto-fit,minmax(420px,1fr));gap:1em}
.note{color:#a00000;font-size:.85em}details{margin:.6em 0}
"""
#: Sets ``data-figures-loaded`` (images decoded with a width) and ``data-figures-total`` on <body>.
SCRIPT = """
window.addEventListener("load", function () {
  var imgs = Array.prototype.slice.call(document.images);
  var ok = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  document.body.setAttribute("data-figures-loaded", String(ok));
  document.body.setAttribute("data-figures-total", String(imgs.length));
});
"""


SCORES_CAPTION = "Bars: the mean over seeds; whiskers: the sample std (none with one seed); dots: the seeds."
PER_KM_CAPTION = ("Count of each class over the km driven (route length × RC / 100, at least 0.001 km), as the "
                  "Leaderboard 2.x's simulation_results.json counts them.")  # fmt: skip
MAP_CAPTION = ("the planned route of every route with a failed episode (r<id>×<failed episodes>; circle: start, "
               "square: goal) and a marker where each infraction of any episode happened (outside route lanes: "
               "once, where the episode ended).")  # fmt: skip


def figure_jobs(runs: Sequence[RunTables]) -> list[tuple[str, object]]:
    """(name, function drawing PNG bytes) of every figure of the page, in page order."""
    from sumodrive.harness.maps.mapinfo import load_map
    from sumodrive.harness.runs.report_figures import (
        FailedRoute,
        RunScores,
        infractions_figure,
        map_figure,
        scores_figure,
    )

    classes = active_classes(runs)
    jobs: list[tuple[str, object]] = [
        ("scores", lambda: scores_figure([RunScores(r.label, r.per_seed, r.summary) for r in runs])),
        ("infractions", lambda: infractions_figure([r.label for r in runs], [r.per_km for r in runs], classes)),
    ]
    for r in runs:
        if r.town is None:
            continue
        events = r.infractions[r.infractions["type"].isin(INFRACTION_CLASSES)]
        routes = [FailedRoute(i, xy, n) for i, xy, n in r.routes]
        title = f"{r.label}: {r.suite} ({r.town}), {r.n_failed} of {len(r.episodes)} episodes failed"
        note = "; ".join(n for n in r.notes if "routes" in n)
        jobs.append((f"map {r.label}", lambda r=r, e=events, rt=routes, t=title, n=note: map_figure(
            load_map(r.town), rt, e, t, n)))  # fmt: skip
    return jobs


def active_classes(runs: Sequence[RunTables]) -> list[str]:
    """The infraction classes with a count in any run, in ``INFRACTION_CLASSES`` order."""
    return [c for c in INFRACTION_CLASSES if any(r.per_km[c] > 0 for r in runs)]


def render_page(runs: Sequence[RunTables], figures: dict[str, bytes], title: str, command: str) -> str:
    """The HTML page (a string): tables, the figures in ``figures`` (name -> PNG) and notes."""
    classes = active_classes(runs)
    absent = [c for c in INFRACTION_CLASSES if c not in classes]
    from sumodrive.harness.runs.report_figures import CLASS_STYLE

    parts = [
        "<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">', f"<title>{_e(title)}</title>",
        f"<style>{CSS}</style></head><body>", f"<h1>{_e(title)}</h1>",
        f"<p>{len(runs)} evaluation run(s); made by <code>{_e(command)}</code>.</p>",
        "<h2>Runs</h2>", runs_table(runs),
    ]  # fmt: skip
    for r in runs:
        parts += [f'<p class="note">{_e(r.label)}: {_e(n)}</p>' for n in r.notes]
    none_of = f" None of: {', '.join(CLASS_STYLE[c][0] for c in absent)}." if absent else ""
    maps = [(r, figures[f"map {r.label}"]) for r in runs if f"map {r.label}" in figures]
    parts += [
        "<h2>Summary: mean ± sample std over seeds</h2>", summary_table(runs),
        "<h2>SR and DS per seed and weather</h2>",
        _figure(figures["scores"], "SR and DS per weather", SCORES_CAPTION),
        "<h2>Infractions per km by class</h2>", per_km_table(runs, classes) if classes else "<p>none</p>",
        _figure(figures["infractions"], "infractions per km", PER_KM_CAPTION + none_of),
        "<h2>Failed routes and where each infraction happened</h2>",
        '<div class="maps">' + "".join(_figure(png, f"map of {r.label}", f"{r.label}: {MAP_CAPTION}")
                                       for r, png in maps) + "</div>",
    ]  # fmt: skip
    parts += ["<h2>Per seed and failed episodes</h2>", *(details(r) for r in runs)]
    parts += [f"<script>{SCRIPT}</script>", "</body></html>", ""]
    return "\n".join(parts)


def write_report(
    runs: Sequence[RunTables],
    out: str | os.PathLike,
    title: str = "sumodrive report",
    command: str = "sumodrive report",
    force: bool = False,
    progress: bool = True,
) -> ReportResult:
    """Draw the figures of ``runs`` and write ``out/index.html`` and ``out/report.json``."""
    try:
        import matplotlib  # noqa: F401
    except ModuleNotFoundError:
        raise SumodriveError('the report draws its figures with matplotlib: pip install -e ".[report]"') from None
    from tqdm import tqdm

    out = prepare_report_out(out, force)
    jobs = figure_jobs(runs)
    figures = {}
    for name, draw in tqdm(jobs, desc="figures", unit="fig", file=sys.stderr, disable=not progress, leave=False):
        figures[name] = draw()
    page = render_page(runs, figures, title, command)
    marker = {
        "kind": REPORT_KIND, "report_version": REPORT_VERSION, "command": command, "page": PAGE,
        "figures": list(figures), "runs": [{"label": r.label, "folder": str(r.folder), "suite": r.suite,
                                            "agent": r.agent, "episodes": len(r.episodes)} for r in runs],
    }  # fmt: skip
    atomic_write_text(out / MARKER, json.dumps(marker, indent=2) + "\n")  # first: a rerun may then rewrite the page
    # a title, label or path of bytes that are no UTF-8 (a surrogate escape in argv) shows as \udcff
    data = page.encode("utf-8", "backslashreplace")
    atomic_write_bytes(out / PAGE, data)
    return ReportResult(out / PAGE, len(data), len(figures))
