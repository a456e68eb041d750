"""Collisions: what the ego's box touches, and the Leaderboard's duplicate suppression."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from sumodrive.harness.core.rules import STOPPED_SPEED_MPS
from sumodrive.harness.eval.criteria.events import Event, StepState
from sumodrive.harness.eval.criteria.geometry import (
    PolygonSet,
    box_hits_circles,
    box_hits_polygons,
    oriented_boxes_overlap,
)
from sumodrive.harness.maps.mapinfo import load_map
from sumodrive.harness.sim.world import EGO_LENGTH_M, EGO_WIDTH_M

#: sumodrive vehicle type names (``Snapshot.vehicle_types``); bicycles count as vehicles.
VEHICLE_KINDS = frozenset({"vehicle", "car", "van", "truck", "bus", "motorcycle", "bicycle"})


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
# The per-step rule
# ---------------------------------------------------------------------------------------------

LIGHT_POLE_RADIUS_M, SIGN_RADIUS_M = 0.15, 0.08  # [m]
NEAR_STATIC_M = 6.0  # [m] round static objects farther than this from the ego's centre are not tested


@lru_cache(maxsize=4)
def static_layout(town: str) -> tuple[PolygonSet, np.ndarray, np.ndarray, tuple[str, ...]]:
    """Buildings as polygons and every round static object (poles, tree trunks, light poles,
    signs) as circles: (PolygonSet, centres (K, 2), radii (K,), ids)."""
    sc = load_map(town).scenery
    buildings = PolygonSet.from_polygons(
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


def snapshot_contacts(box: np.ndarray, snap, layout) -> list[tuple[str, str]]:
    """``ego_contacts`` of the ego box (5,) with the actors of a ``Snapshot`` and a town's
    ``static_layout``."""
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
    buildings, centres, radii, ids = layout
    near = np.hypot(*(centres - box[:2]).T) < NEAR_STATIC_M
    return ego_contacts(
        box, vb, snap.vehicle_ids, snap.vehicle_types, pb, snap.pedestrian_ids, buildings,
        centres[near], radii[near], [ids[i] for i in np.nonzero(near)[0]],
    )  # fmt: skip


class CollisionRule:
    """Collisions from our own geometry, each charged once (``CollisionTracker``); SUMO's own
    collision reports are a cross-check: where the two disagree (buildings and poles aside, which
    SUMO does not know) the step is noted in ``disagreements`` as (time, other, which side).

    Each step only what can touch the ego is tested (the same contacts as ``snapshot_contacts``):
    actors whose bounding circle reaches the ego's, and the static objects of a neighbourhood kept
    between steps (``LocalLayout``)."""

    def __init__(self, town: str, settings: CollisionSettings):
        self.layout = static_layout(town)
        self.local = LocalLayout(self.layout)
        self.tracker = CollisionTracker(settings)
        self.disagreements: list[tuple[float, str, str]] = []

    def update(self, step: StepState) -> list[Event]:
        e = step.ego
        box = np.array([e.x_m, e.y_m, e.heading_rad, EGO_LENGTH_M, EGO_WIDTH_M])
        contacts = near_contacts(box, step.snapshot, self.local)
        events = self.tracker.update(step.time_s, step.xy, e.speed_mps, contacts)
        ours = {o for o, k in contacts if k not in ("building", "pole")}
        theirs = {o for o, _k in step.sumo_contacts}
        for other in sorted(ours ^ theirs):
            self.disagreements.append((step.time_s, other, "geometry_only" if other in ours else "sumo_only"))
        return events


_REACH_SLACK_M = 0.5  # [m] added to the bounding-circle tests (they only skip what cannot touch)


def _reaching(box: np.ndarray, xyz: np.ndarray, size: np.ndarray) -> np.ndarray:
    """Indices of the actors (centres (N, 3), sizes (N, 3)) whose bounding circle reaches the box's
    (a superset of those it can touch): first against the largest actor's circle, then each its own."""
    if not len(xyz):
        return _NO_INDEX
    dx, dy = xyz[:, 0] - box[0], xyz[:, 1] - box[1]
    ego_r = 0.5 * math.hypot(box[3], box[4]) + _REACH_SLACK_M
    reach = ego_r + 0.5 * math.hypot(size[:, 0].max(), size[:, 1].max())
    near = np.nonzero(dx * dx + dy * dy < reach * reach)[0]
    if len(near):
        reach = ego_r + 0.5 * np.hypot(size[near, 0], size[near, 1])
        near = near[dx[near] ** 2 + dy[near] ** 2 < reach * reach]
    return near


