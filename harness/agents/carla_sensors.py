"""CARLA's sensor vocabulary in sumodrive's terms, for Leaderboard agents (``harness.agents.leaderboard``).

Pure functions and small state, no simulation:

* ``check_sensor_rules``: the Leaderboard's own rules for a ``sensors()`` list, per version and
  track (the types allowed, how many of each, mounts within 3 m of the car's origin), as its agent
  wrapper's ``validate_sensor_configuration`` applies them to the first route's list;
* ``parse_sensors``: a Leaderboard agent's ``sensors()`` list -> ``SensorSpec`` tuples, checked
  (the keys the Leaderboard's agent wrapper reads, unique ids, supported types);
* ``camera_rig``: the camera sensors as sumodrive ``CameraSpec``s -- sensors with the same pose,
  size and field of view share one rendered camera -- and the modalities to render;
* CARLA's image encodings of rendered frames (``bgra_rgb``, ``bgra_seg``, ``bgra_depth``): RGB as
  BGRA, semantic segmentation with the label id in the red channel (byte 2), depth as
  ``(R + 256 G + 65536 B) / (2^24 - 1) * 1000 m``;
* GNSS: a CARLA location -> latitude / longitude by the Leaderboard's Mercator conversion about a
  town's geo-reference (``GEO_REFERENCE``);
* ``ImuState``: accelerometer (gravity included), gyroscope and compass from successive poses.

Axes. CARLA's world and vehicle frames are left-handed: x forward / east, y right / south, z up;
its yaw turns clockwise seen from above. sumodrive's are right-handed (y left / north, headings
counter-clockwise). So a CARLA point is ``(x, -y, z)`` of sumodrive's, a CARLA yaw is minus a
sumodrive heading (in degrees), and pitch (positive up) and roll (positive: right side down) mean
the same in both (``CameraSpec``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumodrive.harness.core.types import CameraSpec

RGB, SEG, DEPTH = "sensor.camera.rgb", "sensor.camera.semantic_segmentation", "sensor.camera.depth"
SPEEDOMETER, GNSS, IMU = "sensor.speedometer", "sensor.other.gnss", "sensor.other.imu"
#: CARLA camera type -> the renderer's modality.
CAMERA_MODALITY = {RGB: "rgb", SEG: "seg", DEPTH: "depth"}
SUPPORTED = (RGB, SEG, DEPTH, SPEEDOMETER, GNSS, IMU)
#: Types a Leaderboard agent may ask for that sumodrive does not simulate, and why.
UNSUPPORTED = {
    "sensor.lidar.ray_cast": "sumodrive simulates no LiDAR",
    "sensor.lidar.ray_cast_semantic": "sumodrive simulates no LiDAR",
    "sensor.other.radar": "sumodrive simulates no radar",
    "sensor.opendrive_map": "sumodrive has no OpenDRIVE map (the MAP track)",
}
#: Keys the Leaderboard's agent wrapper reads from each kind of sensor spec.
_REQUIRED = {
    RGB: ("x", "y", "z", "roll", "pitch", "yaw", "width", "height", "fov"),
    SEG: ("x", "y", "z", "roll", "pitch", "yaw", "width", "height", "fov"),
    DEPTH: ("x", "y", "z", "roll", "pitch", "yaw", "width", "height", "fov"),
    SPEEDOMETER: (),
    GNSS: ("x", "y", "z"),
    IMU: ("x", "y", "z", "roll", "pitch", "yaw"),
}

# ------------------------------------------------------------------ the Leaderboard's sensor rules
# Facts of leaderboard/autoagents/agent_wrapper.py (validate_sensor_configuration,
# MAX_ALLOWED_RADIUS_SENSOR, SENSORS_LIMITS, QUALIFIER_SENSORS_LIMITS, the allowed types) on the
# leaderboard-1.0, leaderboard-2.0, leaderboard-2.1 and master branches of carla-simulator/leaderboard
# (2.0, 2.1 and master agree); the evaluator applies them to the sensors() of the first route.

MAP_SENSOR = "sensor.opendrive_map"
#: Leaderboard versions by the style an agent is built in (``harness.agents.leaderboard``): 2.0 and 2.1 share the rules.
RULE_VERSIONS = {"1.0": "Leaderboard 1.0", "2.0": "Leaderboard 2.x"}
#: The tracks each version has (``Track`` of its ``autonomous_agent.py``).
TRACKS = {"1.0": ("SENSORS", "MAP"), "2.0": ("SENSORS", "MAP", "SENSORS_QUALIFIER", "MAP_QUALIFIER")}
#: [m] no mount farther than this from the vehicle's origin, |(x, y, z)| (a sensor that gives all three).
MAX_MOUNT_RADIUS_M = 3.0
#: The sensor types each version accepts at all (an exact match of ``type``); 1.0's list has a bare
#: ``sensor.camera``, which no CARLA blueprint is. Neither accepts segmentation or depth cameras.
ALLOWED_TYPES = {
    "1.0": (MAP_SENSOR, SPEEDOMETER, RGB, "sensor.camera", "sensor.lidar.ray_cast", "sensor.other.radar", GNSS, IMU),
    "2.0": (RGB, "sensor.lidar.ray_cast", "sensor.other.radar", GNSS, IMU, MAP_SENSOR, SPEEDOMETER),
}
_LIMITS_1 = {RGB: 4, "sensor.lidar.ray_cast": 1, "sensor.other.radar": 2, GNSS: 1, IMU: 1, MAP_SENSOR: 1,
             SPEEDOMETER: 1}  # fmt: skip
#: The most sensors of a type, per (version, track); a type not listed has no limit of its own.
TYPE_LIMITS = {
    ("1.0", "SENSORS"): _LIMITS_1,
    ("1.0", "MAP"): _LIMITS_1,
    ("2.0", "SENSORS"): {RGB: 8, "sensor.lidar.ray_cast": 2, "sensor.other.radar": 4, GNSS: 1, IMU: 1, MAP_SENSOR: 1,
                         SPEEDOMETER: 1},
    ("2.0", "SENSORS_QUALIFIER"): _LIMITS_1,
    ("2.0", "MAP_QUALIFIER"): _LIMITS_1,
}  # fmt: skip
TYPE_LIMITS[("2.0", "MAP")] = TYPE_LIMITS[("2.0", "SENSORS")]


class SensorRuleError(ValueError):
    """A ``sensors()`` list the Leaderboard would refuse; the one-line message names the rule."""


def _kind_and_id(n: int, entry: object) -> tuple[str, str]:
    if not isinstance(entry, dict) or "type" not in entry or "id" not in entry:
        raise ValueError(f"sensors()[{n}] is not a dict with 'type' and 'id': {str(entry)[:80]}")
    return str(entry["type"]), str(entry["id"])


def check_sensor_rules(entries: object, version: str, track: str) -> None:
    """Refuse, with a ``SensorRuleError`` naming the rule, a ``sensors()`` list that the Leaderboard
    of ``version`` (an agent's style: ``1.0`` or ``2.0`` for 2.x) refuses on ``track``: the
    checks and their order are the Leaderboard's -- per sensor a duplicated id, the map sensor on
    the SENSORS track, a type the version does not accept, a mount farther than 3 m from the car's
    origin; then the count of each type against the track's limit."""
    if version not in RULE_VERSIONS:
        raise ValueError(f"no Leaderboard sensor rules for version {version!r}; expected one of {tuple(RULE_VERSIONS)}")
    lb = RULE_VERSIONS[version]
    if track not in TRACKS[version]:
        raise SensorRuleError(f"{lb} has no track {track!r} (its tracks: {', '.join(TRACKS[version])}); set the "
                              "agent's self.track to one of them")  # fmt: skip
    if not isinstance(entries, list | tuple):
        raise ValueError(f"sensors() returned {type(entries).__name__}, not a list of sensor dicts")
    where = f"{lb}, {track} track"
    seen: set[str] = set()
    count: dict[str, int] = {}
    for n, entry in enumerate(entries):
        kind, sid = _kind_and_id(n, entry)
        if sid in seen:
            raise SensorRuleError(f"sensor rule 'unique ids' ({where}): the id {sid!r} is used twice")
        seen.add(sid)
        if track == "SENSORS" and kind.startswith(MAP_SENSOR):
            raise SensorRuleError(f"sensor rule 'no map sensor on the SENSORS track' ({where}): sensor {sid!r} is a "
                                  f"{kind}")  # fmt: skip
        if kind not in ALLOWED_TYPES[version]:
            raise SensorRuleError(f"sensor rule 'allowed types' ({where}): sensor {sid!r} is a {kind}, which {lb} "
                                  f"does not accept (it accepts {', '.join(ALLOWED_TYPES[version])})")  # fmt: skip
        if all(k in entry for k in ("x", "y", "z")):
            try:
                radius = math.sqrt(float(entry["x"]) ** 2 + float(entry["y"]) ** 2 + float(entry["z"]) ** 2)
            except (TypeError, ValueError):
                radius = 0.0  # not numbers: parse_sensors names that
            if radius > MAX_MOUNT_RADIUS_M:
                raise SensorRuleError(f"sensor rule 'mounts within {MAX_MOUNT_RADIUS_M:g} m of the car' ({where}): "
                                      f"sensor {sid!r} is mounted {radius:.2f} m from the vehicle's origin "
                                      f"(x, y, z = {entry['x']}, {entry['y']}, {entry['z']})")  # fmt: skip
        count[kind] = count.get(kind, 0) + 1
    for kind, most in TYPE_LIMITS[(version, track)].items():
        if count.get(kind, 0) > most:
            raise SensorRuleError(f"sensor rule 'at most {most} {kind}' ({where}): sensors() has {count[kind]}")


#: Geo-reference of every town: (latitude, longitude, altitude) of its origin [deg, deg, m]. The
#: same as CARLA's own towns since 0.9.10 (OpenDRIVE ``+lat_0=0 +lon_0=0``), the reference that
#: agents with a hard-coded GNSS-to-metres conversion were written for.
GEO_REFERENCE: dict[str, tuple[float, float, float]] = {
    "town01": (0.0, 0.0, 0.0),
    "town02": (0.0, 0.0, 0.0),
    "town05": (0.0, 0.0, 0.0),
}
EARTH_RADIUS_EQUA_M = 6378137.0  # [m] the equatorial radius of CARLA's and the Leaderboard's conversion
GRAVITY_MPS2 = 9.81  # [m/s^2] what CARLA's accelerometer adds on its z axis
#: Noise the Leaderboard's agent wrapper sets on its sensors: GNSS latitude / longitude [deg] and
#: altitude [m], accelerometer x / y / z [m/s^2], gyroscope x / y / z [rad/s] (standard deviations).
GNSS_NOISE_STD = (0.000005, 0.000005, 0.000005)
ACCEL_NOISE_STD = (0.001, 0.001, 0.015)
GYRO_NOISE_STD = (0.001, 0.001, 0.001)


@dataclass(frozen=True)
class SensorSpec:
    """One entry of an agent's ``sensors()`` in CARLA's terms: ``kind`` (the CARLA type), ``id``, the
    mount in the vehicle frame (x forward, y right, z up [m]; roll / pitch / yaw [deg], CARLA's
    signs) and, for cameras, the image size [px] and horizontal field of view [deg]."""

    kind: str
    id: str
    x_m: float = 0.0
    y_m: float = 0.0
    z_m: float = 0.0
    roll_deg: float = 0.0
    pitch_deg: float = 0.0
    yaw_deg: float = 0.0
    width_px: int = 0
    height_px: int = 0
    fov_deg: float = 0.0

    @property
    def is_camera(self) -> bool:
        return self.kind in CAMERA_MODALITY


def parse_sensors(entries: object) -> tuple[SensorSpec, ...]:
    """Check an agent's ``sensors()`` list and read it into ``SensorSpec``s, in its order; a
    ``ValueError`` with a one-line message names the first entry that cannot be simulated."""
    if not isinstance(entries, list | tuple):
        raise ValueError(f"sensors() returned {type(entries).__name__}, not a list of sensor dicts")
    out: list[SensorSpec] = []
    seen: set[str] = set()
    for n, entry in enumerate(entries):
        kind, sid = _kind_and_id(n, entry)
        if sid in seen:
            raise ValueError(f"sensors() has the id {sid!r} twice (a duplicated sensor tag); give each its own id")
        seen.add(sid)
        if kind in UNSUPPORTED:
            raise ValueError(f"sensor {sid!r} is a {kind}: {UNSUPPORTED[kind]}; supported: {', '.join(SUPPORTED)}")
        if kind not in SUPPORTED:
            raise ValueError(f"sensor {sid!r} has the unknown type {kind!r}; supported: {', '.join(SUPPORTED)}")
        missing = [k for k in _REQUIRED[kind] if k not in entry]
        if missing:
            raise ValueError(f"sensor {sid!r} ({kind}) lacks {', '.join(map(repr, missing))}, which the Leaderboard "
                             "reads for it")  # fmt: skip
        try:
            values = {k: float(entry[k]) for k in _REQUIRED[kind]}
        except (TypeError, ValueError):
            raise ValueError(f"sensor {sid!r}: {', '.join(_REQUIRED[kind])} must be numbers") from None
        if not all(math.isfinite(v) for v in values.values()):
            raise ValueError(f"sensor {sid!r}: non-finite mount or size {values}")
        spec = SensorSpec(
            kind,
            sid,
            x_m=values.get("x", 0.0),
            y_m=values.get("y", 0.0),
            z_m=values.get("z", 0.0),
            roll_deg=values.get("roll", 0.0),
            pitch_deg=values.get("pitch", 0.0),
            yaw_deg=values.get("yaw", 0.0),
            width_px=int(values.get("width", 0)),
            height_px=int(values.get("height", 0)),
            fov_deg=values.get("fov", 0.0),
        )
        if spec.is_camera and not (spec.width_px > 0 and spec.height_px > 0 and 0.0 < spec.fov_deg < 180.0):
            raise ValueError(f"camera {sid!r}: width and height must be positive and 0 < fov < 180, got "
                             f"{spec.width_px}x{spec.height_px}, fov {spec.fov_deg:g}")  # fmt: skip
        out.append(spec)
    return tuple(out)


def camera_spec(sensor: SensorSpec, name: str) -> CameraSpec:
    """The sumodrive camera of a CARLA camera sensor: y and yaw mirrored, pitch and roll as they are."""
    return CameraSpec(name, sensor.width_px, sensor.height_px, sensor.fov_deg, 0.0 - sensor.yaw_deg, sensor.x_m,
                      0.0 - sensor.y_m, sensor.z_m, sensor.pitch_deg, sensor.roll_deg)  # fmt: skip


def camera_rig(sensors: tuple[SensorSpec, ...]) -> tuple[tuple[CameraSpec, ...], frozenset[str], dict[str, str]]:
    """(cameras to render, modalities to render, sensor id -> camera name). Camera sensors with the
    same mount, size and field of view share one camera, named after the first of them."""
    cameras: dict[tuple, CameraSpec] = {}
    owner: dict[str, str] = {}
    modalities: set[str] = set()
    for s in sensors:
        if not s.is_camera:
            continue
        key = (s.x_m, s.y_m, s.z_m, s.roll_deg, s.pitch_deg, s.yaw_deg, s.width_px, s.height_px, s.fov_deg)
        if key not in cameras:
            cameras[key] = camera_spec(s, s.id)
        owner[s.id] = cameras[key].name
        modalities.add(CAMERA_MODALITY[s.kind])
    return tuple(cameras.values()), frozenset(modalities), owner


# ------------------------------------------------------------------ image encodings


def _bgra(h: int, w: int) -> np.ndarray:
    out = np.empty((h, w, 4), np.uint8)
    out[..., 3] = 255
    return out


def bgra_rgb(rgb: np.ndarray) -> np.ndarray:
    """A rendered ``rgb (H, W, 3) uint8`` as CARLA's camera gives it: ``(H, W, 4) uint8`` BGRA."""
    out = _bgra(*rgb.shape[:2])
    out[..., :3] = rgb[..., ::-1]
    return out


def bgra_seg(seg: np.ndarray) -> np.ndarray:
    """Label ids ``seg (H, W) uint8`` as CARLA's raw semantic segmentation: BGRA with the id in R
    (byte 2), B = G = 0."""
    out = _bgra(*seg.shape)
    out[..., 0] = 0
    out[..., 1] = 0
    out[..., 2] = seg
    return out


def bgra_depth(depth: np.ndarray) -> np.ndarray:
    """Depth along the optical axis ``depth (H, W)`` [m] as CARLA's raw depth: BGRA of the 24-bit
    value ``round(d / 1000 m * (2^24 - 1))`` (R low byte, G middle, B high); 1000 m and beyond
    (the sky) encode as 1000 m."""
    from sumodrive.render.io import encode_depth_carla  # (cv2) only once a depth camera is read

    return bgra_rgb(encode_depth_carla(depth))


def decode_bgra_depth(bgra: np.ndarray) -> np.ndarray:
    """CARLA's raw depth ``(H, W, 4) uint8`` BGRA -> ``(H, W) float64`` metres."""
    b = np.asarray(bgra, dtype=np.float64)
    return (b[..., 2] + 256.0 * b[..., 1] + 65536.0 * b[..., 0]) / ((1 << 24) - 1) * 1000.0


# ------------------------------------------------------------------ poses, GNSS


def carla_rotation(pitch_deg: float, yaw_deg: float, roll_deg: float) -> np.ndarray:
    """(3, 3) rotation whose columns are a CARLA body's forward, right and up axes in its parent's
    (CARLA's) frame, for a CARLA ``Rotation``: yaw about z, then pitch, then roll."""
    p, y, r = math.radians(pitch_deg), math.radians(yaw_deg), math.radians(roll_deg)
    cp, sp, cy, sy, cr, sr = math.cos(p), math.sin(p), math.cos(y), math.sin(y), math.cos(r), math.sin(r)
    return np.array(
        [
            [cp * cy, cy * sp * sr - sy * cr, -cy * sp * cr - sy * sr],
            [cp * sy, sy * sp * sr + cy * cr, -sy * sp * cr + cy * sr],
            [sp, -cp * sr, cp * cr],
        ]
    )


def sensor_world_xyz(x_m: float, y_m: float, heading_rad: float, sensor: SensorSpec) -> np.ndarray:
    """(3,) sumodrive world position of a sensor mounted on an ego at ``(x_m, y_m, heading_rad)``."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    fwd, left = sensor.x_m, -sensor.y_m
    return np.array([x_m + c * fwd - s * left, y_m + s * fwd + c * left, sensor.z_m])


def location_to_gps(lat_ref: float, lon_ref: float, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Latitude and longitude [deg] of CARLA world locations ``(x, y)`` [m] (arrays or floats) about
    the geo-reference ``(lat_ref, lon_ref)``: Mercator at the reference's scale, the reference's
    Mercator point moved by x east and by y south, as CARLA's GNSS and the Leaderboard's route do."""
    scale = math.cos(math.radians(lat_ref))
    r = scale * EARTH_RADIUS_EQUA_M
    mx = r * math.radians(lon_ref) + np.asarray(x, dtype=np.float64)
    my = r * math.log(math.tan(math.pi / 4.0 + math.radians(lat_ref) / 2.0)) - np.asarray(y, dtype=np.float64)
    lon = np.degrees(mx / r)
    lat = np.degrees(2.0 * np.arctan(np.exp(my / r))) - 90.0
    return lat, lon


def gps_to_location(lat_ref: float, lon_ref: float, lat: np.ndarray, lon: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverse of ``location_to_gps``: CARLA world ``(x, y)`` [m] of latitudes and longitudes [deg]."""
    scale = math.cos(math.radians(lat_ref))
    r = scale * EARTH_RADIUS_EQUA_M
    x = r * np.radians(np.asarray(lon, dtype=np.float64)) - r * math.radians(lon_ref)
    my = r * np.log(np.tan(math.pi / 4.0 + np.radians(np.asarray(lat, dtype=np.float64)) / 2.0))
    y = r * math.log(math.tan(math.pi / 4.0 + math.radians(lat_ref) / 2.0)) - my
    return x, y


def geo_reference(town: str) -> tuple[float, float, float]:
    """The town's (latitude, longitude, altitude) origin; a ``ValueError`` for a town without one."""
    if town not in GEO_REFERENCE:
        raise ValueError(f"town {town!r} has no geo-reference; add it to GEO_REFERENCE in {__name__}")
    return GEO_REFERENCE[town]


def gnss_reading(town: str, world_xyz: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """(3,) float64 [latitude, longitude, altitude] of a GNSS at sumodrive world ``world_xyz``, with
    the Leaderboard's noise drawn from ``rng``."""
    lat0, lon0, alt0 = geo_reference(town)
    lat, lon = location_to_gps(lat0, lon0, float(world_xyz[0]), -float(world_xyz[1]))
    noise = rng.normal(0.0, GNSS_NOISE_STD)
    return np.array([float(lat) + noise[0], float(lon) + noise[1], alt0 + float(world_xyz[2]) + noise[2]])


class ImuState:
    """CARLA's IMU from the poses of successive steps: ``reading`` gives the 7 numbers of the
    Leaderboard's IMU data, ``[ax, ay, az, gx, gy, gz, compass]``, in the sensor's (CARLA) frame:
    the acceleration [m/s^2] is the second difference of the sensor's last three positions plus
    gravity on the world's up axis (0 until three positions are known), the angular velocity
    [rad/s] the heading's change over the last step (about CARLA's z: positive turning right),
    both with the Leaderboard's noise; the compass [rad] is the sensor's forward axis clockwise
    from north, in [0, 2 pi)."""

    def __init__(self, sensor: SensorSpec, step_s: float) -> None:
        self.sensor = sensor
        self.step_s = float(step_s)
        self._xyz: list[np.ndarray] = []  # the sensor's last positions, oldest first (sumodrive world)
        self._heading: float | None = None

    def reading(self, x_m: float, y_m: float, heading_rad: float, rng: np.random.Generator) -> np.ndarray:
        s = self.sensor
        xyz = sensor_world_xyz(x_m, y_m, heading_rad, s)
        self._xyz = [*self._xyz[-2:], xyz]
        if len(self._xyz) == 3:
            p2, p1, p0 = self._xyz
            accel = (p0 - 2.0 * p1 + p2) / self.step_s**2
        else:
            accel = np.zeros(3)
        yaw_rate = 0.0 if self._heading is None else -_wrap(heading_rad - self._heading) / self.step_s
        self._heading = heading_rad
        rot = carla_rotation(s.pitch_deg, -math.degrees(heading_rad) + s.yaw_deg, s.roll_deg)
        accel_world = np.array([accel[0], -accel[1], accel[2] + GRAVITY_MPS2])  # CARLA's axes
        a = rot.T @ accel_world + rng.normal(0.0, ACCEL_NOISE_STD)
        g = rot.T @ np.array([0.0, 0.0, yaw_rate]) + rng.normal(0.0, GYRO_NOISE_STD)
        forward = rot[:, 0]  # CARLA world: x east, y south
        compass = math.atan2(forward[0], -forward[1]) % (2.0 * math.pi)
        compass = 0.0 if compass >= 2.0 * math.pi else compass  # -0 wraps to 2 pi in floats
        return np.array([a[0], a[1], a[2], g[0], g[1], g[2], compass], dtype=np.float64)


def _wrap(angle_rad: float) -> float:
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi
