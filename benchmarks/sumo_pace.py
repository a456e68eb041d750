"""How fast can a route be driven in a suite's traffic? SUMO's own driver in the ego's place.

For each route of a suite and one seed, the same World an episode builds (town, density, seed,
stream = route id, keep-clear start) is run with the ego handed back to SUMO: its own car
following, junction and light logic drive it (speed mode 31) along the planned route until it
reaches the goal position, and the time is compared with the suite's route timeout. This is the
reference for the expert's pace: background traffic and the ego's junction rights as SUMO sees
them, no harness holds. (The traffic diverges from an expert episode's after the first step.)

Usage: python benchmarks/sumo_pace.py [--suite nocrash-town02-busy-newweather] [--seed 0] [--routes 0-4]
The last line is a JSON object: metric within_timeout (fraction of routes reached in time), ratio
the mean of timeout / time over the routes reached (> 1: faster than the timeout),
mean_time_over_timeout, and the per-route times.
"""

from __future__ import annotations

import argparse
import json

from sumodrive.harness.cli import int_list
from sumodrive.harness.core.config import STEP_S, load_suite
from sumodrive.harness.eval.criteria import route_timeout_s
from sumodrive.harness.eval.loop import KEEP_CLEAR_RADIUS_M
from sumodrive.harness.maps.mapinfo import plan_route
from sumodrive.harness.sim.world import EGO_ID, World


def drive(suite, route_id: int, seed: int) -> tuple[float | None, float, float]:
    """(time to the goal or None, timeout, time standing) for SUMO's driver on one route."""
    spec = suite.routes[route_id]
    route = plan_route(suite.town, spec.start_lane, spec.start_pos_m, spec.goal_lane, spec.goal_pos_m)
    timeout = route_timeout_s(suite.timeout, route.length_m)
    x, y = (float(v) for v in route.xy[0])
    world = World(
        suite.town, suite.density, seed, stream=route_id, step_s=STEP_S, keep_clear=(x, y, KEEP_CLEAR_RADIUS_M)
    )
    standing = 0.0
    with world:
        world.insert_ego(route, spec.start_lane, spec.start_pos_m)
        sumo = world.sumo
        sumo.vehicle.setSpeedMode(EGO_ID, 31)  # SUMO's own safe driving
        for k in range(int(2 * timeout / STEP_S)):
            world.step()
            if EGO_ID not in sumo.vehicle.getIDList():
                return (k + 1) * STEP_S, timeout, standing  # arrived at the route's end
            if (
                sumo.vehicle.getRoadID(EGO_ID) == route.edges[-1]
                and sumo.vehicle.getLanePosition(EGO_ID) >= spec.goal_pos_m
            ):
                return (k + 1) * STEP_S, timeout, standing
            standing += STEP_S if sumo.vehicle.getSpeed(EGO_ID) < 0.1 else 0.0
    return None, timeout, standing


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="nocrash-town02-busy-newweather")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--routes", default=None, help="route ids, e.g. 0-4,7 (default: all)")
    args = ap.parse_args()
    suite = load_suite(args.suite)
    ids = int_list(args.routes, "--routes") if args.routes else list(range(len(suite.routes)))
    rows = []
    for rid in ids:
        t, timeout, standing = drive(suite, rid, args.seed)
        ok = t is not None and t <= timeout
        rows.append(
            {"route": rid, "time_s": t, "timeout_s": round(timeout, 1), "standing_s": round(standing, 1), "ok": ok}
        )
        shown = "never" if t is None else f"{t:6.1f} s"
        verdict = "ok" if ok else "LATE"
        print(f"route {rid:3d}  SUMO driver {shown}  timeout {timeout:6.1f} s  standing {standing:6.1f} s  {verdict}")
    done = [r for r in rows if r["time_s"] is not None]
    ratio = sum(r["time_s"] / r["timeout_s"] for r in done) / max(len(done), 1)
    within = sum(r["ok"] for r in rows) / len(rows)
    head = f"{args.suite} seed {args.seed}"
    print(f"{head}: SUMO's driver in time on {100 * within:.0f} % of the routes; time/timeout {ratio:.2f}")
    slack = sum(r["timeout_s"] / r["time_s"] for r in done) / max(len(done), 1)
    print(
        json.dumps(
            {
                "metric": "within_timeout",
                "value": within,
                "unit": "fraction of routes",
                "baseline": "the route timeout",
                "ratio": slack,  # mean timeout / time (> 1: in time)
                "mean_time_over_timeout": ratio,
                "routes": rows,
            }
        )  # fmt: skip
    )


if __name__ == "__main__":
    main()
