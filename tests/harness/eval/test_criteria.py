import math

import numpy as np
import pytest

from sumodrive.harness.eval.criteria import (
    AgentBlockedTracker,
    CollisionSettings,
    CollisionTracker,
    Event,
    LaneSegments,
    OutsideLanesTracker,
    PolygonSet,
    RedLightTracker,
    RouteDeviationTracker,
    RouteProgress,
    StopSignTracker,
    box_hits_circles,
    box_hits_polygons,
    collision_type,
    crossed_stop_line,
    oriented_boxes_overlap,
    outside_lanes,
    points_in_box,
    points_in_polygons,
    rear_segment,
    red_light_violations,
    route_completion_from_trajectory,
    route_timeout_s,
    segments_intersect,
    stop_zone,
)


def straight_route(length_m: int) -> np.ndarray:
    """Waypoints 1 m apart along +x from the origin: (length_m + 1, 2)."""
    return np.stack([np.arange(length_m + 1.0), np.zeros(length_m + 1)], 1)


# --- events -----------------------------------------------------------------------------------


def test_event_rejects_unknown_type():
    assert Event(1.0, "red_light").other == ""
    with pytest.raises(ValueError):
        Event(1.0, "collision")


# --- route completion -------------------------------------------------------------------------


def test_route_completion_counts_passed_waypoints_ignoring_lateral_offset():
    progress = RouteProgress(straight_route(100))
    for x in np.arange(0.3, 50.4, 1.0):  # 0.3, 1.3, ..., 50.3, 2 m to the side
        rc = progress.update(np.array([x, 2.0]))
    assert progress.index == 50
    assert rc == pytest.approx(50.0)
    assert progress.completed_m == pytest.approx(50.0)


def test_route_completion_window_stops_skipping_ahead():
    progress = RouteProgress(straight_route(100))
    progress.update(np.array([10.5, 0.0]))  # only waypoints 1..3 are checked
    assert progress.index == 3
    assert progress.route_completion_pct == pytest.approx(3.0)


def test_route_completion_snaps_to_100_near_the_goal():
    progress = RouteProgress(straight_route(200))
    traj = np.stack([np.arange(0.5, 200.0, 1.0), np.zeros(200)], 1)  # last point 199.5
    for xy in traj:
        progress.update(xy)
    # Waypoint 199 passed: 99.5 % > 99 % and 0.5 m from the goal -> 100.
    assert progress.route_completion_pct == 100.0
    assert progress.done
    assert route_completion_from_trajectory(straight_route(200), traj) == 100.0


def test_route_completion_not_snapped_when_far_from_goal():
    traj = np.stack([np.arange(0.5, 200.0, 1.0), np.full(200, 12.0)], 1)  # 12 m to the side
    rc = route_completion_from_trajectory(straight_route(200), traj)
    assert rc == pytest.approx(99.5)


def test_route_completion_from_trajectory_matches_incremental():
    wp = straight_route(100)
    traj = np.stack([np.linspace(0, 37.2, 60), np.zeros(60)], 1)
    progress = RouteProgress(wp)
    for xy in traj:
        progress.update(xy)
    assert route_completion_from_trajectory(wp, traj) == progress.route_completion_pct == pytest.approx(37.0)
    with pytest.raises(ValueError):
        RouteProgress(np.zeros((1, 2)))


# --- geometry ---------------------------------------------------------------------------------


def test_oriented_boxes_overlap_axis_aligned_and_touching():
    a = np.array([0.0, 0.0, 0.0, 4.0, 2.0])
    b = np.array([[3.9, 0.0, 0.0, 4.0, 2.0], [4.1, 0.0, 0.0, 4.0, 2.0], [4.0, 0.0, 0.0, 4.0, 2.0]])
    assert oriented_boxes_overlap(a, b).tolist() == [True, False, False]


def test_oriented_boxes_separated_on_a_rotated_axis():
    # Unit-square boxes (2 x 2); b turned 45 deg at (1.9, 1.9): the axis-aligned bounds overlap
    # but along the diagonal 1.9 * sqrt(2) = 2.687 > sqrt(2) + 1 = 2.414.
    a = np.array([0.0, 0.0, 0.0, 2.0, 2.0])
    b = np.array([[1.9, 1.9, math.pi / 4, 2.0, 2.0], [1.6, 1.6, math.pi / 4, 2.0, 2.0]])
    assert oriented_boxes_overlap(a, b).tolist() == [False, True]


