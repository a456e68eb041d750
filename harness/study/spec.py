"""The study spec (``sumodrive study SPEC.yaml``): its file schema, its checks and the grid of cells
it resolves to.

A spec names one shared expert collection, named weather sets and recipes, a grid of cells
(method x hours x training weathers x λ x training seed x recipe) and the suites every cell is
evaluated on. Everything is checked before anything runs: an unknown or misspelt field, a value
out of its range, a name listed twice, a recipe or weather set the grid names but the spec lacks,
more hours than the expert collection will hold, a suite that does not exist, a weather outside
the training weathers in training: each is one ``SumodriveError`` line naming the file and the
field (``harness.core.config``'s schema machinery, as for suite files).

A cell is named from its grid values, ``<method>[-lam<λ>]_<hours>h_<weathers>_<recipe>_s<seed>``
(``att-loss-lam10_2h_training_dagger_s0``), and identified by its *settings*: the resolved values
that make its results (method, λ, hours, weathers, seed, the recipe with the preset it resolves
to, the expert collection's town, density, image size and subset seed), a JSON object whose
sha256 the cell's folder records (``cell.json``). ``cilpp`` has no λ: its cells are named and
identified without one, and a grid with several λ gives one ``cilpp`` cell for all of them.
Paths in the spec are relative to the folder the command runs in, as every flag's are.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

from pydantic import AfterValidator, Field, StrictBool, StrictFloat, StrictInt, StrictStr

from sumodrive.harness.core.config import (
    DENSITY_NAMES,
    TEST_WEATHERS,
    TOWN_NAMES,
    TRAINING_WEATHERS,
    VALIDATION_WEATHERS,
    FileSchema,
    known_weather,
    read_yaml_file,
    validate_file,
)
from sumodrive.harness.core.errors import SumodriveError

METHODS = ("cilpp", "att-loss")  # the paper's comparison; the mask baselines need a mask predictor
SCORINGS = ("lb1", "lb2", "lb21")
FPS = 10  # frames per simulated second (harness.core.dataformat.FPS)
MAX_CELLS = 10_000
SETTINGS_VERSION = 1

# ------------------------------------------------------------------ field types


def _name(value: str) -> str:
    if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9.+-]{0,39}", value):
        raise ValueError(f"must be a name of 1-40 letters, digits, '.', '+' or '-' (it names folders), got {value!r}")
    return value


def _distinct(items: list) -> list:
    twice = [x for i, x in enumerate(items) if x in items[:i]]
    if twice:
        raise ValueError(f"lists {twice[0]!r} twice; give each value once")
    return items


def _path(value: str) -> str:
    if not value.strip():
        raise ValueError("is an empty string; name a folder")
    return value


_Name = Annotated[StrictStr, AfterValidator(_name)]
_Path = Annotated[StrictStr, AfterValidator(_path)]
_Hours = Annotated[StrictFloat, Field(gt=0, le=10_000, allow_inf_nan=False)]
_Unit = Annotated[StrictFloat, Field(ge=0, le=1, allow_inf_nan=False)]
_Fraction = Annotated[StrictFloat, Field(gt=0, le=1, allow_inf_nan=False)]
_Weight = Annotated[StrictFloat, Field(ge=0, le=1e6, allow_inf_nan=False)]
_Rate = Annotated[StrictFloat, Field(gt=0, le=10, allow_inf_nan=False)]
_Seed = Annotated[StrictInt, Field(ge=0, le=2**31 - 1)]
_Epochs = Annotated[StrictInt, Field(ge=1, le=10_000)]
_Batch = Annotated[StrictInt, Field(ge=1, le=65_536)]
_Stride = Annotated[StrictInt, Field(ge=1, le=1000)]
_Workers = Annotated[StrictInt, Field(ge=1, le=64)]
_Weather = Annotated[StrictStr, AfterValidator(known_weather)]
_Weathers = Annotated[list[_Weather], AfterValidator(_distinct), Field(min_length=1)]


# ------------------------------------------------------------------ the file's schema


class _Expert(FileSchema):
    """The shared expert collection: collected (or resumed) by the study before any cell."""

    data: _Path = Field(description="the dataset folder of the shared expert collection")
    town: Literal[TOWN_NAMES] = "town01"
    density: Literal[DENSITY_NAMES] = "busy"
    weathers: _Weathers = Field(description="its weathers, hours split evenly (the four training weathers)")
    hours: _Hours = Field(description="its simulated hours in all, at least what the largest cell takes")
    seed: _Seed = 0
    noise_injection: _Unit = 0.0
    image_size: Annotated[StrictInt, Field(ge=16, le=1024)] = 96
    max_episode_s: Annotated[StrictFloat, Field(ge=0.1, le=86_400, allow_inf_nan=False)] = 240.0
    subset_seed: _Seed = 0


class _Pretrain(FileSchema):
    """``sumodrive pretrain`` of the backbone on the cell's own expert hours."""

    epochs: _Epochs = 8
    lr: _Rate = 1e-3
    batch_size: _Batch = 32
    frame_stride: _Stride = 3
    standstill_keep: _Fraction = 0.2
    augment: StrictBool = True


