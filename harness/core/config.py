"""Scenario configuration: weathers, densities and benchmark suites, loaded and validated once.

Everything here is read from ``sumo_scenarios/`` into frozen dataclasses; a malformed file raises
``SumodriveError`` naming the file, the field and the problem.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import yaml

from harness.core.errors import SumodriveError
from sumo_scenarios import SUITES_DIR, WEATHERS_FILE

STEP_S = 0.1  # [s] the simulation step of every closed loop (10 Hz); datasets record one frame per step
TRAINING_WEATHERS = ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset")
NEW_WEATHERS = ("SoftRainSunset", "WetSunset")

#: (vehicles, pedestrians) per town and density name — the table of ``docs/metrics.md``.
DENSITIES: dict[str, dict[str, tuple[int, int]]] = {
    "town01": {"empty": (0, 0), "regular": (20, 50), "dense": (100, 250), "busy": (120, 120)},
    "town02": {"empty": (0, 0), "regular": (15, 50), "dense": (70, 150), "busy": (70, 70)},
    "town05": {"empty": (0, 0), "regular": (60, 60), "dense": (200, 250), "busy": (120, 120)},
}
DENSITY_NAMES = ("empty", "regular", "dense", "busy")
TOWN_NAMES = tuple(DENSITIES)  # every town has a layout in ``harness.maps.towns``
PROTOCOLS = ("nocrash", "leaderboard")
TIMEOUT_RULES = ("nocrash", "lb1", "lb2")


def density_counts(town: str, density: str) -> tuple[int, int]:
    """(vehicles, pedestrians) for a named density in a town."""
    if town not in DENSITIES:
        raise SumodriveError(f"unknown town {town!r}; valid towns: {', '.join(DENSITIES)}")
    if density not in DENSITY_NAMES:
        raise SumodriveError(f"unknown density {density!r}; valid densities: {', '.join(DENSITY_NAMES)}")
    return DENSITIES[town][density]


@dataclass(frozen=True)
class Weather:
    """One weather preset (see ``sumo_scenarios/weathers.yaml`` for units)."""

    name: str
    split: str  # "training" or "new"
    sun_elevation_deg: float
    sun_azimuth_deg: float
    sun_color: tuple[int, int, int]
    sun_intensity: float
    ambient: float
    sky_zenith: tuple[int, int, int]
    sky_horizon: tuple[int, int, int]
    cloudiness: float
    fog_density: float
    fog_color: tuple[int, int, int]
    rain_intensity: float
    wetness: float


_WEATHER_FLOATS = (
    "sun_elevation_deg", "sun_azimuth_deg", "sun_intensity", "ambient", "cloudiness",
    "fog_density", "rain_intensity", "wetness",
)  # fmt: skip
_WEATHER_COLORS = ("sun_color", "sky_zenith", "sky_horizon", "fog_color")


@lru_cache(maxsize=4)
def load_weathers(path: Path = WEATHERS_FILE) -> dict[str, Weather]:
    raw = _read_yaml(path)
    if not isinstance(raw, dict):
        raise SumodriveError(f"{path}: expected a mapping of weather names to presets")
    out = {}
    for name, fields in raw.items():
        where = f"{path}: weather {name!r}"
        if not isinstance(fields, dict):
            raise SumodriveError(f"{where}: expected a mapping of fields")
        kw = {"name": name}
        split = fields.get("split")
        if split not in ("training", "new"):
            raise SumodriveError(f"{where}: field 'split' must be 'training' or 'new', got {split!r}")
        kw["split"] = split
        for f in _WEATHER_FLOATS:
            kw[f] = _number(fields, f, where)
        for f in _WEATHER_COLORS:
            v = fields.get(f)
            if not (isinstance(v, list) and len(v) == 3 and all(isinstance(c, int) and 0 <= c <= 255 for c in v)):
                raise SumodriveError(f"{where}: field {f!r} must be a list of three integers 0-255, got {v!r}")
            kw[f] = tuple(v)
        unknown = set(fields) - set(_WEATHER_FLOATS) - set(_WEATHER_COLORS) - {"split"}
        if unknown:
            raise SumodriveError(f"{where}: unknown field(s) {', '.join(sorted(unknown))}")
        out[name] = Weather(**kw)
    return out


def get_weather(name: str) -> Weather:
    weathers = load_weathers()
    if name not in weathers:
        raise SumodriveError(f"unknown weather {name!r}; valid weathers: {', '.join(weathers)}")
    return weathers[name]


# -------------------------------------------------------------------------------------------- suites


#: Scenario types of a Leaderboard route (``harness.eval.scenarios``) -> the Leaderboard 1.0
#: scenario number each reproduces
SCENARIO_TYPES = {
    "control_loss": 1,
    "crossing_pedestrian": 3,
    "turn_cyclist": 4,
    "red_light_runner": 7,
    "unprotected_left": 8,
    "right_turn_crossing": 9,
    "junction_crossing": 10,
}
SCENARIO_SIDES = ("left", "right")


@dataclass(frozen=True)
class ScenarioSpec:
    """A scenario on a route: its type (``SCENARIO_TYPES``), where it triggers (the route distance
    from the start, metres: when the ego's route progress reaches it) and, for the junction
    types that send a crossing vehicle, the side it comes from (None: the scenario's default)."""

    type: str
    trigger_m: float
    side: str | None = None


@dataclass(frozen=True)
class RouteSpec:
    """A route: start and goal as (drivable lane id, position along the lane in metres), and the
    scenarios along it (Leaderboard suites)."""

    start_lane: str
    start_pos_m: float
    goal_lane: str
    goal_pos_m: float
    scenarios: tuple[ScenarioSpec, ...] = ()


@dataclass(frozen=True)
class Suite:
    name: str
    protocol: str  # nocrash | leaderboard
    town: str
    density: str
    weathers: tuple[str, ...]
    seeds: tuple[int, ...]
    timeout: str  # nocrash | lb1 | lb2
    routes: tuple[RouteSpec, ...]
    path: Path
    description: str = ""

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.path.read_bytes()).hexdigest()


SUITE_FIELDS = {"protocol", "town", "density", "weathers", "seeds", "timeout", "routes", "description"}


def suite_names(folder: Path = SUITES_DIR) -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in folder.glob("*.yaml")))


