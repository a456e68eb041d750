"""``sumodrive train-masks``: the U²-Net mask predictor of the Soft/Hard-Mask baselines.

Trains :class:`model.u2net.U2Net` on every camera image of a collection (RGB at the preset's
resolution, ImageNet-normalised, as the policy sees it) against the clean saliency mask M
(BCE on the fused and side outputs + dice, :func:`model.u2net.mask_loss`), with AdamW. Writes
``out/best.pt`` (lowest validation loss), ``out/last.pt`` and ``out/metrics.csv`` (epoch, lr,
train loss, val loss, samples/s, wall s; rewritten atomically each epoch). A sample here is one
camera image. The run is seeded (weights, episode split, shuffling).
"""

from __future__ import annotations

import csv
import io
import logging
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import torch
from torch.utils.data import DataLoader

from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import TRAINING, check_out
from sumodrive.model.dataset import DrivingDataset, list_episodes, split_episodes
from sumodrive.model.presets import TrainPreset
from sumodrive.model.train import EpochSampler, atomic_write_text, check_appearance, read_manifest
from sumodrive.model.u2net import U2Net, U2NetConfig, mask_loss, save_mask_predictor

log = logging.getLogger(__name__)

MASK_METRIC_COLUMNS = ("epoch", "lr", "train_loss", "val_loss", "samples_per_s", "wall_s")


@dataclass(frozen=True)
class MaskTrainConfig:
    """One ``sumodrive train-masks`` run.

    preset: gives the image size, frame stride and batch size (cameras per step = 3 x batch).
    epochs, lr, weight_decay: AdamW schedule (constant LR).
    net: the predictor's architecture.
    """

    data: Path
    out: Path
    preset: TrainPreset
    epochs: int = 10
    lr: float = 1e-3
    weight_decay: float = 1e-4
    seed: int = 0
    batch_size: int | None = None
    val_fraction: float = 0.1
    net: U2NetConfig = U2NetConfig()
    allow_appearance_mismatch: bool = False
    progress: bool = True

    def __post_init__(self) -> None:
        if self.epochs < 1:
            raise SumodriveError(f"--epochs must be >= 1; got {self.epochs}")
        if self.batch_size is not None and self.batch_size < 1:
            raise SumodriveError(f"batch size must be >= 1; got {self.batch_size}")


@dataclass(frozen=True)
class MaskTrainResult:
    best: Path
    last: Path
    metrics: Path
    rows: tuple[dict, ...]


def _flatten(batch: dict) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, K, 3, H, W) images and (B, K, H, W) masks -> (B*K, 3, H, W), (B*K, 1, H, W)."""
    images = batch["images"]
    b, k = images.shape[:2]
    return images.reshape(b * k, *images.shape[2:]), batch["masks"].reshape(b * k, 1, *images.shape[3:])


def train_masks(cfg: MaskTrainConfig) -> MaskTrainResult:
    """Train the mask predictor; see the module docstring."""
    from torch.utils.tensorboard import SummaryWriter
    from tqdm import tqdm

    data, out = Path(cfg.data), Path(cfg.out)
    check_out(out, TRAINING)
    manifest, manifest_sha = read_manifest(data)
    appearance = check_appearance(manifest, data, cfg.allow_appearance_mismatch)
    episodes = list_episodes(data)
    train_eps, val_eps = split_episodes(episodes, cfg.val_fraction, seed=cfg.seed)
    n_commands = max(e.n_commands for e in episodes)
    kw = dict(image_size=cfg.preset.image_size, grid=cfg.preset.token_grid, n_commands=n_commands, noisy=False,
              with_masks=True, progress=cfg.progress)  # fmt: skip
    train_ds = DrivingDataset(data, train_eps, frame_stride=cfg.preset.frame_stride, **kw)
    val_ds = DrivingDataset(data, val_eps, frame_stride=cfg.preset.frame_stride, **kw) if val_eps else None
    batch = cfg.batch_size or cfg.preset.batch_size

    torch.manual_seed(cfg.seed)
    model = U2Net(cfg.net)
    optimizer = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    sampler = EpochSampler(len(train_ds), cfg.seed)
    loader = DataLoader(train_ds, batch_size=batch, sampler=sampler, drop_last=len(train_ds) > batch)
    meta = {"dataset_sha256": manifest_sha, "dataset": str(data), "appearance_version": appearance,
            "image_size": list(cfg.preset.image_size), "target": "M (clean saliency mask)", "seed": cfg.seed,
            "train_episodes": [e.name for e in train_eps], "val_episodes": [e.name for e in val_eps]}  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    writer = SummaryWriter(str(out / "tb"))
    rows: list[dict] = []
    best = math.inf
    try:
        for epoch in range(cfg.epochs):
            train_ds.set_epoch(epoch)
            sampler.set_epoch(epoch)
            model.train()
            t0 = time.perf_counter()
            loss_sum, n = 0.0, 0
            bar = tqdm(loader, desc=f"masks {epoch + 1}/{cfg.epochs}", file=sys.stderr, disable=not cfg.progress,
                       leave=False, dynamic_ncols=True)  # fmt: skip
            for b in bar:
                x, target = _flatten(b)
                fused, sides = model(x)
                loss = mask_loss(fused, sides, target)
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
                optimizer.step()
                loss_sum += float(loss.detach()) * x.shape[0]
                n += x.shape[0]
                bar.set_postfix(loss=f"{loss_sum / n:.4f}")
            bar.close()
            train_s = time.perf_counter() - t0
            train_loss = loss_sum / max(n, 1)
            val_loss = evaluate_masks(model, val_ds, batch) if val_ds is not None else float("nan")
            objective = val_loss if val_ds is not None else train_loss
            row = {"epoch": epoch, "lr": cfg.lr, "train_loss": train_loss, "val_loss": val_loss,
                   "samples_per_s": n / train_s if train_s > 0 else float("nan"),
                   "wall_s": time.perf_counter() - t0}  # fmt: skip
            rows.append(row)
            epoch_meta = {**meta, "epoch": epoch, "val_loss": val_loss, "train_loss": train_loss}
            if objective < best:
                best = objective
                save_mask_predictor(out / "best.pt", model, epoch_meta)
            save_mask_predictor(out / "last.pt", model, epoch_meta)
            _write_rows(out / "metrics.csv", rows)
            for k, v in row.items():
                if k != "epoch":
                    writer.add_scalar(f"masks/{k}", v, epoch)
            log.info("mask epoch %d: train %.4f val %.4f", epoch, train_loss, val_loss)
    finally:
        writer.close()
    return MaskTrainResult(out / "best.pt", out / "last.pt", out / "metrics.csv", tuple(rows))


@torch.no_grad()
def evaluate_masks(model: U2Net, dataset: DrivingDataset, batch: int) -> float:
    """Mean :func:`mask_loss` over ``dataset`` (eval mode)."""
    model.eval()
    dataset.set_epoch(0)
    total, n = 0.0, 0
    for b in DataLoader(dataset, batch_size=batch, shuffle=False):
        x, target = _flatten(b)
        fused, sides = model(x)
        total += float(mask_loss(fused, sides, target)) * x.shape[0]
        n += x.shape[0]
    return total / max(n, 1)


def _write_rows(path: Path, rows: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(MASK_METRIC_COLUMNS), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (str(v) if k == "epoch" else f"{v:.6g}") for k, v in r.items()})
    atomic_write_text(path, buf.getvalue())
