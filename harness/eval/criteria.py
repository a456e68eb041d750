"""Infraction criteria of the Leaderboard and NoCrash, as pure functions on arrays.

Each criterion is a pure array function (what the tests call directly and what rescoring of a
recorded log runs) plus, where it needs memory across steps, a small tracker that an episode loop
calls once per step and that returns the ``Event`` list of that step. Definitions follow
``metrics.md``; all times are simulated seconds.

Shapes: ``xy`` (2,) metres; boxes ``(x_m, y_m, heading_rad, length_m, width_m)``; a segment (2, 2)
is two end points; headings are mathematical radians (0 = east, counter-clockwise).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

EVENT_TYPES = (
    "collision_pedestrian",
    "collision_vehicle",
    "collision_layout",
    "red_light",
    "stop_sign",
    "outside_route_lanes",
    "route_deviation",
    "agent_blocked",
    "timeout",
    "min_speed",
)
COLLISION_TYPES = ("collision_pedestrian", "collision_vehicle", "collision_layout")
#: sumodrive vehicle type names (``Snapshot.vehicle_types``); bicycles count as vehicles.
VEHICLE_KINDS = frozenset({"vehicle", "car", "van", "truck", "bus", "motorcycle", "bicycle"})
STOPPED_SPEED_MPS = 0.1  # [m/s] below this the ego counts as stopped (stop sign, blocked, LB2.0)


@dataclass(frozen=True)
class Event:
    """One infraction or termination event.

    ``type`` is one of ``EVENT_TYPES``; ``other`` the other actor's id ("" when none);
    ``value`` a type-specific number (outside-lanes percentage, min-speed p in %, ...).
    """

    time_s: float
    type: str
    x_m: float = 0.0
    y_m: float = 0.0
    other: str = ""
    value: float = 0.0

    def __post_init__(self) -> None:
        if self.type not in EVENT_TYPES:
            raise ValueError(f"unknown event type {self.type!r}; expected one of {EVENT_TYPES}")


def _wrap(angle: np.ndarray | float) -> np.ndarray:
    """Wrap to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


# ---------------------------------------------------------------------------------------------
# Route completion
# ---------------------------------------------------------------------------------------------


def route_forward(waypoints: np.ndarray) -> np.ndarray:
    """(N, 2) unit forward direction of each waypoint (towards the next; the last copies the one
    before it)."""
    wp = np.asarray(waypoints, dtype=float)
    d = np.diff(wp, axis=0)
    d = np.vstack([d, d[-1:]])
    return d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)


def route_cumulative_m(waypoints: np.ndarray) -> np.ndarray:
    """(N,) route length from the first waypoint to each waypoint  # [m]."""
    wp = np.asarray(waypoints, dtype=float)
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(wp, axis=0), axis=1))])


def advance_route_index(waypoints: np.ndarray, forward: np.ndarray, index: int, xy: np.ndarray, window: int = 3) -> int:
    """The last passed waypoint after the ego reached ``xy``.

    Checks waypoints ``index + 1 .. index + window``; waypoint ``j`` is passed when
    ``(xy - waypoints[j]) . forward[j] > 0``. Returns the furthest passed one, or ``index``.
    """
    hi = min(index + window + 1, len(waypoints))
    if hi <= index + 1:
        return index
    j = np.arange(index + 1, hi)
    dots = np.einsum("ij,ij->i", np.asarray(xy, dtype=float) - waypoints[j], forward[j])
    passed = np.nonzero(dots > 0.0)[0]
    return int(j[passed[-1]]) if len(passed) else index


def _completion_pct(cum_m: np.ndarray, index: int, xy: np.ndarray, goal: np.ndarray, goal_radius_m: float) -> float:
    pct = 100.0 * cum_m[index] / cum_m[-1]
    if pct > 99.0 and math.dist(xy, goal) <= goal_radius_m:
        return 100.0
    return float(pct)


