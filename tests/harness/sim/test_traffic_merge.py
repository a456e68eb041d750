"""A background car that SUMO makes wait at a merge for the standing ego, on real SUMO (town02 j11)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumodrive.harness.maps.mapinfo import plan_route
from sumodrive.harness.sim import traffic as T
from sumodrive.harness.sim.world import World


def _left_turn_wait(monkeypatch, merge_wait_s: float) -> tuple[list[str], int]:
    """The ego stands at the waiting point of its left turn from the south into j11's west exit; a car
    from the north turns right into the same exit. The lanes that car drove on, and the count of
    merges the harness unblocked."""
    monkeypatch.setattr(T, "VEH_MERGE_WAIT_S", merge_wait_s)
    route = plan_route("town02", "j10_j11_1", 40.0, "j11_j01_1", 30.0)
    k = int(np.argmin(np.hypot(route.xy[:, 0] - 71.2, route.xy[:, 1] - 89.5)))  # past the internal junction
    lanes: list[str] = []
    with World("town02", "empty", 0, stream=0, step_s=0.1) as world:
        world.insert_ego(route, "j10_j11_1", 40.0)
        traffic = world._traffic
        traffic._add_vehicle("v900", ["j12_j11", "j11_j01"], 1, 70.0, "car", (200, 200, 200), speed=5.0)
        for _ in range(150):
            world.set_ego_pose(float(route.xy[k, 0]), float(route.xy[k, 1]), float(route.heading[k]), 0.0)
            snapshot = world.step()
            assert not world.ego_collisions(snapshot)
            lanes.append(traffic._sumo.vehicle.getLaneID("v900"))
        assert world.ego_lane()[0].startswith(":j11_")  # SUMO maps the ego inside the junction
        return lanes, traffic.merges_unblocked


@pytest.mark.parametrize("rule", [True, False])
def test_a_car_waiting_at_a_merge_for_the_standing_ego_goes_on(monkeypatch, rule):
    lanes, unblocked = _left_turn_wait(monkeypatch, T.VEH_MERGE_WAIT_S if rule else math.inf)
    assert ":j11_0_0" in lanes  # it reached the merge
    if rule:
        # it stood there with the ego as its leader, was let go, and drove on out of the junction
        assert unblocked == 1 and lanes[-1] == "j11_j01_1" and not lanes[-1].startswith(":")
    else:
        # without the rule it waits for the ego 8 m away (until replaced as stuck after 30 s)
        assert unblocked == 0 and lanes[-1] == ":j11_0_0"
