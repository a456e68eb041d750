"""Result files: a real run's files against ``docs/results.md``, the Leaderboard JSON against
``episodes.csv``, aggregation and rescoring against hand-computed numbers."""

from __future__ import annotations

import gzip
import json
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumodrive.harness.cli import main
from sumodrive.harness.runs import results as R
from sumodrive.harness.runs.runner import RunConfig, evaluate

DOC = Path(__file__).resolve().parents[3] / "docs" / "results.md"


def documented_tables() -> dict[str, list[str]]:
    """{file heading: [first cell of each table row]} from docs/results.md."""
    tables: dict[str, list[str]] = {}
    current = None
    for line in DOC.read_text().splitlines():
        m = re.match(r"^### `([^`]+)`", line)
        if m:
            current = m.group(1)
            tables[current] = []
            continue
        if current and line.startswith("|"):
            cell = line.strip("|").split("|")[0].strip()
            if cell not in ("column", "key") and not set(cell) <= set("-: "):
                tables[current].append(cell)
    return tables


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("run")
    # brake on route 0 times out (one timeout event); 2 seeds so the std columns are filled
    report = evaluate(RunConfig(suite="quickstart", agent="brake", seeds=(0, 1), routes=(0,), out=out, workers=0))
    assert len(report.ran) == 2
    return out


def test_doc_lists_the_code_schemas():
    doc = documented_tables()
    assert doc["episodes.csv"] == list(R.EPISODE_COLUMNS) + list(R.EPISODE_EXTRA_COLUMNS)
    assert doc["infractions.csv"] == list(R.INFRACTION_COLUMNS)
    assert doc["per_seed.csv"] == list(R.PER_SEED_COLUMNS)
    assert doc["summary.csv"] == list(R.SUMMARY_COLUMNS)
    assert doc["steps/<tag>.csv.gz"] == list(R.STEP_COLUMNS)


def test_written_files_match_the_doc(run):
    doc = documented_tables()
    for name in ("episodes.csv", "infractions.csv", "per_seed.csv", "summary.csv"):
        assert list(pd.read_csv(run / name).columns) == doc[name], name
    steps = sorted((run / "steps").glob("*.csv.gz"))
    assert [p.name for p in steps] == ["0_ClearNoon_0.csv.gz", "0_ClearNoon_1.csv.gz"]
    with gzip.open(steps[0], "rt") as f:
        assert f.readline().strip().split(",") == doc["steps/<tag>.csv.gz"]
    manifest = json.loads((run / "manifest.json").read_text())
    assert set(manifest) <= set(doc["manifest.json"])
    assert set(doc["manifest.json"]) - {"resumed_by"} <= set(manifest)
    assert manifest["suite"]["sha256"] and manifest["agent"] == {"kind": "builtin", "spec": "brake", "name": "brake"}
    assert manifest["detection"]["lane_margin_m"] == 1.3 and manifest["versions"]["sumo"]
    top = {k.split(".")[0] for k in doc["simulation_results.json"]}
    assert set(json.loads((run / "simulation_results.json").read_text())) == top
    assert not list(run.rglob("*.tmp")), "no temporary file left behind"


def test_value_ranges_and_types(run):
    ep = pd.read_csv(run / "episodes.csv", keep_default_na=False)
    assert ep.status.tolist() == ["Failed - Timeout", "Failed - Timeout"]
    assert ep.success.tolist() == [0, 0] and ep.timeout.tolist() == [1, 1]
    assert ep.route_completion.between(0, 100).all() and ep.infraction_score.between(0, 1).all()
    for col in ("collisions_vehicle", "red_light", "steps", "timeout"):
        assert ep[col].dtype == np.int64, col
    inf = pd.read_csv(run / "infractions.csv", keep_default_na=False)
    assert (inf.type == "timeout").sum() == 2
    summary = pd.read_csv(run / "summary.csv")
    assert summary.weather.tolist() == ["all", "ClearNoon"] and summary.n_seeds.tolist() == [2, 2]
    assert summary.sr_std.notna().all()


def documented_types(name: str) -> dict[str, str]:
    """{column: its type cell (int, float, str)} of the table of ``name`` in docs/results.md."""
    lines = DOC.read_text().split(f"### `{name}`", 1)[1].split("\n### ", 1)[0].splitlines()
    rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines if ln.startswith("|")]
    return {r[0]: r[1] for r in rows[2:]}


PANDAS_KIND = {"int": pd.api.types.is_integer_dtype, "float": pd.api.types.is_float_dtype,
               "str": pd.api.types.is_string_dtype}  # fmt: skip


