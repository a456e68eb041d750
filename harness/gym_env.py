"""A Gymnasium environment: the routes of a suite as episodes of the one closed loop, the caller
choosing each control. Importing this module registers it as ``sumodrive/Drive-v0``::

    import gymnasium as gym
    import sumodrive.harness.gym_env  # registers sumodrive/Drive-v0

    env = gym.make("sumodrive/Drive-v0", suite="quickstart")
    obs, info = env.reset(seed=0, options={"route": 1})

An episode is the episode ``run_episode(suite, route, weather, seed, ...)`` drives (the same world,
checks, scenarios and scores), stepped by ``harness.eval.loop.ClosedLoop`` with the caller's action
as the driver's control; the same seed and actions give the same trajectory, bit for bit.

* ``reset(seed=s, options={"route": r, "weather": w})``: the route is ``r``, else drawn from the
  env's seeded ``np_random`` (``np_random.integers(len(suite.routes))``); the weather is ``w``, else
  the env's ``weather``, else drawn next from ``np_random`` among the suite's weathers; the
  episode (traffic) seed is ``s``, or with no seed given the next draw
  ``np_random.integers(2**31 - 1)``. ``reset(seed=s)`` with a route and weather given is exactly
  ``run_episode``'s episode of that route and weather with seed ``s``. ``info`` names them.
* action: ``Box(-1, 1, (2,))`` float32 ``[steer, acceleration]``, the symmetric, normalised box
  Stable-Baselines3 asks for: ``steer`` is ``Control.steer`` (negative = left); ``acceleration``
  > 0 is the throttle, < 0 the brake (``Control(steer, max(a, 0), max(-a, 0))``: full brake
  -1 decelerates 8 m/s², full throttle +1 accelerates 3.5 m/s² at rest; 0 coasts). Values outside
  [-1, 1] are clipped, like every agent's control. An agent's ``Control`` with at most one pedal
  pressed (the expert's always) is the action ``[steer, throttle - brake]``, exactly.
* observation (``Dict``), what a non-privileged agent sees: ``"{camera}_{modality}"`` per camera
  of the rig and modality asked for — ``rgb`` (H, W, 3) uint8, ``seg`` (H, W) uint8 label ids,
  ``depth`` (H, W) float32 metres (1000 where nothing is hit) — ``speed`` (1,) float32 m/s, and
  ``command`` the route's command from 0 (``Discrete(n)``: 0 left, 1 right, 2 straight, 3 follow
  lane, 4/5 change lane left/right; n = 6 in multi-lane towns, else 4): the CIL++ command code
  the policy one-hot encodes (``model.cilpp.command_onehot``, 1..n) less one, so
  ``cilpp_code = obs["command"] + COMMAND_OFFSET``. Default rig: the project's three 60-degree
  cameras (left, central, right) at 96 x 96 px, the shipped policy's render size. The spaces are
  Stable-Baselines3's as they are: ``PPO("MultiInputPolicy", env)`` takes the env unwrapped (its
  ``CombinedExtractor`` runs a CNN on each ``rgb`` entry, which needs 36 x 36 px or more, and
  flattens the rest).
* reward: the change of the episode's running driving score, ``RC_t * IS_t - RC_(t-1) * IS_(t-1)``
  (RC in %, IS from the events so far under the scoring version, outside-lanes share included),
  so the return of an episode is its driving score (0-100). Driving on pays ``IS * dRC``; an
  infraction costs ``RC * dIS`` (a vehicle collision under lb1 multiplies IS by 0.6).
* ``terminated`` / ``truncated``: the episode's own termination rules (``harness.eval.checks``).
  The suite's route time limit (status ``Failed - Timeout``) and the env's ``max_steps`` (status
  ``Running``) truncate; the goal, agent blocked, route deviation and (NoCrash) a collision
  terminate.
* ``info`` every step: ``time_s``, the running ``route_completion`` (%), ``infraction_score``,
  ``driving_score`` and the ``events`` this step recorded (type names); at the episode's end also
  ``scores``: what ``run_episode`` returns for it (status, success, RC, IS, DS, the counts per
  event type, steps, trajectory_sha256, ...).

How SUMO runs (``sumo``): libsumo runs one simulation per process, inside it and fastest; TraCI
runs a SUMO process per env (the ``eclipse-sumo`` package's ``sumo`` binary, the same SUMO version,
driven over a localhost socket), any number per process. Both give the same episode bit for bit.
``sumo="auto"`` (the default) takes libsumo when no other simulation of this process holds it at
``reset``, else TraCI, so several envs in one process (``gymnasium.vector.SyncVectorEnv``,
``gym.make_vec(..., vectorization_mode="sync")``) just work; ``"libsumo"`` refuses to start beside
another libsumo simulation, ``"traci"`` always runs SUMO in a process of its own. ``info["sumo"]``
says which an episode got. An env's ``reset`` closes its previous episode's SUMO first and
``close()`` closes it. ``AsyncVectorEnv`` (``context="spawn"``) runs one env per process, libsumo in
each.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Sequence

import numpy as np

try:
    import gymnasium as gym
    from gymnasium import spaces
except ModuleNotFoundError as exc:  # an optional extra
    raise ModuleNotFoundError(
        "sumodrive.harness.gym_env needs Gymnasium: pip install 'sumodrive[gym]' (or pip install gymnasium)"
    ) from exc

from sumodrive.harness.core.config import STEP_S, Suite, get_weather, load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import MODALITIES, CameraSpec, Control, Sensors, default_rig
from sumodrive.harness.eval.episode import EpisodeResult, PreparedEpisode, Recorder, episode_result, prepare_episode
from sumodrive.harness.eval.loop import ClosedLoop
from sumodrive.harness.eval.profiles import get_profile
from sumodrive.harness.eval.scoring import STATUS_TIMEOUT, driving_score, infraction_score
from sumodrive.harness.maps.towns import layout
from sumodrive.harness.sim.dynamics import VehicleParams
from sumodrive.harness.sim.world import libsumo_busy, sumo_binary
from sumodrive.render.labels import NUM_LABELS
from sumodrive.render.shading import SKY_DEPTH_M

ENV_ID = "sumodrive/Drive-v0"
DEFAULT_IMAGE_SIZE_PX = 96  # [px] the shipped policy's render size (``model/policies/README.md``)
MAX_EPISODE_SEED = 2**31 - 1  # episode seeds drawn by a reset without a seed are below this
RESET_OPTIONS = ("route", "weather")
#: The statuses that end an episode by a time limit (truncated) rather than by its outcome.
TRUNCATING_STATUSES = (STATUS_TIMEOUT, "Running")
SUMO_CHOICES = ("auto", "libsumo", "traci")  # how an env runs SUMO (the module docstring)
COMMAND_OFFSET = 1  # the CIL++ command code is obs["command"] + COMMAND_OFFSET


class DriveEnv(gym.Env):
    """The suite's routes as Gymnasium episodes (see the module docstring).

    Args:
        suite: a suite name (``sumodrive suites``), a suite YAML path, or a ``Suite``.
        weather: every episode's weather; None: ``options["weather"]`` or a draw among the suite's.
        cameras: the rig (unique names); None: ``default_rig(image_size_px, image_size_px)``; ``()``:
            no cameras (speed and command only, nothing rendered).
        image_size_px: width and height of the default rig's cameras [px].
        modalities: what each camera gives, a subset of ``rgb``, ``seg``, ``depth``.
        max_steps: truncate an episode after this many 0.1 s steps (None: only the suite's rules end it).
        scoring: the scoring version of the checks, the scores and the reward (lb1 | lb2 | lb21).
        render_mode: None or ``"rgb_array"`` (the rig's RGB frames side by side).
        sumo: how each episode runs SUMO: ``auto`` (libsumo if this process's is free, else TraCI),
            ``libsumo`` or ``traci`` (a SUMO process per env); the same episode bit for bit.

    The constructor reads the suite (the spaces depend on its town) and validates the arguments;
    SUMO starts at ``reset``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": round(1.0 / STEP_S)}

    def __init__(
        self,
        suite: str | Suite = "quickstart",
        weather: str | None = None,
        cameras: Sequence[CameraSpec] | None = None,
        image_size_px: int = DEFAULT_IMAGE_SIZE_PX,
        modalities: Iterable[str] = ("rgb",),
        max_steps: int | None = None,
        scoring: str = "lb1",
        render_mode: str | None = None,
        sumo: str = "auto",
    ) -> None:
        self.suite = suite if isinstance(suite, Suite) else load_suite(suite)
        self.weather = None if weather is None else get_weather(weather).name
        self.cameras = _rig(cameras, image_size_px)
        self.modalities = _modalities(modalities)
        if max_steps is not None and (isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps < 1):
            raise SumodriveError(f"max_steps must be a positive integer or None; got {max_steps!r}")
        self.max_steps = max_steps
        self.scoring = get_profile(scoring).name
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise SumodriveError(f"render_mode must be None or 'rgb_array'; got {render_mode!r}")
        if render_mode == "rgb_array" and not (self.cameras and "rgb" in self.modalities):
            raise SumodriveError("render_mode='rgb_array' shows the rig's RGB frames: give cameras and 'rgb'")
        self.render_mode = render_mode
        if sumo not in SUMO_CHOICES:
            raise SumodriveError(f"sumo must be one of {', '.join(SUMO_CHOICES)}; got {sumo!r}")
        self.sumo = sumo
        self.n_commands = 6 if layout(self.suite.town).multi_lane else 4
        self.sensors = Sensors(cameras=self.cameras, modalities=self.modalities, privileged=False)
        self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)  # [steer, acceleration]
        self.observation_space = spaces.Dict(_observation_spaces(self.cameras, self.modalities, self.n_commands))
        self._run: PreparedEpisode | None = None
        self._loop: ClosedLoop | None = None
        self._recorder = Recorder()
        self._wall_start = 0.0
        self._ds = 0.0  # the running driving score after the last step
        self._obs: dict | None = None
        self.backend: str | None = None  # how the last episode ran SUMO (``info["sumo"]``); None before reset

    # ------------------------------------------------------------------ the Gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict]:
        """Start an episode (closing this env's previous one); see the module docstring for how the
        route, the weather and the episode seed are chosen."""
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = sorted(set(options) - set(RESET_OPTIONS))
        if unknown:
            raise SumodriveError(f"unknown reset option(s) {', '.join(map(repr, unknown))}; valid: route, weather")
        n_routes = len(self.suite.routes)
        route_id = options.get("route")
        if route_id is None:
            route_id = int(self.np_random.integers(n_routes))
        elif isinstance(route_id, bool) or not isinstance(route_id, int | np.integer) or not 0 <= route_id < n_routes:
            raise SumodriveError(f"options['route'] must be a route id 0..{n_routes - 1} of {self.suite.name}; "
                                 f"got {route_id!r}")  # fmt: skip
        weather = options.get("weather") or self.weather
        if weather is None:
            weather = self.suite.weathers[int(self.np_random.integers(len(self.suite.weathers)))]
        weather = get_weather(weather).name
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(MAX_EPISODE_SEED))

        self._end_episode()
        backend = self._backend()
        run = prepare_episode(self.suite, int(route_id), weather, episode_seed, self.scoring)
        loop = ClosedLoop(run.episode, run.checks, sensors=[self.sensors], scenarios=run.scenarios, backend=backend)
        self._wall_start = time.perf_counter()
        loop.start()
        self._run, self._loop, self._recorder, self._ds, self.backend = run, loop, Recorder(), 0.0, backend
        self._obs = self._observe()
        info = {
            "suite": self.suite.name,
            "route_id": run.route_id,
            "weather": weather,
            "seed": episode_seed,
            "route_length_m": float(run.episode.route.length_m),
            "timeout_s": float(run.checks.timeout_s),
            "sumo": backend,
        }
        return self._obs, info

    def step(self, action) -> tuple[dict, float, bool, bool, dict]:
        """Execute ``action`` for 0.1 s; returns (observation, reward, terminated, truncated, info)."""
        loop, run = self._require_episode()
        control = _control(action)
        checks = run.checks
        seen = len(checks.events)
        self._recorder.add(loop.step(control))
        events, rc = checks.final_events(loop.index * STEP_S, loop.ego)
        is_ = infraction_score(events, self.scoring)
        ds = driving_score(rc, is_)
        reward, self._ds = ds - self._ds, ds
        self._obs = self._observe()
        info: dict = {
            "time_s": loop.index * STEP_S,
            "route_completion": float(rc),
            "infraction_score": float(is_),
            "driving_score": float(ds),
            "events": tuple(e.type for e in checks.events[seen:]),
        }
        terminated = truncated = False
        if loop.done(self.max_steps):
            result = episode_result(run, "gym", loop.finish(), self._recorder, self._wall_start)
            self._end_episode()
            info["scores"] = episode_scores(result)
            truncated = result.status in TRUNCATING_STATUSES
            terminated = not truncated
        return self._obs, float(reward), terminated, truncated, info

    def render(self) -> np.ndarray | None:
        """``rgb_array``: the last observation's RGB frames side by side, in rig order (H, sum W, 3)."""
        if self.render_mode != "rgb_array" or self._obs is None:
            return None
        return np.concatenate([self._obs[f"{cam.name}_rgb"] for cam in self.cameras], axis=1)

    def close(self) -> None:
        """Close the running episode's SUMO, if any (idempotent)."""
        self._end_episode()
        super().close()

    # ------------------------------------------------------------------ helpers
    def _observe(self) -> dict:
        obs = self._loop.observe().observation(self.sensors)
        out = {f"{cam.name}_{m}": obs.frames[cam.name][m] for cam in self.cameras for m in self.modalities}
        out["speed"] = np.array([obs.speed_mps], np.float32)
        out["command"] = np.int64(obs.command - COMMAND_OFFSET)
        return out

    def _backend(self) -> str:
        """The SUMO backend of the next episode (``sumo``; ``auto``: libsumo while it is free)."""
        if self.sumo == "auto":
            if not libsumo_busy():
                return "libsumo"
            try:
                sumo_binary()
            except SumodriveError as exc:
                raise SumodriveError(
                    f"another simulation holds this process's libsumo, so this env runs SUMO over TraCI: {exc}; or "
                    "run one env per process (gymnasium's AsyncVectorEnv)"
                ) from exc
            return "traci"
        if self.sumo == "libsumo" and libsumo_busy():
            raise SumodriveError(
                "another simulation runs on libsumo in this process (libsumo runs one per process): make this env "
                "with sumo='traci' or sumo='auto' (the default), or run one env per process (gymnasium's "
                "AsyncVectorEnv)"
            )
        return self.sumo

    def _require_episode(self) -> tuple[ClosedLoop, PreparedEpisode]:
        if self._loop is None or self._loop.world is None:
            raise gym.error.ResetNeeded("no episode is running (not reset yet, or it ended): call reset()")
        return self._loop, self._run

    def _end_episode(self) -> None:
        """Close this env's episode (its SUMO), if one runs."""
        loop, self._loop = self._loop, None
        if loop is not None:
            loop.close()


def episode_scores(result: EpisodeResult) -> dict:
    """The ``info["scores"]`` of an ended episode: its result record without the step log and events."""
    return {
        "suite": result.suite,
        "route_id": result.route_id,
        "weather": result.weather,
        "seed": result.seed,
        "scoring": result.scoring,
        "status": result.status,
        "success": result.success,
        "route_completion": result.route_completion,
        "infraction_score": result.infraction_score,
        "driving_score": result.driving_score,
        "counts": dict(result.counts),
        "outside_route_lanes_pct": result.outside_route_lanes_pct,
        "route_length_m": result.route_length_m,
        "steps": result.steps,
        "duration_game_s": result.duration_game_s,
        "trajectory_sha256": result.trajectory_sha256,
    }


def _control(action) -> Control:
    """The action ``[steer, acceleration]`` as a clipped ``Control`` (acceleration > 0: throttle, < 0:
    brake); a ``SumodriveError`` unless it is 2 finite numbers."""
    try:
        a = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError):
        a = None
    if a is None or a.shape != (2,) or not all(math.isfinite(v) for v in a.tolist()):
        raise SumodriveError(f"the action must be 2 finite numbers [steer, acceleration] in [-1, 1]; got {action!r}")
    steer, accel = a.tolist()
    accel = min(max(accel, -1.0), 1.0)
    return Control(steer, accel if accel > 0.0 else 0.0, -accel if accel < 0.0 else 0.0).clipped()


def _rig(cameras: Sequence[CameraSpec] | None, image_size_px: int) -> tuple[CameraSpec, ...]:
    if cameras is None:
        if isinstance(image_size_px, bool) or not isinstance(image_size_px, int) or image_size_px < 1:
            raise SumodriveError(f"image_size_px must be a positive integer; got {image_size_px!r}")
        return default_rig(image_size_px, image_size_px)
    rig = tuple(cameras)
    if not all(isinstance(c, CameraSpec) for c in rig):
        raise SumodriveError("cameras must be a sequence of harness.core.types.CameraSpec")
    names = [c.name for c in rig]
    if len(set(names)) != len(names):
        raise SumodriveError(f"camera names must be unique; got {names}")
    bad = [c.name for c in rig if c.width_px < 1 or c.height_px < 1]
    if bad:
        raise SumodriveError(f"camera(s) {', '.join(bad)}: width_px and height_px must be positive")
    return rig


def _modalities(modalities: Iterable[str]) -> tuple[str, ...]:
    wanted = [modalities] if isinstance(modalities, str) else list(modalities)
    unknown = sorted(set(wanted) - set(MODALITIES))
    if unknown or not wanted:
        raise SumodriveError(f"modalities must be a non-empty subset of {', '.join(MODALITIES)}; got {wanted!r}")
    return tuple(m for m in MODALITIES if m in wanted)


def _observation_spaces(cameras: tuple[CameraSpec, ...], modalities: tuple[str, ...], n_commands: int) -> dict:
    """The ``Dict`` space's entries, in observation order."""
    out: dict[str, spaces.Space] = {}
    for cam in cameras:
        hw = (cam.height_px, cam.width_px)
        for m in modalities:
            if m == "rgb":
                out[f"{cam.name}_rgb"] = spaces.Box(0, 255, (*hw, 3), np.uint8)
            elif m == "seg":
                out[f"{cam.name}_seg"] = spaces.Box(0, NUM_LABELS - 1, hw, np.uint8)
            else:
                out[f"{cam.name}_depth"] = spaces.Box(0.0, SKY_DEPTH_M, hw, np.float32)
    out["speed"] = spaces.Box(0.0, VehicleParams().top_speed_mps, (1,), np.float32)
    out["command"] = spaces.Discrete(n_commands)  # from 0: the CIL++ code less COMMAND_OFFSET
    return out


if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="sumodrive.harness.gym_env:DriveEnv")