def test_points_in_box_and_circles():
    box = np.array([0.0, 0.0, math.pi / 2, 4.0, 2.0])  # heading north: 2 m wide in x, 4 m long in y
    assert points_in_box(np.array([[0.9, 1.9], [1.1, 0.0], [0.0, -2.1]]), box).tolist() == [
        True,
        False,
        False,
    ]
    box = np.array([0.0, 0.0, 0.0, 4.0, 2.0])
    centres = np.array([[2.4, 0.0], [2.6, 0.0], [2.3, 1.3], [2.3, 1.3]])
    radii = np.array([0.5, 0.5, 0.5, 0.4])  # gaps 0.4, 0.6, hypot(0.3, 0.3) = 0.424 twice
    assert box_hits_circles(box, centres, radii).tolist() == [True, False, True, False]


def test_box_hits_polygons_edges_rotation_and_containment():
    square = np.array([[10, 10], [20, 10], [20, 20], [10, 20]], float)
    tiny = np.array([[50, 50], [50.5, 50], [50.5, 50.5]], float)
    big = np.array([[-100, 90], [-60, 90], [-60, 130], [-100, 130]], float)
    polys = PolygonSet.from_polygons([square, tiny, big], ids=["b0", "b1", "b2"])
    assert len(polys) == 3
    hit = lambda *box: box_hits_polygons(np.array(box, float), polys).tolist()  # noqa: E731
    assert hit(9.0, 15.0, 0.0, 4.0, 2.0) == [True, False, False]  # front at x = 11
    assert hit(7.0, 15.0, 0.0, 4.0, 2.0) == [False, False, False]  # front at x = 9
    # Heading 45 deg towards the corner (10, 10): front edge on x + y = 2 (c + sqrt 2).
    assert hit(8.5, 8.5, math.pi / 4, 4.0, 2.0) == [False, False, False]  # 19.83 < 20
    assert hit(8.6, 8.6, math.pi / 4, 4.0, 2.0) == [True, False, False]  # 20.03 > 20
    assert hit(50.0, 50.0, 0.0, 4.0, 2.0) == [False, True, False]  # polygon inside the box
    assert hit(-80.0, 110.0, 1.0, 4.0, 2.0) == [False, False, True]  # box inside the polygon


def test_non_convex_polygon_notch_is_free():
    ell = np.array([[0, 0], [10, 0], [10, 4], [4, 4], [4, 10], [0, 10]], float)
    polys = PolygonSet.from_polygons([ell])
    assert points_in_polygons(np.array([[2, 2], [7, 7], [7, 2], [2, 7]]), polys)[:, 0].tolist() == [
        True,
        False,
        True,
        True,
    ]
    assert box_hits_polygons(np.array([7.0, 7.0, 0.0, 2.0, 2.0]), polys).tolist() == [False]
    assert box_hits_polygons(np.array([7.0, 4.5, 0.0, 2.0, 2.0]), polys).tolist() == [True]


def test_points_in_polygons_edges_are_outside_and_sets_may_be_empty():
    square = np.array([[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]], float)  # given closed: the same square
    tri = np.array([[10, 0], [14, 0], [10, 4]], float)
    polys = PolygonSet.from_polygons([square, tri])
    pts = np.array([[2, 2], [4, 2], [0, 0], [11, 1], [12, 2], [13, 2], [2, 2.000001], [-1, 2]], float)
    assert points_in_polygons(pts, polys).tolist() == [
        [True, False], [False, False], [False, False], [False, True], [False, False], [False, False],
        [True, False], [False, False],
    ]  # fmt: skip
    assert points_in_polygons(np.array([2.0, 2.0]), polys).shape == (1, 2)
    empty = PolygonSet.from_polygons([])
    assert points_in_polygons(pts, empty).shape == (8, 0)
    assert box_hits_polygons(np.array([2.0, 2.0, 0.0, 1.0, 1.0]), empty).shape == (0,)


# --- collisions -------------------------------------------------------------------------------


