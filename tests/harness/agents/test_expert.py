"""The expert driver in real SUMO runs, and agent resolution."""

from __future__ import annotations

import numpy as np
import pytest

from sumodrive.harness.agents.base import BrakeAgent
from sumodrive.harness.agents.expert import ExpertAgent, route_crossings
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Control
from sumodrive.harness.eval.criteria import REAR_SEGMENT_TAIL_M
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.maps.mapinfo import plan_route
from sumodrive.harness.runs.agents import resolve_agent


def test_resolve_agent_forms():
    assert isinstance(resolve_agent("expert"), ExpertAgent)
    assert isinstance(resolve_agent("brake"), BrakeAgent)
    user = resolve_agent("sumodrive.harness.agents:BrakeAgent")
    assert isinstance(user, BrakeAgent)
    assert resolve_agent("brake").act(None) == Control(0.0, 0.0, 1.0)
    for bad in ("nonsense", "no_such_module_xyz:Agent", "sumodrive.harness.agents:NoSuchClass"):
        with pytest.raises(SumodriveError):
            resolve_agent(bad)
    with pytest.raises(SumodriveError, match="valid forms"):
        resolve_agent("nonsense")


def test_a_file_that_is_not_a_checkpoint_is_a_clear_error(tmp_path):
    ckpt = tmp_path / "best.pt"
    ckpt.write_bytes(b"\0")
    with pytest.raises(SumodriveError) as e:
        resolve_agent(str(ckpt))
    assert str(ckpt) in str(e.value) and "\n" not in str(e.value)


def test_expert_sensors_are_privileged_without_cameras():
    s = ExpertAgent().sensors()
    assert s.privileged and s.cameras == ()


def test_expert_completes_a_route_with_turns_a_light_and_a_stop_sign_without_infractions(make_suite, check_scores):
    # j02 -> j01 (all-way stop, straight) -> j00 -> left to j10 (traffic light)
    spec = ("j02_j01_1", 40.0, "j10_j11_1", 30.0)
    suite = make_suite("town02", [spec])
    r = run_episode(suite, 0, "ClearNoon", 0, ExpertAgent())
    assert r.status == "Completed", r.status
    assert sum(r.counts[k] for k in ("red_light", "stop_sign", "collision_vehicle", "collision_layout")) == 0
    assert r.outside_route_lanes_pct == 0.0
    assert r.driving_score == 100.0
    route = plan_route("town02", *spec)
    # it tracks the lane centres: never more than 0.6 m off the route
    d = np.min(np.hypot(r.log.x_m[:, None] - route.xy[None, :, 0], r.log.y_m[:, None] - route.xy[None, :, 1]), 1)
    assert d.max() < 0.6
    # it came to a full stop at the stop sign
    assert (r.log.speed_mps[r.log.time_s > 2.0] < 0.1).any()
    check_scores(r)


def test_left_turns_at_lights_wait_inside_at_the_internal_junction_with_the_tail_past_the_line(straight_through_light):
    # j00 -> j01 -> j00 -> left at the light of j10 (across the oncoming lane); straight through j10
    left = route_crossings("town02", plan_route("town02", "j02_j01_1", 40.0, "j10_j11_1", 30.0))
    straight = route_crossings("town02", plan_route("town02", *straight_through_light))
    turn = [c for c in left if c.junction == "j10"][0]
    assert turn.tls == "j10" and turn.s_wait_m is not None and turn.s_entry_m < turn.s_wait_m < turn.s_entry_m + 15
    assert straight[0].tls == "j10" and straight[0].s_wait_m is None  # nothing to wait for inside
    expert = ExpertAgent()
    hold = expert._hold_point(turn)
    tail_to_front = expert.vehicle.length_m + REAR_SEGMENT_TAIL_M
    assert hold >= turn.s_wait_m and hold - tail_to_front > turn.s_entry_m  # moving on never runs the light
    assert expert._hold_point(straight[0]) is None


