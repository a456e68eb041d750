"""Static map information of a town, read from its network file into plain arrays.

``load_map(town)`` gives a ``MapInfo``: lanes (centrelines, widths, speed limits, kinds), lane
markings, junction polygons, sidewalks and crossings, stop lines, stop-sign zones, and the scenery.
``plan_route`` turns a start and goal on drivable lanes into a ``Route`` densified to 1 m, with the
CIL++ high-level command of every waypoint. Reading the network uses sumolib (a pure-Python
parser); nothing here needs a running simulation.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import (
    CMD_CHANGE_LEFT,
    CMD_CHANGE_RIGHT,
    CMD_FOLLOW,
    CMD_LEFT,
    CMD_RIGHT,
    CMD_STRAIGHT,
)
from sumodrive.harness.maps.towns import layout, net_file, scenery_file

COMMAND_LEAD_M = 6.0  # [m] a turn command is announced this far before the junction
LANE_CHANGE_LENGTH_M = 18.0  # [m] length of one lane change along the road
STOP_ZONE_LENGTH_M = 8.0  # [m] a stop sign's zone: this much lane before the stop line

LANE_DRIVE, LANE_SIDEWALK, LANE_CROSSING, LANE_WALKINGAREA = "drive", "sidewalk", "crossing", "walkingarea"


@dataclass(frozen=True)
class Lane:
    """One lane. ``shape`` (n, 2) metres along the driving direction."""

    id: str
    edge: str
    index: int
    kind: str  # drive | sidewalk | crossing | walkingarea
    internal: bool  # inside a junction
    shape: np.ndarray
    width_m: float
    speed_mps: float
    length_m: float


@dataclass(frozen=True)
class Marking:
    """A painted line. ``kind``: dashed_white (between same-direction lanes), solid_yellow (centre
    line between opposite directions), solid_white (road edge next to a curb), stop_line.
    ``polyline`` (n, 2) metres, ``width_m`` the paint width."""

    kind: str
    polyline: np.ndarray
    width_m: float


@dataclass(frozen=True)
class Junction:
    id: str
    type: str  # traffic_light | allway_stop | priority | ...
    center: np.ndarray  # (2,)
    polygon: np.ndarray  # (n, 2)
    n_roads: int  # number of distinct streets meeting here


@dataclass(frozen=True)
class StopLine:
    """Where a drivable lane enters a controlled junction: ``segment`` (2, 2) across the lane
    (from its right to its left edge), ``heading_rad`` the lane direction there."""

    lane: str
    junction: str
    kind: str  # traffic_light | stop_sign
    segment: np.ndarray
    heading_rad: float


@dataclass(frozen=True)
class StopZone:
    """A stop sign's zone: the last ``STOP_ZONE_LENGTH_M`` of ``lane`` before the stop line;
    ``polygon`` (4, 2)."""

    lane: str
    junction: str
    polygon: np.ndarray


@dataclass(frozen=True)
class Scenery:
    """Static objects next to the road (from ``scenery.json``).

    buildings: tuple of (footprint (n, 2) CCW, height_m, facade style int);
    trees (T, 5): x, y, height, crown radius, trunk radius; poles (P, 4): x, y, height, radius;
    signs (S, 3): x, y, heading (stop signs); light_poles: tuple of dicts (x, y, heading_rad, tls,
    edge, lanes, arm_m)."""

    buildings: tuple
    trees: np.ndarray
    poles: np.ndarray
    signs: np.ndarray
    light_poles: tuple
    bounds: tuple[float, float, float, float]


@dataclass(frozen=True)
class MapInfo:
    town: str
    multi_lane: bool
    lanes: tuple[Lane, ...]
    markings: tuple[Marking, ...]
    junctions: tuple[Junction, ...]
    stop_lines: tuple[StopLine, ...]
    stop_zones: tuple[StopZone, ...]
    scenery: Scenery
    bounds: tuple[float, float, float, float]
    # flat centreline segments of every drivable lane, for nearest-lane queries
    seg_a: np.ndarray  # (S, 2)
    seg_b: np.ndarray  # (S, 2)
    seg_lane: np.ndarray  # (S,) index into ``lanes``
    seg_width_m: np.ndarray  # (S,)
    seg_internal: np.ndarray  # (S,) bool

    def lane(self, lane_id: str) -> Lane:
        try:
            return self._lane_by_id()[lane_id]
        except KeyError:
            raise SumodriveError(f"unknown lane {lane_id!r} in {self.town}") from None

    def _lane_by_id(self) -> dict[str, Lane]:
        cache = self.__dict__.get("_lane_cache")
        if cache is None:
            cache = {ln.id: ln for ln in self.lanes}
            object.__setattr__(self, "_lane_cache", cache)
        return cache

    def drivable_lanes(self, internal: bool = False) -> list[Lane]:
        return [ln for ln in self.lanes if ln.kind == LANE_DRIVE and (internal or not ln.internal)]

    def speed_limit_mps(self, lane_id: str) -> float:
        return self.lane(lane_id).speed_mps

    def nearest_lane(self, xy) -> tuple[Lane, float]:
        """The drivable lane whose centreline is nearest to ``xy``, and that distance in metres."""
        d = point_segment_distance(np.asarray(xy, float), self.seg_a, self.seg_b)
        i = int(np.argmin(d))
        return self.lanes[int(self.seg_lane[i])], float(d[i])


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from point ``p`` (2,) to each segment a[i]-b[i] ((S, 2) each)."""
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0.0, 1.0)
    proj = a + ab * t[:, None]
    return np.hypot(p[0] - proj[:, 0], p[1] - proj[:, 1])


