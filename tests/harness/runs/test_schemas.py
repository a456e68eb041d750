"""Run folders read as data: every committed run folder under ``results/`` (written by earlier
versions) loads through the schemas of ``harness.runs.schemas``, rescores, and — where it has step
logs — replays; the schemas' one-line complaints name the file and the field."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.runs import results as R
from sumodrive.harness.runs import schemas

REPO = Path(__file__).resolve().parents[3]
FOLDERS = sorted(p.parent for p in (REPO / "results").rglob("manifest.json"))


def test_the_committed_run_folders_are_found():
    assert len(FOLDERS) >= 20
    assert any((f / "steps").is_dir() for f in FOLDERS) and any((f / "episodes").is_dir() for f in FOLDERS)


@pytest.mark.parametrize("folder", FOLDERS, ids=[str(f.relative_to(REPO / "results")) for f in FOLDERS])
def test_a_committed_run_folder_loads_through_the_schemas_and_rescores(folder, tmp_path):
    manifest = schemas.read_manifest(folder)
    episodes = R.read_episodes(folder)
    R.read_infractions(folder)
    assert len(episodes) >= 1 and set(episodes.weather) <= set(manifest["weathers"])
    for path in sorted((folder / "episodes").glob("*.json")):
        rec, why = R.read_record(path)
        assert why is None, f"{path}: {why}"
    records = sorted((folder / "episodes").glob("*.json"))
    if records:
        assert len(records) == len(episodes)
    copy = tmp_path / "run"
    copy.mkdir()
    for name in ("manifest.json", "episodes.csv", "infractions.csv", "simulation_results.json"):
        shutil.copy(folder / name, copy / name)
    for version in ("lb1", "lb2", "lb21"):
        ep_path, _sum, _lb = R.rescore(copy, version, manifest["weathers"])
        assert len(R._read_table(ep_path, R.EPISODE_DTYPES)) == len(episodes)
    if manifest["scoring"] in ("lb1", "lb2", "lb21"):  # its own version reproduces the recorded figures
        again = R._read_table(copy / f"episodes_{manifest['scoring']}.csv", R.EPISODE_DTYPES)
        assert again.driving_score.tolist() == pytest.approx(episodes.driving_score.tolist(), abs=1e-9)


STEP_FOLDERS = [f for f in FOLDERS if (f / "steps").is_dir()]


@pytest.mark.parametrize("folder", STEP_FOLDERS, ids=[f.name for f in STEP_FOLDERS])
def test_a_committed_run_folder_with_step_logs_replays(folder):
    """Its shortest episode replays from the committed files (the suite and checkpoint found by
    their sha256 in this checkout) and is compared step by step with its log. (Whether it is
    bit-identical depends on the code changes since the run, which the replay names.)"""
    from sumodrive.harness.runs.replay import replay

    episodes = R.read_episodes(folder)
    row = episodes.sort_values("steps", kind="stable").iloc[0]
    key = R.EpisodeKey(int(row.route_id), str(row.weather), int(row.seed))
    R.read_steps(R.Journal(folder).steps_path(key))
    res = replay(folder, key)
    assert res.steps > 0 and res.log_sha256 is not None and res.log_missing is None
    assert res.matches or res.code_note, "a replay that differs names the code change"


def test_the_schemas_name_the_file_and_the_field(tmp_path):
    good = json.loads((FOLDERS[0] / "manifest.json").read_text())
    for edit, words in (
        (lambda m: m.pop("seeds"), "field 'seeds' is missing"),
        (lambda m: m.update(routes="0-3"), "field 'routes' must be a valid list, got '0-3'"),
        (lambda m: m["suite"].update(sha256=7), "field 'suite.sha256' must be a valid string, got 7"),
        (lambda m: m.update(agent="expert"), "field 'agent'"),
    ):
        bad = json.loads(json.dumps(good))
        edit(bad)
        (tmp_path / "manifest.json").write_text(json.dumps(bad))
        with pytest.raises(SumodriveError, match="manifest.json: ") as exc:
            schemas.read_manifest(tmp_path)
        assert words in str(exc.value) and "\n" not in str(exc.value)
    rec_folder = next(f for f in FOLDERS if (f / "episodes").is_dir())
    path = sorted((rec_folder / "episodes").glob("*.json"))[0]
    record = json.loads(path.read_text())
    record["row"]["seed"] = "2"
    (tmp_path / path.name).write_text(json.dumps(record))
    assert R.read_record(tmp_path / path.name) == (None, "field 'row.seed' must be a valid integer, got '2'")
    (tmp_path / "other.json").write_text(path.read_text())
    assert "not the one its name says" in R.read_record(tmp_path / "other.json")[1]


def test_a_run_file_that_moved_with_the_checkout_is_found_by_its_sha256():
    from sumodrive.harness.core.config import load_suite
    from sumodrive.harness.runs.replay import run_file

    suite = load_suite("quickstart")
    moved = f"/elsewhere/checkout/sumo_scenarios/suites/{suite.path.name}"
    assert run_file(moved, suite.sha256) == REPO / "sumo_scenarios" / "suites" / suite.path.name
    assert run_file(moved, "0" * 64) is None
