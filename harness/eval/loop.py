"""The closed loop: the one loop that evaluation, collection and replay all drive.

Every 0.1 s step (``STEP_S``) it goes **observe → act → step → check → record**:

* observe — the cameras each role asked for are rendered (one render per distinct rig), and each
  role gets the ``Observation`` its ``Sensors`` ask for (ground truth only if privileged);
* act — the **driver** chooses the control; a **labeller**, when there is one, says what it would
  have done in the same state (the label); an **injection**, when there is one, may change what
  is executed (the collector's noise injection);
* step — the ego's bicycle model executes the control, SUMO steps the world;
* check — the ``checks`` (``EpisodeChecks`` for evaluation, the collector's end rules for data)
  update and say whether the episode is over;
* record — ``on_step`` receives the whole step (``LoopStep``).

``ClosedLoop`` is the loop as an object the caller steps (start / observe / step / finish /
close); ``run_loop`` is built on it, with agents as the driver and the labeller, and so is the
Gymnasium environment (``harness.gym_env``), where the caller supplies each control.

The roles: evaluation — the agent drives, no labeller; expert collection — the expert drives and
labels (its clean control), the noise injection between them; on-policy collection — a policy
drives and the expert labels every frame.

The ego is placed by ``World.insert_ego`` and not moved again before the first step: libsumo 1.28
crashes on the next start when a World is closed with a ``moveToXY`` still pending, as it would be
if an agent raised in its first ``act``.
"""

from __future__ import annotations

import hashlib
import math
import queue
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from sumodrive.harness.agents.base import INTERRUPTS, Agent, AgentError, AgentTimeout, exc_text
from sumodrive.harness.core.config import STEP_S, get_weather
from sumodrive.harness.core.types import (
    CameraSpec,
    Control,
    EgoFacts,
    EpisodeInfo,
    NextLink,
    Observation,
    Sensors,
    Snapshot,
)
from sumodrive.harness.eval.scenarios import ScenarioDirector
from sumodrive.harness.maps.mapinfo import Route
from sumodrive.harness.sim import dynamics
from sumodrive.harness.sim.world import World

KEEP_CLEAR_RADIUS_M = 15.0  # [m] no background vehicle spawns this close to the ego's start


class Checks(Protocol):
    """What the loop needs from the checks: the route progress (for the command), ``finished``,
    one ``update`` per step, and ``add`` for the events of a route's scenarios."""

    progress: object
    finished: bool

    def update(self, time_s: float, ego: dynamics.EgoState, snapshot: Snapshot, sumo_contacts) -> None: ...

    def add(self, events: list) -> None: ...


class Injection(Protocol):
    """Turns the driver's control at a step (and the labeller's label) into the executed one:
    (executed, perturbed?). The collector's noise injection perturbs the expert's control; the
    on-policy handover executes the label in the segments the expert drives."""

    def apply(self, step: int, control: Control, label: Control) -> tuple[Control, bool]: ...


@dataclass(frozen=True)
class Episode:
    """Where an episode runs: town, traffic (density, seed, stream), the route and where the ego
    starts on it, the weather, the render-noise seed, and what the agents are told (``info``)."""

    town: str
    density: str
    seed: int
    stream: int
    route: Route
    start_lane: str
    start_pos_m: float
    weather: str
    render_seed: int
    info: EpisodeInfo


@dataclass(frozen=True)
class Rig:
    """Cameras and modalities to render every step for a recorder (e.g. a dataset)."""

    cameras: tuple[CameraSpec, ...]
    modalities: frozenset[str]


