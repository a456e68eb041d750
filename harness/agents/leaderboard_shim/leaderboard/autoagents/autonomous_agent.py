"""``AutonomousAgent``, the class a Leaderboard agent derives from, and ``Track``.

Both constructors of the Leaderboard's history are accepted: 1.0's ``AutonomousAgent(path_to_conf_file)``
(which calls ``setup`` itself) and 2.x's ``AutonomousAgent(carla_host, carla_port, debug=False)``
(``setup`` is called by the evaluator after ``set_global_plan``). The style decides how densely
``set_global_plan`` keeps the route: a point at most every 50 m under 1.0, every 200 m under 2.x,
plus every change of road option, as the Leaderboard's ``downsample_route`` does. sumodrive's
harness (``harness.agents.leaderboard``) fills ``sensor_interface`` and ``GameTime`` each step and
calls the agent; ``__call__`` hands ``run_step`` the step's data as the Leaderboard does.
"""

from __future__ import annotations

from enum import Enum

import carla
from leaderboard.envs.sensor_interface import SensorInterface
from leaderboard.utils.route_manipulation import downsample_route
from srunner.scenariomanager.timer import GameTime

#: Longest gap [m] between the points that ``set_global_plan`` keeps, per Leaderboard version.
PLAN_SPACING_M = {"1.0": 50.0, "2.0": 200.0}


class Track(Enum):
    """The Leaderboard's tracks (sumodrive runs sensor-track agents)."""

    SENSORS = "SENSORS"
    MAP = "MAP"
    SENSORS_QUALIFIER = "SENSORS_QUALIFIER"
    MAP_QUALIFIER = "MAP_QUALIFIER"


class AutonomousAgent:
    """Base class of Leaderboard agents: override ``setup``, ``sensors``, ``run_step`` and ``destroy``."""

    def __init__(self, *args, **kwargs) -> None:
        self.track = Track.SENSORS
        self._global_plan = None
        self._global_plan_world_coord = None
        self.sensor_interface = SensorInterface()
        self.wallclock_t0 = None
        one_arg = len(args) + len(kwargs) == 1 and not {"carla_host", "carla_port"} & set(kwargs)
        self.leaderboard_version = "1.0" if "path_to_conf_file" in kwargs or one_arg else "2.0"
        if self.leaderboard_version == "1.0":
            self.setup(kwargs["path_to_conf_file"] if "path_to_conf_file" in kwargs else args[0])

    def setup(self, path_to_conf_file) -> None:
        """Load the agent's configuration and models; may set ``self.track``."""

    def sensors(self) -> list:
        """The sensors the agent wants, as a list of dicts (``type``, ``id``, mount, size)."""
        return []

    def run_step(self, input_data, timestamp):
        """One step: ``input_data`` maps a sensor id to ``(frame, data)``; returns a ``VehicleControl``."""
        del input_data, timestamp
        return carla.VehicleControl(throttle=0.0, steer=0.0, brake=0.0, hand_brake=False)

    def destroy(self) -> None:
        """Clean up once the route is over."""

    def __call__(self):
        """The step's control from ``run_step`` with the data of ``GameTime``'s current frame."""
        input_data = self.sensor_interface.get_data(GameTime.get_frame())
        timestamp = GameTime.get_time()
        if not self.wallclock_t0:
            self.wallclock_t0 = GameTime.get_wallclocktime()
        control = self.run_step(input_data, timestamp)
        control.manual_gear_shift = False
        return control

    @staticmethod
    def get_ros_version() -> int:
        return -1

    def set_global_plan(self, global_plan_gps, global_plan_world_coord) -> None:
        """Keep the route's points that ``downsample_route`` selects, in GPS and world coordinates."""
        keep = downsample_route(global_plan_world_coord, PLAN_SPACING_M[getattr(self, "leaderboard_version", "2.0")])
        self._global_plan_world_coord = [(global_plan_world_coord[i][0], global_plan_world_coord[i][1]) for i in keep]
        self._global_plan = [global_plan_gps[i] for i in keep]