def test_collision_classes():
    assert collision_type("pedestrian") == "collision_pedestrian"
    assert collision_type("bicycle") == "collision_vehicle"
    assert collision_type("car") == "collision_vehicle"
    assert collision_type("pole") == "collision_layout"


def test_same_actor_within_5_s_counts_once():
    t = CollisionTracker()
    assert [e.type for e in t.update(1.0, (0.0, 0.0), 5.0, [("v1", "car")])] == ["collision_vehicle"]
    assert t.update(4.0, (10.0, 0.0), 5.0, [("v1", "car")]) == []  # 3 s later, elsewhere
    events = t.update(6.5, (20.0, 0.0), 5.0, [("v1", "car")])  # 5.5 s later
    assert [(e.time_s, e.other, e.x_m) for e in events] == [(6.5, "v1", 20.0)]


def test_contacts_near_a_counted_collision_are_suppressed():
    lb1 = CollisionTracker(CollisionSettings(dedup_distance_m=3.0))
    lb2 = CollisionTracker(CollisionSettings(dedup_distance_m=5.0))
    for tracker in (lb1, lb2):
        assert len(tracker.update(0.0, (0.0, 0.0), 5.0, [("p1", "pedestrian")])) == 1
        assert tracker.update(0.5, (2.0, 0.0), 5.0, [("p2", "pedestrian")]) == []  # 2 m away
    assert len(lb1.update(1.0, (4.0, 0.0), 5.0, [("p3", "pedestrian")])) == 1  # 4 m > 3 m
    assert lb2.update(1.0, (4.0, 0.0), 5.0, [("p3", "pedestrian")]) == []  # 4 m <= 5 m


def test_counted_place_is_forgotten_once_far_away():
    t = CollisionTracker()
    assert len(t.update(0.0, (0.0, 0.0), 5.0, [("", "building")])) == 1
    assert t.update(1.0, (1.0, 0.0), 5.0, [("", "building")]) == []
    t.update(2.0, (8.0, 0.0), 5.0, [])  # 8 m away: forgotten
    assert [e.type for e in t.update(3.0, (1.0, 0.0), 5.0, [("", "building")])] == ["collision_layout"]


def test_ignore_when_stopped_lb2_only():
    lb2 = CollisionTracker(CollisionSettings(dedup_distance_m=5.0, ignore_when_stopped=True))
    assert lb2.update(0.0, (0.0, 0.0), 0.05, [("v1", "car")]) == []
    assert len(lb2.update(0.1, (0.0, 0.0), 0.2, [("v1", "car")])) == 1
    lb1 = CollisionTracker()
    assert len(lb1.update(0.0, (0.0, 0.0), 0.05, [("v1", "car")])) == 1


# --- red lights -------------------------------------------------------------------------------

LINE = np.array([[50.0, -2.0], [50.0, 2.0]])  # across an eastbound lane at x = 50


def seg(x):
    return rear_segment(x, 0.0, 0.0, 4.9)  # near point x - 0.1, far point x - 3.45


def test_rear_segment_geometry():
    np.testing.assert_allclose(rear_segment(0.0, 0.0, math.pi / 2, 4.9), [[0.0, -0.1], [0.0, -3.45]], atol=1e-12)


def test_crossed_stop_line_straddle_sweep_and_miss():
    assert crossed_stop_line(seg(49.0), seg(50.5), LINE)  # current segment straddles x = 50
    assert crossed_stop_line(seg(49.0), seg(55.0), LINE)  # 48.9 -> 51.55: only the sweep sees it
    assert not crossed_stop_line(seg(40.0), seg(45.0), LINE)
    assert not crossed_stop_line(seg(55.0), seg(60.0), LINE)
    lines = np.stack([LINE, LINE + [[0, 10], [0, 10]]])  # the second one is 10 m to the north
    assert crossed_stop_line(seg(49.0), seg(55.0), lines).tolist() == [True, False]


def test_standing_still_crosses_no_line():
    # far from any line, on one, and with a whole row of lines: a segment that did not move crossed nothing
    far = np.stack([LINE + [[dx, 0], [dx, 0]] for dx in (-300.0, 0.0, 200.0)])
    assert crossed_stop_line(seg(20.0), seg(20.0), far).tolist() == [False, False, False]
    assert not crossed_stop_line(seg(51.0), seg(51.0), LINE)  # straddling x = 50, still
    assert crossed_stop_line(seg(51.0), seg(51.05), LINE)  # straddling and creeping: still crossing
    ran = red_light_violations(seg(51.0), seg(51.0), 0.0, far, np.array(["r"] * 3), np.zeros(3))
    assert not ran.any()


