"""The study's results table, ``study.csv``: a row per cell x evaluation x evaluation seed.

Each row is read from the cell's evaluation run folder (its ``episodes.csv``, aggregated per seed
over every weather of the evaluation as ``per_seed.csv``'s ``all`` rows are) and from the markers
of the steps that made its checkpoint, so that it names where it came from: the cell and the sha256
of its settings, the recipe, the cell's dataset and the sha256 of the manifest its last training
read, the shared expert collection and the hours it gave the cell, the checkpoint and its sha256
(as the evaluation's ``manifest.json`` recorded the agent it ran).

Columns (:data:`COLUMNS`): ``suite`` (the spec's name of the evaluation), ``suite_name``,
``eval_weathers``, ``scoring``, ``method``, ``att_weight`` (empty for cilpp), ``hours`` (the cell's
expert hours), ``weathers`` (its training weather set), ``recipe``, ``train_seed``, ``eval_seed``,
``episodes``, ``SR`` (%), ``DS``, ``RC`` (%), ``IS`` (0-1), ``cell``, ``cell_sha256``, ``checkpoint``,
``checkpoint_sha256``, ``data``, ``data_sha256``, ``expert_data``, ``expert_hours`` (the hours of
its expert episodes), ``round_hours`` (of its on-policy rounds). Rows are sorted by the spec's
order of evaluations, then method (the grid's order), λ, hours, weathers, recipe, training seed and
evaluation seed. The file is written atomically, and only when its bytes change.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from sumodrive.harness.core.atomic import atomic_write_bytes
from sumodrive.harness.study.cell import CellJob, read_marker, read_record

COLUMNS = ("suite", "suite_name", "eval_weathers", "scoring", "method", "att_weight", "hours", "weathers", "recipe",
           "train_seed", "eval_seed", "episodes", "SR", "DS", "RC", "IS", "cell", "cell_sha256", "checkpoint",
           "checkpoint_sha256", "data", "data_sha256", "expert_data", "expert_hours", "round_hours")  # fmt: skip
METRICS = ("SR", "DS", "RC", "IS")


def cell_rows(job: CellJob) -> list[dict]:
    """The rows of one cell: one per evaluation it has finished and evaluation seed."""
    from sumodrive.harness.runs.results import per_seed_frame, read_episodes

    record = read_record(job.folder)
    if record is None:
        return []
    cell, folder = job.cell, Path(job.folder)
    last = f"train-{len(cell.recipe.rounds)}"
    train = read_marker(folder, last)
    data = read_marker(folder, "data")
    if train is None or data is None:
        return []
    rounds_hours = sum(f for r, f in train["rounds_used"].items() if r != "0") / 36000.0
    rows = []
    for ev in job.evaluations:
        done = read_marker(folder, f"eval-{ev.evaluation.name}")
        if done is None:
            continue
        episodes = read_episodes(Path(done["run"]))
        per_seed = per_seed_frame(episodes, list(dict.fromkeys(episodes["weather"])))
        per_seed = per_seed[per_seed["weather"] == "all"]
        weathers = ev.evaluation.weathers or tuple(dict.fromkeys(episodes["weather"]))
        for r in per_seed.sort_values("seed").to_dict("records"):
            rows.append({
                "suite": ev.evaluation.name, "suite_name": ev.evaluation.suite_name,
                "eval_weathers": ",".join(weathers), "scoring": ev.scoring, "method": cell.method,
                "att_weight": cell.att_weight, "hours": cell.hours, "weathers": cell.weathers_name,
                "recipe": cell.recipe.name, "train_seed": cell.seed, "eval_seed": int(r["seed"]),
                "episodes": int(r["n_episodes"]), "SR": float(r["sr"]), "DS": float(r["ds"]), "RC": float(r["rc"]),
                "IS": float(r["is"]), "cell": cell.id, "cell_sha256": record["settings_sha256"],
                "checkpoint": done["checkpoint"], "checkpoint_sha256": done["checkpoint_sha256"],
                "data": data["data"], "data_sha256": train["dataset_sha256"], "expert_data": data["expert_data"],
                "expert_hours": data["hours"], "round_hours": rounds_hours,
            })  # fmt: skip
    return rows


def study_frame(jobs: list[CellJob], evaluation_order: list[str], method_order: list[str]) -> pd.DataFrame:
    """Every finished row of ``jobs``, sorted (see the module docstring)."""
    rows = [r for job in jobs for r in cell_rows(job)]
    frame = pd.DataFrame(rows, columns=list(COLUMNS))
    if frame.empty:
        return frame
    ev_rank = {n: i for i, n in enumerate(evaluation_order)}
    m_rank = {m: i for i, m in enumerate(method_order)}
    keys = frame.assign(_e=frame["suite"].map(ev_rank), _m=frame["method"].map(m_rank),
                        _l=frame["att_weight"].map(lambda x: -1.0 if x is None or _nan(x) else float(x)))  # fmt: skip
    order = keys.sort_values(["_e", "_m", "_l", "hours", "weathers", "recipe", "train_seed", "eval_seed"],
                             kind="stable").index  # fmt: skip
    return frame.loc[order].reset_index(drop=True)


def _nan(x) -> bool:
    return isinstance(x, float) and math.isnan(x)


def csv_bytes(frame: pd.DataFrame) -> bytes:
    return frame.to_csv(index=False, lineterminator="\n").encode()


def write_if_changed(path: Path, data: bytes) -> bool:
    """Write ``data`` to ``path`` atomically unless it already holds exactly that; True if written."""
    path = Path(path)
    try:
        if path.read_bytes() == data:
            return False
    except FileNotFoundError:
        pass
    atomic_write_bytes(path, data)
    return True


def summary(frame: pd.DataFrame) -> pd.DataFrame:
    """Per evaluation, method, λ, hours, weathers and recipe: mean and sample std over training
    seeds of each metric (each training seed's value the mean over its evaluation seeds)."""
    keys = ["suite", "method", "att_weight", "hours", "weathers", "recipe"]
    columns = [*keys, "seeds", *(f"{m}_{s}" for m in METRICS for s in ("mean", "std"))]
    if frame.empty:
        return pd.DataFrame(columns=columns)
    f = frame.assign(att_weight=frame["att_weight"].map(lambda x: "" if x is None or _nan(x) else f"{x:g}"))
    per_seed = f.groupby([*keys, "train_seed"], sort=False)[list(METRICS)].mean().reset_index()
    rows = []
    for key, g in per_seed.groupby(keys, sort=False):
        row = dict(zip(keys, key, strict=True))
        row["seeds"] = len(g)
        for m in METRICS:
            row[f"{m}_mean"] = float(g[m].mean())
            row[f"{m}_std"] = float(g[m].std(ddof=1)) if len(g) > 1 else math.nan
        rows.append(row)
    return pd.DataFrame(rows, columns=columns)
