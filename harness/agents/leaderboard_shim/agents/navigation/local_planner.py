"""``RoadOption``: the high-level command of a route point, as CARLA's planners label a route."""

from __future__ import annotations

from enum import IntEnum


class RoadOption(IntEnum):
    """CARLA's road options; the numbers are CARLA's (and sumodrive's CIL++ commands 1-6)."""

    VOID = -1
    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    LANEFOLLOW = 4
    CHANGELANELEFT = 5
    CHANGELANERIGHT = 6
