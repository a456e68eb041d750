"""Closed-loop steps/s with the expert and the three default cameras rendered (RGB, 300 x 300) on
town01 busy, against SUMO stepping alone (same traffic, same ego) in the same run; plus the
speed-up of 2 workers over 1 on a few short episodes.

Usage: python benchmarks/harness_bench.py [--steps 300] [--route 0] [--episodes-seeds 0,1,2]
Everything runs single-threaded (OMP/MKL/NUMBA one thread), as the runner's workers do.
The last line is a JSON object: {"metric": "closed_loop_steps_per_s", "value", "unit", "baseline"
(SUMO-only steps/s), "ratio" (value / baseline), "speedup_2_workers", ...}.
"""

from __future__ import annotations

import os

for _k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ[_k] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402


def closed_loop(suite, route_id: int, steps: int, cameras: bool) -> tuple[float, int]:
    """Wall seconds and steps of ``steps`` closed-loop steps of the expert (with or without the
    three RGB cameras rendered and handed to it)."""
    from harness.agents.expert import ExpertAgent
    from harness.core.types import Sensors, default_rig
    from harness.eval.episode import run_episode
    from render.renderer import renderer_for

    class CameraExpert(ExpertAgent):
        def sensors(self) -> Sensors:
            return Sensors(default_rig(), frozenset({"rgb"}), True) if cameras else super().sensors()

    renderer = renderer_for(suite.town)  # scene built outside the timing
    t0 = time.perf_counter()
    res = run_episode(suite, route_id, suite.weathers[0], 0, CameraExpert(), renderer=renderer, max_steps=steps)
    return time.perf_counter() - t0, res.steps


def sumo_only(suite, route_id: int, steps: int) -> float:
    """Wall seconds of ``steps`` World steps with the same traffic and the ego parked at its start."""
    from harness.core.config import STEP_S
    from harness.eval.loop import KEEP_CLEAR_RADIUS_M
    from harness.maps.mapinfo import plan_route
    from harness.sim.world import World

    spec = suite.routes[route_id]
    route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    x, y = (float(v) for v in route.xy[0])
    with World(
        suite.town, suite.density, 0, stream=route_id, step_s=STEP_S, keep_clear=(x, y, KEEP_CLEAR_RADIUS_M)
    ) as w:
        w.add_ego(route, spec.start_lane, spec.start_pos_m)
        t0 = time.perf_counter()
        for _ in range(steps):
            w.step()
        return time.perf_counter() - t0


def pool_speedup(seeds: list[int]) -> tuple[float, float]:
    """Wall seconds of the quickstart episodes x ``seeds`` with 1 and with 2 workers."""
    from harness.runs.runner import RunConfig, evaluate

    times = []
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            evaluate(RunConfig(suite="quickstart", agent="expert", seeds=tuple(seeds), workers=workers, out=Path(out)))
            times.append(time.perf_counter() - t0)
    return times[0], times[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="nocrash-town01-busy")
    ap.add_argument("--route", type=int, default=0)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--episodes-seeds", default="0,1,2,3,4", help="seeds of the quickstart episodes for the speed-up")
    args = ap.parse_args()

    from harness.core.config import load_suite

    suite = load_suite(args.suite)
    closed_loop(suite, args.route, 5, cameras=True)  # warm up: numba kernels, scene, caches
    t_sumo = sumo_only(suite, args.route, args.steps)
    t_nocam, n_nocam = closed_loop(suite, args.route, args.steps, cameras=False)
    t_cam, n_cam = closed_loop(suite, args.route, args.steps, cameras=True)
    seeds = [int(s) for s in args.episodes_seeds.split(",")]
    t1, t2 = pool_speedup(seeds)
    value, baseline = n_cam / t_cam, args.steps / t_sumo
    print(f"{suite.name} route {args.route}, {args.steps} steps, single-threaded, {os.cpu_count()} CPUs (shared)")
    print(f"SUMO stepping alone              : {baseline:8.1f} steps/s")
    print(f"closed loop, expert, no cameras  : {n_nocam / t_nocam:8.1f} steps/s")
    print(f"closed loop, expert, 3 RGB 300px : {value:8.1f} steps/s  ({1e3 * t_cam / n_cam:.1f} ms/step)")
    print(f"quickstart x seeds {seeds}: 1 worker {t1:.1f} s, 2 workers {t2:.1f} s -> x{t1 / t2:.2f}")
    print(json.dumps({
        "metric": "closed_loop_steps_per_s", "value": round(value, 2), "unit": "steps/s",
        "baseline": round(baseline, 2), "ratio": round(value / baseline, 4),
        "speedup_2_workers": round(t1 / t2, 3), "closed_loop_no_cameras_steps_per_s": round(n_nocam / t_nocam, 2),
        "steps": args.steps, "suite": suite.name, "episodes_for_speedup": 2 * len(seeds),
        "wall_1_worker_s": round(t1, 2), "wall_2_workers_s": round(t2, 2),
    }))  # fmt: skip


if __name__ == "__main__":
    main()
