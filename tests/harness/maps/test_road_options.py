"""A route's CARLA road options (``Route.road_option``): turns on the junction's waypoints, lane
changes on their first and last waypoint, LANEFOLLOW elsewhere, as the Leaderboard labels a route."""

from __future__ import annotations

import numpy as np

from sumodrive.harness.core.config import load_suite
from sumodrive.harness.maps.mapinfo import COMMAND_LEAD_M, plan_route, road_options

LEFT, RIGHT, STRAIGHT, FOLLOW, CHANGE_LEFT, CHANGE_RIGHT = 1, 2, 3, 4, 5, 6


def _route(suite_name: str, route_id: int):
    suite = load_suite(suite_name)
    r = suite.routes[route_id]
    return plan_route(suite.town, r.start_lane, r.start_pos_m, r.goal_lane, r.goal_pos_m)


def test_lane_changes_keep_their_option_on_their_ends_only():
    cmd = np.array([4, 4, 5, 5, 5, 5, 4, 1, 1, 4, 6, 6, 4, 6], np.int8)
    assert road_options(cmd).tolist() == [4, 4, 5, 4, 4, 5, 4, 1, 1, 4, 6, 6, 4, 6]


def test_junction_waypoints_carry_the_turn_and_the_rest_follows_the_lane():
    route = _route("quickstart", 1)  # straight, then left
    inside = np.array([lane.startswith(":") for lane in route.lane])
    opt = route.road_option
    assert opt.dtype == np.int8 and opt.shape == route.command.shape
    assert set(opt[~inside].tolist()) == {FOLLOW}
    # the junction runs in order: STRAIGHT through the first, LEFT through the second
    runs = [int(opt[i]) for i in range(1, len(opt)) if opt[i] != opt[i - 1] and opt[i] != FOLLOW]
    assert runs == [STRAIGHT, LEFT] and [d for _j, d in route.turns] == ["s", "l"]
    # the CIL++ command is the same, announced COMMAND_LEAD_M earlier
    differ = np.flatnonzero(route.command != opt)
    assert len(differ) == 2 * round(COMMAND_LEAD_M) and set(route.command[differ].tolist()) == {STRAIGHT, LEFT}


def test_a_lane_change_is_marked_where_it_leaves_one_lane_and_reaches_the_next():
    route = _route("leaderboard-town05", 0)
    opt = route.road_option
    for option in (CHANGE_LEFT, CHANGE_RIGHT):
        ends = np.flatnonzero(opt == option)
        assert len(ends) == 2, ends  # one change each way on this route
        first, last = ends
        # between the ends the route blends across; the command says "change" all the way
        assert np.all(opt[first + 1 : last] == FOLLOW) and np.all(route.command[first : last + 1] == option)
        assert route.lane[first - 1] == route.lane[first] and route.lane[last + 1] != route.lane[first]
