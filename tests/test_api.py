"""The Python API: ``sumodrive.evaluate`` with an agent object of one's own writes the standard run
folder (the expert behind a wrapper drives the CLI expert's trajectory, bit for bit), resumes it,
refuses what the CLI refuses; ``run_episode`` gives the same trajectory; the README's example runs."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

import sumodrive
from sumodrive.harness.agents.expert import ExpertAgent
from sumodrive.harness.cli import main

README = Path(__file__).resolve().parents[1] / "README.md"


class WrappedExpert:
    """An agent of a user's own: the expert behind a wrapper, counting its calls."""

    name = "wrapped-expert"

    def __init__(self):
        self.expert, self.resets, self.acts = ExpertAgent(), 0, 0

    def sensors(self):
        return self.expert.sensors()

    def reset(self, info):
        self.resets += 1
        self.expert.reset(info)

    def act(self, obs):
        self.acts += 1
        return self.expert.act(obs)


class Standstill:
    name = "standstill"

    def sensors(self):
        return sumodrive.Sensors(cameras=(), modalities=frozenset(), privileged=False)

    def reset(self, info):
        pass

    def act(self, obs):
        return sumodrive.Control(brake=1.0)


def test_an_agent_object_writes_the_run_folder_the_cli_would(tmp_path):
    agent = WrappedExpert()
    report = sumodrive.evaluate(agent, "quickstart", routes=[0], seeds=[0], out=tmp_path / "obj")
    assert isinstance(report, sumodrive.RunReport) and report.out == tmp_path / "obj"
    row = report.episodes.iloc[0]
    assert row.status == "Completed" and row.agent == "wrapped-expert"
    assert agent.resets == 1 and agent.acts == row.steps > 100
    manifest = json.loads((tmp_path / "obj" / "manifest.json").read_text())
    assert manifest["agent"] == {"kind": "object", "spec": f"{__name__}:WrappedExpert", "name": "wrapped-expert"}
    for name in ("episodes.csv", "summary.csv", "simulation_results.json", "infractions.csv"):
        assert (tmp_path / "obj" / name).is_file()
    # the same episode from the command line, with the expert itself: the same trajectory
    assert main(["evaluate", "--suite", "quickstart", "--routes", "0", "--seeds", "0", "--agent", "expert",
                 "--out", str(tmp_path / "cli"), "--workers", "0", "--no-progress"]) == 0  # fmt: skip
    import pandas as pd

    assert pd.read_csv(tmp_path / "cli" / "episodes.csv").trajectory_sha256[0] == row.trajectory_sha256
    # and one episode through run_episode, nothing written
    episode = sumodrive.run_episode(WrappedExpert(), "quickstart", route=0, seed=0)
    assert episode.trajectory_sha256 == row.trajectory_sha256 and episode.status == "Completed"
    # the same call again resumes: nothing left to run
    again = sumodrive.evaluate(WrappedExpert(), "quickstart", routes=[0], seeds=[0], out=tmp_path / "obj")
    assert again.ran == () and len(again.skipped) == 1
    # another agent into that folder, an object in worker processes, a non-agent: the CLI's refusals
    before = (tmp_path / "obj" / "episodes.csv").read_bytes()
    with pytest.raises(sumodrive.SumodriveError, match="holds a run of agent"):
        sumodrive.evaluate(Standstill(), "quickstart", routes=[0], seeds=[0], out=tmp_path / "obj")
    with pytest.raises(sumodrive.SumodriveError, match="workers=0"):
        sumodrive.evaluate(Standstill(), "quickstart", workers=2, out=tmp_path / "w")
    with pytest.raises(sumodrive.SumodriveError, match=r"lacks sensors\(\), reset\(\), act\(\)"):
        sumodrive.evaluate(object(), "quickstart", out=tmp_path / "x")
    with pytest.raises(sumodrive.SumodriveError, match="unknown suite|no suite"):
        sumodrive.evaluate(Standstill(), "no-such-suite", out=tmp_path / "y")
    assert (tmp_path / "obj" / "episodes.csv").read_bytes() == before
    assert not (tmp_path / "w").exists() and not (tmp_path / "x").exists()


def test_a_spec_string_runs_in_worker_processes(tmp_path):
    report = sumodrive.evaluate("brake", "quickstart", routes=[1], seeds=[3], out=tmp_path / "b", workers=1)
    assert report.episodes.status.tolist() == ["Failed - Agent blocked"] or report.episodes.status[0].startswith(
        "Failed"), report.episodes.status.tolist()  # fmt: skip
    assert json.loads((tmp_path / "b" / "manifest.json").read_text())["agent"]["kind"] == "builtin"


def test_the_readme_example_runs(tmp_path):
    text = README.read_text()
    section = text.split("### Python API", 1)[1].split("\n### ", 1)[0]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "Completed True", r.stdout
    assert (tmp_path / "runs" / "follow-the-route" / "manifest.json").is_file()
