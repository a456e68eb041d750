"""``sumodrive report``: one self-contained HTML page of figures over one or more run folders.

``read_run(folder)`` reads what ``sumodrive evaluate`` wrote (``episodes.csv``, ``infractions.csv``,
``manifest.json`` where there is one, the step logs ``steps/<tag>.csv.gz``) into a ``RunTables``:
the per-seed and summary figures come from the episode table through the same functions that wrote
``per_seed.csv`` and ``summary.csv`` (``harness.runs.results``) and are checked against
``summary.csv``; infractions per km are the Leaderboard 2.x's definition
(``harness.eval.scoring.infractions_per_km``: the total count over the total driven km, whatever
the run's scoring version) for every class its statistics manager counts that sumodrive records
(``INFRACTION_CLASSES``; outside route lanes as the km driven outside them); the planned route of
every route of the run comes from the run's suite file through ``harness.maps.mapinfo.plan_route``,
as the episode planned it (only when the suite file is the run's: same sha256); the trajectory each
episode drove comes from its step log, read as ``replay`` reads it (``results.read_steps``).

``write_report(runs, out)`` draws the figures (``harness.runs.report_figures``) and writes
``index.html`` with every figure embedded as a base64 PNG, so the one file is the whole report, and
``report.json`` (what went into it), both atomically. Several runs are drawn side by side: a bar
per run in the score and infraction figures, a row per run in the route table, a map per run; runs
scored by different Leaderboard versions get a warning at the top. Figures are shown at their own
size (no scaling), so their text is as large on the page as ``report_figures.MIN_FONT_PX``. A small
script in the page sets ``data-figures-loaded`` / ``data-figures-total`` on ``<body>`` once every
image has decoded, and ``data-min-font-px`` / ``data-min-image-scale`` (the smallest text and the
smallest image scale on the page; a headless browser reads them back in the tests).
"""

from __future__ import annotations

import base64
import html
import json
import math
import os
import re
import sys
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd
from pandas.api.types import is_numeric_dtype

from sumodrive.harness.core.atomic import atomic_write_bytes, atomic_write_text
from sumodrive.harness.core.config import Suite, parse_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import DATASET, REPORT, RUN, folder_kind, prepare_out
from sumodrive.harness.eval.criteria import EVENT_TYPES
from sumodrive.harness.eval.scoring import infractions_per_km
from sumodrive.harness.runs.leaderboard import LB_KEY, VALUE_KEYS
from sumodrive.harness.runs.results import (
    SUMMARY_COLUMNS,
    EpisodeKey,
    Journal,
    is_error_status,
    per_seed_frame,
    read_episodes,
    read_infractions,
    read_steps,
    summary_frame,
)
from sumodrive.sumo_scenarios import SUITES_DIR

REPORT_VERSION = 2  # 2: the route table, trajectories on the maps, every Leaderboard class per km
REPORT_KIND = "report"
PAGE, MARKER = "index.html", "report.json"
#: Every infraction class the Leaderboard's statistics manager counts per driven km, in the order of
#: its 2.x labels (1.0's nine, then 2.x's yield to an emergency vehicle, scenario timeouts, min speed).
LB_CLASSES = tuple({v: k for k, v in LB_KEY.items()}[key] for key in VALUE_KEYS["lb21"])
#: Those an episode of sumodrive can record (its event types): every one but yield to an emergency
#: vehicle. Outside route lanes is counted as the Leaderboard 2.x counts it: km driven outside them.
INFRACTION_CLASSES = tuple(k for k in LB_CLASSES if k in EVENT_TYPES)
#: Leaderboard classes sumodrive does not detect (the page says so rather than print zeros).
NOT_MEASURED = {
    "yield_emergency_vehicle": "sumodrive's traffic has no emergency vehicles",
    "min_speed": "sumodrive has no minimum-speed checkpoints yet",
}
#: The Leaderboard versions of the scoring names (``manifest.json``'s ``scoring``).
LEADERBOARD_VERSION = {"lb1": "Leaderboard 1.0", "lb2": "Leaderboard 2.0", "lb21": "Leaderboard 2.1"}
#: Columns of ``episodes.csv`` the report reads.
NEEDED_COLUMNS = ("route_id", "weather", "seed", "status", "success", "route_completion", "infraction_score",
                  "driving_score", "route_length_m")  # fmt: skip