def test_segments_intersect_degenerate_point_segments():
    pt = np.array([[3.0, 3.0], [3.0, 3.0]])
    assert not segments_intersect(pt, LINE)  # a point is not collinear with every segment
    assert not segments_intersect(LINE, pt)
    on = np.array([[50.0, 1.0], [50.0, 1.0]])
    assert segments_intersect(on, LINE) and segments_intersect(LINE, on)
    assert segments_intersect(on, on) and not segments_intersect(on, pt)


def _exact_orient(a, b, c) -> int:
    """Sign of the cross product (b - a) x (c - a) in integers: exact."""
    v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (v > 0) - (v < 0)


def _exact_on(a, b, c) -> bool:
    """Integer point c on the segment a-b (a == b: c is that point)."""
    return _exact_orient(a, b, c) == 0 and min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and \
        min(a[1], b[1]) <= c[1] <= max(a[1], b[1])  # fmt: skip


def _exact_segments_meet(p, q) -> bool:
    """The textbook test on integer end points: proper crossing by orientations, or an end point
    lying on the other segment (covers touching, collinear overlap and zero-length segments)."""
    (a, b), (c, d) = p, q
    o1, o2, o3, o4 = _exact_orient(a, b, c), _exact_orient(a, b, d), _exact_orient(c, d, a), _exact_orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return _exact_on(a, b, c) or _exact_on(a, b, d) or _exact_on(c, d, a) or _exact_on(c, d, b)


def test_segments_intersect_matches_an_exact_integer_test():
    # end points on a 5 x 5 grid: many touching, collinear, overlapping and zero-length pairs
    rng = np.random.default_rng(7)
    p, q = rng.integers(0, 5, (2, 4000, 2, 2))
    want = [_exact_segments_meet(a.tolist(), b.tolist()) for a, b in zip(p, q, strict=True)]
    got = segments_intersect(p.astype(float), q.astype(float))
    assert got.shape == (4000,) and got.tolist() == want
    assert 0.2 < np.mean(want) < 0.8
    # the shapes broadcast as crossed_stop_line uses them: (3, 1) sides against (1, L) lines
    sides, lines = p[:3, None].astype(float), q[None, :5].astype(float)
    assert segments_intersect(sides, lines).tolist() == [[want_ij for want_ij in (
        _exact_segments_meet(p[i].tolist(), q[j].tolist()) for j in range(5))] for i in range(3)]  # fmt: skip


def test_red_light_needs_exact_red_and_heading_along_lane():
    lines = np.stack([LINE] * 4)
    states = np.array(["r", "y", "G", "r"])
    heads = np.array([0.0, 0.0, 0.0, math.radians(100)])  # the last lane points 100 deg away
    ran = red_light_violations(seg(49.0), seg(51.0), 0.0, lines, states, heads)
    assert ran.tolist() == [True, False, False, False]


def test_red_light_tracker_charges_the_same_light_once_in_a_row():
    t = RedLightTracker()
    ids = ["J1:e0_0"]
    lines, states, heads = LINE[None], np.array(["r"]), np.array([0.0])
    first = t.update(1.0, seg(49.0), seg(50.5), 0.0, ids, lines, states, heads)
    assert [(e.type, e.other) for e in first] == [("red_light", "J1:e0_0")]
    assert t.update(1.1, seg(50.5), seg(52.0), 0.0, ids, lines, states, heads) == []
    other = t.update(9.0, seg(49.0), seg(50.5), 0.0, ["J2:e5_0"], lines, states, heads)
    assert len(other) == 1
    again = t.update(20.0, seg(49.0), seg(50.5), 0.0, ids, lines, states, heads)
    assert len(again) == 1  # J1 again, but not twice in a row


# --- stop signs -------------------------------------------------------------------------------


def test_stop_zone_polygon():
    np.testing.assert_allclose(stop_zone(LINE, 0.0, 4.0), [[50, -2], [50, 2], [46, 2], [46, -2]])


