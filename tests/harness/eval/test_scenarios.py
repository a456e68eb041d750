"""Route scenarios in real SUMO runs: each type fires at its trigger and its actor reaches the
ego's path, the same seed gives the same scenario timing, a scenario actor the ego hits is a
collision of its class, a scenario that outlasts its time is charged under lb2 and not lb1."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumodrive.harness.agents.base import BrakeAgent
from sumodrive.harness.core.config import RouteSpec, ScenarioSpec, Suite, load_suite
from sumodrive.harness.eval import scenarios as S
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.eval.scoring import infraction_score
from sumodrive.harness.maps.mapinfo import load_map, plan_route

# leaderboard-town05-scenarios route 0 (generated): one of six types at each of its junctions and stretches
BASE = load_suite("leaderboard-town05-scenarios")
SPEC = BASE.routes[0]
ROUTE = plan_route(BASE.town, SPEC.start_lane, SPEC.start_pos_m, SPEC.goal_lane, SPEC.goal_pos_m)
CUM = np.r_[0.0, np.cumsum(np.hypot(*np.diff(ROUTE.xy, axis=0).T))]


def _suite(scenarios, density="empty") -> Suite:
    spec = RouteSpec(SPEC.start_lane, SPEC.start_pos_m, SPEC.goal_lane, SPEC.goal_pos_m, tuple(scenarios))
    return Suite("test-scenarios", "leaderboard", BASE.town, density, ("ClearNoon",), (0,), "lb1", (spec,), BASE.path)


class Recorder:
    """Wraps an agent; keeps every observation's snapshot and the ego's facts."""

    def __init__(self, agent):
        self.agent, self.seen = agent, []
        self.name = "recorder"

    def sensors(self):
        return self.agent.sensors()

    def reset(self, info):
        self.seen.clear()
        self.agent.reset(info)

    def act(self, obs):
        self.seen.append((obs.time_s, obs.ego, obs.snapshot))
        return self.agent.act(obs)


@pytest.fixture
def directors(monkeypatch):
    made = []
    init = S.ScenarioDirector.__init__

    def keep(self, *a, **k):
        init(self, *a, **k)
        made.append(self)

    monkeypatch.setattr(S.ScenarioDirector, "__init__", keep)
    return made


def _route_frame(xy):
    """(route distance, signed lateral offset, left positive) of a point near the route."""
    d = np.hypot(*(ROUTE.xy - xy).T)
    i = int(np.argmin(d))
    h = ROUTE.heading[i]
    rel = np.asarray(xy) - ROUTE.xy[i]
    return float(CUM[i] + rel @ (math.cos(h), math.sin(h))), float(rel @ (-math.sin(h), math.cos(h)))


def _track(seen, actor_id):
    """[(time, xy, speed)] of one actor in the recorded snapshots."""
    out = []
    for t, _ego, snap in seen:
        for ids, xyz, speed in ((snap.vehicle_ids, snap.vehicle_xyz, snap.vehicle_speed),
                                (snap.pedestrian_ids, snap.pedestrian_xyz, snap.pedestrian_speed)):  # fmt: skip
            k = np.nonzero(ids == actor_id)[0]
            if len(k):
                out.append((t, xyz[k[0], :2].copy(), float(speed[k[0]])))
    return out


def _ego_s(ego) -> float:
    return _route_frame(np.array([ego.x_m, ego.y_m]))[0]


def test_every_scenario_type_fires_at_its_trigger_and_its_actor_reaches_the_egos_path(path_agent, directors):
    # a blind driver follows the route at 6 m/s through every scenario of the route (and its lights)
    rec = Recorder(path_agent(ROUTE.xy, speed_mps=6.0))
    res = run_episode(_suite(SPEC.scenarios), 0, "ClearNoon", 0, rec)
    director = directors[0]
    starts = [e for e in res.events if e.type == "scenario_start"]
    assert [e.other for e in starts] == [s.type for s in SPEC.scenarios]
    ego_at = {round(t, 1): ego for t, ego, _s in rec.seen}
    for e, spec in zip(starts, SPEC.scenarios, strict=True):
        # started in the step the ego's route progress reached the trigger (1 m waypoints, 0.6 m per step)
        assert spec.trigger_m - 1.0 <= _ego_s(ego_at[round(e.time_s, 1)]) <= spec.trigger_m + 2.0, spec
    assert {e.other for e in res.events if e.type == "scenario_end"} == {s.type for s in SPEC.scenarios}
    runs = {r.spec.type: r for r in director.finished}

    # a person from behind the van walks into the ego's lane ahead of it
    person = _track(rec.seen, f"scenario{runs['crossing_pedestrian'].index}_person")
    in_lane_ahead = []
    for t, xy, _v in person:
        s, lat = _route_frame(xy)
        ego_front = _ego_s(ego_at[round(t, 1)]) + 2.45
        if abs(lat) < 1.0 and s > ego_front:
            in_lane_ahead.append(s - ego_front)
    assert in_lane_ahead and min(in_lane_ahead) < 15.0
    assert _track(rec.seen, f"scenario{runs['crossing_pedestrian'].index}_van")  # the occluder stood there

    # the cyclist crosses the exit road ahead of the turning ego
    bike = _track(rec.seen, f"scenario{runs['turn_cyclist'].index}_bicycle")
    lats = [_route_frame(xy)[1] for _t, xy, _v in bike]
    assert min(lats) < -2.0 and max(lats) > -0.5 and max(v for *_x, v in bike) > 5.0

    # the junction vehicles: each reaches the ego's path through the junction while the ego is near
    mapinfo = load_map(BASE.town)
    for kind, own_light, foe_light in (("unprotected_left", "g", "G"), ("right_turn_crossing", "g", "G"),
                                       ("red_light_runner", "G", "r"), ("junction_crossing", None, None)):  # fmt: skip
        run = runs[kind]
        st = run.state
        assert director.closest[run.index] < 12.0, (kind, director.closest[run.index])
        poly = next(j.polygon for j in mapinfo.junctions if j.id == st["junction"])
        track = _track(rec.seen, st["vid"])
        inside = [(t, xy) for t, xy, _v in track if _inside(poly, xy)]
        assert inside, kind
        if own_light is not None:  # the light as the scenario holds it when the foe drives in
            t0 = inside[0][0]
            snap = next(s for t, _e, s in rec.seen if t >= t0)
            states = {int(i): str(c) for i, c, tl in zip(snap.light_link_index, snap.light_state, snap.light_tls,
                                                         strict=True) if tl == st["tls"]}  # fmt: skip
            assert states[st["ego_link"]] == own_light and states[st["link"]] == foe_light, (kind, states)


def _inside(poly, xy) -> bool:
    x, y = xy
    n, inside = len(poly), False
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def test_the_same_seed_gives_the_same_scenarios_and_another_seed_other_draws(path_agent, directors):
    scen = (ScenarioSpec("control_loss", 20.0), ScenarioSpec("crossing_pedestrian", 130.0))
    runs = [run_episode(_suite(scen, "regular"), 0, "ClearNoon", seed, path_agent(ROUTE.xy, speed_mps=6.0),
                        max_steps=330) for seed in (0, 0, 1)]  # fmt: skip
    a, b, c = runs
    assert a.trajectory_sha256 == b.trajectory_sha256 and a.events == b.events
    assert [x for x in directors[0].log] == [x for x in directors[1].log]
    offsets = [next(w for _t, k, w in d.log if w.startswith("steer offset")) for d in directors]
    assert offsets[0] == offsets[1] != offsets[2]  # its own stream, seeded from the episode seed


def test_control_loss_perturbs_the_executed_control_from_its_first_point_on(path_agent):
    # the same blind drive with and without the scenario: identical up to 12 m past the trigger
    plain = run_episode(_suite(()), 0, "ClearNoon", 0, path_agent(ROUTE.xy, speed_mps=6.0), max_steps=200)
    lossy = run_episode(_suite((ScenarioSpec("control_loss", 20.0),)), 0, "ClearNoon", 0,
                        path_agent(ROUTE.xy, speed_mps=6.0), max_steps=200)  # fmt: skip
    xa = np.c_[plain.log.x_m, plain.log.y_m]
    xb = np.c_[lossy.log.x_m, lossy.log.y_m]
    differ = np.nonzero(np.hypot(*(xa - xb).T) > 1e-9)[0]
    assert len(differ)
    first = int(differ[0])
    assert 20.0 + S.LOSS_POINTS_M[0] - 1.0 <= _route_frame(xa[first])[0] <= 20.0 + S.LOSS_POINTS_M[0] + 2.0
    assert set(lossy.log.scenario[:first].tolist()) <= {0, 1}


def test_a_scenario_actor_the_ego_hits_is_a_collision_of_its_class(path_agent):
    # the blind driver at 8 m/s drives into the person stepping out from behind the van
    res = run_episode(_suite((ScenarioSpec("crossing_pedestrian", 130.0),)), 0, "ClearNoon", 0,
                      path_agent(ROUTE.xy, speed_mps=8.0), max_steps=330)  # fmt: skip
    hits = [e for e in res.events if e.type.startswith("collision")]
    assert hits and hits[0].type == "collision_pedestrian" and hits[0].other == "scenario0_person"


def test_a_scenario_outlasting_its_time_is_charged_under_lb2_only(monkeypatch):
    # the ego never moves: a scenario triggered at the start never ends
    monkeypatch.setattr(S, "SCENARIO_TIMEOUT_S", 3.0)
    res = run_episode(_suite((ScenarioSpec("crossing_pedestrian", 0.0),)), 0, "ClearNoon", 0, BrakeAgent(),
                      max_steps=50)  # fmt: skip
    kinds = [e.type for e in res.events]
    assert kinds.count("scenario_timeout") == 1 and kinds.index("scenario_timeout") < kinds.index("scenario_end")
    assert infraction_score(res.events, "lb1") == 1.0
    assert infraction_score(res.events, "lb2") == pytest.approx(0.7)
    assert infraction_score(res.events, "lb21") == pytest.approx(1.0 / 1.4)


def test_scripted_actors_are_rendered_like_any_other_actor():
    # a person 12 m ahead, 1 m right of the ego's lane centre, and a van parked farther on the kerb:
    # the front camera's segmentation shows them, as pedestrian and vehicle pixels, and nothing without
    from sumodrive.harness.core.config import get_weather
    from sumodrive.harness.core.types import CameraSpec
    from sumodrive.harness.sim.actors import PERSON, VAN, ScriptedActor
    from sumodrive.harness.sim.dynamics import EgoState
    from sumodrive.harness.sim.world import World
    from sumodrive.render.labels import PEDESTRIAN, VEHICLE
    from sumodrive.render.renderer import renderer_for

    suite = load_suite("nocrash-town02-regular")
    r = suite.routes[0]
    route = plan_route(suite.town, r.start_lane, r.start_pos_m, r.goal_lane, r.goal_pos_m)
    h = float(route.heading[5])
    u, n = np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])
    p = route.xy[5]
    with World(suite.town, "empty", 0) as world:
        bare = world.step()
        person, van = p + u * 12 - n * 1.0, p + u * 20 - n * 3.0
        world.add_actor(ScriptedActor("s_person", PERSON, np.array([person, person + n * 5])))
        world.add_actor(ScriptedActor("s_van", VAN, np.array([van, van + u * 0.01])))
        with_actors = world.step()
    assert list(with_actors.pedestrian_ids) == ["s_person"] and "s_van" in list(with_actors.vehicle_ids)
    cam = CameraSpec("front", 160, 160, 60.0, z_m=1.6)
    pose = EgoState(float(p[0]), float(p[1]), h, 0.0).pose
    renderer, weather = renderer_for(suite.town), get_weather("ClearNoon")
    seg = [renderer.render(s, pose, weather, (cam,), frozenset({"seg"}))["front"]["seg"] for s in (bare, with_actors)]
    assert (seg[0] == PEDESTRIAN).sum() == 0 and (seg[0] == VEHICLE).sum() == 0
    assert (seg[1] == PEDESTRIAN).sum() > 20 and (seg[1] == VEHICLE).sum() > 100
