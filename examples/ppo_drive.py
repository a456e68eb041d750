"""PPO (Stable-Baselines3) on ``sumodrive/Drive-v0`` as it is -- no wrapper -- for a few thousand steps.

Usage: python examples/ppo_drive.py [--steps 2000] [--n-steps 250] [--max-steps 250] [--image-size 96]
    [--envs 1] [--seed 0] [--threads 1] [--out FILE.zip]
Needs the ``rl`` extra: ``pip install -e ".[rl]"`` (Stable-Baselines3 beside the torch already installed).

``PPO("MultiInputPolicy", env)`` on the quickstart suite: the three 96 px RGB cameras (one CNN each,
SB3's ``CombinedExtractor``), the speed and the command; the action ``[steer, acceleration]`` in
[-1, 1]; the reward the change of the driving score, so an episode's return is its driving score
(0-100). Episodes are cut at ``--max-steps`` (25 s) so that a short run sees several of them. With
``--envs N`` the N envs run in this process (SB3's ``DummyVecEnv``): the first on libsumo, the others
each with a SUMO process over TraCI.

Prints the return and route completion of the untrained and of the trained policy (deterministic
actions, quickstart route 0, seed 0, the same ``--max-steps``), the returns of the episodes that
ended while training, the wall time and the env steps/s of the training.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env

from sumodrive.harness.gym_env import ENV_ID


def evaluate(model: PPO, env: gym.Env) -> tuple[float, float, int, str]:
    """(return, route completion %, steps, status) of one deterministic episode: quickstart route 0, seed 0."""
    obs, _info = env.reset(seed=0, options={"route": 0})
    total, done, steps = 0.0, False, 0
    while not done:
        action, _state = model.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, info = env.step(action)
        total, steps, done = total + reward, steps + 1, terminated or truncated
    return total, info["route_completion"], steps, info["scores"]["status"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000, help="env steps of training (total over the envs)")
    ap.add_argument("--n-steps", type=int, default=250, help="PPO's rollout length per env")
    ap.add_argument("--batch-size", type=int, default=50)
    ap.add_argument("--epochs", type=int, default=10, help="PPO's epochs per update")
    ap.add_argument("--max-steps", type=int, default=250, help="cut each episode after this many 0.1 s steps")
    ap.add_argument("--image-size", type=int, default=96, help="the cameras' width and height [px] (36 or more)")
    ap.add_argument("--envs", type=int, default=1, help="envs in this process (the second on runs over TraCI)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=1, help="torch threads")
    ap.add_argument("--out", help="save the trained model here (.zip)")
    args = ap.parse_args()

    torch.set_num_threads(args.threads)
    kwargs = {"suite": "quickstart", "image_size_px": args.image_size, "max_steps": args.max_steps}
    if args.envs == 1:
        env = gym.make(ENV_ID, **kwargs)
    else:
        env = make_vec_env(ENV_ID, args.envs, args.seed, env_kwargs=kwargs)
    model = PPO("MultiInputPolicy", env, n_steps=args.n_steps, batch_size=args.batch_size, n_epochs=args.epochs,
                seed=args.seed, device="cpu", verbose=0)  # fmt: skip
    probe = gym.make(ENV_ID, **kwargs)  # the evaluation episodes (an env of their own: over TraCI)
    try:
        before = evaluate(model, probe)
        t0 = time.perf_counter()
        model.learn(total_timesteps=args.steps)
        wall = time.perf_counter() - t0
        after = evaluate(model, probe)
    finally:
        probe.close()
        env.close()
    returns = [ep["r"] for ep in model.ep_info_buffer]
    updates = model.num_timesteps // (args.n_steps * args.envs)
    print(f"PPO MultiInputPolicy on {ENV_ID} (quickstart, 3 RGB cameras {args.image_size}px, {args.envs} env(s), "
          f"episodes cut at {args.max_steps} steps), seed {args.seed}")  # fmt: skip
    print(f"trained {model.num_timesteps} steps in {wall:.1f} s ({model.num_timesteps / wall:.1f} env steps/s, "
          f"PPO updates included): {updates} updates of {args.n_steps * args.envs} steps x {args.epochs} epochs")
    if returns:
        print(f"episodes ended while training: {len(returns)}, returns {np.round(returns, 2).tolist()}")
        k = max(1, len(returns) // 2)
        print(f"  mean return: first {k} {np.mean(returns[:k]):.2f}, last {k} {np.mean(returns[-k:]):.2f}")
    for name, (ret, rc, steps, status) in (("untrained", before), ("trained", after)):
        print(f"{name:9s} policy, route 0 seed 0, deterministic: return {ret:6.2f}  RC {rc:5.1f} %  "
              f"({steps} steps, {status})")  # fmt: skip
    if args.out:
        model.save(args.out)
        print(f"saved {args.out}")


if __name__ == "__main__":
    main()
