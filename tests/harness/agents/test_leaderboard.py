"""Leaderboard agents run unchanged: loading an agent file, the shim's isolation, how the agent is
built and called (1.0 and 2.x), and what a real episode hands it (real SUMO, real frames)."""

from __future__ import annotations

import importlib
import importlib.util
import json
import math
import re
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from sumodrive.harness.agents import carla_sensors as cs
from sumodrive.harness.agents.leaderboard import (
    LeaderboardAgent,
    leaderboard_style,
    load_agent_class,
    parse_spec,
    shim_scope,
)
from sumodrive.harness.core.config import load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.maps.mapinfo import plan_route

EXAMPLE = Path(__file__).resolve().parents[1] / "runs" / "lb_agent_example.py"

HEADER = """
import carla
from leaderboard.autoagents.autonomous_agent import AutonomousAgent

def get_entry_point():
    return "A"
"""


def _agent_file(tmp_path: Path, body: str, name: str = "agent.py") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(body))
    return path


@pytest.mark.parametrize(
    "body, message",
    [
        ("x = 1\n", "has no get_entry_point()"),
        ("def get_entry_point():\n    return 'Missing'\n", "names 'Missing', which is no class of the file"),
        ("def get_entry_point():\n    raise RuntimeError('nope')\n", "get_entry_point() raised RuntimeError: nope"),
        ("import torchvision_that_is_not_there\n", "ModuleNotFoundError"),
        ("from srunner.scenariomanager.carla_data_provider import CarlaDataProvider\n", "without a CARLA server"),
    ],
)
def test_a_bad_agent_file_is_a_one_line_error(tmp_path, body, message):
    path = _agent_file(tmp_path, body)
    with pytest.raises(SumodriveError, match=re.escape(message)) as err:
        load_agent_class(path)
    assert "\n" not in str(err.value)


def test_bad_spec_forms_are_one_line_errors(tmp_path):
    with pytest.raises(SumodriveError, match="no agent file"):
        parse_spec(f"leaderboard:{tmp_path / 'missing.py'}")
    with pytest.raises(SumodriveError, match="is not a .py file"):
        parse_spec(f"leaderboard:{tmp_path}")
    spec = parse_spec(f"leaderboard-1.0:{EXAMPLE}:conf/a:b.json")
    assert (spec.style, spec.path, spec.config) == ("1.0", EXAMPLE, "conf/a:b.json")
    assert spec.name == "leaderboard.lb_agent_example.a:b.json" and parse_spec(spec.spec()) == spec


def test_the_style_is_read_off_the_agent_classes_constructor(tmp_path):
    bodies = {
        "v1.py": "class A(AutonomousAgent):\n    def __init__(self, path_to_conf_file):\n"
        "        super().__init__(path_to_conf_file)\n",
        "v1b.py": "class A(AutonomousAgent):\n    def __init__(self, conf):\n        super().__init__(conf)\n",
        "v2.py": "class A(AutonomousAgent):\n    def __init__(self, carla_host, carla_port, debug=False):\n"
        "        super().__init__(carla_host, carla_port, debug)\n",
        "plain.py": "class A(AutonomousAgent):\n    pass\n",
    }
    styles = {n: leaderboard_style(load_agent_class(_agent_file(tmp_path, HEADER + b, n))) for n, b in bodies.items()}
    assert styles == {"v1.py": "1.0", "v1b.py": "1.0", "v2.py": "2.0", "plain.py": "2.0"}


def test_the_shim_is_seen_by_the_agent_only(tmp_path):
    """A stand-in for a real ``carla`` installed in the process stays the one everybody else
    imports; the agent's ``carla`` is sumodrive's shim; with none installed ``import carla`` fails."""
    assert importlib.util.find_spec("carla") is None
    path = _agent_file(tmp_path, HEADER + "class A(AutonomousAgent):\n    pass\nSEEN = carla\n")
    real = tmp_path / "site" / "carla"
    real.mkdir(parents=True)
    (real / "__init__.py").write_text("REAL = True\n")
    sys.path.insert(0, str(real.parent))
    try:
        import carla  # the stand-in

        cls = load_agent_class(path)
        agent_module = sys.modules[cls.__module__]
        assert hasattr(agent_module.SEEN, "VehicleControl") and not hasattr(agent_module.SEEN, "REAL")
        assert sys.modules["carla"] is carla and carla.REAL
        assert "leaderboard" not in sys.modules and "leaderboard.autoagents.autonomous_agent" not in sys.modules
        with shim_scope():
            assert importlib.import_module("carla") is agent_module.SEEN  # the agent's, parked meanwhile
        assert sys.modules["carla"] is carla
    finally:
        sys.path.remove(str(real.parent))
        sys.modules.pop("carla", None)
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("carla")
    assert not any(str(p).endswith("leaderboard_shim") for p in sys.path)


def test_downsample_route_keeps_what_the_leaderboard_keeps():
    with shim_scope():
        carla = importlib.import_module("carla")
        option = importlib.import_module("agents.navigation.local_planner").RoadOption
        down = importlib.import_module("leaderboard.utils.route_manipulation").downsample_route
    opts = [4] * 30 + [1] * 5 + [4] * 10 + [5, 4, 4, 4, 6] + [4] * 20
    route = [(carla.Transform(carla.Location(float(i), 0.0, 0.0)), option(o)) for i, o in enumerate(opts)]
    keep = down(route, 8)
    # the first; the point once more than 8 m lie behind the last kept one (the distance is summed
    # up to the point before); into and out of the junction; both lane-change points (the return
    # to LANEFOLLOW after one is no change); the last
    assert keep == [0, 10, 20, 30, 35, 45, 49, 59, 69]
    assert [int(o) for o in option] == [-1, 1, 2, 3, 4, 5, 6]


# ------------------------------------------------------------------ a real episode, in process


class _Capture:
    """Hands the adapter each observation and keeps it (the renderer's frames of the step)."""

    def __init__(self, agent: LeaderboardAgent) -> None:
        self.agent, self.obs = agent, []

    def prepare(self, info):
        self.agent.prepare(info)

    def sensors(self):
        return self.agent.sensors()

    def reset(self, info):
        self.info = info
        self.agent.reset(info)

    def act(self, obs):
        self.obs.append(obs)
        return self.agent.act(obs)


def _episode(tmp_path: Path, prefix: str, steps: int, route_id: int = 1):
    log = tmp_path / f"{prefix}.jsonl"
    # its segmentation and depth cameras break the Leaderboard's sensor rules
    agent = LeaderboardAgent(parse_spec(f"{prefix}:{EXAMPLE}:{log}"), sensor_rules=False)
    cap = _Capture(agent)
    result = run_episode(load_suite("quickstart"), route_id, "ClearNoon", 0, cap, max_steps=steps)
    last = agent.instance.last_input
    agent.close()
    assert agent.instance is None
    return cap, last, result, [json.loads(x) for x in log.read_text().splitlines()]


@pytest.fixture(scope="module")
def episode(tmp_path_factory):
    return _episode(tmp_path_factory.mktemp("lb"), "leaderboard", 25)


def test_the_agent_gets_the_renderers_frames_in_carlas_encodings(episode):
    cap, data, result, log = episode
    assert result.steps == 25
    frames = cap.obs[-1].frames
    assert set(frames) == {"front", "low_depth"}  # the rgb and the seg camera share one render
    np.testing.assert_array_equal(data["front"][1][:, :, 2::-1], frames["front"]["rgb"])
    np.testing.assert_array_equal(data["front_seg"][1][:, :, 2], frames["front"]["seg"])
    seg = frames["front"]["seg"]
    assert len(np.unique(seg)) >= 3
    depth = frames["low_depth"]["depth"]
    decoded = cs.decode_bgra_depth(data["low_depth"][1])
    np.testing.assert_allclose(decoded, depth.astype(np.float64), atol=0.5 * 1000.0 / (2**24 - 1) + 1e-9)
    assert depth.min() < 20.0  # pitched down, it sees the road close by
    assert all(v[0] == 24 for v in data.values())  # (frame, data): the step index


def test_speedometer_gnss_and_imu_read_the_egos_state(episode):
    cap, data, _result, log = episode
    obs = cap.obs[-1]
    assert data["speed"][1] == {"speed": obs.speed_mps} and obs.speed_mps > 1.0
    lat, lon, alt = data["gps"][1]
    x, y = cs.gps_to_location(0.0, 0.0, lat, lon)
    assert math.hypot(x - obs.ego.x_m, -y - obs.ego.y_m) < 2.0 and abs(alt) < 1e-3  # noise ~0.55 m
    compass = data["imu"][1][6]
    assert compass == pytest.approx((math.pi / 2 - obs.ego.heading_rad) % (2 * math.pi), abs=1e-9)
    runs = [r for r in log if r["call"] == "run_step"]
    assert len(runs) == 25 and not [r for r in runs if r["problems"]]
    assert [r["t"] for r in runs[:3]] == pytest.approx([0.0, 0.1, 0.2])


