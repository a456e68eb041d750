"""The renderer: classes land in their labels at the expected pixels, determinism, chunk culling,
modalities, and weathers that look different."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumodrive.harness.core.config import NEW_WEATHERS, TRAINING_WEATHERS, VALIDATION_WEATHERS, get_weather
from sumodrive.harness.core.types import CameraSpec, Pose, default_rig
from sumodrive.harness.maps.mapinfo import load_map
from sumodrive.render import labels as L
from sumodrive.render.renderer import Renderer
from sumodrive.render.version import APPEARANCE_VERSION

CENTRAL = CameraSpec("central", 300, 300, 60.0, 0.0, 0.0, 0.0, 2.0)
FOCAL_PX = 150.0 / math.tan(math.radians(30.0))


@pytest.fixture(scope="module")
def town02():
    return Renderer(load_map("town02"))


@pytest.fixture(scope="module")
def street(town02):
    """An ego pose on a straight lane of town02 at 40 % of its length, and the lane's heading."""
    lane = max(town02.map.drivable_lanes(), key=lambda ln: ln.length_m)
    a, b = lane.shape[0], lane.shape[-1]
    p = a + 0.4 * (b - a)
    heading = math.atan2(b[1] - a[1], b[0] - a[0])
    return Pose(float(p[0]), float(p[1]), heading)


def ahead(pose: Pose, dist_m: float) -> tuple[float, float]:
    return pose.x_m + dist_m * math.cos(pose.heading_rad), pose.y_m + dist_m * math.sin(pose.heading_rad)


def test_car_ahead_lands_in_its_pixels_at_its_depth(town02, street, snapshot):
    x, y = ahead(street, 10.0)
    snap = snapshot(vehicles=[("c", "car", x, y, street.heading_rad, (4.6, 1.85, 1.5), (200, 30, 30))])
    out = town02.render(snap, street, get_weather("ClearNoon"), (CENTRAL,))["central"]
    # the rear face is 10 - 2.3 = 7.7 m ahead; the ray to z = 0.5 m drops 1.5 m over 7.7 m
    row = int(150 + FOCAL_PX * 1.5 / 7.7)
    assert out["seg"][row, 150] == L.VEHICLE
    assert out["depth"][row, 150] == pytest.approx(7.7, rel=1e-4)
    # the car is 1.85 m wide: its rear spans +-0.925 m -> +-31 px around the centre at 7.7 m
    half_px = FOCAL_PX * 0.925 / 7.7
    assert out["seg"][row, int(150 + half_px - 3)] == L.VEHICLE
    assert out["seg"][row, int(150 + half_px + 3)] != L.VEHICLE
    # the same frame without the car: the road
    empty = town02.render(snapshot(), street, get_weather("ClearNoon"), (CENTRAL,))["central"]
    assert empty["seg"][row, 150] == L.ROAD
    # exclude_vehicle drops it
    gone = town02.render(snap, street, get_weather("ClearNoon"), (CENTRAL,), exclude_vehicle="c")["central"]
    np.testing.assert_array_equal(gone["seg"], empty["seg"])


def test_pedestrian_ahead_lands_in_its_pixels(town02, street, snapshot):
    x, y = ahead(street, 6.0)
    snap = snapshot(pedestrians=[("p", x, y, street.heading_rad)])
    out = town02.render(snap, street, get_weather("ClearNoon"), (CENTRAL,), modalities=frozenset({"seg", "depth"}))
    seg, depth = out["central"]["seg"], out["central"]["depth"]
    # torso back face 6 - 0.14 m ahead; aim at z = 1.2 m (0.8 m below the camera)
    row = int(150 + FOCAL_PX * 0.8 / 5.86)
    assert seg[row, 150] == L.PEDESTRIAN
    assert depth[row, 150] == pytest.approx(5.86, rel=1e-4)
    assert seg[row, 150 + 40] != L.PEDESTRIAN