@dataclass(frozen=True)
class LoopStep:
    """One step, handed to ``on_step`` after the check.

    ``index`` the step (0-based: the frame number), ``time_s`` the time of the observation,
    ``before``/``after`` the ego's state before and after the step, ``command`` the route command
    given, ``frames`` what was rendered for the recorder's rig ({} without one), ``control`` the
    driver's clipped control, ``label`` the labeller's (the driver's when there is none),
    ``executed`` what the ego executed and ``perturbed`` whether it differs by a perturbation,
    ``snapshot`` the world after the step; ``checks`` after their update; ``scenario`` the
    Leaderboard number of the route scenario running after the step (0: none)."""

    index: int
    time_s: float
    before: dynamics.EgoState
    after: dynamics.EgoState
    command: int
    frames: dict
    control: Control
    label: Control
    executed: Control
    perturbed: bool
    snapshot: Snapshot
    checks: Checks
    scenario: int = 0


@dataclass(frozen=True)
class LoopEnd:
    steps: int
    ego: dynamics.EgoState


@dataclass(frozen=True)
class Seen:
    """What the world shows at one step, before anyone acts: the time [s], the ego's speed [m/s],
    the route command, the rendered frames per rig (``{cameras: {camera: {modality: array}}}``),
    the snapshot, the route and, when a role is privileged, the ego's facts."""

    time_s: float
    speed_mps: float
    command: int
    rendered: dict
    snapshot: Snapshot
    route: Route
    facts: EgoFacts | None

    def observation(self, sensors: Sensors) -> Observation:
        """What an agent with ``sensors`` sees: its cameras' frames, and ground truth if privileged."""
        frames = self.rendered[sensors.cameras] if sensors.cameras else {}
        if sensors.privileged:
            return Observation(self.time_s, self.speed_mps, self.command, frames, self.snapshot, self.route, self.facts)
        return Observation(self.time_s, self.speed_mps, self.command, frames)


def render_seed(seed: int, route_id: int, weather: str) -> int:
    """Render-noise seed of an episode; the renderer combines it with the step index."""
    digest = hashlib.sha256(f"{seed}/{route_id}/{weather}".encode()).digest()
    return int.from_bytes(digest[:4], "little")