def test_2x_agents_get_the_plan_before_setup_and_destroy_at_the_end(episode):
    cap, _data, _result, log = episode
    calls = [r["call"] for r in log]
    # the Leaderboard 2.x order, and no other agent built: no set-up without a plan, one destroy
    assert calls[:3] == ["set_global_plan", "setup", "run_step"] and calls[-1] == "destroy"
    assert calls.count("setup") == calls.count("destroy") == 1
    assert log[1]["has_plan"] is True
    plan = log[0]
    route = plan_route("town02", *_route_ends(1))
    assert plan["dense"] == len(route.xy) == len(cap.info.route_xy)
    assert plan["options"] == [1, 3, 4]  # the route goes straight, then left ('sl'), LANEFOLLOW between
    assert plan["first_world"] == pytest.approx([route.xy[0, 0], -route.xy[0, 1], -math.degrees(route.heading[0])])
    assert log[-1]["steps"] == 25


def _route_ends(route_id: int):
    spec = load_suite("quickstart").routes[route_id]
    return spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m


def test_1_0_agents_are_set_up_by_their_constructor_and_keep_a_point_per_50_m(tmp_path):
    _cap, _data, _result, log = _episode(tmp_path, "leaderboard-1.0", 3, route_id=0)
    calls = [r["call"] for r in log]
    assert calls == ["setup", "set_global_plan", "run_step", "run_step", "run_step", "destroy"]
    assert log[0]["has_plan"] is False
    route = plan_route("town02", *_route_ends(0))
    with shim_scope():
        carla = importlib.import_module("carla")
        option = importlib.import_module("agents.navigation.local_planner").RoadOption
        down = importlib.import_module("leaderboard.utils.route_manipulation").downsample_route
    dense = [(carla.Transform(carla.Location(x, -y, 0.0)), option(int(o))) for (x, y), o in
             zip(route.xy.tolist(), route.road_option, strict=True)]  # fmt: skip
    assert log[1]["kept"] == len(down(dense, 50.0)) > len(down(dense, 200.0))  # 189 m: 2.x keeps the changes only


# ------------------------------------------------------------------ built as the Leaderboard builds it

PLAN_AGENT = Path(__file__).resolve().parents[1] / "runs" / "lb_plan_agent.py"


def test_a_2x_agent_that_reads_its_plan_in_setup_runs(tmp_path):
    """Its setup() reads the plan (and would raise without one): built once, for the route, plan
    first; it drives with the Leaderboard's sensor rules on."""
    log = tmp_path / "plan.jsonl"
    agent = LeaderboardAgent(parse_spec(f"leaderboard:{PLAN_AGENT}:{log}"))
    result = run_episode(load_suite("quickstart"), 0, "ClearNoon", 0, agent, max_steps=20)
    agent.close()
    records = [json.loads(x) for x in log.read_text().splitlines()]
    assert [r["call"] for r in records] == ["setup", *["run_step"] * 20, "destroy"] and result.steps == 20
    assert (agent.style, agent.track, agent.sensor_rules) == ("2.0", "SENSORS", True)
    route = plan_route("town02", *_route_ends(0))
    setup = records[0]
    assert setup["dense"] == len(route.xy) and 2 <= setup["kept"] < len(route.xy)
    assert setup["end"] == pytest.approx([route.xy[-1, 0], -route.xy[-1, 1]])  # CARLA's y: SUMO's mirrored
    assert records[1]["shape"] == [48, 64, 4] and records[-2]["near"] > 0
    assert agent.sensor_icons() == ["carla_camera", "carla_speedometer", "carla_gnss", "carla_imu"]


def _info(route_id: int = 0):
    from sumodrive.harness.eval.episode import prepare_episode

    return prepare_episode(load_suite("quickstart"), route_id, "ClearNoon", 0).episode.info


SENSOR_AGENT = HEADER + """
import json
class A(AutonomousAgent):
    def setup(self, conf):
        self.conf = conf
    def sensors(self):
        return json.loads(open(self.conf).read())
    def destroy(self):
        open(self.conf + ".destroyed", "w").write("yes")
"""


def test_a_sensor_list_that_breaks_a_rule_is_refused_with_the_rule_named(tmp_path):
    path = _agent_file(tmp_path, SENSOR_AGENT)
    conf = tmp_path / "sensors.json"
    top = {"type": "sensor.camera.rgb", "id": "top", "x": 0.0, "y": 0.0, "z": 50.0, "roll": 0.0, "pitch": -90.0,
           "yaw": 0.0, "width": 64, "height": 64, "fov": 90}  # fmt: skip
    conf.write_text(json.dumps([top]))
    agent = LeaderboardAgent(parse_spec(f"leaderboard:{path}:{conf}"))
    with pytest.raises(cs.SensorRuleError, match=r"sensor rule 'mounts within 3 m of the car' \(Leaderboard 2.x, "
                       r"SENSORS track\): sensor 'top' is mounted 50.00 m") as err:  # fmt: skip
        agent.prepare(_info())
    assert "\n" not in str(err.value)
    assert agent.instance is None and (tmp_path / "sensors.json.destroyed").exists()  # cleaned up, as the LB does
    # the same list with the rules off is read (and renders one camera)
    agent = LeaderboardAgent(parse_spec(f"leaderboard:{path}:{conf}"), sensor_rules=False)
    agent.prepare(_info())
    assert [c.name for c in agent.sensors().cameras] == ["top"]
    agent.close()