SUMMARY_TOLERANCE = 1e-9  # relative: summary.csv against the figures recomputed from episodes.csv


class MapRoute(NamedTuple):
    """A route of a run: ``route_id``, ``xy`` (N, 2) its planned waypoints [m], ``n_failed`` of its
    ``n_episodes`` episodes failed."""

    route_id: int
    xy: np.ndarray
    n_failed: int
    n_episodes: int


class Drive(NamedTuple):
    """The trajectory an episode drove: its ``route_id``, ``xy`` (T, 2) the ego's centre after each
    step [m] (its step log's ``x_m``, ``y_m``), whether the episode ``failed``."""

    route_id: int
    xy: np.ndarray
    failed: bool


@dataclass(frozen=True)
class RunTables:
    """One run folder as the report reads it.

    ``episodes`` / ``infractions`` the folder's tables; ``per_seed`` / ``summary`` computed from
    ``episodes`` as ``evaluate`` computes them; ``per_km`` infractions per driven km by class of
    ``INFRACTION_CLASSES`` (outside route lanes: km outside them per km); ``routes`` every route of
    the run with its planned waypoints and failures (empty when the suite file is not the run's);
    ``drives`` the trajectory of every driven episode with a step log (identical ones, a weather-blind
    agent's, once); ``map_note`` what the map cannot show (episodes without a step log), "" when
    nothing; ``town`` None when unknown; ``notes`` what the page should say about the folder
    (missing manifest, step logs, ...)."""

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
    routes: tuple[MapRoute, ...]
    drives: tuple[Drive, ...]
    map_note: str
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
    per_km = per_km_of(episodes, infractions)
    notes = [] if manifest else ["no manifest.json: suite, agent and scoring read from episodes.csv"]
    suite, note = resolve_suite(facts.suite, manifest)
    notes += [note] if note else []
    town = facts.town or (suite.town if suite else None)
    notes += [] if town else ["town unknown: no map"]
    routes, missing = run_routes(suite, episodes) if suite else ((), [])
    notes += [f"route {i} is not in suite {facts.suite}: not drawn" for i in missing]
    drives, map_note = run_drives(folder, episodes)
    notes += [map_note] if map_note else []
    if facts.n_planned is not None and len(episodes) < facts.n_planned:
        notes.append(f"partial run: {len(episodes)} of {facts.n_planned} episodes recorded")
    return RunTables(folder, label or folder.name, facts.suite, town, facts.agent, facts.scoring,
                     facts.weathers, facts.n_planned, facts.commit, episodes, infractions, per_seed, summary,
                     per_km, routes, drives, map_note, tuple(notes))  # fmt: skip


def per_km_of(episodes: pd.DataFrame, infractions: pd.DataFrame) -> dict[str, float]:
    """Per class of ``INFRACTION_CLASSES``: its events over the km driven, as the Leaderboard 2.x
    counts them (``infractions_per_km``); outside route lanes as the km driven outside them (each
    episode's % of its completed distance, ``episodes.csv``) over the km driven."""
    counts = infractions["type"].value_counts() if len(infractions) else pd.Series(dtype=int)
    values: dict[str, float] = {c: int(counts.get(c, 0)) for c in INFRACTION_CLASSES}
    length, rc = episodes["route_length_m"].to_numpy(float), episodes["route_completion"].to_numpy(float)
    outside = episodes["outside_route_lanes"].to_numpy(float) if "outside_route_lanes" in episodes else 0.0 * rc
    values["outside_route_lanes"] = float(np.sum(outside / 100.0 * length * rc / 100.0)) / 1000.0  # [km]
    return infractions_per_km(values, length.tolist(), rc.tolist())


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


