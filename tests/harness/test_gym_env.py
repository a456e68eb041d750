"""The Gymnasium environment on real SUMO episodes and real rendered frames: Gymnasium's own
checker, determinism, the scores ``run_episode`` gives for the same controls (on libsumo and over
TraCI), the termination rules, several envs in one process (sync vector env), spawned vector
workers, and bad input. Stable-Baselines3 on the env: ``test_gym_sb3.py``."""

from __future__ import annotations

import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from sumodrive.harness.agents.base import BrakeAgent
from sumodrive.harness.agents.expert import ExpertAgent
from sumodrive.harness.core.config import load_suite
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import CameraSpec, Control, Sensors
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.gym_env import COMMAND_OFFSET, ENV_ID, DriveEnv
from sumodrive.harness.sim.world import libsumo_busy

SHORT = ("j00_j10_1", 5.0, "j00_j10_1", 45.0)  # town02, 40 m: NoCrash timeout 48.8 s


class ReplayAgent:
    """Drives the given (steer, throttle, brake) controls in turn, seeing nothing."""

    name = "replay"

    def __init__(self, controls):
        self.controls = iter(controls)

    def sensors(self):
        return Sensors()

    def reset(self, info):
        pass

    def act(self, obs):
        return Control(*next(self.controls))


class ConstantAgent:
    """Drives one fixed control, seeing nothing."""

    name = "constant"

    def __init__(self, control: Control):
        self.control = control

    def sensors(self):
        return Sensors()

    def reset(self, info):
        pass

    def act(self, obs):
        return self.control


def rollout(env, actions, seed, options=None):
    """(reset observation, [(obs, reward, terminated, truncated, info)] per action) until the end."""
    first, _info = env.reset(seed=seed, options=options)
    steps = []
    for a in actions:
        steps.append(env.step(a))
        if steps[-1][2] or steps[-1][3]:
            break
    return first, steps


def test_gymnasiums_env_checker_passes_on_the_real_env():
    env = gym.make(ENV_ID, image_size_px=32)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    env.close()
    assert [str(w.message) for w in caught] == []


def test_same_seed_and_actions_give_the_same_observations_and_rewards_bit_for_bit():
    env = gym.make(ENV_ID, image_size_px=32, modalities=("rgb", "seg", "depth"))
    env.action_space.seed(7)
    actions = [env.action_space.sample() * np.float32([0.2, 0.6]) + np.float32([0, 0.4]) for _ in range(40)]
    with env:
        first_a, a = rollout(env, actions, seed=3)
        first_b, b = rollout(env, actions, seed=3)
        first_c, c = rollout(env, actions, seed=4)
    assert len(a) == len(b) == 40
    assert set(first_a) == {f"{cam}_{m}" for cam in ("left", "central", "right") for m in ("rgb", "seg", "depth")} | {
        "speed", "command"}  # fmt: skip
    for (oa, ra, *_ia), (ob, rb, *_ib) in zip([(first_a, 0.0), *a], [(first_b, 0.0), *b], strict=True):
        assert oa.keys() == ob.keys()
        assert all(np.array_equal(oa[k], ob[k]) and oa[k].dtype == ob[k].dtype for k in oa)
        assert ra == rb
    assert [s[4] for s in a] == [s[4] for s in b]
    last = a[-1][0]
    assert last["speed"][0] > 1.0 and sum(r for _o, r, *_ in a) > 0  # it drove on
    assert last["central_rgb"].std() > 10 and len(np.unique(last["central_seg"])) > 3  # real frames
    assert not np.array_equal(first_a["central_rgb"], first_c["central_rgb"])  # another seed, another episode


def test_the_route_without_options_is_drawn_from_the_seeded_np_random():
    suite = load_suite("nocrash-town01-empty")  # 25 routes
    env = DriveEnv(suite, cameras=())
    with env:
        drawn = [env.reset(seed=s)[1]["route_id"] for s in range(6)]
        again = env.reset(seed=2)[1]
        chosen = env.reset(seed=2, options={"route": 9, "weather": "WetSunset"})[1]
    assert drawn == [int(np.random.default_rng(s).integers(len(suite.routes))) for s in range(6)]
    assert len(set(drawn)) > 1 and again["route_id"] == drawn[2] and again["seed"] == 2
    assert (chosen["route_id"], chosen["weather"], chosen["seed"]) == (9, "WetSunset", 2)


