"""The Python API: what ``sumodrive evaluate`` does, from a script or a notebook, with an agent
object of your own (or any ``--agent`` form: a checkpoint path, ``expert``, ``pkg.module:Class``,
``leaderboard:PATH``), and the single episode and the Gymnasium environment beside it.

Errors are ``SumodriveError``s with the CLI's one-line messages."""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

from sumodrive.harness.agents.base import DEFAULT_AGENT_TIMEOUT_S, check_agent
from sumodrive.harness.core.config import Suite, load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.runs.runner import RunConfig, RunReport, is_agent_object


def _ints(name: str, values: Iterable[int] | None) -> tuple[int, ...] | None:
    if values is None:
        return None
    if isinstance(values, (int, str)):
        values = [values]
    out = tuple(values)
    if not all(isinstance(v, int) and not isinstance(v, bool) for v in out):
        raise SumodriveError(f"{name} must be integers; got {list(out)!r}")
    return out


def evaluate(
    agent: object = "expert",
    suite: str | os.PathLike = "quickstart",
    *,
    seeds: Iterable[int] | None = None,
    routes: Iterable[int] | None = None,
    weathers: Iterable[str] | None = None,
    out: str | os.PathLike | None = None,
    scoring: str = "lb1",
    workers: int = 0,
    device: str = "cpu",
    agent_timeout_s: float = DEFAULT_AGENT_TIMEOUT_S,
    progress: bool = False,
) -> RunReport:
    """Evaluate ``agent`` on ``suite`` (a suite name or file) and write the standard run folder
    (``out``; default ``results/runs/<suite>/<agent name>/``): ``episodes.csv``, ``summary.csv``,
    the Leaderboard's ``simulation_results.json``, the journal and step logs, ``manifest.json``.
    As the CLI, it resumes a folder of the same suite, agent and scoring, running only the
    episodes it lacks.

    ``agent``: an object with ``sensors()``, ``reset(info)`` and ``act(obs)`` (``sumodrive.Agent``),
    which drives every episode in this process (``workers=0``, ``reset`` before each; it is never
    closed here), or a spec string / checkpoint path as ``--agent`` takes, which may also run in
    ``workers`` processes. ``seeds`` / ``routes`` / ``weathers``: a selection (default: the suite's).
    Returns the ``RunReport``: ``out``, the episodes run and skipped, ``episodes`` and ``summary``
    (pandas DataFrames of the two tables)."""
    if is_agent_object(agent):
        check_agent(agent)
    else:
        agent = str(agent)
    weathers = None if weathers is None else tuple([weathers] if isinstance(weathers, str) else weathers)
    cfg = RunConfig(
        suite=str(suite), agent=agent, seeds=_ints("seeds", seeds), routes=_ints("routes", routes), weathers=weathers,
        workers=workers, scoring=scoring, out=None if out is None else Path(out), device=device, progress=progress,
        agent_timeout_s=agent_timeout_s, command=f"sumodrive.evaluate(suite={str(suite)!r}, ...)",
    )  # fmt: skip
    from sumodrive.harness.runs.runner import evaluate as run

    return run(cfg)


def run_episode(
    agent: object = "expert",
    suite: str | os.PathLike | Suite = "quickstart",
    route: int = 0,
    weather: str | None = None,
    seed: int = 0,
    *,
    scoring: str = "lb1",
    device: str = "cpu",
    max_steps: int | None = None,
):
    """Drive one episode (route ``route`` of ``suite`` in ``weather``, default the suite's first,
    with traffic seeded by ``seed``) in this process and score it; nothing is written. Returns the
    ``EpisodeResult``: status, RC / IS / DS, infraction counts and events, ``trajectory_sha256`` and
    ``log`` (the step log: the ego's pose, speed and controls at every 0.1 s step). The same
    arguments give the same trajectory, bit for bit, as the same episode of ``evaluate``."""
    from sumodrive.harness.eval.episode import run_episode as drive
    from sumodrive.harness.eval.loop import agent_sensors
    from sumodrive.harness.runs.agents import resolve_agent
    from sumodrive.render.renderer import renderer_for

    s = suite if isinstance(suite, Suite) else load_suite(str(suite))
    own = not is_agent_object(agent)
    if own:
        agent = resolve_agent(str(agent), device=device)
    else:
        check_agent(agent)
    try:
        renderer = renderer_for(s.town) if agent_sensors(agent).cameras else None
        return drive(s, route, weather or s.weathers[0], seed, agent, scoring=scoring, renderer=renderer,
                     max_steps=max_steps)  # fmt: skip
    finally:
        if own:
            from sumodrive.harness.agents.base import close_agent

            close_agent(agent, quiet=True)


def make_env(suite: str | Suite = "quickstart", **kwargs):
    """The Gymnasium environment ``sumodrive/Drive-v0`` on ``suite`` (the ``gym`` extra), as
    ``gymnasium.make("sumodrive/Drive-v0", suite=..., ...)`` builds it without Gymnasium's wrappers;
    ``kwargs`` are ``DriveEnv``'s (weather, cameras, image_size_px, modalities, max_steps, ...)."""
    from sumodrive.harness.gym_env import DriveEnv

    return DriveEnv(suite=suite, **kwargs)
