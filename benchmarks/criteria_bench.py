"""The criteria's geometric predicates, hand-written numpy (``harness/eval/criteria/geometry.py``)
against shapely 2's vectorised predicates, on the inputs the per-step hot path really gets: real
expert episodes are run once with every predicate call of the rules recorded; then both versions
answer every recorded call, their answers are compared call by call, and each is timed on all the
calls, interleaved, fastest of ``--rounds``. Where the criteria use shapely now
(``segments_intersect``), the hand-written side is the code shapely replaced, kept here.

Usage: python benchmarks/criteria_bench.py [--episodes nocrash-town01-busy:5,nocrash-town02-busy:17,
    leaderboard-town05:0] [--max-steps 1500] [--rounds 5]
Single-threaded (OMP/MKL one thread), as the runner's workers are.

What each shapely version gets: what it would keep between steps in the rules is built once per
distinct input outside the timing and its cost is reported apart, per step (buildings and stop
zones as prepared polygons, the lane segments near the ego as line strings); everything that
changes each step (the ego's box, the swept area, the rear segment) is built inside the timing.

The last line is a JSON object: {"metric": "criteria_predicates_us_per_step", "value" (the
hand-written predicates, us per step), "unit", "baseline" (shapely's, us per step, without its
built-once inputs), "ratio" (baseline / value: > 1, the hand-written code is faster),
"in_use_us_per_step" (the versions the criteria use), "steps", "predicates": {name: {"calls",
"hand_us_per_call", "shapely_us_per_call", "ratio", "equal", "max_abs_diff", "in_use"}},
"shapely_setup_us_per_step"}.
"""

from __future__ import annotations

import os

for _k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ[_k] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import numpy as np  # noqa: E402
import shapely  # noqa: E402

from sumodrive.harness.eval.criteria import collisions, geometry, lanes, red_lights, stop_signs  # noqa: E402
from sumodrive.harness.eval.criteria.geometry import PolygonSet, box_corners  # noqa: E402

#: (module, name) of every predicate a rule calls per step
HOT_PATH = (
    (collisions, "oriented_boxes_overlap"),
    (collisions, "box_hits_polygons"),
    (collisions, "box_hits_circles"),
    (red_lights, "segments_intersect"),
    (red_lights, "in_convex_quad"),
    (stop_signs, "points_in_polygons"),
    (lanes, "nearest_segment"),
)


# --------------------------------------------------------------- hand-written, replaced by shapely