def test_constant_control_scores_as_run_episode_with_a_constant_agent():
    """Quickstart route 0, steering a little left at 0.6 throttle: off the lanes into the layout
    (NoCrash: the collision ends it)."""
    suite = load_suite("quickstart")
    control = Control(-0.15, 0.6, 0.0)
    want = run_episode(suite, 0, "ClearNoon", 0, ConstantAgent(control))
    with DriveEnv(suite, cameras=()) as env:
        _first, steps = rollout(env, [np.array([-0.15, 0.6])] * 2000, seed=0, options={"route": 0})
    assert want.status == "Failed - Collision" and want.infraction_score < 0.6 and want.counts["outside_route_lanes"]
    _assert_scores_equal(steps, want, terminated=True)


@pytest.mark.parametrize("sumo", ["libsumo", "traci"])
def test_the_experts_controls_replayed_score_as_the_experts_episode(sumo):
    """A Leaderboard route with scenarios (one of them perturbs the executed control), busy traffic
    and infractions: the expert's recorded controls, replayed as actions ``[steer, throttle -
    brake]``, drive its trajectory (run_episode's, on libsumo) -- over TraCI too."""
    suite = load_suite("leaderboard-town05-scenarios")
    want = run_episode(suite, 2, "SoftRainSunset", 2, ExpertAgent())
    throttle, brake = np.asarray(want.log.throttle), np.asarray(want.log.brake)
    assert not np.any((throttle > 0) & (brake > 0)) and throttle.any() and brake.any()  # one pedal at a time
    actions = np.stack([want.log.steer, throttle - brake], axis=1)
    with DriveEnv(suite, cameras=(), sumo=sumo) as env:
        first, steps = rollout(env, actions, seed=2, options={"route": 2, "weather": "SoftRainSunset"})
        assert env.observation_space["command"] == gym.spaces.Discrete(6)  # town05: lane changes too
    assert want.status == "Completed" and want.infraction_score < 1.0
    _assert_scores_equal(steps, want, terminated=True)
    # the command each action was chosen on, from 0: the CIL++ code the expert's log holds, less one
    seen = np.array([first["command"], *(s[0]["command"] for s in steps[:-1])])
    assert np.array_equal(seen + COMMAND_OFFSET, want.log.command) and len(set(seen.tolist())) > 1 and seen.min() >= 0


def test_the_suite_time_limit_and_max_steps_truncate(make_suite):
    suite = make_suite("town02", [SHORT])
    brake = np.array([0.0, -1.0])
    timeout = run_episode(suite, 0, "ClearNoon", 0, BrakeAgent())
    cut = run_episode(suite, 0, "ClearNoon", 0, BrakeAgent(), max_steps=30)
    with DriveEnv(suite, cameras=()) as env:
        _f, steps = rollout(env, [brake] * 1000, seed=0)
        _assert_scores_equal(steps, timeout, terminated=False)
    with DriveEnv(suite, cameras=(), max_steps=30) as env:
        _f, steps = rollout(env, [brake] * 1000, seed=0)
        _assert_scores_equal(steps, cut, terminated=False)
    assert (timeout.status, cut.status) == ("Failed - Timeout", "Running")


def _assert_scores_equal(steps, want, terminated: bool) -> None:
    _obs, _r, term, trunc, info = steps[-1]
    assert (term, trunc) == (terminated, not terminated)
    assert not any(s[2] or s[3] for s in steps[:-1])
    got = info["scores"]
    assert got["trajectory_sha256"] == want.trajectory_sha256 and got["steps"] == want.steps == len(steps)
    assert (got["status"], got["success"], got["counts"]) == (want.status, want.success, want.counts)
    for key in ("route_completion", "infraction_score", "driving_score", "outside_route_lanes_pct"):
        assert got[key] == getattr(want, key), key
    # the return is the driving score
    assert sum(s[1] for s in steps) == pytest.approx(want.driving_score, abs=1e-9)


