"""``sumodrive render``: run a town's traffic for a while and render the default rig to a folder.

The ego camera is not a SUMO vehicle: its pose is put on a drivable lane chosen from the seed (at
40 % of the lane's length, among the lanes with the most traffic around that point and no vehicle
on the spot). Files: ``rgb_{cam}.png``, ``seg_{cam}.png`` (label ids), ``seg_{cam}_color.png``,
``depth_{cam}.png`` (CARLA 24-bit), ``depth_{cam}.npy``, ``sheet.png`` (cameras left, central, right
side by side; rows RGB / segmentation colours / log depth), and with ``dump_scene`` ``scene.npz``
(the triangles rasterized, world frame, with each camera's K and world_to_camera).
"""

from __future__ import annotations

import io
import math
import zlib
from pathlib import Path

import numpy as np

from sumodrive.harness.core.atomic import atomic_write_bytes
from sumodrive.harness.core.config import get_weather
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import RENDER, prepare_out
from sumodrive.harness.core.types import Pose, Snapshot, default_rig
from sumodrive.harness.maps.mapinfo import MapInfo

EGO_LANE_FRACTION = 0.4
MIN_CLEARANCE_M = 7.0  # [m] no vehicle centre this close to the ego camera's spot
TRAFFIC_RADIUS_M = 60.0  # [m] traffic counted around candidate spots


def choose_ego_pose(mapinfo: MapInfo, snapshot: Snapshot, seed: int) -> tuple[Pose, str]:
    """A deterministic ego pose on a drivable lane near traffic: (pose, lane id)."""
    lanes = [ln for ln in mapinfo.drivable_lanes() if ln.length_m > 30.0]
    if not lanes:
        raise SumodriveError(f"{mapinfo.town} has no drivable lane longer than 30 m")
    veh = np.asarray(snapshot.vehicle_xyz, float).reshape(-1, 3)[:, :2]
    ped = np.asarray(snapshot.pedestrian_xyz, float).reshape(-1, 3)[:, :2]
    cands = []
    for ln in lanes:
        d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(ln.shape, axis=0).T))]
        s = EGO_LANE_FRACTION * d[-1]
        k = int(np.clip(np.searchsorted(d, s, side="right") - 1, 0, len(ln.shape) - 2))
        p = np.array([np.interp(s, d, ln.shape[:, 0]), np.interp(s, d, ln.shape[:, 1])])
        v = ln.shape[k + 1] - ln.shape[k]
        heading = math.atan2(v[1], v[0])
        dist = np.hypot(*(veh - p).T) if len(veh) else np.full(1, np.inf)
        if dist.min() < MIN_CLEARANCE_M:
            continue
        fwd = np.array([math.cos(heading), math.sin(heading)])
        ahead = (veh - p) @ fwd > 0.0 if len(veh) else np.zeros(0, bool)
        score = int(np.sum((dist < TRAFFIC_RADIUS_M) & ahead)) * 2 + int(np.sum(dist < TRAFFIC_RADIUS_M))
        if len(ped):
            score += int(np.sum(np.hypot(*(ped - p).T) < 30.0))
        cands.append((score, ln.id, Pose(float(p[0]), float(p[1]), heading)))
    if not cands:
        raise SumodriveError(f"no free spot for the ego camera in {mapinfo.town}")
    cands.sort(key=lambda c: (-c[0], c[1]))
    top = cands[: min(5, len(cands))]
    rng = np.random.default_rng([abs(int(seed)), zlib.crc32(mapinfo.town.encode())])
    score, lane_id, pose = top[int(rng.integers(len(top)))]
    del score
    return pose, lane_id


