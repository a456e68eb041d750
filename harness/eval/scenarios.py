"""Scenarios along a Leaderboard route: spawned and scripted through the World when the ego
reaches each trigger.

A suite's route lists its scenarios (``harness.core.config.ScenarioSpec``: type, the route distance
of the trigger, for some a side). The ``ScenarioDirector`` of an episode watches the ego's route
progress; when it reaches a trigger the scenario starts, scripts its actors step by step and ends
when the ego is past it. Each start and end is an event (``scenario_start`` / ``scenario_end``,
``other`` = the type, ``value`` = the Leaderboard scenario number) in ``infractions.csv``, and the
per-step log's ``scenario`` column holds the number of the one running. A scenario still running
``SCENARIO_TIMEOUT_S`` after it started is ended and charged as ``scenario_timeout`` (Leaderboard
2.0's term: a penalty under ``lb2``/``lb21``, none under ``lb1``).

The types (facts from ScenarioRunner's leaderboard-1.0 sources; distances along the route):

* ``control_loss`` (Scenario 1): the ego's own control is perturbed for ``LOSS_BURST_S`` at 12, 46
  and 72 m past the trigger: a steering offset (one draw per scenario, either side, 0.05-0.12)
  and +0.05 throttle. (In Leaderboard 1.0 this noise is defined but never applied to the ego; here
  it is.) Nothing is spawned.
* ``crossing_pedestrian`` (Scenario 3): a person stands on the kerb 12 m past the trigger, one lane
  width right of the rightmost lane's centre, hidden behind a van parked on the kerb just before
  it; when the ego is within 14 m of it along the route (at once, in practice) it walks across at
  3.8 m/s, half of 1 + 1.25 x 2 lane widths, then on until it has walked all of it or the ego has
  driven 5 m more; then person and van are removed.
* ``turn_cyclist`` (Scenario 4): a bicycle waits on the kerb 9 m past the exit of the junction the
  route turns at (after the trigger); when the ego is within 13 m + 2.1 lane widths of it along the
  route it crosses the exit road, accelerating (3 m/s^2) to at most 10 m/s over 2.1 lane widths,
  then coasts; it is removed 5 s later.
* ``red_light_runner`` (Scenario 7), ``unprotected_left`` (8), ``right_turn_crossing`` (9) at the
  first signalled junction after the trigger, ``junction_crossing`` (10) at the first one without
  lights: a vehicle on another approach goes straight through, timed to reach the point where its
  path crosses the ego's when the ego does (its speed re-timed every step until it is 5 m from its
  stop line; after that it keeps its speed, and one that ignores the rules does not brake for
  the ego either). For 7 it comes from the left or right and runs its red; for 8 it is oncoming and the
  ego's left turn yields on a permissive green; for 9 it comes from the left into the road the ego
  turns right into, with green while the ego's right turn must yield; for 10 it crosses from the
  left or right and does not yield. At the signalled junctions the light is held (the ego's link
  green, 'g' where it must yield, the vehicle's as above, every other link red) until the ego has
  left the junction, as the Leaderboard's light manipulation does, and then given back (at the
  latest ``LIGHT_HOLD_MAX_S`` after the start: a held light must not hold up the ego's own lane for
  ever); the ego's whole approach is green then, its own way 'g' where it must yield.
  Junction scenarios end 20 m past the junction.

Every draw comes from the director's own generator, seeded from (episode seed, route id): the same
seed gives the same scenarios at the same times.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sumodrive.harness.agents.expert import JunctionCrossing, route_crossings
from sumodrive.harness.core.config import SCENARIO_TYPES, ScenarioSpec
from sumodrive.harness.core.types import Control
from sumodrive.harness.eval.criteria.events import Event
from sumodrive.harness.maps.mapinfo import Route, light_link_table, load_map, read_net
from sumodrive.harness.sim.actors import ACTOR_SIZE, BICYCLE, PERSON, VAN, ScriptedActor

SCENARIO_TIMEOUT_S = 240.0  # [s] Leaderboard 2.0's scenario timeout
LOSS_POINTS_M = (12.0, 46.0, 72.0)  # [m] past the trigger: control-loss bursts
LOSS_BURST_S = 1.0  # [s]
LOSS_STEER = (0.05, 0.12)  # steering offset magnitude range
LOSS_THROTTLE = 0.05
WALKER_AHEAD_M = 12.0  # [m] past the trigger
WALKER_SPEED_MPS = 3.8
WALKER_START_M = 14.0  # [m] along the route
WALKER_EGO_MORE_M = 5.0  # [m]
CYCLIST_PAST_EXIT_M = 9.0  # [m]
CYCLIST_SPEED_MPS = 10.0
CYCLIST_ACCEL_MPS2 = 3.0
CYCLIST_LIFE_S = 5.0  # [s] after it crossed
JUNCTION_END_M = 20.0  # [m] past the junction's exit
FOE_SPEED_MPS = {"red_light_runner": 10.0, "unprotected_left": 8.0, "right_turn_crossing": 7.0,
                 "junction_crossing": 8.0}  # fmt: skip
FOE_SPEED_RANGE = (3.0, 14.0)  # [m/s] while it is re-timed
FOE_FREE_M = 5.0  # [m] before its stop line it stops being re-timed
EGO_ETA_MIN_MPS = 4.0  # [m/s] the ego's arrival is timed at no less than this speed
LIGHT_HOLD_MAX_S = 40.0  # [s] a held light is given back after this even if the ego has not passed
SIGNALLED = ("red_light_runner", "unprotected_left", "right_turn_crossing")


@dataclass
class _Running:
    spec: ScenarioSpec
    index: int
    started_s: float
    actors: list[str] = field(default_factory=list)
    vehicles: list[str] = field(default_factory=list)
    light: str = ""
    end_m: float = math.inf
    state: dict = field(default_factory=dict)


class ScenarioDirector:
    """The scenarios of one episode (see the module docstring)."""

    def __init__(self, town: str, route: Route, specs: tuple[ScenarioSpec, ...], seed: int, route_id: int):
        self.town, self.route, self.specs = town, route, tuple(specs)
        self.rng = np.random.default_rng([int(seed), int(route_id), 0x5CE])
        self._cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(route.xy, axis=0).T))]
        self._crossings = route_crossings(town, route) if specs else ()
        self._next = 0
        self._running: list[_Running] = []
        self._loss: tuple[float, float] | None = None  # (until [s], steer offset) of a burst
        self.log: list[tuple[float, str, str]] = []  # (time, scenario type, what happened): for tests
        self.closest: dict[int, float] = {}  # scenario index -> the closest its actors came to the ego [m]
        self.finished: list[_Running] = []  # the scenarios that ended, in order (for tests and tools)

    # ------------------------------------------------------------------ the loop's hooks
    @property
    def active(self) -> int:
        """The Leaderboard number of the scenario running (the latest), 0 when none."""
        return SCENARIO_TYPES[self._running[-1].spec.type] if self._running else 0

    def perturb(self, time_s: float, control: Control) -> tuple[Control, bool]:
        """The executed control: the agent's, or with a control-loss burst's offsets."""
        if self._loss is None or time_s >= self._loss[0] - 1e-9:
            return control, False
        steer = min(1.0, max(-1.0, control.steer + self._loss[1]))
        throttle = min(1.0, control.throttle + LOSS_THROTTLE) if control.brake <= 0.0 else control.throttle
        return Control(steer=steer, throttle=throttle, brake=control.brake), True

    def update(self, world, time_s: float, ego, progress_m: float, snapshot=None) -> list[Event]:
        """After a step: start what the ego reached, script what runs, end what it passed.
        ``snapshot`` (the world after the step) measures how close each scenario's actors came to
        the ego (``closest``)."""
        events: list[Event] = []
        if snapshot is not None:
            self._measure(snapshot, ego)
        while self._next < len(self.specs) and progress_m >= self.specs[self._next].trigger_m:
            run = _Running(self.specs[self._next], self._next, time_s)
            self._next += 1
            getattr(self, f"_start_{run.spec.type}")(world, run, time_s, ego, progress_m)
            self._running.append(run)
            events.append(self._event(time_s, ego, "scenario_start", run))
        for run in list(self._running):
            done = getattr(self, f"_step_{run.spec.type}")(world, run, time_s, ego, progress_m)
            timed_out = not done and time_s - run.started_s >= SCENARIO_TIMEOUT_S
            if done or timed_out:
                self._finish(world, run)
                self._running.remove(run)
                self.finished.append(run)
                if timed_out:
                    events.append(self._event(time_s, ego, "scenario_timeout", run))
                events.append(self._event(time_s, ego, "scenario_end", run))
        return events

    def _measure(self, snapshot, ego) -> None:
        for run in self._running:
            for ids, xyz in (
                (snapshot.vehicle_ids, snapshot.vehicle_xyz),
                (snapshot.pedestrian_ids, snapshot.pedestrian_xyz),
            ):
                for k in np.nonzero(np.isin(ids, run.actors + run.vehicles))[0]:
                    d = float(np.hypot(xyz[k, 0] - ego.x_m, xyz[k, 1] - ego.y_m))
                    self.closest[run.index] = min(self.closest.get(run.index, math.inf), d)

    def close(self, world) -> None:
        """The episode ended: give back what the running scenarios hold."""
        for run in self._running:
            self._finish(world, run)

    # ------------------------------------------------------------------ helpers
    def _event(self, time_s, ego, kind, run) -> Event:
        self.log.append((time_s, run.spec.type, kind))
        return Event(time_s, kind, ego.x_m, ego.y_m, run.spec.type, float(SCENARIO_TYPES[run.spec.type]))

    def _finish(self, world, run: _Running) -> None:
        for aid in run.actors:
            world.remove_actor(aid)
        if run.light:
            world.release_light(run.light)
            run.light = ""
        if run.spec.type == "control_loss":
            self._loss = None

    def _index_at(self, s_m: float) -> int:
        return int(np.clip(np.searchsorted(self._cum, s_m), 0, len(self._cum) - 1))

    def _frame(self, s_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Route point, unit forward and unit left at route distance ``s_m``."""
        i = self._index_at(s_m)
        h = float(self.route.heading[i])
        u = np.array([math.cos(h), math.sin(h)])
        return self.route.xy[i].copy(), u, np.array([-u[1], u[0]])

    def _kerb_offset(self, s_m: float) -> tuple[float, float]:
        """(distance right of the route to the rightmost drive lane's centre plus its width, that
        width): where the Leaderboard puts a walker or cyclist waiting on the kerb."""
        i = self._index_at(s_m)
        lane_id = str(self.route.lane[i])
        mapinfo = load_map(self.town)
        here = mapinfo.lane(lane_id)
        drive = [ln for ln in mapinfo.lanes if ln.edge == here.edge and ln.kind == here.kind and not ln.internal]
        rightmost = min(drive, key=lambda ln: ln.index) if drive else here
        p, _u, left = self._frame(s_m)
        d = rightmost.shape - p
        k = int(np.argmin(np.hypot(*d.T)))
        right_m = max(0.0, -float(d[k] @ left))
        return right_m + rightmost.width_m, rightmost.width_m

    def _junction_after(self, s_m: float, signalled: bool | None) -> JunctionCrossing | None:
        for c in self._crossings:
            if c.s_entry_m >= s_m and (signalled is None or bool(c.tls) == signalled):
                return c
        return None

    def _ego_eta(self, ego, progress_m: float, s_target: float) -> float:
        return max(s_target - progress_m, 0.0) / max(ego.speed_mps, EGO_ETA_MIN_MPS)

    # ------------------------------------------------------------------ 1: control loss
    def _start_control_loss(self, world, run, time_s, ego, progress_m) -> None:
        sign = 1.0 if self.rng.random() < 0.5 else -1.0
        run.state.update(steer=sign * float(self.rng.uniform(*LOSS_STEER)), burst=0)
        self.log.append((time_s, run.spec.type, f"steer offset {run.state['steer']:+.3f}"))

    def _step_control_loss(self, world, run, time_s, ego, progress_m) -> bool:
        k = run.state["burst"]
        if k < len(LOSS_POINTS_M) and progress_m >= run.spec.trigger_m + LOSS_POINTS_M[k]:
            self._loss = (time_s + LOSS_BURST_S, run.state["steer"])
            run.state["burst"] = k + 1
            self.log.append((time_s, run.spec.type, f"burst {k + 1}"))
        return run.state["burst"] == len(LOSS_POINTS_M) and (self._loss is None or time_s >= self._loss[0])

    # ------------------------------------------------------------------ 3: a person from behind a van
    def _start_crossing_pedestrian(self, world, run, time_s, ego, progress_m) -> None:
        s_w = run.spec.trigger_m + WALKER_AHEAD_M
        p, u, left = self._frame(s_w)
        offset, width = self._kerb_offset(s_w)
        start = p - left * offset
        cross = width * (1.0 + 1.25 * 2)
        walker = ScriptedActor(f"scenario{run.index}_person", PERSON, np.array([start, start + left * cross]))
        van_len = ACTOR_SIZE[VAN][0]
        van_centre = p - u * (0.5 * van_len + 0.8) - left * (0.9 * offset)
        van = ScriptedActor(f"scenario{run.index}_van", VAN, np.array([van_centre, van_centre + u * 0.01]))
        for a in (walker, van):
            world.add_actor(a)
            run.actors.append(a.id)
        run.state.update(s_walker=s_w, cross=cross, phase="wait")
        run.end_m = s_w + 40.0

    def _step_crossing_pedestrian(self, world, run, time_s, ego, progress_m) -> bool:
        walker = world.actor(run.actors[0]) if run.actors else None
        st = run.state
        if walker is not None:
            if st["phase"] == "wait" and st["s_walker"] - progress_m < WALKER_START_M:
                walker.target_mps = WALKER_SPEED_MPS
                st["phase"] = "half"
                self.log.append((time_s, run.spec.type, "walks"))
            elif st["phase"] == "half" and walker.s_m >= 0.5 * st["cross"]:
                st["phase"], st["ego_at"] = "on", progress_m
            elif st["phase"] == "on" and (walker.at_end or progress_m - st["ego_at"] >= WALKER_EGO_MORE_M):
                for aid in run.actors:
                    world.remove_actor(aid)
                run.actors.clear()
                self.log.append((time_s, run.spec.type, "removed"))
        return progress_m >= run.end_m

    # ------------------------------------------------------------------ 4: a cyclist after the turn
    def _start_turn_cyclist(self, world, run, time_s, ego, progress_m) -> None:
        turning = {j for j, d in self.route.turns if d in ("l", "r")}
        turn = next((c for c in self._crossings if c.s_entry_m >= run.spec.trigger_m and c.junction in turning), None)
        if turn is None:
            run.end_m = -math.inf  # nothing to place: ends at once
            return
        s_exit = float(self._cum[min(turn.exit + 1, len(self._cum) - 1)])
        s_bike = s_exit + CYCLIST_PAST_EXIT_M
        p, _u, left = self._frame(s_bike)
        offset, width = self._kerb_offset(s_bike)
        reach = width * (1.0 + 1.1 * 1)
        start = p - left * offset
        bike = ScriptedActor(f"scenario{run.index}_bicycle", BICYCLE, np.array([start, start + left * (reach + 20.0)]),
                             accel_mps2=CYCLIST_ACCEL_MPS2)  # fmt: skip
        world.add_actor(bike)
        run.actors.append(bike.id)
        run.state.update(s_bike=s_bike, reach=reach, phase="wait")
        run.end_m = s_bike + 40.0

    def _step_turn_cyclist(self, world, run, time_s, ego, progress_m) -> bool:
        st = run.state
        bike = world.actor(run.actors[0]) if run.actors else None
        if bike is not None:
            if st["phase"] == "wait" and st["s_bike"] - progress_m < 13.0 + st["reach"]:
                bike.target_mps = CYCLIST_SPEED_MPS
                st["phase"] = "cross"
                self.log.append((time_s, run.spec.type, "rides"))
            elif st["phase"] == "cross" and bike.s_m >= st["reach"]:
                bike.target_mps, bike.accel_mps2 = 0.0, 2.0  # coasts
                st["phase"], st["crossed_s"] = "coast", time_s
            elif st["phase"] == "coast" and time_s - st["crossed_s"] >= CYCLIST_LIFE_S:
                world.remove_actor(bike.id)
                run.actors.clear()
                self.log.append((time_s, run.spec.type, "removed"))
                return True
        return progress_m >= run.end_m

    # ------------------------------------------------------------------ 7-10: a vehicle through the junction
    def _start_junction(self, world, run, time_s, ego, progress_m) -> None:
        kind = run.spec.type
        c = self._junction_after(run.spec.trigger_m, kind in SIGNALLED)
        if c is None:
            run.end_m = -math.inf
            return
        run.end_m = float(self._cum[min(c.exit + 1, len(self._cum) - 1)]) + JUNCTION_END_M
        foe = self._foe_connection(c, kind, run.spec.side)
        if foe is None:
            self.log.append((time_s, kind, "no approach for a foe"))
            return
        in_lane, via, out_lane, tls, link = foe
        ego_path = self.route.xy[c.entry : c.exit + 1]
        via_shape = _densify(load_map(self.town).lane(via).shape, 0.5)
        d = np.hypot(ego_path[:, None, 0] - via_shape[None, :, 0], ego_path[:, None, 1] - via_shape[None, :, 1])
        i, j = np.unravel_index(int(np.argmin(d)), d.shape)
        s_meet = float(self._cum[c.entry + i])
        in_len = load_map(self.town).lane(in_lane).length_m
        foe_to_meet = float(np.hypot(*np.diff(via_shape[: j + 1], axis=0).T).sum())  # from its stop line
        eta = self._ego_eta(ego, progress_m, s_meet)
        speed = FOE_SPEED_MPS[kind]
        pos = min(max(in_len - (speed * eta - foe_to_meet), 0.5), in_len - 0.5)
        vid = f"scenario{run.index}_{kind}"
        world.clear_lanes({in_lane: pos - 8.0, via: 0.0})  # no queue between it and the junction
        in_edge, out_edge = in_lane.rsplit("_", 1)[0], out_lane.rsplit("_", 1)[0]
        # inserted at the highest speed SUMO finds safe there (a set speed it could not keep before a
        # red light would be refused), then driven at the timed one
        world.add_vehicle(vid, [in_edge, out_edge], int(in_lane.rsplit("_", 1)[1]), pos, "car", None)
        ignore = kind in ("red_light_runner", "junction_crossing")
        world.drive_vehicle(vid, speed, ignore_rules=ignore)
        run.vehicles.append(vid)
        run.state.update(vid=vid, in_lane=in_lane, in_len=in_len, to_meet=foe_to_meet, s_meet=s_meet, speed=speed,
                         ignore=ignore, timed=True, junction=c.junction, tls=tls, link=link,
                         ego_link=c.link_index)  # fmt: skip
        if c.tls:
            # the ego's whole approach green ('g': yielding where its ways cross others), so that no car
            # ahead of the ego in its lane waits at a red that does not end; the ego's own way and the
            # foe's as the scenario needs; every other link red
            ego_edge = c.in_lane.rsplit("_", 1)[0]
            states = {i: "g" for (lane, _via), (t, i) in light_link_table(self.town).items()
                      if t == c.tls and lane.rsplit("_", 1)[0] == ego_edge}  # fmt: skip
            states[c.link_index] = "g" if kind in ("unprotected_left", "right_turn_crossing") else "G"
            states[link] = "r" if kind == "red_light_runner" else "G"
            world.force_light(c.tls, states)
            run.light = c.tls
        self.log.append((time_s, kind, f"{vid} from {in_lane} at {pos:.1f} m, meets the ego at {s_meet:.1f} m"))

    def _step_junction(self, world, run, time_s, ego, progress_m) -> bool:
        st = run.state
        if st.get("timed") and world.has_vehicle(st["vid"]):
            lane, pos = world.vehicle_lane_position(st["vid"])
            if lane == st["in_lane"] and st["in_len"] - pos > FOE_FREE_M:
                eta = self._ego_eta(ego, progress_m, st["s_meet"])
                need = st["in_len"] - pos + st["to_meet"]
                world.drive_vehicle(st["vid"], float(np.clip(need / max(eta, 0.1), *FOE_SPEED_RANGE)), st["ignore"])
            else:  # from here on at its speed; one that ignores the rules does not brake for the ego either
                world.drive_vehicle(st["vid"], st["speed"], st["ignore"], blind=st["ignore"])
                st["timed"] = False
        if run.light and (progress_m >= run.end_m - JUNCTION_END_M or time_s - run.started_s >= LIGHT_HOLD_MAX_S):
            world.release_light(run.light)  # the ego has left the junction (or waited long enough)
            run.light = ""
        return progress_m >= run.end_m

    _start_red_light_runner = _start_unprotected_left = _start_right_turn_crossing = _start_junction
    _start_junction_crossing = _start_junction
    _step_red_light_runner = _step_unprotected_left = _step_right_turn_crossing = _step_junction
    _step_junction_crossing = _step_junction

    def _foe_connection(self, c: JunctionCrossing, kind: str, side: str | None):
        """(in lane, via lane, out lane, tls, link index) of the foe's straight way through the
        junction of ``c``, from the approach the scenario needs."""
        found = foe_approaches(self.town, c, float(self.route.heading[max(c.entry - 1, 0)]))
        wanted = FOE_SIDES.get(kind)
        if wanted is None:
            wanted = (side,) if side else tuple(self.rng.permutation(("left", "right")))
        for w in wanted:
            if w in found:
                return found[w]
        return None