def run_routes(suite: Suite, episodes: pd.DataFrame) -> tuple[tuple[MapRoute, ...], list[int]]:
    """(every route of ``suite`` that ``episodes`` drove, planned as the episode planned it, with its
    failed and total episodes; route ids that ``suite`` lacks)."""
    from sumodrive.harness.maps.mapinfo import plan_route

    routes, missing = [], []
    for route_id, g in episodes.groupby("route_id", sort=True):
        if not 0 <= int(route_id) < len(suite.routes):
            missing.append(int(route_id))
            continue
        spec = suite.routes[int(route_id)]
        route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
        routes.append(MapRoute(int(route_id), route.xy, int((g["success"] == 0).sum()), len(g)))
    return tuple(routes), missing


def driven(row) -> bool:
    """An episode that was driven, so has a step log: not an error (which drove nothing)."""
    return not is_error_status(str(row.status)) and int(getattr(row, "steps", 1)) > 0


def run_drives(folder: Path, episodes: pd.DataFrame) -> tuple[tuple[Drive, ...], str]:
    """(the trajectory of every driven episode of ``episodes`` from its step log, in row order, an
    identical one (same route and ``trajectory_sha256``: a weather-blind agent's drive recorded for
    each weather, a stationary agent's on every seed) once; what is missing, for the map and the
    page: "" when every driven episode's trajectory is drawn, from its own log or an identical
    one's)."""
    journal = Journal(folder)
    drives: dict[tuple, Drive] = {}
    absent, damaged, n_driven = [], {}, 0  # by the drive they would have drawn
    for row in episodes.itertuples(index=False):
        if not driven(row):
            continue
        n_driven += 1
        key = EpisodeKey(int(row.route_id), str(row.weather), int(row.seed))
        sha = str(getattr(row, "trajectory_sha256", "") or "")
        same = (key.route_id, sha) if sha else key
        if same in drives:
            failed = drives[same].failed or int(row.success) == 0
            drives[same] = drives[same]._replace(failed=failed)
            continue
        path = journal.steps_path(key)
        if not path.is_file():
            absent.append(same)
            continue
        try:
            frame = read_steps(path)
        except SumodriveError:
            damaged[path.name] = same
            continue
        drives[same] = Drive(key.route_id, frame[["x_m", "y_m"]].to_numpy(float), int(row.success) == 0)
    # an episode without a (readable) log whose identical drive another episode's log gave is drawn
    absent = [a for a in absent if a not in drives]
    damaged = [name for name, same in damaged.items() if same not in drives]
    parts = []
    if absent:
        where = "" if (folder / "steps").is_dir() else ", no steps/ folder"
        what = "no trajectory" if len(absent) == n_driven else "their trajectories are not"
        parts.append(f"no step log for {len(absent)} of {n_driven} driven episodes{where}: {what} drawn")
    if damaged:
        more = " ..." if len(damaged) > 3 else ""
        parts.append(f"{len(damaged)} step log(s) damaged, not drawn: {', '.join(damaged[:3])}{more}")
    return tuple(drives.values()), "; ".join(parts)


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


def png_size(png: bytes) -> tuple[int, int]:
    """(width, height) [px] of a PNG, from its header."""
    return int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")


def _figure(png: bytes, alt: str, caption: str, attrs: str = "") -> str:
    """A figure shown at its own size (``width`` / ``height`` its pixels: never scaled down, so its
    text stays as large as it was drawn), its caption no wider."""
    data = base64.b64encode(png).decode("ascii")
    w, h = png_size(png)
    return (f'<figure{attrs} style="width:{w}px"><img alt="{_e(alt)}" width="{w}" height="{h}" '
            f'src="data:image/png;base64,{data}"><figcaption>{_e(caption)}</figcaption></figure>')  # fmt: skip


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


#: Class names in the route table's header (short: one column each).
SHORT_NAME = {
    "collision_pedestrian": "collisions pedestrian", "collision_vehicle": "collisions vehicle",
    "collision_layout": "collisions layout", "red_light": "red light", "stop_sign": "stop sign",
    "outside_route_lanes": "outside route lanes %", "route_deviation": "route deviation", "timeout": "route timeout",
    "agent_blocked": "agent blocked", "yield_emergency_vehicle": "yield emergency vehicle",
    "scenario_timeout": "scenario timeout", "min_speed": "min speed",
}  # fmt: skip


