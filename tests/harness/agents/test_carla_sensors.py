"""CARLA's sensor vocabulary in sumodrive's terms: sensor lists, camera mounts, image encodings,
GNSS and IMU against hand-computed values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumodrive.harness.agents import carla_sensors as cs
from sumodrive.harness.core.config import TOWN_NAMES
from sumodrive.render.io import CARLA_DEPTH_FAR_M, CARLA_DEPTH_MAX

MOUNT = {"x": 1.3, "y": 0.4, "z": 2.3, "roll": 2.0, "pitch": -10.0, "yaw": -60.0}


def _camera(kind="sensor.camera.rgb", sid="front", **kw):
    return {"type": kind, "id": sid, **MOUNT, "width": 320, "height": 160, "fov": 100, **kw}


def test_a_camera_mount_in_carlas_axes_becomes_sumodrives():
    (s,) = cs.parse_sensors([_camera()])
    cam = cs.camera_spec(s, "front")
    # CARLA's y right and yaw clockwise are sumodrive's y left and yaw counter-clockwise
    assert (cam.x_m, cam.y_m, cam.z_m) == (1.3, -0.4, 2.3)
    assert (cam.yaw_deg, cam.pitch_deg, cam.roll_deg) == (60.0, -10.0, 2.0)
    assert (cam.width_px, cam.height_px, cam.fov_deg) == (320, 160, 100.0)


def test_sensors_on_one_mount_share_a_rendered_camera():
    sensors = cs.parse_sensors([
        _camera(), _camera("sensor.camera.semantic_segmentation", "seg"),
        _camera("sensor.camera.depth", "depth", pitch=-30.0),
        {"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20},
    ])  # fmt: skip
    cams, modalities, owner = cs.camera_rig(sensors)
    assert [c.name for c in cams] == ["front", "depth"]
    assert owner == {"front": "front", "seg": "front", "depth": "depth"}
    assert modalities == {"rgb", "seg", "depth"}


@pytest.mark.parametrize(
    "entries, message",
    [
        ([_camera(), _camera()], "twice"),
        ([{"type": "sensor.lidar.ray_cast", "id": "lidar", **MOUNT}], "no LiDAR"),
        ([{"type": "sensor.other.radar", "id": "radar", **MOUNT}], "no radar"),
        ([{"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 1}], "OpenDRIVE"),
        ([{"type": "sensor.camera.fisheye", "id": "f", **MOUNT}], "unknown type"),
        ([{k: v for k, v in _camera().items() if k != "fov"}], "lacks 'fov'"),
        ([{"type": "sensor.other.gnss", "id": "gps", "x": 0.0}], "lacks 'y', 'z'"),
        ([_camera(width=0)], "must be positive"),
        ([{"id": "x"}], "not a dict with 'type' and 'id'"),
        ({"type": "sensor.speedometer"}, "not a list"),
    ],
)
def test_sensor_lists_that_cannot_be_simulated_are_named(entries, message):
    with pytest.raises(ValueError, match=message) as err:
        cs.parse_sensors(entries)
    assert "\n" not in str(err.value)


def test_images_are_encoded_as_carla_encodes_them():
    rgb = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    bgra = cs.bgra_rgb(rgb)
    assert bgra.shape == (2, 3, 4) and bgra.dtype == np.uint8
    np.testing.assert_array_equal(bgra[..., 2::-1], rgb)  # B, G, R = rgb reversed
    assert np.all(bgra[..., 3] == 255)
    seg = np.array([[0, 7, 13], [10, 4, 22]], np.uint8)
    raw = cs.bgra_seg(seg)
    np.testing.assert_array_equal(raw[..., 2], seg)  # the label id in the red channel, byte 2
    assert not raw[..., :2].any() and np.all(raw[..., 3] == 255)
    depth = np.array([[0.0, 1.0, 12.345], [999.9, 1000.0, 3000.0]], np.float32)
    enc = cs.bgra_depth(depth)
    value = enc[..., 2].astype(int) + 256 * enc[..., 1].astype(int) + 65536 * enc[..., 0].astype(int)
    np.testing.assert_array_equal(value, np.rint(np.minimum(depth, 1000.0) / 1000.0 * (2**24 - 1)).astype(int))
    np.testing.assert_allclose(cs.decode_bgra_depth(enc), np.minimum(depth, 1000.0), atol=0.5 * 1000.0 / (2**24 - 1))
    assert CARLA_DEPTH_FAR_M == 1000.0 and CARLA_DEPTH_MAX == 2**24 - 1


def test_gnss_follows_the_leaderboards_conversion_about_every_towns_reference():
    assert set(cs.GEO_REFERENCE) == set(TOWN_NAMES)
    # at the (0, 0) reference a metre east is 1 / (R pi / 180) deg of longitude, a metre south
    # (CARLA's +y) lowers the latitude by about as much
    lat, lon = cs.location_to_gps(0.0, 0.0, 1000.0, 0.0)
    assert lat == pytest.approx(0.0, abs=1e-15) and lon == pytest.approx(1000.0 / (6378137.0 * math.pi / 180.0))
    lat, lon = cs.location_to_gps(0.0, 0.0, 0.0, 1000.0)
    assert lon == 0.0 and lat == pytest.approx(-1000.0 / 111319.490793, rel=1e-6)
    # elsewhere: the Mercator scale of the reference latitude; back and forth is exact
    x, y = np.array([-250.0, 0.0, 333.3]), np.array([120.0, 0.0, -80.0])
    lat, lon = cs.location_to_gps(49.0, 8.0, x, y)
    assert lat[1] == pytest.approx(49.0) and lon[1] == pytest.approx(8.0)
    assert lon[2] - lon[1] == pytest.approx(333.3 / (6378137.0 * math.cos(math.radians(49.0)) * math.pi / 180.0))
    bx, by = cs.gps_to_location(49.0, 8.0, lat, lon)
    np.testing.assert_allclose(bx, x, atol=1e-6)
    np.testing.assert_allclose(by, y, atol=1e-6)
    # a sensor's reading: noise of the Leaderboard's size (5e-6 deg ~ 0.55 m)
    rng = np.random.default_rng(0)
    reads = np.array([cs.gnss_reading("town02", np.array([100.0, 50.0, 0.0]), rng) for _ in range(400)])
    exact_lat, exact_lon = cs.location_to_gps(0.0, 0.0, 100.0, -50.0)
    assert np.mean(reads[:, 0]) == pytest.approx(exact_lat, abs=1e-6)
    assert np.mean(reads[:, 1]) == pytest.approx(exact_lon, abs=1e-6)
    assert np.std(reads[:, 1]) == pytest.approx(5e-6, rel=0.2)
    with pytest.raises(ValueError, match="no geo-reference"):
        cs.geo_reference("town99")


def _imu(yaw_deg=0.0):
    (s,) = cs.parse_sensors([{"type": "sensor.other.imu", "id": "imu", "x": 0.0, "y": 0.0, "z": 0.0,
                              "roll": 0.0, "pitch": 0.0, "yaw": yaw_deg}])  # fmt: skip
    return cs.ImuState(s, 0.1)


class _NoNoise:
    def normal(self, mean, std):
        return np.zeros(len(std))


def test_the_imu_reads_gravity_acceleration_yaw_rate_and_compass():
    # heading north at rest: gravity only, compass 0
    imu = _imu()
    for _ in range(3):
        r = imu.reading(5.0, 5.0, math.pi / 2, _NoNoise())
    np.testing.assert_allclose(r, [0.0, 0.0, 9.81, 0.0, 0.0, 0.0, 0.0], atol=1e-12)
    # heading east, speeding up by 2 m/s^2: forward acceleration 2 (x), compass pi / 2
    imu = _imu()
    for t in (0.0, 0.1, 0.2):
        r = imu.reading(1.0 * t + t * t, 0.0, 0.0, _NoNoise())
    np.testing.assert_allclose(r[:3], [2.0, 0.0, 9.81], atol=1e-9)
    assert r[6] == pytest.approx(math.pi / 2)
    # a left turn at 0.3 rad/s on a 10 m circle (centre north of the car heading east): the
    # centripetal acceleration points left (CARLA's -y), the yaw rate is negative about CARLA's z
    imu = _imu()
    for k in range(3):
        a = 0.3 * 0.1 * k
        r = imu.reading(10.0 * math.sin(a), 10.0 - 10.0 * math.cos(a), a, _NoNoise())
    assert r[1] == pytest.approx(-(3.0**2) / 10.0, rel=0.02) and r[0] == pytest.approx(0.0, abs=0.05)
    assert r[5] == pytest.approx(-0.3)
    # heading south-west; an IMU mounted turned right by 90 deg faces north-west
    assert _imu().reading(0.0, 0.0, -3 * math.pi / 4, _NoNoise())[6] == pytest.approx(5 * math.pi / 4)
    assert _imu(90.0).reading(0.0, 0.0, -3 * math.pi / 4, _NoNoise())[6] == pytest.approx(7 * math.pi / 4)
    # noise of the Leaderboard's size on the accelerometer's z axis
    rng = np.random.default_rng(1)
    imu = _imu()
    z = [imu.reading(0.0, 0.0, 0.0, rng)[2] for _ in range(400)]
    assert np.std(z[2:]) == pytest.approx(0.015, rel=0.2)


# ------------------------------------------------------------------ the Leaderboard's sensor rules

LEGAL = [_camera(), {"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20},
         {"type": "sensor.other.gnss", "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0},
         {"type": "sensor.other.imu", "id": "imu", **MOUNT}]  # fmt: skip


def _rgbs(n):
    return [_camera(sid=f"cam{i}") for i in range(n)]


@pytest.mark.parametrize(
    "entries, version, track, rule",
    [
        ([_camera(z=50.0)], "2.0", "SENSORS", "sensor rule 'mounts within 3 m of the car' (Leaderboard 2.x, SENSORS "
         "track): sensor 'front' is mounted 50.02 m from the vehicle's origin"),
        ([_camera(x=2.9, y=0.0, z=0.8)], "1.0", "SENSORS", "'mounts within 3 m of the car' (Leaderboard 1.0"),
        (_rgbs(9), "2.0", "SENSORS", "sensor rule 'at most 8 sensor.camera.rgb' (Leaderboard 2.x, SENSORS track): "
         "sensors() has 9"),
        (_rgbs(5), "2.0", "SENSORS_QUALIFIER", "'at most 4 sensor.camera.rgb' (Leaderboard 2.x, SENSORS_QUALIFIER"),
        (_rgbs(5), "1.0", "SENSORS", "'at most 4 sensor.camera.rgb' (Leaderboard 1.0, SENSORS track)"),
        ([*LEGAL, {"type": "sensor.other.gnss", "id": "gps2", "x": 0, "y": 0, "z": 0}], "2.0", "SENSORS",
         "'at most 1 sensor.other.gnss'"),
        ([_camera("sensor.camera.semantic_segmentation", "seg")], "2.0", "SENSORS", "sensor rule 'allowed types' "
         "(Leaderboard 2.x, SENSORS track): sensor 'seg' is a sensor.camera.semantic_segmentation, which "
         "Leaderboard 2.x does not accept"),
        ([_camera("sensor.camera.depth", "depth")], "1.0", "SENSORS", "sensor 'depth' is a sensor.camera.depth, "
         "which Leaderboard 1.0 does not accept"),
        ([{"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 1}], "2.0", "SENSORS",
         "'no map sensor on the SENSORS track'"),
        ([_camera(), _camera()], "2.0", "SENSORS", "'unique ids'"),
        (LEGAL, "1.0", "SENSORS_QUALIFIER", "Leaderboard 1.0 has no track 'SENSORS_QUALIFIER'"),
    ],
)
def test_the_leaderboards_sensor_rules_refuse_with_the_rule_named(entries, version, track, rule):
    with pytest.raises(cs.SensorRuleError) as err:
        cs.check_sensor_rules(entries, version, track)
    assert rule in str(err.value) and "\n" not in str(err.value)


def test_what_the_leaderboard_accepts_passes_its_rules():
    for version in ("1.0", "2.0"):
        cs.check_sensor_rules(LEGAL + _rgbs(3), version, "SENSORS")
    cs.check_sensor_rules(_rgbs(8), "2.0", "SENSORS")
    # the map sensor and LiDAR are the Leaderboard's (MAP track): allowed by its rules, refused by sumodrive's
    entries = [*LEGAL, {"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 1},
               {"type": "sensor.lidar.ray_cast", "id": "lidar", **MOUNT}]  # fmt: skip
    cs.check_sensor_rules(entries, "2.0", "MAP")
    with pytest.raises(ValueError, match="OpenDRIVE"):
        cs.parse_sensors(entries)
    # the radius is |(x, y, z)| of a sensor that gives all three: exactly 3 m passes
    cs.check_sensor_rules([_camera(x=3.0, y=0.0, z=0.0)], "2.0", "SENSORS")
