"""The files of a run folder read as data: pydantic schemas of ``manifest.json``, the journal
records ``episodes/<tag>.json``, ``episodes.csv`` and ``infractions.csv`` (``docs/results.md``).

Every reader of a run folder goes through here, so a hand-edited or damaged file is one line
naming the file, the field (and, for a table, the line) and what it must be — never a
``KeyError`` or ``TypeError`` further on. As in ``harness.core.config`` (the suites), pydantic
checks the types and ``problem`` turns its first complaint into words; unlike a suite file these
files are written by sumodrive, so a field the schema does not know is kept (a newer version's),
and the fields later versions added are optional (what earlier versions wrote stays readable:
``tests/harness/runs/test_schemas.py`` loads every committed run folder). Types are strict
(JSON numbers for numbers, no text that happens to parse), so a record read back is exactly what
was written.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StrictBool,
    StrictFloat,
    StrictInt,
    StrictStr,
    TypeAdapter,
    ValidationError,
)

from sumodrive.harness.core.errors import SumodriveError

_Number = StrictFloat  # a JSON int or float (NaN allowed: a route that could not be planned has length NaN)
_Count = Annotated[StrictInt, Field(ge=0)]


class _Written(BaseModel):
    """A mapping sumodrive wrote: the listed fields typed, other fields (a newer version's) kept."""

    model_config = ConfigDict(extra="allow", strict=True)


# ------------------------------------------------------------------ manifest.json


class _SuiteRef(_Written):
    name: StrictStr
    path: StrictStr
    sha256: StrictStr
    town: StrictStr | None = None
    density: StrictStr | None = None
    protocol: StrictStr | None = None


class _AgentRef(_Written):
    kind: Literal["builtin", "checkpoint", "class", "leaderboard", "object"]
    spec: StrictStr
    name: StrictStr
    sha256: StrictStr | None = None
    file: StrictStr | None = None
    # a Leaderboard agent's, since the sensor rules: its style, track, and whether the rules held
    leaderboard: StrictStr | None = None
    track: StrictStr | None = None
    sensor_rules: StrictBool | None = None


class _Git(_Written):
    commit: StrictStr | None = None
    dirty: StrictBool | None = None


class RunManifest(_Written):
    """``manifest.json`` of ``sumodrive evaluate`` (keys in ``docs/results.md``)."""

    manifest_version: StrictInt = 1
    suite: _SuiteRef
    agent: _AgentRef
    scoring: StrictStr
    seeds: list[Annotated[StrictInt, Field(ge=0)]]
    routes: list[Annotated[StrictInt, Field(ge=0)]]
    weathers: list[StrictStr]
    n_planned: StrictInt | None = None
    backend: StrictStr | None = None
    workers: StrictInt | None = None
    device: StrictStr | None = None
    devices: list[StrictStr] | None = None  # since the device field
    command: StrictStr = ""
    detection: dict[str, Any] | None = None
    versions: dict[str, StrictStr | None] | None = None
    git: _Git | None = None
    created_unix_s: _Number | None = None
    resumed_by: list[StrictStr] | None = None
    agent_timeout_s: _Number | None = None  # since --agent-timeout
    agent_timeouts: list[StrictStr] | None = None


class TablesManifest(_Written):
    """What ``rescore`` needs of a manifest: the scoring version and the weathers' order."""

    scoring: StrictStr
    weathers: list[StrictStr]


MANIFEST_FIX = "repair it (docs/results.md lists its keys) or use another --out"


def read_manifest(folder: Path, schema: type[_Written] = RunManifest, fix: str = MANIFEST_FIX) -> dict:
    """``folder/manifest.json`` checked against ``schema``; a damaged one is a one-line error."""
    path = Path(folder) / "manifest.json"
    try:
        raw = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise SumodriveError(f"{path} is damaged ({type(exc).__name__}); {fix}") from None
    check(schema, raw, path, fix)
    return raw


def check(schema: type[BaseModel], data: Any, path: Path, fix: str) -> None:
    """``data`` (read from ``path``) valid for ``schema``, or a one-line ``SumodriveError``."""
    try:
        schema.model_validate(data)
    except ValidationError as exc:
        raise SumodriveError(f"{path}: {problem(exc)}; {fix}") from None


def problem(exc: ValidationError, line_of=None) -> str:
    """pydantic's first complaint in words: ``field 'seeds' must be a valid list, got '0,1'``;
    ``line_of(loc)`` (tables) turns the row index into ``line N: `` and drops it from the place."""
    errors = exc.errors(include_url=False)
    err = errors[0]
    loc = list(err["loc"])
    where = ""
    if line_of is not None and loc and isinstance(loc[0], int):
        where = f"line {line_of(loc.pop(0))}: "
    place = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in loc).lstrip(".")
    more = f" (and {len(errors) - 1} more problem(s))" if len(errors) > 1 else ""
    if err["type"] == "missing":
        return f"{where}field {place!r} is missing{more}"
    text = err["msg"].replace("Input should be", "must be", 1)
    if not place:
        return f"{where}{text}, got {_short(err['input'])}{more}"
    return f"{where}field {place!r} {text}, got {_short(err['input'])}{more}"


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