def test_sensors_are_known_only_once_the_agent_is_built_for_a_route():
    agent = LeaderboardAgent(parse_spec(f"leaderboard:{PLAN_AGENT}:/dev/null"))
    with pytest.raises(ValueError, match=r"call prepare\(info\) first"):
        agent.sensors()
    assert agent.instance is None  # nothing was built, nothing set up


def test_the_carla_stand_in_has_the_value_types_agents_compute_with():
    """Facts of CARLA's Python API (docs and bindings): operators, types of results, the
    transforms and their matrices, the names of ColorConverter."""
    with shim_scope():
        carla = importlib.import_module("carla")
    v = carla.Vector2D(3.0, 4.0)
    assert v.length() == 5.0 and v.squared_length() == 25.0 and (v * 2).x == 6.0 and (2 * v).y == 8.0
    assert v + carla.Vector2D(1, 1) == carla.Vector2D(4, 5) and (v / 2).x == 1.5 and v != carla.Vector2D()
    assert v.make_unit_vector().x == pytest.approx(0.6) and str(v) == "Vector2D(x=3.000000, y=4.000000)"
    a, b = carla.Location(1.0, -2.0, 3.0), carla.Location(4.0, 2.0, 3.0)
    assert abs(a) == carla.Location(1.0, 2.0, 3.0) and type(abs(a)) is carla.Location
    assert type(a + b) is carla.Vector3D and type(a - b) is carla.Vector3D  # as CARLA's bindings give it
    assert a.distance(b) == 5.0 and a.distance_2d(b) == 5.0 and a.distance_squared_2d(b) == 25.0
    assert a.dot_2d(b) == 0.0 and a.get_vector_angle(b) == pytest.approx(math.acos(9.0 / math.sqrt(14.0 * 29.0)))
    assert carla.Vector3D(a) == a and (6.0 / carla.Vector3D(1.0, 2.0, 3.0)) == carla.Vector3D(6.0, 3.0, 2.0)
    # a car at (10, 5) heading 90 deg (CARLA: yaw clockwise, so towards +y, "south")
    t = carla.Transform(carla.Location(10.0, 5.0, 0.0), carla.Rotation(yaw=90.0))
    assert t.get_forward_vector().y == pytest.approx(1.0) and t.get_right_vector().x == pytest.approx(-1.0)
    p = carla.Location(2.0, 1.0, 0.5)  # 2 m ahead, 1 m to the right, 0.5 m up
    out = t.transform(p)
    assert (out.x, out.y, out.z) == pytest.approx((9.0, 7.0, 0.5)) and (p.x, p.y) == pytest.approx((9.0, 7.0))
    back = t.inverse_transform(carla.Location(9.0, 7.0, 0.5))
    assert (back.x, back.y, back.z) == pytest.approx((2.0, 1.0, 0.5))
    vel = t.transform_vector(carla.Vector3D(1.0, 0.0, 0.0))  # rotation only
    assert (vel.x, vel.y) == pytest.approx((0.0, 1.0))
    pts = [carla.Location(1.0, 0.0, 0.0), carla.Location(0.0, 0.0, 0.0)]
    assert t.transform(pts) is None and (pts[0].x, pts[0].y, pts[1].x) == pytest.approx((10.0, 6.0, 10.0))
    t2 = carla.Transform(carla.Location(1.0, 2.0, 3.0), carla.Rotation(pitch=10.0, yaw=-35.0, roll=5.0))
    m, inv = np.array(t2.get_matrix()), np.array(t2.get_inverse_matrix())
    np.testing.assert_allclose(m @ inv, np.eye(4), atol=1e-12)
    q = carla.Location(-1.0, 0.5, 2.0)
    np.testing.assert_allclose(m @ [q.x, q.y, q.z, 1.0], [*vars(t2.transform(carla.Location(q))).values(), 1.0])
    assert t2 == carla.Transform(carla.Location(1.0, 2.0, 3.0), carla.Rotation(10.0, -35.0, 5.0)) and t2 != t
    assert [c.name for c in carla.ColorConverter] == ["Raw", "Depth", "LogarithmicDepth", "CityScapesPalette"]
    assert carla.VehicleControl(throttle=0.5) == carla.VehicleControl(throttle=0.5) != carla.VehicleControl()
    assert carla.GeoLocation(1.0, 2.0, 3.0) == carla.GeoLocation(1.0, 2.0, 3.0) and carla.Color(1, 2, 3).a == 255