def _densify(shape: np.ndarray, step_m: float) -> np.ndarray:
    """The polyline with points at most ``step_m`` apart (its vertices kept)."""
    out = [shape[:1]]
    for a, b in zip(shape[:-1], shape[1:], strict=True):
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / step_m)))
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.concatenate(out)


FOE_SIDES = {"unprotected_left": ("opposite",), "right_turn_crossing": ("left",)}


def foe_approaches(town: str, c: JunctionCrossing, ego_heading_rad: float) -> dict[str, tuple]:
    """The straight ways through the junction of ``c`` from its other approaches, by where they come
    from as the ego sees it (``left``, ``right``, ``opposite``): (in lane, via lane, out lane, tls,
    link index), the first drive lane of each approach."""
    found: dict[str, tuple] = {}
    for edge in read_net(town).getNode(c.junction).getIncoming():
        if edge.getFunction() or edge.getID() == c.in_lane.rsplit("_", 1)[0]:
            continue
        for lane in edge.getLanes():
            if not lane.allows("passenger"):
                continue
            shape = np.asarray(lane.getShape(), float)[:, :2]
            h = math.atan2(*(shape[-1] - shape[-2])[::-1])
            delta = (h - ego_heading_rad + math.pi) % (2 * math.pi) - math.pi
            if abs(delta) < math.radians(45):
                continue  # the same direction as the ego
            where = "opposite" if abs(delta) > math.radians(135) else "right" if delta > 0 else "left"
            for conn in lane.getOutgoing():
                if conn.getDirection() == "s" and conn.getViaLaneID():
                    found.setdefault(where, (lane.getID(), conn.getViaLaneID(), conn.getToLane().getID(),
                                             conn.getTLSID(), int(conn.getTLLinkIndex())))  # fmt: skip
    return found


