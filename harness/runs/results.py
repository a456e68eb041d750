"""Result files of an evaluation run: the one module that writes rows (schemas in ``docs/results.md``).

A run folder holds a durable journal, ``episodes/<route>_<weather>_<seed>.json`` (one small file
per finished episode, written atomically), from which every table is rebuilt:

* ``episodes.csv`` one row per (route, weather, seed), ordered by route, suite weather order, seed;
* ``infractions.csv`` one row per recorded event;
* ``per_seed.csv`` / ``summary.csv`` the per-seed figures and their mean and sample std;
* ``simulation_results.json`` the CARLA Leaderboard checkpoint layout;
* ``steps/<route>_<weather>_<seed>.csv.gz`` the per-step log (floats written with 17 significant
  digits, so the trajectory and its hash are reproduced exactly from the file).

Every file is written atomically (temporary file in the same folder, then ``os.replace``), so a
run killed at any moment leaves each file either whole or absent. The aggregation functions are
pure pandas functions of the episode table.
"""

from __future__ import annotations

import contextlib
import gzip
import io
import json
import logging
import math
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from sumodrive.harness.core.atomic import atomic_write_bytes, atomic_write_text
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.eval.criteria import Event
from sumodrive.harness.eval.scoring import aggregate_per_seed, infraction_score
from sumodrive.harness.runs.leaderboard import leaderboard_results

log = logging.getLogger(__name__)

# ------------------------------------------------------------------ schemas (mirrored in docs/results.md)

#: Event type -> count column of ``episodes.csv`` (``outside_route_lanes`` is a % column instead).
COUNT_COLUMNS = {
    "collision_pedestrian": "collisions_pedestrian",
    "collision_vehicle": "collisions_vehicle",
    "collision_layout": "collisions_layout",
    "red_light": "red_light",
    "stop_sign": "stop_sign",
    "route_deviation": "route_deviation",
    "agent_blocked": "agent_blocked",
    "timeout": "timeout",
    "min_speed": "min_speed",
}
EPISODE_COLUMNS = (
    "suite", "route_id", "weather", "seed", "agent", "status", "success", "route_completion",
    "infraction_score", "driving_score", "collisions_pedestrian", "collisions_vehicle", "collisions_layout",
    "red_light", "stop_sign", "outside_route_lanes", "route_deviation", "agent_blocked", "timeout",
    "route_length_m", "duration_game_s", "duration_system_s", "steps", "trajectory_sha256",
)  # fmt: skip
EPISODE_EXTRA_COLUMNS = ("min_speed", "scoring", "error")
INFRACTION_COLUMNS = ("route_id", "weather", "seed", "time_s", "type", "x", "y", "other", "value")
PER_SEED_COLUMNS = ("weather", "seed", "n_episodes", "sr", "ds", "rc", "is")
SUMMARY_COLUMNS = (
    "weather", "n_seeds", "n_episodes", "sr_mean", "sr_std", "ds_mean", "ds_std", "rc_mean", "rc_std",
    "is_mean", "is_std",
)  # fmt: skip
STEP_COLUMNS = (
    "time_s", "x_m", "y_m", "heading_rad", "speed_mps", "steer", "throttle", "brake", "command",
    "route_completion", "scenario",
)  # fmt: skip
#: the step log's columns before route scenarios (read as ``scenario`` 0 throughout)
LEGACY_STEP_COLUMNS = STEP_COLUMNS[:-1]
#: The pandas dtype of each column of ``episodes.csv`` and ``infractions.csv`` as ``read_episodes``
#: and ``read_infractions`` give it: the type column of ``docs/results.md`` (int ``int64``, float
#: ``float64`` with NaN for an empty cell, str text with ``""`` for an empty one).
EPISODE_DTYPES = {
    **dict.fromkeys(("suite", "weather", "agent", "status", "trajectory_sha256", "scoring", "error"), "str"),
    **dict.fromkeys(("route_id", "seed", "success", *COUNT_COLUMNS.values(), "steps"), "int64"),
    **dict.fromkeys(("route_completion", "infraction_score", "driving_score", "outside_route_lanes", "route_length_m",
                     "duration_game_s", "duration_system_s"), "float64"),
}  # fmt: skip
EPISODE_DTYPES = {c: EPISODE_DTYPES[c] for c in (*EPISODE_COLUMNS, *EPISODE_EXTRA_COLUMNS)}  # in column order
INFRACTION_DTYPES = {
    "route_id": "int64", "weather": "str", "seed": "int64", "time_s": "float64", "type": "str", "x": "float64",
    "y": "float64", "other": "str", "value": "float64",
}  # fmt: skip
#: Columns that measure the machine, not the driving: left out when runs are compared.
WALL_CLOCK_COLUMNS = ("duration_system_s",)
ALL_WEATHERS = "all"
AGENT_ERROR, SIMULATION_ERROR = "Failed - Agent error", "Failed - Simulation error"
#: an agent call that overran ``--agent-timeout`` (not the route's timeout, ``Failed - Timeout``)
AGENT_TIMEOUT = "Failed - Agent call timed out"


