"""Background traffic: seeded vehicles and pedestrians kept at a constant count.

Vehicles roam: each turn is drawn at the junction a few edges ahead (like autopilot traffic); pedestrians
walk sidewalks and cross at crossings, always with a next walk queued. Both obey the lights
(SUMO's own models). Every draw comes from the generator handed in by the World. The libsumo
module is handed in too: only ``harness/world`` imports it.
"""

from __future__ import annotations

import logging
import math
from itertools import chain
from operator import itemgetter

import numpy as np
import shapely

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.maps.mapinfo import LANE_DRIVE, LANE_SIDEWALK, LANE_WALKINGAREA, MapInfo

log = logging.getLogger(__name__)

# sumodrive type -> (probability, colours to pick from)
VEHICLE_MIX = {
    "car": (0.62, ((200, 200, 205), (30, 30, 35), (150, 20, 25), (20, 50, 130), (235, 235, 230),
                   (90, 95, 100), (160, 130, 60), (30, 90, 50))),
    "van": (0.10, ((240, 240, 240), (200, 200, 195), (40, 60, 120))),
    "truck": (0.06, ((210, 90, 30), (230, 230, 225), (60, 70, 80))),
    "bus": (0.04, ((230, 180, 30), (200, 40, 40))),
    "motorcycle": (0.10, ((20, 20, 20), (180, 20, 20), (30, 60, 160))),
    "bicycle": (0.08, ((40, 120, 200), (200, 60, 40), (60, 60, 60))),
}  # fmt: skip
TYPE_SIZE = {  # length, width, height [m] — as in sumo_scenarios/vtypes.add.xml
    "car": (4.6, 1.85, 1.5),
    "van": (5.4, 2.0, 2.2),
    "truck": (8.5, 2.45, 3.3),
    "bus": (11.0, 2.5, 3.1),
    "motorcycle": (2.2, 0.8, 1.5),
    "bicycle": (1.8, 0.65, 1.7),
    "ego": (4.9, 2.1, 1.5),
}
PEDESTRIAN_SIZE = (0.5, 0.6, 1.75)
CURB_HEIGHT_M = 0.15  # [m] sidewalks and walking areas are raised by this much (the renderer's curb)
SPAWN_GAP_M = 14.0  # [m] minimum distance between spawned vehicles on one lane
RECHECK_STEPS = 10  # routes and walks are topped up every this many steps
# Pedestrians do not walk into the ego: SUMO's striping model ignores vehicles on walking areas
# (and an ego standing inside a junction), and its walking-area paths can cut across the corner of
# the carriageway, so a person would walk straight into the side of a car standing there. Like
# CARLA's walkers, which treat vehicles as obstacles, a person whose next ``PED_YIELD_LOOK_S`` of
# walking would enter the ego's footprint (plus ``PED_YIELD_MARGIN_M``) waits, at most
# ``PED_YIELD_MAX_S`` in a row while the ego moves. Someone the ego drives into is not held back:
# that stays a collision. A standing ego (below ``PED_EGO_STANDING_MPS``) is never walked into by
# someone the harness releases: a person held by it for ``PED_YIELD_MAX_S`` is replaced instead (as
# stuck vehicles are: removed, and a new person starts walking at least ``PED_RESPAWN_MIN_EGO_M``
# from the ego), which also ends the standoff where the ego waits for the people waiting for it
# (town02 busy routes 6, 9, 20: released after 10 s, they walked into the standing ego). Moving
# them past the car (person.moveToXY) ends SUMO with "Disconnected walk" on walking areas. So is a
# person standing for ``PED_YIELD_MAX_S`` just ahead of a standing ego (within ``PED_AHEAD_M`` of
# its bumper, ``PED_AHEAD_SIDE_M`` beyond its sides' margin): SUMO makes people on a walking area
# wait while the ego stands on the crossing's link, and the ego waits for them (town02 busy route
# 9; town01 dense route 12 seed 2: a person on the corner 1.8 m right of a right-turning ego's
# centre, 4.2 m ahead of its bumper, and the ego waited 180 s, agent blocked; town02 busy route 13
# seed 0: one on the inside corner of a right turn 2.85 m right of the ego's centre line, beside its
# front, 1.5 m from the turn's path, and the ego waited 40 s).
PED_YIELD_LOOK_S = 1.5  # [s]
PED_CROSSING_MARGIN_M = 1.0  # [m] a crossing this close to the ego's footprint is under it
PED_YIELD_MARGIN_M = 0.4  # [m]
PED_YIELD_MAX_S = 10.0  # [s]
PED_EGO_STANDING_MPS = 0.1  # [m/s]
PED_RESPAWN_MIN_EGO_M = 40.0  # [m]
PED_AHEAD_M = 6.0  # [m]
PED_AHEAD_SIDE_M = 1.6  # [m]
# Background vehicles do not drive into a standing ego either: SUMO's junction logic does not see
# an ego placed with moveToXY on an internal lane, so a car given green on a crossing link drove
# into the side of the ego standing in the junction for a pedestrian (town02 busy routes 4, 8).
# While the ego is inside a junction below ``VEH_YIELD_EGO_MPS`` (waiting, or creeping out after a
# wait: cars given green, or oncoming ones, drove into it as it left; town01/town02 junction j11),
# a background vehicle whose body, driven on along its lanes for ``VEH_YIELD_LOOK_S`` at its speed
# (at least ``VEH_YIELD_MIN_MPS``), would overlap the ego's footprint plus ``VEH_YIELD_MARGIN_M``
# (moved along at the ego's speed) stops, unless it is ahead of the ego going its way (the ego
# follows that one: holding it would be a deadlock).
VEH_YIELD_EGO_MPS = 6.0  # [m/s] (turns are limited to 5.5 m/s)
VEH_YIELD_LOOK_S = 2.5  # [s]
VEH_YIELD_MIN_MPS = 2.0  # [m/s]
VEH_YIELD_MARGIN_M = 0.8  # [m]
# A vehicle's look-ahead follows its lanes (the rest of its lane, then the internal lanes of its next
# links and the lanes after them), as SUMO will drive it: a straight line along its heading missed
# the cars turning through the junction (town02 busy, unseen seeds 3-5: a car turning left drove
# into the ego waiting inside the junction for it, routes 4 and 9; one turning across the ego's
# lane, route 16). Held ones stay held this long after they last were about to enter the ego's
# footprint (town02 busy route 0 seed 0: a turning car released a moment early drove into it).
VEH_HOLD_MIN_S = 1.5  # [s]
# SUMO's junction logic waits for the ego where the ego waits for it: its merge logic counts the ego
# as a leader once its front passes the internal junction of a left turn (a car turning right from
# the crossing road into the same exit stopped at the merge for the ego standing 8 m away at its
# waiting point, and the ego waited for that car, on its path: town02 busy routes 12 and 11 seed 0,
# 30 s until the car was replaced as stuck), and a car turning left from the opposite road waits at
# its own internal junction for the ego doing the same (route 9 seed 5). While the ego stands in a
# junction, a background vehicle standing on an internal lane (not the ego's) near it for
# ``VEH_MERGE_WAIT_S``, and not held by the rule above, ignores the ego at this junction (SUMO's
# ``junctionModel.ignoreIDs``) until it leaves the junction; the hold rule above still stops it if
# its body would reach the ego's, and it still waits for everyone else.
VEH_MERGE_WAIT_S = 2.0  # [s]
VEH_MERGE_NEAR_M = 25.0  # [m] ... and whose front is this close to the ego's centre
EGO_ID = "ego"  # the ego's SUMO vehicle id
_LONGEST_M = max(size[0] for size in TYPE_SIZE.values())  # [m] (a bus)
PED_DEFAULT_SPEED_MPS = 1.3  # [m/s] walking speed assumed for a person seen standing
# A person on a walking area stands on it. SUMO's striping model spreads the people waiting at a
# crossing across the crossing's whole width, and where a junction's corner is rounded the outer
# stripes end on the carriageway: town02's 4 m crossings leave people waiting up to 1.1 m out on
# the road, at curb height, 1.05 m from the centre of a right turn's lane (town02 busy route 12
# seeds 1 and 4, route 14 seeds 10 and 11: the ego waited there through whole green phases and timed
# out; seen on 9 of the 11 timeouts over seeds 0-5 and 10-12). Every position the harness uses (the
# snapshot, the holds) puts such a person at the nearest point of the walking area's polygon inset
# by ``PED_WALKINGAREA_INSET_M`` (about the person's half width); SUMO keeps its own position.
PED_WALKINGAREA_INSET_M = 0.3  # [m]
# Gridlock breaking. The World runs with ``--time-to-teleport -1`` and ``--collision.action warn``
# (the ego must never be teleported, and its collisions must stay where they happened), which also
# takes away SUMO's own remedies for background traffic: two background vehicles that collide stay
# overlapped and wait for each other for ever, and in the busy towns queues that spill back around a
# block wait for each other for ever (seen in town02 busy: a plain SUMO car on the ego's route never
# arrived on 3 of 25 routes). As SUMO would (collision.action teleport, time-to-teleport), a
# background vehicle that hit another background vehicle is removed at once, and one standing for
# more than ``STUCK_AFTER_S`` is removed if it is inside a junction (vehicles that entered on
# permissive greens can end up yielding to each other there) or farther than
# ``STUCK_MIN_EGO_DISTANCE_M`` from the ego (a queue ahead of the ego is left alone). Each is
# replaced by a new vehicle spawned at least ``RESPAWN_MIN_EGO_DISTANCE_M`` from the ego, so the
# count holds. Inside a junction ``STUCK_IN_JUNCTION_AFTER_S`` is enough: a car waiting there at its
# internal stop for the ego (which SUMO maps onto a crossing internal lane) while its front is on
# the ego's path waited until replaced, and then the next one did (town02 busy route 16 seed 0: the
# ego stood 180 s at its left-turn waiting point, agent blocked).
STUCK_AFTER_S = 90.0  # [s]
STUCK_IN_JUNCTION_AFTER_S = 30.0  # [s]
STUCK_MIN_EGO_DISTANCE_M = 40.0  # [m]
RESPAWN_MIN_EGO_DISTANCE_M = 60.0  # [m]
# Background vehicles roam: at every junction the next edge is drawn uniformly among the turns
# (the CARLA autopilot's behaviour), ``RANDOM_WALK_EDGES`` edges ahead. Shortest routes to random
# destinations (before) sent most of town02's traffic through its two central crossings j11/j21 and
# queued it there: SUMO's own driver in the ego's place reached the goal within NoCrash's timeout
# on only 90.7 % of town02 busy routes (benchmarks/sumo_pace.py, seeds 0-2).
RANDOM_WALK_EDGES = 4