@lru_cache(maxsize=8)
def read_net(town: str):
    import sumolib

    path = net_file(town)
    if not path.exists():
        raise SumodriveError(f"network of {town} missing at {path}; rebuild it with: sumodrive towns build {town}")
    return sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)


@lru_cache(maxsize=8)
def light_link_table(town: str) -> dict[tuple[str, str], tuple[str, int]]:
    """(incoming lane, first internal lane) -> (traffic light id, link index) of a town."""
    table = {}
    for edge in read_net(town).getEdges(withInternal=False):
        for lane in edge.getLanes():
            for conn in lane.getOutgoing():
                if conn.getTLSID():
                    table[(lane.getID(), conn.getViaLaneID())] = (conn.getTLSID(), int(conn.getTLLinkIndex()))
    return table


def _lane_kind(lane, edge) -> str:
    fn = edge.getFunction()
    if fn == "crossing":
        return LANE_CROSSING
    if fn == "walkingarea":
        return LANE_WALKINGAREA
    if lane.allows("passenger"):
        return LANE_DRIVE
    return LANE_SIDEWALK


def _offset_polyline(shape: np.ndarray, offset_m: float) -> np.ndarray:
    """The polyline moved ``offset_m`` to its left (negative: right), per-vertex averaged normals."""
    d = np.diff(shape, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], axis=1)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
    vn = np.zeros_like(shape)
    vn[:-1] += n
    vn[1:] += n
    vn /= np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-9)
    return shape + vn * offset_m


