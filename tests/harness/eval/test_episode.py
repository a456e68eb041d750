"""The closed-loop episode: failure rules, determinism, the result record, agent errors."""

from __future__ import annotations

import numpy as np
import pytest

from sumodrive.harness.agents.base import AgentError, BrakeAgent
from sumodrive.harness.agents.expert import ExpertAgent
from sumodrive.harness.core.types import Sensors
from sumodrive.harness.eval.episode import run_episode, trajectory_sha256
from sumodrive.harness.maps.mapinfo import plan_route

SHORT = ("j00_j10_1", 5.0, "j00_j10_1", 45.0)  # 40 m: NoCrash timeout 40 / (5 / 3.6) + 20 = 48.8 s
LONG = ("j00_j10_1", 5.0, "j21_j22_1", 30.0)  # 250 m: timeout 200 s, so blocked (180 s) fires first


def test_brake_agent_times_out_on_a_short_route_and_is_blocked_on_a_long_one(make_suite, check_scores):
    suite = make_suite("town02", [SHORT, LONG])
    short = run_episode(suite, 0, "ClearNoon", 0, BrakeAgent())
    assert short.status == "Failed - Timeout"
    assert short.duration_game_s == pytest.approx(40.0 / (5.0 / 3.6) + 20.0, abs=0.15)
    assert short.route_completion < 1.0 and short.counts["timeout"] == 1
    check_scores(short)
    long = run_episode(suite, 1, "ClearNoon", 0, BrakeAgent(), record=False)
    assert long.status == "Failed - Agent blocked"
    assert long.duration_game_s == pytest.approx(180.0, abs=0.3)
    assert long.route_completion < 1.0 and long.counts["timeout"] == 0
    check_scores(long)


def test_leaving_the_route_ends_with_route_deviation_and_following_it_does_not(make_suite, check_scores, path_agent):
    spec = ("j00_j10_1", 5.0, "j10_j11_1", 40.0)  # turns left at j10
    suite = make_suite("town02", [spec])
    route = plan_route("town02", *spec)
    straight = np.stack([route.xy[0, 0] + np.arange(200.0), np.full(200, route.xy[0, 1])], axis=1)
    off = run_episode(suite, 0, "ClearNoon", 0, path_agent(straight, speed_mps=6.0))
    assert off.status == "Failed - Route deviation"
    assert off.counts["route_deviation"] == 1
    assert 0 < off.route_completion < 100
    check_scores(off)
    on = run_episode(suite, 0, "ClearNoon", 0, path_agent(route.xy, speed_mps=6.0))
    assert on.status == "Completed" and on.counts["route_deviation"] == 0
    check_scores(on)


def test_same_seed_same_trajectory_hash_and_another_seed_differs(make_suite):
    suite = make_suite("town02", [LONG], density="regular")
    a = run_episode(suite, 0, "ClearNoon", 0, ExpertAgent(), max_steps=400)
    b = run_episode(suite, 0, "ClearNoon", 0, ExpertAgent(), max_steps=400)
    c = run_episode(suite, 0, "ClearNoon", 1, ExpertAgent(), max_steps=400)
    assert a.trajectory_sha256 == b.trajectory_sha256
    assert a.trajectory_sha256 != c.trajectory_sha256
    assert a.trajectory_sha256 == trajectory_sha256(a.log.trajectory())
    assert a.log.trajectory().shape == (400, 4)
    # weathers do not change traffic: a privileged agent drives the same
    d = run_episode(suite, 0, "WetSunset", 0, ExpertAgent(), max_steps=400)
    assert d.trajectory_sha256 == a.trajectory_sha256


def test_result_record_of_a_completed_route(make_suite):
    suite = make_suite("town02", [SHORT], protocol="leaderboard", timeout="lb1")
    r = run_episode(suite, 0, "ClearNoon", 0, ExpertAgent())
    assert r.status == "Completed" and r.success
    assert (r.route_completion, r.infraction_score, r.driving_score) == (100.0, 1.0, 100.0)
    assert r.route_length_m == pytest.approx(40.0, abs=1.0)
    assert r.steps == len(r.log.time_s) and r.duration_game_s == pytest.approx(r.steps * 0.1)
    assert r.agent == "expert" and r.seed == 0 and r.route_id == 0
    assert np.all(np.diff(r.log.route_completion) >= 0) and r.log.route_completion[-1] == 100.0
    assert set(np.unique(r.log.command)) <= {1, 2, 3, 4, 5, 6}
    assert r.extra["sumo_disagreements"] == []


class Broken:
    def sensors(self):
        return Sensors(privileged=True)

    def reset(self, info):
        pass

    def act(self, obs):
        raise ZeroDivisionError("bad policy")


def test_an_exception_in_the_agent_propagates_as_agent_error(make_suite):
    suite = make_suite("town02", [SHORT])
    with pytest.raises(AgentError, match="bad policy") as info:
        run_episode(suite, 0, "ClearNoon", 0, Broken())
    assert isinstance(info.value.__cause__, ZeroDivisionError)
    # the World was closed: another episode can run in this process
    assert run_episode(suite, 0, "ClearNoon", 0, BrakeAgent(), max_steps=5).steps == 5


def test_a_setup_that_raises_leaves_no_world_running(make_suite):
    suite = make_suite("town02", [SHORT])

    def setup(world):
        raise RuntimeError("bad scene")

    with pytest.raises(RuntimeError, match="bad scene"):
        run_episode(suite, 0, "ClearNoon", 0, BrakeAgent(), setup=setup)
    assert run_episode(suite, 0, "ClearNoon", 0, BrakeAgent(), max_steps=5).steps == 5
