"""The benchmark runner: a suite's episodes (routes x weathers x seeds) on local processes or Ray.

``evaluate(RunConfig(...))`` plans the episodes, skips those already recorded in the run folder
(resume), runs the rest — one task per episode, each in a fresh agent and a fresh SUMO — and
rebuilds the result tables (``harness.runs.results``) after every finished episode.

* **Backends.** ``local``: a pool of *spawned* processes (one SUMO per process); ``workers=0``
  runs in this process (debugging, benchmarks). ``ray``: one Ray task per episode, on a local
  ``ray.init()`` or an existing cluster (``ray_address``).
* **Determinism.** An episode depends only on (suite file, route, weather, seed, agent, scoring):
  every worker is single-threaded (``THREAD_ENV``, ``torch.set_num_threads(1)``, numba one
  thread) and every episode gets a freshly built agent, so the rows do not depend on the number
  of workers or the backend.
* **Faults.** An exception in an episode becomes its status (``Failed - Agent error: ...`` or
  ``Failed - Simulation error: ...``) and the others go on; such episodes are tried again when
  the run is resumed. A killed run loses only the episodes in flight.
* **Weather-blind agents.** An agent with no cameras whose class says ``weather_independent =
  True`` (``expert``, ``brake``) drives identically in every weather, since the weather only
  enters the renderer: each (route, seed) is run once and its record is written for every
  weather (same trajectory_sha256; duration_system_s is that one run's).
* **Identity.** A run folder belongs to one suite file (sha256), one agent and one scoring
  version; anything else under the same folder is refused (and, for a Leaderboard agent, a run
  with the Leaderboard's sensor rules on or off: ``--no-sensor-rules``).
* **Agent objects.** ``RunConfig.agent`` may also be an agent object (the Python API,
  ``sumodrive.evaluate``): it drives every episode in this process (``workers=0``), ``reset``
  before each; it is the caller's, so it is never closed here. Its identity is its class
  (``kind`` ``object``).
* **Leaderboard agents.** Their ``sensors()`` are read before the run in a throw-away process
  (``harness.runs.agents.probe_leaderboard_agent``: built for the first planned episode's route as
  the Leaderboard builds it, checked against its sensor rules); each episode's worker then builds
  the agent for its own route (``LeaderboardAgent.prepare``) and reads them again.
* **Device.** A checkpoint agent's network runs on ``RunConfig.device`` (``cpu`` by default,
  ``cuda``, ``cuda:N`` or ``auto``), resolved once in this process (``auto`` becomes ``cuda:0``
  or ``cpu``) and handed to every worker, which keeps its policy there. The manifest records it
  (``device``; ``devices``: those of every command that wrote to the folder). Resuming on another
  device is allowed: every episode is driven on one device from start to end, and the device
  changes the policy's actions only by float32 rounding, like a code change does (which resuming
  allows too); the episode is still the same task.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import logging
import math
import os
import signal
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sumodrive.harness.agents.base import DEFAULT_AGENT_TIMEOUT_S
from sumodrive.harness.core.config import Suite, load_suite, load_weathers
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import RUN, prepare_out
from sumodrive.harness.core.threads import THREAD_ENV, single_thread, thread_vars
from sumodrive.harness.core.versions import git_state, package_version
from sumodrive.harness.core.workers import end_pool, worker_guard
from sumodrive.harness.eval.profiles import get_profile
from sumodrive.harness.runs import results as R
from sumodrive.harness.runs.leaderboard import sensor_icons
from sumodrive.harness.runs.results import EpisodeKey

log = logging.getLogger(__name__)

BACKENDS = ("local", "ray")
MANIFEST_VERSION = 1


@dataclass(frozen=True)
class RunConfig:
    """One ``sumodrive evaluate`` invocation. ``seeds``/``routes``/``weathers`` ``None`` = the
    suite's; ``out`` ``None`` = ``results/runs/<suite>/<agent name>/``; ``workers`` 0 = in this
    process (local backend only)."""

    suite: str = "quickstart"
    agent: object = "expert"  # a spec (see harness.runs.agents) or an agent object (workers=0)
    seeds: tuple[int, ...] | None = None
    routes: tuple[int, ...] | None = None
    weathers: tuple[str, ...] | None = None
    workers: int = 1
    backend: str = "local"
    ray_address: str | None = None
    scoring: str = "lb1"
    out: Path | None = None
    command: str = ""
    progress: bool = False
    device: str = "cpu"
    agent_timeout_s: float = DEFAULT_AGENT_TIMEOUT_S  # 0: no limit
    sensor_rules: bool = True  # a Leaderboard agent's sensors() held to the Leaderboard's rules


@dataclass(frozen=True)
class EpisodeTask:
    """What a worker needs to run one episode (picklable, no handles). ``device``: where a
    checkpoint agent's network runs (resolved: ``cpu`` or ``cuda:N``); ``agent_timeout_s``: the
    limit of each agent call (0: none); ``sensor_rules``: a Leaderboard agent's sensors checked
    against the Leaderboard's rules."""

    suite_path: str
    key: EpisodeKey
    agent: str
    scoring: str
    device: str = "cpu"
    agent_timeout_s: float = DEFAULT_AGENT_TIMEOUT_S
    sensor_rules: bool = True