class _Round(FileSchema):
    """One on-policy (DAgger) round: the cell's last checkpoint drives, the expert labels."""

    hours: _Hours = Field(description="simulated hours of the round, over the cell's weathers")
    beta: _Unit = Field(description="probability that the expert drives a segment, 0-1")
    epochs: _Epochs | None = None
    warm_start: StrictBool | None = Field(None, description="train after the round from the last checkpoint "
                                          "(true) or afresh (false); default: the recipe's warm_start")


class _Model(FileSchema):
    """Architecture fields of the preset to replace (``model.cilpp.CILppConfig``)."""

    backbone_depth: Literal[18, 34] | None = None
    backbone_width: Annotated[StrictInt, Field(ge=1, le=512)] | None = None
    backbone_cut: Literal["layer3", "layer4"] | None = None
    d_model: Annotated[StrictInt, Field(ge=1, le=4096)] | None = None
    n_layers: Annotated[StrictInt, Field(ge=1, le=64)] | None = None
    n_heads: Annotated[StrictInt, Field(ge=1, le=64)] | None = None
    ffn_dim: Annotated[StrictInt, Field(ge=1, le=65_536)] | None = None
    mlp_dims: Annotated[list[Annotated[StrictInt, Field(ge=1, le=65_536)]], Field(min_length=1)] | None = None


class _Train(FileSchema):
    """Training fields of the preset to replace (``model.presets.TrainPreset``)."""

    lr: _Rate | None = None
    lr_milestones: list[Annotated[StrictInt, Field(ge=1)]] | None = None
    batch_size: _Batch | None = None
    weight_decay: _Weight | None = None
    lr_gamma: _Fraction | None = None
    lr_floor: Annotated[StrictFloat, Field(ge=0, le=10, allow_inf_nan=False)] | None = None
    grad_clip_norm: Annotated[StrictFloat, Field(gt=0, le=1e6, allow_inf_nan=False)] | None = None
    frame_stride: _Stride | None = None
    standstill_keep: _Fraction | None = None
    attention_layer: StrictInt | None = None
    precision: Literal["fp32", "bf16"] | None = None
    attention_fp32: Literal["block", "core"] | None = None
    channels_last: StrictBool | None = None
    speed_loss_weight: _Weight | None = None
    balance_bins: StrictBool | None = None


class _Recipe(FileSchema):
    """How a cell is trained from its data."""

    preset: Literal["cpu", "paper"] = "cpu"
    epochs: _Epochs | None = None
    augment: StrictBool | None = None
    aux_weight: _Weight | None = None
    image_size: Annotated[StrictInt, Field(ge=16, le=1024)] | None = None
    pretrain: _Pretrain | None = None
    rounds: list[_Round] = []
    warm_start: StrictBool = False
    checkpoint: Literal["best", "last"] = "best"
    segment_s: Annotated[StrictFloat, Field(ge=0.1, le=3600, allow_inf_nan=False)] = 2.0
    model: _Model = _Model()
    train: _Train = _Train()


class _Grid(FileSchema):
    """The axes whose product is the study's cells."""

    method: Annotated[list[Literal[METHODS]], AfterValidator(_distinct), Field(min_length=1)] = Field(
        description="a list of cilpp, att-loss")
    hours: Annotated[list[_Hours], AfterValidator(_distinct), Field(min_length=1)] = Field(
        description="a list of expert hours per cell")
    weathers: Annotated[list[_Name], AfterValidator(_distinct), Field(min_length=1)] | None = None
    att_weight: Annotated[list[_Weight], AfterValidator(_distinct), Field(min_length=1)] | None = None
    seed: Annotated[list[_Seed], AfterValidator(_distinct), Field(min_length=1)] = Field(
        description="a list of training seeds")
    recipe: Annotated[list[_Name], AfterValidator(_distinct), Field(min_length=1)] = Field(
        description="a list of names of the spec's recipes")