def hand_segments_intersect(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """``segments_intersect`` as it was written by hand before shapely took it over (cross-product
    orientation tests, collinear overlap by projection, zero-length segments as points)."""
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    r, s = p[..., 1, :] - p[..., 0, :], q[..., 1, :] - q[..., 0, :]
    qp = q[..., 0, :] - p[..., 0, :]
    d1 = _cross(r, q[..., 0, :] - p[..., 0, :])
    d2 = _cross(r, q[..., 1, :] - p[..., 0, :])
    d3 = _cross(s, p[..., 0, :] - q[..., 0, :])
    d4 = _cross(s, p[..., 1, :] - q[..., 0, :])
    proper = (d1 * d2 <= 0) & (d3 * d4 <= 0)
    collinear = (np.abs(_cross(r, s)) < 1e-12) & (np.abs(_cross(r, qp)) < 1e-12)
    rr = np.maximum(np.einsum("...i,...i", r, r), 1e-24)
    t0 = np.einsum("...i,...i", qp, r) / rr
    t1 = np.einsum("...i,...i", q[..., 1, :] - p[..., 0, :], r) / rr
    overlap = (np.maximum(t0, t1) >= 0) & (np.minimum(t0, t1) <= 1)
    hit = np.where(collinear, overlap, proper)
    hit = np.where(_is_point(r), _point_on_segment(p[..., 0, :], q), hit)
    hit = np.where(_is_point(s), _point_on_segment(q[..., 0, :], p), hit)
    return np.where(_is_point(r) & _is_point(s), np.hypot(*np.moveaxis(qp, -1, 0)) < 1e-9, hit)


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _is_point(v: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i", v, v) < 1e-18


def _point_on_segment(pt: np.ndarray, seg: np.ndarray) -> np.ndarray:
    a, b = seg[..., 0, :], seg[..., 1, :]
    d = b - a
    dd = np.maximum(np.einsum("...i,...i", d, d), 1e-24)
    t = np.clip(np.einsum("...i,...i", pt - a, d) / dd, 0.0, 1.0)
    near = a + t[..., None] * d
    return np.hypot(*np.moveaxis(pt - near, -1, 0)) < 1e-9


def hand_points_in_polygons(points: np.ndarray, polygons: PolygonSet) -> np.ndarray:
    """``points_in_polygons`` as it was written by hand: even-odd crossings of every edge."""
    q = np.atleast_2d(np.asarray(points, dtype=float))[:, None, :]  # (P, 1, 2)
    a, b = polygons.edge_a[None], polygons.edge_b[None]  # (1, E, 2)
    straddle = (a[..., 1] > q[..., 1]) != (b[..., 1] > q[..., 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = a[..., 0] + (q[..., 1] - a[..., 1]) * (b[..., 0] - a[..., 0]) / (b[..., 1] - a[..., 1])
    toggles = straddle & (q[..., 0] < x_cross)  # (P, E)
    k = len(polygons)
    counts = np.stack([np.bincount(polygons.edge_polygon[t], minlength=k) for t in toggles])
    return counts % 2 == 1


def hand_box_hits_polygons(box: np.ndarray, polygons: PolygonSet) -> np.ndarray:
    """``box_hits_polygons`` with the hand-written point-in-polygon test of its centre."""
    box = np.asarray(box, dtype=float)
    hits = np.zeros(len(polygons), bool)
    if not len(polygons):
        return hits
    reach = 0.5 * math.hypot(box[3], box[4])
    near = np.linalg.norm(polygons.centre - box[:2], axis=1) <= polygons.radius + reach
    if not near.any():
        return hits
    edges = near[polygons.edge_polygon]
    owner = polygons.edge_polygon[edges]
    a = geometry._to_box_frame(box, polygons.edge_a[edges])
    b = geometry._to_box_frame(box, polygons.edge_b[edges])
    edge_hit = geometry._segments_hit_rect(a, b, np.array([box[3] / 2, box[4] / 2]))
    hits[np.unique(owner[edge_hit])] = True
    inside = hand_points_in_polygons(box[:2], polygons)[0]
    return hits | (inside & near)


#: the hand-written version of each predicate: the criteria's own, or the one shapely replaced
HAND = {name: getattr(m, name) for m, name in HOT_PATH} | {
    "segments_intersect": hand_segments_intersect,
    "points_in_polygons": hand_points_in_polygons,
    "box_hits_polygons": hand_box_hits_polygons,
}
#: what the criteria use now: shapely, or hand-written with shapely inside
IN_USE = {"segments_intersect": "shapely", "points_in_polygons": "shapely", "box_hits_polygons": "hand+shapely"}


# ----------------------------------------------------------------------------------- recording


def record(episodes: list[tuple[str, int]], max_steps: int) -> tuple[dict[str, list], int]:
    """Run the expert on each (suite, route) (first weather, seed 0) with every hot-path call's
    arguments and answer kept: {name: [(args, answer), ...]}, and the steps run."""
    from sumodrive.harness.agents.expert import ExpertAgent
    from sumodrive.harness.core.config import load_suite
    from sumodrive.harness.eval.episode import run_episode

    calls: dict[str, list] = {name: [] for _m, name in HOT_PATH}
    originals = {name: getattr(m, name) for m, name in HOT_PATH}

    def recorder(name: str, fn: Callable) -> Callable:
        def wrapped(*args):
            out = fn(*args)
            calls[name].append((args, out))
            return out

        return wrapped

    for m, name in HOT_PATH:
        setattr(m, name, recorder(name, originals[name]))
    steps = 0
    try:
        for suite_name, route_id in episodes:
            suite = load_suite(suite_name)
            res = run_episode(suite, route_id, suite.weathers[0], 0, ExpertAgent(), max_steps=max_steps)
            print(f"recorded {suite_name} route {route_id}: {res.status}, {res.steps} steps")
            steps += res.steps
    finally:
        for m, name in HOT_PATH:
            setattr(m, name, originals[name])
    return calls, steps


# ------------------------------------------------------------------------------ shapely versions


def _ego_polygon(box: np.ndarray) -> shapely.Polygon:
    return shapely.polygons(box_corners(box))


def sh_oriented_boxes_overlap(box_a: np.ndarray, boxes_b: np.ndarray) -> np.ndarray:
    """Interiors meet: intersecting and not only touching, as the separating-axis test."""
    a, b = _ego_polygon(box_a), shapely.polygons(box_corners(np.atleast_2d(boxes_b)))
    return shapely.intersects(a, b) & ~shapely.touches(a, b)


def sh_box_hits_polygons(box: np.ndarray, polygons: np.ndarray) -> np.ndarray:
    return shapely.intersects(_ego_polygon(box), polygons)


def sh_box_hits_circles(box: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    return shapely.distance(_ego_polygon(box), shapely.points(np.atleast_2d(centres))) < np.asarray(radii, float)


def sh_segments_intersect(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """What ``geometry.segments_intersect`` is now (``shapely.intersects`` would miss a zero-length
    segment lying on the other: GEOS does not treat a two-equal-point line string as a point)."""
    return shapely.dwithin(shapely.linestrings(p), shapely.linestrings(q), 0.0)


def sh_in_convex_quad(quad: np.ndarray, points: np.ndarray) -> np.ndarray:
    return shapely.contains_xy(shapely.polygons(quad), points[..., 0], points[..., 1])


def sh_points_in_polygons(points: np.ndarray, polygons: np.ndarray) -> np.ndarray:
    """What ``geometry.points_in_polygons`` is now, on prepared polygons (K,)."""
    p = np.atleast_2d(np.asarray(points, float))
    return shapely.contains_xy(polygons[None, :], p[:, :1], p[:, 1:])


def sh_nearest_segment(xy: np.ndarray, lines: np.ndarray) -> tuple[int, float]:
    d = shapely.distance(shapely.points(xy), lines)
    k = int(np.argmin(d))
    return k, float(d[k])


def prepared_polygons(ps: PolygonSet) -> np.ndarray:
    """The polygons of a ``PolygonSet`` as prepared shapely polygons (K,)."""
    geoms = np.array([shapely.Polygon(ps.edge_a[ps.edge_polygon == k]) for k in range(len(ps))], dtype=object)
    shapely.prepare(geoms)
    return geoms


def shapely_calls(calls: dict[str, list]) -> tuple[dict[str, tuple[Callable, list]], float]:
    """For each predicate, the shapely version and its argument tuples (the built-once inputs
    made here), and the seconds spent making those."""
    cache: dict[int, object] = {}
    setup = [0.0]

    def once(key: object, make: Callable[[], object]) -> object:
        if id(key) not in cache:
            t = time.perf_counter()
            cache[id(key)] = make()
            setup[0] += time.perf_counter() - t
        return cache[id(key)]

    def lines(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        out = shapely.linestrings(np.stack([a, b], 1))
        shapely.prepare(out)
        return out

    out = {
        "oriented_boxes_overlap": (sh_oriented_boxes_overlap, [a for a, _ in calls["oriented_boxes_overlap"]]),
        "box_hits_polygons": (sh_box_hits_polygons, [
            (box, once(ps, lambda ps=ps: prepared_polygons(ps))) for (box, ps), _ in calls["box_hits_polygons"]]),
        "box_hits_circles": (sh_box_hits_circles, [a for a, _ in calls["box_hits_circles"]]),
        "segments_intersect": (sh_segments_intersect, [a for a, _ in calls["segments_intersect"]]),
        "in_convex_quad": (sh_in_convex_quad, [a for a, _ in calls["in_convex_quad"]]),
        "points_in_polygons": (sh_points_in_polygons, [
            (p, once(ps, lambda ps=ps: prepared_polygons(ps))) for (p, ps), _ in calls["points_in_polygons"]]),
        "nearest_segment": (sh_nearest_segment, [
            (xy, once(a, lambda a=a, b=b: lines(a, b))) for (xy, a, b), _ in calls["nearest_segment"]]),
    }  # fmt: skip
    return out, setup[0]


# ------------------------------------------------------------------------------------ comparing


def compare(name: str, hand: list, sh: list) -> tuple[int, float]:
    """(calls answered the same, largest absolute difference of a returned distance)."""
    same, diff = 0, 0.0
    for h, s in zip(hand, sh, strict=True):
        if name == "nearest_segment":
            same += h[0] == s[0] and h[1] == s[1]
            diff = max(diff, abs(h[1] - s[1]))
        else:
            same += bool(np.array_equal(np.asarray(h, bool), np.asarray(s, bool)))
    return same, diff


def timed(fn: Callable, arg_list: list) -> float:
    t = time.perf_counter()
    for args in arg_list:
        fn(*args)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", default="nocrash-town01-busy:5,nocrash-town02-busy:17,leaderboard-town05:0",
                    help="SUITE:ROUTE,... expert episodes to record (first weather, seed 0)")  # fmt: skip
    ap.add_argument("--max-steps", type=int, default=1500, help="steps per episode at most")
    ap.add_argument("--rounds", type=int, default=5, help="interleaved timing rounds (fastest kept)")
    args = ap.parse_args()
    episodes = [(e.rsplit(":", 1)[0], int(e.rsplit(":", 1)[1])) for e in args.episodes.split(",")]

    calls, steps = record(episodes, args.max_steps)
    hand = {name: (HAND[name], [a for a, _ in calls[name]]) for _m, name in HOT_PATH}
    used = {name: (getattr(m, name), [a for a, _ in calls[name]]) for m, name in HOT_PATH}
    sh, setup_s = shapely_calls(calls)
    for name, (fn, arg_list) in used.items():  # the recording is faithful: the same answers again
        assert compare(name, [o for _, o in calls[name]], [fn(*a) for a in arg_list])[0] == len(arg_list), name
    best = {name: [np.inf, np.inf, np.inf] for name in hand}  # hand, shapely, in use
    for _ in range(max(1, args.rounds)):
        for name in hand:
            best[name][0] = min(best[name][0], timed(*hand[name]))
            best[name][1] = min(best[name][1], timed(*sh[name]))
            best[name][2] = min(best[name][2], timed(*used[name]) if name in IN_USE else best[name][0])

    print(
        f"{steps} steps of {', '.join(f'{s} route {r}' for s, r in episodes)}; single-threaded, fastest of "
        f"{args.rounds} interleaved rounds; shapely {shapely.__version__}, GEOS {shapely.geos_version_string}"
    )
    print(f"{'predicate':23s} {'calls':>5s} {'hand us':>8s} {'shapely us':>10s} {'shapely/hand':>12s} "
          f"{'same answer':>11s} {'in use':>13s} {'in use us':>9s}  (us per call)")  # fmt: skip
    report = {}
    for name in hand:
        n = len(hand[name][1])
        h_out = [hand[name][0](*a) for a in hand[name][1]]
        same, diff = compare(name, h_out, [sh[name][0](*a) for a in sh[name][1]])
        same_used, _ = compare(name, h_out, [used[name][0](*a) for a in used[name][1]])
        h_us, s_us, u_us = (1e6 * t / n if n else 0.0 for t in best[name])
        ratio = s_us / h_us if n else None
        use = IN_USE.get(name, "hand")
        extra = ""
        if name == "nearest_segment":  # the distances differ in the last bits; the segment found?
            k_same = sum(h[0] == g[0] for h, g in zip(h_out, [sh[name][0](*a) for a in sh[name][1]], strict=True))
            extra = f"  (same segment {k_same}/{n}, largest distance difference {diff:.3g} m)"
        print(f"{name:23s} {n:5d} {h_us:8.2f} {s_us:10.2f} {ratio or 0:12.2f} {f'{same}/{n}':>11s} {use:>13s} "
              f"{u_us:9.2f}{extra}")  # fmt: skip
        report[name] = {"calls": n, "hand_us_per_call": round(h_us, 3), "shapely_us_per_call": round(s_us, 3),
                        "ratio": ratio and round(ratio, 3), "equal": same == n, "max_abs_diff": diff,
                        "in_use": use, "in_use_us_per_call": round(u_us, 3),
                        "in_use_equal_to_hand": same_used == n}  # fmt: skip
    value, baseline, in_use = (1e6 * sum(b[i] for b in best.values()) / steps for i in range(3))
    setup = 1e6 * setup_s / steps
    print(f"per step: hand-written {value:.1f} us, shapely {baseline:.1f} us (+ {setup:.1f} us of built-once "
          f"inputs), the versions in use {in_use:.1f} us")  # fmt: skip
    print(json.dumps({"metric": "criteria_predicates_us_per_step", "value": round(value, 2), "unit": "us/step",
                      "baseline": round(baseline, 2), "ratio": round(baseline / value, 3),
                      "in_use_us_per_step": round(in_use, 2), "steps": steps,
                      "predicates": report, "shapely_setup_us_per_step": round(setup, 2)}))  # fmt: skip


if __name__ == "__main__":
    main()
