"""``resolve_agent``: what the ``--agent`` option names, built into an agent. It accepts:

* ``expert`` — the privileged rule-based driver (``harness.agents.expert.ExpertAgent``);
* ``brake`` — stands still (brake 1), a baseline for the failure rules;
* a path to an existing file — a model checkpoint, via ``model.agent.load_policy_agent``, its
  network on ``device`` (``cpu``, ``cuda``, ``cuda:N`` or ``auto``; the other agents ignore it);
* ``pkg.module:Class`` — a user class built with no arguments (``harness.x:Class``, as specs were
  written before the package installed as ``sumodrive``, is ``sumodrive.harness.x:Class`` unless
  another top-level ``harness`` is importable);
* ``leaderboard:PATH/agent.py[:CONFIG]`` — a CARLA Leaderboard agent file, run unchanged through
  ``harness.agents.leaderboard.LeaderboardAgent`` (``leaderboard-1.0:`` / ``leaderboard-2.0:``
  force how it is built and called; ``leaderboard:`` reads it off the agent class).

This is the one place of the harness that imports ``model/`` (the runs layer sits above it).
"""

from __future__ import annotations

import importlib
import importlib.util
from pathlib import Path

from sumodrive.harness.agents.base import INTERRUPTS, Agent, BrakeAgent, exc_text, missing_methods
from sumodrive.harness.core.errors import SumodriveError

#: The learned policy shipped with sumodrive: CIL++ trained with the Attention Loss (cpu preset) on
#: one hour of town01 busy expert data (report: ``model/policies/README.md``). It is the default
#: agent when present; ``expert`` otherwise.
SHIPPED_POLICY = Path(__file__).resolve().parents[2] / "model" / "policies" / "cilpp-att-loss_town01-dagger-2h.pt"
DEFAULT_AGENT = str(SHIPPED_POLICY) if SHIPPED_POLICY.is_file() else "expert"
AGENT_FORMS = "'expert', 'brake', a checkpoint file path, 'pkg.module:Class', or 'leaderboard:PATH/agent.py[:CONFIG]'"


def check_device(device: str) -> str:
    """``device`` normalised if it is ``cpu``, ``cuda``, ``cuda:N`` or ``auto`` (a spelling check,
    without importing torch); otherwise a one-line SumodriveError."""
    from sumodrive.model.device import check_device_spec

    return check_device_spec(device)


def resolve_agent(spec: str = DEFAULT_AGENT, device: str = "cpu") -> Agent:
    """Build the agent named by ``spec`` (see the module docstring for the accepted forms); a
    checkpoint's network goes to ``device``."""
    device = check_device(device)
    spec = str(spec).strip()
    if spec == "expert":
        from sumodrive.harness.agents.expert import ExpertAgent

        return ExpertAgent()
    if spec == "brake":
        return BrakeAgent()
    if spec and Path(spec).is_file():
        return _load_checkpoint_agent(Path(spec), device)
    from sumodrive.harness.agents.leaderboard import is_leaderboard_spec

    if is_leaderboard_spec(spec):
        from sumodrive.harness.agents.leaderboard import LeaderboardAgent, parse_spec

        return LeaderboardAgent(parse_spec(spec))
    if ":" in spec:
        module_name, _, class_name = spec.partition(":")
        if module_name and class_name.isidentifier():
            return _load_user_agent(module_name, class_name)
    raise SumodriveError(f"unknown agent {spec!r}; valid forms: {AGENT_FORMS}")


def raised(exc: BaseException) -> str:
    """What an agent's code did, for a message: ``raised RuntimeError: boom``, ``called sys.exit(0)``."""
    if isinstance(exc, SystemExit):
        return f"called sys.exit({exc.code!r})"
    text = exc_text(exc)
    return f"raised {type(exc).__name__}" + (f": {text}" if text else "")


def _load_checkpoint_agent(path: Path, device: str) -> Agent:
    try:
        from sumodrive.model.agent import load_policy_agent
    except ImportError as exc:
        raise SumodriveError(
            f"cannot load checkpoint {path}: the policy agent (model.agent.load_policy_agent) is not "
            f"available ({exc}); use --agent expert"
        ) from None
    return load_policy_agent(path, device=device)


#: The project's folders, imported as top-level names before they installed under ``sumodrive``.
LEGACY_ROOTS = ("harness", "model", "render", "sumo_scenarios")


def agent_module_name(module_name: str) -> str:
    """The module an agent spec names: ``harness.agents`` (the pre-``sumodrive`` spelling) is
    ``sumodrive.harness.agents``, unless a top-level ``harness`` other than our folder (the user's
    own) is importable, which then stays the user's."""
    root = module_name.split(".")[0]
    if root not in LEGACY_ROOTS:
        return module_name
    try:
        spec = importlib.util.find_spec(root)
    except (ImportError, ValueError):
        spec = None
    ours = Path(__file__).resolve().parents[2]
    locations = [Path(p).resolve() for p in (spec.submodule_search_locations or [spec.origin or ""])] if spec else []
    if spec is None or any(loc == ours / root or loc == ours / f"{root}.py" for loc in locations):
        return f"sumodrive.{module_name}"
    return module_name


def _load_user_agent(module_name: str, class_name: str) -> Agent:
    module_name = agent_module_name(module_name)
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise SumodriveError(f"cannot import agent module {module_name!r}: {exc}") from None
    except INTERRUPTS:
        raise
    except BaseException as exc:  # a module's import runs its code: it can raise anything, or exit
        raise SumodriveError(f"cannot import agent module {module_name!r}: its import {raised(exc)}; fix the "
                             "module") from None  # fmt: skip
    cls = getattr(module, class_name, None)
    if cls is None:
        raise SumodriveError(f"module {module_name!r} has no class {class_name!r}")
    try:
        agent = cls()
    except INTERRUPTS:
        raise
    except BaseException as exc:  # a user constructor can raise anything, or exit
        raise SumodriveError(f"could not build {module_name}:{class_name}() with no arguments: it {raised(exc)}") \
            from None  # fmt: skip
    missing = missing_methods(agent)
    if missing:
        raise SumodriveError(f"{module_name}:{class_name} lacks agent method(s) {', '.join(missing)}")
    return agent
