"""Stable-Baselines3 on the Gymnasium environment as it is (no wrapper): SB3's env checker raises and
warns nothing on the default observation (the rig's RGB, speed, command) and the action space, and
a short PPO with ``MultiInputPolicy`` runs its updates on real SUMO episodes and rendered frames."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.env_checker import check_env

from sumodrive.harness.gym_env import ENV_ID

SB3_MIN_IMAGE_PX = 36  # NatureCNN, the CNN of SB3's CombinedExtractor, needs 36 x 36 px or more


def _sb3_warnings(env) -> list[str]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, warn=True)
    return [str(w.message) for w in caught]


def test_sb3s_env_checker_warns_nothing_on_the_default_observation_and_the_action_space():
    with gym.make(ENV_ID, image_size_px=SB3_MIN_IMAGE_PX) as env:
        assert _sb3_warnings(env) == []
        assert env.action_space == gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
        assert env.observation_space["command"] == gym.spaces.Discrete(4)


def test_sb3s_checker_names_only_the_label_and_depth_maps_as_not_images():
    """seg (H, W) uint8 labels and depth (H, W) float32 metres are no images for SB3's CNN: its one
    warning for each is the 2-D shape (the CombinedExtractor flattens them)."""
    with gym.make(ENV_ID, image_size_px=SB3_MIN_IMAGE_PX, modalities=("rgb", "seg", "depth")) as env:
        got = _sb3_warnings(env)
    keys = {f"{cam}_{m}" for cam in ("left", "central", "right") for m in ("seg", "depth")}
    named = {g.removeprefix("Your observation ").split(" ", 1)[0] for g in got}
    assert len(got) == len(keys) and named == keys and all("has an unconventional shape" in g for g in got)


def test_ppo_with_multi_input_policy_takes_the_env_unwrapped_and_updates():
    """Two PPO updates of 32 steps on quickstart (36 px cameras, 40-step episodes): the rollouts run,
    episodes end and reset inside them, and the policy's weights move."""
    torch.set_num_threads(1)
    env = gym.make(ENV_ID, image_size_px=SB3_MIN_IMAGE_PX, max_steps=40)
    model = PPO("MultiInputPolicy", env, n_steps=32, batch_size=32, n_epochs=2, seed=0, device="cpu")
    before = [p.detach().clone() for p in model.policy.parameters()]
    try:
        model.learn(total_timesteps=64)
    finally:
        env.close()
    assert model.num_timesteps == 64 and model._n_updates == 2 * 2  # two rollouts, two epochs each
    episodes = list(model.ep_info_buffer)
    assert len(episodes) == 1 and episodes[0]["l"] == 40  # one 40-step episode ended (max_steps), the next ran on
    assert any(not torch.equal(a, b) for a, b in zip(before, model.policy.parameters(), strict=True))


def test_ppo_on_two_envs_in_one_process_sb3s_dummy_vec_env():
    """SB3's own vector env (``make_vec_env``: both envs in this process) -- the second runs SUMO
    over TraCI -- through two updates of 2 x 16 steps."""
    from stable_baselines3.common.env_util import make_vec_env

    torch.set_num_threads(1)
    envs = make_vec_env(ENV_ID, n_envs=2, seed=0, env_kwargs={"image_size_px": SB3_MIN_IMAGE_PX, "max_steps": 20})
    model = PPO("MultiInputPolicy", envs, n_steps=16, batch_size=32, n_epochs=1, seed=0, device="cpu")
    try:
        model.learn(total_timesteps=64)
        backends = [env.unwrapped.backend for env in envs.envs]
    finally:
        envs.close()
    assert model.num_timesteps == 64 and model._n_updates == 2
    assert sorted(backends) == ["libsumo", "traci"] and len(model.ep_info_buffer) == 2  # each ended one episode


def test_the_ppo_example_runs_and_reports(tmp_path):
    """``examples/ppo_drive.py`` (the README's), cut to two 16-step updates on 36 px cameras, run as
    a user runs it: it trains, evaluates and saves the model."""
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[2] / "examples" / "ppo_drive.py"
    out = tmp_path / "ppo.zip"
    args = ["--steps", "32", "--n-steps", "16", "--batch-size", "16", "--epochs", "1", "--max-steps", "20",
            "--image-size", str(SB3_MIN_IMAGE_PX), "--out", str(out)]  # fmt: skip
    res = subprocess.run([sys.executable, str(script), *args], capture_output=True, text=True, cwd=tmp_path,
                         timeout=600, check=False)  # fmt: skip
    assert res.returncode == 0, res.stderr[-3000:]
    lines = res.stdout.splitlines()
    assert lines[1].startswith("trained 32 steps in ") and "2 updates of 16 steps x 1 epochs" in lines[1]
    assert "episodes ended while training: 1, returns" in res.stdout  # one 20-step episode
    assert [ln.split(",")[0] for ln in lines[-3:-1]] == ["untrained policy", "trained   policy"]
    assert "(20 steps, Running)" in lines[-3] and out.is_file() and lines[-1] == f"saved {out}"
