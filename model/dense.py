"""Dense labels and heads: the renderer's segmentation and depth as training targets.

* the label cache (``DATA/cache/labels_<H>x<W>/<episode>/``, in the dataset that holds the
  episode's files, ``harness.core.dataformat.episode_home``: ``seg.npy`` (F, K, H, W) uint8,
  nearest-neighbour from the recorded label PNGs; ``depth.npy`` (F, K, H, W) float16 log-metres of
  the depth PNGs clipped to [1, 200] m, area-averaged), built once per episode and atomically like
  the image cache of ``model.dataset``;
* ``DenseHeads``: light segmentation and depth heads on a backbone feature map, and their losses.

``sumodrive pretrain`` (``model.pretrain``) trains a backbone with them; ``sumodrive train
--aux-weight`` keeps them as auxiliary losses of the imitation (``model.train``).
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

import numpy as np
import torch
from torch import nn

from sumodrive.harness.core.dataformat import CAMERAS, FRAMES_TABLE, decode_depth_cm, episode_home, frame_file
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.render.labels import NUM_LABELS

SEG_CLASSES = NUM_LABELS
DEPTH_MIN_M, DEPTH_MAX_M = 1.0, 200.0
LABEL_CACHE_VERSION = 1


# ------------------------------------------------------------------ labels


def label_root(data_dir, size: tuple[int, int]) -> Path:
    return Path(data_dir) / "cache" / f"labels_{size[0]}x{size[1]}"


def frame_labels(folder: Path, frame: int, size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """One recorded frame's (seg (K, H, W) uint8, log-depth (K, H, W) float32) at ``size``."""
    import cv2

    h, w = size
    segs, depths = [], []
    for cam in CAMERAS:
        seg = cv2.imread(str(folder / frame_file("seg", cam, frame)), cv2.IMREAD_UNCHANGED)
        dep = cv2.imread(str(folder / frame_file("depth", cam, frame)), cv2.IMREAD_UNCHANGED)
        if seg is None or dep is None:
            raise SumodriveError(f"cannot read frame {frame} of {folder}; the collection is damaged: re-collect "
                                 "that episode")  # fmt: skip
        depth = np.log(np.clip(decode_depth_cm(dep), DEPTH_MIN_M, DEPTH_MAX_M)).astype(np.float32)
        segs.append(cv2.resize(seg, (w, h), interpolation=cv2.INTER_NEAREST))
        depths.append(cv2.resize(depth, (w, h), interpolation=cv2.INTER_AREA))
    return np.stack(segs), np.stack(depths)


def _label_key(ep, size) -> dict:
    digest = hashlib.sha256((ep.folder / FRAMES_TABLE).read_bytes()).hexdigest()
    return {"version": LABEL_CACHE_VERSION, "episode": ep.name, "frames": ep.frames, "frames_csv_sha256": digest,
            "size": list(size), "depth_clip_m": [DEPTH_MIN_M, DEPTH_MAX_M]}  # fmt: skip


def _label_valid(folder: Path, key: dict) -> bool:
    p = folder / "labels.json"
    if not p.is_file() or not all((folder / f"{n}.npy").is_file() for n in ("seg", "depth")):
        return False
    try:
        return json.loads(p.read_text()) == json.loads(json.dumps(key))
    except (OSError, json.JSONDecodeError):
        return False


def build_label_cache(episodes, size: tuple[int, int], progress: bool = True) -> list[Path]:
    """Build the label caches of ``episodes`` that are missing or stale, each under the dataset that
    holds the episode's files (``harness.core.dataformat.episode_home``); returns their folders, in order."""
    from sumodrive.harness.core.progress import progress_bar

    folders = [label_root(episode_home(e.folder), size) / e.name for e in episodes]
    todo = [(e, f) for e, f in zip(episodes, folders, strict=True) if not _label_valid(f, _label_key(e, size))]
    if not todo:
        return folders
    bar = progress_bar(sum(e.frames for e, _ in todo), f"labels {folders[0].parent.name}", "frame", progress)
    try:
        for ep, final in todo:
            root = final.parent
            root.mkdir(parents=True, exist_ok=True)
            key = _label_key(ep, size)
            tmp = root / f".tmp-{ep.name}-{os.getpid()}"
            shutil.rmtree(tmp, ignore_errors=True)
            tmp.mkdir()
            try:
                shape = (ep.frames, len(CAMERAS), size[0], size[1])
                seg = np.lib.format.open_memmap(tmp / "seg.npy", mode="w+", dtype=np.uint8, shape=shape)
                dep = np.lib.format.open_memmap(tmp / "depth.npy", mode="w+", dtype=np.float16, shape=shape)
                for f in range(ep.frames):
                    seg[f], dep[f] = frame_labels(ep.folder, f, size)
                    bar.update(1)
                seg.flush()
                dep.flush()
                del seg, dep
                (tmp / "labels.json").write_text(json.dumps(key, indent=1, sort_keys=True) + "\n")
            except BaseException:
                shutil.rmtree(tmp, ignore_errors=True)
                raise
            if _label_valid(final, key):  # another process finished the same build meanwhile
                shutil.rmtree(tmp, ignore_errors=True)
                continue
            if final.exists():
                shutil.rmtree(final, ignore_errors=True)  # stale
            try:
                os.replace(tmp, final)
            except OSError:  # another process's build took the place first (study cells share episodes)
                if not _label_valid(final, key):
                    raise
                shutil.rmtree(tmp, ignore_errors=True)
    finally:
        bar.close()
    return folders


# ------------------------------------------------------------------ the heads


class DenseHeads(nn.Module):
    """Segmentation and depth from a backbone feature map (B, C, h, w): a 3x3 conv + BN + ReLU,
    1x1 convs to ``n_classes`` logits and one log-depth channel, upsampled bilinearly by ``up``.
    Returns (logits (B, n_classes, up*h, up*w), log depth (B, up*h, up*w))."""

    def __init__(self, in_channels: int, n_classes: int = SEG_CLASSES, hidden: int = 64, up: int = 4) -> None:
        super().__init__()
        self.up = int(up)
        self.body = nn.Sequential(nn.Conv2d(in_channels, hidden, 3, padding=1, bias=False), nn.BatchNorm2d(hidden),
                                  nn.ReLU(inplace=True))  # fmt: skip
        self.seg = nn.Conv2d(hidden, n_classes, 1)
        self.depth = nn.Conv2d(hidden, 1, 1)

    def forward(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        x = self.body(features)
        seg = nn.functional.interpolate(self.seg(x), scale_factor=self.up, mode="bilinear", align_corners=False)
        depth = nn.functional.interpolate(self.depth(x), scale_factor=self.up, mode="bilinear", align_corners=False)
        return seg, depth[:, 0]


def dense_losses(heads_out: tuple[torch.Tensor, torch.Tensor], seg: torch.Tensor, depth: torch.Tensor):
    """(cross-entropy, log-depth L1) of ``DenseHeads`` outputs for B*K images against labels
    ``seg`` (B, K, H, W) int64 and ``depth`` (B, K, H, W) float32, in fp32."""
    logits, pred = heads_out
    seg = seg.reshape(-1, *seg.shape[-2:])
    depth = depth.reshape(-1, *depth.shape[-2:])
    ce = nn.functional.cross_entropy(logits.float(), seg)
    l1 = (pred.float() - depth).abs().mean()
    return ce, l1
