"""Closed-loop steps/s with the expert and the three default cameras rendered (RGB, 300 x 300) on
town01 busy, against SUMO stepping alone (same traffic, same ego) in the same run; the harness's own
work per step (the closed loop without cameras less SUMO's bare step) and its ratio to that step;
plus the speed-up of 2 workers over 1 on a few short episodes.

Usage: python benchmarks/harness_bench.py [--steps 300] [--route 0] [--rounds 3] [--episodes-seeds 0,1,2]
    [--skip-cameras] [--skip-workers]
Everything runs single-threaded (OMP/MKL/NUMBA one thread), as the runner's workers do.

SUMO's bare step is ``simulationStep`` alone (the same traffic, the ego parked at its start, no
snapshot). The closed loop without cameras and the bare step are measured ``--rounds`` times,
interleaved, and the fastest of each is kept (timings swing with the load of a shared machine). The
harness's own work per step is reported two ways: the closed loop less the bare step (everything
the closed loop costs beyond SUMO stepping alone, including what moving the ego costs SUMO inside its
step), and measured directly (the closed loop less the time spent inside ``simulationStep`` in it).

The last line is a JSON object: {"metric": "closed_loop_steps_per_s", "value", "unit", "baseline"
(SUMO's bare steps/s), "ratio" (value / baseline), "speedup_2_workers", ..., "sumo_bare_step_ms",
"closed_loop_no_cameras_ms_per_step", "harness_own_ms_per_step" (no cameras less the bare step),
"harness_own_ratio" (that / the bare step), "harness_own_direct_ms_per_step" (no cameras less the
time inside simulationStep), "harness_own_direct_ratio", "sumo_step_in_loop_ms"}; "value", "ratio"
are null with --skip-cameras, the worker fields with --skip-workers.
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


def closed_loop(suite, route_id: int, steps: int, cameras: bool) -> tuple[float, int, float]:
    """Wall seconds and steps of ``steps`` closed-loop steps of the expert (with or without the
    three RGB cameras rendered and handed to it), and the seconds spent inside SUMO's step."""
    import libsumo

    from sumodrive.harness.agents.expert import ExpertAgent
    from sumodrive.harness.core.types import Sensors, default_rig
    from sumodrive.harness.eval.episode import run_episode
    from sumodrive.render.renderer import renderer_for

    class CameraExpert(ExpertAgent):
        def sensors(self) -> Sensors:
            return Sensors(default_rig(), frozenset({"rgb"}), True) if cameras else super().sensors()

    renderer = renderer_for(suite.town)  # scene built outside the timing
    in_step = [0.0]
    sumo_step = libsumo.simulationStep

    def timed_step(*args):
        t = time.perf_counter()
        try:
            return sumo_step(*args)
        finally:
            in_step[0] += time.perf_counter() - t

    libsumo.simulationStep = timed_step  # World.step calls libsumo.simulationStep
    try:
        t0 = time.perf_counter()
        res = run_episode(suite, route_id, suite.weathers[0], 0, CameraExpert(), renderer=renderer, max_steps=steps)
        wall = time.perf_counter() - t0
    finally:
        libsumo.simulationStep = sumo_step
    return wall, res.steps, in_step[0]


def sumo_only(suite, route_id: int, steps: int) -> float:
    """Wall seconds of ``steps`` bare SUMO steps (``simulationStep`` alone: no snapshot, no traffic
    upkeep) with the same traffic and the ego parked at its start."""
    from sumodrive.harness.core.config import STEP_S
    from sumodrive.harness.eval.loop import KEEP_CLEAR_RADIUS_M
    from sumodrive.harness.maps.mapinfo import plan_route
    from sumodrive.harness.sim.world import World

    spec = suite.routes[route_id]
    route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    x, y = (float(v) for v in route.xy[0])
    with World(
        suite.town, suite.density, 0, stream=route_id, step_s=STEP_S, keep_clear=(x, y, KEEP_CLEAR_RADIUS_M)
    ) as w:
        w.add_ego(route, spec.start_lane, spec.start_pos_m)
        sumo = w.sumo
        t0 = time.perf_counter()
        for _ in range(steps):
            sumo.simulationStep()
        return time.perf_counter() - t0


