"""A small CARLA Leaderboard agent written for sumodrive's tests, in the Leaderboard's own style: it
imports ``carla`` and ``leaderboard.autoagents.autonomous_agent``, declares three cameras of three
types (an RGB and a semantic-segmentation camera on one mount, a depth camera pitched down),
a speedometer, a GNSS and an IMU, checks what each step hands it, and drives the route it is given:
pure pursuit on the dense GPS plan, with its position from the GNSS (the hard-coded degrees-to-metres
scale of agents written for CARLA 0.9.10+) and its heading from the IMU's compass; it keeps about
6 m/s on the speedometer and brakes for vehicles and pedestrians its segmentation camera sees close
ahead.

The configuration (``leaderboard:THIS_FILE:LOG``) is the path of a JSON-lines log: one line per
call (``setup``, ``set_global_plan``, ``run_step``, ``destroy``), a ``run_step`` line with what the
step's data looked like and any check that failed.

Its segmentation and depth cameras break the Leaderboard's sensor rules (neither version accepts
them): it runs with the rules off (``evaluate --no-sensor-rules``, ``sensor_rules=False``).
``pursuit`` is its route following, which ``lb_plan_agent.py`` imports (an agent file's folder is
on ``sys.path``, as the Leaderboard puts it).
"""

import json
import math

import carla
import numpy as np
from leaderboard.autoagents import autonomous_agent

SCALE = np.array([111324.60662786, 111319.490945])  # [m / deg] latitude, longitude near (0, 0)
CRUISE_MPS = 6.0
LOOKAHEAD_M = 4.0
WHEELBASE_M = 2.9
MAX_STEER_DEG = 35.0  # sumodrive's sedan (a CARLA agent would use its car's)


def get_entry_point():
    return "ExampleAgent"


def pursuit(dense, pos, compass, speed):
    """(VehicleControl, index of the plan point nearest) that follows the dense plan ``dense``
    (``(N, 2)`` metres north / east) from ``pos`` with heading ``compass`` at about CRUISE_MPS."""
    # progress along the dense plan, then a point LOOKAHEAD_M ahead
    near = int(np.argmin(np.linalg.norm(dense - pos, axis=1)))
    ahead = near
    while ahead + 1 < len(dense) and np.linalg.norm(dense[ahead] - pos) < LOOKAHEAD_M:
        ahead += 1
    north, east = dense[ahead] - pos
    bearing = math.atan2(east, north)  # clockwise from north, as the compass
    alpha = (bearing - compass + math.pi) % (2 * math.pi) - math.pi  # > 0: the target is to the right
    dist = max(math.hypot(north, east), 1.0)
    steer_rad = math.atan2(2.0 * WHEELBASE_M * math.sin(alpha), dist)
    control = carla.VehicleControl()
    control.steer = float(np.clip(steer_rad / math.radians(MAX_STEER_DEG), -1.0, 1.0))  # > 0 steers right
    if speed > CRUISE_MPS:
        control.throttle, control.brake = 0.0, 0.3
    else:
        control.throttle, control.brake = 0.6, 0.0
    return control, near


