"""The geometry kernel shared by the rules (and by the replay video): angles, oriented boxes,
circles, polygons, segments. Boxes are ``(x_m, y_m, heading_rad, length_m, width_m)``; a segment
(2, 2) is two end points."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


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
