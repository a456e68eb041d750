"""One closed loop: evaluation reproduces the committed expert runs bit for bit, and expert
collection drives exactly the trajectory that evaluation drives on the same route and seed."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumodrive.harness.agents.expert import ExpertAgent
from sumodrive.harness.core.config import RouteSpec, Suite, load_suite
from sumodrive.harness.data.collect import EpisodePlan, record_episode
from sumodrive.harness.eval.episode import run_episode

RESULTS = Path(__file__).resolve().parents[3] / "results" / "expert"

# (suite, route, seed): short committed episodes of each town, one of them ending in a collision
COMMITTED = [
    ("nocrash-town02-busy-newweather", 21, 2),
    ("nocrash-town01-dense", 12, 0),
    ("leaderboard-town05", 8, 1),
]


@pytest.mark.parametrize("suite_name,route_id,seed", COMMITTED)
def test_committed_expert_episodes_replay_to_their_recorded_trajectory(suite_name, route_id, seed):
    folder = RESULTS / suite_name
    manifest = json.loads((folder / "manifest.json").read_text())
    rows = pd.read_csv(folder / "episodes.csv")
    row = rows[(rows.route_id == route_id) & (rows.seed == seed)].iloc[0]
    suite = load_suite(suite_name)
    assert suite.sha256 == manifest["suite"]["sha256"]
    result = run_episode(suite, route_id, row.weather, seed, ExpertAgent(), scoring=manifest["scoring"])
    assert result.status == row.status
    assert result.steps == row.steps
    assert result.trajectory_sha256 == row.trajectory_sha256


def test_expert_collection_and_evaluation_drive_the_same_trajectory(tmp_path):
    plan = EpisodePlan("town02", "ClearNoon", "regular", seed=4, index=0, max_frames=250, target_frames=250,
                       noise_injection=0.0, image_size_px=16)  # fmt: skip
    meta = record_episode(plan, tmp_path, versions={"git_commit": None, "sumodrive_version": "test"})
    with open(tmp_path / "episodes" / plan.name / "frames.csv", newline="") as f:
        frames = list(csv.DictReader(f))
    assert meta["end_reason"] == "max_frames" and len(frames) == plan.max_frames

    r = meta["route"]
    spec = RouteSpec(r["start_lane"], r["start_pos_m"], r["goal_lane"], r["goal_pos_m"])
    # the collector's goal radius is the Leaderboard's; a generous timeout keeps the rules apart
    suite = Suite("one-loop", "leaderboard", "town02", "regular", ("ClearNoon",), (plan.seed,), "lb2", (spec,),
                  tmp_path / "suite.yaml")  # fmt: skip
    result = run_episode(suite, 0, "ClearNoon", plan.seed, ExpertAgent(), stream=meta["stream"],
                         max_steps=plan.max_frames)  # fmt: skip
    log = result.log
    assert result.steps == plan.max_frames
    # frame k is the state before step k; the step log holds the state after it
    got = np.array([[float(x[k]) for k in ("x_m", "y_m", "heading_rad", "speed_mps")] for x in frames[1:]])
    want = np.stack([log.x_m, log.y_m, log.heading_rad, log.speed_mps], 1)[:-1]
    assert np.array_equal(got, want)
    labels = np.array([[float(x[k]) for k in ("steer", "throttle", "brake")] for x in frames])
    assert np.array_equal(labels, np.stack([log.steer, log.throttle, log.brake], 1))
    assert [int(x["command"]) for x in frames] == log.command.tolist()
    assert np.ptp(want[:, 0]) + np.ptp(want[:, 1]) > 20.0  # it drove somewhere
