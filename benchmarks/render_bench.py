"""Renderer benchmark: ms per three-camera frame (RGB + seg + depth, 300 x 300) on town01, busy.

Real SUMO snapshots; the ego moves along a planned route (several poses, one snapshot each). The
renderer (after a warm-up compile) against embree first-hit ray casting (trimesh) of the same
frame's triangles (``Renderer.scene_triangles``) through every pixel centre, in the same run.
Also a breakdown (actors + lamps, culling + transform + rasterization, seg/depth, shading + rain)
and whole render calls at 96 x 96 and 192 x 192, all modalities and seg + depth only.

    python benchmarks/render_bench.py [--frames 12] [--repeats 3]

from the repository root, in the environment the README installs (``pip install -e ".[test]"`` brings
embreex for the baseline).

Last line: {"metric": "render_ms_per_3cam_frame", "value", "unit": "ms", "baseline", "ratio", ...}.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from harness.core.config import get_weather
from harness.core.types import CameraSpec, Pose, default_rig
from harness.runs.render_tool import choose_ego_pose
from harness.sim.world import World


def _raycast_frame(verts, faces, rig, pose) -> float:
    import trimesh
    from trimesh.ray.ray_pyembree import RayMeshIntersector

    from render.camera import intrinsics, world_to_camera

    t0 = time.perf_counter()
    mesh = trimesh.Trimesh(verts, faces, process=False)
    inter = RayMeshIntersector(mesh)
    for cam in rig:
        K, w2c = intrinsics(cam), world_to_camera(pose, cam)
        rot = w2c[:3, :3]
        origin = -rot.T @ w2c[:3, 3]
        v, u = np.meshgrid(np.arange(cam.height_px) + 0.5, np.arange(cam.width_px) + 0.5, indexing="ij")
        d = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u)], -1).reshape(-1, 3)
        d = d @ rot
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        loc, ray, tri = inter.intersects_location(np.broadcast_to(origin, d.shape), d, multiple_hits=False)
        del loc, ray, tri
    return (time.perf_counter() - t0) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=12)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()

    from harness.maps.mapinfo import plan_route
    from render.renderer import Renderer
    from render.shading import add_rain, lighting_from_weather, shade

    rig = default_rig()
    weather = get_weather("ClearNoon")
    frames = []
    with World("town01", "busy", seed=0) as w:
        snap = w.step()
        for _ in range(40):
            snap = w.step()
        m = w.map
        start, _ = choose_ego_pose(m, snap, 0)
        lane = m.nearest_lane((start.x_m, start.y_m))[0]
        goal = max(m.drivable_lanes(), key=lambda ln: np.hypot(*(ln.shape[0] - lane.shape[0])))
        route = plan_route("town01", lane.id, 0.0, goal.id, goal.length_m / 2)
        idx = np.linspace(0, len(route.xy) - 1, args.frames).astype(int)
        for i in idx:
            snap = w.step()
            frames.append((snap, Pose(float(route.xy[i, 0]), float(route.xy[i, 1]), float(route.heading[i]))))
    r = Renderer(m)
    r.render(frames[0][0], frames[0][1], weather, rig)  # compile / warm up

    totals, parts = [], {"actors_ms": [], "raster_ms": [], "seg_depth_ms": [], "shade_ms": []}
    for _ in range(args.repeats):
        for snap, pose in frames:
            t0 = time.perf_counter()
            r.render(snap, pose, weather, rig)
            totals.append((time.perf_counter() - t0) * 1e3)
    # other sizes and modalities: whole render calls
    extra = {}
    for size in (96, 192):
        small = tuple(CameraSpec(c.name, size, size, c.fov_deg, c.yaw_deg, c.x_m, c.y_m, c.z_m) for c in rig)
        for mods, tag in ((frozenset({"rgb", "seg", "depth"}), "all"), (frozenset({"seg", "depth"}), "seg_depth")):
            r.render(frames[0][0], frames[0][1], weather, small, mods)
            ts = []
            for _ in range(args.repeats):
                for snap, pose in frames:
                    t0 = time.perf_counter()
                    r.render(snap, pose, weather, small, mods)
                    ts.append((time.perf_counter() - t0) * 1e3)
            extra[f"ms_{size}px_{tag}"] = round(float(np.median(ts)), 3)
    # breakdown (same work, timed stage by stage)
    from render.actors import build_actors, lamp_colors
    from render.camera import intrinsics, world_to_camera
    from render.renderer import seg_depth

    light = lighting_from_weather(weather)
    sc = r.scene
    tri_counts = []
    for snap, pose in frames:
        t0 = time.perf_counter()
        a = build_actors(snap)
        lamp_rgb = lamp_colors(sc, snap)
        t1 = time.perf_counter()
        parts["actors_ms"].append((t1 - t0) * 1e3)
        rt = st = sd = 0.0
        for ci, spec in enumerate(rig):
            w2c, K = world_to_camera(pose, spec), intrinsics(spec)
            b = time.perf_counter()
            depth, fidx = r.rasterize_view(a, spec, w2c, K)
            c = time.perf_counter()
            seg, dm = np.empty(fidx.shape, np.uint8), np.empty(fidx.shape, np.float32)
            seg_depth(fidx, depth, sc.label, a.label, True, True, seg, dm)
            d = time.perf_counter()
            rgb = shade(fidx, depth, sc.n_faces, (sc.color, sc.material, sc.normal), (a.color, a.material, a.normal),
                        sc.lamp, lamp_rgb, np.linalg.inv(w2c), K, light)  # fmt: skip
            add_rain(rgb, light.rain_intensity, 0, 0, ci)
            e = time.perf_counter()
            rt, sd, st = rt + c - b, sd + d - c, st + e - d
        parts["raster_ms"].append(rt * 1e3)
        parts["seg_depth_ms"].append(sd * 1e3)
        parts["shade_ms"].append(st * 1e3)
        tri_counts.append(sum(len(f) for f in r.scene_triangles(snap, pose, rig)[1:2]))

    ray_ms = []
    for snap, pose in frames[: max(3, len(frames) // 3)]:
        verts, faces, _labels = r.scene_triangles(snap, pose, rig)
        ray_ms.append(_raycast_frame(verts, faces, rig, pose))

    value = float(np.median(totals))
    baseline = float(np.median(ray_ms))
    breakdown = {k: round(float(np.median(v)), 3) for k, v in parts.items()}
    print(f"renderer: {value:.2f} ms / 3-camera frame (median of {len(totals)}), breakdown {breakdown}")
    print(f"embree raycast: {baseline:.2f} ms / 3-camera frame (median of {len(ray_ms)})")
    print(f"whole render calls at other sizes / modalities (median ms per 3-camera frame): {extra}")
    print(f"triangles handed to the rasterizer per frame (union of 3 cameras): median {int(np.median(tri_counts))}; "
          f"static scene {sc.n_faces} in {sc.n_chunks} chunks")  # fmt: skip
    print(json.dumps({"metric": "render_ms_per_3cam_frame", "value": round(value, 3), "unit": "ms",
                      "baseline": round(baseline, 3), "ratio": round(baseline / value, 2),
                      "triangles_per_frame": int(np.median(tri_counts)), **breakdown, **extra}))  # fmt: skip


if __name__ == "__main__":
    main()