class RouteProgress:
    """Route completion (RC, %) of one route, updated each step with the ego's position.

    ``waypoints`` (N, 2), N >= 2, about 1 m apart. Once RC reaches 100 it stays there.
    """

    def __init__(self, waypoints: np.ndarray, window: int = 3, goal_radius_m: float = 10.0):
        self.waypoints = np.asarray(waypoints, dtype=float)
        if self.waypoints.ndim != 2 or self.waypoints.shape[1] != 2 or len(self.waypoints) < 2:
            raise ValueError(f"waypoints must be (N >= 2, 2), got {self.waypoints.shape}")
        self.forward = route_forward(self.waypoints)
        self.cumulative_m = route_cumulative_m(self.waypoints)
        if self.cumulative_m[-1] <= 0.0:
            raise ValueError("route has zero length")
        self.window = window
        self.goal_radius_m = goal_radius_m
        self.index = 0
        self.route_completion_pct = 0.0

    @property
    def length_m(self) -> float:
        return float(self.cumulative_m[-1])

    @property
    def completed_m(self) -> float:
        """Route length up to the last passed waypoint  # [m]."""
        return float(self.cumulative_m[self.index])

    @property
    def done(self) -> bool:
        return self.route_completion_pct >= 100.0

    def update(self, xy: np.ndarray) -> float:
        """Advance with the ego at ``xy`` (2,); returns RC in %."""
        if self.done:
            return 100.0
        xy = np.asarray(xy, dtype=float)
        self.index = advance_route_index(self.waypoints, self.forward, self.index, xy, self.window)
        self.route_completion_pct = _completion_pct(
            self.cumulative_m, self.index, xy, self.waypoints[-1], self.goal_radius_m
        )
        return self.route_completion_pct


def route_completion_from_trajectory(
    waypoints: np.ndarray, trajectory_xy: np.ndarray, window: int = 3, goal_radius_m: float = 10.0
) -> float:
    """RC in % of a recorded trajectory (T, 2), the same number ``RouteProgress`` gives."""
    progress = RouteProgress(waypoints, window, goal_radius_m)
    for xy in np.asarray(trajectory_xy, dtype=float):
        if progress.update(xy) >= 100.0:
            break
    return progress.route_completion_pct


# ---------------------------------------------------------------------------------------------
# Geometry: oriented boxes, circles, polygons
# ---------------------------------------------------------------------------------------------


def box_corners(box: np.ndarray) -> np.ndarray:
    """(..., 4, 2) corners of boxes (..., 5) = (x, y, heading, length, width), counter-clockwise
    from front-left."""
    b = np.asarray(box, dtype=float)
    c, s = np.cos(b[..., 2]), np.sin(b[..., 2])
    hl, hw = b[..., 3] / 2.0, b[..., 4] / 2.0
    local = np.stack(
        [np.stack([hl, hw], -1), np.stack([-hl, hw], -1), np.stack([-hl, -hw], -1), np.stack([hl, -hw], -1)],
        -2,
    )  # (..., 4, 2)
    x = b[..., None, 0] + c[..., None] * local[..., 0] - s[..., None] * local[..., 1]
    y = b[..., None, 1] + s[..., None] * local[..., 0] + c[..., None] * local[..., 1]
    return np.stack([x, y], -1)


def oriented_boxes_overlap(box_a: np.ndarray, boxes_b: np.ndarray) -> np.ndarray:
    """Separating-axis test of one box (5,) against M boxes (M, 5) -> (M,) bool.

    Boxes are ``(x_m, y_m, heading_rad, length_m, width_m)``. Boxes that only touch do not overlap.
    """
    a = np.asarray(box_a, dtype=float)
    b = np.atleast_2d(np.asarray(boxes_b, dtype=float))
    d = b[:, :2] - a[:2]  # (M, 2)
    # Candidate axes: a's two and b's two, as angles.
    axes = np.stack([np.full(len(b), a[2]), np.full(len(b), a[2] + np.pi / 2), b[:, 2], b[:, 2] + np.pi / 2], 1)
    ux, uy = np.cos(axes), np.sin(axes)  # (M, 4)
    dist = np.abs(d[:, :1] * ux + d[:, 1:] * uy)

    def half_extent(heading, length, width):
        rel = axes - heading[:, None]
        return length[:, None] / 2 * np.abs(np.cos(rel)) + width[:, None] / 2 * np.abs(np.sin(rel))

    ra = half_extent(np.full(len(b), a[2]), np.full(len(b), a[3]), np.full(len(b), a[4]))
    rb = half_extent(b[:, 2], b[:, 3], b[:, 4])
    return np.all(dist < ra + rb, axis=1)


def _to_box_frame(box: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(..., 2) points expressed in a box's frame (x forward, y left)."""
    d = np.asarray(points, dtype=float) - box[:2]
    c, s = math.cos(box[2]), math.sin(box[2])
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], -1)