def pool_speedup(seeds: list[int]) -> tuple[float, float]:
    """Wall seconds of the quickstart episodes x ``seeds`` with 1 and with 2 workers."""
    from sumodrive.harness.runs.runner import RunConfig, evaluate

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
    ap.add_argument(
        "--rounds", type=int, default=3, help="interleaved rounds of the bare step and the loop without cameras"
    )
    ap.add_argument("--episodes-seeds", default="0,1,2,3,4", help="seeds of the quickstart episodes for the speed-up")
    ap.add_argument("--skip-cameras", action="store_true", help="no closed loop with cameras")
    ap.add_argument("--skip-workers", action="store_true", help="no 1 vs 2 workers comparison")
    args = ap.parse_args()

    from sumodrive.harness.core.config import load_suite

    suite = load_suite(args.suite)
    closed_loop(suite, args.route, 5, cameras=not args.skip_cameras)  # warm up: numba kernels, scene, caches
    bare, loops = [], []
    for _ in range(max(1, args.rounds)):  # interleaved: both see the same load
        bare.append(sumo_only(suite, args.route, args.steps) / args.steps)
        t, n, in_step = closed_loop(suite, args.route, args.steps, cameras=False)
        loops.append((t / n, in_step / n))
    bare_s = min(bare)
    nocam_s, in_step_s = min(loops)
    own_s, direct_s = nocam_s - bare_s, nocam_s - in_step_s
    baseline = 1.0 / bare_s
    value = ratio = ms_cam = None
    if not args.skip_cameras:
        t_cam, n_cam, _ = closed_loop(suite, args.route, args.steps, cameras=True)
        value, ms_cam = n_cam / t_cam, 1e3 * t_cam / n_cam
        ratio = value / baseline
    seeds = [int(s) for s in args.episodes_seeds.split(",")]
    t1 = t2 = None
    if not args.skip_workers:
        t1, t2 = pool_speedup(seeds)
    print(f"{suite.name} route {args.route}, {args.steps} steps, single-threaded, {os.cpu_count()} CPUs (shared), "
          f"fastest of {len(bare)} interleaved rounds")  # fmt: skip
    print(f"SUMO bare step (simulationStep alone)   : {1e3 * bare_s:7.3f} ms  ({baseline:7.1f} steps/s)")
    print(f"closed loop, expert, no cameras         : {1e3 * nocam_s:7.3f} ms  ({1 / nocam_s:7.1f} steps/s)")
    print(f"  of which inside simulationStep        : {1e3 * in_step_s:7.3f} ms")
    print(f"harness's own work per step            : {1e3 * own_s:7.3f} ms = {own_s / bare_s:.2f} x the bare step "
          "(no cameras less the bare step)")  # fmt: skip
    print(f"  measured directly                     : {1e3 * direct_s:7.3f} ms = {direct_s / bare_s:.2f} x the bare "
          "step (no cameras less the time inside simulationStep)")  # fmt: skip
    if value is not None:
        print(f"closed loop, expert, 3 RGB 300px        : {ms_cam:7.3f} ms  ({value:7.1f} steps/s)")
    if t1 is not None:
        print(f"quickstart x seeds {seeds}: 1 worker {t1:.1f} s, 2 workers {t2:.1f} s -> x{t1 / t2:.2f}")
    r = lambda x, k: None if x is None else round(x, k)  # noqa: E731
    print(json.dumps({
        "metric": "closed_loop_steps_per_s", "value": r(value, 2), "unit": "steps/s",
        "baseline": round(baseline, 2), "ratio": r(ratio, 4),
        "speedup_2_workers": r(t1 and t1 / t2, 3), "closed_loop_no_cameras_steps_per_s": round(1 / nocam_s, 2),
        "steps": args.steps, "suite": suite.name, "episodes_for_speedup": 2 * len(seeds),
        "wall_1_worker_s": r(t1, 2), "wall_2_workers_s": r(t2, 2),
        "sumo_bare_step_ms": round(1e3 * bare_s, 4), "closed_loop_no_cameras_ms_per_step": round(1e3 * nocam_s, 4),
        "harness_own_ms_per_step": round(1e3 * own_s, 4), "harness_own_ratio": round(own_s / bare_s, 4),
        "harness_own_direct_ms_per_step": round(1e3 * direct_s, 4),
        "harness_own_direct_ratio": round(direct_s / bare_s, 4),
        "sumo_step_in_loop_ms": round(1e3 * in_step_s, 4), "rounds": len(bare),
    }))  # fmt: skip


if __name__ == "__main__":
    main()