def test_stop_sign_rolling_through_is_one_infraction():
    t = StopSignTracker(["s1"], [stop_zone(LINE, 0.0, 4.0)])
    events = []
    for k, x in enumerate([44.0, 47.0, 49.0, 51.0, 53.0]):
        events += t.update(k * 0.5, (x, 0.0), 4.0)
    assert [(e.type, e.other, e.time_s) for e in events] == [("stop_sign", "s1", 1.5)]


def test_stop_sign_full_stop_is_fine():
    t = StopSignTracker(["s1"], [stop_zone(LINE, 0.0, 4.0)])
    events = []
    for k, (x, v) in enumerate([(44.0, 4.0), (47.0, 2.0), (48.0, 0.05), (49.0, 2.0), (51.0, 4.0)]):
        events += t.update(k * 0.5, (x, 0.0), v)
    assert events == []


def test_stop_sign_stopping_before_the_zone_does_not_count():
    t = StopSignTracker(["s1"], [stop_zone(LINE, 0.0, 4.0)])
    events = []
    for k, (x, v) in enumerate([(45.0, 0.0), (47.0, 2.0), (51.0, 4.0)]):
        events += t.update(k * 0.5, (x, 0.0), v)
    assert len(events) == 1


# --- outside lanes ----------------------------------------------------------------------------

LANES = LaneSegments.from_polylines(
    [np.array([[0.0, 0.0], [50.0, 0.0], [100.0, 0.0]]), np.array([[100.0, 3.5], [0.0, 3.5]])], [3.5, 3.5]
)


def test_lane_segments_from_polylines():
    assert LANES.a.shape == (3, 2)
    assert LANES.lane.tolist() == [0, 0, 1]
    np.testing.assert_allclose(LANES.heading_rad, [0.0, 0.0, math.pi])


def test_outside_lanes_distance_margin():
    # Nearest centre y = 0; limit 3.5 / 2 + 1.3 = 3.05 m (LB1.0), 2.25 m (LB2.0).
    assert outside_lanes((50.0, -3.2), 0.0, LANES)
    assert not outside_lanes((50.0, -3.0), 0.0, LANES)
    assert outside_lanes((50.0, -3.0), 0.0, LANES, margin_m=0.5)
    assert not outside_lanes((50.0, -2.2), 0.0, LANES, margin_m=0.5)


def test_outside_lanes_wrong_direction_except_in_junctions():
    assert outside_lanes((50.0, 0.2), math.pi, LANES)  # westbound on the eastbound lane
    assert not outside_lanes((50.0, 3.3), math.pi, LANES)  # westbound on the westbound lane
    assert not outside_lanes((50.0, 0.2), math.pi, LANES, in_junction=True)
    assert not outside_lanes((50.0, 0.2), math.radians(110), LANES)  # 110 deg < 120 deg
    assert outside_lanes((50.0, 0.2), math.radians(-125), LANES)


def test_outside_lanes_tracker_percentage_of_completed_distance():
    t = OutsideLanesTracker()
    for completed, outside in [(0, False), (10, False), (12, True), (15, True), (20, False)]:
        t.update(outside, float(completed))
    assert t.outside_m == pytest.approx(5.0)
    assert t.pct == pytest.approx(25.0)
    e = t.event(30.0)
    assert (e.type, e.value) == ("outside_route_lanes", pytest.approx(25.0))
    assert OutsideLanesTracker().event(1.0) is None


# --- route deviation, blocked, timeout --------------------------------------------------------


def test_route_deviation_far_from_next_points():
    t = RouteDeviationTracker(straight_route(100))
    assert t.update(0.0, (2.0, 20.0)) == []  # 20 m off; the next points are now 2..7
    assert t.index == 2
    events = t.update(0.1, (10.0, 31.0))  # nearest of waypoints 2..7: (7, 0), 31.1 m
    assert [e.type for e in events] == ["route_deviation"]
    assert events[0].value == pytest.approx(math.hypot(3.0, 31.0))
    assert t.update(0.2, (10.0, 31.0)) == []  # reported once