class ClosedLoop:
    """The closed loop as an object its caller steps: ``start()`` opens the world and places the ego,
    ``observe()`` renders what the ``sensors`` (one per role) and the recorder's ``rig`` ask for,
    ``step(control, label)`` executes a control (through the ``injection`` and the ``scenarios``),
    steps the world and updates the checks, ``finish()`` ends the route's scenarios, ``close()``
    closes the world. Also a context manager (``start`` / ``close``).

    ``run_loop`` drives it with agents; the Gymnasium environment (``harness.gym_env``) drives it
    with the caller's actions. ``backend``: how the world runs SUMO (``World``: ``libsumo`` or
    ``traci``, the same simulation bit for bit). The constructor does no I/O."""

    def __init__(
        self,
        episode: Episode,
        checks: Checks,
        *,
        sensors: Sequence[Sensors] = (),
        injection: Injection | None = None,
        rig: Rig | None = None,
        renderer=None,
        setup: Callable[[World], None] | None = None,
        scenarios: ScenarioDirector | None = None,
        backend: str = "libsumo",
    ) -> None:
        self.episode, self.checks, self.backend = episode, checks, backend
        self.injection, self.rig, self.renderer, self.setup, self.scenarios = injection, rig, renderer, setup, scenarios
        self.requests = _render_requests([s.cameras and (s.cameras, s.modalities) for s in sensors] + [
            rig and (rig.cameras, rig.modalities)])  # fmt: skip
        self.privileged = any(s.privileged for s in sensors)
        self.weather = None  # the episode's Weather, from start()
        self.world: World | None = None
        self.ego: dynamics.EgoState | None = None
        self.snapshot: Snapshot | None = None
        self.index = 0  # the steps taken so far (the next step's frame number)
        self._seen: Seen | None = None
        self._links_memo: dict = {}

    def start(self) -> ClosedLoop:
        """Load the renderer (when something is rendered), open the world, place the ego, run ``setup``."""
        episode, route = self.episode, self.episode.route
        if self.requests and self.renderer is None:
            from sumodrive.render.renderer import renderer_for  # heavy: only when something is rendered

            self.renderer = renderer_for(episode.town)
        self.weather = get_weather(episode.weather)
        start = route.xy[0]
        keep_clear = (float(start[0]), float(start[1]), KEEP_CLEAR_RADIUS_M)
        world = World(episode.town, episode.density, episode.seed, stream=episode.stream, step_s=STEP_S,
                      keep_clear=keep_clear, backend=self.backend)  # fmt: skip
        self.world = world.start()
        try:
            self.snapshot = world.insert_ego(route, episode.start_lane, episode.start_pos_m)
            self.ego = dynamics.EgoState(float(start[0]), float(start[1]), float(route.heading[0]), 0.0)
            if self.setup is not None:
                self.setup(world)
        except BaseException:
            self.close()  # ``with loop`` does not close what a failing ``__enter__`` opened
            raise
        return self

    def done(self, max_steps: int | None = None) -> bool:
        """Whether the checks ended the episode or ``max_steps`` steps were taken."""
        return self.checks.finished or (max_steps is not None and self.index >= max_steps)

    def observe(self) -> Seen:
        """Render the current state for every rig asked for (one render per distinct rig)."""
        ego, step, episode = self.ego, self.index, self.episode
        command = int(episode.route.command[self.checks.progress.index])
        rendered = {
            cams: self.renderer.render(self.snapshot, ego.pose, self.weather, cams, mods, episode.render_seed, step)
            for cams, mods in self.requests.items()
        }
        facts = _ego_facts(self.world, ego, self._links_memo) if self.privileged else None
        self._seen = Seen(step * STEP_S, ego.speed_mps, command, rendered, self.snapshot, episode.route, facts)
        return self._seen

    def step(self, control: Control, label: Control | None = None) -> LoopStep:
        """Execute ``control`` (the driver's, clipped) for the state last observed; ``label`` is the
        labeller's (default: the control). Returns the whole step, after the check."""
        seen, world, checks, scenarios = self._seen, self.world, self.checks, self.scenarios
        if seen is None or world is None:
            raise RuntimeError("ClosedLoop.step needs start() and observe() first")
        self._seen = None
        label = control if label is None else label
        step = self.index
        executed, perturbed = self.injection.apply(step, control, label) if self.injection else (control, False)
        if scenarios is not None:
            executed, lost = scenarios.perturb(seen.time_s, executed)
            perturbed = perturbed or lost
        # step
        before = self.ego
        ego = self.ego = dynamics.step(before, executed, STEP_S)
        world.set_ego_pose(ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps)
        snapshot = self.snapshot = world.step()
        self.index = step + 1
        # check
        time_s = self.index * STEP_S
        checks.update(time_s, ego, snapshot, world.ego_collisions(snapshot))
        if scenarios is not None:
            checks.add(scenarios.update(world, time_s, ego, checks.progress.completed_m, snapshot))
        frames = seen.rendered[self.rig.cameras] if self.rig is not None else {}
        return LoopStep(step, seen.time_s, before, ego, seen.command, frames, control, label, executed, perturbed,
                        snapshot, checks, scenarios.active if scenarios is not None else 0)  # fmt: skip

    def finish(self) -> LoopEnd:
        """The episode ended: the route's scenarios give back what they hold. The world stays open."""
        if self.scenarios is not None and self.world is not None:
            self.scenarios.close(self.world)
        return LoopEnd(self.index, self.ego)

    def close(self) -> None:
        """Close the world (idempotent)."""
        world, self.world, self._seen = self.world, None, None
        if world is not None:
            world.close()

    def __enter__(self) -> ClosedLoop:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.close()


