"""One closed-loop episode: a route of a suite, driven by an agent, checked and scored.

``run_episode`` is one loop, read top to bottom: every 0.1 s step the agent **observes** (cameras
it asked for; ground truth if privileged), **acts**, the ego's dynamics move it, SUMO **steps**,
the criteria **check** the new state, and the step is **recorded**. It ends at the first
termination rule that fires.

Termination (``metrics.md``):
* goal — Leaderboard: RC = 100 (more than 99 % of the route passed and the ego's centre within
  10 m of the final waypoint); NoCrash: the same with 2 m (``NOCRASH_GOAL_RADIUS_M``);
* NoCrash: any collision ends the episode as ``Failed - Collision``; Leaderboard: collisions are
  charged and the route goes on;
* timeout (the suite's rule), agent blocked (< 0.1 m/s for more than 180 s), route deviation.
"""

from __future__ import annotations

import hashlib
import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from harness.agents.base import Agent, AgentError, agent_name
from harness.core.config import Suite, get_weather
from harness.core.types import EgoFacts, EpisodeInfo, NextLink, Observation, Pose, Snapshot
from harness.eval import criteria as C
from harness.eval.scoring import score_episode
from harness.maps.mapinfo import MapInfo, Route, light_link_table, load_map, plan_route
from harness.sim import dynamics
from harness.sim.world import EGO_LENGTH_M, EGO_WIDTH_M, World

log = logging.getLogger(__name__)

STEP_S = 0.1  # [s]
LB_GOAL_RADIUS_M = 10.0  # [m]
NOCRASH_GOAL_RADIUS_M = 2.0  # [m]
BLOCKED_AFTER_S = 180.0  # [s]
KEEP_CLEAR_RADIUS_M = 15.0  # [m] no background vehicle spawns this close to the ego's start
OUTSIDE_MARGIN_M = {"lb1": 1.3, "lb2": 0.5, "lb21": 0.5}  # [m] lane margin per scoring version
LIGHT_POLE_RADIUS_M, SIGN_RADIUS_M = 0.15, 0.08  # [m]


@dataclass(frozen=True)
class StepLog:
    """Per-step arrays (T,) of an episode: time [s], ego centre x/y [m], heading [rad], speed
    [m/s], the applied control, the command given, route completion [%]."""

    time_s: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    steer: np.ndarray
    throttle: np.ndarray
    brake: np.ndarray
    command: np.ndarray
    route_completion: np.ndarray

    def trajectory(self) -> np.ndarray:
        """(T, 4) float64 [x, y, heading, speed]."""
        return np.stack([self.x_m, self.y_m, self.heading_rad, self.speed_mps], axis=1).astype(np.float64)


@dataclass(frozen=True)
class EpisodeResult:
    suite: str
    route_id: int
    weather: str
    seed: int
    agent: str
    status: str
    success: bool
    route_completion: float  # [%]
    infraction_score: float  # [0, 1]
    driving_score: float  # [0, 100]
    counts: dict[str, int]
    outside_route_lanes_pct: float
    route_length_m: float
    duration_game_s: float
    duration_system_s: float
    steps: int
    trajectory_sha256: str
    events: tuple[C.Event, ...]
    log: StepLog
    scoring: str = "lb1"
    extra: dict = field(default_factory=dict)


def trajectory_sha256(trajectory: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(trajectory, dtype=np.float64).tobytes()).hexdigest()


def render_seed(seed: int, route_id: int, weather: str) -> int:
    """Render-noise seed of an episode; the renderer combines it with the step index."""
    digest = hashlib.sha256(f"{seed}/{route_id}/{weather}".encode()).digest()
    return int.from_bytes(digest[:4], "little")


# ------------------------------------------------------------------ the loop


