"""sumodrive's stand-in for CARLA's Python API, what a Leaderboard agent uses without a CARLA
server: the value types and their helpers -- ``Vector2D``, ``Vector3D`` / ``Location``,
``Rotation``, ``Transform``, ``GeoLocation``, ``Color``, ``VehicleControl`` -- and the
``ColorConverter`` names, with CARLA's constructor arguments, attributes, operators and axes (x
forward, y right, z up, left-handed; angles in degrees, yaw clockwise seen from above, pitch
positive up, roll positive with the right side down). Anything that talks to a server
(``Client``, ``World``, ``Map``, actors, sensors, ``carla.Image``) is absent.

As in CARLA's bindings: arithmetic on a ``Location`` gives a ``Vector3D`` (``abs`` keeps the
type); ``Transform.transform`` (a point, or a list of points in place), ``transform_vector`` and
``inverse_transform`` change the vector handed to them and return the result; the 4 x 4 matrices
are lists of rows. Unlike CARLA, numbers are Python floats, not float32.
"""

from __future__ import annotations

import enum
import math


def _num(v) -> float:
    return float(v)


class Vector2D:
    """A 2-D vector: ``+``, ``-``, ``*`` and ``/`` by a number (``k / v`` too), ``==``, ``length``,
    ``squared_length``, ``make_unit_vector``."""

    def __init__(self, x: float = 0.0, y: float = 0.0) -> None:
        self.x, self.y = _num(x), _num(y)

    def __add__(self, other: Vector2D) -> Vector2D:
        return Vector2D(self.x + other.x, self.y + other.y)

    def __sub__(self, other: Vector2D) -> Vector2D:
        return Vector2D(self.x - other.x, self.y - other.y)

    def __mul__(self, k: float) -> Vector2D:
        return Vector2D(self.x * k, self.y * k)

    __rmul__ = __mul__

    def __truediv__(self, k: float) -> Vector2D:
        return Vector2D(self.x / k, self.y / k)

    def __rtruediv__(self, k: float) -> Vector2D:
        return Vector2D(k / self.x, k / self.y)

    def __eq__(self, other) -> bool:
        return isinstance(other, Vector2D) and (self.x, self.y) == (other.x, other.y)

    def __ne__(self, other) -> bool:
        return not self == other

    __hash__ = None

    def __repr__(self) -> str:
        return f"Vector2D(x={self.x:.6f}, y={self.y:.6f})"

    def squared_length(self) -> float:
        return self.x * self.x + self.y * self.y

    def length(self) -> float:
        return math.sqrt(self.squared_length())

    def make_unit_vector(self) -> Vector2D:
        n = self.length()
        return Vector2D(self.x / n, self.y / n) if n > 0.0 else Vector2D()


