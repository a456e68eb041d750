"""Gymnasium env steps/s with the three default cameras (RGB, 96 x 96 px) on quickstart, against the
bare closed loop doing the same work in the same run; the env on libsumo and over TraCI, and two
envs in one process (``SyncVectorEnv``: one on libsumo, one over TraCI) and in two spawned workers
(``AsyncVectorEnv``, libsumo in each).

Usage: python benchmarks/gym_bench.py [--route 0] [--seed 0] [--rounds 3] [--image-size 96] [--skip-vector]
Everything runs single-threaded (OMP/MKL/NUMBA one thread), as the runner's workers do.

The work is one episode: the expert's controls on the route (recorded first, without cameras)
replayed as actions, every step rendering the rig and handing back the observation. The bare closed
loop is ``ClosedLoop`` driven directly -- observe, the agent's observation, step, the step log, as
``run_loop`` does with an agent -- and the env is ``DriveEnv.step`` (that, plus the running scores
for the reward and ``info``, and the observation dict). Steps/s count the steps alone; the reset
(SUMO's start, the ego's insertion, the first render) is reported beside, since TraCI starts a SUMO
process. Each is measured ``--rounds`` times, interleaved, and the fastest kept (timings swing with
the load of a shared machine). A vector env steps both envs on the same actions: its figure is env
steps (2 per vector step) per second; the async one's two workers want two free cores.

The last line is a JSON object: {"metric": "env_steps_per_s", "value" (the env on libsumo), "unit",
"baseline" (the bare closed loop's steps/s), "ratio" (value / baseline), "traci_steps_per_s",
"traci_ratio" (over the libsumo env), "sync_vector_2_env_steps_per_s", "async_vector_2_env_steps_per_s",
"reset_ms_libsumo",
"reset_ms_traci", "steps", ...}; the vector fields are null with --skip-vector.
"""

from __future__ import annotations

import os

for _k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ[_k] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402


def expert_actions(suite, route_id: int, weather: str, seed: int) -> tuple[np.ndarray, str]:
    """The expert's episode as actions ``[steer, throttle - brake]`` and its trajectory digest."""
    from sumodrive.harness.agents.expert import ExpertAgent
    from sumodrive.harness.eval.episode import run_episode

    res = run_episode(suite, route_id, weather, seed, ExpertAgent())
    return np.stack([res.log.steer, res.log.throttle - res.log.brake], axis=1), res.trajectory_sha256  # float64: exact


def bare_loop(suite, route_id: int, weather: str, seed: int, actions: np.ndarray, size_px: int) -> tuple[float, float]:
    """(reset s, steps s) of the episode through ``ClosedLoop`` itself, with the env's sensors."""
    from sumodrive.harness.core.types import Control, Sensors, default_rig
    from sumodrive.harness.eval.episode import Recorder, prepare_episode
    from sumodrive.harness.eval.loop import ClosedLoop

    sensors = Sensors(cameras=default_rig(size_px, size_px), modalities=("rgb",), privileged=False)
    controls = [Control(float(s), float(max(a, 0.0)), float(max(-a, 0.0))) for s, a in actions]
    t0 = time.perf_counter()
    run = prepare_episode(suite, route_id, weather, seed)
    loop = ClosedLoop(run.episode, run.checks, sensors=[sensors], scenarios=run.scenarios)
    recorder = Recorder()
    with loop:
        loop.observe().observation(sensors)
        t1 = time.perf_counter()
        for control in controls:
            recorder.add(loop.step(control))
            loop.observe().observation(sensors)
            if loop.done():
                break
        t2 = time.perf_counter()
    assert recorder.rows and loop.index == len(controls), "the replay ended early"
    return t1 - t0, t2 - t1


def env_run(suite, route_id: int, weather: str, seed: int, actions: np.ndarray, size_px: int, sumo: str,
            want_sha: str) -> tuple[float, float]:  # fmt: skip
    """(reset s, steps s) of the episode through ``DriveEnv`` (``sumo``: libsumo or traci); its
    trajectory must be the expert's."""
    from sumodrive.harness.gym_env import DriveEnv

    with DriveEnv(suite, image_size_px=size_px, sumo=sumo) as env:
        t0 = time.perf_counter()
        env.reset(seed=seed, options={"route": route_id, "weather": weather})
        t1 = time.perf_counter()
        for a in actions:
            _obs, _r, terminated, truncated, info = env.step(a)
        t2 = time.perf_counter()
    assert (terminated or truncated) and info["scores"]["trajectory_sha256"] == want_sha, "not the expert's episode"
    return t1 - t0, t2 - t1