def run_episode(
    suite: Suite,
    route_id: int,
    weather: str,
    seed: int,
    agent: Agent,
    scoring: str = "lb1",
    record: bool = True,
    renderer=None,
    max_steps: int | None = None,
    setup: Callable[[World], None] | None = None,
) -> EpisodeResult:
    """Drive route ``route_id`` of ``suite`` once and score it (``scoring``: lb1 | lb2 | lb21).

    ``max_steps`` cuts the run short (status ``Running``); ``setup(world)`` is called once the ego
    is in the world, before the first observation (scripted scenes: parked vehicles, ...)."""
    wall_start = time.perf_counter()
    spec = suite.routes[route_id]
    route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    start = route.xy[0]
    sensors = agent.sensors()
    n_commands = 6 if load_map(suite.town).multi_lane else 4
    info = EpisodeInfo(suite.name, suite.town, route_id, weather, seed, n_commands, STEP_S, route.xy)
    weather_preset = get_weather(weather)
    if sensors.cameras and renderer is None:
        from render.renderer import Renderer  # heavy: only for agents with cameras

        renderer = Renderer(load_map(suite.town))
    noise_seed = render_seed(seed, route_id, weather)
    goal_radius = NOCRASH_GOAL_RADIUS_M if suite.protocol == "nocrash" else LB_GOAL_RADIUS_M
    checks = EpisodeChecks(suite.town, route, suite.timeout, scoring, goal_radius)
    recorder = Recorder()
    _call(agent.reset, info)

    world = World(suite.town, suite.density, seed, stream=route_id, step_s=STEP_S,
                  keep_clear=(float(start[0]), float(start[1]), KEEP_CLEAR_RADIUS_M))  # fmt: skip
    with world:
        snapshot = world.insert_ego(route, spec.start_lane, spec.start_pos_m)
        ego = dynamics.EgoState(float(start[0]), float(start[1]), float(route.heading[0]), 0.0)
        # (no set_ego_pose here: add_ego placed it, and libsumo 1.28 crashes on the next start when
        # a World is closed with a moveToXY still pending, as it would be if reset/act raised)
        if setup is not None:
            setup(world)
        step = 0
        while not checks.finished and (max_steps is None or step < max_steps):
            # observe
            command = int(route.command[checks.progress.index])
            frames = {}
            if sensors.cameras:
                frames = renderer.render(snapshot, ego.pose, weather_preset, sensors.cameras, sensors.modalities,
                                         noise_seed, step)  # fmt: skip
            obs = Observation(step * STEP_S, ego.speed_mps, command, frames)
            if sensors.privileged:
                obs = Observation(obs.time_s, obs.speed_mps, command, frames, snapshot, route,
                                  _ego_facts(world, ego))  # fmt: skip
            # act
            control = _call(agent.act, obs).clipped()
            # step
            ego = dynamics.step(ego, control, STEP_S)
            world.set_ego_pose(ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps)
            snapshot = world.step()
            step += 1
            # check
            checks.update(step * STEP_S, ego, snapshot, world.ego_collisions(snapshot))
            # record
            recorder.add(step * STEP_S, ego, control, command, checks.progress.route_completion_pct)

    events, rc = checks.final_events(step * STEP_S, ego)
    goal = checks.goal_reached
    score = (
        score_episode(events, rc, suite.protocol, scoring, goal_reached=goal)
        if (
            goal
            or any(e.type in ("timeout", "agent_blocked", "route_deviation") for e in events)
            or (suite.protocol == "nocrash" and any(e.type in C.COLLISION_TYPES for e in events))
        )
        else _unfinished(events, rc, suite.protocol, scoring)
    )
    steplog = recorder.log()
    return EpisodeResult(
        suite=suite.name,
        route_id=route_id,
        weather=weather,
        seed=seed,
        agent=agent_name(agent),
        status=score.status,
        success=score.success,
        route_completion=score.rc,
        infraction_score=score.is_,
        driving_score=score.ds,
        counts=score.counts,
        outside_route_lanes_pct=score.outside_lanes_pct,
        route_length_m=route.length_m,
        duration_game_s=step * STEP_S,
        duration_system_s=time.perf_counter() - wall_start,
        steps=step,
        trajectory_sha256=trajectory_sha256(steplog.trajectory()),
        events=tuple(events),
        log=steplog if record else Recorder().log(),
        scoring=scoring,
        extra={"sumo_disagreements": checks.disagreements, "timeout_s": checks.timeout_s},
    )


def _unfinished(events, rc, protocol, scoring):
    """Score of a run cut short by ``max_steps`` (tools and tests): status ``Running``."""
    from dataclasses import replace

    score = score_episode([*events, C.Event(0.0, "timeout")], rc, protocol, scoring)
    return replace(score, status="Running", success=False, counts={**score.counts, "timeout": 0})


def _call(fn, *args):
    try:
        return fn(*args)
    except Exception as exc:
        raise AgentError(f"agent {getattr(fn, '__qualname__', fn)} raised {type(exc).__name__}: {exc}") from exc


def _ego_facts(world: World, ego: dynamics.EgoState) -> EgoFacts:
    # libsumo's getNextLinks rows: (lane, hasPriority, isOpen, hasFoe, via, state, direction, length)
    links = tuple(
        NextLink(
            lane=str(x[0]),
            via=str(x[4]),
            has_priority=bool(x[1]),
            is_open=bool(x[2]),
            has_foe=bool(x[3]),
            state=str(x[5]),
            direction=str(x[6]),
        )  # fmt: skip
        for x in world.ego_next_links()
    )
    lane, _pos = world.ego_lane()
    return EgoFacts(ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps, lane, links)


