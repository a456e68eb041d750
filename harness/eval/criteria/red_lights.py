"""Red lights: the rear segment of the ego sweeping over a stop line while the link shows red."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from sumodrive.harness.core.rules import REAR_SEGMENT_TAIL_M
from sumodrive.harness.core.types import LightStates
from sumodrive.harness.eval.criteria.events import Event, StepState
from sumodrive.harness.eval.criteria.geometry import in_convex_quad, segments_intersect, wrap_angle
from sumodrive.harness.maps.mapinfo import Route, light_link_table, load_map
from sumodrive.harness.sim.world import EGO_LENGTH_M


def rear_segment(x_m: float, y_m: float, heading_rad: float, length_m: float, near_offset_m: float = 0.1) -> np.ndarray:
    """(2, 2) the ego's rear segment: from ``near_offset_m`` behind the centre to
    ``REAR_SEGMENT_TAIL_M`` behind the tail."""
    u = np.array([math.cos(heading_rad), math.sin(heading_rad)])
    c = np.array([x_m, y_m])
    return np.stack([c - near_offset_m * u, c - (length_m / 2 + REAR_SEGMENT_TAIL_M) * u])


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
    hit |= in_convex_quad(quad, lines[:, 0, :])  # a short line wholly inside the swept area
    return hit if given.ndim == 3 else bool(hit[0])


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
    along = np.abs(wrap_angle(heading_rad - np.asarray(lane_headings_rad, dtype=float))) < np.pi / 2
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


class RedLightRule:
    """Red lights on the route: the link of every junction the route enters through a light."""

    def __init__(self, town: str, route: Route):
        table = light_link_table(town)
        stop_lines = {sl.lane: sl for sl in load_map(town).stop_lines}
        self.lights = []  # (tls, link index, light id, stop line, lane heading)
        lanes = [str(x) for x in route.lane]
        for i in range(1, len(lanes)):
            if lanes[i].startswith(":") and not lanes[i - 1].startswith(":"):
                key = (lanes[i - 1], lanes[i])
                if key in table and lanes[i - 1] in stop_lines:
                    sl = stop_lines[lanes[i - 1]]
                    tls, link = table[key]
                    self.lights.append((tls, link, f"{tls}:{sl.lane}", sl.segment, sl.heading_rad))
        self.tracker = RedLightTracker()
        self._prev_rear: np.ndarray | None = None
        self.states = LightStates()
        self._ids = [x[2] for x in self.lights]
        self._lines = np.stack([x[3] for x in self.lights]).reshape(-1, 2, 2).astype(float) if self.lights else None
        self._heads = np.array([x[4] for x in self.lights], dtype=float)
        if self.lights:
            self._lo, self._hi = self._lines.min(axis=1), self._lines.max(axis=1)  # (L, 2) each line's box

    def update(self, step: StepState) -> list[Event]:
        e = step.ego
        rear = rear_segment(e.x_m, e.y_m, e.heading_rad, EGO_LENGTH_M)
        events: list[Event] = []
        if self._prev_rear is not None and self.lights:
            # only a stop line whose box meets the box of the area swept this step can be crossed
            swept = np.concatenate([self._prev_rear, rear])
            lo, hi = swept.min(axis=0) - _NEAR_SLACK_M, swept.max(axis=0) + _NEAR_SLACK_M
            near = np.nonzero(np.all((self._hi >= lo) & (self._lo <= hi), axis=1))[0]
            if len(near):
                lights = self.lights
                states = np.array([self.states.state(step.snapshot, lights[i][0], lights[i][1]) for i in near])
                events = self.tracker.update(
                    step.time_s, self._prev_rear, rear, e.heading_rad, [self._ids[i] for i in near],
                    self._lines[near], states, self._heads[near],
                )  # fmt: skip
        self._prev_rear = rear
        return events


_NEAR_SLACK_M = 0.5  # [m] the boxes are compared with this much room (touching lines count as crossed)
