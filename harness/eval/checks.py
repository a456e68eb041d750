"""The checks of one evaluation episode: a list of rules, each ``update(step) -> events``.

``EpisodeChecks`` advances the route progress, hands every rule the same ``StepState``, collects
their events and decides when the episode ends (``metrics.md`` in ``docs/``):

* goal — RC = 100 (more than 99 % of the route passed and the ego's centre within the profile's
  goal radius of the final waypoint: 10 m Leaderboard, 2 m NoCrash);
* NoCrash: any collision ends the episode as ``Failed - Collision``; Leaderboard: collisions are
  charged and the route goes on;
* timeout (the suite's rule), agent blocked (< 0.1 m/s for more than 180 s), route deviation.
"""

from __future__ import annotations

import numpy as np

from sumodrive.harness.core.types import Snapshot
from sumodrive.harness.eval.criteria import COLLISION_TYPES, Event, RouteProgress
from sumodrive.harness.eval.criteria.collisions import CollisionRule
from sumodrive.harness.eval.criteria.events import StepState
from sumodrive.harness.eval.criteria.lanes import OutsideLanesRule
from sumodrive.harness.eval.criteria.red_lights import RedLightRule
from sumodrive.harness.eval.criteria.route import RouteDeviationRule
from sumodrive.harness.eval.criteria.stop_signs import StopSignRule
from sumodrive.harness.eval.criteria.termination import AgentBlockedRule, TimeoutRule
from sumodrive.harness.eval.profiles import ScoringProfile
from sumodrive.harness.maps.mapinfo import Route

TERMINAL_EVENTS = frozenset({"timeout", "agent_blocked", "route_deviation"})


class EpisodeChecks:
    """All criteria of one episode, updated once per step; ``finished`` once a rule ends it."""

    def __init__(self, town: str, route: Route, timeout_rule: str, profile: ScoringProfile, protocol: str):
        self.route = route
        self.protocol = protocol
        self.progress = RouteProgress(route.xy, goal_radius_m=profile.goal_radius(protocol))
        self.collisions = CollisionRule(town, profile.collisions)
        self.outside = OutsideLanesRule(town, profile.lane_margin_m)
        self.timeout = TimeoutRule(timeout_rule, route.length_m)
        # in this order: the order of the events a step charges
        self.rules = [
            self.collisions,
            RedLightRule(town, route),
            StopSignRule(town, route),
            self.outside,
            RouteDeviationRule(route.xy),
            AgentBlockedRule(profile.blocked_after_s),
            self.timeout,
        ]
        self.ends = TERMINAL_EVENTS | (frozenset(COLLISION_TYPES) if protocol == "nocrash" else frozenset())
        self.events: list[Event] = []
        self.finished = False
        self.goal_reached = False

    @property
    def timeout_s(self) -> float:
        return self.timeout.timeout_s

    @property
    def disagreements(self) -> list[tuple[float, str, str]]:
        return self.collisions.disagreements

    def update(self, time_s: float, ego, snapshot: Snapshot, sumo_contacts) -> None:
        xy = np.array([ego.x_m, ego.y_m])
        rc = self.progress.update(xy)
        step = StepState(time_s, ego, xy, snapshot, tuple(sumo_contacts), self.progress)
        new = [e for rule in self.rules for e in rule.update(step)]
        self.events += new
        if rc >= 100.0:
            self.goal_reached = True
        if self.goal_reached or any(e.type in self.ends for e in new):
            self.finished = True

    def add(self, events: list[Event]) -> None:
        """Events from outside the rules (a route's scenarios: started, ended, timed out); they do
        not end the episode."""
        self.events += events

    def final_events(self, time_s: float, ego) -> tuple[list[Event], float]:
        """The episode's events with the outside-lanes one appended, and the final RC."""
        events = list(self.events)
        ev = self.outside.final_event(time_s, ego.x_m, ego.y_m)
        if ev is not None:
            events.append(ev)
        return events, self.progress.route_completion_pct