@dataclass(frozen=True, order=True)
class EpisodeKey:
    """One episode of a run: (route id, weather, seed)."""

    route_id: int
    weather: str
    seed: int

    @property
    def tag(self) -> str:
        """File stem ``<route>_<weather>_<seed>``."""
        return f"{self.route_id}_{self.weather}_{self.seed}"

    def __str__(self) -> str:
        return f"{self.route_id}:{self.weather}:{self.seed}"

    @classmethod
    def parse(cls, text: str) -> EpisodeKey:
        """From ``ROUTE:WEATHER:SEED``; raises ``ValueError``."""
        parts = text.split(":")
        if len(parts) != 3:
            raise ValueError(f"expected ROUTE:WEATHER:SEED, got {text!r}")
        return cls(int(parts[0]), parts[1], int(parts[2]))


def is_error_status(status: str) -> bool:
    """An episode that did not run to a verdict (an exception, an agent call over its limit): it
    is retried on resume."""
    return status.startswith((AGENT_ERROR, SIMULATION_ERROR, AGENT_TIMEOUT))


def is_agent_timeout(status: str) -> bool:
    """An episode ended by the agent-call limit (``--agent-timeout``): the one outcome that
    depends on the machine's speed, so it need not replay bit for bit."""
    return status.startswith(AGENT_TIMEOUT)


# ------------------------------------------------------------------ records


def episode_record(result) -> dict:
    """The journal record (JSON-able dict) of a ``harness.eval.episode.EpisodeResult``."""
    row = {
        "suite": result.suite,
        "route_id": int(result.route_id),
        "weather": result.weather,
        "seed": int(result.seed),
        "agent": result.agent,
        "status": result.status,
        "success": int(bool(result.success)),
        "route_completion": float(result.route_completion),
        "infraction_score": float(result.infraction_score),
        "driving_score": float(result.driving_score),
    }
    for kind, col in COUNT_COLUMNS.items():
        row[col] = int(result.counts.get(kind, 0))
    row["outside_route_lanes"] = float(result.outside_route_lanes_pct)
    row.update(
        route_length_m=float(result.route_length_m),
        duration_game_s=float(result.duration_game_s),
        duration_system_s=float(result.duration_system_s),
        steps=int(result.steps),
        trajectory_sha256=result.trajectory_sha256,
        scoring=result.scoring,
        error="",
    )
    events = [
        {"time_s": float(e.time_s), "type": e.type, "x": float(e.x_m), "y": float(e.y_m), "other": str(e.other),
         "value": float(e.value)}
        for e in result.events
    ]  # fmt: skip
    return {"row": row, "events": events}


def failed_record(
    suite: str, key: EpisodeKey, agent: str, status: str, scoring: str, route_length_m: float, duration_system_s: float
) -> dict:
    """The record of an episode that raised: no driving happened that can be scored, so RC 0,
    IS 1, DS 0, no events; ``status`` names the error (``Failed - Agent error: ...``)."""
    row = {
        "suite": suite, "route_id": key.route_id, "weather": key.weather, "seed": key.seed, "agent": agent,
        "status": status, "success": 0, "route_completion": 0.0, "infraction_score": 1.0, "driving_score": 0.0,
    }  # fmt: skip
    for col in COUNT_COLUMNS.values():
        row[col] = 0
    row.update(outside_route_lanes=0.0, route_length_m=float(route_length_m), duration_game_s=0.0,
               duration_system_s=float(duration_system_s), steps=0, trajectory_sha256="", scoring=scoring,
               error=status.split(": ", 1)[-1])  # fmt: skip
    return {"row": row, "events": []}


