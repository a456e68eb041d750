"""``sumodrive pretrain``: the policy's ResNet trained on the world's own labels (segmentation and depth).

The paper's CIL++ starts from ImageNet weights, which cannot be downloaded here. The stand-in:
the backbone of a training preset (the ``cpu`` preset's ResNet-18, width 16, cut after layer3)
with two light heads on its feature map — a 3x3 convolution, then 1x1 convolutions to the
segmentation classes (the renderer's 23 CARLA label ids) and to log depth, upsampled bilinearly
to 4x the token grid (24x24 per camera at 96 px) — trained on the frames a collection already holds,
with the photometric augmentation of training (``model.augment``). Its loss: cross-entropy of the
classes plus the L1 error of log depth (metres clipped to [1, 200]).

Only the training town and weathers go in: episodes of ``--towns`` (default ``town01``) in the four
training weathers (another weather is refused unless ``--allow-test-weather``, which the metadata
records).

Outputs in ``out``::

    backbone.pt     the backbone's weights alone, a flat {name: tensor} in the key layout of
                    torchvision's ResNets (what ``train --backbone-weights`` reads)
    last.pt         backbone, heads and optimiser after the last epoch (resume)
    pretrain.json   what it was trained on and how (episodes, dataset sha256, preset, epochs ...)
    metrics.csv     one row per epoch (:data:`METRIC_COLUMNS`)

Re-running with the same ``out`` and options resumes after the last finished epoch (a larger
``--epochs`` extends it); other options are refused, and a folder that holds something else is
refused before anything is written.

The labels come from a cache built once per episode (``model.dense``).
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import logging
import math
import time
from dataclasses import dataclass
from pathlib import Path

import torch

from sumodrive.harness.core.atomic import atomic_file, atomic_write_text
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import PRETRAINING, check_out
from sumodrive.model.dense import DEPTH_MAX_M, DEPTH_MIN_M, SEG_CLASSES, DenseHeads, dense_losses

log = logging.getLogger(__name__)
METRIC_COLUMNS = ("epoch", "lr", "train_seg_ce", "train_depth_l1", "val_seg_ce", "val_depth_l1", "val_pixel_acc",
                  "samples_per_s", "wall_s")  # fmt: skip
#: options a resumed run must share with the stored one
RESUME_KEYS = ("preset_model", "seed", "dataset_sha256", "episodes", "val_episodes", "augment", "lr", "batch_size",
               "frame_stride", "standstill_keep")  # fmt: skip


# ------------------------------------------------------------------ the run


@dataclass(frozen=True)
class PretrainConfig:
    """One ``sumodrive pretrain`` run (see the module docstring).

    data: collection folders (several are pooled); out: the output folder; preset: whose backbone;
    towns: episodes of these towns only; epochs, lr (AdamW, cosine to 5 % of it), batch_size
    (samples of three cameras); frame_stride / standstill_keep: the epoch's frames as in training;
    augment: the photometric augmentation; seed: weights, split, shuffle and augmentation draws.
    """

    data: tuple[Path, ...]
    out: Path
    preset: object
    towns: tuple[str, ...] = ("town01",)
    epochs: int = 8
    lr: float = 1e-3
    batch_size: int = 32
    frame_stride: int = 3
    standstill_keep: float = 0.2
    augment: bool = True
    seed: int = 0
    val_fraction: float = 0.1
    allow_test_weather: bool = False
    threads: int | None = None
    loader_workers: int = 0
    progress: bool = True

    def __post_init__(self) -> None:
        if not self.data:
            raise SumodriveError("--data: give at least one collection folder")
        if self.epochs < 1:
            raise SumodriveError(f"--epochs must be >= 1; got {self.epochs}")
        if not (self.lr > 0 and math.isfinite(self.lr)):
            raise SumodriveError(f"--lr must be a positive number; got {self.lr}")
        if self.batch_size < 1:
            raise SumodriveError(f"--batch-size must be >= 1; got {self.batch_size}")
        if self.frame_stride < 1:
            raise SumodriveError(f"--frame-stride must be >= 1; got {self.frame_stride}")
        if not 0 < self.standstill_keep <= 1:
            raise SumodriveError(f"--standstill-keep must be in (0, 1]; got {self.standstill_keep}")
        if self.loader_workers < 0:
            raise SumodriveError(f"--loader-workers must be >= 0; got {self.loader_workers}")
        if self.threads is not None and self.threads < 1:
            raise SumodriveError(f"--threads must be >= 1; got {self.threads}")


def _episodes(cfg: PretrainConfig):
    from sumodrive.model.dataset import list_episodes
    from sumodrive.model.train import read_manifest

    chosen, shas = [], []
    for d in cfg.data:
        d = Path(d)
        if not d.is_dir():
            raise SumodriveError(f"--data {d}: no such folder; pass a folder written by sumodrive collect")
        _, sha = read_manifest(d)
        eps = [e for e in list_episodes(d) if e.town in cfg.towns]
        if not eps:
            raise SumodriveError(f"--data {d} holds no complete episode of {', '.join(cfg.towns)}; collect some "
                                 "first, or pass --towns")  # fmt: skip
        chosen.append((d, eps))
        shas.append(sha)
    from sumodrive.harness.core.config import check_learning_weathers

    check_learning_weathers(sorted({e.weather for _, eps in chosen for e in eps}), "pretrain", cfg.allow_test_weather)
    return chosen, hashlib.sha256("".join(shas).encode()).hexdigest()


def _datasets(cfg: PretrainConfig, chosen, train: bool):
    from torch.utils.data import ConcatDataset

    from sumodrive.model.augment import PhotometricAugment
    from sumodrive.model.dataset import DrivingDataset, split_episodes

    parts = []
    for d, eps in chosen:
        tr, va = split_episodes(eps, cfg.val_fraction, seed=cfg.seed)
        use = tr if train else va
        if not use:
            continue
        parts.append(DrivingDataset(d, use, image_size=cfg.preset.image_size, grid=cfg.preset.token_grid,
                                    frame_stride=cfg.frame_stride, standstill_keep=cfg.standstill_keep,
                                    seed=cfg.seed, progress=cfg.progress, with_labels=True,
                                    augment=PhotometricAugment(cfg.seed) if (train and cfg.augment) else None,
                                    n_commands=max(e.n_commands for e in eps)))  # fmt: skip
    if not parts:
        return None, []
    return ConcatDataset(parts), parts


def _split_names(cfg: PretrainConfig, chosen) -> tuple[list[str], list[str]]:
    from sumodrive.model.dataset import split_episodes

    tr_all, va_all = [], []
    for d, eps in chosen:
        tr, va = split_episodes(eps, cfg.val_fraction, seed=cfg.seed)
        tr_all += [f"{d.name}/{e.name}" for e in tr]
        va_all += [f"{d.name}/{e.name}" for e in va]
    return tr_all, va_all


def _write_metrics(path: Path, rows: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(METRIC_COLUMNS), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (str(r[k]) if isinstance(r[k], int) else f"{r[k]:.6g}") for k in METRIC_COLUMNS})
    atomic_write_text(path, buf.getvalue())


def _save(path: Path, obj: dict) -> None:
    with atomic_file(path, "wb") as fh:
        torch.save(obj, fh)


def pretrain(cfg: PretrainConfig) -> dict:
    """Run (or resume) a pretraining; returns the metadata written to ``pretrain.json``."""
    from torch.utils.data import DataLoader

    from sumodrive.model.cilpp import CILpp, CILppConfig
    from sumodrive.model.train import EpochSampler, file_sha256, forward_precision

    out = Path(cfg.out)
    check_out(out, PRETRAINING)  # missing, empty or a pretraining (resume)
    if cfg.threads is not None:
        torch.set_num_threads(cfg.threads)
    chosen, data_sha = _episodes(cfg)
    train_names, val_names = _split_names(cfg, chosen)
    preset = cfg.preset
    from sumodrive.model.augment import AUGMENT_VERSION

    meta = {
        "format": "sumodrive-pretrain",
        "preset": preset.name,
        "preset_model": preset.model.to_dict(),
        "data": [str(d) for d, _ in chosen],
        "dataset_sha256": data_sha,
        "towns_used": sorted({e.town for _, eps in chosen for e in eps}),
        "weathers_used": sorted({e.weather for _, eps in chosen for e in eps}),
        "allow_test_weather": cfg.allow_test_weather,
        "episodes": train_names,
        "val_episodes": val_names,
        "hours_used": sum(e.frames for _, eps in chosen for e in eps) / 36000.0,
        "augment": {"augment_version": AUGMENT_VERSION} if cfg.augment else None,
        "lr": cfg.lr,
        "batch_size": cfg.batch_size,
        "frame_stride": cfg.frame_stride,
        "standstill_keep": cfg.standstill_keep,
        "seed": cfg.seed,
        "epochs": cfg.epochs,
        "heads": {"seg_classes": SEG_CLASSES, "hidden": 64, "up": 4, "depth_clip_m": [DEPTH_MIN_M, DEPTH_MAX_M]},
    }
    state_path, meta_path, metrics_path = out / "last.pt", out / "pretrain.json", out / "metrics.csv"
    if meta_path.is_file():
        try:
            stored = json.loads(meta_path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise SumodriveError(f"{meta_path} is damaged ({type(exc).__name__}); delete the folder or use another "
                                 "--out") from None  # fmt: skip
        differ = [k for k in RESUME_KEYS if stored.get(k) != json.loads(json.dumps(meta)).get(k)]
        if differ:
            k = differ[0]
            raise SumodriveError(f"{out} holds a pretraining with other options ({k}: stored {stored.get(k)!r}, now "
                                 f"{meta.get(k)!r}); repeat its options or use another --out")  # fmt: skip

    torch.manual_seed(cfg.seed)
    model_cfg = CILppConfig.from_dict({**preset.model.to_dict()})
    backbone = CILpp(model_cfg).backbone  # the policy's own backbone, initialised as training initialises it
    heads = DenseHeads(backbone.out_channels)
    if preset.channels_last:
        backbone.to(memory_format=torch.channels_last)
        heads.to(memory_format=torch.channels_last)
    params = list(backbone.parameters()) + list(heads.parameters())
    optimizer = torch.optim.AdamW(params, lr=cfg.lr, weight_decay=0.01)
    start, rows = 0, []
    if state_path.is_file():
        try:
            st = torch.load(state_path, map_location="cpu", weights_only=True)
            backbone.load_state_dict(st["backbone"])
            heads.load_state_dict(st["heads"])
            optimizer.load_state_dict(st["optimizer"])
            start = int(st["epoch"]) + 1
        except Exception as exc:  # noqa: BLE001 - a damaged file of any kind
            raise SumodriveError(f"cannot resume from {state_path} ({type(exc).__name__}); delete it to start over")\
                from None  # fmt: skip
        rows = [r for r in _read_rows(metrics_path) if r["epoch"] < start] if metrics_path.is_file() else []
        log.info("resuming %s after epoch %d", out, start - 1)
    train_ds, train_parts = _datasets(cfg, chosen, train=True)
    val_ds, _ = _datasets(cfg, chosen, train=False)
    if train_ds is None:
        raise SumodriveError("no training episode left after the validation split; collect more episodes")
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(meta_path, json.dumps(meta, indent=1, sort_keys=True) + "\n")

    for epoch in range(start, cfg.epochs):
        lr = cfg.lr * (0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * epoch / cfg.epochs)))
        for g in optimizer.param_groups:
            g["lr"] = lr
        from torch.utils.data import ConcatDataset

        for p in train_parts:
            p.set_epoch(epoch)
        train_ds = ConcatDataset(train_parts)  # its lengths change with the epoch's frames
        sampler = EpochSampler(len(train_ds), cfg.seed)
        sampler.set_epoch(epoch)
        loader = DataLoader(train_ds, batch_size=cfg.batch_size, sampler=sampler, num_workers=cfg.loader_workers,
                            drop_last=len(train_ds) > cfg.batch_size)  # fmt: skip
        backbone.train()
        heads.train()
        t0 = time.perf_counter()
        sums, n = [0.0, 0.0], 0
        from sumodrive.harness.core.progress import progress_bar

        bar = progress_bar(len(loader), f"pretrain epoch {epoch + 1}/{cfg.epochs}", "batch", cfg.progress)
        for b in loader:
            x = b["images"].flatten(0, 1)  # (B*K, 3, H, W)
            if preset.channels_last:
                x = x.contiguous(memory_format=torch.channels_last)
            with forward_precision(preset, x.device):
                ho = heads(backbone(x))
            ce, l1 = dense_losses(ho, b["seg"], b["depth"])
            loss = ce + l1
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, 1.0)
            optimizer.step()
            k = b["images"].shape[0]
            sums[0] += float(ce.detach()) * k
            sums[1] += float(l1.detach()) * k
            n += k
            bar.update(1)
        bar.close()
        train_s = time.perf_counter() - t0
        vce, vl1, vacc = _validate(backbone, heads, val_ds, cfg.batch_size) if val_ds is not None else (math.nan,) * 3
        row = {"epoch": epoch, "lr": lr, "train_seg_ce": sums[0] / max(n, 1), "train_depth_l1": sums[1] / max(n, 1),
               "val_seg_ce": vce, "val_depth_l1": vl1, "val_pixel_acc": vacc, "samples_per_s": n / max(train_s, 1e-9),
               "wall_s": time.perf_counter() - t0}  # fmt: skip
        rows.append(row)
        # last.pt is the commit point: a kill before it repeats the epoch (metrics keep rows before its epoch)
        _write_metrics(metrics_path, rows)
        _save(out / "backbone.pt", {k: v.detach().clone().contiguous() for k, v in backbone.state_dict().items()})
        _save(state_path, {"backbone": backbone.state_dict(), "heads": heads.state_dict(),
                           "optimizer": optimizer.state_dict(), "epoch": epoch})  # fmt: skip
        log.info("pretrain epoch %d: seg CE %.4f depth L1 %.4f | val CE %.4f L1 %.4f acc %.3f | %.1f samples/s",
                 epoch, row["train_seg_ce"], row["train_depth_l1"], vce, vl1, vacc, row["samples_per_s"])  # fmt: skip
    meta["epochs_done"] = len(rows)
    meta["backbone_sha256"] = file_sha256(out / "backbone.pt") if (out / "backbone.pt").is_file() else None
    atomic_write_text(meta_path, json.dumps(meta, indent=1, sort_keys=True) + "\n")
    return meta


def _read_rows(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return [{k: (int(v) if k == "epoch" else float(v)) for k, v in r.items()} for r in csv.DictReader(fh)]


@torch.no_grad()
def _validate(backbone, heads, ds, batch: int) -> tuple[float, float, float]:
    from torch.utils.data import DataLoader

    backbone.eval()
    heads.eval()
    ce_sum = l1_sum = acc_sum = 0.0
    n = 0
    for b in DataLoader(ds, batch_size=batch, shuffle=False):
        x = b["images"].flatten(0, 1)
        ho = heads(backbone(x))
        ce, l1 = dense_losses(ho, b["seg"], b["depth"])
        acc = (ho[0].argmax(1) == b["seg"].reshape(-1, *b["seg"].shape[-2:])).float().mean()
        k = b["images"].shape[0]
        ce_sum, l1_sum, acc_sum, n = ce_sum + float(ce) * k, l1_sum + float(l1) * k, acc_sum + float(acc) * k, n + k
    return ce_sum / max(n, 1), l1_sum / max(n, 1), acc_sum / max(n, 1)