# ------------------------------------------------------------------ checks


@lru_cache(maxsize=4)
def _static_layout(town: str):
    """Buildings as polygons and every round static object (poles, tree trunks, light poles,
    signs) as circles: (PolygonSet, centres (K, 2), radii (K,), ids)."""
    sc = load_map(town).scenery
    buildings = C.PolygonSet.from_polygons(
        [b[0] for b in sc.buildings], [f"building{i}" for i in range(len(sc.buildings))]
    )
    centres = [sc.poles[:, :2], sc.trees[:, :2], sc.signs[:, :2]]
    radii = [sc.poles[:, 3], sc.trees[:, 4], np.full(len(sc.signs), SIGN_RADIUS_M)]
    ids = [f"pole{i}" for i in range(len(sc.poles))] + [f"tree{i}" for i in range(len(sc.trees))]
    ids += [f"sign{i}" for i in range(len(sc.signs))]
    lp = np.asarray([[p["x"], p["y"]] for p in sc.light_poles], float).reshape(-1, 2)
    centres.append(lp)
    radii.append(np.full(len(lp), LIGHT_POLE_RADIUS_M))
    ids += [f"light_pole{i}" for i in range(len(lp))]
    return buildings, np.vstack(centres), np.concatenate(radii), tuple(ids)


def _lane_segments(mapinfo: MapInfo) -> C.LaneSegments:
    return C.LaneSegments(mapinfo.seg_a, mapinfo.seg_b, mapinfo.seg_width_m, mapinfo.seg_lane)


