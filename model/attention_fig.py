"""``sumodrive attention``: where a checkpoint looks, like the paper's Fig. 5.

For one recorded frame the network's last encoder layer's attention, averaged over heads (by the
model) and over the query rows (here), is a distribution over the K·h·w keys; reshaped
camera-major to (K, h, w) and upsampled, it is overlaid as a heat map on the three cameras (top
row). The bottom row overlays the attention-loss target built from the saliency mask M (the
distribution the loss pulls the attention towards) the same way. Both rows share one colour
scale per row (the row's maximum cell), so cameras compare within a row.

Figure layout: a header, then two rows of three ``CELL_PX`` square cells (left, central,
right), ``GAP_PX`` apart, with a ``LABEL_PX`` column of row titles on the left.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np
import torch

from sumodrive.harness.core.atomic import atomic_write_bytes
from sumodrive.harness.core.dataformat import CAMERAS
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.model.checkpoint import CheckpointError, load_checkpoint, read_checkpoint
from sumodrive.model.cilpp import token_grid
from sumodrive.model.dataset import DrivingDataset
from sumodrive.model.maskfig import find_episode, parse_frame

CELL_PX = 256  # [px]
HEADER_PX = 40  # [px]
LABEL_PX = 150  # [px]
GAP_PX = 6  # [px]
ALPHA = 0.55  # weight of the heat map over the image
ROW_TITLES = ("attention (last layer)", "target from M")


def figure_size(n_cameras: int = len(CAMERAS)) -> tuple[int, int]:
    """(height, width) in pixels of the figure."""
    return HEADER_PX + 2 * CELL_PX + 3 * GAP_PX, LABEL_PX + n_cameras * CELL_PX + (n_cameras + 1) * GAP_PX


def key_distribution(attention: np.ndarray) -> np.ndarray:
    """Head-averaged attention (N, N) -> its mean over the query rows (N,), a distribution over keys."""
    attention = np.asarray(attention, dtype=np.float64)
    if attention.ndim != 2 or attention.shape[0] != attention.shape[1]:
        raise ValueError(f"attention must be (N, N), got {attention.shape}")
    return attention.mean(axis=0)


def camera_maps(distribution: np.ndarray, n_cameras: int, grid: tuple[int, int]) -> np.ndarray:
    """A distribution over N = K*h*w tokens (camera-major) -> (K, h, w)."""
    h, w = grid
    return np.asarray(distribution, dtype=np.float64).reshape(n_cameras, h, w)  # token k*h*w + r*w + c


def overlay(rgb: np.ndarray, heat: np.ndarray, scale: float) -> np.ndarray:
    """rgb (H, W, 3) uint8 and a token map heat (h, w) -> (CELL_PX, CELL_PX, 3) uint8 RGB overlay.

    ``heat / scale`` (clipped to [0, 1]) is upsampled bilinearly and drawn with the JET colour map.
    """
    base = cv2.resize(rgb, (CELL_PX, CELL_PX), interpolation=cv2.INTER_NEAREST)
    level = np.clip(np.asarray(heat, np.float64) / scale if scale > 0 else np.zeros_like(heat), 0.0, 1.0)
    up = cv2.resize(level.astype(np.float32), (CELL_PX, CELL_PX), interpolation=cv2.INTER_LINEAR)
    colour = cv2.applyColorMap(np.rint(up * 255).astype(np.uint8), cv2.COLORMAP_JET)[:, :, ::-1]  # BGR -> RGB
    return np.rint((1 - ALPHA) * base + ALPHA * colour).astype(np.uint8)


def attention_figure_array(
    rgb: np.ndarray, attention_maps: np.ndarray, target_maps: np.ndarray, title: str
) -> np.ndarray:
    """The figure (H, W, 3) uint8 RGB from the cameras' rgb (K, H0, W0, 3) and (K, h, w) maps."""
    k = rgb.shape[0]
    height, width = figure_size(k)
    canvas = np.full((height, width, 3), 255, np.uint8)
    cv2.putText(canvas, title, (GAP_PX, 26), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (20, 20, 20), 1, cv2.LINE_AA)
    for r, (maps, label) in enumerate(zip((attention_maps, target_maps), ROW_TITLES, strict=True)):
        y = HEADER_PX + GAP_PX + r * (CELL_PX + GAP_PX)
        cv2.putText(canvas, label, (GAP_PX, y + CELL_PX // 2), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (20, 20, 20), 1,
                    cv2.LINE_AA)  # fmt: skip
        scale = float(np.max(maps))
        for c in range(k):
            x = LABEL_PX + GAP_PX + c * (CELL_PX + GAP_PX)
            canvas[y : y + CELL_PX, x : x + CELL_PX] = overlay(rgb[c], maps[c], scale)
    return canvas


def attention_figure(checkpoint: str | os.PathLike, data_dir: str | os.PathLike, frame: str,
                     out: str | os.PathLike, progress: bool = False) -> Path:  # fmt: skip
    """Write the figure for ``frame`` (``EPISODE:FRAME``) of ``data_dir`` to ``out`` (PNG); returns it.
    The episode's training cache is built first where it is missing (the long part): ``progress``
    shows that build's bar on stderr."""
    name, index = parse_frame(frame)
    ep = find_episode(data_dir, name)
    if index >= ep.frames:
        raise SumodriveError(f"episode {name} has frames 0..{ep.frames - 1}; got frame {index}")
    try:
        model, meta = load_checkpoint(checkpoint)
    except CheckpointError as exc:
        raise SumodriveError(str(exc)) from None
    cfg = model.config
    grid = token_grid(cfg)
    ds = DrivingDataset(data_dir, [ep], image_size=cfg.image_size, grid=grid, n_commands=cfg.n_commands,
                        with_masks=cfg.mask_mode != "none", progress=progress)  # fmt: skip
    sample = ds[index]
    masks = None
    if cfg.mask_mode != "none":
        extra = read_checkpoint(checkpoint).extra_state
        if "mask_predictor" in extra and (meta.get("mask_predictor") or {}).get("config"):
            from sumodrive.model.u2net import build_mask_predictor

            predictor = build_mask_predictor(meta["mask_predictor"]["config"], extra["mask_predictor"], str(checkpoint))
            masks = predictor.predict(sample["images"])[None]  # (1, K, H, W)
        else:
            masks = sample["masks"][None]  # no predictor stored: the dataset's mask
    with torch.no_grad():
        _, attentions = model(sample["images"][None], sample["speed"][None], sample["command"][None], masks)
    keys = key_distribution(attentions[-1][0].numpy())
    att_maps = camera_maps(keys, cfg.n_cameras, grid)
    target_maps = camera_maps(sample["target"].numpy(), cfg.n_cameras, grid)
    rgb = ds.arrays(index)["images"]  # (K, H, W, 3) uint8 at the network's size
    title = f"{Path(checkpoint).name} ({meta.get('method', '?')})  {name}:{index}"
    canvas = attention_figure_array(rgb, att_maps, target_maps, title)
    out = Path(out)
    ok, png = cv2.imencode(".png", np.ascontiguousarray(canvas[:, :, ::-1]))
    if not ok:
        raise SumodriveError(f"cannot encode the figure for {out}")
    try:
        atomic_write_bytes(out, png.tobytes())
    except OSError as exc:
        raise SumodriveError(f"cannot write {out} ({exc.strerror}); give a path in a writable folder") from None
    return out
