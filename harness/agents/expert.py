"""The privileged rule-based expert driver.

It sees ground truth (``Sensors(privileged=True)``, no cameras): the snapshot, the planned route and
the ego's facts (``harness.core.types.EgoFacts``). Each step it

1. tracks the route with pure pursuit from the rear axle (the route already blends lane changes);
2. builds a target speed as the minimum of: the lane speed limit and curvature limit ahead
   (reachable with comfortable braking), the safe speed behind the vehicle ahead on the route
   corridor (gap keeping), a stop before pedestrians in or entering the path, a stop at the stop
   line for red lights and for yellow ones it can stop for comfortably, a full stop at stop signs,
   and a stop before junctions where it must yield and traffic conflicts;
3. turns the target speed into throttle / brake with a PI controller on top of the inverse of the
   ego's longitudinal model.

It never injects noise: its control is the clean label.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from sumodrive.harness.core.rules import REAR_SEGMENT_TAIL_M
from sumodrive.harness.core.types import Control, EgoFacts, EpisodeInfo, LightStates, Observation, Sensors
from sumodrive.harness.maps.mapinfo import MapInfo, Route, light_link_table, load_map
from sumodrive.harness.sim.dynamics import GRAVITY_MPS2, VehicleParams


@dataclass(frozen=True)
class ExpertParams:
    lookahead_min_m: float = 3.5  # [m] pure-pursuit lookahead at rest
    lookahead_per_speed_s: float = 0.45  # [s] lookahead grows with speed
    lateral_accel_mps2: float = 2.5  # [m/s^2] curvature speed limit
    comfort_decel_mps2: float = 2.5  # [m/s^2] speed-profile and yellow-light braking
    obstacle_decel_mps2: float = 3.5  # [m/s^2] braking assumed behind obstacles
    hard_decel_mps2: float = 6.0  # [m/s^2] braking for a yellow light the ego could not clear in time
    yellow_s: float = 3.0  # [s] yellow duration assumed (the towns' netconvert --tls.yellow.time)
    stop_margin_m: float = 1.2  # [m] front bumper stops this far before a stop line
    min_gap_m: float = 3.0  # [m] standstill gap to the vehicle ahead
    time_gap_s: float = 1.0  # [s] time gap to the vehicle ahead
    corridor_half_width_m: float = 1.6  # [m] a vehicle point this close to the route is in the path
    pedestrian_half_width_m: float = 1.7  # [m] pedestrians: wider corridor
    standing_half_width_m: float = 1.35  # [m] a pedestrian standing still blocks only this close to the path
    turn_inside_m: float = 0.3  # [m] ... and, in a turn, this much farther on its inside
    pedestrian_horizon_s: float = 3.0  # [s] pedestrian prediction horizon
    pedestrian_gap_m: float = 3.0  # [m] stop this far before a pedestrian's path point
    pedestrian_box_m: float = 7.0  # [m] pedestrians this far straight ahead of the bumper are in the path
    pedestrian_box_margin_m: float = 0.45  # [m] ... and this much wider than the ego's half width
    vehicle_box_m: float = 3.0  # [m] vehicle points this far straight ahead of the bumper are in the path
    vehicle_box_margin_m: float = 0.2  # [m] ... and this much wider than the ego's half width
    vehicle_box_gap_m: float = 1.0  # [m] standstill gap to such a point
    perception_m: float = 45.0  # [m] vehicles and pedestrians farther than this are ignored
    yield_horizon_s: float = 4.0  # [s] a foe reaching the junction within this is a conflict
    foe_accel_mps2: float = 2.0  # [m/s^2] foes are predicted to speed up at this rate ...
    foe_max_mps: float = 14.0  # [m/s] ... up to this speed, once they move at least
    foe_accel_from_mps: float = 1.0  # [m/s] this fast
    yield_look_m: float = 25.0  # [m] junction entries nearer than this are checked for yielding
    conflict_distance_m: float = 2.5  # [m] a foe's predicted centre this close to the junction path conflicts
    foe_footprint_m: float = 1.6  # [m] a foe's footprint point this close to the junction path conflicts now
    exit_clear_m: float = 8.0  # [m] the path this far past a junction must be free before entering
    stop_sign_wait_s: float = 1.0  # [s] standstill time at a stop sign before going
    allway_near_m: float = 2.0  # [m] at an all-way stop, only foes this close to the junction conflict
    kp: float = 2.5  # [1/s] speed controller
    ki: float = 0.3  # [1/s^2]
    max_accel_mps2: float = 3.0  # [m/s^2]


# ------------------------------------------------------------------ static route facts


@dataclass(frozen=True)
class JunctionCrossing:
    """Where the route crosses a junction: waypoints ``entry``..``exit`` are internal lanes,
    ``s_entry_m`` the route distance of the stop line; ``tls``/``link_index`` if signalled;
    ``s_wait_m`` the route distance of SUMO's internal junction on the way through (where a
    turn across oncoming traffic waits inside the junction: the start of the via lane's successor
    internal lane), or None."""

    junction: str
    entry: int
    exit: int
    s_entry_m: float
    in_lane: str
    via: str
    tls: str
    link_index: int
    stop_sign: bool
    s_wait_m: float | None = None


def junction_of(internal_lane: str) -> str:
    """``:j10_3_0`` -> ``j10``."""
    return internal_lane[1:].rsplit("_", 2)[0]


def route_crossings(town: str, route: Route) -> tuple[JunctionCrossing, ...]:
    """Every junction the route crosses, in order."""
    mapinfo = load_map(town)
    table = light_link_table(town)
    stop_sign_lanes = {z.lane for z in mapinfo.stop_zones}
    lanes = [str(x) for x in route.lane]
    internal = np.array([x.startswith(":") for x in lanes])
    cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(route.xy, axis=0).T))]
    out = []
    i = 1
    while i < len(lanes):
        if internal[i] and not internal[i - 1]:
            j = i
            while j + 1 < len(lanes) and internal[j + 1]:
                j += 1
            in_lane, via = lanes[i - 1], lanes[i]
            tls, link = table.get((in_lane, via), ("", -1))
            # the stop line is the end of the incoming lane: halfway between the two waypoints
            s_entry = 0.5 * (cum[i - 1] + cum[i])
            second = [k for k in range(i, j + 1) if lanes[k] != via]
            s_wait = 0.5 * (cum[second[0] - 1] + cum[second[0]]) if second else None
            out.append(JunctionCrossing(junction_of(via), i, j, s_entry, in_lane, via, tls, link,
                                        in_lane in stop_sign_lanes, s_wait))  # fmt: skip
            i = j + 1
        else:
            i += 1
    return tuple(out)


def route_curvature(route: Route) -> np.ndarray:
    """(N,) curvature magnitude at each waypoint [1/m]: the heading change over 4 m, the largest
    of each waypoint and its neighbours."""
    h = np.unwrap(route.heading)
    n = len(h)
    kappa = np.zeros(n)
    if n > 4:
        kappa[2:-2] = np.abs(h[4:] - h[:-4]) / 4.0  # [1/m] heading change over 4 m
    return np.maximum.reduce([kappa, np.roll(kappa, 1), np.roll(kappa, -1)])


def route_turn_sign(route: Route) -> np.ndarray:
    """(N,) +1 where the route turns left, -1 where it turns right, 0 where straight: the sign of
    the heading change over 4 m, as ``route_curvature`` measures it."""
    h = np.unwrap(route.heading)
    sign = np.zeros(len(h))
    if len(h) > 4:
        dh = h[4:] - h[:-4]
        sign[2:-2] = np.where(np.abs(dh) > 1e-3, np.sign(dh), 0.0)
    return sign


def route_speed_limits(mapinfo: MapInfo, route: Route, lateral_accel_mps2: float) -> np.ndarray:
    """(N,) allowed speed at each waypoint: the lane's limit and the curvature limit [m/s]."""
    lane_limit = np.array([mapinfo.lane(str(x)).speed_mps for x in route.lane])
    curve = np.sqrt(lateral_accel_mps2 / np.maximum(route_curvature(route), 1e-6))
    return np.minimum(lane_limit, curve)