class Vector3D:
    """A 3-D vector [m] with CARLA's arithmetic and helpers; ``Vector3D(other_vector)`` copies."""

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> None:
        if isinstance(x, Vector3D):  # CARLA's Vector3D(rhs) / Location(rhs)
            x, y, z = x.x, x.y, x.z
        self.x, self.y, self.z = _num(x), _num(y), _num(z)

    def __add__(self, other: Vector3D) -> Vector3D:
        return Vector3D(self.x + other.x, self.y + other.y, self.z + other.z)

    def __sub__(self, other: Vector3D) -> Vector3D:
        return Vector3D(self.x - other.x, self.y - other.y, self.z - other.z)

    def __mul__(self, k: float) -> Vector3D:
        return Vector3D(self.x * k, self.y * k, self.z * k)

    __rmul__ = __mul__

    def __truediv__(self, k: float) -> Vector3D:
        return Vector3D(self.x / k, self.y / k, self.z / k)

    def __rtruediv__(self, k: float) -> Vector3D:
        return Vector3D(k / self.x, k / self.y, k / self.z)

    def __abs__(self):
        return type(self)(abs(self.x), abs(self.y), abs(self.z))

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

    def distance(self, other: Vector3D) -> float:
        return (self - other).length()

    def distance_squared(self, other: Vector3D) -> float:
        return (self - other).squared_length()

    def distance_2d(self, other: Vector3D) -> float:
        return math.hypot(self.x - other.x, self.y - other.y)

    def distance_squared_2d(self, other: Vector3D) -> float:
        return (self.x - other.x) ** 2 + (self.y - other.y) ** 2

    def dot(self, other: Vector3D) -> float:
        return self.x * other.x + self.y * other.y + self.z * other.z

    def dot_2d(self, other: Vector3D) -> float:
        return self.x * other.x + self.y * other.y

    def cross(self, other: Vector3D) -> Vector3D:
        return Vector3D(self.y * other.z - self.z * other.y, self.z * other.x - self.x * other.z,
                        self.x * other.y - self.y * other.x)  # fmt: skip

    def get_vector_angle(self, other: Vector3D) -> float:
        """The angle between the two vectors [rad], in [0, pi]."""
        n = self.length() * other.length()
        return math.acos(max(-1.0, min(1.0, self.dot(other) / n))) if n > 0.0 else 0.0

    def make_unit_vector(self) -> Vector3D:
        n = self.length()
        return Vector3D(self.x / n, self.y / n, self.z / n) if n > 0.0 else Vector3D()

    def _set(self, v: Vector3D) -> None:
        self.x, self.y, self.z = v.x, v.y, v.z


class Location(Vector3D):
    """A point in CARLA's frame [m]: a ``Vector3D`` with ``distance`` and ``abs`` of its own type."""


class Rotation:
    """Angles [deg]: ``Rotation(pitch, yaw, roll)`` as CARLA orders them."""

    def __init__(self, pitch: float = 0.0, yaw: float = 0.0, roll: float = 0.0) -> None:
        self.pitch, self.yaw, self.roll = _num(pitch), _num(yaw), _num(roll)

    def __eq__(self, other) -> bool:
        return isinstance(other, Rotation) and (self.pitch, self.yaw, self.roll) == (other.pitch, other.yaw, other.roll)

    def __ne__(self, other) -> bool:
        return not self == other

    __hash__ = None

    def __repr__(self) -> str:
        return f"Rotation(pitch={self.pitch:.6f}, yaw={self.yaw:.6f}, roll={self.roll:.6f})"

    def _axes(self) -> tuple[Vector3D, Vector3D, Vector3D]:
        """The body's forward, right and up axes in the parent frame: yaw about z, then pitch, then roll."""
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
    """A pose: ``Transform(location, rotation)``; maps points of its own (local) frame to its
    parent's and back."""

    def __init__(self, location: Location | None = None, rotation: Rotation | None = None) -> None:
        self.location = location if location is not None else Location()
        self.rotation = rotation if rotation is not None else Rotation()

    def __eq__(self, other) -> bool:
        return isinstance(other, Transform) and self.location == other.location and self.rotation == other.rotation

    def __ne__(self, other) -> bool:
        return not self == other

    __hash__ = None

    def __repr__(self) -> str:
        return f"Transform({self.location!r}, {self.rotation!r})"

    def get_forward_vector(self) -> Vector3D:
        return self.rotation.get_forward_vector()

    def get_right_vector(self) -> Vector3D:
        return self.rotation.get_right_vector()

    def get_up_vector(self) -> Vector3D:
        return self.rotation.get_up_vector()

    def _rotate(self, v: Vector3D) -> Vector3D:
        f, r, u = self.rotation._axes()
        return Vector3D(f.x * v.x + r.x * v.y + u.x * v.z, f.y * v.x + r.y * v.y + u.y * v.z,
                        f.z * v.x + r.z * v.y + u.z * v.z)  # fmt: skip

    def transform(self, in_point):
        """A point of this transform's frame in its parent's: ``in_point`` (a ``Vector3D`` /
        ``Location``) is changed to it and a ``Vector3D`` of it returned; a list of points is changed
        in place."""
        if isinstance(in_point, list):
            for p in in_point:
                self.transform(p)
            return None
        out = self._rotate(in_point) + self.location
        in_point._set(out)
        return out

    def transform_vector(self, in_vector: Vector3D) -> Vector3D:
        """A vector of this transform's frame in its parent's (rotation only: a velocity, say);
        ``in_vector`` is changed to it too."""
        out = self._rotate(in_vector)
        in_vector._set(out)
        return out

    def inverse_transform(self, in_point: Vector3D) -> Vector3D:
        """A point of the parent's frame in this transform's (``transform`` undone); ``in_point``
        is changed to it too."""
        f, r, u = self.rotation._axes()
        d = in_point - self.location
        out = Vector3D(f.dot(d), r.dot(d), u.dot(d))
        in_point._set(out)
        return out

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


