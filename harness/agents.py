"""The agent interface, the built-in agents, and ``resolve_agent`` for the ``--agent`` option.

An agent declares what it wants to see (``sensors``), is told about each new episode (``reset``)
and turns each ``Observation`` into a ``Control`` (``act``). ``resolve_agent`` accepts:

* ``expert`` — the privileged rule-based driver (``harness.expert.ExpertAgent``), the default;
* ``brake`` — stands still (brake 1), a baseline for the failure rules;
* a path to an existing file — a model checkpoint, via ``model.agent.load_policy_agent``;
* ``pkg.module:Class`` — a user class built with no arguments.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol, runtime_checkable

from harness.errors import SumodriveError
from harness.types import Control, EpisodeInfo, Observation, Sensors

#: The learned policy shipped with sumodrive: CIL++ trained with the Attention Loss (cpu preset) on
#: one hour of town01 busy expert data (report: ``model/policies/README.md``). It is the default
#: agent when present; ``expert`` otherwise.
SHIPPED_POLICY = Path(__file__).resolve().parent.parent / "model" / "policies" / "cilpp-att-loss_town01-busy-1h.pt"
DEFAULT_AGENT = str(SHIPPED_POLICY) if SHIPPED_POLICY.is_file() else "expert"
AGENT_FORMS = "'expert', 'brake', a checkpoint file path, or 'pkg.module:Class'"


class AgentError(Exception):
    """An exception raised inside an agent's ``reset`` or ``act``; the original is ``__cause__``."""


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


def agent_name(agent: object) -> str:
    """A short name for result rows: the agent's ``name`` attribute or its class name."""
    return str(getattr(agent, "name", type(agent).__name__))


def resolve_agent(spec: str = DEFAULT_AGENT) -> Agent:
    """Build the agent named by ``spec`` (see the module docstring for the accepted forms)."""
    spec = str(spec).strip()
    if spec == "expert":
        from harness.expert import ExpertAgent

        return ExpertAgent()
    if spec == "brake":
        return BrakeAgent()
    if spec and Path(spec).is_file():
        return _load_checkpoint_agent(Path(spec))
    if ":" in spec:
        module_name, _, class_name = spec.partition(":")
        if module_name and class_name.isidentifier():
            return _load_user_agent(module_name, class_name)
    raise SumodriveError(f"unknown agent {spec!r}; valid forms: {AGENT_FORMS}")


def _load_checkpoint_agent(path: Path) -> Agent:
    try:
        from model.agent import load_policy_agent
    except ImportError as exc:
        raise SumodriveError(
            f"cannot load checkpoint {path}: the policy agent (model.agent.load_policy_agent) is not "
            f"available ({exc}); use --agent expert"
        ) from None
    return load_policy_agent(path)


def _load_user_agent(module_name: str, class_name: str) -> Agent:
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise SumodriveError(f"cannot import agent module {module_name!r}: {exc}") from None
    cls = getattr(module, class_name, None)
    if cls is None:
        raise SumodriveError(f"module {module_name!r} has no class {class_name!r}")
    try:
        agent = cls()
    except Exception as exc:  # a user constructor can raise anything
        raise SumodriveError(f"could not build {module_name}:{class_name}() with no arguments: {exc}") from None
    missing = [m for m in ("sensors", "reset", "act") if not callable(getattr(agent, m, None))]
    if missing:
        raise SumodriveError(f"{module_name}:{class_name} lacks agent method(s) {', '.join(missing)}")
    return agent


# ------------------------------------------------------------------ privileged facts (obs.ego)


@dataclass(frozen=True)
class NextLink:
    """One upcoming junction link of the ego, as SUMO sees it (``vehicle.getNextLinks``).

    ``lane`` the lane after the junction, ``via`` the first internal lane, ``has_priority`` whether
    the ego has the right of way there, ``is_open`` whether SUMO would let it pass now, ``has_foe``
    whether a foe vehicle approaches, ``state`` the link state char, ``direction`` s/l/r/t/L/R."""

    lane: str
    via: str
    has_priority: bool
    is_open: bool
    has_foe: bool
    state: str
    direction: str


@dataclass(frozen=True)
class EgoFacts:
    """Ground truth about the ego for privileged agents (``Observation.ego``): the pose of its
    centre (metres, radians), its speed [m/s], the lane SUMO maps it on, and its next links."""

    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float
    lane: str
    next_links: tuple[NextLink, ...]
