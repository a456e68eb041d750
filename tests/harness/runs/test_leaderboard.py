"""``simulation_results.json`` per scoring version against the files the Leaderboard's own
statistics code writes (``data/leaderboard/lb*.json``, made by ``make_fixtures.py`` from the
hand-made episodes of ``episodes.json``), and the file of a real run with each version."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pandas as pd
import pytest

from sumodrive.harness.eval.criteria import Event
from sumodrive.harness.eval.scoring import infraction_score
from sumodrive.harness.runs import leaderboard as LB
from sumodrive.harness.runs.runner import RunConfig, evaluate

DATA = Path(__file__).resolve().parent / "data" / "leaderboard"
SPEC = json.loads((DATA / "episodes.json").read_text())
SENSORS = ["carla_camera", "carla_camera", "carla_camera", "carla_speedometer"]
VERSIONS = ("lb1", "lb2", "lb21")
#: the message of each infraction key, as the Leaderboard's criteria word it (2.x parses the
#: outside-lanes metres as its 9th word)
MESSAGE = {
    "collisions_vehicle": r"Agent collided against object with type=vehicle\S* and id=\S+ at \(x=\S+, y=\S+, z=\S+\)",
    "collisions_pedestrian": r"Agent collided against object with type=walker\S* and id=\S+ at \(x=\S+, y=\S+, z=\S+\)",
    "red_light": r"Agent ran a red light \S+ at \(x=\S+, y=\S+, z=\S+\)",
    "stop_infraction": r"Agent ran a stop with id=\S+ at \(x=\S+, y=\S+, z=\S+\)",
    "outside_route_lanes": r"Agent went outside its route lanes for about [0-9.]+ meters "
                           r"\([0-9.]+% of the completed route\)",
    "vehicle_blocked": r"Agent got blocked at \(x=\S+, y=\S+, z=\S+\)",
    "route_timeout": r"Route timeout\.",
    "min_speed_infractions": r"Average speed is [0-9.]+% of the surrounding traffic's one",
}  # fmt: skip


def frames(version: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """episodes.csv / infractions.csv of the hand-made episodes, scored by ``version``."""
    rows, events = [], []
    for ep in SPEC["episodes"]:
        evs = [Event(e["time_s"], e["type"], e["x"], e["y"], e["other"], e["value"]) for e in ep["events"]]
        is_ = infraction_score(evs, version)
        rows.append({"route_id": ep["route_id"], "weather": SPEC["weathers"][0], "seed": ep["seed"],
                     "status": ep["status"], "route_completion": ep["route_completion"], "infraction_score": is_,
                     "driving_score": ep["route_completion"] * is_, "route_length_m": ep["route_length_m"],
                     "duration_game_s": ep["duration_game_s"],
                     "duration_system_s": ep["duration_system_s"]})  # fmt: skip
        events += [{"route_id": ep["route_id"], "weather": SPEC["weathers"][0], "seed": ep["seed"], **e}
                   for e in ep["events"]]  # fmt: skip
    return pd.DataFrame(rows), pd.DataFrame(events)


def ours(version: str) -> dict:
    ep, inf = frames(version)
    pairs = [(w, s) for w in SPEC["weathers"] for s in SPEC["seeds"]]
    return LB.leaderboard_results(ep, inf, len(ep), version, SENSORS, pairs)


def assert_close(a, b, path="") -> None:
    """Equal, floats to 1e-9 relative; dicts by key set, lists item by item."""
    if isinstance(b, dict):
        assert isinstance(a, dict) and set(a) == set(b), f"{path}: keys {sorted(set(a) ^ set(b))}"
        for k in b:
            assert_close(a[k], b[k], f"{path}.{k}")
    elif isinstance(b, list | tuple):
        assert isinstance(a, list | tuple) and len(a) == len(b), f"{path}: {a} != {b}"
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_close(x, y, f"{path}[{i}]")
    elif isinstance(b, float) and not isinstance(a, str):
        assert math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12), f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


@pytest.mark.parametrize("version", VERSIONS)
def test_our_file_is_the_leaderboards_file(version):
    """Every key, record, message, score, global figure, value and label as that Leaderboard
    version's statistics code writes them for the same episodes."""
    theirs = json.loads((DATA / f"{version}.json").read_text())
    mine = json.loads(json.dumps(ours(version)))
    assert set(mine) == set(theirs)
    for k in ("entry_status", "eligible", "sensors", "labels", "values"):
        assert mine[k] == theirs[k], k
    assert mine["_checkpoint"]["progress"] == theirs["_checkpoint"]["progress"]
    for m, t in zip(mine["_checkpoint"]["records"], theirs["_checkpoint"]["records"], strict=True):
        assert set(m) == set(t), sorted(set(m) ^ set(t))
        assert set(m["meta"]) - set(t["meta"]) == {"weather", "seed", "route_index"}  # ours, kept by the LB
        m["meta"] = {k: m["meta"][k] for k in t["meta"]}
        assert_close(m, t, m["route_id"])
    assert_close(mine["_checkpoint"]["global_record"], theirs["_checkpoint"]["global_record"], "global")


