"""Renderer benchmark: ms per three-camera frame (RGB + seg + depth, 300 x 300) on town01, busy.

Real SUMO snapshots; the ego moves along a planned route (several poses, one snapshot each). The
renderer (after a warm-up compile) against embree first-hit ray casting (trimesh) of the same
frame's triangles (``Renderer.scene_triangles``) through every pixel centre, in the same run.
Also a breakdown: actors + chunk culling, chunk gather + transform, rasterization, shading.

    /work/venv/bin/python benchmarks/render_bench.py [--frames 12] [--repeats 3]

Last line: {"metric": "render_ms_per_3cam_frame", "value", "unit": "ms", "baseline", "ratio", ...}.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from harness.config import get_weather
from harness.render_tool import choose_ego_pose
from harness.types import Pose, default_rig
from harness.world import World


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

    from harness.mapinfo import plan_route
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

    totals, parts = [], {"actors_cull_ms": [], "gather_ms": [], "raster_ms": [], "shade_ms": [], "seg_depth_ms": []}
    for _ in range(args.repeats):
        for snap, pose in frames:
            t0 = time.perf_counter()
            r.render(snap, pose, weather, rig)
            totals.append((time.perf_counter() - t0) * 1e3)
    # breakdown (same work, timed stage by stage)
    from render.raster import rasterize
    from render.renderer import BACKFACE_CULLING, NEAR_M, _gather_chunks

    light = lighting_from_weather(weather)
    sc = r.scene
    tri_counts = []
    for snap, pose in frames:
        t0 = time.perf_counter()
        g = r.frame_geometry(snap, pose, rig)
        t1 = time.perf_counter()
        parts["actors_cull_ms"].append((t1 - t0) * 1e3)
        gt = rt = st = sd = 0.0
        ntri = 0
        for ci, view in enumerate(g.views):
            a = time.perf_counter()
            cs = view.chunks
            nv = int(np.sum(sc.chunk_vert_start[cs + 1] - sc.chunk_vert_start[cs]))
            nf = int(np.sum(sc.chunk_face_start[cs + 1] - sc.chunk_face_start[cs]))
            vcam, fcam, fmap = np.empty((nv, 3)), np.empty((nf, 3), np.int32), np.empty(nf, np.int64)
            rot = np.ascontiguousarray(view.world_to_camera[:3, :3])
            trans = np.ascontiguousarray(view.world_to_camera[:3, 3])
            _gather_chunks(cs, sc.chunk_vert_start, sc.chunk_face_start, sc.vertices, sc.faces, rot, trans,
                           vcam, fcam, fmap)  # fmt: skip
            av = g.actors.vertices @ rot.T + trans
            af = g.actors.faces[view.actor_faces].astype(np.int32)
            b = time.perf_counter()
            spec = view.spec
            depth, fidx = rasterize(vcam, fcam, view.K, spec.width_px, spec.height_px, NEAR_M, BACKFACE_CULLING)
            if len(af):
                rasterize(av, af, view.K, spec.width_px, spec.height_px, NEAR_M, BACKFACE_CULLING, depth, fidx,
                          face_offset=nf)  # fmt: skip
            c = time.perf_counter()
            hit = fidx >= 0
            table = np.concatenate([sc.label[fmap], g.actors.label[view.actor_faces], [13]])
            table[np.where(hit, fidx, len(table) - 1)].astype(np.uint8)
            np.where(hit, depth, np.float32(1000.0)).astype(np.float32)
            d = time.perf_counter()
            ac = view.actor_faces
            rgb = shade(fidx, depth, fmap, nf, (sc.color, sc.material, sc.normal),
                        (g.actors.color[ac], g.actors.material[ac], g.actors.normal[ac]), sc.lamp, g.lamp_rgb,
                        np.linalg.inv(view.world_to_camera), view.K, light)  # fmt: skip
            add_rain(rgb, light.rain_intensity, 0, 0, ci)
            e = time.perf_counter()
            gt, rt, sd, st = gt + b - a, rt + c - b, sd + d - c, st + e - d
            ntri += nf + len(af)
        parts["gather_ms"].append(gt * 1e3)
        parts["raster_ms"].append(rt * 1e3)
        parts["seg_depth_ms"].append(sd * 1e3)
        parts["shade_ms"].append(st * 1e3)
        tri_counts.append(ntri)

    ray_ms = []
    for snap, pose in frames[: max(3, len(frames) // 3)]:
        verts, faces, _labels = r.scene_triangles(snap, pose, rig)
        ray_ms.append(_raycast_frame(verts, faces, rig, pose))

    value = float(np.median(totals))
    baseline = float(np.median(ray_ms))
    breakdown = {k: round(float(np.median(v)), 3) for k, v in parts.items()}
    print(f"renderer: {value:.2f} ms / 3-camera frame (median of {len(totals)}), breakdown {breakdown}")
    print(f"embree raycast: {baseline:.2f} ms / 3-camera frame (median of {len(ray_ms)})")
    print(f"triangles rasterized per frame (3 cameras): median {int(np.median(tri_counts))}; "
          f"static scene {sc.n_faces} in {sc.n_chunks} chunks")  # fmt: skip
    print(json.dumps({"metric": "render_ms_per_3cam_frame", "value": round(value, 3), "unit": "ms",
                      "baseline": round(baseline, 3), "ratio": round(baseline / value, 2),
                      "triangles_per_frame": int(np.median(tri_counts)), **breakdown}))  # fmt: skip


if __name__ == "__main__":
    main()