def record_key(record: Mapping) -> EpisodeKey:
    r = record["row"]
    return EpisodeKey(int(r["route_id"]), str(r["weather"]), int(r["seed"]))


def record_events(record: Mapping) -> list[Event]:
    return [Event(e["time_s"], e["type"], e["x"], e["y"], e["other"], e["value"]) for e in record["events"]]


# ------------------------------------------------------------------ atomic files


def atomic_write_json(path: Path, obj) -> None:
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=False, allow_nan=True) + "\n")


def write_csv(path: Path, frame: pd.DataFrame) -> None:
    atomic_write_text(path, frame.to_csv(index=False, lineterminator="\n"))


# ------------------------------------------------------------------ journal


class Journal:
    """The durable record of a run folder: ``episodes/<tag>.json`` and ``steps/<tag>.csv.gz``.

    ``add`` writes the step log first and the JSON record last, so a record on disk always has
    its log; a kill in between leaves at most an orphan log that the next run overwrites."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)

    def record_path(self, key: EpisodeKey) -> Path:
        return self.folder / "episodes" / f"{key.tag}.json"

    def steps_path(self, key: EpisodeKey) -> Path:
        return self.folder / "steps" / f"{key.tag}.csv.gz"

    def load(self) -> dict[EpisodeKey, dict]:
        """The records on disk. A damaged one (truncated, empty, not a record of the schema,
        ``harness.runs.schemas.JournalRecord``, or of another episode than its name) is renamed to
        ``<tag>.json.damaged`` (its bytes kept) with a one-line warning naming it and the field,
        so that its episode runs again."""
        out: dict[EpisodeKey, dict] = {}
        for p in sorted((self.folder / "episodes").glob("*.json")):
            rec, why = read_record(p)
            if why is not None:
                damaged = p.with_name(p.name + ".damaged")
                os.replace(p, damaged)
                log.warning("%s is damaged (%s): kept as %s, and its episode runs again", p, why, damaged.name)
                continue
            out[record_key(rec)] = rec
        return out

    def add_steps(self, key: EpisodeKey, steps: np.ndarray) -> None:
        """Write the step log of a recorded episode (one rebuilt on resume)."""
        atomic_write_bytes(self.steps_path(key), steps_csv_gz(steps))

    def add(self, record: dict, steps: np.ndarray | None) -> None:
        key = record_key(record)
        if steps is not None:
            atomic_write_bytes(self.steps_path(key), steps_csv_gz(steps))
        atomic_write_json(self.record_path(key), record)


def read_record(path: Path) -> tuple[dict | None, str | None]:
    """(the journal record at ``path``, None) or (None, what is wrong with it)."""
    from sumodrive.harness.runs.schemas import record_problem

    try:
        rec = json.loads(Path(path).read_text())
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        return None, type(exc).__name__
    why = record_problem(rec)
    if why is None and record_key(rec).tag != Path(path).stem:
        why = f"it records episode {record_key(rec)}, not the one its name says"
    return (None, why) if why is not None else (rec, None)


def steps_csv_gz(steps: np.ndarray) -> bytes:
    """Gzipped CSV of a (T, 11) step array in ``STEP_COLUMNS`` order; deterministic bytes."""
    frame = pd.DataFrame(np.asarray(steps, float).reshape(-1, len(STEP_COLUMNS)), columns=list(STEP_COLUMNS))
    frame["command"] = frame["command"].astype(int)
    frame["scenario"] = frame["scenario"].astype(int)
    text = frame.to_csv(index=False, float_format="%.17g", lineterminator="\n")
    buf = io.BytesIO()
    with gzip.GzipFile(fileobj=buf, mode="wb", mtime=0) as f:
        f.write(text.encode())
    return buf.getvalue()


def read_steps(path: Path) -> pd.DataFrame:
    """A step log, floats parsed exactly (Python ``float``), ``command`` and ``scenario`` as int (a
    log from before route scenarios reads with ``scenario`` 0); a damaged one is a one-line
    ``SumodriveError`` naming it."""
    exact = {c: _exact_float(c) for c in STEP_COLUMNS if c not in ("command", "scenario")}
    try:
        frame = pd.read_csv(path, converters=exact)
        if list(frame.columns) == list(LEGACY_STEP_COLUMNS):
            frame["scenario"] = 0
        if list(frame.columns) != list(STEP_COLUMNS):
            raise ValueError(f"columns {list(frame.columns)}")
    except (OSError, EOFError, ValueError, pd.errors.ParserError, pd.errors.EmptyDataError, gzip.BadGzipFile) as exc:
        reason = " ".join(str(exc).split())[:120] or type(exc).__name__
        raise SumodriveError(f"step log {path} is damaged ({reason}); delete it and its record "
                             f"episodes/{Path(path).name.removesuffix('.csv.gz')}.json, then run the same evaluate "
                             "again to re-run that episode") from None  # fmt: skip
    return frame


def _exact_float(column: str) -> Callable[[str], float]:
    def parse(text: str) -> float:
        try:
            return float(text)
        except ValueError:
            raise ValueError(f"field {column!r} must be a number, got {text[:40]!r}") from None

    return parse


def steplog_array(log) -> np.ndarray:
    """(T, 11) float64 array of a ``StepLog`` in ``STEP_COLUMNS`` order."""
    cols = [np.asarray(getattr(log, c), np.float64) for c in STEP_COLUMNS]
    return np.column_stack(cols).reshape(-1, len(STEP_COLUMNS))


# ------------------------------------------------------------------ tables (pure)


def episodes_frame(records: Iterable[Mapping], weather_order: Sequence[str]) -> pd.DataFrame:
    """``episodes.csv``: one row per record, ordered by route, ``weather_order``, seed."""
    rows = [dict(r["row"]) for r in records]
    cols = list(EPISODE_COLUMNS) + list(EPISODE_EXTRA_COLUMNS)
    frame = pd.DataFrame(rows, columns=cols)
    rank = {w: i for i, w in enumerate(weather_order)}
    frame["_w"] = frame["weather"].map(lambda w: rank.get(w, len(rank)))
    frame = frame.sort_values(["route_id", "_w", "weather", "seed"], kind="stable").drop(columns="_w")
    return frame.reset_index(drop=True)


def infractions_frame(records: Iterable[Mapping], weather_order: Sequence[str]) -> pd.DataFrame:
    """``infractions.csv``: one row per event, in episode order then time."""
    rows = []
    for rec in records:
        r = rec["row"]
        for e in rec["events"]:
            rows.append({"route_id": r["route_id"], "weather": r["weather"], "seed": r["seed"], **e})
    frame = pd.DataFrame(rows, columns=list(INFRACTION_COLUMNS))
    rank = {w: i for i, w in enumerate(weather_order)}
    frame["_w"] = frame["weather"].map(lambda w: rank.get(w, len(rank))) if len(frame) else []
    frame = frame.sort_values(["route_id", "_w", "weather", "seed", "time_s"], kind="stable").drop(columns="_w")
    return frame.reset_index(drop=True)


def per_seed_frame(episodes: pd.DataFrame, weather_order: Sequence[str]) -> pd.DataFrame:
    """``per_seed.csv``: per seed, SR (%), mean DS, RC and IS over its episodes; weather ``all``
    first, then each weather present, in ``weather_order``."""
    renamed = episodes.rename(
        columns={"driving_score": "ds", "route_completion": "rc", "infraction_score": "is"}
    ).astype({"success": float})
    parts = []
    present = [w for w in weather_order if w in set(episodes["weather"])]
    present += sorted(set(episodes["weather"]) - set(present))
    for weather in [ALL_WEATHERS, *present]:
        sub = renamed if weather == ALL_WEATHERS else renamed[renamed["weather"] == weather]
        if sub.empty:
            continue
        agg = aggregate_per_seed(sub).reset_index()
        agg.insert(0, "weather", weather)
        parts.append(agg)
    if not parts:
        return pd.DataFrame(columns=list(PER_SEED_COLUMNS))
    out = pd.concat(parts, ignore_index=True).rename(columns={"SR": "sr", "DS": "ds", "RC": "rc", "IS": "is"})
    out["n_episodes"] = out["n_episodes"].astype(int)
    return out[list(PER_SEED_COLUMNS)]


def summary_frame(per_seed: pd.DataFrame) -> pd.DataFrame:
    """``summary.csv``: mean and sample std (n - 1; empty with one seed) of the per-seed figures."""
    rows = []
    for weather, g in per_seed.groupby("weather", sort=False):
        row = {"weather": weather, "n_seeds": len(g), "n_episodes": int(g["n_episodes"].sum())}
        for m in ("sr", "ds", "rc", "is"):
            row[f"{m}_mean"] = float(g[m].mean())
            row[f"{m}_std"] = float(g[m].std(ddof=1)) if len(g) > 1 else math.nan
        rows.append(row)
    return pd.DataFrame(rows, columns=list(SUMMARY_COLUMNS))


def rescored_episodes(
    episodes: pd.DataFrame, infractions: pd.DataFrame, version: str, on_episode: Callable[[], object] | None = None
) -> pd.DataFrame:
    """``episodes.csv`` with IS and DS recomputed by scoring ``version`` from the recorded events.

    Status, success and RC do not depend on the scoring version (detection settings are fixed
    when the run is made, see ``docs/results.md``); errored episodes keep IS 1, DS 0.
    ``on_episode()`` is called after each episode (a progress bar)."""
    out = episodes.copy()
    groups = {k: g for k, g in infractions.groupby(["route_id", "weather", "seed"], sort=False)}
    is_, ds = [], []
    for r in out.itertuples(index=False):
        if on_episode is not None:
            on_episode()
        g = groups.get((r.route_id, r.weather, r.seed))
        events = [] if g is None else [
            Event(float(e.time_s), str(e.type), float(e.x), float(e.y), "" if pd.isna(e.other) else str(e.other),
                  float(e.value))
            for e in g.itertuples(index=False)
        ]  # fmt: skip
        if is_error_status(str(r.status)):
            is_.append(1.0)
            ds.append(0.0)
            continue
        score = infraction_score(events, version)
        is_.append(score)
        ds.append(max(float(r.route_completion) * score, 0.0))
    out["infraction_score"] = is_
    out["driving_score"] = ds
    out["scoring"] = version
    return out


# ------------------------------------------------------------------ the whole folder


def write_tables(
    folder: Path,
    records: Iterable[Mapping],
    weather_order: Sequence[str],
    total: int,
    sensors: Sequence[str] = ("carla_speedometer",),
    seeds: Sequence[int] | None = None,
) -> pd.DataFrame:
    """Rebuild every table of ``folder`` from ``records``; returns the summary frame.
    ``simulation_results.json`` is written as the Leaderboard of the records' scoring version
    writes it, with ``sensors`` (the agent's sensor icons) and route ids numbered over
    ``weather_order`` x ``seeds`` (default: the records' seeds)."""
    folder = Path(folder)
    records = list(records)
    episodes = episodes_frame(records, weather_order)
    infractions = infractions_frame(records, weather_order)
    per_seed = per_seed_frame(episodes, weather_order)
    summary = summary_frame(per_seed)
    write_csv(folder / "episodes.csv", episodes)
    write_csv(folder / "infractions.csv", infractions)
    write_csv(folder / "per_seed.csv", per_seed)
    write_csv(folder / "summary.csv", summary)
    version = scoring_version(records)
    atomic_write_json(folder / "simulation_results.json",
                      leaderboard_results(episodes, infractions, total, version, sensors,
                                          run_pairs(weather_order, seeds, episodes)))  # fmt: skip
    return summary


def scoring_version(records: Sequence[Mapping], default: str = "lb1") -> str:
    """The scoring version of a run's records (one per run folder; ``default`` for none)."""
    versions = {str(r["row"].get("scoring") or default) for r in records}
    if len(versions) > 1:
        raise ValueError(f"records of several scoring versions in one run: {sorted(versions)}")
    return versions.pop() if versions else default


def run_pairs(weather_order: Sequence[str], seeds: Sequence[int] | None, episodes: pd.DataFrame) -> list:
    """The run's (weather, seed) pairs in the order that numbers the Leaderboard route ids'
    ``_rep<k>``: weathers in ``weather_order``, then seeds ascending."""
    weathers = [w for w in weather_order if w in set(episodes["weather"])] if seeds is None else list(weather_order)
    seeds = sorted({int(s) for s in (episodes["seed"] if seeds is None else seeds)})
    return [(str(w), s) for w in weathers for s in seeds]


def read_episodes(folder: str | os.PathLike) -> pd.DataFrame:
    """``folder/episodes.csv`` checked against its schema, every documented column in its
    documented dtype (``EPISODE_DTYPES``: ``error`` and ``trajectory_sha256`` text, ``""`` where
    empty, even when every cell is; a float NaN where its cell is empty; counts int64). Columns an
    older version did not write are absent; one the schema does not know (a newer version's) is
    text. A damaged file is a one-line ``SumodriveError``."""
    return _read_table(Path(folder) / "episodes.csv", EPISODE_DTYPES)


def read_infractions(folder: str | os.PathLike) -> pd.DataFrame:
    """``folder/infractions.csv`` as ``read_episodes`` reads ``episodes.csv`` (``INFRACTION_DTYPES``:
    ``other`` text, ``""`` where empty)."""
    return _read_table(Path(folder) / "infractions.csv", INFRACTION_DTYPES)


def _read_table(path: Path, dtypes: Mapping[str, str]) -> pd.DataFrame:
    """A run folder's table checked against its schema (``harness.runs.schemas.TABLES``), in
    ``dtypes`` (the values as the schema parsed them), or a one-line ``SumodriveError`` naming it,
    the line and the field (the tables are written from the journal, so running the same evaluate
    again rewrites them)."""
    from sumodrive.harness.runs.schemas import check_table

    fix = "run the same evaluate again (it rewrites the tables from episodes/*.json)"
    if not path.is_file():
        raise SumodriveError(f"{path} is missing; {fix}")
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise SumodriveError(f"{path} is damaged ({type(exc).__name__}); {fix}") from None
    header, rows = check_table(path, text, fix)
    if len(set(header)) != len(header):
        twice = next(c for c in header if header.count(c) > 1)
        raise SumodriveError(f"{path} is damaged (column {twice} twice in the header); {fix}")
    frame = pd.DataFrame(rows, columns=header)
    return frame.astype({c: dtypes.get(c, "str") for c in header})


def rescore(
    folder: Path, version: str, weather_order: Sequence[str] | None = None, progress: bool = False
) -> tuple[Path, Path, Path]:
    """Recompute IS, DS and the summary of ``folder`` with scoring ``version`` from its
    ``episodes.csv`` and ``infractions.csv``, into ``episodes_<version>.csv``,
    ``summary_<version>.csv`` and ``simulation_results_<version>.json`` (the Leaderboard file of
    that version; the originals are never overwritten); ``progress``: a bar of the episodes on
    stderr."""
    from sumodrive.harness.core.progress import progress_bar

    folder = Path(folder)
    episodes = read_episodes(folder)
    infractions = read_infractions(folder)
    order = list(weather_order) if weather_order is not None else list(dict.fromkeys(episodes["weather"]))
    with progress_bar(len(episodes), f"rescore {version}", "ep", progress) as bar:
        out = rescored_episodes(episodes, infractions, version, on_episode=bar.update)
    summary = summary_frame(per_seed_frame(out, order))
    ep_path, sum_path = folder / f"episodes_{version}.csv", folder / f"summary_{version}.csv"
    lb_path = folder / f"simulation_results_{version}.json"
    sensors = ["carla_speedometer"]
    with contextlib.suppress(OSError, ValueError, TypeError):  # the run's own file names the sensors
        sensors = list(json.loads((folder / "simulation_results.json").read_text())["sensors"]) or sensors
    write_csv(ep_path, out)
    write_csv(sum_path, summary)
    atomic_write_json(lb_path, leaderboard_results(out, infractions, len(out), version, sensors,
                                                   run_pairs(order, None, out)))  # fmt: skip
    return ep_path, sum_path, lb_path