_PED_TIMES = np.linspace(0.25, PED_YIELD_LOOK_S, 6)  # [s] the person's look-ahead instants
_VEH_TIMES = np.linspace(0.0, VEH_YIELD_LOOK_S, 11)  # [s] a vehicle's look-ahead instants


class Traffic:
    # Per-step caches (class defaults, so that a Traffic built without __init__ has them too). libsumo's
    # getAllSubscriptionResults builds a new dict of every subscribed object at each call (about as
    # long as a tenth of a simulation step), so the results are fetched once per step and kept until
    # the next step or the next change of the subscribed set (``_changed``, ``_step_key``).
    _steps = 0
    _epoch = 0
    _vres = None
    _vres_key = None
    _pres = None
    _pres_key = None
    _vstatic = None  # (vehicle ids, types, sizes, colours) of the last vehicle_arrays
    _vtab = None
    _vtab_key = None
    _ptab = None
    _ptab_key = None
    _psize = None

    def __init__(self, sumo, mapinfo: MapInfo, rng: np.random.Generator, keep_clear=None):
        self._sumo = sumo
        self._map = mapinfo
        self._rng = rng
        self._keep_clear = keep_clear
        self._drive = [ln for ln in mapinfo.drivable_lanes() if ln.length_m > 12.0]
        self._drive_edges = sorted({ln.edge for ln in self._drive})
        self._drive_edge_set = {ln.edge for ln in mapinfo.drivable_lanes() if not ln.internal}
        self._lanes_of: dict[str, list[str]] = {}
        for ln in mapinfo.drivable_lanes():
            self._lanes_of.setdefault(ln.edge, []).append(ln.id)
        self._next_edges: dict[str, list[str]] = {}
        # person positions after the last two steps (a person's speed is what it moved: town01 dense
        # route 23 seed 0, SUMO reported 1.2 m/s for a person who stood 165 s beside the ego's path,
        # and the expert waited for it to walk in front: agent blocked)
        self._dt = float(sumo.simulation.getDeltaT())
        self._ped_prev: dict[str, tuple[float, float]] = {}
        self._ped_now: dict[str, tuple[float, float]] = {}
        self._walk = [ln for ln in mapinfo.lanes if ln.kind == LANE_SIDEWALK and not ln.internal and ln.length_m > 6]
        self._walk_edges = sorted({ln.edge for ln in self._walk})
        # pedestrians stand on the raised surface except on crossings (road level)
        self._raised_lanes = frozenset(ln.id for ln in mapinfo.lanes if ln.kind in (LANE_SIDEWALK, LANE_WALKINGAREA))
        self._walking_areas = {ln.id: _inset(ln.shape) for ln in mapinfo.lanes if ln.kind == LANE_WALKINGAREA}
        self._vehicles: list[str] = []
        self._vtype: dict[str, str] = {}
        self._vcolor: dict[str, tuple[int, int, int]] = {}
        self._route_len: dict[str, int] = {}
        self._persons: list[str] = []
        self._steps = 0
        self._scripted: set[str] = set()
        self._held: dict[str, tuple[float, float]] = {}  # person -> (max speed to restore, held since [s])
        self._walk_speed: dict[str, float] = {}
        self.persons_replaced = 0  # persons a standing ego held for too long, replaced
        self._next_person = 0
        self._held_vehicles: set[str] = set()
        self._hold_until: dict[str, float] = {}  # held vehicle -> time until which it stays held
        self._ignoring_ego: set[str] = set()  # vehicles SUMO lets ignore the ego in their junction
        self.merges_unblocked = 0  # vehicles standing in a junction by the standing ego, let ignore it
        self._links_cache: dict[str, tuple[tuple[str, str], ...]] = {}
        self._standing_ahead: dict[str, float] = {}  # person -> standing just ahead of a standing ego since [s]
        self._ego_xy: tuple[float, float] | None = None
        self._next_id = 0
        self.removed: list[tuple[str, str]] = []  # (vehicle id, why) of every background vehicle replaced

    # ------------------------------------------------------------------ spawning
    def spawn(self, n_vehicles: int, n_pedestrians: int) -> None:
        taken: dict[str, list[float]] = {}
        attempts = 0
        while len(self._vehicles) < n_vehicles:
            attempts += 1
            if attempts > 200 * max(n_vehicles, 1):
                raise RuntimeError(f"could not place {n_vehicles} vehicles in {self._map.town}")
            self._try_spawn_vehicle(taken)
        for k in range(n_pedestrians):
            lane = self._walk[int(self._rng.integers(len(self._walk)))]
            pos = float(self._rng.uniform(1.0, lane.length_m - 1.0))
            pid = f"p{k:03d}"
            self._sumo.person.add(pid, lane.edge, pos, depart=-3, typeID="pedestrian")
            self._append_walk(pid, lane.edge)
            self._append_walk(pid, None)
            self._sumo.person.subscribe(pid, _PERSON_VARS)
            self._persons.append(pid)
        self._changed()
        self._next_person = max(self._next_person, n_pedestrians)

    def _try_spawn_vehicle(self, taken: dict[str, list[float]], away_from=None) -> bool:
        """One random placement try: a lane weighted by length, a position at least ``SPAWN_GAP_M``
        from the positions in ``taken`` on that lane, outside the keep-clear disc and at least
        ``away_from`` = (x, y, radius) away. Adds the vehicle (and its position to ``taken``) on success."""
        names = list(VEHICLE_MIX)
        probs = np.array([VEHICLE_MIX[n][0] for n in names])
        probs /= probs.sum()
        lengths = np.array([ln.length_m for ln in self._drive])
        lane = self._drive[int(self._rng.choice(len(self._drive), p=lengths / lengths.sum()))]
        pos = float(self._rng.uniform(8.0, lane.length_m - 2.0))
        if any(abs(pos - p) < SPAWN_GAP_M for p in taken.get(lane.id, [])):
            return False
        if self._keep_clear is not None and self._near(lane, pos, self._keep_clear):
            return False
        if away_from is not None and self._near(lane, pos, away_from):
            return False
        vtype = names[int(self._rng.choice(len(names), p=probs))]
        edges = self._random_route(lane.edge, vtype)
        if edges is None:
            return False
        taken.setdefault(lane.id, []).append(pos)
        vid = f"v{self._next_id:03d}"
        self._next_id += 1
        colors = VEHICLE_MIX[vtype][1]
        color = colors[int(self._rng.integers(len(colors)))]
        self._add_vehicle(vid, edges, lane.index, pos, vtype, color)
        return True

    def _near(self, lane, pos, disc) -> bool:
        x, y, r = disc
        d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(lane.shape, axis=0).T))]
        px, py = np.interp(pos, d, lane.shape[:, 0]), np.interp(pos, d, lane.shape[:, 1])
        return bool(np.hypot(px - x, py - y) < r)

    def _successors(self, edge: str) -> list[str]:
        """The drive edges a vehicle can turn into at the end of ``edge`` (sorted: draws are seeded)."""
        if edge not in self._next_edges:
            nxt = set()
            for lane in self._lanes_of.get(edge, ()):
                for link in self._sumo.lane.getLinks(lane):
                    to_edge = str(link[0]).rsplit("_", 1)[0]
                    if to_edge in self._drive_edge_set and to_edge != edge:
                        nxt.add(to_edge)
            self._next_edges[edge] = sorted(nxt)
        return self._next_edges[edge]

    def _random_walk(self, from_edge: str, vtype: str, n_edges: int) -> list[str]:
        """``n_edges`` edges after ``from_edge``, each turn drawn uniformly at the junction (as the
        CARLA autopilot roams); fewer where a turn is not allowed for ``vtype`` or nothing follows."""
        walk = [from_edge]
        for _ in range(n_edges):
            options = self._successors(walk[-1])
            if not options:
                break
            nxt = options[int(self._rng.integers(len(options)))]
            if len(self._sumo.simulation.findRoute(walk[-1], nxt, vType=vtype).edges) != 2:
                break  # not a direct turn for this vehicle class
            walk.append(nxt)
        return walk[1:]

    def _random_route(self, from_edge: str, vtype: str, min_edges: int = 2):
        walk = self._random_walk(from_edge, vtype, RANDOM_WALK_EDGES)
        if len(walk) + 1 >= min_edges:
            return [from_edge, *walk]
        for _ in range(20):
            to_edge = self._drive_edges[int(self._rng.integers(len(self._drive_edges)))]
            if to_edge == from_edge:
                continue
            r = self._sumo.simulation.findRoute(from_edge, to_edge, vType=vtype)
            if len(r.edges) >= min_edges:
                return list(r.edges)
        return None

    def _add_vehicle(self, vid, edges, lane_index, pos, vtype, color, speed=0.0) -> None:
        sumo = self._sumo
        sumo.route.add(f"r_{vid}", edges)
        sumo.vehicle.add(
            vid, f"r_{vid}", typeID=vtype, depart="now", departLane=str(lane_index),
            departPos=f"{pos:.2f}", departSpeed="max" if speed is None else f"{speed:.2f}",
        )  # fmt: skip
        sumo.vehicle.setColor(vid, (*color, 255))
        sumo.vehicle.subscribe(vid, _VEHICLE_VARS)
        self._changed()
        self._vehicles.append(vid)
        self._vtype[vid] = vtype
        self._vcolor[vid] = color
        self._route_len[vid] = len(edges)

    def add_scripted_vehicle(self, vid, edges, lane_index, pos, vtype="car", speed=0.0) -> None:
        self._add_vehicle(vid, edges, lane_index, pos, vtype, (120, 120, 120), speed)
        self._scripted.add(vid)

    def add_scripted_person(self, pid: str, edge: str, pos_m: float, to_pos_m: float) -> None:
        """One extra person walking along ``edge`` from ``pos_m`` to ``to_pos_m`` (tests)."""
        self._sumo.person.add(pid, edge, pos_m, depart=-3, typeID="pedestrian")
        self._sumo.person.appendWalkingStage(pid, [edge], to_pos_m)
        self._sumo.person.subscribe(pid, _PERSON_VARS)
        self._changed()
        self._persons.append(pid)

    # ------------------------------------------------------------------ subscription results
    def _changed(self) -> None:
        """The subscribed set changed (an object added, removed, (re)subscribed): fetch again."""
        self._epoch += 1

    def _step_key(self) -> tuple:
        """What the kept results belong to: the simulation time (SUMO may be stepped directly, through
        ``World.sumo``), the step and the subscribed set."""
        return (self._sumo.simulation.getTime(), self._steps, self._epoch)

    def _vehicle_results(self) -> dict:
        """libsumo's vehicle subscription results of this step (fetched once per step)."""
        key = self._step_key()
        if self._vres_key != key:
            self._vres, self._vres_key = self._sumo.vehicle.getAllSubscriptionResults(), key
        return self._vres

    def _person_results(self) -> dict:
        """libsumo's person subscription results of this step (fetched once per step)."""
        key = self._step_key()
        if self._pres_key != key:
            self._pres, self._pres_key = self._sumo.person.getAllSubscriptionResults(), key
        return self._pres

    def _vehicle_table(self) -> tuple[list[str], list[dict], np.ndarray]:
        """This step's (ids of our vehicles SUMO reports, their results, positions (N, 2))."""
        key = self._step_key()
        if self._vtab_key != key:
            results = self._vehicle_results()
            ids = [v for v in self._vehicles if v in results]
            rs = [results[v] for v in ids]
            self._vtab, self._vtab_key = (ids, rs, _positions(rs)), key
        return self._vtab

    def _person_table(self) -> tuple[list[str], list[dict], np.ndarray]:
        """This step's (ids of our persons SUMO reports, their results, positions (N, 2))."""
        key = self._step_key()
        if self._ptab_key != key:
            results = self._person_results()
            ids = [p for p in self._persons if p in results]
            rs = [results[p] for p in ids]
            pos = _positions(rs)
            areas = self._walking_areas
            on = [(i, areas[lane]) for i, lane in enumerate(map(_GET_LANE_ID, rs)) if lane in areas] if areas else ()
            if on:  # the ones off their walking area, to its nearest point (``PED_WALKINGAREA_INSET_M``)
                idx = np.fromiter((i for i, _a in on), np.int64, len(on))
                polys = np.fromiter((a for _i, a in on), object, len(on))
                off = ~shapely.contains_xy(polys, pos[idx, 0], pos[idx, 1])
                if off.any():
                    idx, edges = idx[off], shapely.get_exterior_ring(polys[off])
                    along = shapely.line_locate_point(edges, shapely.points(pos[idx]))
                    pos[idx] = shapely.get_coordinates(shapely.line_interpolate_point(edges, along))
            self._ptab, self._ptab_key = (ids, rs, pos), key
        return self._ptab

    def _append_walk(self, pid: str, from_edge: str | None) -> None:
        sumo = self._sumo
        if from_edge is None:
            stages = sumo.person.getStage(pid, sumo.person.getRemainingStages(pid) - 1)
            from_edge = stages.edges[-1]
        for _ in range(20):
            to_edge = self._walk_edges[int(self._rng.integers(len(self._walk_edges)))]
            if to_edge == from_edge:
                continue
            stages = sumo.simulation.findIntermodalRoute(from_edge, to_edge, modes="", pType="pedestrian")
            if stages and all(len(s.edges) > 0 for s in stages):
                length = self._map.lane(f"{to_edge}_0").length_m
                arrival = float(self._rng.uniform(0.5, max(length - 0.5, 0.6)))
                sumo.person.appendWalkingStage(pid, list(stages[0].edges), arrival)
                return

    # ------------------------------------------------------------------ each step
    def after_step(self) -> None:
        self._steps += 1
        sumo = self._sumo
        self._ped_prev = self._ped_now
        ids, _rs, pos = self._person_table()
        self._ped_now = _Positions(ids, pos)
        collisions = sumo.simulation.getCollisions()
        ours = None
        if collisions:
            ours = set(self._vehicles) - self._scripted
            for c in collisions:
                if c.collider in ours and c.victim in ours:
                    self._replace(c.collider, f"collided with {c.victim}")
                    ours.discard(c.collider)
        if self._steps % RECHECK_STEPS:
            return
        if ours is None:
            ours = set(self._vehicles) - self._scripted
        results = self._vehicle_results()
        for vid in [v for v in self._vehicles if v in ours and v in results]:
            if results[vid][_SPEED] >= 0.1:
                continue
            waited = sumo.vehicle.getWaitingTime(vid)
            if waited > STUCK_IN_JUNCTION_AFTER_S:
                in_junction = sumo.vehicle.getLaneID(vid).startswith(":")
                far = self._far_from_ego(results[vid][_POSITION], STUCK_MIN_EGO_DISTANCE_M)
                if in_junction or (far and waited > STUCK_AFTER_S):
                    self._replace(vid, "stuck")
        for vid in self._vehicles:
            r = results.get(vid)
            if r is None or vid in self._scripted:
                continue
            if r[_ROUTE_INDEX] >= self._route_len[vid] - 2:
                ahead = list(sumo.vehicle.getRoute(vid))[int(r[_ROUTE_INDEX]) :]
                walk = self._random_walk(ahead[-1], self._vtype[vid], RANDOM_WALK_EDGES)
                try:
                    if walk:
                        sumo.vehicle.setRoute(vid, ahead + walk)
                    else:  # a dead end: a random destination instead
                        target = self._drive_edges[int(self._rng.integers(len(self._drive_edges)))]
                        sumo.vehicle.changeTarget(vid, target)
                except sumo.TraCIException:
                    continue  # unreachable from here, or inside a junction: retry at the next check
                self._route_len[vid] = len(sumo.vehicle.getRoute(vid))
                sumo.vehicle.subscribe(vid, _VEHICLE_VARS)
                self._changed()
        persons = self._person_results()
        for pid in self._persons:
            r = persons.get(pid)
            remaining = r[_STAGES_REMAINING] if r is not None else sumo.person.getRemainingStages(pid)
            if remaining < 2:
                self._append_walk(pid, None)

    def _far_from_ego(self, xy, distance_m: float) -> bool:
        return self._ego_xy is None or float(np.hypot(xy[0] - self._ego_xy[0], xy[1] - self._ego_xy[1])) > distance_m

    def _replace(self, vid: str, why: str) -> None:
        """Remove background vehicle ``vid`` and spawn a new one far from the ego (gridlock breaking)."""
        sumo = self._sumo
        sumo.vehicle.unsubscribe(vid)
        sumo.vehicle.remove(vid)
        self._changed()
        self._vehicles.remove(vid)
        self._held_vehicles.discard(vid)
        self._hold_until.pop(vid, None)
        for table in (self._vtype, self._vcolor, self._route_len):
            table.pop(vid, None)
        self.removed.append((vid, why))
        taken: dict[str, list[float]] = {}
        present = set(sumo.vehicle.getIDList())
        for v in self._vehicles:
            if v in present:
                taken.setdefault(sumo.vehicle.getLaneID(v), []).append(sumo.vehicle.getLanePosition(v))
        away = None if self._ego_xy is None else (*self._ego_xy, RESPAWN_MIN_EGO_DISTANCE_M)
        for _ in range(200):
            if self._try_spawn_vehicle(taken, away):
                return

    def clear_lanes(self, lanes: dict[str, float], why: str) -> list[str]:
        """Replace the background vehicles on each lane at or past its position (a scenario's way to
        the junction: a queue there would hold its vehicle up); returns their ids."""
        sumo = self._sumo
        gone = []
        for vid in [v for v in self._vehicles if v not in self._scripted]:
            try:
                lane = sumo.vehicle.getLaneID(vid)
            except sumo.TraCIException:
                continue
            if lane in lanes and float(sumo.vehicle.getLanePosition(vid)) >= lanes[lane]:
                self._replace(vid, why)
                gone.append(vid)
        return gone

    def yield_to_ego(self, x_m: float, y_m: float, heading_rad: float, length_m: float, width_m: float,
                     time_s: float, speed_mps: float = 0.0, in_junction: bool = False) -> None:  # fmt: skip
        """Hold the persons about to walk into the ego's footprint (centre, heading); release the
        others; walk the ones a standing ego has held too long around it (see ``PED_YIELD_LOOK_S``)."""
        sumo = self._sumo
        self._ego_xy = (float(x_m), float(y_m))
        pids, rs, pos = self._person_table()
        u = np.array([np.cos(heading_rad), np.sin(heading_rad)])
        n = np.array([-u[1], u[0]])
        half_l, half_w = length_m / 2.0 + PED_YIELD_MARGIN_M, width_m / 2.0 + PED_YIELD_MARGIN_M
        times = _PED_TIMES
        standing = speed_mps < PED_EGO_STANDING_MPS
        slow_in_junction = in_junction and speed_mps < VEH_YIELD_EGO_MPS
        self._hold_vehicles(x_m, y_m, u, n, length_m, width_m, speed_mps if slow_in_junction else None, time_s)
        # only the persons near the ego can be held; the others are released (and forgotten) if held
        rel_all = pos - (x_m, y_m)
        near = np.hypot(rel_all[:, 0], rel_all[:, 1]) < length_m + 3.0
        todo = set(np.nonzero(near)[0].tolist())
        if self._held or self._standing_ahead:
            row = {p: i for i, p in enumerate(pids)}
            todo.update(row[p] for p in self._held.keys() | self._standing_ahead.keys() if p in row)
        for i in sorted(todo):
            pid = pids[i]
            if not near[i]:
                self._standing_ahead.pop(pid, None)
                if pid in self._held:
                    speed, _since = self._held.pop(pid)
                    sumo.person.setSpeed(pid, speed)
                continue
            r = rs[i]
            rel = rel_all[i].copy()
            if r[_SPEED] > 0.2:
                self._walk_speed[pid] = float(r[_SPEED])
            h = np.radians(90.0 - r[_ANGLE])
            step = self._walk_speed.get(pid, PED_DEFAULT_SPEED_MPS) * np.array([np.cos(h), np.sin(h)])
            pts = rel + times[:, None] * step  # (6, 2) relative to the ego centre
            inside = (np.abs(pts @ u) < half_l) & (np.abs(pts @ n) < half_w)
            inside_now = abs(float(rel @ u)) < half_l and abs(float(rel @ n)) < half_w
            since = self._held.get(pid, (0.0, time_s))[1]
            onto = self._onto_crossing_under(pid, r.get(_LANE_ID, ""), x_m, y_m, u, n, half_l, half_w)
            hold = (bool(inside.any()) or onto) and not inside_now
            replace = False
            if hold and time_s - since >= PED_YIELD_MAX_S:
                replace, hold = standing, False
            fwd, side = float(rel @ u), abs(float(rel @ n))
            ahead = -half_l < fwd < half_l + PED_AHEAD_M and side < half_w + PED_AHEAD_SIDE_M
            if standing and ahead and not hold and self._moving_at(pid, pos[i], r[_SPEED]) < 0.1:
                first = self._standing_ahead.setdefault(pid, time_s)
                replace = replace or time_s - first >= PED_YIELD_MAX_S
            else:
                self._standing_ahead.pop(pid, None)
            if replace:
                self._held.pop(pid, None)
                self._standing_ahead.pop(pid, None)
                self._replace_person(pid)
                continue
            if hold and pid not in self._held:
                self._held[pid] = (float(sumo.person.getMaxSpeed(pid)), time_s)
                sumo.person.setSpeed(pid, 0.0)
            elif not hold and pid in self._held:
                speed, _since = self._held.pop(pid)
                sumo.person.setSpeed(pid, speed)

    def _onto_crossing_under(self, pid: str, lane_id: str, x_m: float, y_m: float, u: np.ndarray, n: np.ndarray,
                             half_l: float, half_w: float) -> bool:  # fmt: skip
        """Is a person on a walking area about to step onto a crossing that runs under the ego's
        footprint (plus margin)? SUMO puts a person leaving a walking area at the crossing's own
        position in one step: one standing on the corner 5.8 m away appeared inside the standing ego
        as its crossing began (town02 busy route 22 seed 12, route 5 seed 10)."""
        if not (lane_id.startswith(":") and "_w" in lane_id):
            return False
        nxt = self._sumo.person.getNextEdge(pid)
        if not (nxt.startswith(":") and "_c" in nxt):
            return False
        shape = self._lane_shape(f"{nxt}_0")
        ends = zip(shape[:-1], shape[1:], strict=True)
        pieces = [np.linspace(a, b, max(2, int(np.hypot(*(b - a))) + 2)) for a, b in ends]
        rel = np.concatenate(pieces) - (x_m, y_m)  # every metre along the crossing
        margin = PED_CROSSING_MARGIN_M
        return bool(np.any((np.abs(rel @ u) < half_l + margin) & (np.abs(rel @ n) < half_w + margin)))

    def _moving_at(self, pid: str, xy: np.ndarray, reported_mps: float) -> float:
        """A person's speed: what SUMO reports, or less where it moved less since the last step (SUMO
        reports a jammed walker's walking speed: town02 busy route 17 seed 5, a person standing 2.4 m
        ahead of the standing ego was never replaced, and the ego waited 168 s)."""
        was = self._ped_prev.get(pid)
        if was is None:
            return float(reported_mps)
        return min(float(reported_mps), math.hypot(xy[0] - was[0], xy[1] - was[1]) / self._dt)

    def _hold_vehicles(self, x_m: float, y_m: float, u: np.ndarray, n: np.ndarray, length_m: float,
                       width_m: float, ego_speed_mps: float | None, time_s: float) -> None:  # fmt: skip
        """Stop the background vehicles about to drive into the slow ego in a junction
        (``ego_speed_mps``; None = the rule is off); release the others ``VEH_HOLD_MIN_S`` after
        they last were about to. A held one stays held while its front is in the margin around the
        ego (released there, town02 busy route 0 seed 0: it drove on into the waiting ego)."""
        sumo = self._sumo
        half_l, half_w = length_m / 2.0 + VEH_YIELD_MARGIN_M, width_m / 2.0 + VEH_YIELD_MARGIN_M
        times = _VEH_TIMES
        hold_now: set[str] = set()
        if ego_speed_mps is not None:
            vids, rs, pos = self._vehicle_table()
            ego_path = times[:, None] * max(float(ego_speed_mps), 0.0) * u  # (11, 2) the ego's centre ahead
            fronts = pos - (x_m, y_m)  # SUMO's position: the front bumper
            dist = np.hypot(fronts[:, 0], fronts[:, 1])
            near = dist <= 30.0 + _LONGEST_M
            if near.any():
                # only one whose front, moving along any path relative to the ego over the
                # look-ahead, can come within the box's half diagonal (plus a body length) of the
                # ego's centre
                k = np.nonzero(near)[0]
                sp = np.maximum(np.fromiter([rs[i][_SPEED] for i in k], float, len(k)), VEH_YIELD_MIN_MPS)
                travel = (sp + max(float(ego_speed_mps), 0.0)) * times[-1]
                near[k] = _within_reach(dist[k], travel + math.hypot(half_l, half_w) + _LONGEST_M + 0.05)
            for i in np.nonzero(near)[0]:
                vid = vids[i]
                if vid in self._scripted:
                    continue
                r = rs[i]
                front = fronts[i].copy()
                h = np.radians(90.0 - r[_ANGLE])
                d = np.array([np.cos(h), np.sin(h)])
                centre = front - d * (TYPE_SIZE[self._vtype.get(vid, "car")][0] / 2.0)
                if float(centre @ u) > half_l and abs(float(centre @ n)) < half_w + 1.0 and float(d @ u) > 0.5:
                    continue  # ahead of the ego going its way: the ego follows it
                travel = times * max(float(r[_SPEED]), VEH_YIELD_MIN_MPS)
                fronts_ahead, dirs = self._along_lanes(vid, pos[i], d, travel)
                length, width = TYPE_SIZE[self._vtype.get(vid, "car")][:2]
                centres = fronts_ahead - dirs * (length / 2.0) - (x_m, y_m) - ego_path
                inside = _rects_overlap_box(centres @ u, centres @ n, dirs @ u, dirs @ n, length, width, half_l, half_w)
                if (inside[1:].any() and not inside[0]) or (vid in self._held_vehicles and inside.any()):
                    self._hold_until[vid] = time_s + VEH_HOLD_MIN_S
        for vid, until in list(self._hold_until.items()):
            if ego_speed_mps is not None and time_s <= until + 1e-9 and vid in self._vehicles:
                hold_now.add(vid)
            else:
                del self._hold_until[vid]
        for vid in hold_now - self._held_vehicles:
            sumo.vehicle.setSpeed(vid, 0.0)
        for vid in self._held_vehicles - hold_now:
            if vid in self._vehicles:
                try:
                    sumo.vehicle.setSpeed(vid, -1.0)
                except sumo.TraCIException:
                    pass  # arrived (left the network) this step
        self._held_vehicles = hold_now
        self._unblock_merges(hold_now, ego_speed_mps)

    def _unblock_merges(self, held: set[str], ego_speed_mps: float | None) -> None:
        """Let the vehicles that stand in a junction near the standing ego ignore it there
        (``VEH_MERGE_WAIT_S``); end that for the ones that left their junction."""
        sumo = self._sumo
        for vid in list(self._ignoring_ego):
            if vid not in self._vehicles or not sumo.vehicle.getLaneID(vid).startswith(":"):
                if vid in self._vehicles:
                    sumo.vehicle.setParameter(vid, "junctionModel.ignoreIDs", "")
                self._ignoring_ego.discard(vid)
        if ego_speed_mps is None or ego_speed_mps >= 0.1 or self._ego_xy is None:
            return
        ego_lane = sumo.vehicle.getLaneID(EGO_ID)
        results = self._vehicle_results()
        for vid in self._vehicles:
            r = results.get(vid)
            if r is None or vid in held or vid in self._ignoring_ego or vid in self._scripted or r[_SPEED] >= 0.1:
                continue
            if self._far_from_ego(r[_POSITION], VEH_MERGE_NEAR_M):
                continue
            lane = sumo.vehicle.getLaneID(vid)
            if not lane.startswith(":") or lane == ego_lane or sumo.vehicle.getWaitingTime(vid) < VEH_MERGE_WAIT_S:
                continue
            sumo.vehicle.setParameter(vid, "junctionModel.ignoreIDs", EGO_ID)
            self._ignoring_ego.add(vid)
            self.merges_unblocked += 1

    def _along_lanes(self, vid: str, front_xy: np.ndarray, direction: np.ndarray,
                     travel_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
        """(T, 2) where the front of ``vid`` will be after ``travel_m`` metres along its lanes, and
        (T, 2) its heading there (unit vectors, the lane's direction): the
        rest of its lane (and of the junction, if it is inside one), then each next link's internal
        lanes and the lane after them (SUMO's ``getNextLinks``); straight on along ``direction``
        past their end, or where SUMO gives no lane."""
        sumo = self._sumo
        lane_id = sumo.vehicle.getLaneID(vid)
        direction = np.asarray(direction, float)
        pts = [np.asarray(front_xy, float)[None, :]]
        if lane_id:
            rest = _polyline_from(self._lane_shape(lane_id), float(sumo.vehicle.getLanePosition(vid)))
            pts.append(rest[1:])
            need = float(travel_m[-1]) - _polyline_length(rest)
            # inside a junction getNextLinks starts at the junction after: first the lanes out of this one
            chain = self._internal_successors(lane_id) if lane_id.startswith(":") else []
            for link in sumo.vehicle.getNextLinks(vid) if need > 0 else ():
                if need <= 0:
                    break
                chain += self._via_chain(link[4], link[0]) + [link[0]]
                for lane in chain:
                    shape = self._lane_shape(lane)
                    pts.append(shape)
                    need -= _polyline_length(shape)
                chain = []
            for lane in chain:  # no links after (the end of its route): the junction's lanes only
                pts.append(self._lane_shape(lane))
        path = np.concatenate(pts)
        path = path[np.r_[True, np.hypot(*np.diff(path, axis=0).T) > 1e-6]]
        if len(path) < 2:
            return path[0] + travel_m[:, None] * direction, np.broadcast_to(direction, (len(travel_m), 2))
        seg = np.diff(path, axis=0)
        seg_len = np.hypot(*seg.T)
        cum = np.r_[0.0, np.cumsum(seg_len)]
        tangents = seg / seg_len[:, None]
        k = np.clip(np.searchsorted(cum, travel_m, side="right") - 1, 0, len(seg) - 1)
        out = path[k] + (np.minimum(travel_m, cum[-1]) - cum[k])[:, None] * tangents[k]
        beyond = travel_m > cum[-1]
        out[beyond] = path[-1] + (travel_m[beyond] - cum[-1])[:, None] * tangents[-1]
        dirs = tangents[k]
        dirs[travel_m <= 0.0] = direction  # now: as SUMO reports it
        return out, dirs

    def _lane_links(self, lane_id: str) -> tuple[tuple[str, str], ...]:
        """(to lane, via lane) of each connection out of a lane (the network is static: cached)."""
        links = self._links_cache.get(lane_id)
        if links is None:
            links = tuple((str(row[0]), str(row[4])) for row in self._sumo.lane.getLinks(lane_id))
            self._links_cache[lane_id] = links
        return links

    def _via_chain(self, via: str, to_lane: str) -> list[str]:
        """The internal lanes from ``via`` on to ``to_lane`` (a turn that waits at an internal
        junction runs over two)."""
        chain = []
        while via and via.startswith(":") and via != to_lane and len(chain) < 4:
            chain.append(via)
            links = self._lane_links(via)
            via = links[0][0] if links else ""
        return chain

    def _internal_successors(self, lane_id: str) -> list[str]:
        """The internal lanes after ``lane_id`` (internal) and the normal lane the junction leads to."""
        out = []
        links = self._lane_links(lane_id)
        while links and len(out) < 4:
            nxt = links[0][0]
            out.append(nxt)
            if not nxt.startswith(":"):
                break
            links = self._lane_links(nxt)
        return out

    def _lane_shape(self, lane_id: str) -> np.ndarray:
        try:
            return self._map.lane(lane_id).shape
        except SumodriveError:  # not in the map's tables (a lane kind it leaves out): ask SUMO
            return np.asarray(self._sumo.lane.getShape(lane_id), float)[:, :2]

    def _replace_person(self, pid: str) -> None:
        """Remove a person and start a new one walking somewhere away from the ego (same count)."""
        sumo = self._sumo
        sumo.person.remove(pid)
        self._changed()
        self._persons.remove(pid)
        self._walk_speed.pop(pid, None)
        self.persons_replaced += 1
        for _ in range(200):
            lane = self._walk[int(self._rng.integers(len(self._walk)))]
            pos = float(self._rng.uniform(1.0, lane.length_m - 1.0))
            xy = sumo.simulation.convert2D(lane.edge, pos, 0)
            if self._far_from_ego(xy, PED_RESPAWN_MIN_EGO_M):
                break
        new_id = f"p{self._next_person:03d}"
        self._next_person += 1
        sumo.person.add(new_id, lane.edge, pos, depart=-3, typeID="pedestrian")
        self._append_walk(new_id, lane.edge)
        self._append_walk(new_id, None)
        sumo.person.subscribe(new_id, _PERSON_VARS)
        self._changed()
        self._persons.append(new_id)

    # ------------------------------------------------------------------ arrays
    def vehicle_arrays(self):
        ids, rs, pos = self._vehicle_table()
        n = len(ids)
        if self._vstatic is None or self._vstatic[0] != ids:
            # what only changes with the set of vehicles: kept between steps (read-only, shared by snapshots)
            types = [self._vtype[v] for v in ids]
            size = np.array([TYPE_SIZE[t] for t in types], dtype=float).reshape(-1, 3)
            color = np.array([self._vcolor[v] for v in ids], dtype=np.uint8).reshape(-1, 3)
            types_arr = np.asarray(types, dtype=object)
            ids_arr = np.asarray(ids, dtype=object)
            for a in (size, color, types_arr, ids_arr):
                a.setflags(write=False)
            self._vstatic = (list(ids), types_arr, size, color, ids_arr)
        _ids, types_arr, size, color, ids_arr = self._vstatic
        heading = np.radians(90.0 - np.fromiter(map(_GET_ANGLE, rs), float, n))
        speed = np.fromiter(map(_GET_SPEED, rs), float, n)
        length = size[:, 0]
        xyz = np.zeros((n, 3))
        xyz[:, 0] = pos[:, 0] - np.cos(heading) * length / 2.0  # SUMO's position is the front bumper
        xyz[:, 1] = pos[:, 1] - np.sin(heading) * length / 2.0
        heading = (heading + np.pi) % (2 * np.pi) - np.pi
        return ids_arr, types_arr, xyz, heading, size, speed, color

    def pedestrian_arrays(self):
        ids, rs, pos = self._person_table()
        n = len(ids)
        xyz = np.zeros((n, 3))
        xyz[:, :2] = pos
        raised = self._raised_lanes
        xyz[np.fromiter([r[_LANE_ID] in raised for r in rs], bool, n), 2] = CURB_HEIGHT_M
        heading = np.radians(90.0 - np.fromiter(map(_GET_ANGLE, rs), float, n))
        speed = np.fromiter(map(_GET_SPEED, rs), float, n)
        # the speed it moves at: SUMO reports a jammed walker's walking speed
        prev_of = self._ped_prev
        if isinstance(prev_of, _Positions) and prev_of.ids == ids:  # the same persons as a step ago
            was = prev_of.pos
            moved = np.hypot(pos[:, 0] - was[:, 0], pos[:, 1] - was[:, 1])
            np.minimum(speed, moved / self._dt, out=speed)
            prev = seen = ()
        else:
            prev = [prev_of.get(p) for p in ids]
            seen = [i for i, q in enumerate(prev) if q is not None]
        if seen:
            was = np.fromiter(chain.from_iterable([prev[i] for i in seen]), float, 2 * len(seen)).reshape(-1, 2)
            moved = np.hypot(pos[seen, 0] - was[:, 0], pos[seen, 1] - was[:, 1])
            speed[seen] = np.minimum(speed[seen], moved / self._dt)
        heading = (heading + np.pi) % (2 * np.pi) - np.pi
        if self._psize is None or len(self._psize) != n:
            self._psize = np.tile(np.asarray(PEDESTRIAN_SIZE), (n, 1))
            self._psize.setflags(write=False)
        return (np.asarray(ids, dtype=object), xyz, heading, speed, self._psize)

    def pedestrian_lanes(self) -> dict[str, str]:
        results = self._person_results()
        return {p: results[p][_LANE_ID] for p in self._persons if p in results}


class _Positions:
    """Where our persons were after a step: ``ids`` and their positions (N, 2); ``get`` as a dict
    {person id: (x, y)} would."""

    __slots__ = ("ids", "pos", "_row")

    def __init__(self, ids: list[str], pos: np.ndarray):
        self.ids, self.pos, self._row = ids, pos, None

    def get(self, pid: str, default=None):
        if self._row is None:
            self._row = {p: i for i, p in enumerate(self.ids)}
        i = self._row.get(pid)
        return default if i is None else (self.pos[i, 0], self.pos[i, 1])


def _rects_overlap_box(cx, cy, ex, ey, length_m: float, width_m: float, half_l: float, half_w: float) -> np.ndarray:
    """(T,) does a rectangle (centre (cx, cy), unit heading (ex, ey), length x width), given per
    look-ahead instant in the frame of the box [-half_l, half_l] x [-half_w, half_w], overlap the
    box? (separating axes: the box's two and the rectangle's two.)"""
    hl, hw = length_m / 2.0, width_m / 2.0
    ax, ay = np.abs(ex), np.abs(ey)
    return (
        (np.abs(cx) <= half_l + hl * ax + hw * ay)
        & (np.abs(cy) <= half_w + hl * ay + hw * ax)
        & (np.abs(cx * ex + cy * ey) <= hl + half_l * ax + half_w * ay)
        & (np.abs(cy * ex - cx * ey) <= hw + half_l * ay + half_w * ax)
    )


def _within_reach(dist_m: np.ndarray, reach_m: np.ndarray) -> np.ndarray:
    """The pre-filter of the vehicle hold: only those this close can be tested in full."""
    return dist_m < reach_m


def _polyline_length(pts: np.ndarray) -> float:
    return float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0


def _polyline_from(pts: np.ndarray, s_m: float) -> np.ndarray:
    """The part of the polyline ``pts`` from arc length ``s_m`` on (its first point interpolated)."""
    cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(pts, axis=0).T))]
    s_m = min(max(s_m, 0.0), float(cum[-1]))
    k = int(np.searchsorted(cum, s_m, side="right"))
    if k >= len(pts):
        return pts[-1:]
    t = (s_m - cum[k - 1]) / max(cum[k] - cum[k - 1], 1e-9)
    start = pts[k - 1] + t * (pts[k] - pts[k - 1])
    return np.concatenate([start[None, :], pts[k:]])