def depth_preview(depth: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 log-scaled grey of ``depth (H, W)`` metres: white at 1 m, black at 1000 m."""
    d = np.clip(np.asarray(depth, float), 1.0, 1000.0)
    g = (255.0 * (1.0 - np.log(d) / np.log(1000.0))).astype(np.uint8)
    return np.repeat(g[..., None], 3, axis=2)


def contact_sheet(frames: dict[str, dict[str, np.ndarray]], order=("left", "central", "right")) -> np.ndarray:
    """(3H, 3W, 3) uint8: cameras side by side; rows RGB / segmentation colours / depth."""
    from sumodrive.render.io import colorize_seg

    rows = []
    for key in ("rgb", "seg", "depth"):
        cells = []
        for cam in order:
            f = frames[cam]
            if key == "rgb":
                cells.append(f["rgb"])
            elif key == "seg":
                cells.append(colorize_seg(f["seg"]))
            else:
                cells.append(depth_preview(f["depth"]))
        rows.append(np.concatenate(cells, axis=1))
    return np.concatenate(rows, axis=0)


def render_to_folder(
    town: str,
    weather: str,
    seed: int,
    density: str,
    warmup_steps: int,
    out_dir: str | Path,
    dump_scene: bool = False,
    export_scene: str | Path | None = None,
    progress: bool = False,
) -> list[Path]:
    """Run ``town`` with ``density`` traffic for ``warmup_steps`` steps, render the default rig and
    write the frames into ``out_dir``; returns the paths written. ``export_scene``: also write the
    static town and the frame's actors as binary glTF there (``render.export``). ``progress``: a
    bar of the warm-up steps on stderr."""
    from sumodrive.harness.core.progress import progress_bar
    from sumodrive.harness.sim.world import World
    from sumodrive.render import io as rio
    from sumodrive.render.camera import intrinsics
    from sumodrive.render.renderer import BACKFACE_CULLING, Renderer

    w = get_weather(weather)
    if export_scene is not None and Path(export_scene).suffix.lower() != ".glb":
        raise SumodriveError(f"--export-scene writes binary glTF: give a .glb file name, got {export_scene}")
    out = prepare_out(out_dir, RENDER)
    with (
        World(town, density, seed=seed) as world,  # started before the bar: its errors print on a line of their own
        progress_bar(int(warmup_steps), "warm-up", "step", progress and int(warmup_steps) > 0) as bar,
    ):
        snap = world.snapshot()
        for _ in range(int(warmup_steps)):
            snap = world.step()
            bar.update()
        mapinfo = world.map
    pose, _lane = choose_ego_pose(mapinfo, snap, seed)
    rig = default_rig()
    renderer = Renderer(mapinfo)
    frames = renderer.render(snap, pose, w, rig, seed=seed, step=int(warmup_steps))
    written: list[Path] = []
    for cam in rig:
        f = frames[cam.name]
        for name, saver, data in (
            (f"rgb_{cam.name}.png", rio.save_rgb_png, f["rgb"]),
            (f"seg_{cam.name}.png", rio.save_seg_png, f["seg"]),
            (f"seg_{cam.name}_color.png", rio.save_seg_color_png, f["seg"]),
            (f"depth_{cam.name}.png", rio.save_depth_png, f["depth"]),
            (f"depth_{cam.name}.npy", rio.save_depth_npy, f["depth"]),
        ):
            saver(out / name, data)
            written.append(out / name)
    rio.save_rgb_png(out / "sheet.png", contact_sheet(frames, tuple(c.name for c in rig)))
    written.append(out / "sheet.png")
    if dump_scene:
        from sumodrive.render.camera import world_to_camera

        verts, faces, labels = renderer.scene_triangles(snap, pose, rig)
        arrays = {"vertices": verts, "faces": faces, "labels": labels,
                  "backface_culling": np.bool_(BACKFACE_CULLING)}  # fmt: skip
        for cam in rig:
            arrays[f"{cam.name}_K"] = intrinsics(cam)
            arrays[f"{cam.name}_world_to_camera"] = world_to_camera(pose, cam)
        buf = io.BytesIO()
        np.savez(buf, **arrays)
        atomic_write_bytes(out / "scene.npz", buf.getvalue())
        written.append(out / "scene.npz")
    if export_scene is not None:
        from sumodrive.render.actors import build_actors
        from sumodrive.render.export import scene_glb

        path = Path(export_scene)
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, scene_glb(renderer.scene, build_actors(snap)))
        written.append(path)
    return written
