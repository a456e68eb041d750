"""Rasterizer benchmark: ms per three-camera frame, numba z-buffer vs embree first-hit ray casting.

Scene (~20k triangles, seeded): a 600 m x 600 m ground grid, boxes as buildings along blocks and
boxes as cars on the roads. The default rig (left / central / right, 300 x 300, 60 deg) at the
origin. Both methods render every triangle for every camera (no chunk culling) in the same run.

    /work/venv/bin/python benchmarks/raster_bench.py [--repeats 30]

Last line: {"metric": "raster_ms_per_3cam_frame", "value", "unit": "ms", "baseline", "ratio", ...}.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from sumodrive.harness.core.types import Pose, default_rig
from sumodrive.render.camera import intrinsics, world_to_camera
from sumodrive.render.raster import rasterize, transform_points


def _boxes_mesh(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned boxes ``lo, hi (N, 3)`` -> vertices (8N, 3), faces (12N, 3) outward CCW."""
    n = lo.shape[0]
    bits = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)  # (8, 3)
    verts = lo[:, None, :] + bits[None] * (hi - lo)[:, None, :]  # (N, 8, 3)
    quads = [(0, 4, 5, 1), (2, 3, 7, 6), (0, 1, 3, 2), (4, 6, 7, 5), (0, 2, 6, 4), (1, 5, 7, 3)]
    tri = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], dtype=np.int32)  # (12, 3)
    faces = tri[None] + 8 * np.arange(n, dtype=np.int32)[:, None, None]
    return verts.reshape(-1, 3), faces.reshape(-1, 3)


def build_scene(seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Synthetic town: vertices (V, 3) float64 world metres, faces (F, 3) int32."""
    rng = np.random.default_rng(seed)
    n = 60
    xs = np.linspace(-300.0, 300.0, n + 1)
    gx, gy = np.meshgrid(xs, xs, indexing="ij")
    gv = np.stack([gx, gy, np.zeros_like(gx)], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a = (i * (n + 1) + j).ravel()
    gf = np.concatenate([np.stack([a, a + n + 1, a + n + 2], 1), np.stack([a, a + n + 2, a + 1], 1)]).astype(np.int32)
    # Buildings: 500 boxes in 80 m blocks, off the roads (roads along x = 0 and y = 0 mod 80 m).
    centre = rng.uniform(-280.0, 280.0, (500, 2))
    road = np.abs(((centre + 40.0) % 80.0) - 40.0) < 14.0
    centre[road] += 20.0
    size = rng.uniform([8.0, 8.0, 6.0], [20.0, 20.0, 40.0], (500, 3))
    blo = np.column_stack([centre - size[:, :2] / 2, np.zeros(500)])
    bhi = np.column_stack([centre + size[:, :2] / 2, size[:, 2]])
    # Cars: 550 boxes on the roads.
    along = rng.uniform(-290.0, 290.0, 550)
    line = rng.integers(-3, 4, 550) * 80.0 + rng.choice([-3.5, 3.5], 550)
    on_x = rng.random(550) < 0.5
    cxy = np.where(on_x[:, None], np.column_stack([along, line]), np.column_stack([line, along]))
    cxy[np.hypot(cxy[:, 0], cxy[:, 1]) < 4.0] += 8.0  # keep the ego's spot free
    half = np.where(on_x[:, None], [2.3, 0.9], [0.9, 2.3])
    clo = np.column_stack([cxy - half, np.zeros(550)])
    chi = np.column_stack([cxy + half, np.full(550, 1.5)])
    bv, bf = _boxes_mesh(blo, bhi)
    cv, cf = _boxes_mesh(clo, chi)
    verts = np.concatenate([gv, bv, cv])
    faces = np.concatenate([gf, bf + len(gv), cf + len(gv) + len(bv)]).astype(np.int32)
    return verts, faces


def raster_frame(verts, faces, mats, Ks, w, h, cull=False):
    out = []
    for m, K in zip(mats, Ks, strict=True):
        out.append(rasterize(transform_points(verts, m), faces, K, w, h, cull_backfaces=cull))
    return out


def _median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * float(np.median(times))


def raycast_frame(intersector, mats, Ks, w, h):
    out = []
    v, u = np.meshgrid(np.arange(h) + 0.5, np.arange(w) + 0.5, indexing="ij")
    for m, K in zip(mats, Ks, strict=True):
        d_cam = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u)], -1)
        rot, t = m[:3, :3], m[:3, 3]
        dirs = d_cam.reshape(-1, 3) @ rot  # R^T d
        origin = -rot.T @ t
        tri = intersector.intersects_first(np.broadcast_to(origin, dirs.shape), dirs)
        out.append(tri.reshape(h, w))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--raycast-repeats", type=int, default=3)
    args = parser.parse_args()

    import trimesh
    from trimesh.ray.ray_pyembree import RayMeshIntersector

    verts, faces = build_scene()
    rig = default_rig()
    pose = Pose(0.0, 3.5, 0.0)
    mats = [world_to_camera(pose, spec) for spec in rig]
    Ks = [intrinsics(spec) for spec in rig]
    w, h = rig[0].width_px, rig[0].height_px

    frames = raster_frame(verts, faces, mats, Ks, w, h)  # compile / warm up
    raster_ms = _median_ms(lambda: raster_frame(verts, faces, mats, Ks, w, h), args.repeats)
    culled = raster_frame(verts, faces, mats, Ks, w, h, cull=True)
    cull_ms = _median_ms(lambda: raster_frame(verts, faces, mats, Ks, w, h, cull=True), args.repeats)
    same_culled = float(np.mean([np.mean(a[1] == b[1]) for a, b in zip(frames, culled, strict=True)]))

    mesh = trimesh.Trimesh(verts, faces, process=False)
    intersector = RayMeshIntersector(mesh)
    hits = raycast_frame(intersector, mats, Ks, w, h)  # builds the BVH
    ray_ms = _median_ms(lambda: raycast_frame(intersector, mats, Ks, w, h), args.raycast_repeats)

    agree = float(np.mean([np.mean(f == r) for (_, f), r in zip(frames, hits, strict=True)]))
    coverage = float(np.mean([np.mean(f >= 0) for _, f in frames]))
    print(f"scene: {len(faces)} triangles, {len(verts)} vertices; 3 cameras {w}x{h}")
    print(f"numba raster: {raster_ms:.2f} ms / 3-camera frame (median of {args.repeats})")
    print(f"numba raster, back faces culled: {cull_ms:.2f} ms (same pixels as unculled: {same_culled:.4f})")
    print(f"embree raycast: {ray_ms:.2f} ms / 3-camera frame (median of {args.raycast_repeats})")
    print(f"front-face agreement with ray casting: {agree:.4f}; pixel coverage {coverage:.3f}")
    result = {
        "metric": "raster_ms_per_3cam_frame",
        "value": round(raster_ms, 3),
        "unit": "ms",
        "baseline": round(ray_ms, 3),
        "ratio": round(ray_ms / raster_ms, 2),
        "value_backface_culled": round(cull_ms, 3),
        "triangles": int(len(faces)),
        "face_agreement": round(agree, 4),
    }
    print(json.dumps(result))


if __name__ == "__main__":
    main()
