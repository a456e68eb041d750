"""The ego in the World: SUMO keeps its route through junctions; pedestrians do not walk into it."""

import math

import numpy as np

from sumodrive.harness.core.config import load_suite
from sumodrive.harness.maps.mapinfo import plan_route
from sumodrive.harness.sim.traffic import Traffic
from sumodrive.harness.sim.world import EGO_LENGTH_M, EGO_WIDTH_M, World


def _drive_route(route, world, metres_per_step=1.0):
    """Move the ego along the route's waypoints (10 m/s) and yield after each step."""
    cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(route.xy, axis=0).T))]
    s = 0.0
    while s < cum[-1] - 5.0:
        s += metres_per_step
        x, y = np.interp(s, cum, route.xy[:, 0]), np.interp(s, cum, route.xy[:, 1])
        h = float(np.interp(s, cum, np.unwrap(route.heading)))
        world.set_ego_pose(float(x), float(y), h, metres_per_step / world.step_s)
        world.step()
        yield s


def test_ego_keeps_its_route_and_next_links_through_a_left_turn():
    # town02 route 4 turns left at j32: with keepRoute=2 SUMO mapped the ego onto the opposite
    # internal lane there, replaced its route by two wrong edges and getNextLinks went empty
    spec = load_suite("nocrash-town02-busy-newweather").routes[4]
    route = plan_route("town02", spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    with World("town02", "empty", seed=0) as w:
        w.add_ego(route, spec.start_lane, spec.start_pos_m)
        w.step()
        planned = tuple(route.edges)
        assert w.ego_route() == planned
        missing = 0
        for s in _drive_route(route, w):
            assert w.ego_route() == planned, f"route replaced at s = {s:.0f} m on {w.ego_lane()[0]}"
            missing += not w.ego_next_links()
            if s > 120.0:  # past the left turn at j32 and the next junctions
                break
        assert missing == 0


def _walker_gaps_to_standing_ego():
    """Gaps [m] between a person walking along a sidewalk and the ego standing across its path."""
    spec = load_suite("nocrash-town02-busy-newweather").routes[4]
    route = plan_route("town02", spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    with World("town02", (0, 0), seed=0) as w:
        w.add_ego(route, spec.start_lane, spec.start_pos_m)
        w.step()
        sumo = w._require()
        w.add_person("walker", "j22_j32", 1.0, sumo.lane.getLength("j22_j32_0") - 1.0)
        w.step()
        px, py = sumo.person.getPosition("walker")
        h = math.radians(90.0 - sumo.person.getAngle("walker"))
        ex, ey, eh = px + 6.0 * math.cos(h), py + 6.0 * math.sin(h), h + math.pi / 2  # 6 m ahead, sideways
        u = np.array([math.cos(eh), math.sin(eh)])
        gaps = []
        for _ in range(120):
            w.set_ego_pose(ex, ey, eh, 0.0)
            w.step()
            rel = np.asarray(sumo.person.getPosition("walker")) - (ex, ey)
            along, lat = abs(rel @ u), abs(rel @ np.array([-u[1], u[0]]))
            gaps.append(max(along - EGO_LENGTH_M / 2, lat - EGO_WIDTH_M / 2))
        return np.array(gaps)


def test_a_pedestrian_does_not_walk_into_the_standing_ego(monkeypatch):
    gaps = _walker_gaps_to_standing_ego()
    assert gaps.min() > 0.5  # it never touched the car
    assert gaps[0] - gaps.min() > 2.0  # it did walk up to it, and waits there
    assert gaps[-1] < 3.0
    # control: without the rule SUMO's person walks straight into the car
    monkeypatch.setattr(Traffic, "yield_to_ego", lambda self, *a: None)
    assert _walker_gaps_to_standing_ego().min() < 0.0


def test_background_vehicles_that_collide_or_stand_for_ever_are_replaced():
    # with --collision.action warn and no teleporting, two background vehicles that collided stayed
    # overlapped and blocked a junction for the rest of the episode (town02 busy route 8)
    from sumodrive.harness.sim.traffic import STUCK_AFTER_S

    with World("town02", (6, 0), seed=1) as w:
        w.step()
        sumo = w._require()
        ids = list(w.snapshot().vehicle_ids)
        a, b, c = ids[0], ids[1], ids[2]
        # b drives into a: b is removed at once, a stays
        (x, y), angle = sumo.vehicle.getPosition(a), sumo.vehicle.getAngle(a)
        sumo.vehicle.moveToXY(b, "", -1, x, y, angle, keepRoute=2)
        w.step()
        w.step()
        now = set(w.snapshot().vehicle_ids)
        assert b not in now and a in now
        assert ("collided" in w._traffic.removed[0][1]) and w._traffic.removed[0][0] == b
        # c is held still: after STUCK_AFTER_S it is replaced; the count holds throughout
        w.stop_vehicle(c)
        counts = set()
        for _ in range(int((STUCK_AFTER_S + 5.0) / w.step_s)):
            counts.add(len(w.step().vehicle_ids))
        assert c not in set(w.snapshot().vehicle_ids)
        assert (c, "stuck") in w._traffic.removed
        assert counts == {6}


def test_background_vehicles_roam_with_a_uniform_turn_at_each_junction():
    # j10_j11 ends at the 4-way crossing j11: left, straight and right are drawn alike, each walk is
    # a chain of direct turns, and the draws are the seeded generator's
    from sumodrive.harness.sim.traffic import RANDOM_WALK_EDGES

    with World("town02", (4, 0), seed=5) as w:
        w.step()
        tr = w._traffic
        assert tr._successors("j10_j11") == ["j11_j01", "j11_j12", "j11_j21"]
        walks = [tr._random_walk("j10_j11", "car", RANDOM_WALK_EDGES) for _ in range(300)]
        firsts = [walk[0] for walk in walks]
        assert {e: firsts.count(e) for e in set(firsts)}.keys() == {"j11_j01", "j11_j12", "j11_j21"}
        assert min(firsts.count(e) for e in set(firsts)) > 70  # ~100 each
        sumo = w._require()
        for walk in walks[:20]:
            assert len(walk) == RANDOM_WALK_EDGES
            chain = ["j10_j11", *walk]
            pairs = zip(chain[:-1], chain[1:], strict=True)
            assert all(len(sumo.simulation.findRoute(a, b).edges) == 2 for a, b in pairs)
        # every background vehicle's route is such a chain from where it started
        for vid in w.snapshot().vehicle_ids:
            route = list(sumo.vehicle.getRoute(vid))
            assert all(b in tr._successors(a) for a, b in zip(route[:-1], route[1:], strict=True))
    with World("town02", (4, 0), seed=5) as w2:
        w2.step()
        assert [w2._traffic._random_walk("j10_j11", "car", RANDOM_WALK_EDGES) for _ in range(300)] == walks