class _Suite(FileSchema):
    """One evaluation of every cell."""

    name: _Name = Field(description="a name for its results (a folder of each cell)")
    suite: _Path = Field(description="a suite name (sumodrive suites) or a suite file")
    weathers: _Weathers | None = None
    routes: Annotated[list[Annotated[StrictInt, Field(ge=0)]], AfterValidator(_distinct),
                      Field(min_length=1)] | None = None  # fmt: skip


class _Evaluate(FileSchema):
    """Where and with which seeds every cell's final checkpoint is evaluated."""

    seeds: Literal["train"] | Annotated[list[_Seed], AfterValidator(_distinct), Field(min_length=1)] = "train"
    scoring: Literal[SCORINGS] = "lb1"
    suites: Annotated[list[_Suite], Field(min_length=1)] = Field(description="a list of {name: ..., suite: ...}")


class _Resources(FileSchema):
    """How each cell uses the machine (not part of a cell's identity)."""

    threads: Annotated[StrictInt, Field(ge=1, le=256)] | None = None
    collect_workers: _Workers = 1
    eval_workers: Annotated[StrictInt, Field(ge=0, le=64)] = 1
    loader_workers: Annotated[StrictInt, Field(ge=0, le=64)] = 0
    device: StrictStr = "cpu"
    cpus_per_cell: Annotated[StrictFloat, Field(gt=0, le=256, allow_inf_nan=False)] = 1.0
    keep_caches: StrictBool = True
    keep_round_images: StrictBool = True


class _Figures(FileSchema):
    """The figures' choices."""

    attention_frames: Annotated[list[StrictStr], Field(min_length=1, max_length=8)] | None = None


class _SpecFile(FileSchema):
    """A study spec."""

    description: StrictStr = ""
    out: _Path = Field(description="the study's folder: study.csv, the figures, study.json")
    cells: _Path | None = None
    expert: _Expert = Field(description="the shared expert collection {data: ..., weathers: ..., hours: ...}")
    weather_sets: dict[_Name, _Weathers] = {}
    recipes: Annotated[dict[_Name, _Recipe], Field(min_length=1)] = Field(description="named recipes {NAME: {...}}")
    grid: _Grid = Field(description="{method: [...], hours: [...], seed: [...], recipe: [...]}, or a list of such "
                                    "grids (the union of their cells)")
    evaluate: _Evaluate = Field(description="{seeds: train, suites: [{name: ..., suite: ...}]}")
    resources: _Resources = _Resources()
    figures: _Figures = _Figures()


class _SpecFileGrids(_SpecFile):
    """A study spec whose grid is a list of grids (their cells' union, in their order)."""

    grid: Annotated[list[_Grid], Field(min_length=1)] = Field(description="a list of {method: [...], hours: [...], "
                                                                          "seed: [...], recipe: [...]}")


# ------------------------------------------------------------------ what a spec resolves to


@dataclass(frozen=True)
class Expert:
    data: Path
    town: str
    density: str
    weathers: tuple[str, ...]
    hours: float
    seed: int
    noise_injection: float
    image_size: int
    max_episode_s: float
    subset_seed: int

    def collect_settings(self) -> dict:
        """What makes the collection (``sumodrive collect``'s options; the marker of study.json)."""
        return {"data": str(self.data), "town": self.town, "density": self.density, "weathers": list(self.weathers),
                "hours": self.hours, "seed": self.seed, "noise_injection": self.noise_injection,
                "image_size": self.image_size, "max_episode_s": self.max_episode_s}  # fmt: skip


@dataclass(frozen=True)
class Round:
    hours: float
    beta: float
    epochs: int
    warm_start: bool


@dataclass(frozen=True)
class Recipe:
    name: str
    preset: object  # model.presets.TrainPreset
    epochs: int
    pretrain: dict | None  # PretrainConfig's options
    rounds: tuple[Round, ...]
    warm_start: bool
    checkpoint: str  # best | last
    segment_s: float

    def training_epochs(self, k: int) -> int:
        """The epochs of training ``k``: the recipe's for ``train-0``, round ``k``'s after it."""
        return self.epochs if k == 0 else self.rounds[k - 1].epochs

    def settings(self) -> dict:
        from sumodrive.model.presets import preset_record

        return {"name": self.name, "preset": preset_record(self.preset), "epochs": self.epochs,
                "pretrain": self.pretrain, "rounds": [dataclasses.asdict(r) for r in self.rounds],
                "warm_start": self.warm_start, "checkpoint": self.checkpoint, "segment_s": self.segment_s}  # fmt: skip


