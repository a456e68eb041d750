"""The World on real SUMO runs: towns load, counts hold, determinism, crossings, lights, the ego."""

import numpy as np
import pytest

from sumodrive.harness.core.config import DENSITIES
from sumodrive.harness.maps.mapinfo import LANE_CROSSING, load_map, plan_route
from sumodrive.harness.sim.world import World


@pytest.mark.parametrize("town", ["town01", "town02", "town05"])
def test_town_loads_and_counts_hold_for_1000_steps(town):
    n_veh, n_ped = DENSITIES[town]["busy"]
    with World(town, "busy", seed=3) as w:
        counts = []
        for i in range(1000):
            snap = w.step()
            if i % 50 == 49:
                counts.append((len(snap.vehicle_ids), len(snap.pedestrian_ids)))
        assert counts and all(c == (n_veh, n_ped) for c in counts), counts
        # traffic moves: vehicles are not all standing
        assert snap.vehicle_speed.max() > 2.0
        assert len(set(snap.vehicle_types)) >= 4
        # positions lie on the map
        x0, y0, x1, y1 = w.map.bounds
        assert np.all((snap.vehicle_xyz[:, 0] > x0) & (snap.vehicle_xyz[:, 0] < x1))
        assert np.all((snap.pedestrian_xyz[:, 1] > y0) & (snap.pedestrian_xyz[:, 1] < y1))


def _snapshots(seed, steps=500):
    out = []
    with World("town01", "regular", seed=seed) as w:
        for _ in range(steps):
            s = w.step()
            out.append(np.concatenate([s.vehicle_xyz.ravel(), s.vehicle_speed, s.pedestrian_xyz.ravel()]))
    return out


def test_same_seed_same_snapshots_other_seed_differs():
    a, b, c = _snapshots(7), _snapshots(7), _snapshots(8)
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    assert not all(x.shape == y.shape and np.array_equal(x, y) for x, y in zip(a, c, strict=True))


def test_pedestrians_use_crossings():
    m = load_map("town02")
    crossing_lanes = {ln.id for ln in m.lanes if ln.kind == LANE_CROSSING}
    assert len(crossing_lanes) >= 20
    on_crossing, lanes_seen = set(), set()
    with World("town02", "dense", seed=1) as w:
        for i in range(1500):
            s = w.step()
            if i % 10:
                continue
            lanes = w.pedestrian_lanes()
            z = dict(zip(s.pedestrian_ids, s.pedestrian_xyz[:, 2], strict=True))
            for pid, lane in lanes.items():
                if lane in crossing_lanes:
                    on_crossing.add(pid)
                    lanes_seen.add(lane)
                    assert z[pid] == 0.0  # crossings are at road level
                else:
                    assert m.lane(lane).kind in ("sidewalk", "walkingarea") and z[pid] == 0.15  # on the curb
    assert len(on_crossing) >= 10 and len(lanes_seen) >= 5


def test_people_on_a_walking_area_stand_on_it():
    """SUMO spreads the people waiting at a crossing over its width, some of them out on the road
    where a corner is rounded; the World puts each on its walking area (inset by the person's half
    width), and everyone else where SUMO has them."""
    import shapely

    from sumodrive.harness.sim.traffic import PED_WALKINGAREA_INSET_M

    m = load_map("town02")
    areas = {ln.id: shapely.Polygon(ln.shape).buffer(0) for ln in m.lanes if ln.kind == "walkingarea"}
    off_road = on_area = 0
    with World("town02", "busy", seed=0) as w:
        sumo = w._traffic._sumo
        for i in range(1200):
            s = w.step()
            if i % 5:
                continue
            lanes = w.pedestrian_lanes()
            for k, pid in enumerate(s.pedestrian_ids):
                raw = shapely.Point(sumo.person.getPosition(pid))
                seen = shapely.Point(s.pedestrian_xyz[k, :2])
                area = areas.get(lanes[pid])
                if area is None:  # sidewalks and crossings: where SUMO has them
                    assert seen.distance(raw) == 0.0
                    continue
                on_area += 1
                assert area.buffer(-PED_WALKINGAREA_INSET_M + 1e-6).contains(seen) or seen.equals(raw)
                if raw.distance(area) > 0.3:
                    off_road += 1
                    assert area.distance(seen) == 0.0 and seen.distance(raw) > 0.3
    # SUMO did put people off their walking area, and they were moved onto it
    assert on_area > 500 and off_road >= 5, (on_area, off_road)