def run_loop(
    episode: Episode,
    driver: Agent,
    checks: Checks,
    *,
    labeller: Agent | None = None,
    injection: Injection | None = None,
    rig: Rig | None = None,
    renderer=None,
    on_step: Callable[[LoopStep], None] | None = None,
    max_steps: int | None = None,
    setup: Callable[[World], None] | None = None,
    scenarios: ScenarioDirector | None = None,
    call_limit_s: float | None = None,
) -> LoopEnd:
    """Drive ``episode`` until ``checks.finished`` or ``max_steps`` steps; see the module docstring.

    An exception raised by the driver's or the labeller's ``reset``/``act`` becomes an
    ``AgentError``. ``call_limit_s``: each of those calls runs under that wall-clock limit
    (``CallLimit``), one that overruns it ends the episode with an ``AgentTimeout``; None: the
    calls run on this thread, unlimited. ``setup(world)`` runs once the ego is in the world,
    before the first observation (scripted scenes). ``scenarios`` (a route's
    ``ScenarioDirector``) may perturb the executed control and, after each step, starts, scripts
    and ends the route's scenarios; their events go to the checks (``checks.add``). An agent that
    has ``prepare(info)`` is handed the episode before its ``sensors()`` are read (``agent_prepare``)."""
    for agent in (driver, labeller):
        if agent is not None:
            agent_prepare(agent, episode.info)
    roles = [(driver, agent_sensors(driver))]
    if labeller is not None:
        roles.append((labeller, agent_sensors(labeller)))
    loop = ClosedLoop(episode, checks, sensors=[s for _a, s in roles], injection=injection, rig=rig,
                      renderer=renderer, setup=setup, scenarios=scenarios)  # fmt: skip
    limit = CallLimit(call_limit_s) if call_limit_s else None
    try:
        for agent, _s in roles:
            _call(agent.reset, episode.info, limit=limit)
        with loop:
            while not loop.done(max_steps):
                seen = loop.observe()  # observe
                control = _act(driver, seen.observation(roles[0][1]), loop.index, limit)  # act
                label = _act(labeller, seen.observation(roles[1][1]), loop.index, limit) if labeller is not None \
                    else control  # fmt: skip
                step = loop.step(control, label)  # step, check
                if on_step is not None:  # record
                    on_step(step)
            return loop.finish()
    finally:
        if limit is not None:
            limit.close()


def _render_requests(wanted) -> dict[tuple[CameraSpec, ...], frozenset[str]]:
    """One render per distinct camera rig, with the union of the modalities asked of it."""
    out: dict[tuple[CameraSpec, ...], frozenset[str]] = {}
    for w in wanted:
        if w:
            cams, mods = w
            out[tuple(cams)] = out.get(tuple(cams), frozenset()) | frozenset(mods)
    return out


class CallLimit:
    """Runs an agent's calls on one helper thread, each under a wall-clock limit of ``limit_s``
    seconds (``evaluate --agent-timeout``): the calling thread waits for the result at most that
    long, then raises ``AgentTimeout``. Python cannot stop a thread, so the overrunning call goes
    on in its (daemon) thread, which is then abandoned: the episode worker process that holds it
    is ended by the runner (``harness.runs.runner``); in the calling process itself (``--workers
    0``, ``replay``) it stays until the process exits. What the agent computes is unchanged: the
    same calls, in the same order, one at a time."""

    def __init__(self, limit_s: float) -> None:
        self.limit_s = float(limit_s)
        self.expired = False
        self._jobs: queue.SimpleQueue = queue.SimpleQueue()
        self._thread: threading.Thread | None = None

    def __call__(self, fn, *args):
        if self.expired:
            raise AgentTimeout("the agent's previous call overran the limit and has not returned")
        if self._thread is None:
            self._thread = threading.Thread(target=self._serve, name="sumodrive-agent-call", daemon=True)
            self._thread.start()
        job = (fn, args, threading.Event(), [])
        self._jobs.put(job)
        if not job[2].wait(self.limit_s):
            self.expired = True
            raise AgentTimeout(f"did not return within {self.limit_s:g} s (--agent-timeout)")
        ok, value = job[3]
        if not ok:
            raise value
        return value

    def _serve(self) -> None:
        while (job := self._jobs.get()) is not None:
            fn, args, done, out = job
            try:
                out.extend((True, fn(*args)))
            except BaseException as exc:  # handed to the caller, which judges it
                out.extend((False, exc))
            del fn, args
            done.set()

    def close(self) -> None:
        """Let the helper thread end (an abandoned one ends, if ever, when its call returns)."""
        if self._thread is not None:
            self._jobs.put(None)
            self._thread = None


