"""Expert demonstrations for training: ``sumodrive collect``.

The privileged expert (``harness.agents.expert.ExpertAgent``) drives episodes in one town, density and a
list of weathers; every 0.1 s step (10 FPS) the collector renders the three cameras (RGB,
segmentation, depth) at the training resolution and writes them with one measurement row. The
loop mirrors ``harness.eval.episode.run_episode`` (observe, act, step, check, record) with two
differences: the expert's clean control is the recorded label while the collector may *execute*
a perturbed one (noise injection, flagged per frame), and an episode ends at the goal, after a
time cap, when stalled (less than 5 m of route progress in 60 s), off the route, or at a
SUMO-reported ego collision.

Episodes. Episode ``i`` of the conditions (town, weather, density, seed) drives one route from a
random start to a random goal on drivable lanes (300 m .. 1.5 km), drawn from a generator seeded by
(seed, stream) where ``stream`` mixes the episode index with the conditions (:func:`episode_stream`);
its traffic is seeded by the same pair. Each weather gets ``hours / len(weathers)`` hours, exact to
the frame: the target is split into rounds of episodes whose frame caps fill the shortfall left by
the previous rounds (episodes that reach their goal early leave one), so the set of episodes and
their caps depends only on the command line, never on ``--workers`` or on interruptions.

On-policy collection (DAgger with the expert as labeller): with ``--driver CKPT`` the policy drives
instead, and each 2 s segment (``--segment-s``) is driven by the expert with probability ``--beta``
(one draw per segment, from a stream of its own, ``[seed, stream, 3]``); the expert labels every
frame with its clean control, and the ``driver`` column says who chose the executed one. When the
policy collides or leaves the route the episode ends there, as an expert episode would: the frames
up to the failure, labelled, are the ones DAgger wants, and driving on after a collision or off the
route has no expert label worth learning. Further episodes fill the frame budget. ``--round k``
names (``..._s<seed>_r<k>_e<i>``) and seeds the episodes of on-policy round ``k``, so rounds
append to one dataset (round 0 is the expert's own data); ``--beta 1`` records the frames of
plain expert collection.

On-disk format: ``harness.core.dataformat`` (shared with the training loader, ``model.dataset``).

Atomicity and resume: an episode is written into ``episodes/.tmp-<name>/`` and renamed into place
once complete; re-running the same command skips complete episodes and redoes an incomplete one;
other conditions (town, weather, density, seed) append. The manifest is rebuilt from the episode
folders after each episode. Appending data from another renderer appearance version or another
image size is refused.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import logging
import math
import os
import shutil
import threading
import zlib
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from sumodrive.harness.core.atomic import atomic_write_text
from sumodrive.harness.core.config import STEP_S, TRAINING_WEATHERS
from sumodrive.harness.core.dataformat import (
    CAMERAS,
    DEPTH_ENCODING,
    DRIVER_EXPERT,
    DRIVER_POLICY,
    EPISODE_META,
    EPISODES_DIR,
    FORMAT_NAME,
    FORMAT_VERSION,
    FPS,
    FRAME_COLUMNS,
    FRAMES_TABLE,
    MANIFEST,
    MODALITIES,
    episode_name,
    read_episode_meta,
    write_frame_images,
)
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import DATASET, prepare_out
from sumodrive.harness.core.lock import folder_lock
from sumodrive.harness.core.threads import single_thread
from sumodrive.harness.core.types import Control, EpisodeInfo, default_rig
from sumodrive.harness.core.versions import git_commit_label, sumodrive_version
from sumodrive.harness.core.workers import end_pool, worker_guard
from sumodrive.harness.eval.criteria import RouteProgress
from sumodrive.harness.eval.criteria.events import StepState
from sumodrive.harness.eval.criteria.route import RouteDeviationRule
from sumodrive.harness.eval.loop import Episode, LoopStep, Rig, render_seed, run_loop
from sumodrive.harness.eval.profiles import LEADERBOARD_GOAL_RADIUS_M
from sumodrive.harness.maps.mapinfo import draw_route_between, load_map

log = logging.getLogger(__name__)

MAX_EPISODE_S = 240.0  # [s] an episode is capped at this duration
ROUTE_MIN_M, ROUTE_MAX_M = 300.0, 1500.0  # [m] route length range
STALL_WINDOW_S = 60.0  # [s] an episode ends when the ego advanced less than STALL_MIN_PROGRESS_M along
STALL_MIN_PROGRESS_M = 5.0  # [m] its route in the last STALL_WINDOW_S (waiting too long, or stuck)
DEFAULT_IMAGE_SIZE_PX = 96  # the cpu preset's image size (model.presets.CPU)
SEGMENT_S = 2.0  # [s] on-policy collection hands the wheel over in segments of this length


# ------------------------------------------------------------------ configuration


@dataclass(frozen=True)
class CollectConfig:
    """One ``sumodrive collect`` invocation.

    hours: total simulated hours, split evenly over ``weathers``.
    noise_injection: probability per second of starting a perturbation (0 = none).
    image_size_px: width = height of every camera image [px].
    max_episode_s: duration cap of one episode [s].
    driver: a policy checkpoint that drives (on-policy collection, labelled by the expert); None:
        the expert drives.
    beta: with a driver, the probability that the expert drives a segment instead (DAgger's mixture).
    round: the on-policy round (0: the expert's own data); names and seeds its episodes.
    segment_s: length of a mixture segment [s].
    """

    town: str
    density: str
    weathers: tuple[str, ...]
    hours: float
    out: Path
    seed: int = 0
    noise_injection: float = 0.0
    workers: int = 1
    image_size_px: int = DEFAULT_IMAGE_SIZE_PX
    max_episode_s: float = MAX_EPISODE_S
    progress: bool = True
    driver: str | None = None
    beta: float = 0.0
    round: int = 0
    segment_s: float = SEGMENT_S
    allow_test_weather: bool = False  # collect in a validation or test weather (the manifest records it)

    def target_frames(self) -> int:
        """Frames per weather."""
        return int(round(self.hours / len(self.weathers) * 3600.0 * FPS))


@dataclass(frozen=True)
class EpisodePlan:
    """What one episode must record: its conditions, its index and its frame cap."""

    town: str
    weather: str
    density: str
    seed: int
    index: int
    max_frames: int
    target_frames: int  # the per-weather frame target this plan belongs to
    noise_injection: float
    image_size_px: int
    round: int = 0
    driver: str | None = None
    beta: float = 0.0
    segment_s: float = SEGMENT_S

    @property
    def name(self) -> str:
        return episode_name(self.town, self.weather, self.density, self.seed, self.index, self.round)

    @property
    def stream(self) -> int:
        return episode_stream(self.town, self.weather, self.density, self.index, self.round)


def episode_stream(town: str, weather: str, density: str, index: int, round_: int = 0) -> int:
    """Second seed component of an episode (after the collection seed): mixes the episode index
    with the conditions, so that each weather and density drives its own routes and traffic, and
    each on-policy round (``round_`` > 0) its own."""
    key = zlib.crc32(f"{town}/{weather}/{density}".encode())
    entropy = [int(index), key] + ([int(round_)] if round_ else [])
    state = np.random.SeedSequence(entropy).generate_state(1, np.uint32)
    return int(state[0] & 0x7FFFFFFF)


def validate_config(config: CollectConfig) -> None:
    """Raise ``SumodriveError`` naming the bad option and its fix."""
    from sumodrive.harness.core.config import DENSITY_NAMES, get_weather
    from sumodrive.harness.maps.towns import TOWN_NAMES

    if config.town not in TOWN_NAMES:
        raise SumodriveError(f"unknown town {config.town!r}; valid towns: {', '.join(TOWN_NAMES)}")
    if config.density not in DENSITY_NAMES:
        raise SumodriveError(f"unknown density {config.density!r}; valid densities: {', '.join(DENSITY_NAMES)}")
    if not config.weathers:
        raise SumodriveError("--weathers is empty; give comma-separated weather names, e.g. ClearNoon,WetNoon")
    if len(set(config.weathers)) != len(config.weathers):
        raise SumodriveError(f"--weathers repeats a name: {','.join(config.weathers)}")
    for w in config.weathers:
        get_weather(w)  # raises with the list of valid names
    from sumodrive.harness.core.config import check_learning_weathers

    check_learning_weathers(config.weathers, "collect", config.allow_test_weather)
    if not (config.hours > 0 and math.isfinite(config.hours)):
        raise SumodriveError(f"--hours must be a positive number, got {config.hours}")
    if config.target_frames() < 1:
        raise SumodriveError(f"--hours {config.hours} is less than one frame per weather; ask for more")
    if not 0.0 <= config.noise_injection <= 1.0:
        raise SumodriveError(f"--noise-injection is a probability per second in [0, 1], got {config.noise_injection}")
    if config.workers < 1:
        raise SumodriveError(f"--workers must be >= 1, got {config.workers}")
    if not 16 <= config.image_size_px <= 1024:
        raise SumodriveError(f"--image-size must be in 16..1024 px, got {config.image_size_px}")
    if config.seed < 0:
        raise SumodriveError(f"--seed must be >= 0, got {config.seed}")
    if config.max_episode_s < STEP_S:
        raise SumodriveError(f"--max-episode-s must be at least {STEP_S} s, got {config.max_episode_s}")
    if config.round < 0:
        raise SumodriveError(f"--round must be >= 0, got {config.round}")
    if config.driver is None:
        if config.beta != 0.0:
            raise SumodriveError("--beta needs --driver (the policy that drives the other segments)")
        return
    if not Path(config.driver).is_file():
        raise SumodriveError(f"--driver {config.driver}: no such checkpoint file; give a policy checkpoint (.pt)")
    if not 0.0 <= config.beta <= 1.0:
        raise SumodriveError(f"--beta is a probability in [0, 1], got {config.beta}")
    if config.noise_injection > 0.0:
        raise SumodriveError("--noise-injection perturbs the expert's driving; drop it when a --driver drives")
    if config.segment_s < STEP_S:
        raise SumodriveError(f"--segment-s must be at least {STEP_S} s, got {config.segment_s}")


# ------------------------------------------------------------------ planning


def frame_caps(total: int, cap: int) -> tuple[int, Iterator[int]]:
    """``total`` frames split into the fewest episodes of at most ``cap`` frames, evenly: (how many,
    their caps one by one). Lazy: a huge ``total`` allocates nothing up front."""
    if total <= 0:
        return 0, iter(())
    n = -(-total // cap)
    base, extra = divmod(total, n)
    return n, (base + 1 if i < extra else base for i in range(n))


def split_frames(total: int, cap: int) -> list[int]:
    """``frame_caps`` as a list."""
    return list(frame_caps(total, cap)[1])


class ConditionPlanner:
    """The episodes of one (town, weather, density, seed): rounds of plans whose frame caps fill
    what the previous rounds left short of the target. Deterministic given episode results. Plans
    are made one at a time as they are asked for (``next_round`` is lazy), so that no request
    for a huge amount of data plans every episode first."""

    def __init__(self, config: CollectConfig, weather: str):
        self.config = config
        self.weather = weather
        self.target = config.target_frames()
        self.cap = max(1, int(round(config.max_episode_s * FPS)))
        self.total_frames = 0
        self.pending = 0  # plans of the current round not done yet
        self.next_index = 0

    def next_round(self) -> Iterator[EpisodePlan]:
        """The next round's plans, lazily (none once the target is reached). Call when a round is done."""
        c = self.config
        n, caps = frame_caps(self.target - self.total_frames, self.cap)
        first, self.next_index, self.pending = self.next_index, self.next_index + n, n
        return (EpisodePlan(c.town, self.weather, c.density, c.seed, first + i, frames, self.target,
                            c.noise_injection, c.image_size_px, c.round, c.driver, c.beta, c.segment_s)
                for i, frames in enumerate(caps))  # fmt: skip

    def done(self, plan: EpisodePlan, frames: int) -> None:
        self.total_frames += frames
        self.pending -= 1


# ------------------------------------------------------------------ routes and noise


@dataclass(frozen=True)
class RouteChoice:
    start_lane: str
    start_pos_m: float
    goal_lane: str
    goal_pos_m: float


def draw_route(town: str, rng: np.random.Generator, min_m: float = ROUTE_MIN_M, max_m: float = ROUTE_MAX_M):
    """A random route between two drivable-lane positions, ``min_m`` .. ``max_m`` long.

    Returns (RouteChoice, Route)."""
    lanes = [ln for ln in load_map(town).drivable_lanes() if ln.length_m >= 30.0]
    if not lanes:
        raise SumodriveError(f"{town} has no drivable lane of 30 m or more to start a route on")
    for _ in range(2000):
        a, b = lanes[int(rng.integers(len(lanes)))], lanes[int(rng.integers(len(lanes)))]
        pa, pb, route = draw_route_between(town, rng, a, b)
        if route is not None and min_m <= route.length_m <= max_m:
            return RouteChoice(a.id, pa, b.id, pb), route
    raise SumodriveError(f"found no route of {min_m:.0f}..{max_m:.0f} m in {town} after 2000 draws")


@dataclass(frozen=True)
class Perturbation:
    """A triangular pulse added to the expert's control: it starts at ``start_step``, lasts
    ``n_steps`` and peaks halfway at ``steer`` (steering units) and ``accel`` (acceleration units,
    throttle - brake)."""

    start_step: int
    n_steps: int
    steer: float
    accel: float

    def shape(self, step: int) -> float:
        """Pulse height in [0, 1] at ``step`` (0 outside the pulse)."""
        k = step - self.start_step
        if k < 0 or k >= self.n_steps:
            return 0.0
        half = self.n_steps / 2.0
        return float(1.0 - abs(k + 0.5 - half) / half)


class NoiseInjector:
    """Starts a perturbation with probability ``p_per_s`` per second while none is running:
    a triangular steering pulse of 0.5-2 s, random sign and amplitude 0.2-0.6, and on half of
    them an acceleration pulse of +-0.3-0.8. Seeded; the same seed gives the same pulses."""

    def __init__(self, p_per_s: float, rng: np.random.Generator):
        self.p_step = 1.0 - (1.0 - p_per_s) ** STEP_S if p_per_s < 1.0 else 1.0
        self.rng = rng
        self.current: Perturbation | None = None

    def apply(self, step: int, clean, label=None) -> tuple[object, bool]:
        """(executed Control, perturbed?) for the expert's ``clean`` Control at ``step`` (the
        expert drives, so ``label`` is ``clean``)."""
        if self.current is not None and step >= self.current.start_step + self.current.n_steps:
            self.current = None
        if self.current is None and self.p_step > 0.0 and self.rng.random() < self.p_step:
            n = int(self.rng.integers(5, 21))  # 0.5 .. 2 s
            steer = float(self.rng.choice((-1.0, 1.0)) * self.rng.uniform(0.2, 0.6))
            accel = float(self.rng.choice((-1.0, 1.0)) * self.rng.uniform(0.3, 0.8)) if self.rng.random() < 0.5 else 0.0
            self.current = Perturbation(step, n, steer, accel)
        if self.current is None:
            return clean, False
        h = self.current.shape(step)
        acc = (clean.throttle if clean.throttle > 0 else -clean.brake) + h * self.current.accel
        executed = Control(clean.steer + h * self.current.steer, max(acc, 0.0), max(-acc, 0.0)).clipped()
        return executed, True


class Handover:
    """DAgger's mixture for on-policy collection: the policy drives, and each segment of
    ``segment_steps`` steps is instead driven by the expert with probability ``beta`` (one draw per
    segment from ``rng``, a stream of its own). ``apply`` returns the executed control: the
    expert's label in an expert segment, the policy's control otherwise; ``expert_drove(step)``
    says which it was."""

    def __init__(self, beta: float, segment_steps: int, rng: np.random.Generator):
        self.beta, self.segment_steps, self.rng = float(beta), int(segment_steps), rng
        self._segments: list[bool] = []  # per segment: the expert drives

    def expert_drove(self, step: int) -> bool:
        seg = step // self.segment_steps
        while len(self._segments) <= seg:
            self._segments.append(bool(self.rng.random() < self.beta))
        return self._segments[seg]

    def apply(self, step: int, control, label) -> tuple[object, bool]:
        return (label if self.expert_drove(step) else control), False


_POLICIES: dict[str, object] = {}


def _policy(path: str):
    """The checkpoint's policy agent, loaded once per process (a collection worker drives many episodes)."""
    if path not in _POLICIES:
        from sumodrive.harness.runs.agents import resolve_agent

        _POLICIES[path] = resolve_agent(path, device="cpu")
    return _POLICIES[path]


def _file_sha256(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _fmt(x: float) -> str:
    return repr(float(x))


# ------------------------------------------------------------------ one episode


class CollectionChecks:
    """The collector's end rules, checked after every step of the loop: the goal (Leaderboard
    radius), a route deviation, a stall (less than ``STALL_MIN_PROGRESS_M`` of route progress over
    ``STALL_WINDOW_S``) or a SUMO-reported ego collision. ``end_reason`` names the first that
    fired (``max_frames`` when the episode ran to its frame cap)."""

    def __init__(self, route_xy: np.ndarray):
        self.progress = RouteProgress(route_xy, goal_radius_m=LEADERBOARD_GOAL_RADIUS_M)
        self.deviation = RouteDeviationRule(route_xy)
        self.window = int(round(STALL_WINDOW_S * FPS))
        self.completed_m: list[float] = []  # route progress after each step
        self.end_reason = "max_frames"
        self.finished = False

    def update(self, time_s: float, ego, snapshot, sumo_contacts) -> None:
        xy = np.array([ego.x_m, ego.y_m])
        self.progress.update(xy)
        step = StepState(time_s, ego, xy, snapshot, tuple(sumo_contacts), self.progress)
        if self.progress.done:
            self.end_reason = "goal"
        elif self.deviation.update(step):
            self.end_reason = "route_deviation"
        elif stalled(self.completed_m, self.progress.completed_m, self.window):
            self.end_reason = "stalled"
        elif sumo_contacts:
            self.end_reason = "collision"
        else:
            return
        self.finished = True


def stalled(history: list[float], completed_m: float, window: int) -> bool:
    """Append this step's route progress; True when it grew less than ``STALL_MIN_PROGRESS_M``
    over the last ``window`` steps."""
    history.append(completed_m)
    return len(history) > window and history[-1] - history[-1 - window] < STALL_MIN_PROGRESS_M


class FrameWriter:
    """The loop's recorder for a dataset: each step's images and its ``frames.csv`` row."""

    def __init__(self, plan: EpisodePlan, folder: Path, on_frame: Callable[[int], None] | None,
                 handover: Handover | None = None):  # fmt: skip
        self.plan, self.folder, self.on_frame, self.handover = plan, folder, on_frame, handover
        self.rows: list[list[str]] = []

    def add(self, step: LoopStep) -> None:
        plan, ego, label, executed = self.plan, step.before, step.label, step.executed
        write_frame_images(self.folder, step.index, step.frames)
        acc = label.throttle if label.throttle > 0 else -label.brake
        self.rows.append([plan.town, plan.weather, plan.density, str(plan.index), str(step.index), _fmt(step.time_s),
                          _fmt(ego.speed_mps), str(step.command), _fmt(label.steer), _fmt(label.throttle),
                          _fmt(label.brake), _fmt(acc), _fmt(ego.x_m), _fmt(ego.y_m), _fmt(ego.heading_rad),
                          str(int(step.perturbed)), _fmt(executed.steer), _fmt(executed.throttle),
                          _fmt(executed.brake), self._driver(step.index)])  # fmt: skip
        if self.on_frame is not None:
            self.on_frame(1)

    def _driver(self, index: int) -> str:
        if self.handover is None or self.handover.expert_drove(index):
            return DRIVER_EXPERT
        return DRIVER_POLICY

    def write_table(self) -> None:
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(FRAME_COLUMNS)
        writer.writerows(self.rows)
        (self.folder / FRAMES_TABLE).write_text(buf.getvalue(), encoding="utf-8")


def record_episode(plan: EpisodePlan, data_dir: Path, on_frame: Callable[[int], None] | None = None,
                   versions: dict | None = None) -> dict:  # fmt: skip
    """Drive and record one episode into ``data_dir/episodes/<name>/`` (atomically).

    ``on_frame(n)`` is called as frames are written. Returns the episode's metadata."""
    episodes = Path(data_dir) / EPISODES_DIR
    final = episodes / plan.name
    tmp = episodes / f".tmp-{plan.name}"
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    try:
        return _record_into(plan, tmp, final, on_frame, versions)
    except BaseException:  # a full disk, a crash, Ctrl-C: no half episode stays behind
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _record_into(plan: EpisodePlan, tmp: Path, final: Path, on_frame, versions) -> dict:
    from sumodrive.harness.agents.expert import ExpertAgent
    from sumodrive.model.masks import max_depth_for_town
    from sumodrive.render.version import APPEARANCE_VERSION

    mapinfo = load_map(plan.town)
    choice, route = draw_route(plan.town, np.random.default_rng([plan.seed, plan.stream, 1]))
    noise = NoiseInjector(plan.noise_injection, np.random.default_rng([plan.seed, plan.stream, 2]))
    noise_seed = render_seed(plan.seed, plan.stream, plan.weather)
    n_commands = 6 if mapinfo.multi_lane else 4
    info = EpisodeInfo("collect", plan.town, plan.index, plan.weather, plan.seed, n_commands, STEP_S, route.xy)
    episode = Episode(plan.town, plan.density, plan.seed, plan.stream, route, choice.start_lane, choice.start_pos_m,
                      plan.weather, noise_seed, info)  # fmt: skip
    rig = Rig(default_rig(plan.image_size_px, plan.image_size_px), frozenset(MODALITIES))
    checks = CollectionChecks(route.xy)
    if plan.driver is None:  # the expert drives and labels, the noise injection between them
        writer = FrameWriter(plan, tmp, on_frame)
        run_loop(episode, ExpertAgent(), checks, injection=noise, rig=rig, on_step=writer.add,
                 max_steps=plan.max_frames)  # fmt: skip
    else:  # the policy drives, the expert labels every frame and drives the segments the mixture gives it
        handover = Handover(plan.beta, max(1, int(round(plan.segment_s * FPS))),
                            np.random.default_rng([plan.seed, plan.stream, 3]))  # fmt: skip
        writer = FrameWriter(plan, tmp, on_frame, handover)
        run_loop(episode, _policy(plan.driver), checks, labeller=ExpertAgent(), injection=handover, rig=rig,
                 on_step=writer.add, max_steps=plan.max_frames)  # fmt: skip
    writer.write_table()
    rows = writer.rows

    v = versions or {"git_commit": git_commit_label(), "sumodrive_version": sumodrive_version()}
    meta = {
        "name": plan.name,
        "town": plan.town,
        "weather": plan.weather,
        "density": plan.density,
        "seed": plan.seed,
        "index": plan.index,
        "stream": plan.stream,
        "frames": len(rows),
        "max_frames": plan.max_frames,
        "target_frames": plan.target_frames,
        "noise_injection": plan.noise_injection,
        "noise_frames": sum(r[15] == "1" for r in rows),
        "round": plan.round,
        "driver": None
        if plan.driver is None
        else {
            "checkpoint": str(plan.driver),
            "sha256": _file_sha256(plan.driver),
            "beta": plan.beta,
            "segment_s": plan.segment_s,
        },
        "policy_frames": sum(r[19] == DRIVER_POLICY for r in rows),
        "end_reason": checks.end_reason,
        "route": {**asdict(choice), "length_m": round(float(route.length_m), 3)},
        "route_completion_pct": round(float(checks.progress.route_completion_pct), 3),
        "image_size_px": plan.image_size_px,
        "cameras": list(CAMERAS),
        "fps": FPS,
        "n_commands": n_commands,
        "multi_lane": bool(mapinfo.multi_lane),
        "mask_max_depth_m": max_depth_for_town(bool(mapinfo.multi_lane)),
        "render_seed": noise_seed,
        "appearance_version": APPEARANCE_VERSION,
        "depth_encoding": DEPTH_ENCODING,
        **v,
    }
    (tmp / EPISODE_META).write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(tmp, final)
    return meta


# ------------------------------------------------------------------ manifest


def scan_episodes(data_dir: Path) -> list[dict]:
    """Metadata of every complete episode under ``data_dir/episodes``, sorted by name."""
    root = Path(data_dir) / EPISODES_DIR
    if not root.is_dir():
        return []
    out = []
    for p in sorted(root.iterdir()):
        if p.is_dir() and not p.name.startswith("."):
            meta = read_episode_meta(p)
            if meta is not None:
                out.append(meta)
    return out


def build_manifest(data_dir: Path) -> dict:
    """The manifest of ``data_dir`` from its complete episodes."""
    eps = scan_episodes(data_dir)

    def group(key: str) -> dict:
        g: dict[str, dict] = {}
        for e in eps:
            d = g.setdefault(str(e.get(key, 0)), {"episodes": 0, "frames": 0})
            d["episodes"] += 1
            d["frames"] += e["frames"]
        for d in g.values():
            d["hours"] = d["frames"] / FPS / 3600.0
        return dict(sorted(g.items()))

    frames = sum(e["frames"] for e in eps)
    appearance = sorted({e["appearance_version"] for e in eps})
    sizes = sorted({e["image_size_px"] for e in eps})
    return {
        "format": FORMAT_NAME,
        "format_version": FORMAT_VERSION,
        "fps": FPS,
        "frames": frames,
        "hours": frames / FPS / 3600.0,
        "episodes": len(eps),
        "noise_frames": sum(e["noise_frames"] for e in eps),
        "by_town": group("town"),
        "by_weather": group("weather"),
        # weathers outside the four training ones (collected with --allow-test-weather): training
        # refuses such a dataset's episodes unless it is given the flag too
        "non_training_weathers": sorted({e["weather"] for e in eps} - set(TRAINING_WEATHERS)),
        "by_density": group("density"),
        "by_round": group("round"),
        "policy_frames": sum(e.get("policy_frames", 0) for e in eps),
        "seeds": sorted({e["seed"] for e in eps}),
        "appearance_version": appearance[0] if len(appearance) == 1 else appearance,
        "image_size_px": sizes[0] if len(sizes) == 1 else sizes,
        "cameras": list(CAMERAS),
        "code_versions": sorted({f"{e['sumodrive_version']} {e['git_commit']}" for e in eps}),
        "depth_encoding": DEPTH_ENCODING,
        "columns": list(FRAME_COLUMNS),
    }


def write_manifest(data_dir: Path) -> dict:
    manifest = build_manifest(data_dir)
    atomic_write_text(Path(data_dir) / MANIFEST, json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    return manifest


def check_appendable(data_dir: Path, image_size_px: int) -> None:
    """Refuse to add data of another appearance version or image size to ``data_dir``."""
    from sumodrive.render.version import APPEARANCE_VERSION

    eps = scan_episodes(data_dir)
    for e in eps:
        if e["appearance_version"] != APPEARANCE_VERSION:
            raise SumodriveError(
                f"{data_dir} holds data of renderer appearance version {e['appearance_version']} but the renderer "
                f"is at version {APPEARANCE_VERSION}; collect into another --out"
            )
        if e["image_size_px"] != image_size_px:
            raise SumodriveError(
                f"{data_dir} holds {e['image_size_px']} px images; use --image-size {e['image_size_px']} "
                f"or another --out"
            )


# ------------------------------------------------------------------ the collection

_PROGRESS_QUEUE = None


def _worker_init(queue, parent_pid: int) -> None:
    global _PROGRESS_QUEUE
    worker_guard(parent_pid)
    _PROGRESS_QUEUE = queue
    single_thread()  # before numba and torch load: the workers share the cores


def _worker_frame(n: int) -> None:
    if _PROGRESS_QUEUE is not None:
        _PROGRESS_QUEUE.put(n)


def _worker_run(plan: EpisodePlan, data_dir: str, versions: dict) -> dict:
    single_thread()  # again: a policy loaded torch, the renderer numba
    return record_episode(plan, Path(data_dir), on_frame=_worker_frame, versions=versions)


def _existing(plan: EpisodePlan, data_dir: Path) -> dict | None:
    meta = read_episode_meta(Path(data_dir) / EPISODES_DIR / plan.name)
    if meta is None:
        return None
    want = {"max_frames": plan.max_frames, "target_frames": plan.target_frames,
            "noise_injection": plan.noise_injection, "image_size_px": plan.image_size_px}  # fmt: skip
    diff = {k: (meta.get(k), v) for k, v in want.items() if meta.get(k) != v}
    had = meta.get("driver")
    if plan.driver is None and had is not None:
        diff["driver"] = (had["checkpoint"], None)
    elif plan.driver is not None:
        now = {"sha256": _file_sha256(plan.driver), "beta": plan.beta, "segment_s": plan.segment_s}
        if had is None or any(had.get(k) != v for k, v in now.items()):
            diff["driver"] = (None if had is None else f"{had['checkpoint']} beta {had['beta']}",
                              f"{plan.driver} beta {plan.beta}")  # fmt: skip
    if diff:
        what = ", ".join(f"{k} {a} (now {b})" for k, (a, b) in diff.items())
        raise SumodriveError(
            f"episode {plan.name} in {data_dir} was collected with other settings: {what}; re-run with the same "
            f"--hours/--weathers/--noise-injection/--image-size/--driver/--beta, another --round or --seed, "
            f"or another --out"
        )
    return meta


def collect(config: CollectConfig, on_episode: Callable[[dict], None] | None = None) -> dict:
    """Run (or resume) a collection; returns the manifest. ``on_episode(meta)`` is called in the
    main process after each newly recorded episode (tests use it to interrupt a run)."""
    validate_config(config)
    data_dir = prepare_out(config.out, DATASET)
    with folder_lock(data_dir):  # one writer per dataset
        (data_dir / EPISODES_DIR).mkdir(parents=True, exist_ok=True)
        check_appendable(data_dir, config.image_size_px)
        versions = {"git_commit": git_commit_label(), "sumodrive_version": sumodrive_version()}
        planners = [ConditionPlanner(config, w) for w in config.weathers]

        from sumodrive.harness.core.progress import progress_bar

        bar = progress_bar(config.target_frames() * len(planners), "collect", "frame", config.progress, smoothing=0.1)
        try:
            if config.workers == 1:
                _collect_serial(config, planners, data_dir, versions, bar, on_episode)
            else:
                _collect_parallel(config, planners, data_dir, versions, bar, on_episode)
        finally:
            bar.close()
        return write_manifest(data_dir)


def _ready_plans(planners: list[ConditionPlanner], data_dir: Path, bar) -> Iterator[tuple[ConditionPlanner,
                                                                                          EpisodePlan]]:
    """Plans to run now, one at a time; complete episodes on disk are taken as done (resume). A
    planner starts its next round only once every plan of its round is done."""
    progressed = True
    while progressed:
        progressed = False
        for pl in planners:
            if pl.pending:
                continue
            for plan in pl.next_round():
                meta = _existing(plan, data_dir)
                if meta is not None:
                    pl.done(plan, meta["frames"])
                    bar.update(meta["frames"])
                    progressed = True
                else:
                    yield pl, plan


def _collect_serial(config, planners, data_dir, versions, bar, on_episode) -> None:
    ran = True
    while ran:  # until a pass over the planners has nothing left to run
        ran = False
        for pl, plan in _ready_plans(planners, data_dir, bar):
            ran = True
            meta = record_episode(plan, data_dir, on_frame=bar.update, versions=versions)
            pl.done(plan, meta["frames"])
            write_manifest(data_dir)
            if on_episode is not None:
                on_episode(meta)


def _collect_parallel(config, planners, data_dir, versions, bar, on_episode) -> None:
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    stop = threading.Event()

    def drain() -> None:
        import queue as queue_mod

        while not stop.is_set():
            try:
                bar.update(queue.get(timeout=0.2))
            except queue_mod.Empty:
                continue

    thread = threading.Thread(target=drain, daemon=True)
    thread.start()
    try:
        with ProcessPoolExecutor(config.workers, mp_context=ctx, initializer=_worker_init,
                                 initargs=(queue, os.getpid())) as pool:  # fmt: skip
            running: dict = {}
            ready: Iterator = iter(())
            try:
                while True:
                    while len(running) < 2 * config.workers:  # submitted as workers free up, not all at once
                        nxt = next(ready, None)
                        if nxt is None:  # this pass is over: a fresh one (a finished round starts the next)
                            ready = _ready_plans(planners, data_dir, bar)
                            nxt = next(ready, None)
                            if nxt is None:
                                break
                        pl, plan = nxt
                        running[pool.submit(_worker_run, plan, str(data_dir), versions)] = (pl, plan)
                    if not running:
                        return
                    finished, _ = wait(list(running), return_when=FIRST_COMPLETED)
                    for fut in finished:
                        pl, plan = running.pop(fut)
                        try:
                            meta = fut.result()
                        except BrokenProcessPool:
                            raise SumodriveError(
                                f"a collection worker died (killed, out of memory or crashed) during {plan.name}; the "
                                "episodes recorded so far are kept: run the same collect again to resume"
                            ) from None
                        pl.done(plan, meta["frames"])
                        write_manifest(data_dir)
                        if on_episode is not None:
                            on_episode(meta)
            except BaseException:  # a signal or an error: stop now, not after the episodes in flight
                end_pool(pool)
                raise
    finally:
        stop.set()
        thread.join(timeout=2.0)


def frames_table_sha256(folder: Path) -> str:
    """SHA-256 of an episode's ``frames.csv`` (tests and tools compare collections with it)."""
    return hashlib.sha256((Path(folder) / FRAMES_TABLE).read_bytes()).hexdigest()
