"""Scripted actors: people, bicycles and parked vehicles the harness moves itself, outside SUMO.

A scenario needs actors where SUMO's models cannot put them: a person stepping onto the road from
behind a parked van away from any crossing (SUMO's pedestrians keep to sidewalks, crossings and
walking areas), a cyclist crossing a road from the kerb, a van parked on the sidewalk as the
occluder. A ``ScriptedActor`` moves along its own polyline at the speed it is given (kinematic,
exact, deterministic) and the World adds it to every ``Snapshot`` like any other actor, so it is
rendered, seen by privileged agents and hit by the ego like one (``collision_pedestrian`` for a
person, ``collision_vehicle`` for a bicycle or a van). SUMO's own traffic does not see it: only the
ego is meant to meet it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sumodrive.harness.sim.traffic import PEDESTRIAN_SIZE, TYPE_SIZE

#: kinds a scripted actor can be, and the ``Snapshot`` list it appears in
PERSON, BICYCLE, VAN, CAR = "pedestrian", "bicycle", "van", "car"
ACTOR_KINDS = (PERSON, BICYCLE, VAN, CAR)
#: length, width, height [m]: the background traffic's sizes
ACTOR_SIZE = {PERSON: PEDESTRIAN_SIZE, BICYCLE: TYPE_SIZE["bicycle"], VAN: TYPE_SIZE["van"], CAR: TYPE_SIZE["car"]}
ACTOR_COLOR = {PERSON: (90, 60, 140), BICYCLE: (200, 60, 40), VAN: (235, 235, 230), CAR: (150, 20, 25)}


@dataclass
class ScriptedActor:
    """One actor on ``path`` ((K, 2) metres, K >= 2): at ``s_m`` along it, facing ``heading_rad``
    (None: the path's direction), moving at ``speed_mps`` towards ``target_mps`` with at most
    ``accel_mps2`` (0: at once); it stops at the path's end. ``z_m`` its ground height (a kerb)."""

    id: str
    kind: str
    path: np.ndarray
    s_m: float = 0.0
    speed_mps: float = 0.0
    target_mps: float = 0.0
    accel_mps2: float = 0.0
    heading_rad: float | None = None
    z_m: float = 0.0
    _cum: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if self.kind not in ACTOR_KINDS:
            raise ValueError(f"unknown actor kind {self.kind!r}; expected one of {ACTOR_KINDS}")
        self.path = np.asarray(self.path, float).reshape(-1, 2)
        if len(self.path) < 2:
            raise ValueError("a scripted actor's path needs two points at least")
        self._cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(self.path, axis=0).T))]

    @property
    def length_m(self) -> float:
        return float(self._cum[-1])

    @property
    def at_end(self) -> bool:
        return self.s_m >= self.length_m - 1e-9

    def step(self, dt_s: float) -> None:
        """Advance by ``dt_s``: the speed towards the target, then the position."""
        if self.accel_mps2 > 0:
            dv = self.target_mps - self.speed_mps
            self.speed_mps += max(-self.accel_mps2 * dt_s, min(self.accel_mps2 * dt_s, dv))
        else:
            self.speed_mps = self.target_mps
        self.s_m = min(self.s_m + max(self.speed_mps, 0.0) * dt_s, self.length_m)
        if self.at_end:
            self.speed_mps = self.target_mps = 0.0

    def pose(self) -> tuple[float, float, float]:
        """(x, y, heading) of its centre."""
        k = int(np.clip(np.searchsorted(self._cum, self.s_m, side="right") - 1, 0, len(self.path) - 2))
        a, b = self.path[k], self.path[k + 1]
        seg = max(self._cum[k + 1] - self._cum[k], 1e-9)
        t = (self.s_m - self._cum[k]) / seg
        x, y = a + t * (b - a)
        heading = math.atan2(b[1] - a[1], b[0] - a[0]) if self.heading_rad is None else self.heading_rad
        return float(x), float(y), float(heading)


def actor_arrays(actors: list[ScriptedActor], kinds: tuple[str, ...]):
    """Snapshot arrays of the actors of ``kinds``: ids, kinds, xyz (N, 3), heading, size (N, 3),
    speed, colour (N, 3) uint8."""
    chosen = [a for a in actors if a.kind in kinds]
    n = len(chosen)
    ids = np.asarray([a.id for a in chosen], dtype=object)
    types = np.asarray([a.kind for a in chosen], dtype=object)
    xyz = np.zeros((n, 3))
    heading = np.zeros(n)
    for i, a in enumerate(chosen):
        x, y, h = a.pose()
        xyz[i] = (x, y, a.z_m)
        heading[i] = h
    size = np.array([ACTOR_SIZE[a.kind] for a in chosen], float).reshape(-1, 3)
    speed = np.array([a.speed_mps for a in chosen], float)
    color = np.array([ACTOR_COLOR[a.kind] for a in chosen], np.uint8).reshape(-1, 3)
    return ids, types, xyz, heading, size, speed, color