def test_lights_cycle():
    with World("town01", "empty", seed=0) as w:
        history = []
        for _ in range(1200):
            s = w.step()
            history.append(s.light_state.copy())
    h = np.stack(history)  # (steps, links)
    assert h.shape[1] > 0
    # every vehicle link shows red and green at some point, and yellow appears
    has_red = (h == "r").any(axis=0)
    has_green = np.isin(h, ["G", "g"]).any(axis=0)
    assert has_red.all() and has_green.all()
    assert (h == "y").any()
    # stop lines are real segments across the lanes, about a lane wide
    widths = np.linalg.norm(s.light_stop_line[:, 1] - s.light_stop_line[:, 0], axis=1)
    assert np.allclose(widths, 3.5, atol=0.3)


def _follower_min_gap(with_ego: bool):
    town, lane, ego_pos = "town01", "j00_j10_1", 70.0
    route = plan_route(town, lane, ego_pos, "j00_j10_1", 90.0)
    with World(town, "empty", seed=0) as w:
        m = w.map
        shape = m.lane(lane).shape
        u = (shape[-1] - shape[0]) / np.linalg.norm(shape[-1] - shape[0])
        centre = shape[0] + u * ego_pos
        heading = float(np.arctan2(u[1], u[0]))
        if with_ego:
            w.add_ego(route, lane, ego_pos)
        w.add_vehicle("follower", ["j00_j10", "j10_j20"], 1, 10.0, "car", speed_mps=8.0)
        speeds, gaps = [], []
        for _ in range(150):
            if with_ego and w.ego_present():
                w.set_ego_pose(centre[0], centre[1], heading, 0.0)
            s = w.step()
            i = list(s.vehicle_ids).index("follower") if "follower" in s.vehicle_ids else None
            if i is None:
                continue
            speeds.append(s.vehicle_speed[i])
            gaps.append(float(np.dot(centre - s.vehicle_xyz[i, :2], u)))
        return np.array(speeds), np.array(gaps)


def test_ego_moved_from_outside_is_seen_by_the_vehicle_behind():
    speeds, gaps = _follower_min_gap(with_ego=True)
    # the follower slows down and stops behind the ego without driving into it
    assert speeds[-1] < 0.2
    assert gaps.min() > (4.9 + 4.6) / 2.0
    free_speeds, free_gaps = _follower_min_gap(with_ego=False)
    # without the ego it drives through the same place at speed
    assert free_gaps.min() < 0.0
    assert free_speeds.max() > 6.0


def _reference_arrays(w: World):
    """The snapshot's actor arrays computed object by object from libsumo's results fetched now
    (what World.snapshot did before it kept the results and the per-vehicle tables between calls)."""
    import math

    import shapely

    from sumodrive.harness.sim import traffic as T

    tr, sumo = w._traffic, w.sumo
    vres, pres = sumo.vehicle.getAllSubscriptionResults(), sumo.person.getAllSubscriptionResults()
    vids = [v for v in tr._vehicles if v in vres]
    vxyz, vh = np.zeros((len(vids), 3)), np.zeros(len(vids))
    for i, vid in enumerate(vids):
        length = T.TYPE_SIZE[tr._vtype[vid]][0]
        h = np.radians(90.0 - vres[vid][T._ANGLE])
        fx, fy = vres[vid][T._POSITION]
        vxyz[i, :2] = fx - np.cos(h) * length / 2.0, fy - np.sin(h) * length / 2.0
        vh[i] = h
    pids = [p for p in tr._persons if p in pres]
    pxyz, ph, ps = np.zeros((len(pids), 3)), np.zeros(len(pids)), np.zeros(len(pids))
    for i, pid in enumerate(pids):
        r = pres[pid]
        xy = shapely.Point(r[T._POSITION])
        area = tr._walking_areas.get(r[T._LANE_ID])  # a person on a walking area stands on it
        if area is not None and not area.contains(xy):
            xy = area.exterior.interpolate(area.exterior.project(xy))
        pxyz[i, :2] = xy.x, xy.y
        pxyz[i, 2] = T.CURB_HEIGHT_M if r[T._LANE_ID] in tr._raised_lanes else 0.0
        ph[i], ps[i] = np.radians(90.0 - r[T._ANGLE]), r[T._SPEED]
        prev = tr._ped_prev.get(pid)
        if prev is not None:
            moved = float(np.hypot(xy.x - prev[0], xy.y - prev[1]))
            ps[i] = min(ps[i], moved / tr._dt)
    wrap = lambda a: (a + math.pi) % (2 * math.pi) - math.pi  # noqa: E731
    return {
        "vehicle_ids": vids, "vehicle_types": [tr._vtype[v] for v in vids], "vehicle_xyz": vxyz,
        "vehicle_heading": wrap(vh), "vehicle_speed": [vres[v][T._SPEED] for v in vids],
        "vehicle_size": [T.TYPE_SIZE[tr._vtype[v]] for v in vids], "vehicle_color": [tr._vcolor[v] for v in vids],
        "pedestrian_ids": pids, "pedestrian_xyz": pxyz, "pedestrian_heading": wrap(ph), "pedestrian_speed": ps,
    }  # fmt: skip