def test_tables_read_back_in_their_documented_dtypes(run, tmp_path):
    """``read_episodes`` / ``read_infractions`` give every column the type docs/results.md names —
    the text columns as text even where every cell is empty (``error`` of a run without errors,
    which plain ``pd.read_csv`` reads as float64 NaN), an empty float cell as NaN, and a table with
    no rows its dtypes too."""
    for name, read, dtypes in (("episodes.csv", R.read_episodes, R.EPISODE_DTYPES),
                               ("infractions.csv", R.read_infractions, R.INFRACTION_DTYPES)):  # fmt: skip
        doc = documented_types(name)
        assert set(doc.values()) == {"int", "float", "str"} and list(dtypes) == list(doc), name
        frame = read(run)
        assert list(frame.columns) == list(doc)
        for col, kind in doc.items():
            assert PANDAS_KIND[kind](frame[col]), (name, col, frame[col].dtype)
            assert str(frame[col].dtype) == {"int": "int64", "float": "float64"}.get(kind, str(frame[col].dtype))
    ep = R.read_episodes(run)
    assert ep.error.tolist() == ["", ""] and ep.trajectory_sha256.str.len().tolist() == [64, 64]
    assert pd.read_csv(run / "episodes.csv").error.dtype == np.float64  # the trap the reader avoids
    # an episode whose route could not be planned (length NaN, empty cell) and one that errored (no hash)
    rows = [dict(r) for r in ep.to_dict("records")]
    rows[0].update(route_length_m=math.nan, status="Failed - Agent error: boom", error="boom", trajectory_sha256="")
    R.write_csv(tmp_path / "episodes.csv", pd.DataFrame(rows))
    back = R.read_episodes(tmp_path)
    assert back.route_length_m.dtype == np.float64 and math.isnan(back.route_length_m[0])
    assert back.route_length_m[1] == ep.route_length_m[1] and back.error.tolist() == ["boom", ""]
    assert back.trajectory_sha256[0] == "" and back.driving_score.tolist() == ep.driving_score.tolist()
    R.write_csv(tmp_path / "episodes.csv", pd.DataFrame(columns=list(R.EPISODE_DTYPES)))  # a header alone
    empty = R.read_episodes(tmp_path)
    assert len(empty) == 0 and empty.route_id.dtype == np.int64 and empty.driving_score.dtype == np.float64
    assert pd.api.types.is_string_dtype(empty.error)


def test_leaderboard_json_agrees_with_episodes_csv(run):
    ep = pd.read_csv(run / "episodes.csv", keep_default_na=False)
    inf = pd.read_csv(run / "infractions.csv", keep_default_na=False)
    lb = json.loads((run / "simulation_results.json").read_text())
    records = lb["_checkpoint"]["records"]
    assert lb["_checkpoint"]["progress"] == [len(ep), len(ep)]
    assert [r["index"] for r in records] == list(range(len(ep)))
    for k, (r, row) in enumerate(zip(records, ep.itertuples(), strict=True)):
        assert r["route_id"] == f"RouteScenario_{row.route_id}_rep{k}" and r["status"] == "Failed - Agent timed out"
        assert r["meta"]["seed"] == row.seed and r["meta"]["weather"] == row.weather
        assert r["scores"] == {"score_route": row.route_completion, "score_penalty": row.infraction_score,
                               "score_composed": row.driving_score}  # fmt: skip
        assert r["meta"]["route_length"] == row.route_length_m and r["meta"]["duration_game"] == row.duration_game_s
        n = ((inf.route_id == row.route_id) & (inf.weather == row.weather) & (inf.seed == row.seed)).sum()
        assert sum(map(len, r["infractions"].values())) == n and len(r["infractions"]["route_timeout"]) == row.timeout
    g = lb["_checkpoint"]["global_record"]
    assert g["scores"]["score_composed"] == pytest.approx(ep.driving_score.mean())
    assert lb["values"][0] == f"{ep.driving_score.mean():.3f}" and len(lb["values"]) == len(lb["labels"])
    # LB 1.0 says "with agent errors" when a status names the agent ("Failed - Agent timed out")
    assert lb["entry_status"] == "Finished with agent errors" and lb["eligible"] is True


# ------------------------------------------------------------------ pure functions, hand-checked


