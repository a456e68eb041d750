"""``sumodrive evaluate --agent leaderboard:PATH[:CONFIG]``: Leaderboard agents written for these
tests drive a quickstart route from the command line, in a spawned worker -- ``lb_agent_example.py``
(cameras of three types, speedometer, GNSS and IMU; its segmentation and depth cameras break the
Leaderboard's sensor rules, so it runs with ``--no-sensor-rules``) and ``lb_plan_agent.py`` (a 2.x
agent that reads its plan in ``setup()``, within the rules); the bad forms of the spec, and sensor
lists that break a rule, are one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[3]
EXAMPLE = Path(__file__).with_name("lb_agent_example.py")
PLAN_AGENT = Path(__file__).with_name("lb_plan_agent.py")


def _cli(*args: str, timeout: float = 300.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sumodrive", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=timeout)  # fmt: skip


def test_a_leaderboard_agent_drives_a_quickstart_route(tmp_path):
    log, out = tmp_path / "calls.jsonl", tmp_path / "run"
    r = _cli("evaluate", "--suite", "quickstart", "--routes", "0", "--seeds", "0", "--agent",
             f"leaderboard:{EXAMPLE}:{log}", "--out", str(out), "--workers", "1", "--no-progress",
             "--no-sensor-rules")  # fmt: skip
    assert r.returncode == 0, r.stderr
    row = pd.read_csv(out / "episodes.csv").iloc[0]
    assert row.agent == "leaderboard.lb_agent_example.calls.jsonl"
    # it follows the GPS plan with GNSS and compass, keeps its speed on the speedometer: the whole route
    assert row.status == "Completed" and row.route_completion == 100.0, row.to_dict()
    lb = json.loads((out / "simulation_results.json").read_text())  # the Leaderboard's icons of its sensors
    assert lb["sensors"] == ["carla_camera"] * 3 + ["carla_speedometer", "carla_gnss", "carla_imu"]
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["agent"]["kind"] == "leaderboard" and manifest["agent"]["file"] == str(EXAMPLE)
    assert (manifest["agent"]["leaderboard"], manifest["agent"]["track"]) == ("2.0", "SENSORS")
    assert manifest["agent"]["sensor_rules"] is False
    calls = [json.loads(x) for x in log.read_text().splitlines()]
    names = [c["call"] for c in calls]
    # the command reads sensors() in a throw-away process, from the agent built for the route as the
    # Leaderboard 2.x builds it (plan, then setup; never stepped nor destroyed), then the worker's
    # agent: plan, setup, a run_step per step, destroy
    assert names[:4] == ["set_global_plan", "setup", "set_global_plan", "setup"] and names[-1] == "destroy"
    assert names.count("destroy") == 1 and calls[1]["has_plan"] and calls[3]["has_plan"]
    steps = [c for c in calls if c["call"] == "run_step"]
    assert len(steps) == row.steps == calls[-1]["steps"] > 100
    assert [c["frame"] for c in steps] == list(range(len(steps)))
    assert not [c for c in steps if c["problems"]], [c for c in steps if c["problems"]][:3]
    assert max(c["speed"] for c in steps) > 4.0
    # the same seed drives the same trajectory, bit for bit (GNSS and IMU noise included)
    r = _cli("replay", str(out), "--episode", "0:ClearNoon:0", "--check")
    assert r.returncode == 0, r.stdout + r.stderr


def test_a_2x_agent_that_reads_its_plan_in_setup_runs_within_the_rules(tmp_path):
    log, out = tmp_path / "calls.jsonl", tmp_path / "run"
    r = _cli("evaluate", "--suite", "quickstart", "--routes", "0", "--seeds", "0", "--agent",
             f"leaderboard:{PLAN_AGENT}:{log}", "--out", str(out), "--workers", "0", "--no-progress")  # fmt: skip
    assert r.returncode == 0, r.stderr
    row = pd.read_csv(out / "episodes.csv").iloc[0]
    assert row.status == "Completed" and row.route_completion == 100.0, row.to_dict()
    names = [json.loads(x)["call"] for x in log.read_text().splitlines()]
    assert names[:2] == ["setup", "setup"] and names[2:] == ["run_step"] * int(row.steps) + ["destroy"]
    lb = json.loads((out / "simulation_results.json").read_text())
    assert lb["sensors"] == ["carla_camera", "carla_speedometer", "carla_gnss", "carla_imu"]
    assert json.loads((out / "manifest.json").read_text())["agent"]["sensor_rules"] is True
    # a run folder is the rules' or not: resuming it without them is refused
    r = _cli("evaluate", "--suite", "quickstart", "--routes", "0", "--seeds", "0", "--agent",
             f"leaderboard:{PLAN_AGENT}:{log}", "--out", str(out), "--no-sensor-rules")  # fmt: skip
    assert r.returncode == 2 and "holds a run made with the Leaderboard's sensor rules" in r.stderr, r.stderr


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
    high = tmp_path / "high.py"
    high.write_text(
        "from leaderboard.autoagents.autonomous_agent import AutonomousAgent\n"
        "def get_entry_point():\n    return 'H'\n"
        "class H(AutonomousAgent):\n    def sensors(self):\n"
        "        return [{'type': 'sensor.camera.rgb', 'id': 'top', 'x': 0, 'y': 0, 'z': 50, 'roll': 0, "
        "'pitch': -90, 'yaw': 0, 'width': 64, 'height': 64, 'fov': 90}]\n"
    )
    cases = [
        (tmp_path / "missing.py", "no agent file"),
        (no_entry, "has no get_entry_point()"),
        (wrong_class, "names 'Nobody', which is no class of the file"),
        (lidar, "sumodrive simulates no LiDAR"),
        (high, "sensor rule 'mounts within 3 m of the car' (Leaderboard 2.x, SENSORS track): sensor 'top' is "
               "mounted 50.00 m from the vehicle's origin"),
        (f"{EXAMPLE}:{tmp_path / 'x.jsonl'}", "sensor rule 'allowed types' (Leaderboard 2.x, SENSORS track): sensor "
                                              "'front_seg' is a sensor.camera.semantic_segmentation"),
    ]
    for path, message in cases:
        r = _cli("evaluate", "--suite", "quickstart", "--agent", f"leaderboard:{path}", "--out", str(tmp_path / "o"))
        assert r.returncode == 2, (path, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], r.stderr
    assert not (tmp_path / "o").exists()