def swept_overhang_m(kappa: np.ndarray, vehicle: VehicleParams) -> np.ndarray:
    """How far the outer front corner of a car turning with curvature ``kappa`` swings out beyond
    its half width [m]: the corner sits ``front`` (rear axle to bumper) ahead of the rear axle, so
    its turning radius is hypot(R + w/2, front) for a rear-axle radius R."""
    half_w = vehicle.width_m / 2.0
    front = vehicle.rear_axle_to_centre_m + vehicle.length_m / 2.0
    radius = 1.0 / np.maximum(kappa, 1e-4) + half_w
    return np.hypot(radius, front) - radius


# ------------------------------------------------------------------ the expert


class ExpertAgent:
    """Privileged rule-based driver (see the module docstring)."""

    name = "expert"
    weather_independent = True  # no cameras, never reads info.weather: the runner shares episodes

    def __init__(self, params: ExpertParams | None = None, vehicle: VehicleParams | None = None):
        self.p = params or ExpertParams()
        self.vehicle = vehicle or VehicleParams()
        self._info: EpisodeInfo | None = None
        self._route: Route | None = None

    def sensors(self) -> Sensors:
        return Sensors(cameras=(), modalities=frozenset(), privileged=True)

    def reset(self, info: EpisodeInfo) -> None:
        self._info = info
        self._route = None
        self._index = 0
        self._integral = 0.0
        self._stop_done: set[str] = set()
        self._stopped_since: float | None = None
        self._yellow_go: set[str] = set()
        self._yellow_stop: set[str] = set()
        self._yields: dict[str, bool] = {}  # crossing key -> must the ego yield there (seen on approach)
        self.last_reason = ""
        self.last_conflict = ""  # the last junction conflict found (for debugging)
        self.last_junction = ""  # what the junction rule last waited for (for debugging)

    # -------------------------------------------------------------- per-episode precomputation
    def _prepare(self, route: Route) -> None:
        self._route = route
        self._map = load_map(self._info.town)
        self._cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(route.xy, axis=0).T))]
        self._vlim = route_speed_limits(self._map, route, self.p.lateral_accel_mps2)
        # the corridor a moving pedestrian must keep out of widens in turns, where the outer front
        # corner swings out (town02 busy route 9: a person 2.0 m beside a left turn's path was hit)
        self._sweep = swept_overhang_m(route_curvature(route), self.vehicle)
        self._turn_sign = route_turn_sign(route)
        self._crossings = route_crossings(self._info.town, route)
        self._junction_poly = {j.id: j for j in self._map.junctions}
        self._allway = {j.id: shapely.Polygon(j.polygon) for j in self._map.junctions if j.type == "allway_stop"}
        self._lights = LightStates()

    # -------------------------------------------------------------- act
    def act(self, obs: Observation) -> Control:
        route, ego, snap = obs.route, obs.ego, obs.snapshot
        if route is None or ego is None or snap is None:
            raise ValueError("the expert is privileged: it needs obs.route, obs.ego and obs.snapshot")
        if self._route is not route:
            self._prepare(route)
        assert isinstance(ego, EgoFacts)
        xy = np.array([ego.x_m, ego.y_m])
        self._index = self._nearest_index(xy)
        u = np.array([math.cos(ego.heading_rad), math.sin(ego.heading_rad)])
        s_centre = self._cum[self._index] + float(np.dot(xy - route.xy[self._index], self._fwd(self._index)))
        s_front = s_centre + self.vehicle.length_m / 2.0

        steer = self._steer(xy, u, ego.heading_rad, s_centre, ego.speed_mps)
        v = ego.speed_mps
        limits = {"route": self._profile_speed(s_front)}
        limits["vehicle"] = self._vehicle_speed(snap, s_front, v, ego)
        limits["pedestrian"] = self._pedestrian_speed(snap, s_front, ego)
        limits["junction"] = self._junction_speed(obs, ego, snap, s_front, s_centre, v)
        reason = min(limits, key=limits.get)
        self.last_reason = reason
        return self._speed_control(limits[reason], v, obs.time_s, steer)

    # -------------------------------------------------------------- geometry helpers
    def _fwd(self, i: int) -> np.ndarray:
        h = self._route.heading[i]
        return np.array([math.cos(h), math.sin(h)])

    def _nearest_index(self, xy: np.ndarray) -> int:
        lo = max(0, self._index - 3)
        hi = min(len(self._route.xy), self._index + 20)
        d = np.hypot(*(self._route.xy[lo:hi] - xy).T)
        return lo + int(np.argmin(d))

    def _point_at(self, s_m: float) -> np.ndarray:
        xy = self._route.xy
        s = _clip(float(s_m), 0.0, float(self._cum[-1]))
        return np.array([np.interp(s, self._cum, xy[:, 0]), np.interp(s, self._cum, xy[:, 1])])

    def _steer(self, xy, u, heading, s_centre, v) -> float:
        veh = self.vehicle
        rear = xy - u * veh.rear_axle_to_centre_m
        lookahead = self.p.lookahead_min_m + self.p.lookahead_per_speed_s * v
        s_rear = s_centre - veh.rear_axle_to_centre_m
        target = self._point_at(s_rear + lookahead)
        if s_rear + lookahead > self._cum[-1]:  # past the end: extend along the last heading
            target = target + self._fwd(len(self._cum) - 1) * (s_rear + lookahead - self._cum[-1])
        d = target - rear
        alpha = math.atan2(d[1], d[0]) - heading
        alpha = (alpha + math.pi) % (2 * math.pi) - math.pi
        ld = max(math.hypot(*d), 1e-3)
        wheel = math.atan2(2.0 * veh.wheelbase_m * math.sin(alpha), ld)  # positive = left
        return _clip(-wheel / veh.max_steer_rad, -1.0, 1.0)

    def _route_coords(self, pts: np.ndarray, lo: int, hi: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Nearest waypoint in [lo, hi) of each point (K, 2): (index, route distance s, lateral)."""
        wp = self._route.xy[lo:hi]
        d = np.hypot(pts[:, None, 0] - wp[None, :, 0], pts[:, None, 1] - wp[None, :, 1])  # (K, W)
        k = np.argmin(d, axis=1)
        idx = lo + k
        h = self._route.heading[idx]
        rel = pts - self._route.xy[idx]
        along = rel[:, 0] * np.cos(h) + rel[:, 1] * np.sin(h)
        lateral = np.abs(-rel[:, 0] * np.sin(h) + rel[:, 1] * np.cos(h))
        lateral = np.where(np.abs(along) > 1.5, d[np.arange(len(k)), k], lateral)  # beyond the ends
        return idx, self._cum[idx] + along, lateral

    def _turn_widening(self, pts: np.ndarray, idx: np.ndarray, inside_m: float) -> np.ndarray:
        """How much wider than on a straight the path is at points ``pts`` (nearest waypoints ``idx``)
        [m]: in a turn, on its outside as far as the outer front corner swings out there, on its
        inside ``inside_m``; nothing on a straight. (For standing people; for vehicles the same
        widening made the ego wait behind cars standing in the next lane beside a turn -- town01
        dense route 7 seed 2: 85 s -- and the corridor stays 1.6 m.)"""
        rel = pts - self._route.xy[idx]
        h = self._route.heading[idx]
        turn = self._turn_sign[idx]
        outside = (-rel[:, 0] * np.sin(h) + rel[:, 1] * np.cos(h)) * turn < 0.0
        return np.where(turn != 0.0, np.where(outside, self._sweep[idx], inside_m), 0.0)

    def _ahead_waypoints(self, lo: int, hi: int, s_min_m: float) -> np.ndarray:
        """The waypoints in [lo, hi) at route distance above ``s_min_m``."""
        return self._route.xy[max(lo, int(np.searchsorted(self._cum, s_min_m, side="right"))) : hi]

    # -------------------------------------------------------------- speed limits
    def _profile_speed(self, s_front: float) -> float:
        """Speed limit and curves ahead, reachable with comfortable braking; a stop at the goal."""
        b = self.p.comfort_decel_mps2
        i0 = max(0, self._index - 2)
        i1 = min(len(self._cum), self._index + 60)
        ds = np.maximum(self._cum[i0:i1] - s_front, 0.0)
        allowed = np.sqrt(self._vlim[i0:i1] ** 2 + 2.0 * b * ds)
        goal_gap = self._cum[-1] + 3.0 - s_front  # drive a little past the goal waypoint
        return float(min(allowed.min(), math.sqrt(2.0 * b * max(goal_gap, 0.0))))

    def _time_to_reach(self, s_front: float, s_target: float, v: float) -> float:
        """Seconds until the front bumper is at ``s_target`` if the ego keeps its speed ``v`` but
        slows for the speed profile ahead (with comfortable braking, as ``_profile_speed``)."""
        b = self.p.comfort_decel_mps2
        k0 = max(0, self._index)
        k1 = min(len(self._cum), int(np.searchsorted(self._cum, s_target)) + 2)
        s = self._cum[k0:k1]
        lim = self._vlim[k0:k1] ** 2 + 2.0 * b * s  # the braking curve for each limit, in v² + 2bs
        allowed = np.sqrt(np.maximum(np.minimum.accumulate(lim[::-1])[::-1] - 2.0 * b * s, 0.0))
        speed = np.maximum(np.minimum(allowed, v), 0.5)
        ds = np.diff(np.clip(s, s_front, s_target), prepend=s_front)
        return float(np.sum(ds / speed))

    def _safe_speed(self, gap_m: float, lead_speed_mps: float, own_speed_mps: float, standstill_m: float,
                    time_gap_s: float) -> float:  # fmt: skip
        """Speed from which the ego can still stop behind an obstacle ``gap_m`` ahead that itself
        brakes to a halt."""
        b = self.p.obstacle_decel_mps2
        d = gap_m - standstill_m - time_gap_s * own_speed_mps + lead_speed_mps**2 / (2.0 * b)
        return math.sqrt(max(0.0, 2.0 * b * d))

    def _vehicle_speed(self, snap, s_front: float, v: float, ego: EgoFacts) -> float:
        """The safe speed behind the nearest vehicle point in the corridor around the route, or in
        the box straight ahead of the ego's bumper: stopped in a turn (for a pedestrian) with its
        heading lagging the route's, the ego points out of the curve, and a car standing beside
        the corridor there is in front of its corner (town02 busy routes 9 and 24, unseen seeds:
        1.6 m from the route, 0.5 m ahead of the bumper; the ego drove into it on moving off)."""
        if not len(snap.vehicle_ids):
            return math.inf
        xy = self._route.xy
        near = np.hypot(*(snap.vehicle_xyz[:, :2] - xy[self._index]).T) < self.p.perception_m
        if not near.any():
            return math.inf
        lo, hi = max(0, self._index - 3), min(len(xy), self._index + int(self.p.perception_m) + 5)
        # only a vehicle with a footprint point in the corridor and not behind counts: that point
        # is within hypot(1.5 m (``_route_coords``' end zone), the half width) of its nearest
        # waypoint, which lies at most max(1.5 m, the half width) behind the point's route distance
        ks = np.nonzero(near)[0]
        half = self.p.corridor_half_width_m
        wp = self._ahead_waypoints(lo, hi, s_front - 3.5 - max(1.5, half) - _SLACK_M)
        cand = _rect_dist2(wp, snap.vehicle_xyz[ks, :2], snap.vehicle_heading[ks], snap.vehicle_size[ks, :2])
        best = math.inf
        u = np.array([math.cos(ego.heading_rad), math.sin(ego.heading_rad)])
        for k in ks[cand < (math.hypot(1.5, half) + _SLACK_M) ** 2]:
            pts = _footprint_points(snap.vehicle_xyz[k, :2], snap.vehicle_heading[k], snap.vehicle_size[k, :2])
            idx, s, lat = self._route_coords(pts, lo, hi)
            # a car cutting in beside the ego's front counts from 3.5 m behind the bumper; one going
            # the ego's way with its centre behind the ego's only ahead of the bumper: SUMO's cars
            # that changed lanes into the ego's side stood there with the ego as their leader, and
            # the ego waited for them (leaderboard-town05 route 9 seed 21, route 5 seed 22: agent
            # blocked)
            behind = (
                float((snap.vehicle_xyz[k, :2] - (ego.x_m, ego.y_m)) @ u) < 0.0
                and math.cos(snap.vehicle_heading[k] - ego.heading_rad) > _SAME_WAY_COS
            )
            inside = (lat < self.p.corridor_half_width_m) & (s > (s_front if behind else s_front - 3.5))
            if not inside.any():
                continue
            gap = float(np.min(s[inside])) - s_front
            rel = snap.vehicle_heading[k] - self._route.heading[idx[inside][0]]
            lead_v = max(0.0, float(snap.vehicle_speed[k]) * math.cos(rel))
            best = min(best, self._safe_speed(max(gap, 0.0), lead_v, v, self.p.min_gap_m, self.p.time_gap_s))
        n = np.array([-u[1], u[0]])
        front, half_w = self.vehicle.length_m / 2.0, self.vehicle.width_m / 2.0 + self.p.vehicle_box_margin_m
        reach = front + self.p.vehicle_box_m + math.hypot(half_w, 1.0)
        for k in ks[np.hypot(*(snap.vehicle_xyz[ks, :2] - (ego.x_m, ego.y_m)).T) < reach + snap.vehicle_size[ks, 0]]:
            rel = _footprint_points(snap.vehicle_xyz[k, :2], snap.vehicle_heading[k], snap.vehicle_size[k, :2])
            rel = rel - (ego.x_m, ego.y_m)
            ahead = rel @ u - front
            in_box = (ahead > -0.5) & (ahead < self.p.vehicle_box_m) & (np.abs(rel @ n) < half_w)
            if in_box.any():
                lead_v = max(0.0, float(snap.vehicle_speed[k]) * math.cos(snap.vehicle_heading[k] - ego.heading_rad))
                gap = max(float(np.min(ahead[in_box])), 0.0)
                best = min(best, self._safe_speed(gap, lead_v, v, self.p.vehicle_box_gap_m, 0.0))
        return best

    def _pedestrian_speed(self, snap, s_front: float, ego: EgoFacts) -> float:
        """A stop ``pedestrian_gap_m`` before the first pedestrian point (now and predicted at
        constant velocity) that is in the path: within the corridor around the route, widened by
        how far the outer front corner swings out in the turns between here and there, or in the
        box straight ahead of the ego's bumper (while it lags a turn, it points out of the curve)."""
        if not len(snap.pedestrian_ids):
            return math.inf
        xy = self._route.xy
        pos = snap.pedestrian_xyz[:, :2]
        near = np.hypot(*(pos - xy[self._index]).T) < self.p.perception_m
        if not near.any():
            return math.inf
        lo, hi = max(0, self._index - 3), min(len(xy), self._index + int(self.p.perception_m) + 5)
        sweep = np.maximum.accumulate(self._sweep[self._index : hi])  # the widest turn from here on
        times = np.arange(0.0, self.p.pedestrian_horizon_s + 1e-9, 0.5)
        u = np.array([math.cos(ego.heading_rad), math.sin(ego.heading_rad)])
        n = np.array([-u[1], u[0]])
        front = self.vehicle.length_m / 2.0
        box_half_w = self.vehicle.width_m / 2.0 + self.p.pedestrian_box_margin_m
        # only a pedestrian whose points (on the segment from where it is to where it would be at
        # the horizon) can come into the corridor and not behind (as for vehicles, ``_vehicle_speed``)
        # or into the box ahead of the bumper counts
        ks = np.nonzero(near)[0]
        widest = max(
            self.p.pedestrian_half_width_m + float(sweep[-1]),
            self.p.standing_half_width_m + max(float(np.max(self._sweep[lo:hi], initial=0.0)), self.p.turn_inside_m),
        )
        h_k, reach = snap.pedestrian_heading[ks], times[-1] * snap.pedestrian_speed[ks]
        a = pos[ks]
        b = a + reach[:, None] * np.stack([np.cos(h_k), np.sin(h_k)], 1)
        wp = self._ahead_waypoints(lo, hi, s_front - 2.0 - max(1.5, widest) - _SLACK_M)
        could = _segment_dist2(wp, a, b) < (math.hypot(1.5, widest) + _SLACK_M) ** 2
        fa, fb = (a - (ego.x_m, ego.y_m)) @ u, (b - (ego.x_m, ego.y_m)) @ u
        la, lb = (a - (ego.x_m, ego.y_m)) @ n, (b - (ego.x_m, ego.y_m)) @ n
        could |= (
            (np.maximum(fa, fb) > front - 0.5 - _SLACK_M)
            & (np.minimum(fa, fb) < front + self.p.pedestrian_box_m + _SLACK_M)
            & (np.maximum(la, lb) > -box_half_w - _SLACK_M)
            & (np.minimum(la, lb) < box_half_w + _SLACK_M)
        )
        best = math.inf
        for k in ks[could]:
            h, sp = snap.pedestrian_heading[k], snap.pedestrian_speed[k]
            vel = sp * np.array([math.cos(h), math.sin(h)])
            pts = pos[k] + times[:, None] * vel
            idx, s, lat = self._route_coords(pts, lo, hi)
            moving = sp > 0.2
            if moving:
                half = self.p.pedestrian_half_width_m + sweep[np.clip(idx - self._index, 0, len(sweep) - 1)]
            else:  # someone standing (often waiting for the ego to clear a crossing) beside the path;
                # in a turn, wider: on the outside by as far as the outer front corner swings out, on
                # the inside by ``turn_inside_m`` (the body cuts inside the path there; town02 busy
                # route 15 seed 0: a person standing on the corner 1.35 m right of a right turn's
                # path was hit by the right front corner)
                half = self.p.standing_half_width_m + self._turn_widening(pts, idx, self.p.turn_inside_m)
            inside = (lat < half) & (s > s_front - 2.0)
            if inside.any():
                gap = float(np.min(s[inside])) - s_front - self.p.pedestrian_gap_m
                best = min(best, math.sqrt(2.0 * self.p.obstacle_decel_mps2 * max(gap, 0.0)))
            rel = pts - (ego.x_m, ego.y_m)
            ahead = rel @ u - front
            in_box = (ahead > -0.5) & (ahead < self.p.pedestrian_box_m) & (np.abs(rel @ n) < box_half_w)
            if in_box.any():
                gap = float(np.min(ahead[in_box])) - self.p.pedestrian_gap_m
                best = min(best, math.sqrt(2.0 * self.p.obstacle_decel_mps2 * max(gap, 0.0)))
        return best

    def _junction_speed(self, obs, ego: EgoFacts, snap, s_front: float, s_centre: float, v: float) -> float:
        best = math.inf
        for c in self._crossings:
            gap = c.s_entry_m - s_front - self.p.stop_margin_m
            key = f"{c.in_lane}>{c.via}"
            inside = s_front > c.s_entry_m + 0.5
            tail_short = s_front - self.vehicle.length_m - REAR_SEGMENT_TAIL_M < c.s_entry_m
            if inside and tail_short and c.tls and v < 2.0 and self._lights.state(snap, c.tls, c.link_index) in "rRuyY":
                # stopped just past the line (for a pedestrian) when the light turned yellow or red: moving
                # on would still run it (the red-light rule looks at the tail), so wait for green
                best = 0.0
                self.last_junction = f"{c.junction}: past the line, light not green"
                continue
            if inside:
                # past the stop line: only a turn that may wait at SUMO's internal junction (a
                # permissive turn across oncoming traffic) still yields, until it passes that point
                s_hold = self._hold_point(c)
                if s_hold is None or s_front > s_hold + 0.5 or not self._yields.get(key, False):
                    continue
                wait_gap = s_hold - s_front - 0.5
                if self._conflict(c, snap, from_wait=True):
                    best = min(best, math.sqrt(2.0 * self.p.obstacle_decel_mps2 * max(wait_gap, 0.0)))
                    self.last_junction = f"{c.junction}: yield at the wait point ({self.last_conflict})"
                continue
            if gap > 60.0:
                continue  # far away
            stop = math.sqrt(2.0 * self.p.comfort_decel_mps2 * max(gap, 0.0))
            if c.tls:
                state = self._lights.state(snap, c.tls, c.link_index)
                if state in "rRu":
                    best = min(best, stop)
                    self.last_junction = f"{c.junction}: light {state}"
                    continue
                if state in "yY":
                    # decided once, when the yellow is first seen: stop if that is possible with
                    # firm braking; later steps keep the decision (the speed controller lags the
                    # braking curve, so re-deciding each step would turn every stop into a go)
                    # ... and, where it cannot, whether the tail would still be short of the line
                    # when the light turns red (slowing for a turn after the line, leaderboard-town05
                    # route 5: a red light every seed): then it stops with hard braking if it can
                    if key not in self._yellow_go and key not in self._yellow_stop:
                        room = max(gap, 0.0) + 0.5
                        can_stop = v * v / (2.0 * self.p.obstacle_decel_mps2) <= room
                        if not can_stop and v * v / (2.0 * self.p.hard_decel_mps2) <= room:
                            tail_clear = c.s_entry_m + self.vehicle.length_m + REAR_SEGMENT_TAIL_M
                            can_stop = self._time_to_reach(s_front, tail_clear, v) > self.p.yellow_s - 0.3
                        (self._yellow_stop if can_stop else self._yellow_go).add(key)
                    if key in self._yellow_stop:
                        best = min(best, stop)  # below the speed: the controller brakes as hard as it needs
                        self.last_junction = f"{c.junction}: light {state}, stopping"
                        continue
                else:
                    self._yellow_stop.discard(key)
            if c.stop_sign and key not in self._stop_done:
                best = min(best, stop)
                self.last_junction = f"{c.junction}: stop sign"
                in_zone = 0.0 <= c.s_entry_m - s_centre <= 8.0
                if in_zone and v < 0.05:
                    if self._stopped_since is None:
                        self._stopped_since = obs.time_s
                    if obs.time_s - self._stopped_since >= self.p.stop_sign_wait_s:
                        self._stop_done.add(key)
                        self._stopped_since = None
                else:
                    self._stopped_since = None
                continue
            if gap < self.p.yield_look_m:
                must_yield = self._must_yield(c, ego, key)
                if self._exit_blocked(c, snap):
                    best = min(best, stop)
                    self.last_junction = f"{c.junction}: exit blocked by a pedestrian"
                elif must_yield and self._conflict(c, snap):
                    s_hold = self._hold_point(c)
                    if c.tls and s_hold is not None and not self._conflict(c, snap, from_wait=False, to_wait=True):
                        # a permissive turn on green: drive in to the internal junction and wait there
                        # (as SUMO's drivers do; waiting at the stop line for a gap in a steady
                        # oncoming stream took whole green phases)
                        wait_gap = s_hold - s_front - 0.5
                        best = min(best, math.sqrt(2.0 * self.p.comfort_decel_mps2 * max(wait_gap, 0.0)))
                        self.last_junction = f"{c.junction}: drive in to the wait point ({self.last_conflict})"
                    else:
                        best = min(best, stop)
                        self.last_junction = f"{c.junction}: yield at the line ({self.last_conflict})"
        return best

    def _exit_blocked(self, c: JunctionCrossing, snap) -> bool:
        """Do not enter a junction that the ego could not leave: a pedestrian on (or about to step
        onto) the path through it or just after it."""
        if not len(snap.pedestrian_ids):
            return False
        lo, hi = c.entry, min(len(self._route.xy), c.exit + 1 + int(self.p.exit_clear_m))
        path = self._route.xy[lo:hi]
        pos = snap.pedestrian_xyz[:, :2]
        near = np.hypot(*(pos - path[len(path) // 2]).T) < 30.0
        times = np.arange(0.0, self.p.pedestrian_horizon_s + 1e-9, 0.5)
        ks = np.nonzero(near)[0]
        # only one whose points (within its speed x the horizon of where it is) can come that close
        reach = (
            max(self.p.pedestrian_half_width_m, self.p.standing_half_width_m) + times[-1] * snap.pedestrian_speed[ks]
        )
        reach += _SLACK_M
        for k in ks[_min_dist2(pos[ks], path) < reach * reach]:
            h, sp = snap.pedestrian_heading[k], snap.pedestrian_speed[k]
            pts = pos[k] + times[:, None] * (sp * np.array([math.cos(h), math.sin(h)]))
            d = np.hypot(pts[:, None, 0] - path[None, :, 0], pts[:, None, 1] - path[None, :, 1])
            if d.min() < (self.p.pedestrian_half_width_m if sp > 0.2 else self.p.standing_half_width_m):
                return True
        return False

    def _hold_point(self, c: JunctionCrossing) -> float | None:
        """Where a turn waiting inside the junction stops its front bumper: SUMO's internal junction,
        or farther where that leaves the tail (and the metre behind it, as the red-light rule
        counts: ``harness.eval.criteria.rear_segment``) short of the stop line (moving on after the
        light turned red would run it); None where the route has no internal junction there."""
        if c.s_wait_m is None:
            return None
        return max(c.s_wait_m, c.s_entry_m + self.vehicle.length_m + REAR_SEGMENT_TAIL_M + 0.6)

    def _must_yield(self, c: JunctionCrossing, ego: EgoFacts, key: str) -> bool:
        """SUMO's view of the link where the route enters the junction (remembered: SUMO stops
        listing it once the front bumper is on it); without it, the junction type."""
        if c.stop_sign:
            return True
        for link in ego.next_links:
            if link.via == c.via:
                self._yields[key] = (not link.has_priority) or link.state in "gm"
                return self._yields[key]
        if key in self._yields:
            return self._yields[key]
        junction = self._junction_poly.get(c.junction)
        return junction is not None and junction.type != "traffic_light"

    def _conflict(self, c: JunctionCrossing, snap, from_wait: bool = False, to_wait: bool = False) -> bool:
        """A vehicle from another direction whose footprint is on the route's path through the
        junction, or whose prediction (within ``yield_horizon_s``, speeding up at ``foe_accel_mps2``
        if it moves) comes near it.
        Vehicles going our way (ahead or behind in our lane) are left to gap keeping."""
        if not len(snap.vehicle_ids):
            return False
        lo, hi = max(c.entry - 2, 0), min(len(self._route.xy), c.exit + 1 + int(self.p.exit_clear_m))
        s_hold = self._hold_point(c)
        if (from_wait or to_wait) and s_hold is not None:
            # from the waiting point on; or up to where the front bumper waits (``_junction_speed``:
            # points past it, as far as the oncoming lane, kept left turns at the line all green)
            k_wait = int(np.searchsorted(self._cum, s_hold))
            k_front = int(np.searchsorted(self._cum, s_hold - 0.5, side="right"))
            lo, hi = (k_wait, hi) if from_wait else (lo, max(k_front, lo + 1))
        path = self._route.xy[lo:hi]
        path_h = self._route.heading[lo:hi]
        entry_h = self._route.heading[max(c.entry - 1, 0)]
        mid = path[len(path) // 2]
        times = np.arange(0.0, self.p.yield_horizon_s + 1e-9, 0.5)
        near = np.hypot(*(snap.vehicle_xyz[:, :2] - mid).T) < 60.0
        same = math.radians(30)
        # up to the internal junction the ego only needs its own width clear (oncoming cars pass
        # close beside the first part of a left turn)
        reach = self.vehicle.width_m / 2.0 + 0.3 if to_wait else self.p.conflict_distance_m
        footprint = self.vehicle.width_m / 2.0 + 0.3 if to_wait else self.p.foe_footprint_m
        # only a vehicle whose footprint is that close to the path now, or one moving whose
        # predicted centres (on the segment to the farthest) come that close, can conflict
        ks = np.nonzero(near)[0]
        centre, head, speed = snap.vehicle_xyz[ks, :2], snap.vehicle_heading[ks], snap.vehicle_speed[ks]
        size = snap.vehicle_size[ks, :2]
        could = _rect_dist2(path, centre, head, size) < (footprint + _SLACK_M) ** 2
        t_end = float(times[-1])
        accel = np.where(speed >= self.p.foe_accel_from_mps, self.p.foe_accel_mps2, 0.0)
        far = np.minimum(speed * t_end + 0.5 * accel * t_end**2, np.maximum(self.p.foe_max_mps, speed) * t_end)
        ends = centre + far[:, None] * np.stack([np.cos(head), np.sin(head)], 1)
        predicted = _segment_dist2(path, centre, ends) < (reach + 0.5 * size[:, 1] + _SLACK_M) ** 2
        could |= (speed >= 0.3) & predicted
        allway = self._allway.get(c.junction)
        for k in ks[could]:
            p, h, sp = snap.vehicle_xyz[k, :2], float(snap.vehicle_heading[k]), float(snap.vehicle_speed[k])
            if abs((h - entry_h + math.pi) % (2 * math.pi) - math.pi) < same:
                continue  # same direction as us: ahead or behind in our lane, gap keeping handles it
            foot = _footprint_points(p, h, snap.vehicle_size[k, :2])
            if (
                allway is not None
                and float(np.min(shapely.distance(allway, shapely.points(foot)))) > self.p.allway_near_m
            ):
                # an all-way stop: every foe still short of the junction stops at its own line first
                # (town02 busy route 3 seed 2: the expert waited 100 s at j01 for cars predicted to
                # drive through at speed)
                continue
            d_now = np.hypot(foot[:, None, 0] - path[None, :, 0], foot[:, None, 1] - path[None, :, 1])
            j = int(np.argmin(np.min(d_now, axis=0)))
            going_our_way = abs((h - path_h[j] + math.pi) % (2 * math.pi) - math.pi) < same
            if going_our_way and d_now[:, j].min() < self.p.conflict_distance_m + 1.0:
                continue  # on (or queued just past) our path and going our way: a leader, for gap keeping
            if d_now.min() < footprint:
                self.last_conflict = f"{snap.vehicle_ids[k]} on the path ({d_now.min():.1f} m, {sp:.1f} m/s)"
                return True  # standing or moving on our path (not merely queued in the lane beside it)
            if sp < 0.3:
                continue  # standing (queued cars in congestion would block permissive turns for ever)
            # it may speed up (foes leaving a queue on green, accelerating onto the junction); one
            # crawling in a queue (below foe_accel_from_mps) blocked permissive turns for whole phases
            accel = self.p.foe_accel_mps2 if sp >= self.p.foe_accel_from_mps else 0.0
            travel = np.minimum(sp * times + 0.5 * accel * times**2, np.maximum(self.p.foe_max_mps, sp) * times)
            pts = p + travel[:, None] * np.array([math.cos(h), math.sin(h)])
            d = np.hypot(pts[:, None, 0] - path[None, :, 0], pts[:, None, 1] - path[None, :, 1])
            if d.min() < reach + 0.5 * float(snap.vehicle_size[k, 1]):
                self.last_conflict = f"{snap.vehicle_ids[k]} predicted ({d.min():.1f} m, {sp:.1f} m/s)"
                return True
        return False

    # -------------------------------------------------------------- control
    def _speed_control(self, target_mps: float, v: float, time_s: float, steer: float) -> Control:
        del time_s
        veh = self.vehicle
        dt = self._info.step_s if self._info else 0.1
        err = target_mps - v
        self._integral = _clip(self._integral + err * dt, -2.0, 2.0)
        accel = self.p.kp * err + self.p.ki * self._integral
        accel = _clip(accel, -veh.max_brake_mps2, self.p.max_accel_mps2)
        if target_mps < 0.05 and v < 0.5:
            self._integral = 0.0
            return Control(steer=steer, throttle=0.0, brake=1.0)
        resist = veh.rolling_resistance * GRAVITY_MPS2 + veh.drag_per_speed2 * v * v
        engine = veh.max_accel_mps2 * max(0.0, 1.0 - v / veh.top_speed_mps)
        if accel + resist >= 0.0:
            return Control(steer=steer, throttle=float(min(1.0, (accel + resist) / engine)), brake=0.0)
        return Control(steer=steer, throttle=0.0, brake=float(min(1.0, -(accel + resist) / veh.max_brake_mps2)))


def _clip(x: float, lo: float, hi: float) -> float:
    """``float(np.clip(x, lo, hi))`` of one float, without numpy's overhead (the same number)."""
    return float(min(max(x, lo), hi))


_SLACK_M = 0.05  # [m] added to the bounds of the pre-filters (float rounding is far below it)
_SAME_WAY_COS = math.cos(math.radians(45.0))  # a vehicle heading within 45 deg of the ego goes its way


def _min_dist2(pts: np.ndarray, wp: np.ndarray) -> np.ndarray:
    """(K,) squared distance of each point (K, 2) to the nearest of the points ``wp`` (W, 2) (a
    pre-filter: only compared with bounds that have slack)."""
    if not len(wp):
        return np.full(len(pts), np.inf)
    dx = pts[:, None, 0] - wp[None, :, 0]
    dy = pts[:, None, 1] - wp[None, :, 1]
    return (dx * dx + dy * dy).min(axis=1)


def _rect_dist2(wp: np.ndarray, centre: np.ndarray, heading: np.ndarray, size_lw: np.ndarray) -> np.ndarray:
    """(K,) squared distance from the nearest of the points ``wp`` (W, 2) to each of K rectangles
    (centres (K, 2), headings (K,), length/width (K, 2)) (a pre-filter, as ``_min_dist2``)."""
    if not len(wp):
        return np.full(len(centre), np.inf)
    c, s = np.cos(heading)[:, None], np.sin(heading)[:, None]
    dx = wp[None, :, 0] - centre[:, None, 0]
    dy = wp[None, :, 1] - centre[:, None, 1]
    ex = np.maximum(np.abs(dx * c + dy * s) - 0.5 * size_lw[:, :1], 0.0)
    ey = np.maximum(np.abs(dy * c - dx * s) - 0.5 * size_lw[:, 1:], 0.0)
    return (ex * ex + ey * ey).min(axis=1)


def _segment_dist2(wp: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(K,) squared distance from the nearest of the points ``wp`` (W, 2) to each of K segments
    ``a``-``b`` (K, 2) (a pre-filter, as ``_min_dist2``)."""
    if not len(wp):
        return np.full(len(a), np.inf)
    d = b - a
    dd = np.maximum(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1], 1e-12)[:, None]
    rx = wp[None, :, 0] - a[:, None, 0]
    ry = wp[None, :, 1] - a[:, None, 1]
    t = np.clip((rx * d[:, :1] + ry * d[:, 1:]) / dd, 0.0, 1.0)
    ex, ey = rx - t * d[:, :1], ry - t * d[:, 1:]
    return (ex * ex + ey * ey).min(axis=1)


def _footprint_points(centre: np.ndarray, heading: float, size_lw: np.ndarray) -> np.ndarray:
    """(9, 2) corners, edge midpoints and centre of a vehicle footprint."""
    length, width = float(size_lw[0]), float(size_lw[1])
    c, s = math.cos(heading), math.sin(heading)
    local = np.array([[a * length / 2, b * width / 2] for a in (-1.0, 0.0, 1.0) for b in (-1.0, 0.0, 1.0)])  # (9, 2)
    return centre + local @ np.array([[c, s], [-s, c]])
