"""Outside route lanes: the share of the completed route driven off the drivable lanes."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sumodrive.harness.eval.criteria.events import Event, StepState
from sumodrive.harness.eval.criteria.geometry import nearest_segment, wrap_angle
from sumodrive.harness.maps.mapinfo import load_map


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
    return bool(abs(wrap_angle(heading_rad - lanes.heading_rad[k])) > math.radians(120.0))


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


class OutsideLanesRule:
    """Outside lanes, judged against the nearest drivable lane (never wrong-way inside junctions);
    no event per step: ``final_event`` carries the percentage once the episode ends.

    The nearest segment is searched among the segments near the ego (``NearSegments``): the same
    segment, at the same distance, as a search of them all."""

    def __init__(self, town: str, margin_m: float):
        self.map = load_map(town)
        m = self.map
        self.lanes = LaneSegments(m.seg_a, m.seg_b, m.seg_width_m, m.seg_lane)
        self.margin_m = margin_m
        self.tracker = OutsideLanesTracker()
        self.near = NearSegments(self.lanes.a, self.lanes.b)
        self._heading = self.lanes.heading_rad

    def update(self, step: StepState) -> list[Event]:
        # outside_lanes(step.xy, heading, lanes, margin, in_junction of the nearest segment)
        k, dist = self.near.nearest(step.xy)
        if dist > self.lanes.width_m[k] / 2 + self.margin_m:
            outside = True
        elif self.map.seg_internal[k]:
            outside = False
        else:
            outside = bool(abs(wrap_angle(step.ego.heading_rad - self._heading[k])) > math.radians(120.0))
        self.tracker.update(outside, step.progress.completed_m)
        return []

    def final_event(self, time_s: float, x_m: float, y_m: float) -> Event | None:
        return self.tracker.event(time_s, x_m, y_m)


class NearSegments:
    """``nearest_segment`` over segments (S, 2)-(S, 2), searching only those that can be nearest:
    taken at a point p0 where the nearest is d0 away, the segments within d0 + 2 ``keep_m`` of p0
    hold (in their order) every segment as near as the nearest one to any point within ``keep_m``
    of p0 (the distance to a segment changes no faster than the point moves)."""

    def __init__(self, a: np.ndarray, b: np.ndarray, keep_m: float = 5.0):
        self.a, self.b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        self.keep_m = keep_m
        self._at: np.ndarray | None = None
        self._sel = self._a = self._b = None

    def nearest(self, xy: np.ndarray) -> tuple[int, float]:
        xy = np.asarray(xy, dtype=float)
        if not len(self.a):
            raise ValueError("no segments")
        if self._at is None or math.hypot(xy[0] - self._at[0], xy[1] - self._at[1]) > self.keep_m:
            d = self.b - self.a
            t = np.clip(np.einsum("ij,ij->i", xy - self.a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0, 1)
            dist = np.linalg.norm(self.a + t[:, None] * d - xy, axis=1)
            self._sel = np.nonzero(dist <= dist.min() + 2.0 * self.keep_m + 0.1)[0]
            self._a, self._b = self.a[self._sel], self.b[self._sel]
            self._at = xy.copy()
        k, dist_k = nearest_segment(xy, self._a, self._b)
        return int(self._sel[k]), dist_k
