"""Replay one recorded episode from its seed: check it is bit-identical, film it, export it as FCD.

``replay(run_dir, key)`` reads the run's manifest (suite file, agent, scoring), runs the episode
again through ``harness.eval.episode.run_episode`` and compares the trajectory with the recorded one:
the ``trajectory_sha256`` of ``episodes.csv`` and the step log ``steps/<tag>.csv.gz``.

To see every step, the agent is wrapped in ``CaptureAgent``: it asks for ground truth
(privileged observations carry the snapshot and the ego's pose), hands the wrapped agent exactly
the observation it would have had, and keeps (snapshot, ego pose, command, control) per step.
Asking for ground truth only reads SUMO, so the episode is unchanged — ``--check`` proves it.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Control, Observation, Sensors
from sumodrive.harness.runs import results as R
from sumodrive.harness.runs.results import EpisodeKey

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StepCapture:
    """What the agent saw and did at one step: ``time_s`` [s], the ``snapshot``, the ego pose
    (``x_m``, ``y_m``, ``heading_rad``) and ``speed_mps`` before acting, ``command``, ``control``."""

    step: int
    time_s: float
    snapshot: object
    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float
    command: int
    control: Control


class CaptureAgent:
    """Wraps an agent, records every step (see the module docstring)."""

    def __init__(self, agent) -> None:
        from sumodrive.harness.agents.base import agent_name

        self.agent = agent
        self.name = agent_name(agent)
        self._inner = agent.sensors()
        self.steps: list[StepCapture] = []
        self.info = None

    def sensors(self) -> Sensors:
        return Sensors(self._inner.cameras, self._inner.modalities, True)

    def reset(self, info) -> None:
        self.info = info
        self.steps = []
        self.agent.reset(info)

    def act(self, obs: Observation) -> Control:
        inner = obs if self._inner.privileged else Observation(obs.time_s, obs.speed_mps, obs.command, obs.frames)
        control = self.agent.act(inner)
        e = obs.ego
        self.steps.append(StepCapture(len(self.steps), obs.time_s, obs.snapshot, e.x_m, e.y_m, e.heading_rad,
                                      obs.speed_mps, obs.command, control))  # fmt: skip
        return control


@dataclass(frozen=True)
class ReplayResult:
    key: EpisodeKey
    status: str
    steps: int
    recorded_sha256: str
    replayed_sha256: str
    log_sha256: str | None  # hash of the trajectory in the step log file (None: no log)
    log_mismatch_step: int | None  # first step where the log differs from the replay
    code_note: str = ""  # set when the git commit (or dirty state), or the policy's device, differs from the run's
    device: str = "cpu"  # where the replay's policy ran
    log_missing: Path | None = None  # the step log of an episode that drove, when it is not on disk
    agent_timeout: bool = False  # the recorded episode was ended by the agent-call limit

    @property
    def matches(self) -> bool:
        """The replay equals what was recorded of it: the trajectory hash of ``episodes.csv`` and,
        where the step log is on disk, that log step by step (without one, the hash alone)."""
        return (
            self.recorded_sha256 == self.replayed_sha256
            and self.log_sha256 in (None, self.replayed_sha256)
            and self.log_mismatch_step is None
        )


def read_manifest(run_dir: Path, schema=None) -> dict:
    """The run's ``manifest.json``, checked against ``schema`` (default: the whole
    ``harness.runs.schemas.RunManifest``); one line naming the field when it is damaged."""
    from sumodrive.harness.runs import schemas

    path = Path(run_dir) / "manifest.json"
    if not path.exists():
        raise SumodriveError(f"{run_dir} is not a run folder (no manifest.json); pass the --out of an evaluate run")
    return schemas.read_manifest(run_dir, schema or schemas.RunManifest,
                                 fix="repair it (docs/results.md lists its keys)")  # fmt: skip


def run_file(recorded: str, sha256: str) -> Path | None:
    """The file a run used, found by its sha256: at its recorded path, else, for a run folder
    that moved with the repository (the committed ``results/``), at the same path relative to
    this checkout or the working folder (the longest tail of the recorded path that exists there)."""
    import hashlib

    def same(p: Path) -> bool:
        return p.is_file() and hashlib.sha256(p.read_bytes()).hexdigest() == sha256

    path = Path(recorded)
    if same(path):
        return path
    roots = (Path(__file__).resolve().parents[2], Path.cwd())
    for i in range(1, len(path.parts)):
        tail = Path(*path.parts[i:])
        for root in roots:
            if same(root / tail):
                return root / tail
    return None


def replay(
    run_dir: Path,
    key: EpisodeKey,
    video: str | Path | None = None,
    fcd: str | Path | None = None,
    fps: float = 10.0,
    scale: float = 0.5,
    device: str | None = None,
    progress: bool = False,
) -> ReplayResult:
    """Re-run episode ``key`` of ``run_dir``; optionally write an MP4 and an FCD XML of it.

    ``device``: where a checkpoint agent's network runs (``cpu``, ``cuda``, ``cuda:N``, ``auto``);
    None = the run's own (its manifest's ``device``; ``cpu`` for runs that predate the field),
    the one that can give a bit-identical trajectory. ``progress``: bars of the episode's steps
    and of the video's frames on stderr."""
    from sumodrive.harness.agents.base import close_agent
    from sumodrive.harness.core.config import STEP_S, load_suite
    from sumodrive.harness.core.progress import progress_bar
    from sumodrive.harness.core.threads import single_thread
    from sumodrive.harness.eval.episode import prepare_episode, run_episode, trajectory_sha256
    from sumodrive.harness.eval.loop import agent_prepare, agent_sensors, needs_prepare
    from sumodrive.harness.runs.agents import check_device, resolve_agent
    from sumodrive.render.renderer import renderer_for

    run_dir = Path(run_dir)
    if device is not None:
        check_device(device)
    manifest = read_manifest(run_dir)
    suite_path = run_file(manifest["suite"]["path"], manifest["suite"]["sha256"])
    if suite_path is None:
        raise SumodriveError(f"suite file {manifest['suite']['path']} changed since the run (sha256 differs) or is "
                             "gone; it cannot be replayed")  # fmt: skip
    suite = load_suite(suite_path)
    episodes = R.read_episodes(run_dir)
    row = episodes[
        (episodes.route_id == key.route_id) & (episodes.weather == key.weather) & (episodes.seed == key.seed)
    ]
    if row.empty:
        known = ", ".join(f"{r.route_id}:{r.weather}:{r.seed}" for r in episodes.itertuples())
        raise SumodriveError(f"no episode {key} in {run_dir}/episodes.csv; recorded: {known}")
    recorded = str(row.iloc[0]["trajectory_sha256"])
    timed_out = R.is_agent_timeout(str(row.iloc[0]["status"]))
    agent_spec = manifest["agent"]["spec"]
    if manifest["agent"].get("sha256"):
        agent_file = Path(manifest["agent"].get("file") or agent_spec)
        found = run_file(str(agent_file), manifest["agent"]["sha256"])
        if found is None:
            what = "agent file" if manifest["agent"].get("kind") == "leaderboard" else "checkpoint"
            raise SumodriveError(f"{what} {agent_file} changed since the run (sha256 differs or it is gone)")
        if found != agent_file:  # the run folder moved with the checkout: the same file there
            agent_spec = agent_spec.replace(str(agent_file), str(found)) if manifest["agent"].get("kind") == \
                "leaderboard" else str(found)  # fmt: skip
    single_thread()
    recorded_device = manifest.get("device") or "cpu"
    try:
        # a Leaderboard agent's sensors held to the rules as in the run (runs before the option had none)
        agent = resolve_agent(agent_spec, device=recorded_device if device is None else device,
                              sensor_rules=bool(manifest["agent"].get("sensor_rules", False)))  # fmt: skip
    except SumodriveError as exc:
        if device is not None or recorded_device == "cpu" or "CUDA" not in str(exc):
            raise
        raise SumodriveError(
            f"{run_dir} was run on {recorded_device}, where it replays by default, but {exc}; pass --device cpu "
            "to replay it on the CPU (the trajectory then need not be bit-identical)"
        ) from None
    replay_device = str(getattr(agent, "device", recorded_device)) if manifest["agent"].get("kind") == "checkpoint" \
        else recorded_device  # fmt: skip
    from sumodrive.harness.agents.base import DEFAULT_AGENT_TIMEOUT_S, AgentError, AgentTimeout

    limit = manifest.get("agent_timeout_s", DEFAULT_AGENT_TIMEOUT_S) or None  # the run's; 0: none
    capture = None
    try:
        if needs_prepare(agent):  # built per episode (a Leaderboard agent): for this route, before its sensors
            agent_prepare(agent, prepare_episode(suite, key.route_id, key.weather, key.seed, manifest["scoring"])
                          .episode.info)  # fmt: skip
        capture = CaptureAgent(agent) if (video or fcd) else None
        driver = capture or agent
        renderer = renderer_for(suite.town) if agent_sensors(agent).cameras else None
        with progress_bar(int(row.iloc[0]["steps"]) or None, f"replay {key}", "step", progress) as bar:
            result = run_episode(suite, key.route_id, key.weather, key.seed, driver, scoring=manifest["scoring"],
                                 renderer=renderer, on_step=lambda _step: bar.update(),
                                 agent_timeout_s=limit)  # fmt: skip
        close_agent(agent)
    except Exception as exc:  # an errored episode replays as the same error (and films up to it)
        if not isinstance(exc, AgentTimeout):  # a hung call may still hold the agent: leave it
            close_agent(agent, quiet=True)
        kind = R.AGENT_TIMEOUT if isinstance(exc, AgentTimeout) else R.AGENT_ERROR if isinstance(exc, AgentError) \
            else R.SIMULATION_ERROR  # fmt: skip
        status, n_steps, replayed, events = f"{kind}: {' '.join(str(exc).split())}", 0, "", ()
        log_sha, mismatch, log_missing = None, None, None
    else:
        status, n_steps, replayed, events = result.status, result.steps, result.trajectory_sha256, result.events
        steps_path = R.Journal(run_dir).steps_path(key)
        log_sha, mismatch = _compare_log(steps_path, result.log, trajectory_sha256)
        log_missing = None if steps_path.exists() or R.is_error_status(str(row.iloc[0]["status"])) else steps_path
    if video and capture is not None and capture.steps:
        from sumodrive.harness.runs.video import write_replay_video

        with progress_bar(len(capture.steps), "video", "step", progress) as bar:
            write_replay_video(video, suite, key, capture.steps, events, capture.info.route_xy, fps=fps, scale=scale,
                               step_s=STEP_S, on_step=bar.update)  # fmt: skip
    if fcd:
        write_fcd(fcd, capture.steps if capture is not None else [])
    note = "; ".join(n for n in (_code_note(manifest), _device_note(manifest, replay_device)) if n)
    return ReplayResult(key, status, n_steps, recorded, replayed, log_sha, mismatch, note, replay_device, log_missing,
                        timed_out)  # fmt: skip


