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

``probe_leaderboard_agent`` reads a Leaderboard agent's ``sensors()`` for a run, in a throw-away
process: the agent is built there as the Leaderboard builds it for the run's first route (plan
before ``setup`` under 2.x), its list checked against the Leaderboard's sensor rules, and the
process ended (the agent is neither stepped nor destroyed); the calling process never runs the
agent's ``setup`` (nor loads the network it may load there).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
from dataclasses import dataclass
from pathlib import Path

from sumodrive.harness.agents.base import INTERRUPTS, Agent, BrakeAgent, exc_text, missing_methods
from sumodrive.harness.core.errors import SumodriveError

#: The learned policy shipped with sumodrive: CIL++ trained with the Attention Loss (cpu preset) on
#: 2 h of town01 busy expert data and five DAgger rounds (earlier policies drive, the expert labels),
#: 6.5 h in all, in the four training weathers (report: ``model/policies/README.md``). It is the
#: default agent when present; ``expert`` otherwise.
SHIPPED_POLICY = Path(__file__).resolve().parents[2] / "model" / "policies" / "cilpp-att-loss_town01-busy-dagger5.pt"
DEFAULT_AGENT = str(SHIPPED_POLICY) if SHIPPED_POLICY.is_file() else "expert"
AGENT_FORMS = "'expert', 'brake', a checkpoint file path, 'pkg.module:Class', or 'leaderboard:PATH/agent.py[:CONFIG]'"


def check_device(device: str) -> str:
    """``device`` normalised if it is ``cpu``, ``cuda``, ``cuda:N`` or ``auto`` (a spelling check,
    without importing torch); otherwise a one-line SumodriveError."""
    from sumodrive.model.device import check_device_spec

    return check_device_spec(device)


def resolve_agent(spec: str = DEFAULT_AGENT, device: str = "cpu", sensor_rules: bool = True) -> Agent:
    """Build the agent named by ``spec`` (see the module docstring for the accepted forms); a
    checkpoint's network goes to ``device``; a Leaderboard agent's sensors are held to the
    Leaderboard's rules unless ``sensor_rules`` is False (``evaluate --no-sensor-rules``)."""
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

        return LeaderboardAgent(parse_spec(spec), sensor_rules=sensor_rules)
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


# ------------------------------------------------------------------ a Leaderboard agent's sensors, for a run

#: What --no-sensor-rules says in a refusal (the one-line error's fix).
NO_RULES_FIX = "fix the agent's sensors(), or pass --no-sensor-rules to run it anyway (manifest.json records it)"


@dataclass(frozen=True)
class LeaderboardProbe:
    """A Leaderboard agent as its run's first route saw it: the sensors it declared, their
    Leaderboard icons, its style (``1.0`` / ``2.0``) and track."""

    sensors: tuple
    icons: tuple[str, ...]
    style: str
    track: str

    @property
    def cameras(self) -> int:
        return sum(1 for s in self.sensors if s.is_camera)


def probe_leaderboard_agent(spec: str, suite_path: str, route_id: int, weather: str, seed: int, scoring: str,
                            sensor_rules: bool = True) -> LeaderboardProbe:  # fmt: skip
    """Build the Leaderboard agent ``spec`` for episode (``route_id``, ``weather``, ``seed``) of the
    suite file in a throw-away (spawned) process, as the Leaderboard builds it for a route, and
    read its ``sensors()`` there, checked against the Leaderboard's rules unless ``sensor_rules`` is
    False; the process is ended once it answered. A one-line ``SumodriveError`` names what went
    wrong (the rule broken, what the agent raised)."""
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_probe_main, args=(send, spec, suite_path, route_id, weather, seed, scoring,
                                                 sensor_rules), name="sumodrive-sensors-probe")  # fmt: skip
    proc.start()
    send.close()
    reply = None
    try:
        while reply is None and (proc.is_alive() or recv.poll(0)):
            if recv.poll(0.2):
                try:
                    reply = recv.recv()
                except EOFError:
                    break
    finally:
        proc.join(timeout=10.0)
        if proc.is_alive():  # a thread the agent started keeps it up: it has answered, it goes
            proc.kill()
            proc.join()
        recv.close()
    if reply is None:
        raise SumodriveError(f"--agent {spec}: the process that builds the agent to read its sensors() ended "
                             f"(exit code {proc.exitcode}) before answering; run the agent's setup by hand to see "
                             "why")  # fmt: skip
    kind, value = reply
    if kind == "ok":
        return LeaderboardProbe(**value)
    if kind == "rule":
        raise SumodriveError(f"--agent {spec}: {value}; {NO_RULES_FIX}")
    if kind == "sensors":
        raise SumodriveError(f"--agent {spec}: {value}; fix the agent's sensors()")
    if kind == "agent":
        raise SumodriveError(f"--agent {spec}: {value} (built for route {route_id} as the Leaderboard builds it); "
                             "fix the agent")  # fmt: skip
    raise SumodriveError(value)


def _probe_main(conn, spec: str, suite_path: str, route_id: int, weather: str, seed: int, scoring: str,
                sensor_rules: bool) -> None:  # fmt: skip
    """The throw-away process of ``probe_leaderboard_agent``: sends ``(kind, value)`` and exits at
    once (no clean-up of the agent: it is never stepped, so the Leaderboard would not destroy it)."""
    from sumodrive.harness.agents.carla_sensors import SensorRuleError
    from sumodrive.harness.agents.leaderboard import LeaderboardAgent, LeaderboardAgentError, parse_spec
    from sumodrive.harness.core.config import load_suite
    from sumodrive.harness.core.threads import single_thread
    from sumodrive.harness.eval.episode import prepare_episode

    single_thread()
    try:
        agent = LeaderboardAgent(parse_spec(spec), sensor_rules=sensor_rules)
        info = prepare_episode(load_suite(suite_path), route_id, weather, seed, scoring).episode.info
        agent.prepare(info)
        reply = ("ok", {"sensors": agent.declared, "icons": tuple(agent.sensor_icons()), "style": agent.style,
                        "track": agent.track})  # fmt: skip
    except SensorRuleError as exc:
        reply = ("rule", exc_text(exc))
    except ValueError as exc:
        reply = ("sensors", exc_text(exc))
    except LeaderboardAgentError as exc:
        reply = ("agent", exc_text(exc))
    except SumodriveError as exc:
        reply = ("error", exc_text(exc))
    except INTERRUPTS:
        raise
    except BaseException as exc:  # an agent's code can raise anything, or exit
        reply = ("agent", f"building it {raised(exc)}")
    conn.send(reply)
    conn.close()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)