@dataclass(frozen=True)
class RunReport:
    out: Path
    planned: tuple[EpisodeKey, ...]
    ran: tuple[EpisodeKey, ...]
    skipped: tuple[EpisodeKey, ...]
    failed: tuple[tuple[EpisodeKey, str], ...]  # (episode, status) of every errored episode of the run
    episodes: object = field(repr=False)  # pandas DataFrame of episodes.csv
    summary: object = field(repr=False)  # pandas DataFrame of summary.csv
    rebuilt: tuple[EpisodeKey, ...] = ()  # recorded episodes whose missing step log was rebuilt
    agent_timeouts: tuple[EpisodeKey, ...] = ()  # episodes of the plan ended by the agent-call limit
    no_step_log: tuple[EpisodeKey, ...] = ()  # recorded episodes (that drove) still without a step log


# ------------------------------------------------------------------ planning


def is_agent_object(agent: object) -> bool:
    """An agent given as an object (the Python API) rather than as a spec string or path."""
    return not isinstance(agent, (str, os.PathLike))


def agent_identity(spec: object) -> dict:
    """Who drives: ``kind`` (builtin | checkpoint | class | leaderboard | object), ``name`` (used in
    the default folder) and, for a checkpoint or a Leaderboard agent, the ``sha256`` of its file (a
    Leaderboard agent's ``file`` too); an agent object is named by its class."""
    if is_agent_object(spec):
        from sumodrive.harness.agents.base import agent_name

        cls = type(spec)
        return {"kind": "object", "spec": f"{cls.__module__}:{cls.__qualname__}", "name": agent_name(spec)}
    spec = str(spec).strip()
    if spec in ("expert", "brake"):
        return {"kind": "builtin", "spec": spec, "name": spec}
    from sumodrive.harness.agents.leaderboard import file_sha256, is_leaderboard_spec, parse_spec

    if is_leaderboard_spec(spec):
        lb = parse_spec(spec)
        return {"kind": "leaderboard", "spec": lb.spec(), "name": lb.name, "file": str(lb.path),
                "sha256": file_sha256(lb.path)}  # fmt: skip
    p = Path(spec)
    if spec and p.is_file():
        return {"kind": "checkpoint", "spec": str(p.resolve()), "name": p.stem,
                "sha256": hashlib.sha256(p.read_bytes()).hexdigest()}  # fmt: skip
    return {"kind": "class", "spec": spec, "name": spec.replace(":", ".")}


def plan(suite: Suite, seeds=None, routes=None, weathers=None) -> tuple[EpisodeKey, ...]:
    """The episodes of a run in ``episodes.csv`` order; validates the selection."""
    routes = tuple(range(len(suite.routes))) if routes is None else tuple(dict.fromkeys(routes))
    bad = [r for r in routes if not 0 <= r < len(suite.routes)]
    if bad:
        raise SumodriveError(f"--routes: suite {suite.name} has routes 0-{len(suite.routes) - 1}; got {bad}")
    seeds = tuple(suite.seeds) if seeds is None else tuple(dict.fromkeys(seeds))
    if any(s < 0 for s in seeds):
        raise SumodriveError(f"--seeds must be non-negative integers; got {list(seeds)}")
    weathers = tuple(suite.weathers) if weathers is None else tuple(dict.fromkeys(weathers))
    known = load_weathers()
    unknown = [w for w in weathers if w not in known]
    if unknown:
        raise SumodriveError(f"--weathers: unknown weather(s) {', '.join(unknown)}; valid: {', '.join(known)}")
    order = weather_order(suite, weathers)
    if not (routes and seeds and weathers):
        raise SumodriveError("nothing to run: empty --routes, --seeds or --weathers")
    return tuple(EpisodeKey(r, w, s) for r in sorted(routes) for w in order if w in weathers for s in sorted(seeds))


