"""sumodrive's stand-in for CARLA's Python API, what a Leaderboard agent uses without a CARLA
server: ``Vector3D`` / ``Location``, ``Rotation``, ``Transform``, ``VehicleControl`` and
``GeoLocation``, with CARLA's constructor arguments, attributes and axes (x forward, y right, z up,
left-handed; angles in degrees, yaw clockwise seen from above, pitch positive up, roll positive
with the right side down). Anything that talks to a server (``Client``, ``World``, actors, sensors)
is absent.
"""

from __future__ import annotations

import math


class Vector3D:
    """A 3-D vector [m] with CARLA's arithmetic and helpers."""

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> None:
        self.x, self.y, self.z = float(x), float(y), float(z)

    def __add__(self, other):
        return type(self)(self.x + other.x, self.y + other.y, self.z + other.z)

    def __sub__(self, other):
        return type(self)(self.x - other.x, self.y - other.y, self.z - other.z)

    def __mul__(self, k: float):
        return type(self)(self.x * k, self.y * k, self.z * k)

    __rmul__ = __mul__

    def __truediv__(self, k: float):
        return type(self)(self.x / k, self.y / k, self.z / k)

    def __eq__(self, other) -> bool:
        return isinstance(other, Vector3D) and (self.x, self.y, self.z) == (other.x, other.y, other.z)

    def __ne__(self, other) -> bool:
        return not self == other

    __hash__ = None

    def __repr__(self) -> str:
        return f"{type(self).__name__}(x={self.x:.6f}, y={self.y:.6f}, z={self.z:.6f})"

    def length(self) -> float:
        return math.sqrt(self.x**2 + self.y**2 + self.z**2)

    def squared_length(self) -> float:
        return self.x**2 + self.y**2 + self.z**2

    def distance(self, other) -> float:
        return (self - other).length()

    def distance_squared(self, other) -> float:
        return (self - other).squared_length()

    def distance_2d(self, other) -> float:
        return math.hypot(self.x - other.x, self.y - other.y)

    def dot(self, other) -> float:
        return self.x * other.x + self.y * other.y + self.z * other.z

    def cross(self, other):
        return type(self)(self.y * other.z - self.z * other.y, self.z * other.x - self.x * other.z,
                          self.x * other.y - self.y * other.x)  # fmt: skip

    def make_unit_vector(self):
        n = self.length()
        return type(self)(self.x / n, self.y / n, self.z / n) if n > 0.0 else type(self)()


class Location(Vector3D):
    """A point in CARLA's frame [m]."""


class Rotation:
    """Angles [deg]: ``Rotation(pitch, yaw, roll)`` as CARLA orders them."""

    def __init__(self, pitch: float = 0.0, yaw: float = 0.0, roll: float = 0.0) -> None:
        self.pitch, self.yaw, self.roll = float(pitch), float(yaw), float(roll)

    def __eq__(self, other) -> bool:
        return isinstance(other, Rotation) and (self.pitch, self.yaw, self.roll) == (other.pitch, other.yaw, other.roll)

    __hash__ = None

    def __repr__(self) -> str:
        return f"Rotation(pitch={self.pitch:.6f}, yaw={self.yaw:.6f}, roll={self.roll:.6f})"

    def _axes(self) -> tuple[Vector3D, Vector3D, Vector3D]:
        p, y, r = math.radians(self.pitch), math.radians(self.yaw), math.radians(self.roll)
        cp, sp, cy, sy, cr, sr = math.cos(p), math.sin(p), math.cos(y), math.sin(y), math.cos(r), math.sin(r)
        return (
            Vector3D(cp * cy, cp * sy, sp),
            Vector3D(cy * sp * sr - sy * cr, sy * sp * sr + cy * cr, -cp * sr),
            Vector3D(-cy * sp * cr - sy * sr, -sy * sp * cr + cy * sr, cp * cr),
        )

    def get_forward_vector(self) -> Vector3D:
        return self._axes()[0]

    def get_right_vector(self) -> Vector3D:
        return self._axes()[1]

    def get_up_vector(self) -> Vector3D:
        return self._axes()[2]


class Transform:
    """A pose: ``Transform(location, rotation)``."""

    def __init__(self, location: Location | None = None, rotation: Rotation | None = None) -> None:
        self.location = location if location is not None else Location()
        self.rotation = rotation if rotation is not None else Rotation()

    def __repr__(self) -> str:
        return f"Transform({self.location!r}, {self.rotation!r})"

    def get_forward_vector(self) -> Vector3D:
        return self.rotation.get_forward_vector()

    def get_right_vector(self) -> Vector3D:
        return self.rotation.get_right_vector()

    def get_up_vector(self) -> Vector3D:
        return self.rotation.get_up_vector()

    def transform(self, point: Vector3D) -> Location:
        """``point`` given in this transform's frame, in its parent's (a new ``Location``)."""
        f, r, u = self.rotation._axes()
        loc = self.location
        return Location(loc.x + f.x * point.x + r.x * point.y + u.x * point.z,
                        loc.y + f.y * point.x + r.y * point.y + u.y * point.z,
                        loc.z + f.z * point.x + r.z * point.y + u.z * point.z)  # fmt: skip

    def get_matrix(self) -> list[list[float]]:
        """4 x 4 local-to-parent matrix (rows)."""
        f, r, u = self.rotation._axes()
        loc = self.location
        return [[f.x, r.x, u.x, loc.x], [f.y, r.y, u.y, loc.y], [f.z, r.z, u.z, loc.z], [0.0, 0.0, 0.0, 1.0]]

    def get_inverse_matrix(self) -> list[list[float]]:
        """4 x 4 parent-to-local matrix (rows)."""
        f, r, u = self.rotation._axes()
        loc = self.location
        return [[f.x, f.y, f.z, -f.dot(loc)], [r.x, r.y, r.z, -r.dot(loc)], [u.x, u.y, u.z, -u.dot(loc)],
                [0.0, 0.0, 0.0, 1.0]]  # fmt: skip


class VehicleControl:
    """What ``run_step`` returns: throttle [0, 1], steer [-1, 1] (negative left), brake [0, 1], and
    CARLA's flags (sumodrive reads ``hand_brake`` as full brake and drives no reverse)."""

    def __init__(self, throttle: float = 0.0, steer: float = 0.0, brake: float = 0.0, hand_brake: bool = False,
                 reverse: bool = False, manual_gear_shift: bool = False, gear: int = 0) -> None:  # fmt: skip
        self.throttle, self.steer, self.brake = throttle, steer, brake
        self.hand_brake, self.reverse, self.manual_gear_shift, self.gear = hand_brake, reverse, manual_gear_shift, gear

    def __repr__(self) -> str:
        return (f"VehicleControl(throttle={self.throttle}, steer={self.steer}, brake={self.brake}, "
                f"hand_brake={self.hand_brake}, reverse={self.reverse})")  # fmt: skip


class GeoLocation:
    """latitude / longitude [deg], altitude [m]."""

    def __init__(self, latitude: float = 0.0, longitude: float = 0.0, altitude: float = 0.0) -> None:
        self.latitude, self.longitude, self.altitude = float(latitude), float(longitude), float(altitude)