def test_an_async_vector_env_of_two_spawned_workers_steps():
    envs = gym.make_vec(ENV_ID, num_envs=2, vectorization_mode="async", vector_kwargs={"context": "spawn"},
                        image_size_px=16)  # fmt: skip
    actions = np.tile(np.float32([0.0, 0.5]), (2, 1))
    returns = np.zeros(2)
    try:
        obs, info = envs.reset(seed=[0, 1])
        for _ in range(15):
            obs, rewards, terminated, truncated, _info = envs.step(actions)
            returns += rewards
    finally:
        envs.close()
    assert obs["central_rgb"].shape == (2, 16, 16, 3) and obs["speed"].shape == (2, 1)
    assert np.all(obs["speed"] > 1.0) and np.all(returns > 0) and not terminated.any() and not truncated.any()
    assert info["seed"].tolist() == [0, 1]
    # worker 0 ran the same episode as an env in this process with its seed
    with gym.make(ENV_ID, image_size_px=16) as env:
        _first, steps = rollout(env, actions[:1].repeat(15, 0), seed=0)
    for key in obs:
        assert np.array_equal(obs[key][0], steps[-1][0][key]), key


def test_render_gives_the_rig_side_by_side():
    cams = (CameraSpec("front", 40, 24), CameraSpec("back", 20, 24, yaw_deg=180.0))
    with gym.make(ENV_ID, cameras=cams, render_mode="rgb_array") as env:
        obs, _info = env.reset(seed=0)
        frame = env.render()
    assert frame.shape == (24, 60, 3) and np.array_equal(frame, np.concatenate([obs["front_rgb"], obs["back_rgb"]], 1))


def test_bad_input_is_named_with_its_fix():
    with pytest.raises(SumodriveError, match="unknown suite 'nope'; valid suites"):
        DriveEnv("nope")
    with pytest.raises(SumodriveError, match="modalities must be a non-empty subset of rgb, seg, depth"):
        DriveEnv(modalities=("rgb", "lidar"))
    with pytest.raises(SumodriveError, match="camera names must be unique"):
        DriveEnv(cameras=(CameraSpec("a"), CameraSpec("a")))
    with pytest.raises(SumodriveError, match="unknown weather 'Fog'"):
        DriveEnv(weather="Fog")
    with pytest.raises(SumodriveError, match="max_steps must be a positive integer"):
        DriveEnv(max_steps=0)
    with pytest.raises(SumodriveError, match="sumo must be one of auto, libsumo, traci; got 'libtraci'"):
        DriveEnv(sumo="libtraci")
    with DriveEnv(cameras=()) as env:
        with pytest.raises(gym.error.ResetNeeded, match="call reset"):
            env.step([0.0, 1.0])
        with pytest.raises(SumodriveError, match=r"options\['route'\] must be a route id 0..1 of quickstart"):
            env.reset(seed=0, options={"route": 2})
        with pytest.raises(SumodriveError, match="unknown reset option"):
            env.reset(seed=0, options={"town": "town01"})
        env.reset(seed=0)
        with pytest.raises(SumodriveError, match=r"the action must be 2 finite numbers \[steer, acceleration\]"):
            env.step([0.0, float("nan")])
        with pytest.raises(SumodriveError, match="the action must be 2 finite numbers"):
            env.step([0.0, 0.0, 1.0])  # the old [steer, throttle, brake]


def test_the_action_maps_to_steer_throttle_and_brake_clipped():
    """Acceleration > 0 is the throttle, < 0 the brake; out of [-1, 1] clipped: the executed
    controls in the episode's log."""
    actions = [[-0.3, 0.7], [0.2, -0.4], [0.0, 0.0], [-3.0, 2.0], [5.0, -9.0]]
    with DriveEnv(cameras=(), max_steps=len(actions)) as env:
        _first, steps = rollout(env, actions, seed=0, options={"route": 0})
    assert steps[-1][3] and steps[-1][4]["scores"]["steps"] == 5
    want = [(-0.3, 0.7, 0.0), (0.2, 0.0, 0.4), (0.0, 0.0, 0.0), (-1.0, 1.0, 0.0), (1.0, 0.0, 1.0)]
    got = run_episode(load_suite("quickstart"), 0, "ClearNoon", 0, ReplayAgent(want), max_steps=5)
    assert steps[-1][4]["scores"]["trajectory_sha256"] == got.trajectory_sha256
    assert got.log.throttle.tolist() == [0.7, 0.0, 0.0, 1.0, 0.0] and got.log.brake.tolist() == [0, 0.4, 0, 0, 1.0]


