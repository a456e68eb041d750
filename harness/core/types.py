"""Data that crosses package lines: frozen dataclasses of numpy arrays.

Conventions (``docs/architecture.md``):

* World frame = the SUMO network's coordinates: x east, y north, z up, metres.
* Headings are mathematical radians in the world frame: 0 = east (+x), counter-clockwise positive.
* Ego frame: x forward, y left, z up, origin at the car's centre on the ground.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: CIL++ high-level command codes.
CMD_LEFT, CMD_RIGHT, CMD_STRAIGHT, CMD_FOLLOW, CMD_CHANGE_LEFT, CMD_CHANGE_RIGHT = 1, 2, 3, 4, 5, 6
COMMAND_NAMES = {1: "left", 2: "right", 3: "straight", 4: "follow", 5: "change_left", 6: "change_right"}


@dataclass(frozen=True)
class Control:
    """One control command. ``steer`` in [-1, 1] (negative = left), ``throttle``/``brake`` in [0, 1]."""

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0

    def clipped(self) -> Control:
        return Control(
            float(np.clip(self.steer, -1.0, 1.0)),
            float(np.clip(self.throttle, 0.0, 1.0)),
            float(np.clip(self.brake, 0.0, 1.0)),
        )


@dataclass(frozen=True)
class CameraSpec:
    """A pinhole camera mounted on the ego.

    Pose in the ego frame (x forward, y left, z up, metres). The camera is turned by ``yaw_deg``
    about the ego's up axis (positive: to the left), then tilted by ``pitch_deg`` about its own
    right axis (positive: the optical axis up), then rolled by ``roll_deg`` about its optical axis
    (positive: clockwise as seen from behind the camera, its right side down) -- CARLA's order and
    signs of pitch and roll, with yaw and y mirrored (CARLA's y points right, its yaw turns right).
    ``fov_deg`` is the horizontal field of view.
    """

    name: str
    width_px: int = 300
    height_px: int = 300
    fov_deg: float = 60.0
    yaw_deg: float = 0.0
    x_m: float = 0.0
    y_m: float = 0.0
    z_m: float = 2.0
    pitch_deg: float = 0.0
    roll_deg: float = 0.0

    def intrinsics(self) -> np.ndarray:
        """(3, 3) pinhole matrix in pixels; pixel (u, v) has its centre at (u + 0.5, v + 0.5)."""
        f = 0.5 * self.width_px / np.tan(np.radians(self.fov_deg) / 2.0)
        return np.array([[f, 0.0, self.width_px / 2.0], [0.0, f, self.height_px / 2.0], [0.0, 0.0, 1.0]])


def default_rig(width_px: int = 300, height_px: int = 300, fov_deg: float = 60.0) -> tuple[CameraSpec, ...]:
    """The paper's rig: left / central / right, 60 deg each, at the car's centre, 2 m high."""
    return tuple(
        CameraSpec(name, width_px, height_px, fov_deg, yaw, 0.0, 0.0, 2.0)
        for name, yaw in (("left", 60.0), ("central", 0.0), ("right", -60.0))
    )


MODALITIES = ("rgb", "seg", "depth")


@dataclass(frozen=True)
class Sensors:
    """What an agent wants rendered: cameras, a subset of ``MODALITIES``, and ground truth or not."""

    cameras: tuple[CameraSpec, ...] = ()
    modalities: frozenset[str] = frozenset({"rgb"})
    privileged: bool = False


@dataclass(frozen=True)
class Pose:
    """Planar pose of a vehicle's centre: x, y metres, heading radians (0 = east, CCW)."""

    x_m: float
    y_m: float
    heading_rad: float


@dataclass(frozen=True)
class EpisodeInfo:
    suite: str
    town: str
    route_id: int
    weather: str
    seed: int
    n_commands: int
    step_s: float
    route_xy: np.ndarray  # (N, 2) metres, 1 m apart
    #: (N,) int8 CARLA ``RoadOption`` of each route point (``Route.road_option``); None outside evaluation
    road_option: np.ndarray | None = None


@dataclass(frozen=True)
class Snapshot:
    """The dynamic state of the world after one step, as plain arrays.

    Vehicles (``V`` of them, the ego excluded):
      vehicle_ids (V,) str, vehicle_types (V,) str (sumodrive type names: car, van, truck, bus,
      motorcycle, bicycle), vehicle_xyz (V, 3) centre of the footprint on the ground, metres,
      vehicle_heading (V,) radians, vehicle_size (V, 3) length/width/height metres,
      vehicle_speed (V,) m/s, vehicle_color (V, 3) uint8 RGB.
    Pedestrians (``P``): pedestrian_ids (P,), pedestrian_xyz (P, 3), pedestrian_heading (P,),
      pedestrian_speed (P,), pedestrian_size (P, 3) length/width/height.
    Traffic-light links (``L``, one per controlled link of every light):
      light_tls (L,) str light id, light_link_index (L,) int, light_in_lane (L,) str,
      light_state (L,) single-char SUMO state ('r', 'y', 'g', 'G', 'o', ...),
      light_stop_line (L, 2, 2) the stop-line segment's two end points, metres.
    collisions: tuple of (collider, victim, type) strings reported by SUMO in this step.
    """

    time_s: float
    vehicle_ids: np.ndarray
    vehicle_types: np.ndarray
    vehicle_xyz: np.ndarray
    vehicle_heading: np.ndarray
    vehicle_size: np.ndarray
    vehicle_speed: np.ndarray
    vehicle_color: np.ndarray
    pedestrian_ids: np.ndarray
    pedestrian_xyz: np.ndarray
    pedestrian_heading: np.ndarray
    pedestrian_speed: np.ndarray
    pedestrian_size: np.ndarray
    light_tls: np.ndarray
    light_link_index: np.ndarray
    light_in_lane: np.ndarray
    light_state: np.ndarray
    light_stop_line: np.ndarray
    collisions: tuple = field(default=())


@dataclass(frozen=True)
class Observation:
    """What an agent sees each step. ``frames[camera][modality]`` as the renderer gives them;
    ``snapshot``, ``route`` and ``ego`` are set only for privileged agents."""

    time_s: float
    speed_mps: float
    command: int
    frames: dict
    snapshot: Snapshot | None = None
    route: object | None = None
    ego: object | None = None


# ------------------------------------------------------------------ privileged facts (obs.ego)


@dataclass(frozen=True)
class NextLink:
    """One upcoming junction link of the ego, as SUMO sees it (``vehicle.getNextLinks``).

    ``lane`` the lane after the junction, ``via`` the first internal lane, ``has_priority`` whether
    the ego has the right of way there, ``is_open`` whether SUMO would let it pass now, ``has_foe``
    whether a foe vehicle approaches, ``state`` the link state char, ``direction`` s/l/r/t/L/R."""

    lane: str
    via: str
    has_priority: bool
    is_open: bool
    has_foe: bool
    state: str
    direction: str


@dataclass(frozen=True)
class EgoFacts:
    """Ground truth about the ego for privileged agents (``Observation.ego``): the pose of its
    centre (metres, radians), its speed [m/s], the lane SUMO maps it on, and its next links."""

    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float
    lane: str
    next_links: tuple[NextLink, ...]


class LightStates:
    """Reads the state of one traffic-light link from the snapshots of one World: the links keep
    their order for the whole run, so the (light, link index) -> row map is built once."""

    def __init__(self) -> None:
        self._row: dict[tuple[str, int], int] | None = None

    def state(self, snap: Snapshot, tls: str, link_index: int) -> str:
        """The link's SUMO state character; ``G`` for a link no light controls."""
        if self._row is None:
            self._row = {
                (str(t), int(i)): n for n, (t, i) in enumerate(zip(snap.light_tls, snap.light_link_index, strict=True))
            }
        n = self._row.get((tls, link_index))
        return "G" if n is None else str(snap.light_state[n])