def _call(fn, *args, limit: CallLimit | None = None, when: str = ""):
    try:
        return limit(fn, *args) if limit is not None else fn(*args)
    except AgentTimeout as exc:
        raise AgentTimeout(f"agent {getattr(fn, '__qualname__', fn)} {exc}{when}") from None
    except SystemExit as exc:  # an agent's sys.exit is its error, not the run's end
        raise AgentError(f"agent {getattr(fn, '__qualname__', fn)} called sys.exit({exc.code!r})") from None
    except INTERRUPTS:
        raise
    except BaseException as exc:  # any exception, or a BaseException of the agent's own
        raise AgentError(f"agent {getattr(fn, '__qualname__', fn)} raised {type(exc).__name__}: {exc_text(exc)}") \
            from exc  # fmt: skip


def needs_prepare(agent: Agent) -> bool:
    """Whether ``agent`` has ``prepare(info)``: it is built per episode and knows its sensors only
    then (a Leaderboard agent, built for its route as the Leaderboard builds it)."""
    return callable(getattr(agent, "prepare", None))


def agent_prepare(agent: Agent, info: EpisodeInfo) -> None:
    """``agent.prepare(info)`` for an agent that has it (``needs_prepare``); an ``AgentError`` when
    it raises. Not under the agent-call limit (building an agent is not)."""
    if needs_prepare(agent):
        _call(agent.prepare, info)


def agent_sensors(agent: Agent) -> Sensors:
    """``agent.sensors()``, or an ``AgentError`` when it raises or returns something else."""
    sensors = _call(agent.sensors)
    if not isinstance(sensors, Sensors):
        raise AgentError(f"sensors() returned {_describe(sensors)}, not a Sensors")
    return sensors


def _act(agent: Agent, obs: Observation, step: int, limit: CallLimit | None = None) -> Control:
    """``agent.act(obs)`` clipped to its ranges; an ``AgentError`` when it raises, returns something
    that is not a ``Control``, or a control with a non-finite or non-numeric field (clipping keeps
    a NaN, and a NaN pose would end the episode as a timeout with no infraction)."""
    control = _call(agent.act, obs, limit=limit, when=f" at step {step}")
    if not isinstance(control, Control):
        raise AgentError(f"act() returned {_describe(control)}, not a Control")
    values = {"steer": control.steer, "throttle": control.throttle, "brake": control.brake}
    try:
        finite = all(math.isfinite(float(v)) for v in values.values())
    except (TypeError, ValueError):
        raise AgentError(f"act() returned a Control with a non-numeric field at step {step}: {values}") from None
    if not finite:
        raise AgentError(f"non-finite control at step {step}: " + ", ".join(f"{k}={v}" for k, v in values.items()))
    return control.clipped()


def _describe(value: object) -> str:
    text = repr(value)
    return f"{type(value).__name__} {text[:60] + '...' if len(text) > 60 else text}" if value is not None else "None"


def _ego_facts(world: World, ego: dynamics.EgoState, memo: dict | None = None) -> EgoFacts:
    """The ego's facts; ``memo`` (kept by the loop) holds the last step's links, reused while SUMO
    reports the same rows (they are immutable)."""
    # libsumo's getNextLinks rows: (lane, hasPriority, isOpen, hasFoe, via, state, direction, length)
    rows = world.ego_next_links()
    if memo is not None and memo.get("rows") == rows:
        links = memo["links"]
    else:
        links = tuple(
            NextLink(
                lane=str(x[0]),
                via=str(x[4]),
                has_priority=bool(x[1]),
                is_open=bool(x[2]),
                has_foe=bool(x[3]),
                state=str(x[5]),
                direction=str(x[6]),
            )  # fmt: skip
            for x in rows
        )
        if memo is not None:
            memo["rows"], memo["links"] = rows, links
    lane, _pos = world.ego_lane()
    return EgoFacts(ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps, lane, links)
