"""The geometry kernel shared by the rules (and by the replay video): angles, oriented boxes,
circles, polygons, segments. Boxes are ``(x_m, y_m, heading_rad, length_m, width_m)``; a segment
(2, 2) is two end points.

Segment intersection and point-in-polygon are shapely 2's vectorised predicates (GEOS); the box,
circle, quadrilateral and nearest-segment tests stay numpy, which is faster on the few boxes and
circles of a step or gives answers shapely's do not match bit for bit (``benchmarks/criteria_bench.py``
measures both on the inputs of real episodes)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely


def wrap_angle(angle: np.ndarray | float) -> np.ndarray:
    """Wrap to [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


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
    """K static polygons (buildings, stop zones) flattened for vectorised tests; build once with
    ``from_polygons``.

    ``edge_a``/``edge_b`` (E, 2) edge end points, ``edge_polygon`` (E,) owning polygon index,
    ``centre`` (K, 2) and ``radius`` (K,) bounding circles (broad phase), ``ids`` (K,) names,
    ``shapes`` (K,) the same polygons as prepared shapely polygons (point-in-polygon tests).
    """

    edge_a: np.ndarray
    edge_b: np.ndarray
    edge_polygon: np.ndarray
    centre: np.ndarray
    radius: np.ndarray
    ids: tuple[str, ...]
    shapes: np.ndarray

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
            return cls(z, z, np.zeros(0, int), z, np.zeros(0), (), np.empty(0, object))
        names = tuple(ids) if ids is not None else tuple(str(k) for k in range(len(polygons)))
        shapes = np.empty(len(a), object)
        shapes[:] = [shapely.Polygon(p) for p in a]
        shapely.prepare(shapes)
        return cls(np.vstack(a), np.vstack(b), np.concatenate(owner), np.array(centre), np.array(radius), names, shapes)

    def __len__(self) -> int:
        return len(self.radius)


def points_in_polygons(points: np.ndarray, polygons: PolygonSet) -> np.ndarray:
    """Which of P points (P, 2) lie inside each of the K polygons -> (P, K) bool; a point on an
    edge is outside. shapely 2 (GEOS) on the prepared ``polygons.shapes``."""
    q = np.atleast_2d(np.asarray(points, dtype=float))
    return shapely.contains_xy(polygons.shapes[None, :], q[:, :1], q[:, 1:])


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


def segments_intersect(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Whether segments p (..., 2, 2) and q (..., 2, 2) intersect (touching counts) -> (...,), the
    shapes broadcast. shapely 2 (GEOS): the segments meet where their distance is 0, which also
    holds for a zero-length segment (a point) lying on the other."""
    return shapely.dwithin(
        shapely.linestrings(np.asarray(p, dtype=float)), shapely.linestrings(np.asarray(q, dtype=float)), 0.0
    )


def in_convex_quad(quad: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Points (..., 2) strictly inside a convex quadrilateral (4, 2) of either orientation."""
    e = np.roll(quad, -1, axis=0) - quad  # (4, 2)
    rel = points[..., None, :] - quad  # (..., 4, 2)
    c = e[..., 0] * rel[..., 1] - e[..., 1] * rel[..., 0]  # (..., 4)
    return np.all(c > 1e-12, axis=-1) | np.all(c < -1e-12, axis=-1)


def nearest_segment(xy: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[int, float]:
    """Index of the segment (S, 2)-(S, 2) nearest to ``xy`` (2,) and its distance  # [m]."""
    d = b - a
    t = np.clip(np.einsum("ij,ij->i", xy - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0, 1)
    dist = np.linalg.norm(a + t[:, None] * d - xy, axis=1)
    k = int(np.argmin(dist))
    return k, float(dist[k])
