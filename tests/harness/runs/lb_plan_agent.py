"""A CARLA Leaderboard 2.x agent written for sumodrive's tests: it reads its route in ``setup()``,
which a 2.x agent may do (the Leaderboard 2.x evaluator calls ``set_global_plan`` before
``setup``), and fails there without one, as such an agent does. Its sensors keep the Leaderboard's
rules of the 2.x SENSORS track: an RGB camera, a speedometer, a GNSS and an IMU. It follows the
dense GPS plan with ``lb_agent_example.pursuit`` (imported from the agent file's folder, which the
Leaderboard puts on ``sys.path``).

The configuration (``leaderboard:THIS_FILE:LOG``) is the path of a JSON-lines log: one line per
``setup`` (with what it read of the plan), ``run_step`` and ``destroy``.
"""

import json

import numpy as np
from lb_agent_example import SCALE, pursuit
from leaderboard.autoagents.autonomous_agent import AutonomousAgent, Track


def get_entry_point():
    return "PlanInSetupAgent"


class PlanInSetupAgent(AutonomousAgent):
    def __init__(self, carla_host, carla_port, debug=False):
        super().__init__(carla_host, carla_port, debug)
        self.dense_gps = None

    def set_global_plan(self, global_plan_gps, global_plan_world_coord):
        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        self.dense_gps = global_plan_gps

    def setup(self, path_to_conf_file):
        self.track = Track.SENSORS
        self.log_path = path_to_conf_file
        self.steps = 0
        # the route, read here: len(None) raises when the plan has not come yet
        kept = len(self._global_plan_world_coord)
        self.dense = np.array([[p["lat"], p["lon"]] for p, _ in self.dense_gps]) * SCALE
        end = self._global_plan_world_coord[-1][0].location
        self._log({"call": "setup", "kept": kept, "dense": len(self.dense), "end": [end.x, end.y]})

    def sensors(self):
        return [
            {"type": "sensor.camera.rgb", "x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
             "width": 64, "height": 48, "fov": 90, "id": "front"},
            {"type": "sensor.speedometer", "reading_frequency": 20, "id": "speed"},
            {"type": "sensor.other.gnss", "x": 0.0, "y": 0.0, "z": 0.0, "id": "gps"},
            {"type": "sensor.other.imu", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
             "id": "imu"},
        ]  # fmt: skip

    def run_step(self, input_data, timestamp):
        self.steps += 1
        pos = input_data["gps"][1][:2] * SCALE
        control, near = pursuit(self.dense, pos, input_data["imu"][1][6], input_data["speed"][1]["speed"])
        self._log({"call": "run_step", "t": timestamp, "near": near, "shape": list(input_data["front"][1].shape)})
        return control

    def destroy(self):
        self._log({"call": "destroy", "steps": self.steps})

    def _log(self, record):
        with open(self.log_path, "a") as f:
            f.write(json.dumps(record) + "\n")
