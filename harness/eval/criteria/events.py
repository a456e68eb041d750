"""Events: what an episode's checks report, and ``StepState``: what every rule reads each step."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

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
    "scenario_timeout",
    "scenario_start",
    "scenario_end",
)
#: events that mark a route scenario's start and end (``other`` its type): no infraction
SCENARIO_MARKS = ("scenario_start", "scenario_end")


COLLISION_TYPES = ("collision_pedestrian", "collision_vehicle", "collision_layout")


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


@dataclass(frozen=True)
class StepState:
    """The state after one closed-loop step, as every rule's ``update(step)`` reads it.

    ``time_s`` the simulated time [s]; ``ego`` the ego's state (``x_m``, ``y_m``, ``heading_rad``,
    ``speed_mps``); ``xy`` (2,) its centre [m]; ``snapshot`` the world's ``Snapshot``;
    ``sumo_contacts`` SUMO's own collision reports for the ego, (other id, SUMO type);
    ``progress`` the route progress, already advanced to this step (``RouteProgress``)."""

    time_s: float
    ego: Any
    xy: np.ndarray
    snapshot: Any
    sumo_contacts: tuple
    progress: Any