@lru_cache(maxsize=8)
def load_map(town: str) -> MapInfo:
    """Read a town's network and scenery (cached per process)."""
    lay = layout(town)
    net = read_net(town)
    lanes: list[Lane] = []
    for edge in sorted(net.getEdges(withInternal=True), key=lambda e: e.getID()):
        for ln in edge.getLanes():
            shape = np.asarray(ln.getShape(), dtype=float)[:, :2]
            if len(shape) < 2:
                continue
            lanes.append(
                Lane(
                    id=ln.getID(),
                    edge=edge.getID(),
                    index=ln.getIndex(),
                    kind=_lane_kind(ln, edge),
                    internal=edge.getFunction() != "",
                    shape=shape,
                    width_m=float(ln.getWidth()),
                    speed_mps=float(ln.getSpeed()),
                    length_m=float(ln.getLength()),
                )
            )
    markings: list[Marking] = []
    for edge in sorted(net.getEdges(withInternal=False), key=lambda e: e.getID()):
        drive = [ln for ln in edge.getLanes() if ln.allows("passenger")]
        if not drive:
            continue
        for left, right in zip(drive[1:], drive[:-1], strict=False):
            del right
            shape = np.asarray(left.getShape(), float)[:, :2]
            markings.append(Marking("dashed_white", _offset_polyline(shape, -left.getWidth() / 2.0), 0.15))
        leftmost = drive[-1]
        shape = np.asarray(leftmost.getShape(), float)[:, :2]
        a, b = edge.getFromNode().getID(), edge.getToNode().getID()
        opposite = net.hasEdge(f"{b}_{a}")
        if opposite:
            if edge.getID() < f"{b}_{a}":
                markings.append(Marking("solid_yellow", _offset_polyline(shape, leftmost.getWidth() / 2.0), 0.15))
        else:
            markings.append(Marking("solid_white", _offset_polyline(shape, leftmost.getWidth() / 2.0 - 0.2), 0.12))
        rightmost = drive[0]
        shape = np.asarray(rightmost.getShape(), float)[:, :2]
        markings.append(Marking("solid_white", _offset_polyline(shape, -rightmost.getWidth() / 2.0 + 0.2), 0.12))

    junctions, stop_lines, stop_zones = [], [], []
    for node in sorted(net.getNodes(), key=lambda n: n.getID()):
        if node.getID() not in lay.nodes:
            continue
        poly = np.asarray(node.getShape(), float)[:, :2] if len(node.getShape()) >= 3 else np.zeros((0, 2))
        neighbours = {e.getFromNode().getID() for e in node.getIncoming() if not e.isSpecial()}
        neighbours |= {e.getToNode().getID() for e in node.getOutgoing() if not e.isSpecial()}
        junctions.append(
            Junction(node.getID(), node.getType(), np.asarray(node.getCoord()[:2], float), poly, len(neighbours))
        )
        kind = {
            "traffic_light": "traffic_light",
            "allway_stop": "stop_sign",
            "priority_stop": "stop_sign",
        }.get(node.getType())
        if kind is None:
            continue
        for edge in sorted(node.getIncoming(), key=lambda e: e.getID()):
            if edge.isSpecial():
                continue
            for ln in edge.getLanes():
                if not ln.allows("passenger"):
                    continue
                shape = np.asarray(ln.getShape(), float)[:, :2]
                end, prev = shape[-1], shape[-2]
                u = (end - prev) / max(np.linalg.norm(end - prev), 1e-9)
                left = np.array([-u[1], u[0]])
                hw = ln.getWidth() / 2.0
                seg = np.stack([end - left * hw, end + left * hw])
                heading = math.atan2(u[1], u[0])
                stop_lines.append(StopLine(ln.getID(), node.getID(), kind, seg, heading))
                markings.append(Marking("stop_line", seg - u * 0.25, 0.4))
                if kind == "stop_sign":
                    back = end - u * min(STOP_ZONE_LENGTH_M, ln.getLength())
                    zone = np.stack([end - left * hw, end + left * hw, back + left * hw, back - left * hw])
                    stop_zones.append(StopZone(ln.getID(), node.getID(), zone))

    seg_a, seg_b, seg_lane, seg_w, seg_int = [], [], [], [], []
    for i, ln in enumerate(lanes):
        if ln.kind != LANE_DRIVE:
            continue
        seg_a.append(ln.shape[:-1])
        seg_b.append(ln.shape[1:])
        n = len(ln.shape) - 1
        seg_lane.append(np.full(n, i))
        seg_w.append(np.full(n, ln.width_m))
        seg_int.append(np.full(n, ln.internal))
    sc = json.loads(scenery_file(town).read_text())
    scenery = Scenery(
        buildings=tuple(
            (np.asarray(b["footprint"], float), float(b["height_m"]), int(b["facade"])) for b in sc["buildings"]
        ),
        trees=np.asarray(
            [[t["x"], t["y"], t["height_m"], t["crown_radius_m"], t["trunk_radius_m"]] for t in sc["trees"]],
            float,
        ).reshape(-1, 5),
        poles=np.asarray([[p["x"], p["y"], p["height_m"], p["radius_m"]] for p in sc["poles"]], float).reshape(-1, 4),
        signs=np.asarray([[s["x"], s["y"], s["heading_rad"]] for s in sc["signs"]], float).reshape(-1, 3),
        light_poles=tuple(sc["traffic_lights"]),
        bounds=tuple(sc["bounds"]),
    )
    return MapInfo(
        town=town,
        multi_lane=lay.multi_lane,
        lanes=tuple(lanes),
        markings=tuple(markings),
        junctions=tuple(junctions),
        stop_lines=tuple(stop_lines),
        stop_zones=tuple(stop_zones),
        scenery=scenery,
        bounds=scenery.bounds,
        seg_a=np.concatenate(seg_a),
        seg_b=np.concatenate(seg_b),
        seg_lane=np.concatenate(seg_lane),
        seg_width_m=np.concatenate(seg_w),
        seg_internal=np.concatenate(seg_int),
    )