def weather_order(suite: Suite, extra: Sequence[str] = ()) -> tuple[str, ...]:
    """The suite's weathers in its order, then any other weather in the order given."""
    return tuple(suite.weathers) + tuple(w for w in dict.fromkeys(extra) if w not in suite.weathers)


def default_out(suite: Suite, agent: dict) -> Path:
    return Path("results") / "runs" / suite.name / agent["name"]


# ------------------------------------------------------------------ the worker side


def run_task(task: EpisodeTask, agent_object: object | None = None) -> tuple[dict, np.ndarray | None]:
    """Run one episode: (journal record, (T, 10) step array or ``None`` when it raised).

    Never raises for an agent or simulation error: the error becomes the episode's status; an
    agent call over ``task.agent_timeout_s`` ends it as ``Failed - Agent call timed out`` (the
    agent is then not closed: its hung call may still hold it). ``agent_object``: the caller's
    agent, which drives instead of one built from ``task.agent`` and is not closed."""
    from sumodrive.harness.agents.base import INTERRUPTS, AgentError, AgentTimeout, agent_name, close_agent, exc_text
    from sumodrive.harness.eval.episode import prepare_episode, run_episode
    from sumodrive.harness.eval.loop import agent_prepare, agent_sensors, needs_prepare
    from sumodrive.harness.runs.agents import resolve_agent
    from sumodrive.render.renderer import renderer_for

    single_thread()
    wall = time.perf_counter()
    suite = load_suite(task.suite_path)
    key = task.key
    agent_label = agent_identity(task.agent if agent_object is None else agent_object)["name"]
    own = agent_object is None  # built here, so closed here
    try:
        try:
            agent = resolve_agent(task.agent, device=task.device, sensor_rules=task.sensor_rules) if own \
                else agent_object  # fmt: skip
        except INTERRUPTS:
            raise
        except BaseException as exc:  # a user constructor or checkpoint loader can raise anything
            raise AgentError(f"could not build agent {task.agent!r}: {type(exc).__name__}: {exc_text(exc)}") from exc
        agent_label = agent_name(agent)
        try:
            single_thread()  # the agent may have imported torch or numba
            if needs_prepare(agent):  # built per episode (a Leaderboard agent): for this route, before its sensors
                agent_prepare(agent, prepare_episode(suite, key.route_id, key.weather, key.seed, task.scoring)
                              .episode.info)  # fmt: skip
            renderer = renderer_for(suite.town) if agent_sensors(agent).cameras else None
            result = run_episode(suite, key.route_id, key.weather, key.seed, agent, scoring=task.scoring,
                                 renderer=renderer, agent_timeout_s=task.agent_timeout_s or None)  # fmt: skip
        except AgentTimeout:
            raise
        except BaseException:
            if own:
                close_agent(agent, quiet=True)
            raise
        if own:
            close_agent(agent)  # the agent's clean-up (a Leaderboard agent's destroy()); raising is its error
    except AgentTimeout as exc:
        return _failed(suite, task, agent_label, R.AGENT_TIMEOUT, exc, wall), None
    except AgentError as exc:
        return _failed(suite, task, agent_label, R.AGENT_ERROR, exc, wall), None
    except Exception as exc:
        return _failed(suite, task, agent_label, R.SIMULATION_ERROR, exc, wall), None
    return R.episode_record(result), R.steplog_array(result.log)


def _failed(suite: Suite, task: EpisodeTask, agent: str, kind: str, exc: BaseException, wall: float) -> dict:
    message = " ".join(str(exc).split()) or type(exc).__name__
    if kind == R.SIMULATION_ERROR and not message.startswith(type(exc).__name__):
        message = f"{type(exc).__name__}: {message}"
    log.warning("episode %s: %s: %s", task.key, kind, message)
    length = _route_length(suite, task.key.route_id)
    return R.failed_record(suite.name, task.key, agent, f"{kind}: {message}", task.scoring, length,
                           time.perf_counter() - wall)  # fmt: skip


def _route_length(suite: Suite, route_id: int) -> float:
    """Planned length of a route [m] (NaN if it cannot be planned)."""
    try:
        from sumodrive.harness.maps.mapinfo import plan_route

        spec = suite.routes[route_id]
        return plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m).length_m
    except Exception:
        return float("nan")


def _pool_task(task: EpisodeTask) -> tuple[dict, np.ndarray | None, int | None]:
    """``run_task`` in a pool worker, with this process's pid when the episode was ended by the
    agent-call limit: its hung call goes on in a thread of this process, which must go."""
    rec, steps = run_task(task)
    return rec, steps, os.getpid() if R.is_agent_timeout(rec["row"]["status"]) else None