def _record(route, seed, success, rc, is_, ds, events=(), weather="ClearNoon", status=None):
    row = {c: 0 for c in R.EPISODE_COLUMNS}
    row.update(suite="s", route_id=route, weather=weather, seed=seed, agent="a", success=success,
               status=status or ("Completed" if success else "Failed - Timeout"), route_completion=rc,
               infraction_score=is_, driving_score=ds, trajectory_sha256="x", scoring="lb1", error="",
               min_speed=0)  # fmt: skip
    return {"row": row, "events": [dict(zip(("time_s", "type", "x", "y", "other", "value"), e, strict=True))
                                   for e in events]}  # fmt: skip


def test_per_seed_and_summary_by_hand():
    recs = [
        _record(0, 0, 1, 100.0, 1.0, 100.0), _record(1, 0, 0, 50.0, 0.6, 30.0),
        _record(0, 1, 1, 100.0, 0.5, 50.0), _record(1, 1, 1, 100.0, 1.0, 100.0),
    ]  # fmt: skip
    ep = R.episodes_frame(recs, ["ClearNoon"])
    assert list(zip(ep.route_id, ep.seed, strict=True)) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    per_seed = R.per_seed_frame(ep, ["ClearNoon"])
    all_ = per_seed[per_seed.weather == "all"]
    assert all_.sr.tolist() == [50.0, 100.0] and all_.ds.tolist() == [65.0, 75.0]
    assert all_.rc.tolist() == [75.0, 100.0]
    assert all_["is"].tolist() == pytest.approx([0.8, 0.75])
    s = R.summary_frame(per_seed).set_index("weather").loc["all"]
    assert s.sr_mean == 75.0 and s.sr_std == pytest.approx(math.sqrt(2 * 25.0**2))  # sample std of 50, 100
    assert s.ds_mean == 70.0 and s.ds_std == pytest.approx(math.sqrt(50.0)) and s.n_episodes == 4
    one = R.summary_frame(R.per_seed_frame(ep[ep.seed == 0], ["ClearNoon"]))
    assert one.sr_std.isna().all()  # one seed: no std


def test_rescore_lb21_by_hand(tmp_path, capsys):
    # route 0: a vehicle collision, a red light, 10 % outside the lanes, RC 80
    events = [(3.0, "collision_vehicle", 1.0, 2.0, "v7", 0.0), (9.5, "red_light", 5.0, 6.0, "tl1:e1_0", 0.0),
              (20.0, "outside_route_lanes", 7.0, 8.0, "", 10.0), (20.0, "timeout", 7.0, 8.0, "", 20.0)]  # fmt: skip
    lb1 = 0.6 * 0.7 * 0.9
    recs = [_record(0, 0, 0, 80.0, lb1, 80.0 * lb1, events),
            _record(1, 0, 0, 0.0, 1.0, 0.0, status="Failed - Agent error: boom")]  # fmt: skip
    R.write_tables(tmp_path, recs, ["ClearNoon"], 2)
    R.atomic_write_json(tmp_path / "manifest.json", {"scoring": "lb1", "weathers": ["ClearNoon"]})
    before = (tmp_path / "episodes.csv").read_bytes()
    capsys.readouterr()
    assert main(["rescore", str(tmp_path), "--scoring", "lb21"]) == 0
    bar = capsys.readouterr().err.rsplit("\r", 1)[-1]  # the bar's last state: both episodes rescored
    assert bar.startswith("rescore lb21: 100%|") and "| 2/2 [" in bar, bar
    out = pd.read_csv(tmp_path / "episodes_lb21.csv", keep_default_na=False)
    expected_is = 0.9 / (1 + 0.7 + 0.4)  # = 0.428571...
    assert out.infraction_score[0] == pytest.approx(expected_is, abs=1e-12)
    assert out.driving_score[0] == pytest.approx(80.0 * expected_is, abs=1e-9)
    assert out.infraction_score[1] == 1.0 and out.driving_score[1] == 0.0  # errored: unchanged
    assert out.status.tolist() == pd.read_csv(tmp_path / "episodes.csv", keep_default_na=False).status.tolist()
    summary = pd.read_csv(tmp_path / "summary_lb21.csv").set_index("weather")
    assert summary.loc["all", "ds_mean"] == pytest.approx(40.0 * expected_is)
    assert (tmp_path / "episodes.csv").read_bytes() == before  # original untouched
    # lb1 again reproduces the recorded figures
    R.rescore(tmp_path, "lb1", ["ClearNoon"])
    assert pd.read_csv(tmp_path / "episodes_lb1.csv").infraction_score[0] == pytest.approx(lb1, abs=1e-12)
    assert main(["rescore", str(tmp_path), "--scoring", "lb2", "--no-progress"]) == 0
    assert capsys.readouterr().err == ""  # neither the function by default nor --no-progress draws a bar
