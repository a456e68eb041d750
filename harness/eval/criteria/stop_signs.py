"""Stop signs: the ego must stand (< 0.1 m/s) at some point inside each stop zone it passes."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from sumodrive.harness.core.rules import STOPPED_SPEED_MPS
from sumodrive.harness.eval.criteria.events import Event, StepState
from sumodrive.harness.eval.criteria.geometry import PolygonSet, points_in_polygons
from sumodrive.harness.maps.mapinfo import Route, load_map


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


class StopSignRule:
    """The stop zones of the all-way-stop junctions the route enters."""

    def __init__(self, town: str, route: Route):
        route_lanes = {str(x) for x in route.lane}
        zones = [z for z in load_map(town).stop_zones if z.lane in route_lanes]
        self.tracker = StopSignTracker([f"{z.junction}:{z.lane}" for z in zones], [z.polygon for z in zones])

    def update(self, step: StepState) -> list[Event]:
        return self.tracker.update(step.time_s, step.xy, step.ego.speed_mps)