def test_route_deviation_driving_far_off_for_30_pct():
    fired_at = None
    t = RouteDeviationTracker(straight_route(100))
    for x in range(0, 60):
        if t.update(float(x), (float(x), 16.0)) and fired_at is None:
            fired_at = x
    assert fired_at == 31  # 31 m of 100 m driven 16 m off: 31 % > 30 %
    t = RouteDeviationTracker(straight_route(100))
    assert all(t.update(float(x), (float(x), 14.0)) == [] for x in range(0, 100))


def test_agent_blocked_after_180_s_stopped():
    t = AgentBlockedTracker()
    fired = [e.time_s for k in range(300) for e in t.update(float(k), 5.0 if k < 10 else 0.0)]
    assert fired == [191.0]  # stopped from t = 10; 191 - 10 = 181 > 180


def test_agent_blocked_resets_when_moving_and_custom_limit():
    t = AgentBlockedTracker(max_stopped_s=90.0)
    speeds = [0.0] * 80 + [1.0] + [0.0] * 200
    fired = [e.time_s for k, v in enumerate(speeds) for e in t.update(float(k), v)]
    assert fired == [81.0 + 91.0]


def test_route_timeouts():
    assert route_timeout_s("lb1", 1000.0) == pytest.approx(805.0)
    assert route_timeout_s("nocrash", 1000.0) == pytest.approx(740.0)
    # 500 m done at 10 % of 50 km/h (1.389 m/s): 360 s on top of 300 s.
    assert route_timeout_s("lb2", 1000.0, completed_m=500.0, speed_limit_mps=50 / 3.6) == pytest.approx(660.0)
    assert route_timeout_s("lb2", 1000.0) == pytest.approx(300.0)
    with pytest.raises(ValueError):
        route_timeout_s("carla", 1.0)


def test_ego_contacts_lists_everything_touched():
    from sumodrive.harness.eval.criteria import ego_contacts

    ego = np.array([0.0, 0.0, 0.0, 4.9, 2.1])
    vehicles = np.array([[4.5, 0.0, 0.0, 4.5, 1.8], [5.0, 0.0, 0.0, 4.5, 1.8]])  # 4.5 < 4.7 <= 5.0
    peds = np.array([[0.0, 1.3, 0.0, 0.5, 0.5], [0.0, 1.4, 0.0, 0.5, 0.5]])  # 1.3 < 1.05 + 0.25 <= 1.4
    buildings = PolygonSet.from_polygons([np.array([[-3, -5], [3, -5], [3, -1], [-3, -1]], float)], ["house"])
    contacts = ego_contacts(
        ego,
        vehicles,
        ["v0", "v1"],
        ["bicycle", "car"],
        peds,
        ["p0", "p1"],
        buildings,
        np.array([[-2.6, 0.0], [-3.0, 0.0]]),
        np.array([0.3, 0.3]),
        ["pole0", "pole1"],
    )
    assert contacts == [("v0", "bicycle"), ("p0", "pedestrian"), ("house", "building"), ("pole0", "pole")]
    assert ego_contacts(np.array([0.0, 10.0, 0.0, 4.9, 2.1]), vehicles, ["v0", "v1"], ["car", "car"]) == []


# ---------------------------------------------------------------- the lean step: searches near the ego


@pytest.mark.parametrize("town", ["town01", "town05"])
def test_near_contacts_are_the_contacts_with_everything(town):
    # the collision rule tests only the actors within reach and the static objects it keeps around
    # the ego (LocalLayout): the same pairs, in the same order, as testing everything
    from types import SimpleNamespace

    from sumodrive.harness.eval.criteria import LocalLayout, near_contacts, snapshot_contacts, static_layout

    layout = static_layout(town)
    buildings, centres, _radii, _ids = layout
    local = LocalLayout(layout)
    rng = np.random.default_rng(5)
    xy, kinds = np.zeros(2), set()
    for it in range(1500):
        if it % 3 == 0:  # next to a pole, a tree, a sign or a building corner; else a walk (the ego moves)
            pick = centres if rng.random() < 0.5 else buildings.edge_a
            xy = pick[rng.integers(len(pick))] + rng.normal(0, 1.5, 2)
        else:
            xy = xy + rng.normal(0, 0.8, 2)
        box = np.array([xy[0], xy[1], rng.uniform(-math.pi, math.pi), 4.9, 2.1])
        nv, np_ = 40, 40
        snap = SimpleNamespace(
            vehicle_ids=np.array([f"v{i}" for i in range(nv)], object),
            vehicle_types=np.array(["car"] * nv, object),
            vehicle_xyz=np.c_[xy + rng.normal(0, 6, (nv, 2)), np.zeros(nv)],
            vehicle_heading=rng.uniform(-math.pi, math.pi, nv),
            vehicle_size=np.c_[rng.uniform(1.5, 11, nv), rng.uniform(0.6, 2.6, nv), np.ones(nv)],
            pedestrian_ids=np.array([f"p{i}" for i in range(np_)], object),
            pedestrian_xyz=np.c_[xy + rng.normal(0, 4, (np_, 2)), np.zeros(np_)],
            pedestrian_heading=rng.uniform(-math.pi, math.pi, np_),
            pedestrian_size=np.tile([0.5, 0.6, 1.75], (np_, 1)),
        )
        want = snapshot_contacts(box, snap, layout)
        assert near_contacts(box, snap, local) == want, it
        kinds.update(k for _o, k in want)
    assert kinds == {"car", "pedestrian", "building", "pole"}