class WaitForRedThenExpert(ExpertAgent):
    """Holds still until the light ahead turns red, then hands over to the expert."""

    def __init__(self, tls, link, light_state):
        super().__init__()
        self.tls, self.link, self.go = tls, link, False
        self.light_state = light_state

    def act(self, obs):
        control = super().act(obs)
        self.go = self.go or self.light_state(obs, self.tls, self.link) == "r"
        return control if self.go else Control(0.0, 0.0, 1.0)


def test_expert_stops_at_a_red_light_and_goes_on_green(make_suite, check_scores, light_state, straight_through_light):
    suite = make_suite("town02", [straight_through_light])
    route = plan_route("town02", *straight_through_light)
    c = route_crossings("town02", route)[0]
    agent = WaitForRedThenExpert(c.tls, c.link_index, light_state)
    r = run_episode(suite, 0, "ClearNoon", 0, agent)
    assert r.status == "Completed"
    assert r.counts["red_light"] == 0
    started = np.nonzero(r.log.speed_mps > 0.5)[0][0]
    assert (r.log.speed_mps[started:] < 0.05).any()  # waited at the line after setting off
    # it stopped before the stop line (front bumper behind it)
    stop = started + int(np.argmax(r.log.speed_mps[started:] < 0.05))
    assert r.log.x_m[stop] + 2.45 < c.s_entry_m + route.xy[0, 0]
    check_scores(r)


def test_expert_stops_behind_a_vehicle_that_halts_ahead(make_suite):
    spec = ("j00_j10_1", 5.0, "j10_j20_1", 50.0)
    suite = make_suite("town02", [spec])

    def slow_car(world):
        world.add_vehicle("slow", ["j00_j10", "j10_j20"], 1, 30.0, speed_mps=3.0)
        world.step()
        world.stop_vehicle("slow")  # it brakes to a halt 25 m ahead of the ego

    agent = ExpertAgent()
    r = run_episode(suite, 0, "ClearNoon", 0, agent, setup=slow_car, max_steps=150)
    assert r.counts["collision_vehicle"] == 0
    # behind a standing car the expert ends standing, with a gap
    assert r.log.speed_mps[-1] < 0.1
    assert agent.last_reason == "vehicle"


def test_the_time_to_the_line_counts_the_slowing_for_a_turn_beyond_it():
    # j02 -> j01 -> j00 -> left at j10: at 8 m/s the stretch up to the turn at j00 is driven at speed,
    # the stretch through the turn only at the curve limit (the yellow-light decision uses this)
    from sumodrive.harness.core.types import EpisodeInfo

    route = plan_route("town02", "j02_j01_1", 40.0, "j10_j11_1", 30.0)
    expert = ExpertAgent()
    expert.reset(EpisodeInfo("t", "town02", 0, "ClearNoon", 0, 4, 0.1, route.xy))
    expert._prepare(route)
    turn = [c for c in route_crossings("town02", route) if c.junction == "j00"][0]
    k0 = int(np.searchsorted(expert._cum, turn.s_entry_m - 60.0))
    expert._index = k0
    s0 = float(expert._cum[k0])
    straight = expert._time_to_reach(s0, s0 + 20.0, 8.0)
    through = expert._time_to_reach(s0, turn.s_entry_m + 10.0, 8.0)
    assert straight == pytest.approx(20.0 / 8.0, rel=0.05)  # far from the turn: at speed
    assert through > (turn.s_entry_m + 10.0 - s0) / 8.0 * 1.15  # it slows for the turn
    assert expert._time_to_reach(s0, s0 + 40.0, 8.0) < through


def _limits_and_conflicts(agent, snap, s_front, ego, crossings):
    out = [agent._vehicle_speed(snap, s_front, ego.speed_mps, ego), agent._pedestrian_speed(snap, s_front, ego)]
    for c in crossings:
        for from_wait, to_wait in ((False, False), (True, False), (False, True)):
            agent.last_conflict = ""
            out += [agent._conflict(c, snap, from_wait, to_wait), agent.last_conflict]
        out.append(agent._exit_blocked(c, snap))
    return out


