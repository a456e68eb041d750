"""The agent interface and the simplest built-in agent.

An agent declares what it wants to see (``sensors``), is told about each new episode (``reset``)
and turns each ``Observation`` into a ``Control`` (``act``). An agent built per episode, whose
sensors are known only once it is built (a Leaderboard agent), may have ``prepare(info)``: the
loop hands it the episode before it reads ``sensors()``. An agent may also have ``close()``,
its clean-up once it has driven (a Leaderboard agent's ``destroy``): whoever builds an agent calls
``close_agent`` when done with it. What ``--agent`` accepts is resolved by
``harness.runs.agents.resolve_agent``.
"""

from __future__ import annotations

import logging
from typing import Protocol, runtime_checkable

from sumodrive.harness.core.types import Control, EpisodeInfo, Observation, Sensors
from sumodrive.harness.core.workers import Terminated

log = logging.getLogger(__name__)

#: the wall-clock limit of one agent call [s] (``evaluate --agent-timeout``): generous, so that a
#: loaded machine never trips it; only a hung agent does
DEFAULT_AGENT_TIMEOUT_S = 60.0


#: What an agent's code may raise that ends the run, not its episode: Ctrl-C and SIGTERM (exit 130 /
#: 143). Anything else it raises (any exception, ``sys.exit``, a ``BaseException`` of its own) is its error.
INTERRUPTS = (KeyboardInterrupt, Terminated)


def exc_text(exc: BaseException) -> str:
    """``str(exc)`` on one line; an exception whose ``__str__`` itself raises is shown by its type alone."""
    try:
        return " ".join(str(exc).split())
    except Exception:
        return f"<{type(exc).__name__} whose str() raised>"


class AgentError(Exception):
    """An exception raised inside an agent's ``reset`` or ``act``; the original is ``__cause__``."""


class AgentTimeout(AgentError):
    """An agent's ``reset`` or ``act`` that did not return within its wall-clock limit
    (``evaluate --agent-timeout``); the call may still be running in its abandoned thread."""


@runtime_checkable
class Agent(Protocol):
    """What the episode loop needs from a driver."""

    def sensors(self) -> Sensors: ...

    def reset(self, info: EpisodeInfo) -> None: ...

    def act(self, obs: Observation) -> Control: ...


class BrakeAgent:
    """Stands still: full brake every step, no cameras."""

    name = "brake"
    weather_independent = True  # the runner may share one episode between weathers

    def sensors(self) -> Sensors:
        return Sensors(cameras=(), modalities=frozenset(), privileged=False)

    def reset(self, info: EpisodeInfo) -> None:
        del info

    def act(self, obs: Observation) -> Control:
        del obs
        return Control(steer=0.0, throttle=0.0, brake=1.0)


def missing_methods(agent: object) -> list[str]:
    """The ``Agent`` protocol's methods that ``agent`` lacks (not callable)."""
    return [m for m in ("sensors", "reset", "act") if not callable(getattr(agent, m, None))]


def check_agent(agent: object) -> None:
    """A one-line ``SumodriveError`` unless ``agent`` has the ``Agent`` protocol's methods."""
    from sumodrive.harness.core.errors import SumodriveError

    missing = missing_methods(agent)
    if missing:
        raise SumodriveError(f"{type(agent).__name__} is no agent: it lacks {', '.join(m + '()' for m in missing)}; an "
                             "agent has sensors(), reset(info) and act(obs) (sumodrive.Agent)")  # fmt: skip


def agent_name(agent: object) -> str:
    """A short name for result rows: the agent's ``name`` attribute or its class name."""
    return str(getattr(agent, "name", type(agent).__name__))


def close_agent(agent: object, quiet: bool = False) -> None:
    """Call ``agent.close()`` where the agent has one (nothing otherwise). An exception it raises
    becomes an ``AgentError``; with ``quiet`` (clean-up after another error) it is logged instead."""
    close = getattr(agent, "close", None)
    if not callable(close):
        return
    try:
        close()
    except INTERRUPTS:
        raise
    except BaseException as exc:  # an agent's clean-up can raise anything, or exit
        message = f"agent {agent_name(agent)} close() raised {type(exc).__name__}: {exc_text(exc)}"
        if not quiet:
            raise AgentError(message) from exc
        log.warning("%s", message)
