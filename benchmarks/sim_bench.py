"""World step + snapshot rate on town01 busy, against bare libsumo.simulationStep in the same run.

Usage: python benchmarks/sim_bench.py [--steps 2000] [--town town01] [--density busy]
The last line is a JSON object: metric, value, unit, baseline, ratio (> 1: the snapshot costs less
than the simulation step itself, i.e. World.step() runs at more than half the bare step rate).
"""

from __future__ import annotations

import argparse
import json
import time


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--town", default="town01")
    ap.add_argument("--density", default="busy")
    args = ap.parse_args()

    import libsumo

    from sumodrive.harness.sim.world import World

    timings = {}
    for mode in ("bare", "world"):
        with World(args.town, args.density, seed=0) as w:
            for _ in range(100):  # warm up: everyone departed and moving
                w.step()
            t0 = time.perf_counter()
            if mode == "bare":
                for _ in range(args.steps):
                    libsumo.simulationStep()
            else:
                for _ in range(args.steps):
                    w.step()
            timings[mode] = (time.perf_counter() - t0) / args.steps
    # the snapshot alone, timed inside World.step on a fresh world (the World fetches SUMO's results
    # once per step: a snapshot is only fresh work after a step)
    with World(args.town, args.density, seed=0) as w:
        for _ in range(100):
            w.step()
        snapshot, spent = w.snapshot, [0.0]

        def timed_snapshot():
            t = time.perf_counter()
            try:
                return snapshot()
            finally:
                spent[0] += time.perf_counter() - t

        w.snapshot = timed_snapshot  # World.step calls self.snapshot()
        for _ in range(args.steps):
            w.step()
        snap_cost = spent[0] / args.steps
    bare_ms, world_ms, snap_ms = timings["bare"] * 1e3, timings["world"] * 1e3, snap_cost * 1e3
    print(f"town {args.town} density {args.density}, {args.steps} steps after 100 warm-up steps")
    print(f"bare libsumo.simulationStep : {bare_ms:8.3f} ms/step  ({1e3 / bare_ms:8.0f} steps/s)")
    print(f"World.step() incl. snapshot : {world_ms:8.3f} ms/step  ({1e3 / world_ms:8.0f} steps/s)")
    print(f"World.snapshot() alone      : {snap_ms:8.3f} ms       (step cost ratio {snap_ms / bare_ms:.2f})")
    print(
        json.dumps(
            {
                "metric": "world_steps_per_s",
                "value": round(1e3 / world_ms, 1),
                "unit": "steps/s",
                "baseline": round(1e3 / bare_ms, 1),
                "ratio": round(bare_ms / snap_ms, 3),
                "ratio_meaning": "simulation step cost / snapshot cost (> 1: snapshot cheaper than the step)",
                "snapshot_ms": round(snap_ms, 4),
                "bare_step_ms": round(bare_ms, 4),
                "world_step_ms": round(world_ms, 4),
            }
        )
    )


if __name__ == "__main__":
    main()