def test_two_envs_in_one_process_run_a_sync_vector_env_each_as_it_runs_alone():
    """gym.make_vec(..., "sync"): the first env takes libsumo, the second runs SUMO over TraCI; both
    give the observations and rewards of the same env run alone, bit for bit, through an episode
    end and the vector env's autoreset."""
    kw = {"image_size_px": 16, "max_steps": 25}
    envs = gym.make_vec(ENV_ID, num_envs=2, vectorization_mode="sync", **kw)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (30, 2, 2)).astype(np.float32) * np.float32([0.3, 0.5]) + np.float32([0, 0.5])
    try:
        obs, info = envs.reset(seed=[0, 1])
        got = [[{k: v[i] for k, v in obs.items()}] for i in range(2)]
        rewards = [[], []]
        for a in actions:
            obs, r, terminated, truncated, _info = envs.step(a)
            for i in range(2):
                got[i].append({k: v[i] for k, v in obs.items()})
                rewards[i].append(r[i])
    finally:
        envs.close()
    assert info["sumo"].tolist() == ["libsumo", "traci"] and not libsumo_busy()
    for i, seed in enumerate((0, 1)):
        with DriveEnv(**kw) as env:  # alone: libsumo
            first, steps = rollout(env, actions[:25, i], seed=seed)
            assert steps[-1][3]  # max_steps truncated it: the vector env resets it (autoreset, next step)
            again = env.reset(seed=None)[0]
        assert len(steps) == 25
        want_obs = [first, *(s[0] for s in steps)]
        for k in first:
            assert all(np.array_equal(a[k], b[k]) for a, b in zip(got[i][:26], want_obs, strict=True)), (i, k)
        assert rewards[i][:25] == [s[1] for s in steps] and max(rewards[i]) > 0
        assert all(np.array_equal(got[i][26][k], again[k]) for k in again)  # the autoreset's episode, drawn alike


def test_a_second_env_beside_a_libsumo_one_runs_over_traci_unless_it_insists_on_libsumo(monkeypatch):
    with DriveEnv(cameras=()) as a, DriveEnv(cameras=()) as b, DriveEnv(cameras=(), sumo="libsumo") as c:
        assert a.reset(seed=0)[1]["sumo"] == "libsumo" and libsumo_busy()
        assert b.reset(seed=0)[1]["sumo"] == "traci"
        with pytest.raises(SumodriveError, match="another simulation runs on libsumo in this process.*"
                                                 "sumo='traci' or sumo='auto'.*AsyncVectorEnv"):  # fmt: skip
            c.reset(seed=0)
        for _ in range(20):
            oa, ra, *_ = a.step([0.0, 1.0])
            ob, rb, *_ = b.step([0.0, 1.0])
            assert ra == rb and oa["speed"] == ob["speed"]  # one episode, two SUMOs
        assert ra > 0 and oa["speed"][0] > 1.0
        monkeypatch.setitem(sys.modules, "sumo", None)  # no eclipse-sumo
        monkeypatch.setenv("PATH", "")  # and no sumo on PATH: the TraCI backend has no binary
        with pytest.raises(SumodriveError, match="another simulation holds this process's libsumo, so this env runs "
                                                 r"SUMO over TraCI: .*pip install eclipse-sumo==1\.28\.0; or run one "
                                                 "env per process"):  # fmt: skip
            DriveEnv(cameras=()).reset(seed=0)
        monkeypatch.undo()
        a.close()
        assert not libsumo_busy() and c.reset(seed=0)[1]["sumo"] == "libsumo"
    # all closed: the process's libsumo is free again
    assert run_episode(load_suite("quickstart"), 0, "ClearNoon", 0, BrakeAgent(), max_steps=3).steps == 3
