"""Infractions detected in real closed-loop SUMO runs, each with a case that fires and one that not.

Scripted agents (privileged, so they can read the ego's pose) follow a precomputed path at a speed
given by a small rule; the episode loop, dynamics, SUMO and the criteria are the real ones.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumodrive.harness.agents.expert import ExpertAgent, route_crossings
from sumodrive.harness.core.types import Control
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.maps.mapinfo import plan_route

OTHER_COUNTS = ("collision_pedestrian", "collision_vehicle", "collision_layout", "red_light", "stop_sign")


# town02: j00 (0, 0) -> j10 (70, 0) -> j20 (135, 0); j10 has a traffic light; j01 (0, 95) all-way stop
def _light_agent(spec, path_agent, light_state, stop: bool):
    """Waits at the start until the light turns red, then drives on; ``stop``: halts before the
    stop line until the light is green again."""
    route = plan_route("town02", *spec)
    c = route_crossings("town02", route)[0]
    state = {"go": False, "was_red_at_line": False}

    def rule(obs, s):
        lit = light_state(obs, c.tls, c.link_index)
        if not state["go"]:
            state["go"] = lit == "r"
            return 0.0
        if stop and lit in "ry" and s + 2.45 < c.s_entry_m:
            return max(0.0, min(6.0, 0.8 * (c.s_entry_m - 3.0 - (s + 2.45))))
        return 6.0

    return path_agent(route.xy, speed_rule=rule)


def test_running_a_red_light_is_one_infraction_and_stopping_none(
    make_suite, check_scores, path_agent, light_state, straight_through_light
):
    suite = make_suite("town02", [straight_through_light])
    ran = run_episode(
        suite, 0, "ClearNoon", 0, _light_agent(straight_through_light, path_agent, light_state, stop=False)
    )
    assert ran.counts["red_light"] == 1
    assert ran.status == "Completed"
    assert ran.infraction_score == pytest.approx(0.7)
    check_scores(ran)
    stopped = run_episode(
        suite, 0, "ClearNoon", 0, _light_agent(straight_through_light, path_agent, light_state, stop=True)
    )
    assert stopped.counts["red_light"] == 0
    assert stopped.status == "Completed"
    assert stopped.log.speed_mps.min() < 0.05  # it really waited at the line
    check_scores(stopped)


STOP_SIGN_ROUTE = ("j00_j01_1", 50.0, "j01_j02_1", 20.0)


def test_rolling_through_a_stop_sign_is_one_infraction_and_a_full_stop_none(make_suite, check_scores, path_agent):
    suite = make_suite("town02", [STOP_SIGN_ROUTE])
    route = plan_route("town02", *STOP_SIGN_ROUTE)
    rolled = run_episode(suite, 0, "ClearNoon", 0, path_agent(route.xy, speed_mps=4.0))
    assert rolled.counts["stop_sign"] == 1
    assert rolled.infraction_score == pytest.approx(0.8)
    check_scores(rolled)
    full_stop = run_episode(suite, 0, "ClearNoon", 0, ExpertAgent())
    assert full_stop.counts["stop_sign"] == 0
    assert full_stop.status == "Completed"
    check_scores(full_stop)


def _offset_path(route, s0, s1, ramp_m=5.0, offset_m=3.5):
    """The route with its middle part [s0, s1] moved ``offset_m`` to the left (smooth ramps)."""
    s = np.arange(len(route.xy), dtype=float)
    w = np.clip(np.minimum((s - s0) / ramp_m, (s1 - s) / ramp_m), 0.0, 1.0)
    left = np.stack([-np.sin(route.heading), np.cos(route.heading)], axis=1)
    return route.xy + left * (offset_m * w)[:, None], w


def test_driving_on_the_opposite_lane_gives_its_share_as_outside_lanes_pct(make_suite, check_scores, path_agent):
    spec = ("j00_j10_1", 5.0, "j00_j10_1", 60.0)
    suite = make_suite("town02", [spec])
    route = plan_route("town02", *spec)
    path, w = _offset_path(route, 15.0, 45.0)
    wrong = run_episode(suite, 0, "ClearNoon", 0, path_agent(path, speed_mps=5.0))
    expected = 100.0 * np.mean(w[:-1] * 3.5 > 1.75)  # past the lane boundary: nearest lane is the opposite one
    assert wrong.status == "Completed"
    assert wrong.outside_route_lanes_pct == pytest.approx(expected, abs=6.0)
    assert wrong.infraction_score == pytest.approx(1 - wrong.outside_route_lanes_pct / 100)
    check_scores(wrong)
    right = run_episode(suite, 0, "ClearNoon", 0, path_agent(route.xy, speed_mps=5.0))
    assert right.outside_route_lanes_pct == 0.0
    assert right.driving_score == pytest.approx(100.0)


PARKED_ROUTE = ("j00_j10_1", 5.0, "j00_j10_1", 60.0)


def _park(world):
    world.add_vehicle("parked", ["j00_j10"], 1, 40.0)
    world.step()
    world.stop_vehicle("parked")


def test_ramming_a_parked_vehicle_is_one_vehicle_collision_and_the_expert_stops_behind(
    make_suite, check_scores, path_agent
):
    suite = make_suite("town02", [PARKED_ROUTE])
    route = plan_route("town02", *PARKED_ROUTE)
    hit = run_episode(suite, 0, "ClearNoon", 0, path_agent(route.xy, speed_mps=6.0), setup=_park)
    assert hit.status == "Failed - Collision"
    assert hit.counts["collision_vehicle"] == 1
    assert sum(hit.counts[k] for k in OTHER_COUNTS) == 1
    check_scores(hit)
    kept = run_episode(suite, 0, "ClearNoon", 0, ExpertAgent(), setup=_park, max_steps=250)
    assert sum(kept.counts[k] for k in OTHER_COUNTS) == 0
    assert kept.log.speed_mps[-1] < 0.05
    # stopped behind: the parked car's rear is at 40 - 4.6 m on the lane, the ego's front before it
    assert kept.log.x_m[-1] + 2.45 < 40.0 - 4.6 + route.xy[0, 0] - 5.0


@pytest.fixture
def ram_agent(path_agent):
    """The ``RamAgent`` class, a ``PathAgent`` that steers at a moving target."""

    class RamAgent(path_agent):
        """Drives at whatever ``target(obs)`` returns (an (x, y) point), at a constant speed."""

        name = "ram"

        def __init__(self, target, speed_mps=4.0):
            super().__init__(np.zeros((2, 2)), speed_mps)
            self.target = target

        def act(self, obs):
            e = obs.ego
            tx, ty = self.target(obs)
            alpha = math.atan2(ty - e.y_m, tx - e.x_m) - e.heading_rad
            alpha = (alpha + math.pi) % (2 * math.pi) - math.pi
            steer = float(np.clip(-alpha / math.radians(35.0), -1, 1))
            err = 4.0 - obs.speed_mps
            return Control(steer, min(1.0, max(0.0, 0.3 + err)), 0.0 if err > 0 else min(1.0, -err))

    return RamAgent


def test_ramming_a_pedestrian_is_one_pedestrian_collision(make_suite, check_scores, ram_agent):
    spec = ("j00_j10_1", 5.0, "j10_j20_1", 40.0)
    suite = make_suite("town02", [spec], density=(0, 60))
    chosen = {}

    def target(obs):
        s = obs.snapshot
        if "id" not in chosen:
            d = np.hypot(s.pedestrian_xyz[:, 0] - obs.ego.x_m, s.pedestrian_xyz[:, 1] - obs.ego.y_m)
            chosen["id"] = s.pedestrian_ids[int(np.argmin(d))]
        k = int(np.nonzero(s.pedestrian_ids == chosen["id"])[0][0])
        return s.pedestrian_xyz[k, :2]

    hit = run_episode(suite, 0, "ClearNoon", 0, ram_agent(target), max_steps=600)
    assert hit.status == "Failed - Collision"
    assert hit.counts["collision_pedestrian"] == 1
    assert sum(hit.counts[k] for k in OTHER_COUNTS) == 1
    check_scores(hit)
    calm = run_episode(suite, 0, "ClearNoon", 0, ExpertAgent())
    assert calm.counts["collision_pedestrian"] == 0
    assert calm.status == "Completed", calm.status


def test_ramming_a_building_is_one_layout_collision(make_suite, check_scores, path_agent, ram_agent):
    spec = ("j00_j10_1", 5.0, "j00_j10_1", 60.0)
    suite = make_suite("town02", [spec])
    route = plan_route("town02", *spec)
    from sumodrive.harness.maps.mapinfo import load_map

    buildings = load_map("town02").scenery.buildings
    centres = np.array([b[0].mean(axis=0) for b in buildings])
    nearest = centres[int(np.argmin(np.hypot(*(centres - route.xy[10]).T)))]
    hit = run_episode(suite, 0, "ClearNoon", 0, ram_agent(lambda obs: nearest), max_steps=600)
    assert hit.status == "Failed - Collision"
    assert hit.counts["collision_layout"] == 1
    assert sum(hit.counts[k] for k in OTHER_COUNTS) == 1
    assert hit.infraction_score == pytest.approx(0.65 * (1 - hit.outside_route_lanes_pct / 100))
    check_scores(hit)
    clear = run_episode(suite, 0, "ClearNoon", 0, path_agent(route.xy, speed_mps=6.0))
    assert clear.counts["collision_layout"] == 0 and clear.status == "Completed"