@pytest.mark.parametrize("town", ["town01", "town05"])
def test_near_segments_find_the_nearest_of_all_segments(town):
    # the same segment (the first of equally near ones) at the same distance, bit for bit
    from sumodrive.harness.eval.criteria import NearSegments, nearest_segment
    from sumodrive.harness.maps.mapinfo import load_map

    m = load_map(town)
    near = NearSegments(m.seg_a, m.seg_b)
    rng = np.random.default_rng(2)
    lo, hi = m.seg_a.min(axis=0) - 20.0, m.seg_a.max(axis=0) + 20.0
    xy = rng.uniform(lo, hi)
    for it in range(3000):
        if it % 300 == 0:
            xy = rng.uniform(lo, hi)  # a jump
        elif it % 7 == 0:
            xy = m.seg_a[rng.integers(len(m.seg_a))] + rng.normal(0, 0.3, 2)  # at a vertex: ties
        else:
            xy = xy + rng.normal(0, 0.7, 2)
        assert near.nearest(xy) == nearest_segment(xy, m.seg_a, m.seg_b), it


def test_the_red_light_rule_charges_what_testing_every_light_charges():
    # the rule tests only the stop lines near the swept rear segment: the ego drives its route (with
    # some weave) through lights that are all red, and the events are those of testing every light
    from types import SimpleNamespace

    from sumodrive.harness.core.config import load_suite
    from sumodrive.harness.eval.criteria.red_lights import RedLightRule
    from sumodrive.harness.maps.mapinfo import plan_route

    suite = load_suite("nocrash-town01-busy")
    rng = np.random.default_rng(4)
    total = 0
    for spec in suite.routes[:8]:
        route = plan_route("town01", spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
        rule = RedLightRule("town01", route)
        assert rule.lights
        snap = SimpleNamespace(
            light_tls=np.array([t for t, *_ in rule.lights], object),
            light_link_index=np.array([i for _t, i, *_ in rule.lights]),
            light_state=np.array(["r"] * len(rule.lights)),
        )
        reference = RedLightTracker()
        prev = None
        cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(route.xy, axis=0).T))]
        for s in np.arange(0.0, cum[-1], 0.7):
            x = float(np.interp(s, cum, route.xy[:, 0])) + rng.normal(0, 0.2)
            y = float(np.interp(s, cum, route.xy[:, 1])) + rng.normal(0, 0.2)
            h = float(np.interp(s, cum, np.unwrap(route.heading))) + rng.normal(0, 0.05)
            ego = SimpleNamespace(x_m=x, y_m=y, heading_rad=h)
            got = rule.update(SimpleNamespace(ego=ego, snapshot=snap, time_s=float(s)))
            rear = rear_segment(x, y, h, 4.9)
            want = []
            if prev is not None:
                want = reference.update(
                    float(s), prev, rear, h, [x[2] for x in rule.lights], np.stack([x[3] for x in rule.lights]),
                    np.array(["r"] * len(rule.lights)), np.array([x[4] for x in rule.lights]),
                )  # fmt: skip
            prev = rear
            assert got == want, s
            total += len(got)
    assert total >= 8  # it did run red lights