def _device_note(manifest: dict, device: str) -> str:
    """Set when the policy ran (or may have run) on another device than this replay's."""
    if manifest["agent"].get("kind") != "checkpoint":
        return ""
    used = manifest.get("devices") or ["cpu"]
    if used == [device]:
        return ""
    return f"the run's policy ran on {', '.join(used)}, this replay's on {device}: a mismatch may come from the device"


def _code_note(manifest: dict) -> str:
    from sumodrive.harness.core.versions import git_state

    then, now = manifest.get("git", {}), git_state()
    if not then.get("commit") or not now.get("commit"):
        return ""
    if then["commit"] != now["commit"] or then.get("dirty") or now.get("dirty"):
        return (f"the run was made at commit {then['commit'][:10]}{' (modified)' if then.get('dirty') else ''}, "
                f"the code is now at {now['commit'][:10]}{' (modified)' if now.get('dirty') else ''}: "
                "a mismatch may come from a code change")  # fmt: skip
    return ""


def _compare_log(path: Path, steplog, hash_fn) -> tuple[str | None, int | None]:
    if not path.exists():
        return None, None
    frame = R.read_steps(path)
    traj = frame[["x_m", "y_m", "heading_rad", "speed_mps"]].to_numpy(np.float64)
    replayed = steplog.trajectory()
    if traj.shape != replayed.shape:
        return hash_fn(traj), min(len(traj), len(replayed))
    diff = np.nonzero(np.any(traj != replayed, axis=1))[0]
    return hash_fn(traj), (int(diff[0]) if len(diff) else None)