def place_scenarios(town: str, route: Route, counts: dict[str, int]) -> tuple[ScenarioSpec, ...]:
    """Scenarios where the route's geometry fits them (the suite generator's placement). At each
    junction one, triggered ``TRIGGER_BEFORE_JUNCTION_M`` before its stop line: at a signalled
    straight crossing a red-light runner, at a signalled left turn the oncoming car or the cyclist
    after it, at a signalled right turn the car from the left or the cyclist, at an unsignalled
    crossing with a road from the side the crossing car, at an unsignalled turn the cyclist; on the
    straight stretches between junctions a person from behind a van or a control loss, where there
    is room. Where several fit, the one placed least often so far (``counts``, updated) is taken,
    so every type appears over a suite."""
    crossings = route_crossings(town, route)
    turns = dict(route.turns)
    cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(route.xy, axis=0).T))]
    out: list[ScenarioSpec] = []
    free_from = 5.0  # [m] where the next scenario may trigger

    def take(options: list[str], trigger: float) -> str:
        kind = min(options, key=lambda k: (counts.get(k, 0), options.index(k)))
        counts[kind] = counts.get(kind, 0) + 1
        out.append(ScenarioSpec(kind, round(float(trigger), 1)))
        return kind

    for c in crossings:
        trigger = c.s_entry_m - TRIGGER_BEFORE_JUNCTION_M
        room = trigger - 5.0 - free_from
        stretch = [k for k, need in STRETCH_NEED_M.items() if room >= need]
        if stretch:
            kind = take(stretch, free_from)
            free_from += STRETCH_NEED_M[kind] + 5.0
        exit_m = float(cum[min(c.exit + 1, len(cum) - 1)])
        if trigger < free_from:
            free_from = max(free_from, exit_m + 5.0)
            continue
        turn = turns.get(c.junction, "s")
        sides = foe_approaches(town, c, float(route.heading[max(c.entry - 1, 0)]))
        options = []
        if turn == "s" and {"left", "right"} & set(sides):
            options.append("red_light_runner" if c.tls else "junction_crossing")
        if turn == "l" and c.tls and "opposite" in sides:
            options.append("unprotected_left")
        if turn == "r" and c.tls and "left" in sides:
            options.append("right_turn_crossing")
        if turn in ("l", "r"):
            options.append("turn_cyclist")
        if not options:
            free_from = max(free_from, exit_m + 5.0)
            continue
        kind = take(options, trigger)
        free_from = exit_m + (CYCLIST_PAST_EXIT_M + 40.0 if kind == "turn_cyclist" else JUNCTION_END_M) + 5.0
    room = route.length_m - 20.0 - free_from
    stretch = [k for k, need in STRETCH_NEED_M.items() if room >= need]
    if stretch:
        take(stretch, free_from)
    return tuple(out)


TRIGGER_BEFORE_JUNCTION_M = 30.0  # [m] the Leaderboard's junction triggers lie ~30-35 m before it
STRETCH_NEED_M = {"crossing_pedestrian": WALKER_AHEAD_M + 45.0, "control_loss": LOSS_POINTS_M[-1] + 10.0}