@pytest.mark.parametrize("version", VERSIONS)
def test_messages_ids_and_keys_follow_the_version(version):
    doc = ours(version)
    records = doc["_checkpoint"]["records"]
    for r in records:
        assert list(r["infractions"]) == list(LB.RECORD_KEYS[version])
        assert ("num_infractions" in r) == (version != "lb1")
        assert re.fullmatch(r"RouteScenario_\d+_rep\d+", r["route_id"])
        for key, msgs in r["infractions"].items():
            for msg in msgs:
                assert re.fullmatch(MESSAGE[key], msg), (key, msg)
    # 2.x sorts records by (route, rep) and checks no id is missing between them: ours are in that order
    ids = [r["route_id"] for r in records]
    assert len(set(ids)) == len(ids) == len(SPEC["episodes"])
    assert ids == sorted(ids, key=lambda x: (int(x.split("_")[1]), int(x.split("_rep")[-1])))
    assert len(doc["values"]) == len(doc["labels"]) == (12 if version == "lb1" else 15)
    if version != "lb1":  # the metres the 2.x global record parses out of the message
        msg = records[0]["infractions"]["outside_route_lanes"][0]
        assert float(msg.split(" ")[8]) == pytest.approx(0.025 * 812.4, abs=1e-3)


@pytest.mark.parametrize("version", VERSIONS)
def test_locations_in_the_messages_are_in_carlas_frame(version):
    """infractions.csv holds SUMO's frame (y north); the Leaderboard's messages CARLA's, the frame of
    the agent's plan (y south): y mirrored, x as it is, each rounded to 3 digits."""
    records = ours(version)["_checkpoint"]["records"]
    collision = records[0]["infractions"]["collisions_vehicle"][0]
    event = next(e for e in SPEC["episodes"][0]["events"] if e["type"] == "collision_vehicle")
    assert (event["x"], event["y"]) == (10.5, -3.25)
    assert collision.endswith("at (x=10.5, y=3.25, z=0.0)")
    assert records[0]["infractions"]["red_light"][0].endswith("at (x=100.125, y=-20.0, z=0.0)")
    assert LB.carla_xy(1.0, 0.0) == (1.0, 0.0) and str(LB.carla_xy(0.0, 0.0)[1]) == "0.0"  # no -0.0


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, Path]:
    """The brake agent on quickstart route 0, seeds 0 and 1 (two timeouts), under lb1 and lb2."""
    out = {}
    for version in ("lb1", "lb2"):
        out[version] = tmp_path_factory.mktemp(version)
        evaluate(RunConfig(suite="quickstart", agent="brake", seeds=(0, 1), routes=(0,), out=out[version], workers=0,
                           scoring=version))  # fmt: skip
    return out


def test_a_real_run_writes_its_versions_file(runs):
    for version, run in runs.items():
        lb = json.loads((run / "simulation_results.json").read_text())
        ep = pd.read_csv(run / "episodes.csv", keep_default_na=False)
        records = lb["_checkpoint"]["records"]
        assert [r["route_id"] for r in records] == ["RouteScenario_0_rep0", "RouteScenario_0_rep1"]
        assert [r["status"] for r in records] == ["Failed - Agent timed out"] * 2
        assert [r["meta"]["seed"] for r in records] == ep.seed.tolist()
        assert list(records[0]["infractions"]) == list(LB.RECORD_KEYS[version])
        assert lb["labels"] == list(LB.LABELS[version]) and lb["sensors"] == ["carla_speedometer"]
        g = lb["_checkpoint"]["global_record"]
        mean = g["scores"] if version == "lb1" else g["scores_mean"]
        assert mean["score_composed"] == pytest.approx(ep.driving_score.mean(), abs=1e-6)
        assert lb["entry_status"] == ("Finished with agent errors" if version == "lb1" else "Finished")
        assert lb["eligible"] is True


def test_rescore_writes_the_file_of_the_new_version(runs):
    from sumodrive.harness.cli import main

    run = runs["lb1"]
    before = (run / "simulation_results.json").read_bytes()
    assert main(["rescore", str(run), "--scoring", "lb21"]) == 0
    lb = json.loads((run / "simulation_results_lb21.json").read_text())
    assert lb["labels"] == list(LB.LABELS["lb21"]) and len(lb["_checkpoint"]["records"]) == 2
    assert lb["sensors"] == ["carla_speedometer"] and lb["entry_status"] == "Finished"
    assert (run / "simulation_results.json").read_bytes() == before


@pytest.mark.parametrize("version", VERSIONS)
def test_a_run_with_episodes_missing_is_started_and_not_eligible(version):
    ep, inf = frames(version)
    doc = LB.leaderboard_results(ep.iloc[:3], inf, len(ep), version, SENSORS)
    assert doc["_checkpoint"]["progress"] == [3, 4]
    assert doc["entry_status"] == "Started" and doc["eligible"] is False
    # the Leaderboard divides by the routes planned: the mean of three over four
    mean = doc["_checkpoint"]["global_record"]["scores" if version == "lb1" else "scores_mean"]
    assert mean["score_route"] == pytest.approx(ep.route_completion.iloc[:3].sum() / 4, abs=1e-6)