def points_in_box(points: np.ndarray, box: np.ndarray) -> np.ndarray:
    """(P, 2) points inside (or on) the box (5,) footprint -> (P,) bool."""
    box = np.asarray(box, dtype=float)
    local = _to_box_frame(box, np.atleast_2d(points))
    return (np.abs(local[:, 0]) <= box[3] / 2) & (np.abs(local[:, 1]) <= box[4] / 2)


def box_hits_circles(box: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Box (5,) against K circles (poles, trees): centres (K, 2), radii (K,) -> (K,) bool.

    A circle hits when its centre is closer than its radius to the box footprint."""
    box = np.asarray(box, dtype=float)
    local = _to_box_frame(box, np.atleast_2d(centres))
    half = np.array([box[3] / 2, box[4] / 2])
    gap = np.maximum(np.abs(local) - half, 0.0)
    return np.hypot(gap[:, 0], gap[:, 1]) < np.asarray(radii, dtype=float)


@dataclass(frozen=True)
class PolygonSet:
    """K static polygons (buildings) flattened for vectorised tests; build once with
    ``from_polygons``.

    ``edge_a``/``edge_b`` (E, 2) edge end points, ``edge_polygon`` (E,) owning polygon index,
    ``centre`` (K, 2) and ``radius`` (K,) bounding circles (broad phase), ``ids`` (K,) names.
    """

    edge_a: np.ndarray
    edge_b: np.ndarray
    edge_polygon: np.ndarray
    centre: np.ndarray
    radius: np.ndarray
    ids: tuple[str, ...]

    @classmethod
    def from_polygons(cls, polygons: Sequence[np.ndarray], ids: Sequence[str] | None = None) -> PolygonSet:
        """``polygons``: sequence of (n_i, 2) vertex rings (not closed, any orientation)."""
        a, b, owner, centre, radius = [], [], [], [], []
        for k, poly in enumerate(polygons):
            p = np.asarray(poly, dtype=float)
            if len(p) > 1 and np.allclose(p[0], p[-1]):
                p = p[:-1]
            a.append(p)
            b.append(np.roll(p, -1, axis=0))
            owner.append(np.full(len(p), k))
            c = 0.5 * (p.min(axis=0) + p.max(axis=0))
            centre.append(c)
            radius.append(float(np.max(np.linalg.norm(p - c, axis=1))))
        if not a:
            z = np.zeros((0, 2))
            return cls(z, z, np.zeros(0, int), z, np.zeros(0), ())
        names = tuple(ids) if ids is not None else tuple(str(k) for k in range(len(polygons)))
        return cls(np.vstack(a), np.vstack(b), np.concatenate(owner), np.array(centre), np.array(radius), names)

    def __len__(self) -> int:
        return len(self.radius)


def points_in_polygons(points: np.ndarray, polygons: PolygonSet) -> np.ndarray:
    """Even-odd test of P points against every polygon -> (P, K) bool."""
    q = np.atleast_2d(np.asarray(points, dtype=float))[:, None, :]  # (P, 1, 2)
    a, b = polygons.edge_a[None], polygons.edge_b[None]  # (1, E, 2)
    straddle = (a[..., 1] > q[..., 1]) != (b[..., 1] > q[..., 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = a[..., 0] + (q[..., 1] - a[..., 1]) * (b[..., 0] - a[..., 0]) / (b[..., 1] - a[..., 1])
    toggles = straddle & (q[..., 0] < x_cross)  # (P, E)
    k = len(polygons)
    counts = np.stack([np.bincount(polygons.edge_polygon[t], minlength=k) for t in toggles])
    return counts % 2 == 1


def _segments_hit_rect(a: np.ndarray, b: np.ndarray, half: np.ndarray) -> np.ndarray:
    """Slab test of segments (E, 2)-(E, 2), in a rectangle's frame, against |x|<=hx, |y|<=hy."""
    d = b - a
    t_lo, t_hi = np.zeros(len(a)), np.ones(len(a))
    ok = np.ones(len(a), bool)
    for axis in range(2):
        p, v, h = a[:, axis], d[:, axis], half[axis]
        flat = np.abs(v) < 1e-12
        ok &= ~flat | (np.abs(p) <= h)
        with np.errstate(divide="ignore", invalid="ignore"):
            t1, t2 = (-h - p) / v, (h - p) / v
        t_lo = np.where(flat, t_lo, np.maximum(t_lo, np.minimum(t1, t2)))
        t_hi = np.where(flat, t_hi, np.minimum(t_hi, np.maximum(t1, t2)))
    return ok & (t_lo <= t_hi)


def box_hits_polygons(box: np.ndarray, polygons: PolygonSet) -> np.ndarray:
    """Box (5,) against the K polygons -> (K,) bool (overlap or containment either way).

    Broad phase on bounding circles, then an edge-vs-rectangle slab test and, for a box wholly
    inside a polygon, a point-in-polygon test of its centre.
    """
    box = np.asarray(box, dtype=float)
    hits = np.zeros(len(polygons), bool)
    if not len(polygons):
        return hits
    reach = 0.5 * math.hypot(box[3], box[4])
    near = np.linalg.norm(polygons.centre - box[:2], axis=1) <= polygons.radius + reach
    if not near.any():
        return hits
    edges = near[polygons.edge_polygon]
    owner = polygons.edge_polygon[edges]
    a = _to_box_frame(box, polygons.edge_a[edges])
    b = _to_box_frame(box, polygons.edge_b[edges])
    edge_hit = _segments_hit_rect(a, b, np.array([box[3] / 2, box[4] / 2]))
    hits[np.unique(owner[edge_hit])] = True
    inside = points_in_polygons(box[:2], polygons)[0]
    return hits | (inside & near)


def collision_type(kind: str) -> str:
    """Event type for what the ego hit: ``pedestrian``, a vehicle kind (bicycles included), or
    anything else (building, pole, tree, layout, ...) -> ``collision_layout``."""
    if kind == "pedestrian":
        return "collision_pedestrian"
    if kind in VEHICLE_KINDS:
        return "collision_vehicle"
    return "collision_layout"


_NO_BOXES, _NO_POINTS, _NO_RADII = np.zeros((0, 5)), np.zeros((0, 2)), np.zeros(0)


def ego_contacts(
    ego_box: np.ndarray,
    vehicle_boxes: np.ndarray = _NO_BOXES,
    vehicle_ids: Sequence[str] = (),
    vehicle_kinds: Sequence[str] = (),
    pedestrian_boxes: np.ndarray = _NO_BOXES,
    pedestrian_ids: Sequence[str] = (),
    buildings: PolygonSet | None = None,
    pole_centres: np.ndarray = _NO_POINTS,
    pole_radii: np.ndarray = _NO_RADII,
    pole_ids: Sequence[str] = (),
) -> list[tuple[str, str]]:
    """Everything the ego box (5,) touches this step, as (other_id, kind) pairs for
    ``CollisionTracker.update``: vehicles (V, 5) with their kinds, pedestrians (P, 5), buildings
    (kind ``building``) and poles/trees as circles (K, 2)/(K,) (kind ``pole``)."""
    contacts: list[tuple[str, str]] = []
    vb = np.asarray(vehicle_boxes, dtype=float).reshape(-1, 5)
    if len(vb):
        for i in np.nonzero(oriented_boxes_overlap(ego_box, vb))[0]:
            contacts.append((str(vehicle_ids[i]), str(vehicle_kinds[i])))
    pb = np.asarray(pedestrian_boxes, dtype=float).reshape(-1, 5)
    if len(pb):
        contacts += [(str(pedestrian_ids[i]), "pedestrian") for i in np.nonzero(oriented_boxes_overlap(ego_box, pb))[0]]
    if buildings is not None and len(buildings):
        contacts += [(buildings.ids[k], "building") for k in np.nonzero(box_hits_polygons(ego_box, buildings))[0]]
    pc = np.asarray(pole_centres, dtype=float).reshape(-1, 2)
    if len(pc):
        contacts += [(str(pole_ids[k]), "pole") for k in np.nonzero(box_hits_circles(ego_box, pc, pole_radii))[0]]
    return contacts


# ---------------------------------------------------------------------------------------------
# Collisions with duplicate suppression
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CollisionSettings:
    """Leaderboard duplicate suppression. LB1.0: 3 m, collisions while stopped count;
    LB2.0: 5 m, ``ignore_when_stopped=True``."""

    same_actor_s: float = 5.0  # [s] the same actor is not charged again within this time
    dedup_distance_m: float = 3.0  # [m] no new charge this close to a counted collision
    forget_distance_m: float = 5.0  # [m] counted places are forgotten once the ego is this far
    ignore_when_stopped: bool = False
    stopped_speed_mps: float = STOPPED_SPEED_MPS  # [m/s]


class CollisionTracker:
    """Turns raw contacts into counted collision events."""

    def __init__(self, settings: CollisionSettings | None = None):
        self.settings = settings or CollisionSettings()
        self._actor_time_s: dict[str, float] = {}
        self._places: list[tuple[float, float]] = []

    def update(
        self, time_s: float, ego_xy: np.ndarray, ego_speed_mps: float, contacts: Iterable[tuple[str, str]]
    ) -> list[Event]:
        """``contacts``: (other_id, kind) pairs in contact this step; kind as for
        ``collision_type``; an empty id means an anonymous static object. Returns new events."""
        cfg = self.settings
        x, y = float(ego_xy[0]), float(ego_xy[1])
        forget = max(cfg.forget_distance_m, cfg.dedup_distance_m)
        self._places = [p for p in self._places if math.hypot(x - p[0], y - p[1]) <= forget]
        events: list[Event] = []
        if cfg.ignore_when_stopped and ego_speed_mps < cfg.stopped_speed_mps:
            return events
        for other, kind in contacts:
            last = self._actor_time_s.get(other) if other else None
            if last is not None and time_s - last < cfg.same_actor_s:
                continue
            if any(math.hypot(x - px, y - py) <= cfg.dedup_distance_m for px, py in self._places):
                continue
            self._places.append((x, y))
            if other:
                self._actor_time_s[other] = time_s
            events.append(Event(time_s, collision_type(kind), x, y, other))
        return events


# ---------------------------------------------------------------------------------------------
# Red lights
# ---------------------------------------------------------------------------------------------


REAR_SEGMENT_TAIL_M = 1.0  # [m] the red-light rule's rear segment reaches this far behind the tail


def rear_segment(x_m: float, y_m: float, heading_rad: float, length_m: float, near_offset_m: float = 0.1) -> np.ndarray:
    """(2, 2) the ego's rear segment: from ``near_offset_m`` behind the centre to
    ``REAR_SEGMENT_TAIL_M`` behind the tail."""
    u = np.array([math.cos(heading_rad), math.sin(heading_rad)])
    c = np.array([x_m, y_m])
    return np.stack([c - near_offset_m * u, c - (length_m / 2 + REAR_SEGMENT_TAIL_M) * u])


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def segments_intersect(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Whether segments p (..., 2, 2) and q (..., 2, 2) intersect (touching counts) -> (...,)."""
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    r, s = p[..., 1, :] - p[..., 0, :], q[..., 1, :] - q[..., 0, :]
    qp = q[..., 0, :] - p[..., 0, :]
    d1 = _cross(r, q[..., 0, :] - p[..., 0, :])
    d2 = _cross(r, q[..., 1, :] - p[..., 0, :])
    d3 = _cross(s, p[..., 0, :] - q[..., 0, :])
    d4 = _cross(s, p[..., 1, :] - q[..., 0, :])
    proper = (d1 * d2 <= 0) & (d3 * d4 <= 0)
    # Collinear segments: the test above passes for any two on one line; require overlap too.
    collinear = (np.abs(_cross(r, s)) < 1e-12) & (np.abs(_cross(r, qp)) < 1e-12)
    rr = np.maximum(np.einsum("...i,...i", r, r), 1e-24)
    t0 = np.einsum("...i,...i", qp, r) / rr
    t1 = np.einsum("...i,...i", q[..., 1, :] - p[..., 0, :], r) / rr
    overlap = (np.maximum(t0, t1) >= 0) & (np.minimum(t0, t1) <= 1)
    hit = np.where(collinear, overlap, proper)
    # A degenerate (point) segment meets the other only where it lies on it: the tests above would
    # call a point collinear with, and overlapping, every segment.
    hit = np.where(_is_point(r), _point_on_segment(p[..., 0, :], q), hit)
    hit = np.where(_is_point(s), _point_on_segment(q[..., 0, :], p), hit)
    return np.where(_is_point(r) & _is_point(s), np.hypot(*np.moveaxis(qp, -1, 0)) < 1e-9, hit)


def _is_point(v: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i", v, v) < 1e-18


def _point_on_segment(pt: np.ndarray, seg: np.ndarray) -> np.ndarray:
    """Whether points (..., 2) lie on segments (..., 2, 2) (within 1e-9 m)."""
    a, b = seg[..., 0, :], seg[..., 1, :]
    d = b - a
    dd = np.maximum(np.einsum("...i,...i", d, d), 1e-24)
    t = np.clip(np.einsum("...i,...i", pt - a, d) / dd, 0.0, 1.0)
    near = a + t[..., None] * d
    return np.hypot(*np.moveaxis(pt - near, -1, 0)) < 1e-9


def crossed_stop_line(prev_rear_segment: np.ndarray, rear_segment: np.ndarray, stop_line: np.ndarray) -> np.ndarray:
    """Whether the rear segment swept over the stop line(s) during one step.

    ``prev_rear_segment``/``rear_segment`` (2, 2); ``stop_line`` (2, 2) -> bool, or (L, 2, 2) ->
    (L,). The swept area is the quadrilateral prev_near, prev_far, far, near; the line is crossed
    when it meets the current segment or a side of that area, or lies inside it. A segment that
    straddles a line over several steps while moving crosses it at each of them
    (``RedLightTracker`` charges the light once). A segment that did not move crossed nothing: an
    ego standing still, even on a line, does not run the light.
    """
    p0, p1 = np.asarray(prev_rear_segment, float), np.asarray(rear_segment, float)
    given = np.asarray(stop_line, dtype=float)
    lines = given.reshape(-1, 2, 2)  # (L, 2, 2)
    if float(np.abs(p1 - p0).max()) < 1e-9:
        hit = np.zeros(len(lines), dtype=bool)
        return hit if given.ndim == 3 else False
    sides = np.stack([p1, np.stack([p0[0], p1[0]]), np.stack([p0[1], p1[1]])])  # (3, 2, 2)
    hit = segments_intersect(sides[:, None], lines[None]).any(axis=0)  # (L,)
    quad = np.stack([p0[0], p0[1], p1[1], p1[0]])
    hit |= _in_convex_quad(quad, lines[:, 0, :])  # a short line wholly inside the swept area
    return hit if given.ndim == 3 else bool(hit[0])


def _in_convex_quad(quad: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Points (..., 2) strictly inside a convex quadrilateral (4, 2) of either orientation."""
    e = np.roll(quad, -1, axis=0) - quad  # (4, 2)
    rel = points[..., None, :] - quad  # (..., 4, 2)
    c = e[..., 0] * rel[..., 1] - e[..., 1] * rel[..., 0]  # (..., 4)
    return np.all(c > 1e-12, axis=-1) | np.all(c < -1e-12, axis=-1)


def red_light_violations(
    prev_rear: np.ndarray,
    rear: np.ndarray,
    heading_rad: float,
    stop_lines: np.ndarray,
    states: np.ndarray,
    lane_headings_rad: np.ndarray,
) -> np.ndarray:
    """(L,) which lights were run this step: the rear segment crossed the stop line (L, 2, 2)
    while the link's state (L,) is exactly ``'r'`` and the ego heads within 90 deg of the lane
    direction (L,)."""
    lines = np.asarray(stop_lines, dtype=float).reshape(-1, 2, 2)
    if not len(lines):
        return np.zeros(0, bool)
    crossed = crossed_stop_line(prev_rear, rear, lines)
    red = np.asarray(states).astype(str) == "r"
    along = np.abs(_wrap(heading_rad - np.asarray(lane_headings_rad, dtype=float))) < np.pi / 2
    return crossed & red & along


class RedLightTracker:
    """Charges each red light run once; the same light is not charged twice in a row.

    The caller passes the links that apply to the ego's route (several links from one lane share a
    stop line but may show different states); ``light_ids`` name them, e.g. ``"tls:in_lane"``.
    """

    def __init__(self) -> None:
        self.last_light: str | None = None

    def update(
        self,
        time_s: float,
        prev_rear: np.ndarray,
        rear: np.ndarray,
        heading_rad: float,
        light_ids: Sequence[str],
        stop_lines: np.ndarray,
        states: np.ndarray,
        lane_headings_rad: np.ndarray,
    ) -> list[Event]:
        ran = red_light_violations(prev_rear, rear, heading_rad, stop_lines, states, lane_headings_rad)
        events: list[Event] = []
        x, y = (np.asarray(rear, float)[0] + np.asarray(rear, float)[1]) / 2
        for i in np.nonzero(ran)[0]:
            light = str(light_ids[i])
            if light == self.last_light:
                continue
            self.last_light = light
            events.append(Event(time_s, "red_light", float(x), float(y), light))
        return events


# ---------------------------------------------------------------------------------------------
# Stop signs
# ---------------------------------------------------------------------------------------------


def stop_zone(stop_line: np.ndarray, lane_heading_rad: float, depth_m: float = 4.0) -> np.ndarray:
    """(4, 2) zone polygon: the stop line and the lane ``depth_m`` before it (against the lane
    direction)."""
    line = np.asarray(stop_line, dtype=float)
    back = -depth_m * np.array([math.cos(lane_heading_rad), math.sin(lane_heading_rad)])
    return np.stack([line[0], line[1], line[1] + back, line[0] + back])


class StopSignTracker:
    """While inside a stop zone the ego must at some point be slower than 0.1 m/s; leaving the
    zone without that is one ``stop_sign`` event. Zones: ``ids`` and (n_i, 2) polygons."""

    def __init__(self, ids: Sequence[str], zones: Sequence[np.ndarray], stopped_speed_mps: float = STOPPED_SPEED_MPS):
        self.ids = tuple(ids)
        self.zones = PolygonSet.from_polygons(zones, self.ids)
        self.stopped_speed_mps = stopped_speed_mps
        self._inside = np.zeros(len(self.ids), bool)
        self._stopped = np.zeros(len(self.ids), bool)

    def update(self, time_s: float, xy: np.ndarray, speed_mps: float) -> list[Event]:
        if not len(self.ids):
            return []
        inside = points_in_polygons(np.asarray(xy, dtype=float), self.zones)[0]
        slow = speed_mps < self.stopped_speed_mps
        left = self._inside & ~inside
        events = [
            Event(time_s, "stop_sign", float(xy[0]), float(xy[1]), self.ids[k])
            for k in np.nonzero(left & ~self._stopped)[0]
        ]
        entered = inside & ~self._inside
        self._stopped = np.where(entered, slow, self._stopped | (inside & slow))
        self._stopped &= inside
        self._inside = inside
        return events


# ---------------------------------------------------------------------------------------------
# Outside route lanes
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LaneSegments:
    """Drivable lane centrelines as S flat segments: ``a``/``b`` (S, 2) end points (driving
    direction a -> b), ``width_m`` (S,), ``lane`` (S,) lane index."""

    a: np.ndarray
    b: np.ndarray
    width_m: np.ndarray
    lane: np.ndarray

    @classmethod
    def from_polylines(cls, centrelines: Sequence[np.ndarray], widths_m: Sequence[float]) -> LaneSegments:
        a, b, w, lane = [], [], [], []
        for k, (line, width) in enumerate(zip(centrelines, widths_m, strict=True)):
            p = np.asarray(line, dtype=float)
            a.append(p[:-1])
            b.append(p[1:])
            w.append(np.full(len(p) - 1, float(width)))
            lane.append(np.full(len(p) - 1, k))
        return cls(np.vstack(a), np.vstack(b), np.concatenate(w), np.concatenate(lane))

    @property
    def heading_rad(self) -> np.ndarray:
        d = self.b - self.a
        return np.arctan2(d[:, 1], d[:, 0])


def nearest_segment(xy: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[int, float]:
    """Index of the segment (S, 2)-(S, 2) nearest to ``xy`` (2,) and its distance  # [m]."""
    d = b - a
    t = np.clip(np.einsum("ij,ij->i", xy - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0, 1)
    dist = np.linalg.norm(a + t[:, None] * d - xy, axis=1)
    k = int(np.argmin(dist))
    return k, float(dist[k])


def outside_lanes(
    xy: np.ndarray,
    heading_rad: float,
    lanes: LaneSegments,
    margin_m: float = 1.3,
    in_junction: bool = False,
) -> bool:
    """Whether the ego is outside the lanes: farther than width/2 + ``margin_m`` from the nearest
    lane centre (LB1.0 1.3 m, LB2.0 0.5 m), or, outside junctions, heading 120-240 deg away from
    that lane's direction."""
    if not len(lanes.a):
        return True
    k, dist = nearest_segment(np.asarray(xy, dtype=float), lanes.a, lanes.b)
    if dist > lanes.width_m[k] / 2 + margin_m:
        return True
    if in_junction:
        return False
    return bool(abs(_wrap(heading_rad - lanes.heading_rad[k])) > math.radians(120.0))


class OutsideLanesTracker:
    """Route distance covered while outside the lanes, as a % of the completed route distance.

    Each step pass ``outside`` and the completed route distance so far (``RouteProgress.completed_m``);
    the progress made since the last step counts as outside when ``outside`` is true.
    """

    def __init__(self) -> None:
        self.outside_m = 0.0
        self.completed_m = 0.0

    def update(self, outside: bool, completed_m: float) -> None:
        gained = max(0.0, completed_m - self.completed_m)
        if outside:
            self.outside_m += gained
        self.completed_m = max(self.completed_m, completed_m)

    @property
    def pct(self) -> float:
        return 100.0 * self.outside_m / self.completed_m if self.completed_m > 0 else 0.0

    def event(self, time_s: float, x_m: float = 0.0, y_m: float = 0.0) -> Event | None:
        """One ``outside_route_lanes`` event carrying the percentage, or None when 0 %."""
        return Event(time_s, "outside_route_lanes", x_m, y_m, "", self.pct) if self.outside_m > 0 else None


# ---------------------------------------------------------------------------------------------
# Route deviation, agent blocked, timeout
# ---------------------------------------------------------------------------------------------


class RouteDeviationTracker:
    """Route deviation: the ego is >= ``max_distance_m`` from the next route points, or more than
    ``max_far_pct`` of the route length was driven >= ``far_distance_m`` off it."""

    def __init__(
        self,
        waypoints: np.ndarray,
        max_distance_m: float = 30.0,
        far_distance_m: float = 15.0,
        max_far_pct: float = 30.0,
        window: int = 5,
    ):
        self.waypoints = np.asarray(waypoints, dtype=float)
        self.cumulative_m = route_cumulative_m(self.waypoints)
        self.max_distance_m = max_distance_m
        self.far_distance_m = far_distance_m
        self.max_far_pct = max_far_pct
        self.window = window
        self.index = 0
        self.far_m = 0.0
        self.deviated = False

    def update(self, time_s: float, xy: np.ndarray) -> list[Event]:
        if self.deviated:
            return []
        xy = np.asarray(xy, dtype=float)
        j = np.arange(self.index, min(self.index + self.window + 1, len(self.waypoints)))
        dist = np.linalg.norm(self.waypoints[j] - xy, axis=1)
        nearest = int(j[np.argmin(dist)])
        shortest = float(dist.min())
        off = shortest >= self.max_distance_m
        if nearest > self.index:
            if shortest >= self.far_distance_m:
                self.far_m += self.cumulative_m[nearest] - self.cumulative_m[self.index]
            self.index = nearest
        if 100.0 * self.far_m / self.cumulative_m[-1] > self.max_far_pct:
            off = True
        if not off:
            return []
        self.deviated = True
        return [Event(time_s, "route_deviation", float(xy[0]), float(xy[1]), "", shortest)]


class AgentBlockedTracker:
    """``agent_blocked`` once the speed has stayed below 0.1 m/s for more than ``max_stopped_s``
    (180 s; some NoCrash ports use 90 s)."""

    def __init__(self, max_stopped_s: float = 180.0, min_speed_mps: float = STOPPED_SPEED_MPS):
        self.max_stopped_s = max_stopped_s
        self.min_speed_mps = min_speed_mps
        self.since_s: float | None = None
        self.blocked = False

    def update(self, time_s: float, speed_mps: float, xy: np.ndarray = (0.0, 0.0)) -> list[Event]:
        if self.blocked:
            return []
        if speed_mps >= self.min_speed_mps:
            self.since_s = None
            return []
        if self.since_s is None:
            self.since_s = time_s
        if time_s - self.since_s > self.max_stopped_s:
            self.blocked = True
            return [Event(time_s, "agent_blocked", float(xy[0]), float(xy[1]), "", time_s - self.since_s)]
        return []


TIMEOUT_RULES = ("lb1", "lb2", "nocrash")


def route_timeout_s(
    rule: str,
    route_length_m: float,
    completed_m: float = 0.0,
    speed_limit_mps: float = 50.0 / 3.6,
) -> float:
    """Time allowed for a route  # [s].

    * ``lb1``: 0.8 s per metre of route + 5 s.
    * ``nocrash``: the route at 5 km/h + 20 s, i.e. 0.72 s/m + 20 s.
    * ``lb2``: 300 s, plus the time to drive the completed distance at 10 % of the speed limit
      (grows as the ego progresses).
    """
    if rule == "lb1":
        return 0.8 * route_length_m + 5.0
    if rule == "nocrash":
        return route_length_m / (5.0 / 3.6) + 20.0
    if rule == "lb2":
        return 300.0 + completed_m / (0.1 * speed_limit_mps)
    raise ValueError(f"unknown timeout rule {rule!r}; expected one of {TIMEOUT_RULES}")
