"""The termination rules that are not geometry: agent blocked and the route timeout."""

from __future__ import annotations

import numpy as np

from sumodrive.harness.core.config import TIMEOUT_RULES
from sumodrive.harness.core.rules import STOPPED_SPEED_MPS
from sumodrive.harness.eval.criteria.events import Event, StepState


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


class AgentBlockedRule:
    """``agent_blocked`` (``AgentBlockedTracker``) as a per-step rule."""

    def __init__(self, max_stopped_s: float):
        self.tracker = AgentBlockedTracker(max_stopped_s)

    def update(self, step: StepState) -> list[Event]:
        return self.tracker.update(step.time_s, step.ego.speed_mps, step.xy)


class TimeoutRule:
    """``timeout`` once the time allowed for the route (``route_timeout_s``) has passed short of
    the goal; fires every step after that (the episode ends at the first)."""

    def __init__(self, rule: str, route_length_m: float):
        self.rule = rule
        self.timeout_s = route_timeout_s(rule, route_length_m)

    def update(self, step: StepState) -> list[Event]:
        if step.time_s > self.timeout_s and step.progress.route_completion_pct < 100.0:
            return [Event(step.time_s, "timeout", float(step.xy[0]), float(step.xy[1]), "", self.timeout_s)]
        return []