def _random_scene(rng, route, i):
    """Vehicles and pedestrians around the route from a bit behind waypoint ``i`` to 70 ahead."""
    import math
    from types import SimpleNamespace

    nv, np_ = int(rng.integers(1, 40)), int(rng.integers(1, 40))
    vi = rng.integers(max(0, i - 10), min(len(route.xy), i + 70), nv)
    pi = rng.integers(max(0, i - 10), min(len(route.xy), i + 70), np_)
    v_xy = route.xy[vi] + rng.normal(0, rng.choice([0.5, 2.0, 5.0]), (nv, 2))
    p_xy = route.xy[pi] + rng.normal(0, rng.choice([1.0, 3.0, 6.0]), (np_, 2))
    return SimpleNamespace(
        vehicle_ids=np.array([f"v{k}" for k in range(nv)], object),
        vehicle_xyz=np.c_[v_xy, np.zeros(nv)],
        vehicle_heading=np.where(rng.random(nv) < 0.5, route.heading[vi], rng.uniform(-math.pi, math.pi, nv)),
        vehicle_size=np.c_[rng.uniform(1.8, 11, nv), rng.uniform(0.65, 2.5, nv), np.ones(nv)],
        vehicle_speed=np.where(rng.random(nv) < 0.3, 0.0, rng.uniform(0, 14, nv)),
        pedestrian_ids=np.array([f"p{k}" for k in range(np_)], object),
        pedestrian_xyz=np.c_[p_xy, np.zeros(np_)],
        pedestrian_heading=rng.uniform(-math.pi, math.pi, np_),
        pedestrian_speed=np.where(rng.random(np_) < 0.3, 0.0, rng.uniform(0, 2.5, np_)),
    )


def test_the_pre_filters_never_drop_what_could_change_a_limit(monkeypatch):
    # the expert tests in full only the vehicles and pedestrians its pre-filters keep; with the
    # pre-filters keeping everything (distances 0) every limit and conflict must come out the same,
    # on random scenes around random points of real routes
    import math

    import sumodrive.harness.agents.expert as X
    from sumodrive.harness.core.config import STEP_S, load_suite
    from sumodrive.harness.core.types import EgoFacts, EpisodeInfo

    rng = np.random.default_rng(11)
    seen = {"vehicle": 0, "pedestrian": 0, "conflict": 0, "exit": 0}
    for suite_name in ("nocrash-town01-busy", "leaderboard-town05"):
        suite = load_suite(suite_name)
        for route_id in (0, 4):
            spec = suite.routes[route_id]
            route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
            agent = ExpertAgent()
            agent.reset(EpisodeInfo(suite.name, suite.town, route_id, "ClearNoon", 0, 4, STEP_S, route.xy))
            agent._prepare(route)
            for _ in range(40):
                i = int(rng.integers(0, len(route.xy) - 5))
                agent._index = i
                ex, ey = route.xy[i] + rng.normal(0, 0.3, 2)
                ego = EgoFacts(float(ex), float(ey), float(route.heading[i]), float(rng.uniform(0, 12)), "", ())
                snap = _random_scene(rng, route, i)
                s_front = float(agent._cum[i]) + 2.45 + rng.normal(0, 0.3)
                crossings = [c for c in agent._crossings if abs(c.entry - i) < 60]
                pruned = _limits_and_conflicts(agent, snap, s_front, ego, crossings)
                with monkeypatch.context() as m:
                    m.setattr(X, "_min_dist2", lambda pts, wp: np.zeros(len(pts)))
                    m.setattr(X, "_rect_dist2", lambda wp, centre, *a: np.zeros(len(centre)))
                    m.setattr(X, "_segment_dist2", lambda wp, a, b: np.zeros(len(a)))
                    assert _limits_and_conflicts(agent, snap, s_front, ego, crossings) == pruned
                seen["vehicle"] += pruned[0] < math.inf
                seen["pedestrian"] += pruned[1] < math.inf
                seen["conflict"] += sum(x is True for x in pruned[2::7])
                seen["exit"] += sum(x is True for x in pruned[8::7])
    assert min(seen.values()) > 5, seen  # the scenes had vehicles ahead, pedestrians in the way, conflicts


