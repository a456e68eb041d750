"""The Leaderboard's route helpers: ``downsample_route`` (which points of a dense route an agent
keeps) and ``location_route_to_gps`` (a route of transforms to latitude / longitude)."""

from __future__ import annotations

from agents.navigation.local_planner import RoadOption

from sumodrive.harness.agents.carla_sensors import location_to_gps

_LANE_CHANGES = (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT)


def downsample_route(route, sample_factor) -> list[int]:
    """Indices of the points of ``route`` (``[(Transform, RoadOption), ...]``) to keep: the first,
    every lane-change point, every point where the option changes (except right after a lane
    change), the first point once more than ``sample_factor`` metres were travelled since the last
    kept one, and the last."""
    keep: list[int] = []
    previous = None
    travelled = 0.0
    for i, (transform, option) in enumerate(route):
        take = (
            previous is None
            or option in _LANE_CHANGES
            or (option != previous and previous not in _LANE_CHANGES)
            or travelled > sample_factor
            or i == len(route) - 1
        )
        if take:
            keep.append(i)
            travelled = 0.0
        else:
            travelled += transform.location.distance(route[i - 1][0].location)
        previous = option
    return keep


def location_route_to_gps(route, lat_ref, lon_ref) -> list:
    """``[(Transform, option), ...]`` -> ``[({'lat', 'lon', 'z'}, option), ...]``."""
    out = []
    for transform, option in route:
        loc = transform.location
        lat, lon = location_to_gps(lat_ref, lon_ref, loc.x, loc.y)
        out.append(({"lat": float(lat), "lon": float(lon), "z": loc.z}, option))
    return out