class EpisodeChecks:
    """All criteria of one episode, updated once per step; ``finished`` once a rule ends it."""

    def __init__(self, town: str, route: Route, timeout_rule: str, scoring: str, goal_radius_m: float,
                 nocrash: bool | None = None):  # fmt: skip
        self.map = load_map(town)
        self.route = route
        self.nocrash = goal_radius_m <= NOCRASH_GOAL_RADIUS_M if nocrash is None else nocrash
        self.progress = C.RouteProgress(route.xy, goal_radius_m=goal_radius_m)
        settings = (
            C.CollisionSettings(dedup_distance_m=3.0)
            if scoring == "lb1"
            else C.CollisionSettings(dedup_distance_m=5.0, ignore_when_stopped=True)
        )
        self.collisions = C.CollisionTracker(settings)
        self.layout = _static_layout(town)
        route_lanes = {str(x) for x in route.lane}
        # red lights: the link of every junction the route enters through a light
        table = light_link_table(town)
        self._lights = []  # (tls, link index, light id, stop line, lane heading)
        stop_lines = {sl.lane: sl for sl in self.map.stop_lines}
        lanes = [str(x) for x in route.lane]
        for i in range(1, len(lanes)):
            if lanes[i].startswith(":") and not lanes[i - 1].startswith(":"):
                key = (lanes[i - 1], lanes[i])
                if key in table and lanes[i - 1] in stop_lines:
                    sl = stop_lines[lanes[i - 1]]
                    tls, link = table[key]
                    self._lights.append((tls, link, f"{tls}:{sl.lane}", sl.segment, sl.heading_rad))
        self.red_lights = C.RedLightTracker()
        zones = [z for z in self.map.stop_zones if z.lane in route_lanes]
        self.stop_signs = C.StopSignTracker([f"{z.junction}:{z.lane}" for z in zones], [z.polygon for z in zones])
        self.lanes = _lane_segments(self.map)
        self.lane_margin_m = OUTSIDE_MARGIN_M[scoring]
        self.outside = C.OutsideLanesTracker()
        self.deviation = C.RouteDeviationTracker(route.xy)
        self.blocked = C.AgentBlockedTracker(BLOCKED_AFTER_S)
        self.timeout_s = C.route_timeout_s(timeout_rule, route.length_m)
        self.timeout_rule = timeout_rule
        self.events: list[C.Event] = []
        self.disagreements: list[tuple[float, str, str]] = []
        self.finished = False
        self.goal_reached = False
        self._prev_rear: np.ndarray | None = None
        self._light_pos: dict | None = None

    def update(self, time_s: float, ego: dynamics.EgoState, snapshot: Snapshot, sumo_contacts) -> None:
        xy = np.array([ego.x_m, ego.y_m])
        rc = self.progress.update(xy)
        new: list[C.Event] = []
        # collisions from our own geometry; SUMO's events as a cross-check
        box = np.array([ego.x_m, ego.y_m, ego.heading_rad, EGO_LENGTH_M, EGO_WIDTH_M])
        contacts = self._contacts(box, snapshot)
        new += self.collisions.update(time_s, xy, ego.speed_mps, contacts)
        ours = {o for o, k in contacts if k not in ("building", "pole")}
        theirs = {o for o, _k in sumo_contacts}
        for other in sorted(ours ^ theirs):
            self.disagreements.append((time_s, other, "geometry_only" if other in ours else "sumo_only"))
        # red lights
        rear = C.rear_segment(ego.x_m, ego.y_m, ego.heading_rad, EGO_LENGTH_M)
        if self._prev_rear is not None and self._lights:
            lights = self._lights
            states = np.array([self._light_state(snapshot, t, i) for t, i, *_ in lights])
            new += self.red_lights.update(
                time_s, self._prev_rear, rear, ego.heading_rad, [x[2] for x in lights],
                np.stack([x[3] for x in lights]), states, np.array([x[4] for x in lights]),
            )  # fmt: skip
        self._prev_rear = rear
        new += self.stop_signs.update(time_s, xy, ego.speed_mps)
        # outside lanes: judged against the nearest drivable lane (never wrong-way inside junctions)
        k, _d = C.nearest_segment(xy, self.lanes.a, self.lanes.b)
        in_junction = bool(self.map.seg_internal[k])
        outside = C.outside_lanes(xy, ego.heading_rad, self.lanes, self.lane_margin_m, in_junction)
        self.outside.update(outside, self.progress.completed_m)
        # termination rules
        new += self.deviation.update(time_s, xy)
        new += self.blocked.update(time_s, ego.speed_mps, xy)
        if time_s > self.timeout_s and rc < 100.0:
            new.append(C.Event(time_s, "timeout", float(xy[0]), float(xy[1]), "", self.timeout_s))
        self.events += new
        if rc >= 100.0:
            self.goal_reached = True
        ends = {"timeout", "agent_blocked", "route_deviation"} | (set(C.COLLISION_TYPES) if self.nocrash else set())
        if self.goal_reached or any(e.type in ends for e in new):
            self.finished = True

    def _contacts(self, box: np.ndarray, snap: Snapshot) -> list[tuple[str, str]]:
        vb = (
            np.column_stack([snap.vehicle_xyz[:, :2], snap.vehicle_heading, snap.vehicle_size[:, :2]])
            if len(snap.vehicle_ids)
            else np.zeros((0, 5))
        )
        pb = (
            np.column_stack([snap.pedestrian_xyz[:, :2], snap.pedestrian_heading, snap.pedestrian_size[:, :2]])
            if len(snap.pedestrian_ids)
            else np.zeros((0, 5))
        )
        buildings, centres, radii, ids = self.layout
        near = np.hypot(*(centres - box[:2]).T) < 6.0
        return C.ego_contacts(
            box, vb, snap.vehicle_ids, snap.vehicle_types, pb, snap.pedestrian_ids, buildings,
            centres[near], radii[near], [ids[i] for i in np.nonzero(near)[0]],
        )  # fmt: skip

    def _light_state(self, snap: Snapshot, tls: str, link: int) -> str:
        if self._light_pos is None:
            self._light_pos = {
                (str(t), int(i)): n for n, (t, i) in enumerate(zip(snap.light_tls, snap.light_link_index, strict=True))
            }
        n = self._light_pos.get((tls, link))
        return "G" if n is None else str(snap.light_state[n])

    def final_events(self, time_s: float, ego: dynamics.EgoState) -> tuple[list[C.Event], float]:
        """The episode's events with the outside-lanes one appended, and the final RC."""
        events = list(self.events)
        ev = self.outside.event(time_s, ego.x_m, ego.y_m)
        if ev is not None:
            events.append(ev)
        return events, self.progress.route_completion_pct


class Recorder:
    """Collects the per-step log."""

    def __init__(self) -> None:
        self.rows: list[tuple] = []

    def add(self, time_s, ego: dynamics.EgoState, control, command: int, rc: float) -> None:
        self.rows.append((time_s, ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps, control.steer, control.throttle,
                          control.brake, command, rc))  # fmt: skip

    def log(self) -> StepLog:
        a = np.asarray(self.rows, dtype=np.float64).reshape(-1, 10)
        return StepLog(a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4], a[:, 5], a[:, 6], a[:, 7],
                       a[:, 8].astype(np.int8), a[:, 9])  # fmt: skip


__all__ = ["EpisodeResult", "StepLog", "run_episode", "trajectory_sha256", "Pose", "math"]