# -------------------------------------------------------------------------------------------- routes


@dataclass(frozen=True)
class Route:
    """A planned route densified to 1 m.

    xy (N, 2) waypoints 1 m apart; heading (N,) radians; lane (N,) the lane id each waypoint lies
    on (an internal lane inside junctions); command (N,) CIL++ command for a car at that waypoint;
    edges: the road edges in order; turns: ((junction id, 'l'|'r'|'s'), ...) at every junction
    where the route had a choice; length_m; road_option (N,) int8 the waypoint's CARLA
    ``RoadOption`` as the Leaderboard's route planner labels a route (same numbers as the CIL++
    commands): LEFT / RIGHT / STRAIGHT on the junction's waypoints where the route had a choice,
    CHANGELANELEFT / CHANGELANERIGHT on the first and the last waypoint of a lane change (the
    planner's route jumps between those two; here the blend between them is LANEFOLLOW), LANEFOLLOW
    elsewhere -- the commands without the ``COMMAND_LEAD_M`` announcement."""

    xy: np.ndarray
    heading: np.ndarray
    lane: np.ndarray
    command: np.ndarray
    edges: tuple[str, ...]
    turns: tuple[tuple[str, str], ...]
    length_m: float
    road_option: np.ndarray


def _polyline_cut(shape: np.ndarray, s0: float, s1: float) -> np.ndarray:
    """Part of a polyline between arc lengths s0 and s1."""
    d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(shape, axis=0).T))]
    s0, s1 = max(0.0, s0), min(d[-1], s1)
    if s1 <= s0:
        p = _interp(shape, d, s0)
        return np.stack([p, p])
    inner = shape[(d > s0) & (d < s1)]
    return np.vstack([_interp(shape, d, s0), inner, _interp(shape, d, s1)])


def _interp(shape, d, s):
    return np.array([np.interp(s, d, shape[:, 0]), np.interp(s, d, shape[:, 1])])