def test_sky_and_ground_far_from_everything(town02, street, snapshot):
    out = town02.render(snapshot(), street, get_weather("ClearNoon"), (CENTRAL,))["central"]
    # the top row looks 30 deg up: sky at 1000 m; the bottom row looks down onto the road
    assert np.all(out["seg"][0, 100:200] == L.SKY) and np.all(out["depth"][0, 100:200] == 1000.0)
    # bottom row centre: the ray meets the road 2 m below: depth = 2 / tan(angle) along the axis
    v = 299.5
    assert out["seg"][299, 150] == L.ROAD
    assert out["depth"][299, 150] == pytest.approx(2.0 * FOCAL_PX / (v - 150.0), rel=1e-4)
    assert out["rgb"].shape == (300, 300, 3) and out["rgb"].dtype == np.uint8
    assert out["seg"].dtype == np.uint8 and out["depth"].dtype == np.float32


def test_a_pitched_camera_sees_the_car_ahead_where_its_angle_says(town02, street, snapshot):
    """The car's rear face 7.7 m ahead: the ray to z = 0.5 m drops 1.5 m, atan(1.5 / 7.7) below the
    horizon; pitched down by 8 deg it lands (angle - 8 deg) below the centre, at the depth along the
    tilted axis |ray| cos(angle - 8 deg)."""
    x, y = ahead(street, 10.0)
    snap = snapshot(vehicles=[("c", "car", x, y, street.heading_rad, (4.6, 1.85, 1.5), (200, 30, 30))])
    pitched = CameraSpec("central", 300, 300, 60.0, pitch_deg=-8.0)
    out = town02.render(snap, street, get_weather("ClearNoon"), (pitched,))["central"]
    angle = math.atan(1.5 / 7.7)
    row = int(150 + FOCAL_PX * math.tan(angle - math.radians(8.0)))
    assert out["seg"][row, 150] == L.VEHICLE
    dist = math.hypot(7.7, 1.5)
    assert out["depth"][row, 150] == pytest.approx(dist * math.cos(angle - math.radians(8.0)), rel=1e-3)
    # level, the same face is at 7.7 m at every pixel, and that point 50 px lower
    level = town02.render(snap, street, get_weather("ClearNoon"), (CENTRAL,))["central"]
    assert level["depth"][int(150 + FOCAL_PX * 1.5 / 7.7), 150] == pytest.approx(7.7, rel=1e-4)
    # pitched up instead, that row looks above the car
    up = town02.render(snap, street, get_weather("ClearNoon"), (CameraSpec("central", pitch_deg=8.0),))["central"]
    assert up["seg"][row, 150] != L.VEHICLE
    # looking down shows more road and less sky than looking level
    down = CameraSpec("central", 300, 300, 60.0, pitch_deg=-25.0)
    low = town02.render(snapshot(), street, get_weather("ClearNoon"), (down,))["central"]["seg"]
    flat = town02.render(snapshot(), street, get_weather("ClearNoon"), (CENTRAL,))["central"]["seg"]
    assert np.mean(low == L.ROAD) > np.mean(flat == L.ROAD) + 0.1
    assert np.mean(low == L.SKY) < np.mean(flat == L.SKY)


def test_a_camera_rolled_upside_down_sees_the_image_turned_by_180_deg(real_frame):
    r, snap, pose = real_frame
    upright = CameraSpec("c", 200, 150, 70.0, 15.0, 0.5, 0.2, 1.8)
    flipped = CameraSpec("c", 200, 150, 70.0, 15.0, 0.5, 0.2, 1.8, roll_deg=180.0)
    w = get_weather("ClearNoon")
    a = r.render(snap, pose, w, (upright,), modalities=frozenset({"seg", "depth"}))["c"]
    b = r.render(snap, pose, w, (flipped,), modalities=frozenset({"seg", "depth"}))["c"]
    assert len(np.unique(a["seg"])) >= 4
    same = b["seg"] == a["seg"][::-1, ::-1]
    assert same.mean() > 0.999, same.mean()
    np.testing.assert_allclose(b["depth"][same], a["depth"][::-1, ::-1][same], rtol=1e-5)


def test_a_real_frame_shows_the_town_classes(real_frame):
    r, snap, pose = real_frame
    out = r.render(snap, pose, get_weather("ClearNoon"), default_rig(), modalities=frozenset({"seg"}))
    assert set(out) == {"left", "central", "right"}
    assert all(set(f) == {"seg"} for f in out.values())
    seen = set(np.unique(np.concatenate([f["seg"].ravel() for f in out.values()])).tolist())
    assert {L.ROAD, L.ROAD_LINE, L.SIDEWALK, L.BUILDING, L.VEGETATION, L.SKY, L.VEHICLE} <= seen


