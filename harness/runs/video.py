"""Replay videos: the three cameras (rendered by ``render.renderer``) above a bird's-eye view.

The bird's-eye view is drawn with cv2, north up, centred on the ego: drivable lanes, sidewalks
and crossings, buildings, the planned route, every vehicle and pedestrian as a box, each
traffic-light stop line coloured by its state, the ego's trail, and a text overlay with the time,
command, speed, control and the infractions charged so far. Drawing is pure: arrays in, image out.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

from sumodrive.harness.core.types import COMMAND_NAMES
from sumodrive.harness.eval.criteria.geometry import box_corners

log = logging.getLogger(__name__)

BEV_RANGE_M = 70.0  # [m] side of the square the bird's-eye view shows
# BGR colours
GROUND, ROAD, SIDEWALK, CROSSING = (70, 92, 70), (80, 80, 80), (150, 150, 150), (185, 185, 185)
BUILDING, TREE, ROUTE, TRAIL = (60, 90, 140), (40, 120, 40), (200, 120, 30), (0, 220, 255)
EGO, PEDESTRIAN, TEXT = (40, 40, 230), (0, 150, 255), (255, 255, 255)
LIGHT = {"r": (0, 0, 255), "y": (0, 215, 255), "g": (0, 200, 0), "G": (0, 255, 0)}


@dataclass(frozen=True)
class BevLayer:
    """The static part of a town's bird's-eye view: ``image`` (H, W, 3) uint8 BGR at ``ppm``
    pixels per metre; world (x, y) maps to pixel ((x - x0) * ppm, (y0 - y) * ppm)."""

    image: np.ndarray
    ppm: float
    x0: float
    y0: float

    def px(self, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, float).reshape(-1, 2)
        return np.column_stack([(xy[:, 0] - self.x0) * self.ppm, (self.y0 - xy[:, 1]) * self.ppm])


def _pts(layer: BevLayer, xy) -> np.ndarray:
    return np.round(layer.px(xy)).astype(np.int32).reshape(-1, 1, 2)


@lru_cache(maxsize=4)
def _static_layer_cached(town: str, ppm: float, route_key: bytes) -> BevLayer:
    from sumodrive.harness.maps.mapinfo import LANE_CROSSING, LANE_DRIVE, LANE_SIDEWALK, LANE_WALKINGAREA, load_map

    m = load_map(town)
    route_xy = np.frombuffer(route_key, dtype=np.float64).reshape(-1, 2)
    xmin, ymin, xmax, ymax = m.bounds
    pad = BEV_RANGE_M
    x0, y0 = xmin - pad, ymax + pad
    w, h = int(math.ceil((xmax - xmin + 2 * pad) * ppm)), int(math.ceil((ymax - ymin + 2 * pad) * ppm))
    layer = BevLayer(np.empty((h, w, 3), np.uint8), ppm, x0, y0)
    img = layer.image
    img[:] = GROUND
    for kind, colour in ((LANE_WALKINGAREA, SIDEWALK), (LANE_SIDEWALK, SIDEWALK), (LANE_DRIVE, ROAD),
                         (LANE_CROSSING, CROSSING)):  # fmt: skip
        for lane in (ln for ln in m.lanes if ln.kind == kind):
            thick = max(1, int(round(lane.width_m * ppm)))
            cv2.polylines(img, [_pts(layer, lane.shape)], False, colour, thick, cv2.LINE_AA)
    for mk in m.markings:
        colour = (0, 200, 230) if "yellow" in mk.kind else (235, 235, 235)
        cv2.polylines(img, [_pts(layer, mk.polyline)], False, colour, 1, cv2.LINE_AA)
    for footprint, *_ in m.scenery.buildings:
        cv2.fillPoly(img, [_pts(layer, footprint)], BUILDING, cv2.LINE_AA)
    for t in m.scenery.trees:
        cv2.circle(img, tuple(_pts(layer, t[:2])[0, 0]), max(1, int(t[3] * ppm * 0.6)), TREE, -1, cv2.LINE_AA)
    if len(route_xy) > 1:
        cv2.polylines(img, [_pts(layer, route_xy)], False, ROUTE, max(1, int(0.6 * ppm)), cv2.LINE_AA)
    return layer


def static_layer(town: str, ppm: float, route_xy: np.ndarray) -> BevLayer:
    """The town's static bird's-eye layer with ``route_xy`` (N, 2) drawn on it (cached)."""
    return _static_layer_cached(town, float(ppm), np.ascontiguousarray(route_xy, np.float64).tobytes())


def draw_bev(layer: BevLayer, snapshot, ego, trail_xy: np.ndarray, size_px: int) -> np.ndarray:
    """(size_px, size_px, 3) BGR bird's-eye view around ``ego`` (x_m, y_m, heading_rad) for one
    ``snapshot``; ``trail_xy`` (K, 2) the ego's past positions."""
    from sumodrive.harness.sim.world import EGO_LENGTH_M, EGO_WIDTH_M

    half = int(round(BEV_RANGE_M * layer.ppm / 2))
    cx, cy = np.round(layer.px([ego.x_m, ego.y_m])[0]).astype(int)
    img = layer.image[cy - half : cy + half, cx - half : cx + half].copy()
    shift = np.array([cx - half, cy - half])

    def pts(xy):
        return (np.round(layer.px(xy)) - shift).astype(np.int32).reshape(-1, 1, 2)

    for i, state in enumerate(snapshot.light_state):
        colour = LIGHT.get(str(state), (200, 200, 200))
        cv2.polylines(img, [pts(snapshot.light_stop_line[i])], False, colour, max(2, int(0.5 * layer.ppm)))
    if len(trail_xy) > 1:
        cv2.polylines(img, [pts(trail_xy)], False, TRAIL, max(1, int(0.3 * layer.ppm)), cv2.LINE_AA)
    for i in range(len(snapshot.vehicle_ids)):
        x, y, _z = snapshot.vehicle_xyz[i]
        corners = box_corners([x, y, snapshot.vehicle_heading[i], *snapshot.vehicle_size[i, :2]])
        colour = tuple(int(c) for c in snapshot.vehicle_color[i][::-1])
        cv2.fillPoly(img, [pts(corners)], colour, cv2.LINE_AA)
        cv2.polylines(img, [pts(corners)], True, (20, 20, 20), 1, cv2.LINE_AA)
    for i in range(len(snapshot.pedestrian_ids)):
        x, y, _z = snapshot.pedestrian_xyz[i]
        size = np.maximum(snapshot.pedestrian_size[i, :2], 0.5)
        cv2.fillPoly(img, [pts(box_corners([x, y, snapshot.pedestrian_heading[i], *size]))], PEDESTRIAN)
    ego_box = box_corners([ego.x_m, ego.y_m, ego.heading_rad, EGO_LENGTH_M, EGO_WIDTH_M])
    cv2.fillPoly(img, [pts(ego_box)], EGO, cv2.LINE_AA)
    nose = [
        ego.x_m + math.cos(ego.heading_rad) * EGO_LENGTH_M / 2,
        ego.y_m + math.sin(ego.heading_rad) * EGO_LENGTH_M / 2,
    ]
    cv2.line(img, tuple(pts([ego.x_m, ego.y_m])[0, 0]), tuple(pts(nose)[0, 0]), TEXT, 1, cv2.LINE_AA)
    if img.shape[0] != size_px:
        img = cv2.resize(img, (size_px, size_px), interpolation=cv2.INTER_AREA)
    return img