def resample(shape: np.ndarray, step_m: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Points every ``step_m`` along a polyline (last point included); also their arc lengths."""
    seg = np.hypot(*np.diff(shape, axis=0).T)
    keep = np.r_[True, seg > 1e-6]
    shape = shape[keep]
    d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(shape, axis=0).T))]
    n = max(int(np.floor(d[-1] / step_m)), 1)
    s = np.r_[np.arange(n + 1) * step_m]
    s = s[s <= d[-1] + 1e-9]
    if d[-1] - s[-1] > 0.5 * step_m:
        s = np.r_[s, d[-1]]
    return np.stack([np.interp(s, d, shape[:, 0]), np.interp(s, d, shape[:, 1])], axis=1), s


_DIR_COMMAND = {
    "l": CMD_LEFT,
    "L": CMD_LEFT,
    "t": CMD_LEFT,
    "r": CMD_RIGHT,
    "R": CMD_RIGHT,
    "s": CMD_STRAIGHT,
}


#: [m] the shortest route a suite may hold: a shorter one starts where it ends (degenerate)
MIN_SUITE_ROUTE_M = 1.0


def check_suite_routes(suite) -> None:
    """Every route end of ``suite`` (a ``harness.core.config.Suite``) lies on a drivable lane of its
    town, within the lane's length, and a drivable path of at least ``MIN_SUITE_ROUTE_M`` leads
    from its start to its goal; else a one-line ``SumodriveError`` naming the suite file and the
    route (checked when a run starts, not when the episode comes up, and never clamped silently)."""
    net = read_net(suite.town)
    for i, spec in enumerate(suite.routes):
        for end, lane_id, pos in (("start", spec.start_lane, spec.start_pos_m), ("goal", spec.goal_lane,
                                                                                 spec.goal_pos_m)):  # fmt: skip
            if not _is_drive_lane(net, lane_id):
                raise SumodriveError(f"{suite.path}: route {i} {end} lane {lane_id!r} is not a drivable lane of "
                                     f"{suite.town}; fix the suite file")  # fmt: skip
            length = net.getLane(lane_id).getLength()
            if not 0.0 <= pos <= length:
                raise SumodriveError(f"{suite.path}: route {i} {end} pos_m {pos:g} is outside lane {lane_id} "
                                     f"(0 to {length:.1f} m); fix the suite file")  # fmt: skip
        try:
            route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
        except SumodriveError as exc:
            raise SumodriveError(f"{suite.path}: route {i} has no path: {exc}; fix the suite file") from None
        if route.length_m < MIN_SUITE_ROUTE_M:
            raise SumodriveError(f"{suite.path}: route {i} goes nowhere: its goal ({spec.goal_lane} at "
                                 f"{spec.goal_pos_m:g} m) is {route.length_m:.1f} m from its start; fix the suite "
                                 "file")  # fmt: skip


def plan_route(town: str, start_lane: str, start_pos_m: float, goal_lane: str, goal_pos_m: float) -> Route:
    """Shortest drivable route between two lane positions, with lane choice and commands."""
    net = read_net(town)
    for lane_id in (start_lane, goal_lane):
        if not _is_drive_lane(net, lane_id):
            raise SumodriveError(f"{lane_id!r} is not a drivable lane of {town}")
    s_lane, g_lane = net.getLane(start_lane), net.getLane(goal_lane)
    s_edge, g_edge = s_lane.getEdge(), g_lane.getEdge()
    if s_edge is g_edge and goal_pos_m > start_pos_m:
        edges = [s_edge]
    else:
        path, _cost = net.getShortestPath(s_edge, g_edge, vClass="passenger")
        if path is None:
            raise SumodriveError(f"no drivable route in {town} from {start_lane} to {goal_lane}")
        edges = list(path)
    # choose lanes backwards: the lane on each edge that connects to the chosen lane of the next edge
    exit_lane = [None] * len(edges)
    exit_lane[-1] = g_lane.getIndex()
    conns = [None] * len(edges)
    for i in range(len(edges) - 2, -1, -1):
        options = [c for c in edges[i].getOutgoing().get(edges[i + 1], []) if c.getViaLaneID()]
        if not options:
            raise SumodriveError(f"no connection from {edges[i].getID()} to {edges[i + 1].getID()}")
        want = exit_lane[i + 1]
        best = min(options, key=lambda c: (abs(c.getToLane().getIndex() - want), c.getFromLane().getIndex()))
        conns[i] = best
        exit_lane[i] = best.getFromLane().getIndex()
    pieces: list[tuple[np.ndarray, str, int]] = []  # (polyline, lane id, command)
    entry = s_lane.getIndex()
    turns = []
    for i, edge in enumerate(edges):
        s0 = start_pos_m if i == 0 else 0.0
        la, lb = edge.getLane(entry), edge.getLane(exit_lane[i])
        length = la.getLength()
        s1 = goal_pos_m if i == len(edges) - 1 else length
        if la is lb:
            pieces.append((_polyline_cut(np.asarray(la.getShape(), float)[:, :2], s0, s1), la.getID(), CMD_FOLLOW))
        else:
            n_changes = abs(lb.getIndex() - la.getIndex())
            change_len = min(LANE_CHANGE_LENGTH_M * n_changes, max((s1 - s0) * 0.6, 4.0))
            mid = s0 + max(0.0, (s1 - s0 - change_len) * 0.5)
            pieces.append((_polyline_cut(np.asarray(la.getShape(), float)[:, :2], s0, mid), la.getID(), CMD_FOLLOW))
            a_pts, _ = resample(_polyline_cut(np.asarray(la.getShape(), float)[:, :2], mid, mid + change_len), 0.5)
            b_pts, _ = resample(_polyline_cut(np.asarray(lb.getShape(), float)[:, :2], mid, mid + change_len), 0.5)
            n = min(len(a_pts), len(b_pts))
            w = 0.5 - 0.5 * np.cos(np.linspace(0.0, np.pi, n))[:, None]
            cmd = CMD_CHANGE_LEFT if lb.getIndex() > la.getIndex() else CMD_CHANGE_RIGHT
            pieces.append((a_pts[:n] * (1 - w) + b_pts[:n] * w, la.getID(), cmd))
            pieces.append(
                (
                    _polyline_cut(np.asarray(lb.getShape(), float)[:, :2], mid + change_len, s1),
                    lb.getID(),
                    CMD_FOLLOW,
                )
            )
        if i + 1 < len(edges):
            c = conns[i]
            choice = len([e for e in edge.getOutgoing() if not e.isSpecial()]) > 1
            direction = c.getDirection()
            cmd = _DIR_COMMAND.get(direction, CMD_STRAIGHT) if choice else CMD_FOLLOW
            if choice:
                turns.append((edge.getToNode().getID(), direction.lower() if direction in "lLrRs" else "l"))
            via = net.getLane(c.getViaLaneID())
            while True:
                pieces.append((np.asarray(via.getShape(), float)[:, :2], via.getID(), cmd))
                nxt = [x for x in via.getOutgoing() if x.getViaLaneID()]
                if not nxt:
                    break
                via = net.getLane(nxt[0].getViaLaneID())
            entry = c.getToLane().getIndex()
    # stitch, densify to 1 m, and label every waypoint
    pts, labels, cmds = [], [], []
    for poly, lane_id, cmd in pieces:
        pts.append(poly)
        labels.extend([lane_id] * len(poly))
        cmds.extend([cmd] * len(poly))
    raw = np.vstack(pts)
    raw_d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(raw, axis=0).T))]
    xy, s = resample(raw, 1.0)
    idx = np.clip(np.searchsorted(raw_d, s, side="right") - 1, 0, len(raw) - 1)
    lane = np.asarray(labels, dtype=object)[idx]
    command = np.asarray(cmds, dtype=np.int8)[idx]
    # announce turns and lane changes COMMAND_LEAD_M ahead
    lead = int(round(COMMAND_LEAD_M))
    announced = command.copy()
    for i in range(len(command)):
        if command[i] != CMD_FOLLOW and (i == 0 or command[i - 1] == CMD_FOLLOW):
            lo = max(0, i - lead)
            seg = announced[lo:i]
            announced[lo:i] = np.where(seg == CMD_FOLLOW, command[i], seg)
    d = np.diff(xy, axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    heading = np.r_[heading, heading[-1:]] if len(heading) else np.zeros(1)
    return Route(
        xy=xy,
        heading=heading,
        lane=lane,
        command=announced,
        edges=tuple(e.getID() for e in edges),
        turns=tuple(turns),
        length_m=float(s[-1]),
        road_option=road_options(command),
    )


def road_options(command: np.ndarray) -> np.ndarray:
    """(N,) int8 CARLA road options of a route from its unannounced commands ``command (N,)``: a
    lane change keeps its option on its first and last waypoint only (``Route.road_option``)."""
    out = np.asarray(command, dtype=np.int8).copy()
    change = np.isin(out, (CMD_CHANGE_LEFT, CMD_CHANGE_RIGHT))
    inner = change.copy()
    inner[1:-1] = change[1:-1] & (out[:-2] == out[1:-1]) & (out[2:] == out[1:-1])
    inner[[0, -1]] = False
    out[inner] = CMD_FOLLOW
    return out


def _is_drive_lane(net, lane_id: str) -> bool:
    try:
        lane = net.getLane(lane_id)
    except (KeyError, ValueError):
        return False
    return lane is not None and lane.allows("passenger") and not lane.getEdge().isSpecial()


def lane_position_xy(town: str, lane_id: str, pos_m: float) -> tuple[float, float, float]:
    """(x, y, heading_rad) of a position along a lane."""
    net = read_net(town)
    shape = np.asarray(net.getLane(lane_id).getShape(), float)[:, :2]
    d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(shape, axis=0).T))]
    s = float(np.clip(pos_m, 0.0, d[-1]))
    p = _interp(shape, d, s)
    k = int(np.clip(np.searchsorted(d, s, side="right") - 1, 0, len(shape) - 2))
    v = shape[k + 1] - shape[k]
    return float(p[0]), float(p[1]), math.atan2(v[1], v[0])


def draw_route_between(town: str, rng: np.random.Generator, a: Lane, b: Lane) -> tuple[float, float, Route | None]:
    """A random start on lane ``a`` (8 m from its start .. 12 m from its end) and goal on lane ``b``
    (10 m .. 8 m), to 0.1 m, and the route between them: (start_pos_m, goal_pos_m, route or None
    where none exists). Suite generation and data collection draw their routes with it."""
    pa = round(float(rng.uniform(8.0, a.length_m - 12.0)), 1)
    pb = round(float(rng.uniform(10.0, b.length_m - 8.0)), 1)
    try:
        return pa, pb, plan_route(town, a.id, pa, b.id, pb)
    except SumodriveError:
        return pa, pb, None