def test_same_seed_same_pixels_and_chunk_culling_changes_nothing(real_frame):
    r, snap, pose = real_frame
    w = get_weather("HardRainNoon")
    a = r.render(snap, pose, w, default_rig(), seed=5, step=2)
    b = r.render(snap, pose, w, default_rig(), seed=5, step=2)
    full = Renderer(r.map, use_chunks=False, scene=r.scene).render(snap, pose, w, default_rig(), seed=5, step=2)
    other = r.render(snap, pose, w, default_rig(), seed=6, step=2)
    later = r.render(snap, pose, w, default_rig(), seed=5, step=3)
    n_chunks = [len(v.chunks) for v in r.frame_geometry(snap, pose, default_rig()).views]
    assert max(n_chunks) < r.scene.n_chunks  # culling does skip chunks
    for cam in a:
        for mod in ("rgb", "seg", "depth"):
            np.testing.assert_array_equal(a[cam][mod], b[cam][mod])
            np.testing.assert_array_equal(a[cam][mod], full[cam][mod])
        # rain comes from (seed, step): another seed or step, other streaks; geometry unchanged
        assert np.mean(np.any(a[cam]["rgb"] != other[cam]["rgb"], axis=2)) > 0.01
        assert np.mean(np.any(a[cam]["rgb"] != later[cam]["rgb"], axis=2)) > 0.01
        np.testing.assert_array_equal(a[cam]["seg"], other[cam]["seg"])
        np.testing.assert_array_equal(a[cam]["depth"], other[cam]["depth"])


def _stats(rgb: np.ndarray) -> np.ndarray:
    """Mean R, G, B and the luminance standard deviation (contrast)."""
    f = rgb.reshape(-1, 3).astype(float)
    lum = f @ [0.299, 0.587, 0.114]
    return np.r_[f.mean(axis=0), lum.std()]


def test_the_six_weathers_look_different(real_frame):
    r, snap, pose = real_frame
    names = TRAINING_WEATHERS + NEW_WEATHERS
    cams = default_rig()[1:2]
    stats = {n: _stats(r.render(snap, pose, get_weather(n), cams, seed=1)["central"]["rgb"]) for n in names}
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            d = np.abs(stats[a] - stats[b])
            assert d[:3].max() > 6.0 or d[3] > 4.0, f"{a} and {b} look alike: {stats[a]} vs {stats[b]}"
    # sunsets are warm (red over blue), noons are not
    for n in ("ClearSunset", "WetSunset", "SoftRainSunset"):
        assert stats[n][0] > stats[n][2]
    assert stats["ClearNoon"][2] > stats["ClearNoon"][0] - 5.0
    # rain lowers the contrast against a clear noon
    assert stats["HardRainNoon"][3] < stats["ClearNoon"][3]


def test_validation_weathers_render_unlike_every_training_weather(real_frame):
    r, snap, pose = real_frame
    cams = default_rig()[1:2]
    stats = {n: _stats(r.render(snap, pose, get_weather(n), cams, seed=1)["central"]["rgb"])
             for n in TRAINING_WEATHERS + VALIDATION_WEATHERS}  # fmt: skip
    for v in VALIDATION_WEATHERS:
        for t in TRAINING_WEATHERS:
            d = np.abs(stats[v] - stats[t])
            assert d[:3].max() > 6.0 or d[3] > 4.0, f"{v} looks like the training weather {t}"
    for n in ("CloudySunset", "WetCloudySunset", "MidRainSunset"):
        assert stats[n][0] > stats[n][2]  # warm (a hard-rain sunset is grey)
    assert stats["HardRainSunset"][3] < stats["ClearSunset"][3]  # rain lowers the contrast


def test_modalities_and_version(town02, street, snapshot):
    out = town02.render(snapshot(), street, get_weather("ClearNoon"), (CENTRAL,), modalities=frozenset({"depth"}))
    assert set(out["central"]) == {"depth"}
    with pytest.raises(ValueError):
        town02.render(snapshot(), street, get_weather("ClearNoon"), (CENTRAL,), modalities=frozenset({"normals"}))
    assert isinstance(APPEARANCE_VERSION, int) and APPEARANCE_VERSION >= 1


