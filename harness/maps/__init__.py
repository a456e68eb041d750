"""Layer 1: the towns — their layouts and netconvert build (``towns``), the network read into a
``MapInfo`` and routes planned on it (``mapinfo``), the town table (``towninfo``) and the suite
generator (``suitegen``)."""

from sumodrive.harness.maps.mapinfo import MapInfo, Route, light_link_table, load_map, plan_route
from sumodrive.harness.maps.towns import build_town

__all__ = ["MapInfo", "Route", "build_town", "light_link_table", "load_map", "plan_route"]
