"""Scenario configuration: weathers, densities and benchmark suites, loaded and validated once.

Everything here is read from ``sumo_scenarios/`` into frozen dataclasses; a malformed file raises
``SumodriveError`` naming the file, the field and the problem.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StrictFloat,
    StrictInt,
    StrictStr,
    ValidationError,
    field_validator,
    model_validator,
)

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.sumo_scenarios import SUITES_DIR, WEATHERS_FILE

STEP_S = 0.1  # [s] the simulation step of every closed loop (10 Hz); datasets record one frame per step
TRAINING_WEATHERS = ("ClearNoon", "WetNoon", "HardRainNoon", "ClearSunset")
NEW_WEATHERS = ("SoftRainSunset", "WetSunset")  # the paper's test weathers: final tables only
TEST_WEATHERS = NEW_WEATHERS
#: CARLA's other presets (``harness.maps.weathergen``): for choosing recipes and checkpoints, never for training
VALIDATION_WEATHERS = ("CloudyNoon", "WetCloudyNoon", "MidRainyNoon", "SoftRainNoon",
                       "CloudySunset", "WetCloudySunset", "MidRainSunset", "HardRainSunset")  # fmt: skip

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
    split: str  # "training", "validation" or "new" (the test weathers)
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


@lru_cache(maxsize=4)
def load_weathers(path: Path = WEATHERS_FILE) -> dict[str, Weather]:
    """The weather presets of ``path`` by name, validated against ``_WeatherPreset``."""
    raw = _read_yaml(path)
    if not isinstance(raw, dict):
        raise SumodriveError(f"{path}: expected a mapping of weather names to presets")
    out = {}
    for name, fields in raw.items():
        if not (isinstance(name, str) and name and name == name.strip() and "," not in name):
            raise SumodriveError(f"{path}: weather name {name!r} must be a non-empty string without commas or "
                                 "surrounding spaces (--weathers lists names with commas); rename it")  # fmt: skip
        preset = _validate(_WeatherPreset, fields, f"{path}: weather {name!r}")
        out[name] = Weather(name=name, **preset.model_dump())
    return out


def check_learning_weathers(weathers, what: str, allow_test_weather: bool = False) -> None:
    """Refuse, in one line, data a policy would learn from in a weather outside the four training
    weathers (the paper's protocol: validation weathers are for choosing, test weathers for the
    final tables), unless ``allow_test_weather`` (``--allow-test-weather``, which the output's
    metadata records). ``what`` names the command for the message."""
    if allow_test_weather:
        return
    bad = [w for w in weathers if w not in TRAINING_WEATHERS]
    if not bad:
        return
    kinds = {w: "a test weather" if w in TEST_WEATHERS else
             "a validation weather" if w in VALIDATION_WEATHERS else "not a training weather" for w in bad}  # fmt: skip
    listed = ", ".join(f"{w} ({k})" for w, k in kinds.items())
    raise SumodriveError(f"{what} learns from the training weathers only ({', '.join(TRAINING_WEATHERS)}); "
                         f"got {listed}: drop it, or pass --allow-test-weather (recorded in the metadata)")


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


# -------------------------------------------------------------------------------------- file schemas
# What the YAML files may hold, as pydantic models: pydantic checks every type, range, name and
# unknown field and reports each problem with its place in the file; ``_validate`` turns the first
# one into a one-line ``SumodriveError``. The models stay private: the rest of the code sees the
# frozen dataclasses above.

_Number = Annotated[StrictFloat, Field(allow_inf_nan=False)]  # an int or float of YAML, finite
_Unit = Annotated[StrictFloat, Field(ge=0, le=1, allow_inf_nan=False)]  # 0-1
_NonNegative = Annotated[StrictFloat, Field(ge=0, allow_inf_nan=False)]
_Metres = Annotated[StrictFloat, Field(ge=0, allow_inf_nan=False)]
_Byte = Annotated[StrictInt, Field(ge=0, le=255)]
_Seed = Annotated[StrictInt, Field(ge=0)]
_Protocol = Literal[PROTOCOLS]
_Town = Literal[TOWN_NAMES]
_Density = Literal[DENSITY_NAMES]
_TimeoutRule = Literal[TIMEOUT_RULES]
_ScenarioType = Literal[tuple(SCENARIO_TYPES)]
_Side = Literal[SCENARIO_SIDES]


def _known_weather(name: str) -> str:
    known = load_weathers()
    if name not in known:
        raise ValueError(f"unknown weather {name!r}; valid weathers: {', '.join(known)}")
    return name


class _Schema(BaseModel):
    """A mapping with the model's fields and no others: a misspelt field is refused with the valid
    names, a missing one with its description (each field's ``Field(description=...)``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    @model_validator(mode="before")
    @classmethod
    def _a_mapping_of_known_fields(cls, data: Any) -> Any:
        fields = ", ".join(cls.model_fields)
        if not isinstance(data, dict):
            raise ValueError(f"must be a mapping with fields {fields}, got {_short(data)}")
        unknown = sorted(str(k) for k in data if k not in cls.model_fields)
        if unknown:
            raise ValueError(f"unknown field(s) {', '.join(unknown)}; valid fields: {fields}")
        for name, field in cls.model_fields.items():
            if field.is_required() and name not in data:
                raise ValueError(f"missing field {name!r}: {field.description}")
        return data


def _three_items(value: Any) -> Any:
    if not (isinstance(value, list) and len(value) == 3):
        raise ValueError(f"must be [r, g, b], three integers 0-255, got {_short(value)}")
    return value


_Rgb = Annotated[tuple[_Byte, _Byte, _Byte], BeforeValidator(_three_items)]


def _rgb(what: str) -> Any:
    return Field(description=f"{what}, [r, g, b] of integers 0-255")


class _WeatherPreset(_Schema):
    """One entry of ``weathers.yaml``: the fields of ``Weather`` but its name (units in the file's header)."""

    split: Literal["training", "validation", "new"] = Field(description="'training', 'validation' or 'new' (test)")
    sun_elevation_deg: Annotated[_Number, Field(ge=-90, le=90)] = Field(
        description="degrees above the horizon, -90 to 90")
    sun_azimuth_deg: Annotated[_Number, Field(ge=0, le=360)] = Field(
        description="compass bearing the sunlight comes from, degrees 0 to 360")
    sun_color: _Rgb = _rgb("sunlight colour")
    sun_intensity: _NonNegative = Field(description="a number >= 0, 1 = full sunlight")
    ambient: _Unit = Field(description="a number, the ambient light 0-1")
    sky_zenith: _Rgb = _rgb("sky colour overhead")
    sky_horizon: _Rgb = _rgb("sky colour at the horizon")
    cloudiness: _Unit = Field(description="a number 0-1")
    fog_density: _NonNegative = Field(description="fog extinction per metre, >= 0")
    fog_color: _Rgb = _rgb("fog colour")
    rain_intensity: _Unit = Field(description="a number 0-1")
    wetness: _Unit = Field(description="a number 0-1")


class _Endpoint(_Schema):
    """Where a route starts or ends."""

    lane: StrictStr = Field(description="the id of a drivable lane")
    pos_m: _Metres = Field(description="metres along the lane, >= 0")


class _Scenario(_Schema):
    """A scenario on a route (``ScenarioSpec``)."""

    type: _ScenarioType = Field(description=f"one of {', '.join(SCENARIO_TYPES)}")
    trigger_m: _Metres = Field(description="route metres from the start where it triggers, >= 0")
    side: _Side | None = Field(None, description="left or right: where a crossing vehicle comes from")


class _Route(_Schema):
    """A route of a suite; ``length_m`` and ``turns`` are notes of the generator, not read."""

    start: _Endpoint = Field(description="{lane: <lane id>, pos_m: <metres>}")
    goal: _Endpoint = Field(description="{lane: <lane id>, pos_m: <metres>}")
    length_m: float | None = None
    turns: str | None = None
    scenarios: list[_Scenario] = Field([], description="[{type: <scenario>, trigger_m: <metres>}, ...]")

    @model_validator(mode="after")
    def _goes_somewhere(self) -> _Route:
        if (self.start.lane, self.start.pos_m) == (self.goal.lane, self.goal.pos_m):
            raise ValueError(f"start equals goal ({self.goal.lane} at {self.goal.pos_m:g} m): a route that goes "
                             "nowhere; move the goal")  # fmt: skip
        return self

    @field_validator("scenarios")
    @classmethod
    def _in_trigger_order(cls, scenarios: list[_Scenario]) -> list[_Scenario]:
        triggers = [s.trigger_m for s in scenarios]
        if triggers != sorted(triggers):
            raise ValueError(f"must be listed in the order of their trigger_m, got {triggers}")
        return scenarios


def _distinct(items: list) -> list:
    twice = [x for i, x in enumerate(items) if x in items[:i]]
    if twice:
        raise ValueError(f"lists {twice[0]!r} twice (an episode would count twice); give each once, "
                         f"got {_short(items)}")
    return items


class _SuiteFile(_Schema):
    """A suite file (``Suite``)."""

    protocol: _Protocol = Field(description=f"one of {', '.join(PROTOCOLS)}")
    town: _Town = Field(description=f"one of {', '.join(TOWN_NAMES)}")
    density: _Density = Field(description=f"one of {', '.join(DENSITY_NAMES)}")
    weathers: Annotated[list[Annotated[StrictStr, AfterValidator(_known_weather)]], AfterValidator(_distinct)] = Field(
        min_length=1, description="a non-empty list of distinct weather names, e.g. [ClearNoon]"
    )
    seeds: Annotated[list[_Seed], AfterValidator(_distinct)] = Field(
        [0, 1, 2], min_length=1, description="distinct non-negative integers (default [0, 1, 2])")
    timeout: _TimeoutRule | None = Field(None, description="nocrash, lb1 or lb2 (default: the protocol's)")
    routes: list[_Route] = Field(min_length=1, description="a non-empty list of {start: ..., goal: ...}")
    description: StrictStr = ""


SUITE_FIELDS = frozenset(_SuiteFile.model_fields)
_SchemaT = TypeVar("_SchemaT", bound=_Schema)


def _validate(schema: type[_SchemaT], data: Any, where: str) -> _SchemaT:
    """``data`` checked against ``schema``; the first problem pydantic finds becomes one line of
    ``SumodriveError``: ``where``, the field's place (``routes[0].goal.pos_m``), what it must be, what
    it is, and how many other problems the file has."""
    try:
        return schema.model_validate(data)
    except ValidationError as exc:
        errors = exc.errors(include_url=False)
        more = f" (and {len(errors) - 1} more problem(s) in the file)" if len(errors) > 1 else ""
        raise SumodriveError(f"{_explain(errors[0], where)}{more}") from None


def _explain(error: Any, where: str) -> str:
    """One pydantic error (``ValidationError.errors()`` item) in the words of this project."""
    place = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in error["loc"]).lstrip(".")
    kind, ctx = error["type"], error.get("ctx", {})
    if kind == "value_error":  # the message of a check of ours, with its own 'got'
        text = str(ctx["error"])
    elif kind in ("too_short", "too_long"):
        n = ctx["min_length"] if kind == "too_short" else ctx["max_length"]
        text = f"must have at {'least' if kind == 'too_short' else 'most'} {n} item(s), got {_short(error['input'])}"
    else:  # "Input should be a valid number" -> "must be a valid number, got 'x'"
        text = f"{error['msg'].replace('Input should be', 'must be', 1)}, got {_short(error['input'])}"
    if not place:
        return f"{where}: {text}"
    return f"{where}: field {place!r}{' ' if text.startswith('must') else ': '}{text}"


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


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
    """Validate a suite file against ``_SuiteFile`` and build its ``Suite``."""
    raw = _read_yaml(path)
    if not isinstance(raw, dict):
        raise SumodriveError(f"{path}: expected a mapping with fields {', '.join(sorted(SUITE_FIELDS))}")
    f = _validate(_SuiteFile, raw, str(path))
    routes = tuple(
        RouteSpec(r.start.lane, r.start.pos_m, r.goal.lane, r.goal.pos_m,
                  tuple(ScenarioSpec(sc.type, sc.trigger_m, sc.side) for sc in r.scenarios))
        for r in f.routes
    )  # fmt: skip
    return Suite(
        name=path.stem,
        protocol=f.protocol,
        town=f.town,
        density=f.density,
        weathers=tuple(f.weathers),
        seeds=tuple(f.seeds),
        timeout=f.timeout or ("nocrash" if f.protocol == "nocrash" else "lb1"),
        routes=routes,
        path=path,
        description=f.description,
    )