class ExampleAgent(autonomous_agent.AutonomousAgent):
    def setup(self, path_to_conf_file):
        self.track = autonomous_agent.Track.SENSORS
        self.log_path = path_to_conf_file
        self.step = -1
        self.last_input = None
        self._log({"call": "setup", "config": path_to_conf_file, "has_plan": self._global_plan is not None})

    def sensors(self):
        mount = {"x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
        return [
            {"type": "sensor.camera.rgb", **mount, "width": 96, "height": 64, "fov": 90, "id": "front"},
            {"type": "sensor.camera.semantic_segmentation", **mount, "width": 96, "height": 64, "fov": 90,
             "id": "front_seg"},
            {"type": "sensor.camera.depth", "x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": -20.0, "yaw": 0.0,
             "width": 64, "height": 48, "fov": 60, "id": "low_depth"},
            {"type": "sensor.speedometer", "reading_frequency": 20, "id": "speed"},
            {"type": "sensor.other.gnss", "x": 0.0, "y": 0.0, "z": 0.0, "id": "gps"},
            {"type": "sensor.other.imu", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
             "id": "imu"},
        ]  # fmt: skip

    def set_global_plan(self, global_plan_gps, global_plan_world_coord):
        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        self.dense = np.array([[p["lat"], p["lon"]] for p, _ in global_plan_gps]) * SCALE
        self._log({"call": "set_global_plan", "dense": len(global_plan_gps), "kept": len(self._global_plan),
                   "options": sorted({int(o) for _, o in global_plan_gps}),
                   "first_world": [global_plan_world_coord[0][0].location.x, global_plan_world_coord[0][0].location.y,
                                   global_plan_world_coord[0][0].rotation.yaw]})  # fmt: skip

    def run_step(self, input_data, timestamp):
        self.step += 1
        self.last_input = input_data
        problems = self._check(input_data)
        speed = input_data["speed"][1]["speed"]
        pos = input_data["gps"][1][:2] * SCALE  # (north, east) [m]
        compass = input_data["imu"][1][6]
        control, near = pursuit(self.dense, pos, compass, speed)
        seg = input_data["front_seg"][1][:, :, 2]
        h, w = seg.shape
        box = seg[h // 2 :, w // 3 : 2 * w // 3]
        blocked = np.mean((box == 10) | (box == 4)) > 0.08  # vehicles / pedestrians close ahead
        if blocked:
            control.throttle, control.brake = 0.0, 1.0
        self._log({"call": "run_step", "step": self.step, "t": timestamp, "frame": input_data["speed"][0],
                   "speed": speed, "compass": compass, "near": near, "blocked": bool(blocked),
                   "problems": problems})  # fmt: skip
        return control

    def destroy(self):
        self._log({"call": "destroy", "steps": self.step + 1})

    def _check(self, data):
        """What a Leaderboard agent may assume of its data; the names of the checks that fail."""
        bad = []
        if set(data) != {"front", "front_seg", "low_depth", "speed", "gps", "imu"}:
            bad.append("ids")
        frames = {v[0] for v in data.values()}
        if len(frames) != 1:
            bad.append("frames")
        for sid, shape in (("front", (64, 96, 4)), ("front_seg", (64, 96, 4)), ("low_depth", (48, 64, 4))):
            img = data[sid][1]
            if img.shape != shape or img.dtype != np.uint8 or not np.all(img[:, :, 3] == 255):
                bad.append(f"{sid}_layout")
        seg = data["front_seg"][1]
        if seg[:, :, :2].any() or seg[:, :, 2].max() > 22:
            bad.append("seg_encoding")
        d = data["low_depth"][1].astype(np.float64)
        metres = (d[:, :, 2] + 256 * d[:, :, 1] + 65536 * d[:, :, 0]) / (256**3 - 1) * 1000
        if not (metres.min() > 0.5 and metres.max() <= 1000.0):
            bad.append("depth_range")
        if not isinstance(data["speed"][1], dict) or not isinstance(data["speed"][1].get("speed"), float):
            bad.append("speed")
        gps, imu = data["gps"][1], data["imu"][1]
        if gps.shape != (3,) or gps.dtype != np.float64 or imu.shape != (7,) or imu.dtype != np.float64:
            bad.append("gnss_imu_layout")
        if not 0.0 <= imu[6] < 2 * math.pi or abs(imu[2] - 9.81) > 3.0:
            bad.append("imu_values")
        return bad

    def _log(self, record):
        """Append ``record``; under Leaderboard 2.x the plan comes before ``setup`` names the log,
        so records wait for it."""
        self.__dict__.setdefault("pending", []).append(record)
        if getattr(self, "log_path", None):
            with open(self.log_path, "a") as f:
                f.writelines(json.dumps(r) + "\n" for r in self.pending)
            self.pending = []
