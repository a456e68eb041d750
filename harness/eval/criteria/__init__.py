"""Infraction criteria of the Leaderboard and NoCrash: one module per rule family.

Each criterion is a pure array function (what the tests call directly and what rescoring of a
recorded log runs) plus, where it needs memory across steps, a small tracker. The episode's
checks (``harness.eval.checks``) hold one *rule* per family — all with the same
``update(step) -> list[Event]`` — built on those trackers. Definitions: ``docs/metrics.md``; all
times are simulated seconds.

Shapes: ``xy`` (2,) metres; boxes ``(x_m, y_m, heading_rad, length_m, width_m)``; a segment (2, 2)
is two end points; headings are mathematical radians (0 = east, counter-clockwise).

* ``events``      the ``Event`` record and the event types
* ``geometry``    the shared kernel: angles, oriented boxes, circles, polygons, segments
* ``route``       route completion and route deviation
* ``collisions``  what the ego touches, and duplicate suppression
* ``red_lights``  the rear segment crossing a stop line on red
* ``stop_signs``  standing inside each stop zone
* ``lanes``       outside route lanes
* ``termination`` agent blocked and the route timeout
"""

from sumodrive.harness.core.config import TIMEOUT_RULES
from sumodrive.harness.core.rules import REAR_SEGMENT_TAIL_M, STOPPED_SPEED_MPS
from sumodrive.harness.eval.criteria.collisions import (
    VEHICLE_KINDS,
    CollisionSettings,
    CollisionTracker,
    LocalLayout,
    collision_type,
    ego_contacts,
    near_contacts,
    snapshot_contacts,
    static_layout,
)
from sumodrive.harness.eval.criteria.events import COLLISION_TYPES, EVENT_TYPES, SCENARIO_MARKS, Event
from sumodrive.harness.eval.criteria.geometry import (
    PolygonSet,
    box_corners,
    box_hits_circles,
    box_hits_polygons,
    in_convex_quad,
    nearest_segment,
    oriented_boxes_overlap,
    points_in_box,
    points_in_polygons,
    segments_intersect,
    wrap_angle,
)
from sumodrive.harness.eval.criteria.lanes import LaneSegments, NearSegments, OutsideLanesTracker, outside_lanes
from sumodrive.harness.eval.criteria.red_lights import (
    RedLightTracker,
    crossed_stop_line,
    rear_segment,
    red_light_violations,
)
from sumodrive.harness.eval.criteria.route import (
    RouteDeviationTracker,
    RouteProgress,
    advance_route_index,
    route_completion_from_trajectory,
    route_cumulative_m,
    route_forward,
)
from sumodrive.harness.eval.criteria.stop_signs import StopSignTracker, stop_zone
from sumodrive.harness.eval.criteria.termination import AgentBlockedTracker, route_timeout_s

__all__ = [
    "COLLISION_TYPES", "EVENT_TYPES", "SCENARIO_MARKS", "REAR_SEGMENT_TAIL_M", "STOPPED_SPEED_MPS", "TIMEOUT_RULES",
    "VEHICLE_KINDS",
    "AgentBlockedTracker", "CollisionSettings", "CollisionTracker", "Event", "LaneSegments", "LocalLayout",
    "NearSegments", "OutsideLanesTracker", "PolygonSet", "RedLightTracker", "RouteDeviationTracker", "RouteProgress",
    "StopSignTracker", "advance_route_index", "box_corners", "box_hits_circles", "box_hits_polygons",
    "collision_type", "crossed_stop_line", "ego_contacts", "in_convex_quad", "near_contacts", "nearest_segment",
    "oriented_boxes_overlap", "outside_lanes", "points_in_box", "points_in_polygons", "rear_segment",
    "red_light_violations", "route_completion_from_trajectory", "route_cumulative_m", "route_forward",
    "route_timeout_s", "segments_intersect", "snapshot_contacts", "static_layout", "stop_zone", "wrap_angle",
]  # fmt: skip