def load_suite(name_or_path: str | Path, folder: Path = SUITES_DIR) -> Suite:
    """Load a suite by name (from ``sumo_scenarios/suites``) or from a YAML path; validates it."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") and p.exists():
        path = p
    else:
        path = folder / f"{name_or_path}.yaml"
        if not path.exists():
            names = suite_names(folder)
            raise SumodriveError(f"unknown suite {str(name_or_path)!r}; valid suites: {', '.join(names)}")
    return parse_suite(path)


def parse_suite(path: Path) -> Suite:
    raw = _read_yaml(path)
    where = str(path)
    if not isinstance(raw, dict):
        raise SumodriveError(f"{where}: expected a mapping with fields {', '.join(sorted(SUITE_FIELDS))}")
    unknown = set(raw) - SUITE_FIELDS
    if unknown:
        raise SumodriveError(f"{where}: unknown field(s) {', '.join(sorted(unknown))}")
    for f in ("protocol", "town", "density", "weathers", "routes"):
        if f not in raw:
            raise SumodriveError(f"{where}: missing field {f!r}")
    protocol = raw["protocol"]
    if protocol not in PROTOCOLS:
        raise SumodriveError(f"{where}: field 'protocol' must be one of {', '.join(PROTOCOLS)}, got {protocol!r}")
    town = raw["town"]
    if town not in TOWN_NAMES:
        raise SumodriveError(f"{where}: field 'town' must be one of {', '.join(TOWN_NAMES)}, got {town!r}")
    density = raw["density"]
    if density not in DENSITY_NAMES:
        raise SumodriveError(f"{where}: field 'density' must be one of {', '.join(DENSITY_NAMES)}, got {density!r}")
    weathers = raw["weathers"]
    known = load_weathers()
    if not (isinstance(weathers, list) and weathers and all(isinstance(w, str) for w in weathers)):
        raise SumodriveError(f"{where}: field 'weathers' must be a non-empty list of weather names")
    for w in weathers:
        if w not in known:
            raise SumodriveError(f"{where}: field 'weathers': unknown weather {w!r}; valid: {', '.join(known)}")
    seeds = raw.get("seeds", [0, 1, 2])
    if not (isinstance(seeds, list) and seeds and all(isinstance(s, int) and s >= 0 for s in seeds)):
        raise SumodriveError(f"{where}: field 'seeds' must be a non-empty list of non-negative integers")
    timeout = raw.get("timeout", "nocrash" if protocol == "nocrash" else "lb1")
    if timeout not in TIMEOUT_RULES:
        raise SumodriveError(f"{where}: field 'timeout' must be one of {', '.join(TIMEOUT_RULES)}, got {timeout!r}")
    routes_raw = raw["routes"]
    if not (isinstance(routes_raw, list) and routes_raw):
        raise SumodriveError(f"{where}: field 'routes' must be a non-empty list")
    routes = []
    for i, r in enumerate(routes_raw):
        rw = f"{where}: field 'routes[{i}]'"
        if not isinstance(r, dict):
            raise SumodriveError(f"{rw} must be a mapping with start and goal")
        for end in ("start", "goal"):
            v = r.get(end)
            if not (
                isinstance(v, dict)
                and isinstance(v.get("lane"), str)
                and isinstance(v.get("pos_m"), int | float)
                and v["pos_m"] >= 0
            ):
                raise SumodriveError(
                    f"{where}: field 'routes[{i}].{end}' must be {{lane: <lane id>, pos_m: <metres >= 0>}}, got {v!r}"
                )
        unknown = set(r) - {"start", "goal", "length_m", "turns", "scenarios"}
        if unknown:
            raise SumodriveError(f"{rw}: unknown field(s) {', '.join(sorted(unknown))}")
        scenarios = _scenarios(r.get("scenarios", []), f"{where}: field 'routes[{i}].scenarios'")
        routes.append(
            RouteSpec(
                r["start"]["lane"], float(r["start"]["pos_m"]), r["goal"]["lane"], float(r["goal"]["pos_m"]), scenarios
            )  # fmt: skip
        )
    return Suite(
        name=path.stem,
        protocol=protocol,
        town=town,
        density=density,
        weathers=tuple(weathers),
        seeds=tuple(seeds),
        timeout=timeout,
        routes=tuple(routes),
        path=path,
        description=str(raw.get("description", "")),
    )


def _scenarios(raw, where: str) -> tuple[ScenarioSpec, ...]:
    """The ``scenarios`` list of a route: ``{type: <name>, trigger_m: <metres >= 0>[, side: left|right]}``."""
    if not isinstance(raw, list):
        raise SumodriveError(f"{where} must be a list of {{type, trigger_m}}")
    out = []
    for k, sc in enumerate(raw):
        if not (isinstance(sc, dict) and set(sc) <= {"type", "trigger_m", "side"} and {"type", "trigger_m"} <= set(sc)):
            form = "{type: <scenario>, trigger_m: <metres>[, side: left|right]}"
            raise SumodriveError(f"{where} item {k} must be {form}, got {sc!r}")
        if sc["type"] not in SCENARIO_TYPES:
            valid = ", ".join(SCENARIO_TYPES)
            raise SumodriveError(f"{where} item {k}: unknown scenario type {sc['type']!r}; valid: {valid}")
        t = sc["trigger_m"]
        if isinstance(t, bool) or not isinstance(t, int | float) or not t >= 0:
            raise SumodriveError(f"{where} item {k}: trigger_m must be a number of metres >= 0, got {t!r}")
        side = sc.get("side")
        if side is not None and side not in SCENARIO_SIDES:
            raise SumodriveError(f"{where} item {k}: side must be one of {', '.join(SCENARIO_SIDES)}, got {side!r}")
        out.append(ScenarioSpec(sc["type"], float(t), side))
    if [s.trigger_m for s in out] != sorted(s.trigger_m for s in out):
        raise SumodriveError(f"{where}: scenarios must be listed in the order of their trigger_m")
    return tuple(out)


def _read_yaml(path: Path):
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except FileNotFoundError:
        raise SumodriveError(f"{path}: file not found") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f" (line {mark.line + 1})" if mark else ""
        raise SumodriveError(f"{path}: not valid YAML{line}: {getattr(exc, 'problem', exc)}") from None


def _number(fields: dict, f: str, where: str) -> float:
    v = fields.get(f)
    if not isinstance(v, int | float) or isinstance(v, bool):
        raise SumodriveError(f"{where}: field {f!r} must be a number, got {v!r}")
    return float(v)