# ------------------------------------------------------------------ journal records


class _Row(_Written):
    """A journal record's ``row``: the columns of ``episodes.csv``."""

    suite: StrictStr
    route_id: _Count
    weather: StrictStr
    seed: _Count
    agent: StrictStr
    status: StrictStr
    success: Literal[0, 1]
    route_completion: _Number
    infraction_score: _Number
    driving_score: _Number
    collisions_pedestrian: _Count
    collisions_vehicle: _Count
    collisions_layout: _Count
    red_light: _Count
    stop_sign: _Count
    outside_route_lanes: _Number
    route_deviation: _Count
    agent_blocked: _Count
    timeout: _Count
    route_length_m: _Number
    duration_game_s: _Number
    duration_system_s: _Number
    steps: _Count
    trajectory_sha256: StrictStr
    min_speed: _Count = 0  # since LB 2.0 scoring
    scoring: StrictStr | None = None  # since the scoring versions
    error: StrictStr = ""  # since the error column


class _Event(_Written):
    time_s: _Number
    type: StrictStr
    x: _Number
    y: _Number
    other: StrictStr
    value: _Number


class JournalRecord(_Written):
    """``episodes/<tag>.json``: ``{"row": {...}, "events": [...]}``."""

    row: _Row
    events: list[_Event]


def record_problem(rec: Any) -> str | None:
    """What is wrong with a journal record (None: nothing)."""
    try:
        JournalRecord.model_validate(rec)
    except ValidationError as exc:
        return problem(exc)
    return None


# ------------------------------------------------------------------ tables


def _csv_float(value: Any) -> Any:
    """An empty cell is NaN (pandas writes NaN so: a route that could not be planned)."""
    return math.nan if value == "" else value


_CsvFloat = Annotated[float, BeforeValidator(_csv_float)]


class _Lax(BaseModel):
    """A table row as text, numbers parsed from it; other columns kept."""

    model_config = ConfigDict(extra="allow")


class _EpisodeCsvRow(_Lax):
    suite: str
    route_id: Annotated[int, Field(ge=0)]
    weather: str
    seed: Annotated[int, Field(ge=0)]
    agent: str
    status: str
    success: Annotated[int, Field(ge=0, le=1)]
    route_completion: _CsvFloat
    infraction_score: _CsvFloat
    driving_score: _CsvFloat
    collisions_pedestrian: int
    collisions_vehicle: int
    collisions_layout: int
    red_light: int
    stop_sign: int
    outside_route_lanes: _CsvFloat
    route_deviation: int
    agent_blocked: int
    timeout: int
    route_length_m: _CsvFloat
    duration_game_s: _CsvFloat
    duration_system_s: _CsvFloat
    steps: int
    trajectory_sha256: str
    min_speed: int = 0
    scoring: str = ""
    error: str = ""


class _InfractionCsvRow(_Lax):
    route_id: int
    weather: str
    seed: int
    time_s: _CsvFloat
    type: str
    x: _CsvFloat
    y: _CsvFloat
    other: str
    value: _CsvFloat


TABLES = {"episodes.csv": _EpisodeCsvRow, "infractions.csv": _InfractionCsvRow}
_ADAPTERS = {name: TypeAdapter(list[schema]) for name, schema in TABLES.items()}


def check_table(path: Path, text: str, fix: str) -> tuple[list[str], list[dict[str, Any]]]:
    """``text`` (the file ``path``: ``episodes[_<v>].csv`` or ``infractions.csv``) as a table of
    its schema: a header with the schema's required columns, every line with the header's number
    of fields (a file cut short ends in a short line), every cell of its type; else a one-line
    ``SumodriveError``. Returns (the header, the rows as the schema parsed them: int, float — an
    empty cell NaN — and str; a column the schema does not know as its text)."""
    name = "infractions.csv" if Path(path).name.startswith("infractions") else "episodes.csv"  # episodes_<v>.csv too
    schema = TABLES[name]
    try:
        lines = list(csv.reader(io.StringIO(text), strict=True))
    except csv.Error as exc:
        raise SumodriveError(f"{path} is damaged (not CSV: {exc}); {fix}") from None
    if not lines:
        raise SumodriveError(f"{path} is damaged (empty: no header); {fix}")
    header = lines[0]
    required = [n for n, f in schema.model_fields.items() if f.is_required()]
    missing = [c for c in required if c not in header]
    if missing:
        raise SumodriveError(f"{path} is damaged (no column {', '.join(missing)}); {fix}")
    for i, fields in enumerate(lines[1:], start=2):
        if len(fields) != len(header):
            cut = " (the file is cut short)" if i == len(lines) else ""
            raise SumodriveError(f"{path} is damaged (line {i} has {len(fields)} of the header's {len(header)} fields"
                                 f"{cut}); {fix}")  # fmt: skip
    rows = [dict(zip(header, fields, strict=True)) for fields in lines[1:]]
    try:
        parsed = _ADAPTERS[name].validate_python(rows)
    except ValidationError as exc:
        raise SumodriveError(f"{path} is damaged ({problem(exc, line_of=lambda i: i + 2)}); {fix}") from None
    return header, [m.model_dump() for m in parsed]