def overlay_text(img: np.ndarray, lines: list[str], origin=(4, 4), scale: float = 0.42) -> None:
    """Draw ``lines`` on ``img`` in place: white text on a darkened box."""
    if not lines:
        return
    font = cv2.FONT_HERSHEY_SIMPLEX
    sizes = [cv2.getTextSize(t, font, scale, 1) for t in lines]
    line_h = max(h + b for (_w, h), b in sizes) + 3
    width = max(w for (w, _h), _b in sizes) + 6
    x, y = origin
    x1, y1 = min(img.shape[1], x + width), min(img.shape[0], y + line_h * len(lines) + 3)
    img[y:y1, x:x1] = (img[y:y1, x:x1] * 0.45).astype(np.uint8)
    for i, line in enumerate(lines):
        base = y + 2 + line_h * (i + 1) - 4
        cv2.putText(img, line, (x + 3, base), font, scale, TEXT, 1, cv2.LINE_AA)


def compose_frame(cams_rgb: list[np.ndarray], bev_bgr: np.ndarray) -> np.ndarray:
    """(H, W, 3) RGB frame: the cameras side by side (left, central, right) above the BEV."""
    top = np.concatenate(cams_rgb, axis=1)
    bev = cv2.cvtColor(bev_bgr, cv2.COLOR_BGR2RGB)
    if bev.shape[1] != top.shape[1]:
        bev = cv2.resize(bev, (top.shape[1], top.shape[1]), interpolation=cv2.INTER_AREA)
    return np.concatenate([top, bev], axis=0)