# ------------------------------------------------------------------ FCD export


def sumo_angle_deg(heading_rad: float) -> float:
    """SUMO's angle: degrees clockwise from north, from a heading (radians CCW from east)."""
    return round((90.0 - math.degrees(heading_rad)) % 360.0, 2) % 360.0


def write_fcd(path: str | Path, steps: list[StepCapture]) -> None:
    """SUMO floating-car-data XML: one ``<timestep>`` per step with the ego, every vehicle and
    every person. Vehicle ``x``/``y`` are the front bumper's centre (SUMO's convention), persons'
    their centre; ``angle`` in SUMO degrees; ``speed`` m/s.

    Written from the snapshots rather than by SUMO's own ``--fcd-output``: SUMO writes the same
    vehicle records, the ego's included (``benchmarks/fcd_compare.py``; a test checks it), but it
    does not know the scripted actors of a route's scenarios, and its persons are its own, where
    the snapshots keep people on their walking areas and give a jammed walker the speed it really
    moves at: this file holds what was rendered and collided with."""
    from sumodrive.harness.sim.world import EGO_LENGTH_M

    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">']  # fmt: skip
    for s in steps:
        lines.append(f'    <timestep time="{s.time_s:.2f}">')
        fx = s.x_m + math.cos(s.heading_rad) * EGO_LENGTH_M / 2
        fy = s.y_m + math.sin(s.heading_rad) * EGO_LENGTH_M / 2
        lines.append(f'        <vehicle id="ego" x="{fx:.2f}" y="{fy:.2f}" angle="{sumo_angle_deg(s.heading_rad):.2f}" '
                     f'type="ego" speed="{s.speed_mps:.2f}"/>')  # fmt: skip
        snap = s.snapshot
        for i, vid in enumerate(snap.vehicle_ids):
            h = float(snap.vehicle_heading[i])
            half = float(snap.vehicle_size[i, 0]) / 2
            x = float(snap.vehicle_xyz[i, 0]) + math.cos(h) * half
            y = float(snap.vehicle_xyz[i, 1]) + math.sin(h) * half
            lines.append(f'        <vehicle id={quoteattr(str(vid))} x="{x:.2f}" y="{y:.2f}" '
                         f'angle="{sumo_angle_deg(h):.2f}" type={quoteattr(str(snap.vehicle_types[i]))} '
                         f'speed="{float(snap.vehicle_speed[i]):.2f}"/>')  # fmt: skip
        for i, pid in enumerate(snap.pedestrian_ids):
            h = float(snap.pedestrian_heading[i])
            lines.append(f'        <person id={quoteattr(str(pid))} x="{float(snap.pedestrian_xyz[i, 0]):.2f}" '
                         f'y="{float(snap.pedestrian_xyz[i, 1]):.2f}" angle="{sumo_angle_deg(h):.2f}" '
                         f'type="pedestrian" speed="{float(snap.pedestrian_speed[i]):.2f}"/>')  # fmt: skip
        lines.append("    </timestep>")
    lines.append("</fcd-export>")
    R.atomic_write_text(Path(path), "\n".join(lines) + "\n")
