"""The renderer against an independent oracle: embree ray casting of the dumped scene.npz.

For each town a real frame (SUMO traffic, a few warm-up steps) is rendered and dumped by the render
tool; rays through every pixel centre of every camera are cast into the dumped triangles with
trimesh's embree intersector. Away from silhouettes, labels must agree on >= 99 % of pixels and
depth (along the optical axis) within 1 % on >= 99 % of pixels. The renderer culls back faces and the
ray caster does not, so the comparison also shows that no visible surface is a back face; the ray
caster's first hits are checked to be front faces as well.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("embreex")
import trimesh  # noqa: E402
from trimesh.ray.ray_pyembree import RayMeshIntersector  # noqa: E402

from sumodrive.harness.core.types import default_rig  # noqa: E402
from sumodrive.harness.runs.render_tool import render_to_folder  # noqa: E402
from sumodrive.render import io as rio  # noqa: E402
from sumodrive.render.labels import SKY  # noqa: E402
from sumodrive.render.renderer import BACKFACE_CULLING  # noqa: E402

SKY_DEPTH_M = 1000.0


def raycast(scene: dict, cam_name: str, width: int, height: int) -> tuple[np.ndarray, np.ndarray, float]:
    """(label (H, W) uint8, depth (H, W) float64 along the optical axis, share of the hits that are
    front faces: counter-clockwise seen from the camera) by embree first hits."""
    mesh = trimesh.Trimesh(scene["vertices"], scene["faces"], process=False)
    K = scene[f"{cam_name}_K"]
    w2c = scene[f"{cam_name}_world_to_camera"]
    rot, t = w2c[:3, :3], w2c[:3, 3]
    origin = -rot.T @ t
    v, u = np.meshgrid(np.arange(height) + 0.5, np.arange(width) + 0.5, indexing="ij")
    d_cam = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u)], axis=-1).reshape(-1, 3)
    d_world = d_cam @ rot  # (N, 3) = rot.T @ d_cam per ray
    dirs = d_world / np.linalg.norm(d_world, axis=1, keepdims=True)
    origins = np.broadcast_to(origin, dirs.shape).copy()
    loc, ray, tri = RayMeshIntersector(mesh).intersects_location(origins, dirs, multiple_hits=False)
    label = np.full(width * height, SKY, dtype=np.uint8)
    depth = np.full(width * height, SKY_DEPTH_M)
    label[ray] = scene["labels"][tri]
    depth[ray] = (loc - origin) @ rot[2]
    v = scene["vertices"]
    f = scene["faces"][tri]
    normal = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    front = float(np.mean(np.einsum("ij,ij->i", normal, dirs[ray]) < 0.0)) if len(ray) else 1.0
    return label.reshape(height, width), depth.reshape(height, width), front


def interior_mask(label: np.ndarray, depth: np.ndarray, jump: float = 0.03) -> np.ndarray:
    """Pixels whose 3x3 neighbourhood holds one label and no relative depth jump above ``jump``."""
    h, w = label.shape
    lp = np.pad(label, 1, mode="edge")
    dp = np.pad(depth, 1, mode="edge")
    ok = np.ones((h, w), dtype=bool)
    for dy in range(3):
        for dx in range(3):
            nl = lp[dy : dy + h, dx : dx + w]
            nd = dp[dy : dy + h, dx : dx + w]
            ok &= nl == label
            ok &= np.abs(nd - depth) <= jump * np.minimum(nd, depth)
    return ok


@pytest.mark.parametrize("town", ["town01", "town02", "town05"])
def test_renderer_matches_embree_ray_casting(town, tmp_path):
    render_to_folder(town, "ClearNoon", seed=3, density="regular", warmup_steps=20, out_dir=tmp_path,
                     dump_scene=True)  # fmt: skip
    scene = dict(np.load(tmp_path / "scene.npz"))
    assert scene["vertices"].dtype == np.float64 and scene["vertices"].shape[1] == 3
    assert scene["faces"].shape[1] == 3 and scene["labels"].shape == (scene["faces"].shape[0],)
    assert bool(scene["backface_culling"]) == BACKFACE_CULLING
    for cam in default_rig():
        seg = rio.load_seg_png(tmp_path / f"seg_{cam.name}.png")
        depth = rio.load_depth_npy(tmp_path / f"depth_{cam.name}.npy")
        rc_label, rc_depth, front = raycast(scene, cam.name, cam.width_px, cam.height_px)
        assert front >= 0.999, f"{town}/{cam.name}: only {front:.4f} of the ray hits are front faces"
        keep = interior_mask(seg, depth) & interior_mask(rc_label, rc_depth)
        assert keep.mean() > 0.6, f"{town}/{cam.name}: too few interior pixels ({keep.mean():.2f})"
        label_agree = np.mean(seg[keep] == rc_label[keep])
        rel = np.abs(depth[keep] - rc_depth[keep]) / rc_depth[keep]
        depth_agree = np.mean(rel <= 0.01)
        assert label_agree >= 0.99, f"{town}/{cam.name}: labels agree on {label_agree:.4f}"
        assert depth_agree >= 0.99, f"{town}/{cam.name}: depth within 1 % on {depth_agree:.4f}"
        # not a vacuous comparison: the frame shows several classes and some sky
        assert len(np.unique(seg[keep])) >= 3