def write_replay_video(
    path: str | Path,
    suite,
    key,
    steps: list,
    events,
    route_xy: np.ndarray,
    fps: float = 10.0,
    scale: float = 0.5,
    step_s: float = 0.1,
    on_step: Callable[[], object] | None = None,
) -> Path:
    """Render and encode an MP4 of captured ``steps`` (``harness.runs.replay.StepCapture``).

    ``scale`` resizes the 300 x 300 cameras (0.5 -> 150 px each; the BEV is as wide as the three);
    one frame every ``round(1 / (fps * step_s))`` steps, so the video plays in real time.
    ``on_step()`` is called once per captured step (a progress bar)."""
    from sumodrive.harness.core.config import get_weather
    from sumodrive.harness.core.types import Pose, default_rig
    from sumodrive.harness.eval.loop import render_seed
    from sumodrive.render.renderer import renderer_for

    renderer = renderer_for(suite.town)
    weather = get_weather(key.weather)
    rig = default_rig()
    cam_px = max(2, int(round(300 * scale / 2)) * 2)
    bev_px = 3 * cam_px
    layer = static_layer(suite.town, bev_px / BEV_RANGE_M, route_xy)
    noise = render_seed(key.seed, key.route_id, key.weather)
    every = max(1, int(round(1.0 / (fps * step_s))))
    events = sorted(events, key=lambda e: e.time_s)
    trail: list[tuple[float, float]] = []
    frames = []
    for s in steps:
        if on_step is not None:
            on_step()
        trail.append((s.x_m, s.y_m))
        if s.step % every:
            continue
        rendered = renderer.render(s.snapshot, Pose(s.x_m, s.y_m, s.heading_rad), weather, rig, frozenset({"rgb"}),
                                   noise, s.step)  # fmt: skip
        cams = [cv2.resize(rendered[c.name]["rgb"], (cam_px, cam_px), interpolation=cv2.INTER_AREA) for c in rig]
        bev = draw_bev(layer, s.snapshot, s, np.asarray(trail[-600:]), bev_px)
        so_far = [e for e in events if e.time_s <= s.time_s + 1e-9]
        c = s.control
        command = str(COMMAND_NAMES.get(int(s.command), s.command)).replace("_", " ")
        lines = [
            f"{suite.name} route {key.route_id} {key.weather} seed {key.seed}   t={s.time_s:5.1f} s",
            f"command: {command}   speed {s.speed_mps * 3.6:5.1f} km/h",
            f"steer {c.steer:+.2f}  throttle {c.throttle:.2f}  brake {c.brake:.2f}",
            f"infractions: {len(so_far)}",
        ] + [f"  {e.time_s:5.1f} s {e.type} {e.other}" for e in so_far[-4:]]  # fmt: skip
        overlay_text(bev, lines, scale=0.4 * bev_px / 450)
        for cam, name in zip(cams, (c.name for c in rig), strict=True):
            overlay_text(cam, [name], scale=0.33)
        frames.append(compose_frame(cams, bev))
    return encode_mp4(path, frames, fps)


def encode_mp4(path: str | Path, frames: list[np.ndarray], fps: float) -> Path:
    """Encode RGB frames (H, W, 3) uint8 as H.264 (imageio-ffmpeg), else mp4v (cv2)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp.mp4")
    try:
        import imageio.v2 as imageio

        with imageio.get_writer(tmp, fps=fps, codec="libx264", macro_block_size=2, quality=None,
                                ffmpeg_params=["-crf", "30", "-preset", "slow", "-pix_fmt", "yuv420p"],
                                ffmpeg_log_level="error") as w:  # fmt: skip
            for f in frames:
                w.append_data(f)
    except Exception as exc:  # no ffmpeg binary: fall back to OpenCV's MPEG-4 part 2
        log.warning("imageio-ffmpeg failed (%s); writing mp4v with OpenCV", exc)
        h, w_ = frames[0].shape[:2]
        vw = cv2.VideoWriter(str(tmp), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w_, h))
        for f in frames:
            vw.write(cv2.cvtColor(f, cv2.COLOR_RGB2BGR))
        vw.release()
    tmp.replace(path)
    return path