class GeoLocation:
    """latitude / longitude [deg], altitude [m]."""

    def __init__(self, latitude: float = 0.0, longitude: float = 0.0, altitude: float = 0.0) -> None:
        self.latitude, self.longitude, self.altitude = _num(latitude), _num(longitude), _num(altitude)

    def __eq__(self, other) -> bool:
        return isinstance(other, GeoLocation) and (self.latitude, self.longitude, self.altitude) == \
            (other.latitude, other.longitude, other.altitude)  # fmt: skip

    def __ne__(self, other) -> bool:
        return not self == other

    __hash__ = None

    def __repr__(self) -> str:
        return (f"GeoLocation(latitude={self.latitude:.6f}, longitude={self.longitude:.6f}, "
                f"altitude={self.altitude:.6f})")  # fmt: skip


class Color:
    """An RGBA colour, 0-255 each (``a`` 255 by default)."""

    def __init__(self, r: int = 0, g: int = 0, b: int = 0, a: int = 255) -> None:
        self.r, self.g, self.b, self.a = int(r), int(g), int(b), int(a)

    def __eq__(self, other) -> bool:
        return isinstance(other, Color) and (self.r, self.g, self.b, self.a) == (other.r, other.g, other.b, other.a)

    def __ne__(self, other) -> bool:
        return not self == other

    __hash__ = None

    def __repr__(self) -> str:
        return f"Color({self.r},{self.g},{self.b},{self.a})"


class ColorConverter(enum.Enum):
    """The names of CARLA's image conversions (``carla.Image.convert``). sumodrive hands cameras'
    data as numpy arrays in CARLA's raw encodings, not ``carla.Image``s, so these only name them."""

    Raw = "Raw"
    Depth = "Depth"
    LogarithmicDepth = "LogarithmicDepth"
    CityScapesPalette = "CityScapesPalette"


class VehicleControl:
    """What ``run_step`` returns: throttle [0, 1], steer [-1, 1] (negative left), brake [0, 1], and
    CARLA's flags (sumodrive reads ``hand_brake`` as full brake and drives no reverse)."""

    def __init__(self, throttle: float = 0.0, steer: float = 0.0, brake: float = 0.0, hand_brake: bool = False,
                 reverse: bool = False, manual_gear_shift: bool = False, gear: int = 0) -> None:  # fmt: skip
        self.throttle, self.steer, self.brake = throttle, steer, brake
        self.hand_brake, self.reverse, self.manual_gear_shift, self.gear = hand_brake, reverse, manual_gear_shift, gear

    def _fields(self) -> tuple:
        return (self.throttle, self.steer, self.brake, self.hand_brake, self.reverse, self.manual_gear_shift,
                self.gear)  # fmt: skip

    def __eq__(self, other) -> bool:
        return isinstance(other, VehicleControl) and self._fields() == other._fields()

    def __ne__(self, other) -> bool:
        return not self == other

    __hash__ = None

    def __repr__(self) -> str:
        return (f"VehicleControl(throttle={self.throttle}, steer={self.steer}, brake={self.brake}, "
                f"hand_brake={self.hand_brake}, reverse={self.reverse})")  # fmt: skip
