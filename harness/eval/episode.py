"""One evaluation episode: a route of a suite, driven by an agent through the closed loop
(``harness.eval.loop``), checked by ``EpisodeChecks`` under a scoring profile, and scored.

The agent drives and nobody labels; the step log records, after every step, the time, the ego's
state, the control, the command and the route completion. Termination rules: ``harness.eval.checks``.
"""

from __future__ import annotations

import hashlib
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from sumodrive.harness.agents.base import Agent, agent_name
from sumodrive.harness.core.config import STEP_S, Suite
from sumodrive.harness.core.types import EpisodeInfo
from sumodrive.harness.eval import criteria as C
from sumodrive.harness.eval.checks import EpisodeChecks
from sumodrive.harness.eval.loop import Episode, LoopEnd, LoopStep, render_seed, run_loop
from sumodrive.harness.eval.profiles import get_profile
from sumodrive.harness.eval.scenarios import ScenarioDirector
from sumodrive.harness.eval.scoring import score_episode
from sumodrive.harness.maps.mapinfo import load_map, plan_route
from sumodrive.harness.sim.world import World

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StepLog:
    """Per-step arrays (T,) of an episode: time [s], ego centre x/y [m], heading [rad], speed
    [m/s], the applied control, the command given, route completion [%], and the Leaderboard
    number of the route scenario running (0: none)."""

    time_s: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    steer: np.ndarray
    throttle: np.ndarray
    brake: np.ndarray
    command: np.ndarray
    route_completion: np.ndarray
    scenario: np.ndarray

    def trajectory(self) -> np.ndarray:
        """(T, 4) float64 [x, y, heading, speed]."""
        return np.stack([self.x_m, self.y_m, self.heading_rad, self.speed_mps], axis=1).astype(np.float64)


@dataclass(frozen=True)
class EpisodeResult:
    suite: str
    route_id: int
    weather: str
    seed: int
    agent: str
    status: str
    success: bool
    route_completion: float  # [%]
    infraction_score: float  # [0, 1]
    driving_score: float  # [0, 100]
    counts: dict[str, int]
    outside_route_lanes_pct: float
    route_length_m: float
    duration_game_s: float
    duration_system_s: float
    steps: int
    trajectory_sha256: str
    events: tuple[C.Event, ...]
    log: StepLog
    scoring: str = "lb1"
    extra: dict = field(default_factory=dict)


def trajectory_sha256(trajectory: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(trajectory, dtype=np.float64).tobytes()).hexdigest()


# ------------------------------------------------------------------ the episode


@dataclass(frozen=True)
class PreparedEpisode:
    """Everything one evaluation episode needs before it runs: where it runs (``episode``), its
    fresh checks under the scoring profile, the route's scenario director (None without scenarios)
    and what names its result row."""

    suite: Suite
    route_id: int
    weather: str
    seed: int
    scoring: str
    episode: Episode
    checks: EpisodeChecks
    scenarios: ScenarioDirector | None


def prepare_episode(
    suite: Suite, route_id: int, weather: str, seed: int, scoring: str = "lb1", stream: int | None = None
) -> PreparedEpisode:
    """Plan route ``route_id`` of ``suite`` and build its checks and scenarios; ``stream`` seeds the
    traffic with the episode seed (default: the route id, as every suite run does)."""
    spec = suite.routes[route_id]
    route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    n_commands = 6 if load_map(suite.town).multi_lane else 4
    info = EpisodeInfo(suite.name, suite.town, route_id, weather, seed, n_commands, STEP_S, route.xy,
                       route.road_option)  # fmt: skip
    traffic = route_id if stream is None else stream
    episode = Episode(suite.town, suite.density, seed, traffic, route, spec.start_lane, spec.start_pos_m, weather,
                      render_seed(seed, route_id, weather), info)  # fmt: skip
    profile = get_profile(scoring)
    checks = EpisodeChecks(suite.town, route, suite.timeout, profile, suite.protocol)
    director = ScenarioDirector(suite.town, route, spec.scenarios, seed, route_id) if spec.scenarios else None
    return PreparedEpisode(suite, route_id, weather, seed, scoring, episode, checks, director)