def class_name(c: str) -> str:
    from sumodrive.harness.runs.report_figures import CLASS_STYLE

    return CLASS_STYLE[c][0] if c in CLASS_STYLE else c.replace("_", " ")


def per_km_table(runs: Sequence[RunTables]) -> str:
    """A row per class the Leaderboard counts (``LB_CLASSES``), a column per run: its count per km
    driven (outside route lanes: km outside them per km), ``not measured`` for a class sumodrive
    does not detect."""
    from sumodrive.harness.runs.report_figures import PER_KM_NAME

    rows = []
    for c in LB_CLASSES:
        measured = c in INFRACTION_CLASSES and (c not in NOT_MEASURED or any(r.per_km[c] > 0 for r in runs))
        name = PER_KM_NAME.get(c, class_name(c))
        rows.append((name, *((f"{r.per_km[c]:.3f}" if measured else "not measured") for r in runs)))
    return _table(("per km driven", *(r.label for r in runs)), rows)


def episode_counts(run: RunTables) -> pd.DataFrame:
    """Events of each class of ``INFRACTION_CLASSES`` per episode: index (route_id, weather, seed)."""
    inf = run.infractions[run.infractions["type"].isin(INFRACTION_CLASSES)]
    if inf.empty:
        return pd.DataFrame(columns=list(INFRACTION_CLASSES), index=pd.MultiIndex.from_tuples(
            [], names=["route_id", "weather", "seed"]), dtype=int)  # fmt: skip
    return inf.groupby(["route_id", "weather", "seed", "type"]).size().unstack("type", fill_value=0).reindex(
        columns=list(INFRACTION_CLASSES), fill_value=0)  # fmt: skip


def infraction_text(counts, outside_pct: float) -> str:
    """``collision with a vehicle 2, outside route lanes 3.6 %``; ``none``."""
    parts = [f"{class_name(c)} {int(counts.get(c, 0))}" for c in INFRACTION_CLASSES
             if c != "outside_route_lanes" and counts.get(c, 0)]  # fmt: skip
    if outside_pct > 0:
        parts.insert(5, f"outside route lanes {outside_pct:.1f} %")
    return ", ".join(parts) or "none"


def route_classes(runs: Sequence[RunTables]) -> list[str]:
    """The classes with an event in any run (outside route lanes: a % above 0 in any episode), in
    ``INFRACTION_CLASSES`` order: the route table's columns."""
    out = []
    for c in INFRACTION_CLASSES:
        if c == "outside_route_lanes":
            hit = any((r.episodes.get("outside_route_lanes", pd.Series(dtype=float)) > 0).any() for r in runs)
        else:
            hit = any(len(r.infractions) and (r.infractions["type"] == c).any() for r in runs)
        if hit:
            out.append(c)
    return out


def status_text(statuses: Sequence[str]) -> str:
    """The statuses of a route's episodes without ``Failed - `` and an error's message, most
    frequent first: ``Timeout``; ``Collision ×2, Completed ×1``."""
    short = [st.split(": ", 1)[0].removeprefix("Failed - ") for st in statuses]
    if len(short) == 1:
        return short[0]
    return ", ".join(f"{st} ×{n}" for st, n in sorted(Counter(short).items(), key=lambda kv: (-kv[1], kv[0])))


