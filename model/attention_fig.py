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
from collections.abc import Sequence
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


def attention_maps(checkpoint: str | os.PathLike, data_dir: str | os.PathLike, frame: str,
                   progress: bool = False) -> dict:  # fmt: skip
    """A checkpoint's last-layer attention on ``frame`` (``EPISODE:FRAME``) of ``data_dir``: a dict of
    ``rgb`` (K, H, W, 3) uint8 at the network's size, ``attention`` and ``target`` (K, h, w) maps (the
    target from M), the checkpoint's ``meta`` and ``config``. The episode's training cache is built
    first where it is missing (the long part): ``progress`` shows that build's bar on stderr."""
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
    target = camera_maps(sample["target"].numpy(), cfg.n_cameras, grid)
    return {"rgb": ds.arrays(index)["images"], "attention": camera_maps(keys, cfg.n_cameras, grid), "target": target,
            "meta": meta, "config": cfg}  # fmt: skip


def attention_figure(checkpoint: str | os.PathLike, data_dir: str | os.PathLike, frame: str,
                     out: str | os.PathLike, progress: bool = False) -> Path:  # fmt: skip
    """Write the figure for ``frame`` (``EPISODE:FRAME``) of ``data_dir`` to ``out`` (PNG); returns it.
    The episode's training cache is built first where it is missing (the long part): ``progress``
    shows that build's bar on stderr."""
    maps = attention_maps(checkpoint, data_dir, frame, progress)
    name, index = parse_frame(frame)
    title = f"{Path(checkpoint).name} ({maps['meta'].get('method', '?')})  {name}:{index}"
    canvas = attention_figure_array(maps["rgb"], maps["attention"], maps["target"], title)
    out = Path(out)
    try:
        atomic_write_bytes(out, png_bytes(canvas))
    except OSError as exc:
        raise SumodriveError(f"cannot write {out} ({exc.strerror}); give a path in a writable folder") from None
    return out


def png_bytes(canvas: np.ndarray) -> bytes:
    """An (H, W, 3) uint8 RGB figure as PNG bytes."""
    ok, png = cv2.imencode(".png", np.ascontiguousarray(canvas[:, :, ::-1]))
    if not ok:
        raise SumodriveError(f"cannot encode a figure of shape {canvas.shape} as PNG")
    return png.tobytes()


def comparison_figure_array(checkpoints: Sequence[tuple[str, str | os.PathLike]], data_dir: str | os.PathLike,
                            frames: Sequence[str], progress: bool = False) -> np.ndarray:  # fmt: skip
    """The attention of several checkpoints on the same frames (``sumodrive study``'s figure): per
    frame a header, then a row per checkpoint (``(label, path)``) and the target from M of the first
    one's token grid, over the three cameras; each row on its own colour scale (its largest cell)."""
    if not checkpoints or not frames:
        raise SumodriveError("a comparison figure needs at least one checkpoint and one frame")
    blocks = []
    for frame in frames:
        maps = [attention_maps(path, data_dir, frame, progress) for _, path in checkpoints]
        rows = [(label, m["attention"]) for (label, _), m in zip(checkpoints, maps, strict=True)]
        rows.append(("target from M", maps[0]["target"]))
        blocks.append(_rows_array(maps[0]["rgb"], rows, f"{frame}"))
    width = max(b.shape[1] for b in blocks)
    return np.concatenate([np.pad(b, ((0, 0), (0, width - b.shape[1]), (0, 0)), constant_values=255) for b in blocks])


def _rows_array(rgb: np.ndarray, rows: Sequence[tuple[str, np.ndarray]], title: str) -> np.ndarray:
    """A header and one row of ``CELL_PX`` cells per (label, (K, h, w) maps) over ``rgb``'s cameras."""
    k = rgb.shape[0]
    height = HEADER_PX + len(rows) * (CELL_PX + GAP_PX) + GAP_PX
    width = LABEL_PX + k * CELL_PX + (k + 1) * GAP_PX
    canvas = np.full((height, width, 3), 255, np.uint8)
    cv2.putText(canvas, title, (GAP_PX, 26), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (20, 20, 20), 1, cv2.LINE_AA)
    for r, (label, maps) in enumerate(rows):
        y = HEADER_PX + GAP_PX + r * (CELL_PX + GAP_PX)
        for j, part in enumerate(_wrap(label, 18)[:3]):
            cv2.putText(canvas, part, (GAP_PX, y + CELL_PX // 2 - 10 + 18 * j), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                        (20, 20, 20), 1, cv2.LINE_AA)  # fmt: skip
        scale = float(np.max(maps))
        for c in range(k):
            x = LABEL_PX + GAP_PX + c * (CELL_PX + GAP_PX)
            canvas[y : y + CELL_PX, x : x + CELL_PX] = overlay(rgb[c], maps[c], scale)
    return canvas


def _wrap(text: str, width: int) -> list[str]:
    lines, line = [], ""
    for word in text.split():
        if line and len(line) + 1 + len(word) > width:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}".strip()
    return lines + ([line] if line else [])