def _inset(shape: np.ndarray) -> shapely.Polygon:
    """A walking area's polygon inset by ``PED_WALKINGAREA_INSET_M`` (the polygon itself where the
    inset leaves nothing or several pieces)."""
    poly = shapely.Polygon(shape).buffer(0)
    inner = poly.buffer(-PED_WALKINGAREA_INSET_M)
    if not (isinstance(inner, shapely.Polygon) and not inner.is_empty):
        inner = poly if isinstance(poly, shapely.Polygon) else max(poly.geoms, key=lambda g: g.area)
    shapely.prepare(inner)  # many point tests per step
    return inner


def _positions(rs: list[dict]) -> np.ndarray:
    """(N, 2) the subscribed positions in the results ``rs``."""
    return np.fromiter(chain.from_iterable(map(_GET_POSITION, rs)), float, 2 * len(rs)).reshape(-1, 2)


# libsumo variable ids (constants of the TraCI protocol)
_POSITION, _ANGLE, _SPEED, _ROUTE_INDEX, _LANE_ID, _STAGES_REMAINING = 0x42, 0x43, 0x40, 0x69, 0x51, 0xC2
_VEHICLE_VARS = (_POSITION, _ANGLE, _SPEED, _ROUTE_INDEX)
# the remaining stages come with the results (their cost is per object, not per variable): the walks
# are topped up without one call per person
_PERSON_VARS = (_POSITION, _ANGLE, _SPEED, _LANE_ID, _STAGES_REMAINING)
LANE_KINDS = (LANE_DRIVE, LANE_SIDEWALK)
_GET_POSITION, _GET_ANGLE, _GET_SPEED = itemgetter(_POSITION), itemgetter(_ANGLE), itemgetter(_SPEED)
_GET_LANE_ID = itemgetter(_LANE_ID)
