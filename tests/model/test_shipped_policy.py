"""The learned policy shipped in model/policies: it is the default agent, it loads as a safe
checkpoint of the current renderer, and it drives real quickstart episodes to their goals."""

from __future__ import annotations

import numpy as np
import torch

from sumodrive.harness.core.config import load_suite
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.runs.agents import DEFAULT_AGENT, SHIPPED_POLICY, resolve_agent
from sumodrive.model.agent import PolicyAgent
from sumodrive.render.version import APPEARANCE_VERSION

torch.set_num_threads(1)


def test_the_shipped_attention_loss_policy_is_the_default_agent():
    assert SHIPPED_POLICY.is_file() and DEFAULT_AGENT == str(SHIPPED_POLICY)
    assert SHIPPED_POLICY.stat().st_size <= 20 * 2**20
    agent = resolve_agent()
    assert isinstance(agent, PolicyAgent)
    meta = agent.meta
    assert meta["method"] == "att-loss" and meta["att_weight"] == 10.0 and meta["preset"]["name"] == "cpu"
    assert meta["appearance_version"] == APPEARANCE_VERSION and meta["towns_used"] == ["town01"]
    assert set(meta["rounds_used"]) == {"0", "1", "2", "3", "4", "5"}  # the expert data and five on-policy rounds
    assert meta["augment"]["library"] == "albumentations" and meta["backbone_weights_sha256"]  # the issue-25 recipe
    assert meta["weathers_used"] == ["ClearNoon", "ClearSunset", "HardRainNoon", "WetNoon"]
    assert not meta["allow_test_weather"]


def test_the_shipped_policy_drives_off_and_follows_the_route():
    suite = load_suite("quickstart")
    res = run_episode(suite, 0, suite.weathers[0], 0, resolve_agent(), max_steps=120)
    speed = res.log.speed_mps
    assert speed.max() > 2.0  # it starts off by itself (no inertia at the start)
    assert res.route_completion > 5.0  # and makes progress along the route in 12 s
    assert np.isfinite(res.log.trajectory()).all()


def test_the_shipped_policy_completes_both_quickstart_routes():
    """The README's first command (``sumodrive evaluate``) reaches the goal of both routes."""
    suite = load_suite("quickstart")
    agent = resolve_agent()
    for route in range(len(suite.routes)):
        res = run_episode(suite, route, suite.weathers[0], 0, agent)
        assert res.status == "Completed" and res.route_completion == 100.0, (route, res.status)
