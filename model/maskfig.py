"""``sumodrive masks``: a figure like the paper's Fig. 4 — central RGB | M | f(M) for a few frames.

Rows are the frame asked for and the ones ``step`` frames after it (as many as the episode
holds); columns the central camera's RGB, its saliency mask M (white = salient) and its noisy
mask f(M) (grey level = value), computed exactly as the training dataset computes them. Each
cell is enlarged with nearest-neighbour sampling so that pixels stay visible.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

from sumodrive.harness.core.dataformat import CAMERAS, FPS
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.model.dataset import EpisodeRef, frame_masks, list_episodes

CELL_PX = 256  # [px] side of one figure cell
HEADER_PX = 56  # [px] title and column titles
LABEL_PX = 120  # [px] row labels on the left
GAP_PX = 6  # [px]
BACKGROUND = 255
TEXT = (20, 20, 20)


def parse_frame(spec: str) -> tuple[str, int]:
    """``EPISODE:FRAME`` -> (episode name, frame index)."""
    name, sep, frame = str(spec).rpartition(":")
    if not sep or not name or not frame.isdigit():
        raise SumodriveError(f"--frame must be EPISODE:FRAME, e.g. town01_ClearNoon_busy_s0_e0:40; got {spec!r}")
    return name, int(frame)


def find_episode(data_dir, name: str) -> EpisodeRef:
    eps = list_episodes(data_dir)
    for e in eps:
        if e.name == name:
            return e
    sample = ", ".join(e.name for e in eps[:3])
    raise SumodriveError(f"no complete episode {name!r} in {data_dir}; episodes are named like {sample}")


def _cell(image: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 or (H, W) float in [0, 1] -> (CELL_PX, CELL_PX, 3) uint8."""
    if image.ndim == 2:
        image = np.repeat(np.rint(np.clip(image, 0.0, 1.0) * 255.0).astype(np.uint8)[:, :, None], 3, axis=2)
    return cv2.resize(image, (CELL_PX, CELL_PX), interpolation=cv2.INTER_NEAREST)


def _text(canvas: np.ndarray, text: str, x: int, y: int, scale: float = 0.6) -> None:
    cv2.putText(canvas, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, scale, TEXT, 1, cv2.LINE_AA)


def mask_figure_array(ep: EpisodeRef, frames: list[int], on_frame: Callable[[], object] | None = None) -> np.ndarray:
    """The figure as an (H, W, 3) uint8 RGB array for ``frames`` of ``ep``; ``on_frame()`` is
    called after each row (a progress bar)."""
    cam = CAMERAS.index("central")
    titles = ("RGB (central)", "M", "f(M)")
    width = LABEL_PX + 3 * CELL_PX + 4 * GAP_PX
    height = HEADER_PX + len(frames) * (CELL_PX + GAP_PX) + GAP_PX
    canvas = np.full((height, width, 3), BACKGROUND, np.uint8)
    for c, title in enumerate(titles):
        _text(canvas, title, LABEL_PX + GAP_PX + c * (CELL_PX + GAP_PX) + 8, HEADER_PX - 10)
    for r, f in enumerate(frames):
        rgb, m, fm = frame_masks(ep, f)
        y = HEADER_PX + r * (CELL_PX + GAP_PX)
        _text(canvas, f"frame {f}", 8, y + CELL_PX // 2)
        _text(canvas, f"t = {f / FPS:.1f} s", 8, y + CELL_PX // 2 + 24, 0.5)
        for c, image in enumerate((rgb[cam], m[cam].astype(np.float32), fm[cam])):
            x = LABEL_PX + GAP_PX + c * (CELL_PX + GAP_PX)
            canvas[y : y + CELL_PX, x : x + CELL_PX] = _cell(image)
        if on_frame is not None:
            on_frame()
    _text(canvas, f"{ep.name}: central camera, masks as the training dataset computes them", 8, 20, 0.5)
    return canvas


def mask_figure(data_dir: str | os.PathLike, frame: str, out: str | os.PathLike, n_frames: int = 3,
                step: int = 10, progress: bool = False) -> Path:  # fmt: skip
    """Write the figure for ``frame`` (``EPISODE:FRAME``) of the collection ``data_dir`` to ``out``;
    ``progress``: a bar of the rows' frames (read, masks computed) on stderr."""
    from sumodrive.harness.core.progress import progress_bar
    from sumodrive.render.io import save_rgb_png

    if n_frames < 1 or step < 1:
        raise SumodriveError(f"--n-frames and --step must be >= 1, got {n_frames} and {step}")
    name, first = parse_frame(frame)
    ep = find_episode(data_dir, name)
    if first >= ep.frames:
        raise SumodriveError(f"episode {name} has frames 0..{ep.frames - 1}; got frame {first}")
    frames = [f for f in range(first, first + n_frames * step, step) if f < ep.frames]
    if len(frames) < n_frames:
        raise SumodriveError(f"episode {name} has frames 0..{ep.frames - 1}: from frame {first} with --step {step} "
                             f"there are {len(frames)} rows, not {n_frames}; ask for --n-frames {len(frames)} or an "
                             "earlier frame")  # fmt: skip
    out = Path(out)
    if out.suffix.lower() != ".png":
        raise SumodriveError(f"--out must be a .png file, got {out}")
    out.parent.mkdir(parents=True, exist_ok=True)
    with progress_bar(len(frames), "masks", "frame", progress) as bar:
        figure = mask_figure_array(ep, frames, on_frame=bar.update)
    save_rgb_png(out, figure)
    return out