def _worker_init(parent_pid: int) -> None:
    worker_guard(parent_pid)
    single_thread()


@contextlib.contextmanager
def _thread_env() -> Iterator[None]:
    """Set ``THREAD_ENV`` in this process while worker processes are spawned, then restore."""
    env = thread_vars()
    old = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try:
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


# ------------------------------------------------------------------ backends

Done = Callable[[dict, "np.ndarray | None"], None]


def _run_inline(tasks: Sequence[EpisodeTask], done: Done, agent_object: object | None = None) -> None:
    for t in tasks:
        done(*run_task(t, agent_object))


def _run_local(tasks: Sequence[EpisodeTask], workers: int, done: Done) -> None:
    """At most ``workers`` episodes in flight. When a worker process dies (segfault, OOM kill)
    the episodes then in flight are recorded as simulation errors and a fresh pool runs the rest.
    A worker whose episode was ended by the agent-call limit still runs the hung call in a thread:
    once its record is in, the pool's workers are killed, the episodes then in flight on the others
    are put back (they are deterministic: running them again gives the same rows) and a fresh pool
    goes on."""
    import multiprocessing as mp
    from concurrent.futures.process import BrokenProcessPool

    ctx = mp.get_context("spawn")
    queue = list(tasks)
    while queue:
        with (
            _thread_env(),
            ProcessPoolExecutor(
                max_workers=workers, mp_context=ctx, initializer=_worker_init, initargs=(os.getpid(),)
            ) as pool,
        ):
            inflight: dict = {}
            try:
                while queue or inflight:
                    while queue and len(inflight) < workers:
                        t = queue.pop(0)
                        inflight[pool.submit(_pool_task, t)] = t
                    finished, _ = wait(inflight, return_when=FIRST_COMPLETED)
                    broken, hung = False, []
                    for fut in finished:
                        t = inflight.pop(fut)
                        try:
                            rec, steps, hung_pid = fut.result()
                        except BrokenProcessPool:
                            broken = True
                            rec, steps, hung_pid = _lost(t, "the worker process died (crash or kill)"), None, None
                        done(rec, steps)
                        if hung_pid is not None:
                            hung.append(hung_pid)
                    if hung and not broken:
                        # every worker goes, not the hung one alone: one killed by itself may hold the
                        # pool's queue lock (it waits for its next task), and the others would wait on
                        # it for ever; the pool then breaks, as when a worker dies
                        for proc in list(getattr(pool, "_processes", {}).values()):
                            with contextlib.suppress(OSError):
                                proc.kill()
                        for pid in hung:
                            with contextlib.suppress(ProcessLookupError):
                                os.kill(pid, signal.SIGKILL)
                        queue[:0] = list(inflight.values())
                        inflight.clear()
                        log.warning("an agent call overran its limit: the worker processes are ended; %d episodes "
                                    "left for a fresh pool", len(queue))  # fmt: skip
                        break
                    if broken:
                        for t in inflight.values():
                            done(_lost(t, "the worker process died (crash or kill)"), None)
                        inflight.clear()
                        log.warning("a worker process died; %d episodes left for a fresh pool", len(queue))
                        break
            except BaseException:  # a signal or an error: the run stops now, not after its episodes in flight
                end_pool(pool)
                raise