def run_episode(
    suite: Suite,
    route_id: int,
    weather: str,
    seed: int,
    agent: Agent,
    scoring: str = "lb1",
    record: bool = True,
    renderer=None,
    max_steps: int | None = None,
    setup: Callable[[World], None] | None = None,
    stream: int | None = None,
    on_step: Callable[[LoopStep], None] | None = None,
    agent_timeout_s: float | None = None,
) -> EpisodeResult:
    """Drive route ``route_id`` of ``suite`` once and score it (``scoring``: lb1 | lb2 | lb21).

    ``max_steps`` cuts the run short (status ``Running``); ``setup(world)`` is called once the ego
    is in the world, before the first observation (scripted scenes: parked vehicles, ...); ``stream``
    seeds the traffic with the episode seed (default: the route id, as every suite run does);
    ``on_step`` is handed each step once it is recorded (a progress bar); ``agent_timeout_s``: the
    wall-clock limit of each agent call (``harness.eval.loop.CallLimit``; None: unlimited), whose
    overrun raises ``AgentTimeout``."""
    wall_start = time.perf_counter()
    run = prepare_episode(suite, route_id, weather, seed, scoring, stream)
    recorder = Recorder()

    def after_step(step: LoopStep) -> None:
        recorder.add(step)
        if on_step is not None:
            on_step(step)

    end = run_loop(run.episode, agent, run.checks, renderer=renderer, on_step=after_step, max_steps=max_steps,
                   setup=setup, scenarios=run.scenarios, call_limit_s=agent_timeout_s)  # fmt: skip
    return episode_result(run, agent_name(agent), end, recorder, wall_start, record=record)


def episode_result(
    run: PreparedEpisode, agent: str, end: LoopEnd, recorder: Recorder, wall_start: float, record: bool = True
) -> EpisodeResult:
    """Score a driven episode: the final events and RC of its checks, a finished one under its
    protocol, one cut short (``max_steps``) as ``Running``; ``wall_start`` is the
    ``time.perf_counter()`` of its start; ``record=False`` leaves the step log empty."""
    step, ego, checks, scoring, suite = end.steps, end.ego, run.checks, run.scoring, run.suite
    route = run.episode.route
    events, rc = checks.final_events(step * STEP_S, ego)
    goal = checks.goal_reached
    score = (
        score_episode(events, rc, suite.protocol, scoring, goal_reached=goal)
        if checks.finished
        else _unfinished(events, rc, suite.protocol, scoring)
    )
    steplog = recorder.log()
    return EpisodeResult(
        suite=suite.name,
        route_id=run.route_id,
        weather=run.weather,
        seed=run.seed,
        agent=agent,
        status=score.status,
        success=score.success,
        route_completion=score.rc,
        infraction_score=score.is_,
        driving_score=score.ds,
        counts=score.counts,
        outside_route_lanes_pct=score.outside_lanes_pct,
        route_length_m=route.length_m,
        duration_game_s=step * STEP_S,
        duration_system_s=time.perf_counter() - wall_start,
        steps=step,
        trajectory_sha256=trajectory_sha256(steplog.trajectory()),
        events=tuple(events),
        log=steplog if record else Recorder().log(),
        scoring=scoring,
        extra={"sumo_disagreements": checks.disagreements, "timeout_s": checks.timeout_s},
    )


def _unfinished(events, rc, protocol, scoring):
    """Score of a run cut short by ``max_steps`` (tools and tests): status ``Running``."""
    from dataclasses import replace

    score = score_episode([*events, C.Event(0.0, "timeout")], rc, protocol, scoring)
    return replace(score, status="Running", success=False, counts={**score.counts, "timeout": 0})


class Recorder:
    """Collects the per-step log."""

    def __init__(self) -> None:
        self.rows: list[tuple] = []

    def add(self, step: LoopStep) -> None:
        """One row per step: the time and the ego's state after it, the driver's control, the command,
        the route completion, the scenario running."""
        ego, c, rc = step.after, step.control, step.checks.progress.route_completion_pct
        self.rows.append(((step.index + 1) * STEP_S, ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps, c.steer,
                          c.throttle, c.brake, step.command, rc, step.scenario))  # fmt: skip

    def log(self) -> StepLog:
        a = np.asarray(self.rows, dtype=np.float64).reshape(-1, 11)
        return StepLog(a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4], a[:, 5], a[:, 6], a[:, 7],
                       a[:, 8].astype(np.int8), a[:, 9], a[:, 10].astype(np.int8))  # fmt: skip
