"""CARLA Leaderboard agents, run unchanged: ``--agent leaderboard:PATH/agent.py[:CONFIG]``.

``LeaderboardAgent`` loads a Leaderboard agent file and drives it through sumodrive's ``Agent``
protocol, calling the agent as the Leaderboard's evaluator does:

* the file is imported as the Leaderboard imports it (its folder first on ``sys.path``), its class
  named by ``get_entry_point()``, then per episode (a Leaderboard route) an instance is built
  (``prepare(info)``, which ``run_loop`` calls before it reads ``sensors()``) **1.0 style** --
  ``Agent(CONFIG)``, whose base ``__init__`` calls ``setup(CONFIG)``, then ``sensors()``, then
  ``set_global_plan`` -- or **2.x style** -- ``Agent(host, port, debug)``, ``set_global_plan``,
  ``setup(CONFIG)``, ``sensors()``: ``setup`` never runs without the route's plan under 2.x, as in
  the Leaderboard's evaluator; ``run_step(input_data, timestamp)`` (through the base class's
  ``__call__``) every 0.1 s step; ``destroy()`` when the episode is over (``close``). The style is
  the one the class's own ``__init__`` takes (a ``path_to_conf_file`` parameter or one argument:
  1.0), 2.x for a class that keeps the base's; ``leaderboard-1.0:`` and ``leaderboard-2.0:`` force one.
* ``sensors()`` is read once per episode (the Leaderboard's agent wrapper reads it for every route
  it spawns sensors on); the first list an adapter reads is checked against the Leaderboard's sensor
  rules of its version and the agent's ``track`` (``carla_sensors.check_sensor_rules``; off with
  ``sensor_rules=False``, ``evaluate --no-sensor-rules``), as the Leaderboard validates the first
  route's; a later list that differs is an error.
* ``sensors()`` is mapped by ``harness.agents.carla_sensors``: cameras (RGB as BGRA, semantic
  segmentation and depth in CARLA's encodings, CARLA's mount axes; sensors with one pose share a
  rendered camera), ``sensor.speedometer`` (``{'speed': m/s}``), ``sensor.other.gnss`` (latitude,
  longitude, altitude about the town's geo-reference) and ``sensor.other.imu`` (accelerometer,
  gyroscope, compass), GNSS and IMU with the Leaderboard's noise, seeded by the episode.
  ``input_data[id]`` is ``(frame, data)``, the frame being the step index.
* The global plan is the episode's route: its 1 m points as ``carla.Transform``s (CARLA's axes,
  z = 0) and as GPS dicts, with the route's ``RoadOption``s; the agent's base class down-samples it
  as the Leaderboard does (a point per 50 m under 1.0, 200 m under 2.x, and wherever the option
  changes).

Isolation: the modules the agent imports as ``carla``, ``leaderboard``, ``srunner`` and ``agents``
are sumodrive's shim (``leaderboard_shim/``), visible only inside ``shim_scope`` -- around the
import of the agent file and every call into the agent. Outside it, ``sys.modules`` and
``sys.path`` are as they were (a real ``carla`` elsewhere in the process stays the real one); the
agent keeps the shim modules it imported.

The adapter asks for ground truth (``Sensors.privileged``) only for the ego's pose and speed,
which GNSS, IMU and speedometer are made of; the agent sees nothing else of it.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib
import importlib.util
import inspect
import logging
import math
import sys
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import numpy as np

from sumodrive.harness.agents import carla_sensors as cs
from sumodrive.harness.agents.base import INTERRUPTS, exc_text
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Control, EpisodeInfo, Observation, Sensors

log = logging.getLogger(__name__)

SHIM_DIR = Path(__file__).with_name("leaderboard_shim")
#: The top-level module names the shim provides (and hides everything else of while in scope).
SHIM_NAMES = ("carla", "leaderboard", "srunner", "agents")
#: ``--agent`` prefixes: the style is detected, or forced.
PREFIXES = {"leaderboard": "auto", "leaderboard-1.0": "1.0", "leaderboard-2.0": "2.0"}
#: What a 2.x agent's constructor is handed (nothing listens there: no CARLA server is involved).
CARLA_HOST, CARLA_PORT = "localhost", 2000


class LeaderboardAgentError(Exception):
    """A call into the Leaderboard agent raised; the message names the call, ``__cause__`` is the original."""


def is_leaderboard_spec(spec: str) -> bool:
    return str(spec).strip().split(":", 1)[0] in PREFIXES and ":" in str(spec)


@dataclass(frozen=True)
class LeaderboardSpec:
    """A parsed ``leaderboard[-1.0|-2.0]:PATH.py[:CONFIG]``: style (auto | 1.0 | 2.0), the agent
    file (absolute), and the configuration string handed to ``setup`` ("" when none, as the
    Leaderboard's ``--agent-config`` default)."""

    style: str
    path: Path
    config: str = ""

    @property
    def name(self) -> str:
        """A short name for result rows and the default run folder."""
        tail = f".{Path(self.config).name}" if self.config else ""
        return f"leaderboard.{self.path.stem}{tail}"

    def spec(self) -> str:
        prefix = {v: k for k, v in PREFIXES.items()}[self.style]
        return f"{prefix}:{self.path}" + (f":{self.config}" if self.config else "")


def parse_spec(spec: str) -> LeaderboardSpec:
    """Read ``leaderboard:PATH.py[:CONFIG]``; a one-line ``SumodriveError`` for a bad form or a file
    that is not there."""
    prefix, _, rest = str(spec).strip().partition(":")
    if prefix not in PREFIXES or not rest:
        raise SumodriveError(f"not a Leaderboard agent spec: {spec!r}; write leaderboard:PATH/agent.py[:CONFIG]")
    cut = rest.find(".py:")
    path, config = (rest[: cut + 3], rest[cut + 4 :]) if cut >= 0 else (rest, "")
    p = Path(path).expanduser()
    if p.suffix != ".py":
        raise SumodriveError(f"--agent {spec}: {path!r} is not a .py file; write leaderboard:PATH/agent.py[:CONFIG]")
    if not p.is_file():
        raise SumodriveError(f"--agent {spec}: no agent file {p}; give the path of the Leaderboard agent's .py file")
    return LeaderboardSpec(PREFIXES[prefix], p.resolve(), config)


def file_sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# ------------------------------------------------------------------ the shim's scope

_parked: dict[str, ModuleType] = {}  # the shim-side modules while out of scope
_depth = [0]


def _shim_side(name: str) -> bool:
    return name.split(".", 1)[0] in SHIM_NAMES


@contextlib.contextmanager
def shim_scope(agent_dir: Path | None = None) -> Iterator[None]:
    """Within: ``import carla`` (``leaderboard``, ``srunner``, ``agents``) finds sumodrive's shim,
    and ``agent_dir`` is first on ``sys.path``, as the Leaderboard puts it. On leaving, every module
    of those names imported inside is parked (the next scope gets the same objects back), the
    ones that were there before are restored, and so are the two ``sys.path`` entries."""
    if _depth[0]:
        yield
        return
    outside = {k: sys.modules.pop(k) for k in [k for k in sys.modules if _shim_side(k)]}
    sys.modules.update(_parked)
    entries = [str(agent_dir)] if agent_dir is not None else []
    entries.append(str(SHIM_DIR))
    sys.path[:0] = entries
    _depth[0] += 1
    try:
        yield
    finally:
        _depth[0] -= 1
        for entry in entries:
            with contextlib.suppress(ValueError):
                sys.path.remove(entry)
        _parked.clear()
        _parked.update({k: sys.modules.pop(k) for k in [k for k in sys.modules if _shim_side(k)]})
        sys.modules.update(outside)


def _shim(name: str) -> ModuleType:
    """A shim module (imported inside the scope the first time)."""
    with shim_scope():
        return importlib.import_module(name)


# ------------------------------------------------------------------ loading the agent file

_MODULES: dict[Path, ModuleType] = {}  # agent files imported by this process


def load_agent_class(path: Path) -> type:
    """Import the agent file (once per process) and return the class its ``get_entry_point()``
    names; one-line ``SumodriveError``s for what goes wrong."""
    path = Path(path).resolve()
    module = _MODULES.get(path)
    if module is None:
        name = f"sumodrive_leaderboard_agent_{path.stem}_{hashlib.sha1(str(path).encode()).hexdigest()[:8]}"
        spec = importlib.util.spec_from_file_location(name, path)
        if spec is None or spec.loader is None:
            raise SumodriveError(f"cannot load {path} as a Python module")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        try:
            with shim_scope(path.parent):
                spec.loader.exec_module(module)
        except INTERRUPTS:
            sys.modules.pop(name, None)
            raise
        except BaseException as exc:  # an agent file's import can raise anything, or exit
            sys.modules.pop(name, None)
            hint = ""
            if isinstance(exc, ImportError) and _shim_side(getattr(exc, "name", None) or ""):
                hint = (f" (sumodrive's carla shim provides {', '.join(SHIM_NAMES)} only as far as an agent needs "
                        "them without a CARLA server; see README, Leaderboard agents)")  # fmt: skip
            what = f"SystemExit: it called sys.exit({exc.code!r})" if isinstance(exc, SystemExit) else \
                f"{type(exc).__name__}: {exc_text(exc)}"  # fmt: skip
            raise SumodriveError(f"cannot import Leaderboard agent {path}: {what}{hint}") from None
        _MODULES[path] = module
    entry = getattr(module, "get_entry_point", None)
    if not callable(entry):
        raise SumodriveError(f"{path} has no get_entry_point(); a Leaderboard agent file defines "
                             "get_entry_point() returning the name of its agent class")  # fmt: skip
    try:
        with shim_scope(path.parent):
            class_name = entry()
    except INTERRUPTS:
        raise
    except BaseException as exc:
        raise SumodriveError(f"{path}: get_entry_point() raised {type(exc).__name__}: {exc_text(exc)}") from None
    cls = getattr(module, str(class_name), None) if isinstance(class_name, str) else None
    if not isinstance(cls, type):
        raise SumodriveError(f"{path}: get_entry_point() names {class_name!r}, which is no class of the file; "
                             "return the agent class's name")  # fmt: skip
    return cls


def leaderboard_style(cls: type) -> str:
    """``1.0`` when the class (or a base of it other than the shim's) defines an ``__init__`` taking
    ``path_to_conf_file`` or a single argument, else ``2.0``."""
    for klass in cls.__mro__:
        if klass is object or klass.__module__ == "leaderboard.autoagents.autonomous_agent":
            break
        if "__init__" in vars(klass):
            try:
                params = list(inspect.signature(klass.__init__).parameters.values())[1:]
            except (TypeError, ValueError):
                break
            if any(p.name == "path_to_conf_file" for p in params):
                return "1.0"
            positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
            return "1.0" if len(positional) == 1 else "2.0"
    return "2.0"


# ------------------------------------------------------------------ the adapter


class LeaderboardAgent:
    """A Leaderboard agent behind sumodrive's ``Agent`` protocol (see the module docstring).

    ``style`` is how it is built and called (``1.0`` or ``2.0``); ``instance`` the live agent
    object (None before the first episode and once ``close`` destroyed it)."""

    weather_independent = False

    def __init__(self, spec: LeaderboardSpec, sensor_rules: bool = True) -> None:
        self.spec = spec
        self.cls = load_agent_class(spec.path)
        self.style = leaderboard_style(self.cls) if spec.style == "auto" else spec.style
        self.name = spec.name
        self.sensor_rules = bool(sensor_rules)
        self.track: str | None = None  # the agent's track, read with its first sensors()
        self.instance = None
        self._episode: tuple | None = None  # the episode the live instance was built for
        self._planned = False  # the live instance has driven (reset) its episode
        self._sensors: tuple[cs.SensorSpec, ...] | None = None
        self._owner: dict[str, str] = {}
        self._cameras: tuple = ()
        self._modalities: frozenset[str] = frozenset()
        self._imu: dict[str, cs.ImuState] = {}
        self._rng: np.random.Generator | None = None
        self._town = ""
        self._frame = 0
        self._warned_reverse = False

    def sensor_icons(self) -> list[str]:
        """The Leaderboard's icons of the declared sensors (its ``sensors_to_icons`` names; a
        camera of any kind is ``carla_camera``), as its results file lists them."""
        icons = {"sensor.other.gnss": "carla_gnss", "sensor.other.imu": "carla_imu",
                 "sensor.speedometer": "carla_speedometer"}  # fmt: skip
        return [icons.get(s.kind, "carla_camera") for s in self._known()]

    @property
    def declared(self) -> tuple[cs.SensorSpec, ...]:
        """The sensors of the first list read (``prepare`` reads it)."""
        return self._known()

    # -- Agent protocol
    def prepare(self, info: EpisodeInfo) -> None:
        """Build the agent for episode ``info`` as the Leaderboard builds it for a route and read its
        ``sensors()`` (see the module docstring); nothing when it is built for ``info`` already and
        has not driven it. What the agent raises becomes a ``LeaderboardAgentError``; a sensor list
        that cannot be simulated, or breaks the Leaderboard's rules, a ``ValueError``
        (``carla_sensors.SensorRuleError``) -- the instance is then destroyed."""
        key = (info.suite, info.town, info.route_id, info.weather, info.seed)
        if self.instance is not None and self._episode == key and not self._planned:
            return
        if info.road_option is None:
            raise ValueError("a Leaderboard agent needs the route's road options (EpisodeInfo.road_option): it "
                             "drives in evaluation and replay only")  # fmt: skip
        self.close()
        try:
            if self.style == "1.0":
                self.instance = self._construct(self.spec.config)  # its __init__ calls setup
                self._read_sensors()
                self._call("set_global_plan", *self._global_plan(info))
            else:
                self.instance = self._construct(CARLA_HOST, CARLA_PORT, False)
                self._call("set_global_plan", *self._global_plan(info))
                self._call("setup", self.spec.config)
                self._read_sensors()
        except BaseException:
            if self.instance is not None:  # as the Leaderboard's clean-up after a failed set-up
                with contextlib.suppress(Exception):
                    self.close()
            self.instance = None
            raise
        self._episode = key

    def sensors(self) -> Sensors:
        self._known()
        return Sensors(self._cameras, self._modalities, privileged=True)

    def reset(self, info: EpisodeInfo) -> None:
        self.prepare(info)  # nothing when run_loop prepared it for this episode
        self._planned = True
        declared = self._sensors
        interface = getattr(self.instance, "sensor_interface", None)
        for s in declared:
            if interface is not None:
                interface.register_sensor(s.id, s.kind, s)  # as the Leaderboard's wrapper registers them
        self._imu = {s.id: cs.ImuState(s, info.step_s) for s in declared if s.kind == cs.IMU}
        self._rng = np.random.default_rng([info.seed, info.route_id, zlib.crc32(info.weather.encode())])
        self._town = info.town
        self._frame = 0
        cs.geo_reference(info.town)  # a town without one fails here, before the first step

    def act(self, obs: Observation) -> Control:
        ego = obs.ego
        data = {}
        for s in self._sensors:
            if s.is_camera:
                frame = obs.frames[self._owner[s.id]][cs.CAMERA_MODALITY[s.kind]]
                value = (cs.bgra_rgb if s.kind == cs.RGB else cs.bgra_seg if s.kind == cs.SEG else cs.bgra_depth)(frame)
            elif s.kind == cs.SPEEDOMETER:
                value = {"speed": float(obs.speed_mps)}
            elif s.kind == cs.GNSS:
                where = cs.sensor_world_xyz(ego.x_m, ego.y_m, ego.heading_rad, s)
                value = cs.gnss_reading(self._town, where, self._rng)
            else:
                value = self._imu[s.id].reading(ego.x_m, ego.y_m, ego.heading_rad, self._rng)
            data[s.id] = value
        interface = getattr(self.instance, "sensor_interface", None)
        _shim("srunner.scenariomanager.timer").GameTime.tick(obs.time_s, self._frame)
        if interface is not None and callable(self.instance):
            for sid, value in data.items():
                interface.update_sensor(sid, value, self._frame)
            control = self._run("run_step()", self.instance)
        else:
            control = self._call("run_step", {k: (self._frame, v) for k, v in data.items()}, obs.time_s)
        self._frame += 1
        return self._control(control)

    def close(self) -> None:
        """``destroy()`` the live agent (once); nothing when there is none."""
        instance, self.instance, self._planned, self._episode = self.instance, None, False, None
        if instance is not None:
            self._run("destroy()", instance.destroy)

    # -- helpers
    def _run(self, what: str, fn, *args):
        """``fn(*args)`` inside the shim's scope; what it raises becomes a ``LeaderboardAgentError``
        naming the agent's call ``what``."""
        try:
            with shim_scope(self.spec.path.parent):
                return fn(*args)
        except INTERRUPTS:
            raise
        except BaseException as exc:  # agent code can raise anything, or exit
            raise LeaderboardAgentError(f"{self.cls.__name__}.{what} raised {type(exc).__name__}: {exc_text(exc)}") \
                from exc  # fmt: skip

    def _construct(self, *args):
        return self._run("__init__", self.cls, *args)

    def _call(self, method: str, *args):
        return self._run(f"{method}()", getattr(self.instance, method), *args)

    def _read_sensors(self) -> None:
        """The live instance's ``sensors()``: the first list read is checked against the
        Leaderboard's rules (unless ``sensor_rules`` is off) and adopted; a later one must equal it."""
        raw = self._run("sensors()", self.instance.sensors)
        if self._sensors is None:
            track = self._track()
            if self.sensor_rules:
                if not isinstance(track, str):
                    raise cs.SensorRuleError(f"the agent's track is {track!r}, not a leaderboard.autoagents."
                                             "autonomous_agent.Track (the Leaderboard compares it with the track "
                                             "run)")  # fmt: skip
                cs.check_sensor_rules(raw, self.style, track)
            self._adopt(cs.parse_sensors(raw))
            self.track = str(track)
        elif cs.parse_sensors(raw) != self._sensors:
            raise ValueError("the agent's sensors() changed between routes; sumodrive renders the list it read "
                             "first (the one the Leaderboard validates)")  # fmt: skip

    def _track(self) -> object:
        """The agent's ``self.track``: the value of a ``Track`` (the Leaderboard's enum, or its value
        string), or what else the agent set."""
        track = getattr(self.instance, "track", "SENSORS")
        return getattr(track, "value", track)

    def _known(self) -> tuple[cs.SensorSpec, ...]:
        if self._sensors is None:
            raise ValueError("a Leaderboard agent's sensors() are read once it is built for a route, as the "
                             "Leaderboard reads them; call prepare(info) first (run_loop does)")  # fmt: skip
        return self._sensors

    def _adopt(self, sensors: tuple[cs.SensorSpec, ...]) -> None:
        self._sensors = sensors
        self._cameras, self._modalities, self._owner = cs.camera_rig(sensors)

    def _global_plan(self, info: EpisodeInfo) -> tuple[list, list]:
        """(GPS plan, world plan) of the episode's route: every 1 m point with its road option."""
        carla = _shim("carla")
        road_option = _shim("agents.navigation.local_planner").RoadOption
        xy = np.asarray(info.route_xy, dtype=np.float64)
        d = np.diff(xy, axis=0)
        heading = np.arctan2(d[:, 1], d[:, 0])
        heading = np.r_[heading, heading[-1:]] if len(heading) else np.zeros(len(xy))
        lat0, lon0, _alt0 = cs.geo_reference(info.town)
        lat, lon = cs.location_to_gps(lat0, lon0, xy[:, 0], -xy[:, 1])
        world, gps = [], []
        for i, option in enumerate(np.asarray(info.road_option).tolist()):
            opt = road_option(int(option))
            t = carla.Transform(carla.Location(float(xy[i, 0]), -float(xy[i, 1]), 0.0),
                                carla.Rotation(0.0, -math.degrees(float(heading[i])), 0.0))  # fmt: skip
            world.append((t, opt))
            gps.append(({"lat": float(lat[i]), "lon": float(lon[i]), "z": 0.0}, opt))
        return gps, world

    def _control(self, control) -> Control:
        try:
            steer, throttle, brake = float(control.steer), float(control.throttle), float(control.brake)
        except (AttributeError, TypeError, ValueError):
            raise ValueError(f"run_step returned {type(control).__name__}, not a carla.VehicleControl") from None
        if getattr(control, "hand_brake", False):
            brake = 1.0
        if getattr(control, "reverse", False):
            throttle = 0.0
            if not self._warned_reverse:
                self._warned_reverse = True
                log.warning("%s asked for reverse, which sumodrive does not drive: its throttle is ignored while "
                            "it does", self.name)  # fmt: skip
        return Control(steer=steer, throttle=throttle, brake=brake)
