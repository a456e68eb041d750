"""``sumodrive evaluate --agent leaderboard:PATH[:CONFIG]``: a Leaderboard agent written for this
test (``lb_agent_example.py``) drives a quickstart route from the command line, in a spawned worker,
with cameras, speedometer, GNSS and IMU; and the bad forms of the spec are one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[3]
EXAMPLE = Path(__file__).with_name("lb_agent_example.py")


def _cli(*args: str, timeout: float = 300.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sumodrive", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=timeout)  # fmt: skip


def test_a_leaderboard_agent_drives_a_quickstart_route(tmp_path):
    log, out = tmp_path / "calls.jsonl", tmp_path / "run"
    r = _cli("evaluate", "--suite", "quickstart", "--routes", "0", "--seeds", "0", "--agent",
             f"leaderboard:{EXAMPLE}:{log}", "--out", str(out), "--workers", "1", "--no-progress")  # fmt: skip
    assert r.returncode == 0, r.stderr
    row = pd.read_csv(out / "episodes.csv").iloc[0]
    assert row.agent == "leaderboard.lb_agent_example.calls.jsonl"
    # it follows the GPS plan with GNSS and compass, keeps its speed on the speedometer: the whole route
    assert row.status == "Completed" and row.route_completion == 100.0, row.to_dict()
    lb = json.loads((out / "simulation_results.json").read_text())  # the Leaderboard's icons of its sensors
    assert lb["sensors"] == ["carla_camera"] * 3 + ["carla_speedometer", "carla_gnss", "carla_imu"]
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["agent"]["kind"] == "leaderboard" and manifest["agent"]["file"] == str(EXAMPLE)
    calls = [json.loads(x) for x in log.read_text().splitlines()]
    names = [c["call"] for c in calls]
    # the command's probe and the worker's each read sensors() from an agent set up and destroyed,
    # then the driving agent: plan, setup, a run_step per step, destroy
    assert names[:4] == ["setup", "destroy", "setup", "destroy"]
    assert names[4:6] == ["set_global_plan", "setup"] and names[-1] == "destroy"
    steps = [c for c in calls if c["call"] == "run_step"]
    assert len(steps) == row.steps == calls[-1]["steps"] > 100
    assert [c["frame"] for c in steps] == list(range(len(steps)))
    assert not [c for c in steps if c["problems"]], [c for c in steps if c["problems"]][:3]
    assert max(c["speed"] for c in steps) > 4.0
    # the same seed drives the same trajectory, bit for bit (GNSS and IMU noise included)
    r = _cli("replay", str(out), "--episode", "0:ClearNoon:0", "--check")
    assert r.returncode == 0, r.stdout + r.stderr


def test_bad_leaderboard_specs_are_one_line_errors(tmp_path):
    no_entry = tmp_path / "no_entry.py"
    no_entry.write_text("import carla\n")
    wrong_class = tmp_path / "wrong_class.py"
    wrong_class.write_text("def get_entry_point():\n    return 'Nobody'\n")
    lidar = tmp_path / "lidar.py"
    lidar.write_text(
        "from leaderboard.autoagents.autonomous_agent import AutonomousAgent\n"
        "def get_entry_point():\n    return 'L'\n"
        "class L(AutonomousAgent):\n    def sensors(self):\n"
        "        return [{'type': 'sensor.lidar.ray_cast', 'id': 'lidar', 'x': 0, 'y': 0, 'z': 2, "
        "'roll': 0, 'pitch': 0, 'yaw': 0}]\n"
    )
    cases = [
        (tmp_path / "missing.py", "no agent file"),
        (no_entry, "has no get_entry_point()"),
        (wrong_class, "names 'Nobody', which is no class of the file"),
        (lidar, "sumodrive simulates no LiDAR"),
    ]
    for path, message in cases:
        r = _cli("evaluate", "--suite", "quickstart", "--agent", f"leaderboard:{path}", "--out", str(tmp_path / "o"))
        assert r.returncode == 2, (path, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], r.stderr
    assert not (tmp_path / "o").exists()