def check_reachable(address: str, timeout_s: float = 5.0) -> None:
    """A TCP connection to a ``--ray-address`` of the form ``[ray://]HOST:PORT`` within
    ``timeout_s``, else a one-line error (``ray.init`` waits for an unreachable head for ever)."""
    import socket

    host, sep, port = address.removeprefix("ray://").rpartition(":")
    if not sep or not port.isdigit():
        return  # "auto" and other forms Ray resolves itself
    try:
        socket.create_connection((host, int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise SumodriveError(f"--ray-address {address}: cannot reach it ({exc.strerror or exc}); start the Ray head "
                             "there or leave --ray-address out for a local cluster") from None  # fmt: skip


def run_ray_tasks(fn: Callable, items: Sequence, on_result: Callable, workers: int, address: str | None = None,
                  num_cpus: float = 1.0, num_gpus: float = 0.0, env_vars: dict | None = None,
                  on_lost: Callable | None = None) -> None:  # fmt: skip
    """``fn(item)`` for each of ``items`` as a Ray task (``num_cpus`` / ``num_gpus`` each, never
    retried) on a local ``ray.init()`` of ``workers`` CPUs or on the cluster at ``address``;
    ``on_result(item, result)`` in this process as each one finishes. A task whose process died or
    that Ray failed calls ``on_lost(item, exc)`` (None: the error is raised). A local cluster
    started here is shut down at the end; the tasks still pending when this raises are cancelled.
    The episode backend of ``evaluate`` and the cells of ``sumodrive study`` run on it."""
    try:
        import ray
    except ImportError:
        raise SumodriveError("--backend ray needs the 'ray' package: pip install 'ray[default]'") from None
    started = not ray.is_initialized()
    if started:
        kwargs = {"include_dashboard": False, "log_to_driver": False, "runtime_env": {"env_vars": dict(env_vars or {})}}
        if address:
            ray.init(address=address, **kwargs)
        else:
            ray.init(num_cpus=max(workers, 1), **kwargs)
    # Ray hides the GPUs from a task that asks for none (CUDA_VISIBLE_DEVICES=""); a CUDA policy
    # asks for its share of one
    remote = ray.remote(num_cpus=num_cpus, num_gpus=num_gpus, max_retries=0)(fn)
    refs = {remote.remote(item): item for item in items}
    pending = list(refs)
    try:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            item = refs[ready[0]]
            try:
                result = ray.get(ready[0])
            except Exception as exc:  # the task's process died or Ray failed it
                if on_lost is None:
                    raise
                on_lost(item, exc)
                continue
            on_result(item, result)
    except BaseException:
        for ref in pending:
            ray.cancel(ref, force=True)
        raise
    finally:
        if started:
            ray.shutdown()


def _run_ray(tasks: Sequence[EpisodeTask], workers: int, address: str | None, done: Done, gpus: float = 0.0) -> None:
    def lost(t: EpisodeTask, exc: Exception) -> None:
        done(_lost(t, f"Ray task failed ({type(exc).__name__}: {' '.join(str(exc).split())[:300]})"), None)

    run_ray_tasks(run_task, tasks, lambda t, result: done(*result), workers, address, num_gpus=gpus,
                  env_vars=dict(THREAD_ENV), on_lost=lost)  # fmt: skip


def _lost(task: EpisodeTask, message: str) -> dict:
    suite = load_suite(task.suite_path)
    return R.failed_record(suite.name, task.key, agent_identity(task.agent)["name"],
                           f"{R.SIMULATION_ERROR}: {message}", task.scoring,
                           _route_length(suite, task.key.route_id), 0.0)  # fmt: skip


# ------------------------------------------------------------------ manifest


def detection_settings(suite: Suite, scoring: str) -> dict:
    """The detection parameters fixed when a run is made (rescoring does not change them): the
    scoring profile's, with the suite's timeout rule and protocol."""
    return get_profile(scoring).detection(suite.protocol, suite.timeout)


def build_manifest(
    cfg: RunConfig, suite: Suite, agent: dict, keys: Sequence[EpisodeKey], device: str | None = None
) -> dict:
    """``device``: where a checkpoint agent's network runs (None: the agent is no checkpoint)."""
    return {
        "manifest_version": MANIFEST_VERSION,
        "suite": {"name": suite.name, "path": str(suite.path), "sha256": suite.sha256, "town": suite.town,
                  "density": suite.density, "protocol": suite.protocol},
        "agent": agent,
        "scoring": cfg.scoring,
        "seeds": sorted({k.seed for k in keys}),
        "routes": sorted({k.route_id for k in keys}),
        "weathers": list(dict.fromkeys(k.weather for k in keys)),
        "n_planned": len(keys),
        "backend": cfg.backend,
        "workers": cfg.workers,
        "device": device,
        "devices": [device] if device is not None else [],
        "command": cfg.command,
        "agent_timeout_s": cfg.agent_timeout_s,
        "detection": detection_settings(suite, cfg.scoring),
        "versions": {
            "sumodrive": package_version("sumodrive"),
            "sumo": package_version("libsumo") or package_version("eclipse-sumo"),
            "python": sys.version.split()[0],
            "numpy": package_version("numpy"),
            "pandas": package_version("pandas"),
            "torch": package_version("torch"),
            "ray": package_version("ray"),
        },
        "git": git_state(),
        "created_unix_s": time.time(),
    }  # fmt: skip


def _check_manifest(folder: Path, new: dict) -> dict:
    """Refuse a folder holding another suite file, agent or scoring; returns the manifest to write
    (the selection is the union of both runs)."""
    if not (folder / "manifest.json").exists():
        return new
    from sumodrive.harness.runs.schemas import read_manifest

    old = read_manifest(folder)
    if old["suite"]["sha256"] != new["suite"]["sha256"]:
        raise SumodriveError(
            f"{folder} holds a run of suite file {old['suite']['path']} (sha256 {old['suite']['sha256'][:12]}), but "
            f"{new['suite']['path']} has sha256 {new['suite']['sha256'][:12]}: the suite changed; use another --out "
            "or delete that folder"
        )
    ident = ("kind", "name", "sha256")
    if tuple(old["agent"].get(k) for k in ident) != tuple(new["agent"].get(k) for k in ident):
        raise SumodriveError(
            f"{folder} holds a run of agent {old['agent']['spec']!r}{_sha(old['agent'])}, not "
            f"{new['agent']['spec']!r}{_sha(new['agent'])}; use another --out or delete that folder"
        )
    rules_old, rules_new = old["agent"].get("sensor_rules"), new["agent"].get("sensor_rules")
    if rules_old is not None and rules_new is not None and rules_old != rules_new:
        said, fix = ("with", "without") if rules_old else ("without", "with")
        raise SumodriveError(f"{folder} holds a run made {said} the Leaderboard's sensor rules; run {fix} "
                             "--no-sensor-rules, or use another --out")  # fmt: skip
    if old["scoring"] != new["scoring"]:
        raise SumodriveError(
            f"{folder} was scored with {old['scoring']}, not {new['scoring']}; use `sumodrive rescore {folder} "
            f"--scoring {new['scoring']}` or another --out"
        )
    merged = dict(new)
    merged["seeds"] = sorted(set(old["seeds"]) | set(new["seeds"]))
    merged["routes"] = sorted(set(old["routes"]) | set(new["routes"]))
    merged["weathers"] = list(dict.fromkeys([*old["weathers"], *new["weathers"]]))
    old_devices = old.get("devices")
    if old_devices is None:  # before the field
        old_devices = ["cpu"] if old["agent"].get("kind") == "checkpoint" else []
    merged["devices"] = list(dict.fromkeys([*old_devices, *new["devices"]]))
    if new["device"] is not None and old_devices and new["device"] not in old_devices:
        log.warning("%s: resuming on %s a run made on %s (the device is recorded in manifest.json)", folder,
                    new["device"], ", ".join(old_devices))  # fmt: skip
    merged["created_unix_s"] = old.get("created_unix_s", new["created_unix_s"])
    merged["resumed_by"] = [*old.get("resumed_by", []), new["command"]] if old["command"] != new["command"] else \
        old.get("resumed_by", [])  # fmt: skip
    return merged


def _sha(agent: dict) -> str:
    return f" (sha256 {agent['sha256'][:12]})" if agent.get("sha256") else ""


# ------------------------------------------------------------------ evaluate


def evaluate(cfg: RunConfig) -> RunReport:
    """Run (or resume) an evaluation and write its folder; see the module docstring."""
    if cfg.backend not in BACKENDS:
        raise SumodriveError(f"--backend must be one of {', '.join(BACKENDS)}; got {cfg.backend!r}")
    if cfg.backend == "ray" and cfg.ray_address:
        check_reachable(cfg.ray_address)
    if cfg.workers < 0 or (cfg.workers == 0 and cfg.backend != "local"):
        raise SumodriveError(f"--workers must be >= 1 (0 = in this process, local backend); got {cfg.workers}")
    limit = cfg.agent_timeout_s
    if isinstance(limit, bool) or not isinstance(limit, (int, float)) or not (math.isfinite(limit) and limit >= 0):
        raise SumodriveError(f"--agent-timeout must be a number of seconds > 0 (0: no limit); got {limit!r}")
    get_profile(cfg.scoring)  # a SumodriveError naming the valid versions
    obj = cfg.agent if is_agent_object(cfg.agent) else None
    if obj is not None and (cfg.workers != 0 or cfg.backend != "local"):
        raise SumodriveError(f"an agent object ({type(obj).__name__}) drives in this process: use workers=0, "
                             "or give a checkpoint path or a 'pkg.module:Class' spec for worker processes")  # fmt: skip
    if obj is not None:
        from sumodrive.harness.agents.base import check_agent

        check_agent(obj)
    suite = load_suite(cfg.suite)
    from sumodrive.harness.maps.mapinfo import check_suite_routes

    check_suite_routes(suite)
    agent = agent_identity(cfg.agent)
    from sumodrive.harness.runs.agents import check_device

    check_device(cfg.device)
    keys = plan(suite, cfg.seeds, cfg.routes, cfg.weathers)
    if agent["kind"] == "leaderboard":
        # its sensors() as the Leaderboard reads them: built for the first route (plan before setup
        # under 2.x), in a throw-away process; fails early, one line, on a bad file or sensors
        from sumodrive.harness.runs.agents import probe_leaderboard_agent

        first = keys[0]
        lb = probe_leaderboard_agent(cfg.agent, str(suite.path), first.route_id, first.weather, first.seed,
                                     cfg.scoring, cfg.sensor_rules)  # fmt: skip
        agent = {**agent, "leaderboard": lb.style, "track": lb.track, "sensor_rules": bool(cfg.sensor_rules)}
        device, icons, weather_blind = None, list(lb.icons), False
    else:
        device, icons, weather_blind = _probe_agent(cfg)
    out = prepare_out(cfg.out if cfg.out is not None else default_out(suite, agent), RUN)
    from sumodrive.harness.core.lock import folder_lock

    with folder_lock(out):  # one writer per run folder
        return _evaluate_in(out, cfg, suite, agent, keys, device, icons, weather_blind)


def _probe_agent(cfg: RunConfig) -> tuple[str | None, list[str], bool]:
    """(the device a checkpoint agent's network runs on, resolved once here, or None; the agent's
    Leaderboard sensor icons; whether it is weather-blind), from an agent built in this process;
    fails early, with the CLI's message, on a bad --agent or a --device this machine lacks."""
    from sumodrive.harness.agents.base import AgentError, close_agent
    from sumodrive.harness.eval.loop import agent_sensors
    from sumodrive.harness.runs.agents import resolve_agent

    obj = cfg.agent if is_agent_object(cfg.agent) else None  # the caller's: used as it is, never closed here
    probe = obj if obj is not None else resolve_agent(cfg.agent, device=cfg.device)
    device = str(getattr(probe, "device", "cpu")) if agent_identity(cfg.agent)["kind"] == "checkpoint" else None
    try:
        probe_sensors = agent_sensors(probe)
    except AgentError as exc:
        raise SumodriveError(f"--agent {agent_identity(cfg.agent)['spec']}: {exc}; fix the agent's sensors()") from None
    finally:
        if obj is None:
            close_agent(probe, quiet=True)
    icons = sensor_icons(len(probe_sensors.cameras), probe_sensors.privileged)
    weather_blind = bool(getattr(probe, "weather_independent", False)) and not probe_sensors.cameras
    return device, icons, weather_blind


def _evaluate_in(out: Path, cfg: RunConfig, suite: Suite, agent: dict, keys: Sequence[EpisodeKey], device: str | None,
                 icons: list, weather_blind: bool) -> RunReport:  # fmt: skip
    """``evaluate`` once the run folder ``out`` is locked."""
    manifest = _check_manifest(out, build_manifest(cfg, suite, agent, keys, device))
    R.atomic_write_json(out / "manifest.json", manifest)

    for stale in [*out.glob(".*.tmp"), *out.glob("*/.*.tmp")]:  # left by a killed run
        stale.unlink(missing_ok=True)
    journal = R.Journal(out)
    records = journal.load()
    order = weather_order(suite, manifest["weathers"])
    todo = [k for k in keys if k not in records or R.is_error_status(records[k]["row"]["status"])]
    # a recorded episode that drove but whose step log is gone runs again to rebuild it
    lacking = {k for k in keys if k not in todo and not journal.steps_path(k).exists() and _drove(records[k])}
    skipped = tuple(k for k in keys if k not in todo and k not in lacking)
    if skipped:
        log.info("resuming %s: %d of %d episodes already recorded", out, len(skipped), len(keys))
    others = sorted(k for k, r in records.items() if k not in keys and _drove(r) and not journal.steps_path(k).exists())
    if others:
        log.warning("%s: %d recorded episode(s) outside this command's selection have no step log (%s): run evaluate "
                    "with their routes, weathers and seeds to rebuild them", out, len(others),
                    ", ".join(map(str, others[:6])) + (" ..." if len(others) > 6 else ""))  # fmt: skip
    total = len({*records, *keys})
    seeds = sorted({k.seed for k in (*records, *keys)})

    def tables():
        return R.write_tables(out, records.values(), order, total, icons, seeds)

    # an agent that sees no camera and ignores the weather drives the same episode in every
    # weather (weather only enters the renderer): one run per (route, seed), recorded for each
    def drive(k: EpisodeKey) -> tuple:
        """The episodes that share one drive have the same value."""
        return (k.route_id, k.seed) if weather_blind else (k.route_id, k.seed, k.weather)

    copies: dict[tuple, list[EpisodeKey]] = {}
    for k in keys:
        if k in todo or k in lacking:
            copies.setdefault(drive(k), []).append(k)
    spec = agent["spec"] if is_agent_object(cfg.agent) else cfg.agent
    tasks = [EpisodeTask(str(suite.path), ks[0], spec, cfg.scoring, device or "cpu", float(cfg.agent_timeout_s),
                         bool(cfg.sensor_rules)) for ks in copies.values()]  # fmt: skip
    ran: list[EpisodeKey] = []
    rebuilt: list[EpisodeKey] = []
    bar = _progress(len(keys), len(skipped), cfg.progress)

    def done(rec: dict, steps: np.ndarray | None) -> None:
        key = R.record_key(rec)
        same = copies.get(drive(key), [key])
        for k in same:
            r = rec if k == key else {**rec, "row": {**rec["row"], "weather": k.weather}}
            if k in lacking:  # the record stays; the re-run gives its step log if it drove the same
                if _rebuild_log(journal, k, records[k], r, steps):
                    rebuilt.append(k)
                continue
            journal.add(r, steps)
            records[k] = r
            ran.append(k)
        tables()
        _advance(bar, records, keys, step=len(same))

    _advance(bar, records, keys, step=0)
    try:
        if not tasks:
            tables()
        elif cfg.backend == "ray":
            cuda = (device or "cpu").startswith("cuda")
            if cuda:  # Ray picks the GPU of each task and shows it as cuda:0
                tasks = [dataclasses.replace(t, device="cuda") for t in tasks]
            _run_ray(tasks, cfg.workers, cfg.ray_address, done, gpus=1.0 / max(cfg.workers, 1) if cuda else 0.0)
        elif cfg.workers == 0:
            _run_inline(tasks, done, cfg.agent if is_agent_object(cfg.agent) else None)
        else:
            _run_local(tasks, min(cfg.workers, len(tasks)), done)
    finally:
        if bar is not None:
            bar.close()
    summary = tables()
    timeouts = tuple(k for k in sorted(records) if R.is_agent_timeout(records[k]["row"]["status"]))
    manifest["agent_timeouts"] = [str(k) for k in timeouts]  # the run's episodes ended by the agent-call limit
    R.atomic_write_json(out / "manifest.json", manifest)
    failed = tuple((k, records[k]["row"]["status"]) for k in keys if R.is_error_status(records[k]["row"]["status"]))
    no_log = tuple(k for k in sorted(records) if _drove(records[k]) and not journal.steps_path(k).exists())
    return RunReport(out, tuple(keys), tuple(ran), skipped, failed, R.episodes_frame(records.values(), order), summary,
                     tuple(rebuilt), tuple(k for k in timeouts if k in set(keys)), no_log)  # fmt: skip


def _drove(record: dict) -> bool:
    """A record of an episode that was driven (and so has a step log): not an error."""
    return not R.is_error_status(str(record["row"]["status"]))


def _rebuild_log(journal: R.Journal, key: EpisodeKey, old: dict, new: dict, steps: np.ndarray | None) -> bool:
    """Write the step log of recorded episode ``key`` from its re-run ``new`` when that drove the
    recorded trajectory; otherwise keep the record as it is, still without a log, and say why."""
    then, now = old["row"]["trajectory_sha256"], new["row"]["trajectory_sha256"]
    if steps is not None and now == then:
        journal.add_steps(key, steps)
        log.info("episode %s: its missing step log is rebuilt", key)
        return True
    why = new["row"]["status"] if steps is None else f"trajectory_sha256 {now[:12]}, recorded {then[:12]}"
    log.warning("episode %s has no step log and its re-run did not drive the recorded trajectory (%s; a code "
                "change?): the record is kept, without a step log", key, why)  # fmt: skip
    return False


def _progress(total: int, initial: int, enabled: bool):
    if not enabled:
        return None
    from sumodrive.harness.core.progress import progress_bar

    return progress_bar(total, "episodes", "ep", initial=initial)


def _advance(bar, records: dict, keys: Sequence[EpisodeKey], step: int = 1) -> None:
    if bar is None:
        return
    rows = [records[k]["row"] for k in keys if k in records]
    failed = sum(R.is_error_status(r["status"]) for r in rows)
    sr = 100.0 * float(np.mean([r["success"] for r in rows])) if rows else 0.0
    ds = float(np.mean([r["driving_score"] for r in rows])) if rows else 0.0
    bar.set_postfix_str(f"failed={failed} SR={sr:.1f} DS={ds:.1f}", refresh=False)
    bar.update(step)