_NO_INDEX = np.zeros(0, np.intp)


def near_contacts(box: np.ndarray, snap, local: LocalLayout) -> list[tuple[str, str]]:
    """``snapshot_contacts(box, snap, layout)`` (the same pairs in the same order), testing only the
    actors that can touch the ego and the static objects near it (``local``, of that layout)."""
    iv = _reaching(
        box, np.asarray(snap.vehicle_xyz, float).reshape(-1, 3), np.asarray(snap.vehicle_size, float).reshape(-1, 3)
    )
    ip = _reaching(
        box,
        np.asarray(snap.pedestrian_xyz, float).reshape(-1, 3),
        np.asarray(snap.pedestrian_size, float).reshape(-1, 3),
    )
    vb, v_ids, v_kinds, pb, p_ids = _NO_BOXES, (), (), _NO_BOXES, ()
    if len(iv):
        vb = np.column_stack([snap.vehicle_xyz[iv, :2], snap.vehicle_heading[iv], snap.vehicle_size[iv, :2]])
        v_ids, v_kinds = np.asarray(snap.vehicle_ids, object)[iv], np.asarray(snap.vehicle_types, object)[iv]
    if len(ip):
        pb = np.column_stack([snap.pedestrian_xyz[ip, :2], snap.pedestrian_heading[ip], snap.pedestrian_size[ip, :2]])
        p_ids = np.asarray(snap.pedestrian_ids, object)[ip]
    buildings, centres, radii, ids = local.around(box[0], box[1])
    near = np.hypot(*(centres - box[:2]).T) < NEAR_STATIC_M
    return ego_contacts(
        box, vb, v_ids, v_kinds, pb, p_ids, buildings, centres[near], radii[near], [ids[i] for i in np.nonzero(near)[0]]
    )


class LocalLayout:
    """The part of a ``static_layout`` around a point, kept while the ego stays within
    ``keep_m`` of where it was taken: buildings whose bounding circle comes within reach of an ego
    box there, and the round objects within ``NEAR_STATIC_M`` of it, in the layout's order (so
    tests on it give what tests on the whole layout give)."""

    def __init__(self, layout, keep_m: float = 10.0):
        self.layout = layout
        self.keep_m = keep_m
        self._at: tuple[float, float] | None = None
        self._part = None

    def around(self, x_m: float, y_m: float):
        if self._at is None or math.hypot(x_m - self._at[0], y_m - self._at[1]) > self.keep_m:
            self._at = (float(x_m), float(y_m))
            self._part = self._take(self._at)
        return self._part

    def _take(self, at: tuple[float, float]):
        buildings, centres, radii, ids = self.layout
        xy = np.asarray(at)
        ego_reach = 0.5 * math.hypot(EGO_LENGTH_M, EGO_WIDTH_M)
        far = self.keep_m + 1.0
        keep = np.linalg.norm(buildings.centre - xy, axis=1) <= buildings.radius + ego_reach + far
        sel = np.nonzero(keep)[0]
        edges = keep[buildings.edge_polygon]
        renumber = np.full(len(buildings), -1)
        renumber[sel] = np.arange(len(sel))
        part = PolygonSet(
            buildings.edge_a[edges], buildings.edge_b[edges], renumber[buildings.edge_polygon[edges]],
            buildings.centre[sel], buildings.radius[sel], tuple(buildings.ids[k] for k in sel), buildings.shapes[sel],
        )  # fmt: skip
        near = np.nonzero(np.hypot(*(centres - xy).T) < NEAR_STATIC_M + far)[0]
        return part, centres[near], radii[near], tuple(ids[i] for i in near)