def test_camera_kernel_matches_rasterizing_the_culled_triangles(real_frame):
    """The per-camera kernel (cull, move, z-buffer) against the plain path: the chunks and actors that
    ``frame_geometry`` keeps, moved with numpy and drawn by ``rasterize`` in the same order."""
    from sumodrive.render.actors import build_actors
    from sumodrive.render.raster import rasterize
    from sumodrive.render.renderer import BACKFACE_CULLING, NEAR_M

    r, snap, pose = real_frame
    sc = r.scene
    g = r.frame_geometry(snap, pose, default_rig())
    a = build_actors(snap)
    seen_actors = False
    for view in g.views:
        spec = view.spec
        depth, face = r.rasterize_view(a, spec, view.world_to_camera, view.K)
        rot, t = view.world_to_camera[:3, :3], view.world_to_camera[:3, 3]
        ref_d, ref_f = None, None
        for c in view.chunks:  # static face ids are global, chunk after chunk
            v0, v1 = sc.chunk_vert_start[c], sc.chunk_vert_start[c + 1]
            f0, f1 = sc.chunk_face_start[c], sc.chunk_face_start[c + 1]
            ref_d, ref_f = rasterize(
                sc.vertices[v0:v1] @ rot.T + t, sc.faces[f0:f1], view.K, spec.width_px, spec.height_px, NEAR_M,
                BACKFACE_CULLING, ref_d, ref_f, face_offset=int(f0),
            )  # fmt: skip
        for k in np.unique(a.actor[view.actor_faces]):
            f0, f1 = a.face_start[k], a.face_start[k + 1]
            ref_d, ref_f = rasterize(
                a.vertices @ rot.T + t, a.faces[f0:f1], view.K, spec.width_px, spec.height_px, NEAR_M,
                BACKFACE_CULLING, ref_d, ref_f, face_offset=int(sc.n_faces + f0),
            )  # fmt: skip
        seen_actors = seen_actors or bool((face >= sc.n_faces).any())
        # equal up to the last bit of the actors' matrix product (numpy's @ against the kernel's sums)
        assert np.mean(face == ref_f) > 0.9999
        np.testing.assert_allclose(depth, ref_d, rtol=1e-6)
    assert seen_actors


def test_skipping_what_near_chunks_hide_changes_no_pixel():
    """Chunks drawn nearest first, the far ones, actors and faces wholly behind the depth drawn so far
    skipped: on real busy frames of two towns, the same face and depth in every pixel as drawing
    everything in the frustum (and as drawing every chunk), and something was skipped."""
    from sumodrive.harness.maps.mapinfo import plan_route
    from sumodrive.harness.sim.world import World
    from sumodrive.render.actors import build_actors
    from sumodrive.render.camera import intrinsics, world_to_camera

    skipped = 0
    for town, (lane_a, lane_b) in (("town01", (0, -1)), ("town02", (3, -4))):
        with World(town, "busy", seed=1) as w:
            for _ in range(40):
                snap = w.step()
            m = w.map
        lanes = [ln for ln in m.drivable_lanes() if not ln.internal and ln.length_m > 30]
        route = plan_route(town, lanes[lane_a].id, 5.0, lanes[lane_b].id, 5.0)
        fast, plain, every = Renderer(m), Renderer(m, occluder_m=0.0), Renderer(m, use_chunks=False, occluder_m=0.0)
        actors = build_actors(snap)
        for i in np.linspace(0, len(route.xy) - 1, 6).astype(int):
            pose = Pose(float(route.xy[i, 0]), float(route.xy[i, 1]), float(route.heading[i]))
            for spec in default_rig():
                w2c, K = world_to_camera(pose, spec), intrinsics(spec)
                d0, f0 = (x.copy() for x in plain.rasterize_view(actors, spec, w2c, K))
                d1, f1 = (x.copy() for x in every.rasterize_view(actors, spec, w2c, K))
                d2, f2 = fast.rasterize_view(actors, spec, w2c, K)
                skipped += fast.last_skipped
                assert plain.last_skipped == 0 == every.last_skipped
                np.testing.assert_array_equal(f2, f0)
                np.testing.assert_array_equal(d2, d0)
                np.testing.assert_array_equal(f0, f1)
                np.testing.assert_array_equal(d0, d1)
    assert skipped > 100