class _UniqueKeyLoader(yaml.SafeLoader):
    """YAML's safe loader, refusing a mapping that gives a key twice (where the last would silently win)."""

    def construct_mapping(self, node, deep=False):
        seen: dict = {}
        for key_node, _value in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                hash(key)
            except TypeError:
                continue  # the base class reports an unhashable key
            if key in seen:
                lines = f"lines {seen[key] + 1} and {key_node.start_mark.line + 1}"
                raise yaml.constructor.ConstructorError(None, None, f"key {key!r} is given twice ({lines}); keep one",
                                                        key_node.start_mark)  # fmt: skip
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep=deep)


def _read_yaml(path: Path):
    try:
        with open(path) as f:
            return yaml.load(f, Loader=_UniqueKeyLoader)  # noqa: S506 -- a SafeLoader
    except FileNotFoundError:
        raise SumodriveError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise SumodriveError(f"{path} is a folder, not a YAML file; give the suite's .yaml file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SumodriveError(f"{path} cannot be read ({getattr(exc, 'strerror', None) or type(exc).__name__}); "
                             "check the path and its permissions") from None  # fmt: skip
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f" (line {mark.line + 1})" if mark else ""
        raise SumodriveError(f"{path}: not valid YAML{line}: {getattr(exc, 'problem', exc)}") from None


# ------------------------------------------------------------------ the schema machinery, for other files
# Other YAML files of the project (``harness.study``'s spec) are checked the same way: a mapping of
# exactly the model's fields, every problem one ``SumodriveError`` line naming its place, a key
# given twice refused.

FileSchema = _Schema
validate_file = _validate
read_yaml_file = _read_yaml
known_weather = _known_weather