def test_snapshots_hold_what_sumo_reports_now_while_the_actors_change():
    # the World fetches libsumo's results once per step and keeps per-vehicle tables between steps:
    # every snapshot must still be exactly what SUMO reports, also right after actors are added
    # (and, in town02 busy around a standing ego, held, released or replaced)
    from sumodrive.harness.core.config import load_suite

    spec = load_suite("nocrash-town02-busy").routes[9]
    route = plan_route("town02", spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    x, y, h = float(route.xy[0][0]), float(route.xy[0][1]), float(route.heading[0])
    with World("town02", "busy", seed=0, stream=9, keep_clear=(x, y, 15.0)) as w:
        w.insert_ego(route, spec.start_lane, spec.start_pos_m)
        for i in range(300):
            if i == 100:
                w.add_vehicle("extra_car", list(route.edges[:2]), int(spec.start_lane.rsplit("_", 1)[1]), 5.0)
                w.add_person("extra_person", "j00_j10", 3.0, 30.0)
            w.set_ego_pose(x, y, h, 0.0)
            snap = w.step()
            want = _reference_arrays(w)
            for name, value in want.items():
                got = np.asarray(getattr(snap, name))
                assert np.array_equal(got, np.asarray(value, dtype=got.dtype).reshape(got.shape)), (i, name)
            states = [w.sumo.trafficlight.getRedYellowGreenState(t) for t, _links in w._tls]
            want_lights = [states[n][k] for n, (_t, links) in enumerate(w._tls) for k, *_ in links]
            assert snap.light_state.tolist() == want_lights
        assert "extra_car" in snap.vehicle_ids and "extra_person" in snap.pedestrian_ids


def _snapshot_arrays(s) -> list[np.ndarray]:
    return [np.asarray(getattr(s, f)) for f in ("vehicle_ids", "vehicle_types", "vehicle_xyz", "vehicle_heading",
            "vehicle_size", "vehicle_speed", "vehicle_color", "pedestrian_ids", "pedestrian_xyz", "pedestrian_heading",
            "pedestrian_speed", "light_state")] + [np.asarray(s.collisions, dtype=object).ravel()]  # fmt: skip


def test_traci_worlds_run_beside_the_libsumo_one_and_give_its_snapshots_bit_for_bit():
    """town01 busy (vehicles, pedestrians, lights), 300 steps: two SUMO processes over TraCI and
    libsumo in this process at the same time, stepped in turn; every snapshot array is equal."""
    with World("town01", "busy", seed=5) as lib, World("town01", "busy", seed=5, backend="traci") as a:
        with World("town01", "busy", seed=5, backend="traci") as b:
            proc = a.sumo._process
            assert proc.poll() is None and lib.backend == "libsumo"
            for i in range(300):
                want, got_a, got_b = lib.step(), a.step(), b.step()
                assert got_a.time_s == want.time_s == got_b.time_s
                for x, y, z in zip(_snapshot_arrays(want), _snapshot_arrays(got_a), _snapshot_arrays(got_b),
                                   strict=True):  # fmt: skip
                    assert x.dtype == y.dtype and np.array_equal(x, y) and np.array_equal(x, z), i
            assert len(want.vehicle_ids) > 50 and len(want.pedestrian_ids) > 10 and want.vehicle_speed.max() > 2
    assert proc.poll() is not None  # close() ended the SUMO process


def test_a_second_libsumo_world_and_an_unknown_backend_are_refused():
    from sumodrive.harness.core.errors import SumodriveError
    from sumodrive.harness.sim.world import libsumo_busy

    with pytest.raises(SumodriveError, match="unknown SUMO backend 'libtraci'; valid: libsumo, traci"):
        World("town01", backend="libtraci")
    with World("town01") as _w:
        assert libsumo_busy()
        with pytest.raises(SumodriveError, match="already running on libsumo in this process.*backend='traci'"):
            World("town01").start()
    assert not libsumo_busy()


def test_a_sumo_binary_of_another_version_than_libsumo_is_refused_and_ended(monkeypatch):
    import subprocess

    from sumodrive.harness.core.errors import SumodriveError
    from sumodrive.harness.sim import world as world_module

    started = []
    popen = subprocess.Popen
    monkeypatch.setattr(world_module.subprocess, "Popen", lambda *a, **k: started.append(popen(*a, **k)) or started[-1])
    monkeypatch.setattr(world_module, "_libsumo_version", lambda: "1.27.1")
    want = r"is SUMO 1\.28\.0, libsumo is 1\.27\.1 .*pip install eclipse-sumo==1\.27\.1"
    with pytest.raises(SumodriveError, match=want):
        World("town01", backend="traci").start()
    assert len(started) == 1 and started[0].wait(timeout=10) is not None