def _expert_on_town02_busy(route_id: int, seed: int, xy: tuple[float, float], params=None):
    """An expert prepared for route ``route_id`` of nocrash-town02-busy-newweather, its waypoint the
    one nearest ``xy``; (agent, route, front bumper's route distance there)."""
    from sumodrive.harness.core.config import STEP_S, load_suite
    from sumodrive.harness.core.types import EpisodeInfo

    suite = load_suite("nocrash-town02-busy-newweather")
    spec = suite.routes[route_id]
    route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    agent = ExpertAgent(params)
    agent.reset(EpisodeInfo(suite.name, suite.town, route_id, "ClearNoon", seed, 4, STEP_S, route.xy))
    agent._prepare(route)
    agent._index = int(np.argmin(np.hypot(*(route.xy - xy).T)))
    return agent, route, float(agent._cum[agent._index]) + 2.45


def test_a_car_standing_in_front_of_the_bumper_beside_the_corridor_stops_the_ego():
    # town02 busy route 9, seed 4 at 112 s: the ego stood in a left turn (for a pedestrian) with its
    # heading 15 degrees behind the route's; v050 stood 1.6 m from the route, outside the corridor,
    # and its corner 0.5 m ahead of the ego's bumper. Moving off, the ego drove into it.
    import math
    from types import SimpleNamespace

    from sumodrive.harness.agents.expert import ExpertParams
    from sumodrive.harness.core.types import EgoFacts

    snap = SimpleNamespace(
        vehicle_ids=np.array(["v050"], object), vehicle_xyz=np.array([[140.0, 98.4, 0.0]]),
        vehicle_heading=np.radians([144.7]), vehicle_size=np.array([[4.6, 1.85, 1.5]]), vehicle_speed=np.zeros(1),
    )  # fmt: skip
    ego = EgoFacts(134.9, 97.5, math.radians(43.9), 0.0, "", ())
    limits = []
    for params in (ExpertParams(), ExpertParams(vehicle_box_m=-1.0)):  # the box off: the corridor alone
        agent, _route, s_front = _expert_on_town02_busy(9, 4, (ego.x_m, ego.y_m), params)
        limits.append(agent._vehicle_speed(snap, s_front, 0.0, ego))
    assert limits[0] == 0.0 and limits[1] > 3.0, limits


def test_a_person_standing_on_the_inside_corner_of_a_turn_stops_the_ego():
    # town02 busy route 15, seed 0 at 123.6 s: the ego stood at the line of a right turn; p035 stood on
    # the corner 1.35 m right of the turn's path, exactly at the standing person's half width. Moving
    # off, the ego's right front corner hit it. In a turn the corridor is wider on the inside.
    import math
    from types import SimpleNamespace

    from sumodrive.harness.agents.expert import ExpertParams
    from sumodrive.harness.core.types import EgoFacts

    ego = EgoFacts(82.53, 1.75, math.radians(-179.99), 0.0, "", ())
    limits = []
    for dy in (0.0, 3.0):  # on the corner; 3 m farther along the kerb, away from the path
        snap = SimpleNamespace(
            pedestrian_ids=np.array(["p035"], object), pedestrian_xyz=np.array([[76.62, 3.50 + dy, 0.15]]),
            pedestrian_heading=np.radians([-90.0]), pedestrian_speed=np.zeros(1),
        )  # fmt: skip
        for params in (ExpertParams(), ExpertParams(turn_inside_m=0.0)):
            agent, _route, s_front = _expert_on_town02_busy(15, 0, (ego.x_m, ego.y_m), params)
            limits.append(agent._pedestrian_speed(snap, s_front, ego))
    assert limits[0] < 4.0 and limits[1] == math.inf, limits  # the inside margin is what stops it (3 m short)
    assert limits[2] == math.inf  # not someone farther away on the kerb