@dataclass(frozen=True)
class Evaluation:
    name: str
    suite: str  # as the spec gives it: a name or a file
    suite_name: str
    weathers: tuple[str, ...] | None
    routes: tuple[int, ...] | None


@dataclass(frozen=True)
class Cell:
    id: str
    method: str
    att_weight: float | None  # None: cilpp (no attention loss)
    hours: float
    weathers_name: str
    weathers: tuple[str, ...]
    seed: int
    recipe: Recipe

    def settings(self, expert: Expert) -> dict:
        """The resolved values that make the cell's results (its identity, ``cell.json``)."""
        return {
            "settings_version": SETTINGS_VERSION,
            "method": self.method,
            "att_weight": self.att_weight,
            "hours": self.hours,
            "weathers": list(self.weathers),
            "seed": self.seed,
            "recipe": self.recipe.settings(),
            "expert": {"town": expert.town, "density": expert.density, "image_size": expert.image_size,
                       "max_episode_s": expert.max_episode_s, "subset_seed": expert.subset_seed},  # fmt: skip
        }


@dataclass(frozen=True)
class Study:
    path: Path
    sha256: str
    description: str
    out: Path
    cells_dir: Path
    expert: Expert
    cells: tuple[Cell, ...]
    evaluations: tuple[Evaluation, ...]
    eval_seeds: tuple[int, ...] | None  # None: each cell's training seed
    scoring: str
    resources: dict
    attention_frames: tuple[str, ...] | None
    methods: tuple[str, ...]  # the grid's order, for tables and figures

    def seeds_of(self, cell: Cell) -> tuple[int, ...]:
        """The evaluation seeds of ``cell``."""
        return (cell.seed,) if self.eval_seeds is None else self.eval_seeds