def vector(mode: str, suite, route_id: int, weather: str, seed: int, actions: np.ndarray, size_px: int) -> float:
    """Seconds of the episode's steps in a vector env (``mode``: sync, one process, or async, two
    spawned workers) of two envs, both on the route with the same seed."""
    import gymnasium as gym

    from sumodrive.harness.gym_env import ENV_ID

    kw = {"vector_kwargs": {"context": "spawn"}} if mode == "async" else {}
    envs = gym.make_vec(ENV_ID, num_envs=2, vectorization_mode=mode, suite=suite.name, image_size_px=size_px, **kw)
    try:
        envs.reset(seed=[seed, seed], options={"route": route_id, "weather": weather})
        backends = envs.get_attr("backend")
        assert sorted(backends) == (["libsumo"] * 2 if mode == "async" else ["libsumo", "traci"]), backends
        t0 = time.perf_counter()
        for a in actions:
            envs.step(np.stack([a, a]))
        return time.perf_counter() - t0
    finally:
        envs.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="quickstart")
    ap.add_argument("--route", type=int, default=0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--image-size", type=int, default=96, help="the cameras' width and height [px]")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds of each measurement")
    ap.add_argument("--skip-vector", action="store_true", help="no vector envs of two envs")
    args = ap.parse_args()

    from sumodrive.harness.core.config import load_suite
    from sumodrive.render.renderer import renderer_for

    suite = load_suite(args.suite)
    weather = suite.weathers[0]
    actions, sha = expert_actions(suite, args.route, weather, args.seed)
    renderer_for(suite.town)  # the static scene, built once per process, outside the timing
    case = (suite, args.route, weather, args.seed, actions, args.image_size)
    env_run(*case, "libsumo", sha)  # warm up: numba kernels, caches
    bare, lib, traci, vec, avec = [], [], [], [], []
    for _ in range(max(1, args.rounds)):  # interleaved: all see the same load
        bare.append(bare_loop(*case))
        lib.append(env_run(*case, "libsumo", sha))
        traci.append(env_run(*case, "traci", sha))
        if not args.skip_vector:
            vec.append(vector("sync", *case))
            avec.append(vector("async", *case))
    n = len(actions)
    baseline = n / min(s for _r, s in bare)
    value = n / min(s for _r, s in lib)
    traci_sps = n / min(s for _r, s in traci)
    vec_sps = 2 * n / min(vec) if vec else None
    avec_sps = 2 * n / min(avec) if avec else None
    reset_lib, reset_traci = 1e3 * min(r for r, _s in lib), 1e3 * min(r for r, _s in traci)
    print(f"{suite.name} route {args.route} seed {args.seed}, the expert's {n} steps replayed, 3 RGB cameras "
          f"{args.image_size}px, single-threaded, {os.cpu_count()} CPUs (shared), fastest of {len(bare)} "
          "interleaved rounds")  # fmt: skip
    print(f"bare closed loop (ClosedLoop, observe + step)  : {baseline:7.1f} steps/s  ({1e3 / baseline:6.2f} ms)")
    print(f"DriveEnv.step, libsumo                         : {value:7.1f} steps/s  ({1e3 / value:6.2f} ms) "
          f"= {value / baseline:.3f} x the bare loop")  # fmt: skip
    print(f"DriveEnv.step, traci (a SUMO process)          : {traci_sps:7.1f} steps/s  ({1e3 / traci_sps:6.2f} ms) "
          f"= {traci_sps / value:.3f} x libsumo")  # fmt: skip
    if vec_sps is not None:
        print(f"SyncVectorEnv, 2 envs (libsumo + traci)        : {vec_sps:7.1f} env steps/s "
              f"= {vec_sps / value:.3f} x one env")  # fmt: skip
        print(f"AsyncVectorEnv, 2 spawned workers (libsumo)    : {avec_sps:7.1f} env steps/s "
              f"= {avec_sps / value:.3f} x one env")  # fmt: skip
    print(f"reset (SUMO start, ego, first render)          : libsumo {reset_lib:.0f} ms, traci {reset_traci:.0f} ms")
    r = lambda x, k: None if x is None else round(x, k)  # noqa: E731
    print(json.dumps({
        "metric": "env_steps_per_s", "value": round(value, 2), "unit": "steps/s", "baseline": round(baseline, 2),
        "ratio": round(value / baseline, 4), "traci_steps_per_s": round(traci_sps, 2),
        "traci_ratio": round(traci_sps / value, 4), "sync_vector_2_env_steps_per_s": r(vec_sps, 2),
        "async_vector_2_env_steps_per_s": r(avec_sps, 2),
        "reset_ms_libsumo": round(reset_lib, 1), "reset_ms_traci": round(reset_traci, 1), "steps": n,
        "suite": suite.name, "route": args.route, "image_size_px": args.image_size, "rounds": len(bare),
    }))  # fmt: skip


if __name__ == "__main__":
    main()