def test_at_an_all_way_stop_only_foes_at_or_in_the_junction_conflict():
    # town02 j01 is an all-way stop: the ego, at its line from the north, turns left (east). A car
    # from the south going north at 8 m/s, 10 m short of the junction, will stop at its own line
    # first: no conflict (the expert waited 100 s there, town02 busy route 3 seed 2); the same car
    # inside the junction is one, and so is the car short of it if j01 were a priority junction.
    import math
    from types import SimpleNamespace

    def conflict(y_m: float, allway: bool) -> bool:
        agent, _route, _s = _expert_on_town02_busy(3, 2, (-1.8, 108.0))
        if not allway:
            agent._allway = {}
        crossing = [c for c in agent._crossings if c.junction == "j01"][0]
        snap = SimpleNamespace(
            vehicle_ids=np.array(["v1"], object), vehicle_xyz=np.array([[1.8, y_m, 0.0]]),
            vehicle_heading=np.array([math.pi / 2]), vehicle_size=np.array([[4.6, 1.85, 1.5]]),
            vehicle_speed=np.array([8.0]),
        )  # fmt: skip
        return agent._conflict(crossing, snap)

    assert not conflict(75.0, allway=True)  # j01 is all-way in the map: the agent found it
    assert conflict(75.0, allway=False)
    assert conflict(89.0, allway=True) and conflict(89.0, allway=False)


def test_a_car_that_drove_into_the_egos_side_from_behind_does_not_hold_it():
    # leaderboard-town05 route 9 seed 21: v081 changed lanes into the standing ego's side, its centre
    # 1.8 m behind the ego's and 0.6 m right, and stood there with the ego as its SUMO leader; the ego
    # counted its front (beside its own front half) as in the path and waited until agent blocked.
    # Now a car going the ego's way with its centre behind counts only ahead of the bumper; a car
    # cutting in beside the front, or a long one whose front reaches past the bumper, still does.
    import math
    from types import SimpleNamespace

    from sumodrive.harness.core.types import EgoFacts

    suite_route = 0
    agent, route, _s = _expert_on_town02_busy(suite_route, 0, (0.0, 0.0))
    kappa = np.abs(np.gradient(np.unwrap(route.heading)))
    i = int(np.flatnonzero(kappa[:-60] < 1e-4)[10])  # a straight stretch
    agent._index = i
    h = float(route.heading[i])
    u, n = np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])
    ego = EgoFacts(float(route.xy[i, 0]), float(route.xy[i, 1]), h, 0.0, "", ())
    s_front = float(agent._cum[i]) + 2.45

    def limit(ahead_m: float, length_m: float) -> float:
        c = route.xy[i] + ahead_m * u - 0.6 * n
        snap = SimpleNamespace(
            vehicle_ids=np.array(["v081"], object), vehicle_xyz=np.array([[c[0], c[1], 0.0]]),
            vehicle_heading=np.array([h]), vehicle_size=np.array([[length_m, 1.85, 1.5]]), vehicle_speed=np.zeros(1),
        )  # fmt: skip
        return agent._vehicle_speed(snap, s_front, 0.0, ego)

    assert limit(-1.8, 4.6) > 5.0  # beside the ego's rear half: it drives off
    assert limit(+1.0, 4.6) == 0.0  # beside its front, cutting in: it waits
    assert limit(-1.0, 12.0) == 0.0  # a bus whose front reaches 2.5 m past the bumper: it waits