def route_table(runs: Sequence[RunTables]) -> str:
    """A row per route and run (routes of the same suite side by side; a route another run of its
    suite lacks: ``not run``): episodes, their statuses, mean RC and DS, and the events of each class
    with any (``route_classes``) summed over the route's episodes (outside route lanes: the mean %)."""
    classes = route_classes(runs)
    suites = list(dict.fromkeys(r.suite for r in runs))
    keys = sorted({(r.suite, int(i)) for r in runs for i in r.episodes["route_id"]},
                  key=lambda k: (suites.index(k[0]), k[1]))  # fmt: skip
    head = ["route", "run", "episodes", "status", "RC", "DS", *(SHORT_NAME[c] for c in classes)]
    body = []
    counts = {r.label: episode_counts(r) for r in runs}
    for suite, route_id in keys:
        name = f"r{route_id}" if len(suites) == 1 else f"{suite} r{route_id}"
        for r in runs:
            if r.suite != suite:
                continue
            g = r.episodes[r.episodes["route_id"] == route_id]
            if g.empty:
                body.append(f'<tr class="none"><td>{_e(name)}</td><td>{_e(r.label)}</td>'
                            f'<td colspan="{len(head) - 2}">not run</td></tr>')  # fmt: skip
                continue
            c = counts[r.label]
            idx = [k for k in zip(g["route_id"], g["weather"], g["seed"], strict=True) if k in c.index]
            summed = c.loc[idx].sum() if idx else pd.Series(0, index=c.columns)
            cells = [str(len(g)), status_text(list(g["status"])), f"{g['route_completion'].mean():.1f}",
                     f"{g['driving_score'].mean():.1f}"]  # fmt: skip
            for cls in classes:
                if cls == "outside_route_lanes":
                    cells.append(f"{g['outside_route_lanes'].mean():.1f}")
                else:
                    cells.append(str(int(summed.get(cls, 0))))
            failed = bool((g["success"] == 0).any())
            row = f"<td>{_e(name)}</td><td>{_e(r.label)}</td>" + "".join(_cell(x) for x in cells)
            body.append(f'<tr class="failed">{row}</tr>' if failed else f"<tr>{row}</tr>")
    header = "".join(f"<th>{_e(h)}</th>" for h in head)
    return f'<table id="routes"><thead><tr>{header}</tr></thead><tbody>{"".join(body)}</tbody></table>'


def details(run: RunTables) -> str:
    """Per-seed figures and the failed episodes of one run (their infractions by class), folded."""
    ps = [(r.weather, str(r.seed), str(r.n_episodes), f"{r.sr:.1f}", f"{r.ds:.1f}", f"{r.rc:.1f}", f"{r['is']:.3f}")
          for _, r in run.per_seed.iterrows()]  # fmt: skip
    counts = episode_counts(run)
    failed = []
    for e in run.episodes[run.episodes["success"] == 0].itertuples(index=False):
        key = (e.route_id, e.weather, e.seed)
        c = counts.loc[key] if key in counts.index else {}
        failed.append((str(e.route_id), e.weather, str(e.seed), e.status, f"{e.route_completion:.1f}",
                       f"{e.driving_score:.1f}", infraction_text(c, float(getattr(e, "outside_route_lanes", 0.0)))))
    return (f"<details><summary>{_e(run.label)}: per seed ({len(ps)} rows), failed episodes ({len(failed)})</summary>"
            + _table(("weather", "seed", "episodes", "SR", "DS", "RC", "IS"), ps)
            + _table(("route", "weather", "seed", "status", "RC", "DS", "infractions"), failed)
            + "</details>")  # fmt: skip


def scoring_warning(runs: Sequence[RunTables]) -> str:
    """A sentence when the runs were scored by different Leaderboard versions (``scoring`` of their
    manifests: ``lb1``, ``lb2``, ``lb21``), else ""."""
    by = {}
    for r in runs:
        by.setdefault(r.scoring or "?", []).append(r.label)
    if len(by) < 2:
        return ""
    which = "; ".join(f"{v} ({LEADERBOARD_VERSION.get(v, 'unknown version')}): {', '.join(labels)}"
                      for v, labels in by.items())  # fmt: skip
    return (f"These runs were scored by different Leaderboard versions — {which}. Their IS and DS follow "
            "different penalties, and each run was detected with its version's settings (lane margin, collision "
            "suppression), so IS, DS and the infraction counts do not compare across them. sumodrive rescore "
            "RUN --scoring V recomputes a run's IS and DS under another version.")  # fmt: skip


CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1500px;padding:0 1em;color:#222;background:#fff}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.6em 0;font-size:.875em}
th,td{border:1px solid #ddd;padding:.2em .5em;text-align:left}th{background:#f2f2f2}
td.n{text-align:right}tr.failed td:nth-child(4){color:#a00000}tr.none td{color:#777}
figure{margin:.6em 0;max-width:100%;overflow-x:auto}img{display:block;max-width:none}
figcaption{font-size:.8125em;color:#555}
.maps{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}.scroll{overflow-x:auto}
.note{color:#a00000;font-size:.875em}details{margin:.6em 0}.caption{font-size:.8125em;color:#555;max-width:60em}
#routes td:nth-child(-n+2){white-space:nowrap}
.warning{background:#fff3cd;border:2px solid #c98a00;color:#5c4000;padding:.6em .9em;font-weight:600}
"""
#: Sets on <body>: ``data-figures-loaded`` (images decoded with a width), ``data-figures-total``,
#: ``data-min-image-scale`` (the smallest shown width / natural width of a decoded image) and
#: ``data-min-font-px`` (the smallest computed font size of an element with text of its own).
SCRIPT = """
window.addEventListener("load", function () {
  var imgs = Array.prototype.slice.call(document.images);
  var ok = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; });
  var scale = ok.reduce(function (m, i) { return Math.min(m, i.getBoundingClientRect().width / i.naturalWidth); }, 1);
  var font = Infinity;
  Array.prototype.forEach.call(document.body.querySelectorAll("*"), function (el) {
    if (el.tagName === "SCRIPT" || el.tagName === "STYLE") { return; }
    var own = Array.prototype.some.call(el.childNodes, function (n) {
      return n.nodeType === 3 && n.textContent.trim();
    });
    if (own) { font = Math.min(font, parseFloat(getComputedStyle(el).fontSize)); }
  });
  document.body.setAttribute("data-figures-loaded", String(ok.length));
  document.body.setAttribute("data-figures-total", String(imgs.length));
  document.body.setAttribute("data-min-image-scale", scale.toFixed(3));
  document.body.setAttribute("data-min-font-px", font.toFixed(1));
});
"""


SCORES_CAPTION = "Bars: the mean over seeds; whiskers: the sample std (none with one seed); dots: the seeds."
PER_KM_CAPTION = ("Count of each class over the km driven (route length × RC / 100, at least 0.001 km), as the "
                  "Leaderboard 2.x's simulation_results.json counts them; outside route lanes: the km driven "
                  "outside them over the km driven (2.x's file holds the km alone).")  # fmt: skip
ROUTES_CAPTION = ("A row per route and run (red: a failed episode): its episodes (weathers × seeds), their statuses "
                  "(without 'Failed - '), the mean RC and DS over "
                  "them, and the events of each class summed over them (outside route lanes: the mean % of the "
                  "completed distance driven outside them); only classes with an event in some run have a column.")
MAP_CAPTION = ("every route of the run: its planned route as a wide band (circle: start, square: goal; "
               "r<id> ×<failed>/<episodes>; grey where no episode failed), the trajectory each episode drove as a "
               "thin line of the same colour (its step log; a hollow circle where a failed drive ended), buildings "
               "in beige, and a marker where each infraction happened (outside route lanes: once, where the episode "
               "ended).")  # fmt: skip


def map_title(r: RunTables) -> str:
    return f"{r.label}: {r.suite} ({r.town}), {r.n_failed} of {len(r.episodes)} episodes failed"


def map_note(r: RunTables) -> str:
    """What the map of ``r`` cannot show: its routes (suite file) or trajectories (step logs)."""
    return "; ".join(n for n in (*(n for n in r.notes if "routes" in n), r.map_note) if n)


def figure_jobs(runs: Sequence[RunTables]) -> list[tuple[str, object]]:
    """(name, function drawing PNG bytes) of every figure of the page, in page order."""
    from sumodrive.harness.maps.mapinfo import load_map
    from sumodrive.harness.runs.report_figures import RunScores, infractions_figure, map_figure, scores_figure

    classes = active_classes(runs)
    jobs: list[tuple[str, object]] = [
        ("scores", lambda: scores_figure([RunScores(r.label, r.per_seed, r.summary) for r in runs])),
        ("infractions", lambda: infractions_figure([r.label for r in runs], [r.per_km for r in runs], classes)),
    ]
    for r in runs:
        if r.town is None:
            continue
        events = r.infractions[r.infractions["type"].isin(INFRACTION_CLASSES)]
        jobs.append((f"map {r.label}", lambda r=r, e=events: map_figure(load_map(r.town), r.routes, r.drives, e,
                                                                         map_title(r), map_note(r))))  # fmt: skip
    return jobs


def active_classes(runs: Sequence[RunTables]) -> list[str]:
    """The infraction classes with a count in any run, in ``INFRACTION_CLASSES`` order."""
    return [c for c in INFRACTION_CLASSES if any(r.per_km[c] > 0 for r in runs)]


def render_page(runs: Sequence[RunTables], figures: dict[str, bytes], title: str, command: str) -> str:
    """The HTML page (a string): tables, the figures in ``figures`` (name -> PNG) and notes."""
    classes = active_classes(runs)
    absent = [c for c in INFRACTION_CLASSES if c not in classes]
    from sumodrive.harness.runs.report_figures import PER_KM_NAME

    parts = [
        "<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">', f"<title>{_e(title)}</title>",
        f"<style>{CSS}</style></head><body>", f"<h1>{_e(title)}</h1>",
        f"<p>{len(runs)} evaluation run(s); made by <code>{_e(command)}</code>.</p>",
    ]  # fmt: skip
    warning = scoring_warning(runs)
    if warning:
        parts.append(f'<p class="warning" id="scoring-warning">Warning: {_e(warning)}</p>')
    parts += ['<h2 id="runs">Runs</h2>', '<div class="scroll">' + runs_table(runs) + "</div>"]
    for r in runs:
        parts += [f'<p class="note">{_e(r.label)}: {_e(n)}</p>' for n in r.notes]
    none_of = f" None of: {', '.join(PER_KM_NAME[c] for c in absent)}." if absent else ""
    unmeasured = " ".join(f"Not measured: {class_name(c)} ({why})." for c, why in NOT_MEASURED.items())
    maps = [(r, figures[f"map {r.label}"]) for r in runs if f"map {r.label}" in figures]
    parts += [
        '<h2 id="summary">Summary: mean ± sample std over seeds</h2>',
        '<div class="scroll">' + summary_table(runs) + "</div>",
        '<h2 id="scores">SR and DS per seed and weather</h2>',
        _figure(figures["scores"], "SR and DS per weather", SCORES_CAPTION),
        '<h2 id="per-km">Infractions per km by class</h2>', per_km_table(runs),
        f'<p class="caption">{_e(unmeasured)}</p>',
        _figure(figures["infractions"], "infractions per km", PER_KM_CAPTION + none_of),
        '<h2 id="route-by-route">Route by route</h2>', '<div class="scroll">' + route_table(runs) + "</div>",
        f'<p class="caption">{_e(ROUTES_CAPTION)}</p>',
        '<h2 id="maps">Where each run drove: planned routes, trajectories and infractions</h2>',
        '<div class="maps">' + "".join(
            _figure(png, f"map of {r.label}", f"{r.label}: {MAP_CAPTION}" + (f" {map_note(r)}." if map_note(r) else ""),
                    f' class="map" data-run="{_e(r.label)}" data-trajectories="{len(r.drives)}" '
                    f'data-routes="{len(r.routes)}"')
            for r, png in maps) + "</div>",
    ]  # fmt: skip
    parts += ['<h2 id="episodes">Per seed and failed episodes</h2>', *(details(r) for r in runs)]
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
                                            "agent": r.agent, "scoring": r.scoring, "episodes": len(r.episodes),
                                            "trajectories": len(r.drives)} for r in runs],
        "warnings": [w for w in (scoring_warning(runs),) if w],
    }  # fmt: skip
    atomic_write_text(out / MARKER, json.dumps(marker, indent=2) + "\n")  # first: a rerun may then rewrite the page
    # a title, label or path of bytes that are no UTF-8 (a surrogate escape in argv) shows as \udcff
    data = page.encode("utf-8", "backslashreplace")
    atomic_write_bytes(out / PAGE, data)
    return ReportResult(out / PAGE, len(data), len(figures))