def canonical(obj) -> str:
    """The JSON text a settings object is hashed and compared as."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"))


def settings_sha256(obj) -> str:
    return hashlib.sha256(canonical(obj).encode()).hexdigest()


def first_difference(stored, now, place: str = "") -> tuple[str, object, object] | None:
    """The first place (``recipe.epochs``) where two JSON objects differ, with both values."""
    if isinstance(stored, dict) and isinstance(now, dict):
        for k in sorted(set(stored) | set(now)):
            if k not in stored or k not in now:
                return (f"{place}.{k}".lstrip("."), stored.get(k, "(none)"), now.get(k, "(none)"))
            d = first_difference(stored[k], now[k], f"{place}.{k}")
            if d is not None:
                return d
        return None
    return None if canonical(stored) == canonical(now) else (place.lstrip(".") or "(all)", stored, now)


# ------------------------------------------------------------------ loading


def load_spec(path: str | Path) -> Study:
    """Read, check and resolve a study spec; every problem is one ``SumodriveError`` line."""
    path = Path(path)
    if path.is_dir():
        raise SumodriveError(f"{path} is a folder, not a study spec; give the spec's .yaml file")
    if path.suffix.lower() not in (".yaml", ".yml"):
        raise SumodriveError(f"{path}: a study spec is a YAML file (.yaml or .yml); give the spec's file")
    raw_bytes = _read_bytes(path)
    raw = read_yaml_file(path)
    if not isinstance(raw, dict):
        raise SumodriveError(f"{path}: expected a mapping with fields {', '.join(_SpecFile.model_fields)}")
    f = validate_file(_SpecFileGrids if isinstance(raw.get("grid"), list) else _SpecFile, raw, str(path))
    where = str(path)

    def bad(field: str, text: str) -> SumodriveError:
        return SumodriveError(f"{where}: field {field!r}: {text}")

    e = f.expert
    expert = Expert(Path(e.data), e.town, e.density, tuple(e.weathers), float(e.hours), e.seed,
                    float(e.noise_injection), e.image_size, float(e.max_episode_s), e.subset_seed)  # fmt: skip
    _training_only(expert.weathers, "expert.weathers", bad)
    sets = {name: tuple(ws) for name, ws in f.weather_sets.items()}
    grids = f.grid if isinstance(f.grid, list) else [f.grid]
    recipes: dict = {}
    cells: dict[str, Cell] = {}
    for gi, g in enumerate(grids):
        gname = f"grid[{gi}]" if isinstance(f.grid, list) else "grid"
        if g.weathers is None:
            grid_weathers = [("expert", expert.weathers)]
        else:
            unknown = [n for n in g.weathers if n not in sets]
            if unknown:
                have = ", ".join(sets) or "none"
                raise bad(f"{gname}.weathers", f"names weather set {unknown[0]!r}, which weather_sets lacks (the "
                                               f"spec's sets: {have}); add it to weather_sets or drop it")  # fmt: skip
            grid_weathers = [(n, sets[n]) for n in g.weathers]
        for name, ws in grid_weathers:
            place = f"weather_sets.{name}" if name != "expert" else "expert.weathers"
            _training_only(ws, place, bad)
            outside = [w for w in ws if w not in expert.weathers]
            if outside:
                raise bad(place, f"{', '.join(outside)} is not among expert.weathers ({', '.join(expert.weathers)}): "
                                 "a cell's hours come from the expert collection; add it there or drop it")  # fmt: skip
        for name in g.recipe:
            if name not in f.recipes:
                raise bad(f"{gname}.recipe", f"names recipe {name!r}, which recipes lacks (the spec's recipes: "
                                             f"{', '.join(f.recipes)}); add it or drop it")  # fmt: skip
            recipes[name] = _resolve_recipe(name, f.recipes[name], f"{where}: field 'recipes.{name}'")
        per_weather_have = _frames(expert.hours / len(expert.weathers))
        for h in g.hours:
            for name, ws in grid_weathers:
                if _frames(h / len(ws)) > per_weather_have:
                    have_h = expert.hours / len(expert.weathers)
                    raise bad(f"{gname}.hours", f"{h:g} h over {len(ws)} weather(s) ({name}) takes {h / len(ws):g} "
                                                f"h of each, but the expert collection holds {have_h:g} h per "
                                                "weather; raise expert.hours or ask for fewer hours")  # fmt: skip

        for seed in g.seed:
            for h in g.hours:
                for method in g.method:
                    for lam in g.att_weight or [None]:
                        for wname, ws in grid_weathers:
                            for rname in g.recipe:
                                recipe = recipes[rname]
                                if method == "att-loss":
                                    lam_v = float(lam if lam is not None else recipe.preset.attention_loss_weight)
                                else:
                                    lam_v = None
                                cid = cell_id(method, lam_v, float(h), wname, rname, seed)
                                cells.setdefault(cid, Cell(cid, method, lam_v, float(h), wname, ws, seed, recipe))
    if len(cells) > MAX_CELLS:
        raise bad("grid", f"makes {len(cells)} cells, more than {MAX_CELLS}; a smaller grid")

    evaluations = tuple(_resolve_evaluation(s, where, i) for i, s in enumerate(f.evaluate.suites))
    names = [ev.name for ev in evaluations]
    if len(set(names)) != len(names):
        twice = next(n for i, n in enumerate(names) if n in names[:i])
        raise bad("evaluate.suites", f"names {twice!r} twice; give each evaluation its own name")
    frames = None
    if f.figures.attention_frames is not None:
        from sumodrive.model.maskfig import parse_frame

        for fr in f.figures.attention_frames:
            try:
                parse_frame(fr)
            except SumodriveError:
                raise bad("figures.attention_frames", f"{fr!r} is not EPISODE:FRAME of the expert collection, e.g. "
                                                      "town01_ClearNoon_busy_s0_e0:40") from None  # fmt: skip
        frames = tuple(f.figures.attention_frames)
    from sumodrive.model.device import check_device_spec

    try:
        device = check_device_spec(f.resources.device)
    except SumodriveError as exc:
        raise bad("resources.device", str(exc).replace("--device ", "", 1)) from None
    out = Path(f.out)
    cells_dir = Path(f.cells) if f.cells is not None else out / "cells"
    if _same(cells_dir, out):
        raise bad("cells", f"{f.cells} is the study's out folder; give the cells a folder of their own (default: "
                           "<out>/cells)")  # fmt: skip
    for field, p in (("expert.data", expert.data),):
        if _same(p, out) or _same(p, cells_dir) or _inside(p, cells_dir):
            raise bad(field, f"{p} is the study's own folder; give the expert collection a dataset folder of its own")
    resources = {**f.resources.model_dump(), "device": device}
    return Study(path=path, sha256=hashlib.sha256(raw_bytes).hexdigest(), description=f.description, out=out,
                 cells_dir=cells_dir, expert=expert, cells=tuple(cells.values()), evaluations=evaluations,
                 eval_seeds=None if f.evaluate.seeds == "train" else tuple(f.evaluate.seeds),
                 scoring=f.evaluate.scoring, resources=resources, attention_frames=frames,
                 methods=tuple(dict.fromkeys(m for g in grids for m in g.method)))  # fmt: skip


def cell_id(method: str, att_weight: float | None, hours: float, weathers: str, recipe: str, seed: int) -> str:
    lam = f"-lam{att_weight:g}" if att_weight is not None else ""
    return f"{method}{lam}_{hours:g}h_{weathers}_{recipe}_s{seed}"


def _frames(hours: float) -> int:
    return int(round(hours * 3600.0 * FPS))


def _read_bytes(path: Path) -> bytes:
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise SumodriveError(f"{path}: file not found; give the study spec's path") from None
    except OSError as exc:
        raise SumodriveError(f"{path} cannot be read ({exc.strerror}); check the path and its permissions") from None


def _same(a: Path, b: Path) -> bool:
    return Path(a).resolve() == Path(b).resolve()


def _inside(a: Path, b: Path) -> bool:
    return Path(b).resolve() in Path(a).resolve().parents


def _training_only(weathers, place: str, bad) -> None:
    wrong = [w for w in weathers if w not in TRAINING_WEATHERS]
    if wrong:
        w = wrong[0]
        kind = "a test weather" if w in TEST_WEATHERS else "a validation weather" if w in VALIDATION_WEATHERS else \
            "not a training weather"  # fmt: skip
        raise bad(place, f"{w} is {kind}: a study trains on the training weathers only "
                         f"({', '.join(TRAINING_WEATHERS)}) and evaluates on the others; drop it")  # fmt: skip


def _resolve_recipe(name: str, r: _Recipe, where: str) -> Recipe:
    from sumodrive.model.cilpp import CILppConfig
    from sumodrive.model.presets import get_preset

    preset = get_preset(r.preset)
    model = {k: v for k, v in r.model.model_dump().items() if v is not None}
    if r.image_size is not None:
        model["image_size"] = (r.image_size, r.image_size)
    if "mlp_dims" in model:
        model["mlp_dims"] = tuple(model["mlp_dims"])
    train = {k: v for k, v in r.train.model_dump().items() if v is not None}
    if "lr_milestones" in train:
        train["lr_milestones"] = tuple(train["lr_milestones"])
    for k, v in (("augment", r.augment), ("aux_weight", r.aux_weight)):
        if v is not None:
            train[k] = v
    try:
        config = CILppConfig.from_dict({**preset.model.to_dict(), **model})
        preset = dataclasses.replace(preset, model=config, **train)
    except ValueError as exc:
        raise SumodriveError(f"{where}: {exc}; fix that value") from None
    epochs = r.epochs if r.epochs is not None else preset.epochs
    pretrain = r.pretrain.model_dump() if r.pretrain is not None else None
    rounds = tuple(Round(float(x.hours), float(x.beta), x.epochs if x.epochs is not None else epochs,
                         r.warm_start if x.warm_start is None else x.warm_start) for x in r.rounds)  # fmt: skip
    return Recipe(name, preset, epochs, pretrain, rounds, r.warm_start, r.checkpoint, float(r.segment_s))


def _resolve_evaluation(s: _Suite, where: str, i: int) -> Evaluation:
    from sumodrive.harness.core.config import load_suite

    try:
        suite = load_suite(s.suite)
    except SumodriveError as exc:
        raise SumodriveError(f"{where}: field 'evaluate.suites[{i}].suite': {exc}") from None
    if s.routes is not None:
        bad = [r for r in s.routes if r >= len(suite.routes)]
        if bad:
            raise SumodriveError(f"{where}: field 'evaluate.suites[{i}].routes': suite {suite.name} has routes "
                                 f"0-{len(suite.routes) - 1}; got {bad[0]}")  # fmt: skip
    return Evaluation(s.name, s.suite, suite.name, tuple(s.weathers) if s.weathers is not None else None,
                      tuple(sorted(s.routes)) if s.routes is not None else None)  # fmt: skip
