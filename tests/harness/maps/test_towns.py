"""Towns: layout requirements, reproducible builds, scenery, and every suite route."""

import json

import numpy as np
import pytest

from sumodrive.harness.core.config import load_suite, suite_names
from sumodrive.harness.maps.mapinfo import LANE_DRIVE, load_map, plan_route
from sumodrive.harness.maps.towninfo import town_facts
from sumodrive.harness.maps.towns import TOWN_NAMES, build_town, layout, net_file, scenery_file, strip_header


def test_town01_is_the_training_town():
    f = town_facts("town01")
    assert 380 <= f.width_m <= 420 and 310 <= f.height_m <= 350
    assert f.junctions >= 10 and f.t_junctions > 0 and f.crossroads > 0
    assert f.traffic_lights > f.junctions / 2 and f.stop_signs >= 2
    assert f.lanes_per_direction == (1, 1)
    assert f.crossings > 0 and f.sidewalk_km > 1.0


def test_town02_is_smaller_and_different():
    f, g = town_facts("town02"), town_facts("town01")
    assert 180 <= f.width_m <= 220 and 180 <= f.height_m <= 220
    assert f.junctions >= 8 and f.traffic_lights >= 1 and f.stop_signs >= 1
    assert f.lanes_per_direction == (1, 1) and f.crossings > 0
    assert f.drivable_km < g.drivable_km


def test_town05_is_multi_lane_with_a_ring_and_ramps():
    f = town_facts("town05")
    assert f.lanes_per_direction[0] >= 2 and f.lanes_per_direction[1] == 3
    assert f.crossroads >= 2
    m = load_map("town05")
    kinds = {f"{s.a}_{s.b}": s.kind for s in layout("town05").streets}
    ring = [ln for ln in m.drivable_lanes() if kinds.get(ln.edge) == "ring"]
    ramps = [ln for ln in m.drivable_lanes() if kinds.get(ln.edge) == "ramp"]
    assert ring and all(ln.speed_mps > 15 for ln in ring)
    assert len({ln.edge for ln in ring if ln.index == 1}) >= 10  # two lanes all round
    assert len({ln.edge for ln in ramps}) == 20  # 10 on-ramps, 10 off-ramps


def test_build_is_reproducible(tmp_path):
    for town in TOWN_NAMES:
        build_town(town, out_dir=tmp_path / town)
        built = (tmp_path / town / f"{town}.net.xml").read_text()
        assert strip_header(built) == strip_header(net_file(town).read_text()), town
        assert (tmp_path / town / "scenery.json").read_text() == scenery_file(town).read_text(), town


@pytest.mark.parametrize("town", TOWN_NAMES)
def test_scenery_stays_off_the_road(town):
    from shapely.geometry import LineString, Point, Polygon
    from shapely.ops import unary_union

    m = load_map(town)
    sc = json.loads(scenery_file(town).read_text())
    roads = unary_union([LineString(ln.shape).buffer(ln.width_m / 2.0) for ln in m.lanes if ln.kind == LANE_DRIVE])
    assert len(sc["buildings"]) > 50 and len(sc["trees"]) > 50 and len(sc["poles"]) > 30
    for b in sc["buildings"]:
        assert not Polygon(b["footprint"]).intersects(roads)
        assert 5.0 <= b["height_m"] <= 40.0
    for t in sc["trees"] + sc["poles"] + sc["signs"] + sc["traffic_lights"]:
        assert not roads.contains(Point(t["x"], t["y"]))
    assert len(sc["traffic_lights"]) >= 3 * town_facts(town).traffic_lights - 2


def test_every_suite_route_is_routable_on_drivable_lanes():
    seen = set()
    names = suite_names()
    for required in ["quickstart", "leaderboard-town05", "nocrash-town02-busy-newweather"] + [
        f"nocrash-{t}-{d}{s}" for t in ("town01", "town02") for d in ("empty", "regular", "dense", "busy")
        for s in ("", "-newweather")
    ]:  # fmt: skip
        assert required in names
    for name in names:
        suite = load_suite(name)
        m = load_map(suite.town)
        if name.startswith("nocrash"):
            assert len(suite.routes) == 25
            expected = ("SoftRainSunset", "WetSunset") if name.endswith("newweather") else (
                "ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset")  # fmt: skip
            assert set(suite.weathers) == set(expected)
        for r in suite.routes:
            key = (suite.town, r)
            if key in seen:
                continue
            seen.add(key)
            for lane_id, pos in ((r.start_lane, r.start_pos_m), (r.goal_lane, r.goal_pos_m)):
                lane = m.lane(lane_id)
                assert lane.kind == LANE_DRIVE and not lane.internal and 0 <= pos <= lane.length_m
            route = plan_route(suite.town, r.start_lane, r.start_pos_m, r.goal_lane, r.goal_pos_m)
            steps = np.hypot(*np.diff(route.xy, axis=0).T)
            assert np.all(steps <= 1.0 + 1e-6) and np.all(steps[:-1] > 0.9)
            if name.startswith("nocrash"):
                dirs = [d for _j, d in route.turns]
                assert len(dirs) >= 3 and "l" in dirs and "r" in dirs
            if name == "leaderboard-town05":
                assert 600 <= route.length_m <= 2000
                assert np.isin(route.command, (5, 6)).any()
    quick = load_suite("quickstart")
    assert quick.town == "town02" and len(quick.routes) == 2 and len(quick.weathers) == 1 and quick.seeds == (0,)
