"""``sumodrive train``: CIL++ and its attention-guided / mask-input variants on a collected dataset.

Methods (``--method``):

* ``cilpp``      plain CIL++, action loss only;
* ``att-loss``   action loss + λ_att · KL(target ‖ attention of the preset's layer) (the paper's L_att);
* ``soft-mask``  the saliency mask as a 4th input channel (ground-truth M in training, or f(M)
  with ``noisy_masks``), action loss only;
* ``hard-mask``  the normalised image multiplied by the mask, action loss only.

The attention loss is computed (and logged) for every method; only ``att-loss`` optimises it.

Outputs in ``out``::

    best.pt       the checkpoint with the lowest validation objective so far
    last.pt       the checkpoint after the last finished epoch, with the optimiser state (resume)
    metrics.csv   one row per epoch (:data:`METRIC_COLUMNS`), rewritten atomically each epoch
    tb/           TensorBoard scalars (per step and per epoch)

Re-running with the same ``out`` resumes after the epoch stored in ``last.pt`` (a larger
``epochs`` extends the run); a different configuration is refused. With ``WORLD_SIZE`` > 1 (a
``torchrun`` launch) every process trains on its shard of each epoch (``DistributedSampler``)
under DistributedDataParallel and rank 0 writes the outputs.

Determinism: weights are initialised from ``seed``, and epoch ``e`` shuffles with a generator
seeded by (seed, e), so the same seed and data give the same weights on CPU, resumed or not.

Device (``device``, ``--device``): ``cpu`` (the default), ``cuda``, ``cuda:N`` or ``auto`` (CUDA
when available). The model, the optimiser state and every batch live there; the initial weights
are drawn on the CPU first, so they do not depend on the device. Under ``torchrun`` ``cuda``
(or ``auto`` on a CUDA machine) gives each rank the GPU of its ``LOCAL_RANK`` (NCCL), ``cpu``
trains on the CPUs (gloo). A run may be resumed on another device: the checkpoints hold CPU
tensors and record the device only as information (``meta["device"]``).
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import logging
import math
import os
import sys
import time
from collections.abc import Callable
from contextlib import nullcontext
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader, Sampler

from sumodrive.harness.core.atomic import atomic_write_text
from sumodrive.harness.core.dataformat import CAMERAS, MANIFEST
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.folders import RUN, TRAINING, check_out, folder_kind
from sumodrive.harness.core.versions import head_commit
from sumodrive.model.checkpoint import CheckpointError, read_checkpoint, save_checkpoint
from sumodrive.model.cilpp import (
    IMAGENET_MEAN,
    IMAGENET_STD,
    SPEED_OFFSET_MPS,
    SPEED_SCALE_MPS,
    CILpp,
    CILppConfig,
    SelfAttention,
)
from sumodrive.model.dataset import DrivingDataset, list_episodes, select_episodes, split_episodes
from sumodrive.model.losses import action_loss, attention_loss
from sumodrive.model.presets import TrainPreset

log = logging.getLogger(__name__)

METHODS = ("cilpp", "att-loss", "soft-mask", "hard-mask")
MASK_MODE = {"cilpp": "none", "att-loss": "none", "soft-mask": "soft", "hard-mask": "hard"}
METRIC_COLUMNS = (
    "epoch",
    "lr",
    "train_action_loss",
    "train_attention_loss",
    "val_action_loss",
    "val_attention_loss",
    "samples_per_s",
    "wall_s",
    "steps_s",
    "data_s",
    "val_s",
)
#: Meta keys of the training configuration that a resumed run must share with the stored one.
RESUME_KEYS = ("preset", "method", "att_weight", "hours", "weathers", "noisy_masks", "seed", "dataset_sha256",
               "val_fraction", "backbone_weights_sha256", "mask_predictor_sha256", "init_from_sha256")  # fmt: skip


@dataclass(frozen=True)
class TrainConfig:
    """One ``sumodrive train`` run.

    data: the collection folder (``sumodrive collect --out``).
    out: the run folder (best.pt, last.pt, metrics.csv, tb/).
    preset: architecture + hyper-parameters (``model.presets``); the command-set size is taken
      from the dataset (4 or 6).
    method: one of :data:`METHODS`.
    att_weight: λ_att of ``att-loss`` (None = the preset's).
    hours: a seeded random subset of whole episodes of about this many hours (None = all).
    weathers: only episodes of these weathers (None = all).
    noisy_masks: masks / targets from f(M) instead of M.
    epochs: total epochs of the run (None = the preset's).
    seed: weights, episode split, subset and shuffling.
    batch_size: overrides the preset's (None = the preset's).
    val_fraction: share of episodes held out for validation (at least one when there are two).
    backbone_weights: torchvision ResNet weights to start the backbone from.
    init_from: a policy checkpoint (``best.pt`` of an earlier run, of the same architecture) whose
      weights the whole network starts from: a DAgger round warm-started from the round before.
    mask_predictor: a ``train-masks`` checkpoint stored in the policy's checkpoint (soft/hard-mask).
    allow_appearance_mismatch: train on data of another renderer appearance version.
    allow_test_weather: train on episodes of a validation or test weather (refused by default;
      recorded in the checkpoint's metadata).
    loader_workers: DataLoader worker processes (0 = in the training process).
    threads: torch CPU threads of the training process (None = torch's default, one per core). On
      shared cores 1 is often several times faster: intra-op threads of the small per-sample ops
      spin against other jobs.
    progress: show tqdm bars.
    device: ``cpu``, ``cuda``, ``cuda:N`` or ``auto`` (see the module docstring).
    after_epoch: called (no arguments) after each epoch's ``last.pt`` is written, in the process
      that writes it: a study keeps the training's state in progress with it.
    """

    data: Path
    out: Path
    preset: TrainPreset
    method: str = "cilpp"
    att_weight: float | None = None
    hours: float | None = None
    weathers: tuple[str, ...] | None = None
    noisy_masks: bool = False
    epochs: int | None = None
    seed: int = 0
    batch_size: int | None = None
    val_fraction: float = 0.1
    backbone_weights: Path | None = None
    init_from: Path | None = None
    mask_predictor: Path | None = None
    allow_appearance_mismatch: bool = False
    loader_workers: int = 0
    threads: int | None = None
    progress: bool = True
    device: str = "cpu"
    allow_test_weather: bool = False
    after_epoch: Callable[[], None] | None = None

    def __post_init__(self) -> None:
        from sumodrive.model.device import check_device_spec

        object.__setattr__(self, "device", check_device_spec(self.device))
        if self.threads is not None and self.threads < 1:
            raise SumodriveError(f"--threads must be >= 1; got {self.threads}")
        if self.method not in METHODS:
            raise SumodriveError(f"--method must be one of {', '.join(METHODS)}; got {self.method!r}")
        if self.hours is not None and not (self.hours > 0 and math.isfinite(self.hours)):
            raise SumodriveError(f"--hours must be a finite number > 0; got {self.hours}")
        if self.loader_workers < 0:
            raise SumodriveError(f"--loader-workers must be >= 0; got {self.loader_workers}")
        if self.epochs is not None and self.epochs < 1:
            raise SumodriveError(f"--epochs must be >= 1; got {self.epochs}")
        if self.att_weight is not None and not self.att_weight >= 0:
            raise SumodriveError(f"--att-weight must be >= 0; got {self.att_weight}")
        if self.batch_size is not None and self.batch_size < 1:
            raise SumodriveError(f"batch size must be >= 1; got {self.batch_size}")
        if self.init_from is not None and self.backbone_weights is not None:
            raise SumodriveError("--init-from and --backbone-weights both set the starting weights; give one")
        if self.mask_predictor is not None and self.method not in ("soft-mask", "hard-mask"):
            raise SumodriveError("--mask-predictor is only for --method soft-mask or hard-mask")

    @property
    def total_epochs(self) -> int:
        return self.epochs if self.epochs is not None else self.preset.epochs

    @property
    def lambda_att(self) -> float:
        return self.att_weight if self.att_weight is not None else self.preset.attention_loss_weight


@dataclass(frozen=True)
class TrainResult:
    """What a run left: the output files, the epochs done and the best validation objective
    (as seen by this process; under DDP rank 0's is the one that chose best.pt)."""

    out: Path
    best: Path
    last: Path
    metrics: Path
    start_epoch: int
    epochs: int
    best_val_loss: float
    samples_per_s: float


# ------------------------------------------------------------------ helpers


def file_sha256(path: str | os.PathLike) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def read_manifest(data: Path) -> tuple[dict, str]:
    """The collection's manifest and the dataset's identity: :func:`dataset_sha256` of it."""
    path = Path(data) / MANIFEST
    if not path.is_file():
        raise SumodriveError(f"{data} is not a collection (no {MANIFEST}); run `sumodrive collect --out {data}`")
    raw = path.read_bytes()
    try:
        manifest = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise SumodriveError(f"{path} is not valid JSON ({exc}); re-run `sumodrive collect`") from None
    if not isinstance(manifest, dict):
        raise SumodriveError(f"{path} is not a collection's manifest (not a JSON object); re-run `sumodrive collect`")
    return manifest, dataset_sha256(manifest)


def dataset_sha256(manifest: dict) -> str:
    """A dataset's identity: the sha256 of its manifest in canonical JSON, less ``code_versions``
    (the commits that collected it), so that the same seeded collection made again at another
    commit (a study going on on another machine) is the same dataset to a resumed training."""
    rest = {k: v for k, v in manifest.items() if k != "code_versions"}
    return hashlib.sha256(json.dumps(rest, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def check_appearance(manifest: dict, data: Path, allow_mismatch: bool) -> int | str:
    """The dataset's renderer appearance version; refuses one that differs from the renderer's."""
    from sumodrive.render.version import APPEARANCE_VERSION

    found = manifest.get("appearance_version")
    if found != APPEARANCE_VERSION and not allow_mismatch:
        raise SumodriveError(
            f"{data} was rendered with appearance version {found!r} but the renderer is at version "
            f"{APPEARANCE_VERSION}; re-collect the data, or pass --allow-appearance-mismatch"
        )
    return found


def write_metrics(path: Path, rows: list[dict]) -> None:
    """All epoch rows to ``path`` at once (write to a temporary file, then rename)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(METRIC_COLUMNS), lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _fmt(row.get(k, math.nan)) for k in METRIC_COLUMNS})  # older runs lack the timings
    atomic_write_text(path, buf.getvalue())


def read_metrics(path: Path) -> list[dict]:
    if not path.is_file():
        return []
    with open(path, newline="") as fh:
        return [{k: (int(v) if k == "epoch" else float(v)) for k, v in row.items()} for row in csv.DictReader(fh)]


def _fmt(v) -> str:
    return str(v) if isinstance(v, int) else f"{v:.6g}"


def optimizer_tensors(optimizer: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], list[dict]]:
    """An optimiser's state as a flat {name: tensor} (for ``extra_state``) and its JSON param groups."""
    sd = optimizer.state_dict()
    flat = {f"{i}.{k}": torch.as_tensor(v) for i, st in sd["state"].items() for k, v in st.items()}
    return flat, sd["param_groups"]


def load_optimizer_tensors(optimizer: torch.optim.Optimizer, flat: dict, param_groups: list[dict]) -> None:
    state: dict[int, dict] = {}
    for name, v in flat.items():
        i, _, k = name.partition(".")
        state.setdefault(int(i), {})[k] = v
    optimizer.load_state_dict({"state": state, "param_groups": param_groups})


def preprocessing_meta(config: CILppConfig, render_size_px: int) -> dict:
    """How camera images and measurements become network inputs (the policy agent repeats it)."""
    return {
        "cameras": list(CAMERAS),
        "render_size_px": [int(render_size_px), int(render_size_px)],
        "image_size": list(config.image_size),
        "resize": "none" if tuple(config.image_size) == (render_size_px, render_size_px) else "cv2.INTER_AREA",
        "pixel_scale": 1.0 / 255.0,
        "image_mean": list(IMAGENET_MEAN),
        "image_std": list(IMAGENET_STD),
        "speed_offset_mps": SPEED_OFFSET_MPS,
        "speed_scale_mps": SPEED_SCALE_MPS,
        "n_commands": config.n_commands,
    }


class EpochSampler(Sampler[int]):
    """A permutation of ``n`` indices seeded by (seed, epoch): the same for a resumed run."""

    def __init__(self, n: int, seed: int) -> None:
        self.n, self.seed, self.epoch = n, seed, 0

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def __iter__(self):
        g = torch.Generator().manual_seed(self.seed * 100_003 + self.epoch)
        return iter(torch.randperm(self.n, generator=g).tolist())

    def __len__(self) -> int:
        return self.n


@dataclass
class _Dist:
    world_size: int = 1
    rank: int = 0
    local_rank: int = 0

    @property
    def main(self) -> bool:
        return self.rank == 0


def _init_distributed(device_spec: str = "cpu") -> tuple[_Dist, torch.device]:
    from sumodrive.model.device import resolve_device

    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world <= 1:
        return _Dist(), resolve_device(device_spec)
    import torch.distributed as dist

    rank, local = int(os.environ.get("RANK", "0")), int(os.environ.get("LOCAL_RANK", "0"))
    if device_spec.startswith("cuda:"):
        raise SumodriveError(f"--device {device_spec} under torchrun: pass --device cuda, and each rank trains on "
                             "the GPU of its LOCAL_RANK")  # fmt: skip
    device = resolve_device(device_spec)  # cpu, or the CUDA check (a clean error without it); then LOCAL_RANK's GPU
    if device.type == "cuda":
        torch.cuda.set_device(local)
        device = torch.device("cuda", local)
        backend = "nccl"
    else:
        backend = "gloo"
    if not dist.is_initialized():
        dist.init_process_group(backend=backend)
    return _Dist(world, rank, local), device


def _all_reduce_sum(values: list[float], dist_info: _Dist, device: torch.device) -> list[float]:
    if dist_info.world_size == 1:
        return values
    import torch.distributed as dist

    t = torch.tensor(values, dtype=torch.float64, device=device)
    dist.all_reduce(t)
    return t.tolist()


# ------------------------------------------------------------------ the run


def train(cfg: TrainConfig) -> TrainResult:
    """Train (or resume) one run; returns where its outputs are. See the module docstring."""
    dist_info, device = _init_distributed(cfg.device)
    if cfg.threads is not None:
        torch.set_num_threads(cfg.threads)
    data, out = Path(cfg.data), Path(cfg.out)
    if folder_kind(data) == RUN:
        raise SumodriveError(f"--data {data} is an evaluation run folder, not a dataset; pass a folder written by "
                             "sumodrive collect")  # fmt: skip
    check_out(out, TRAINING)  # before the cache is built: missing, empty or a training run (resume)
    manifest, manifest_sha = read_manifest(data)
    appearance = check_appearance(manifest, data, cfg.allow_appearance_mismatch)
    render_px = manifest.get("image_size_px")
    if not isinstance(render_px, int):
        raise SumodriveError(f"{data} mixes image sizes {render_px}; train on a collection of one --image-size")

    episodes = list_episodes(data)
    chosen = select_episodes(episodes, weathers=cfg.weathers, hours=cfg.hours, seed=cfg.seed)
    if not chosen:
        raise SumodriveError(f"no episode of {data} matches --weathers {cfg.weathers} / --hours {cfg.hours}; "
                             "widen the selection")  # fmt: skip
    from sumodrive.harness.core.config import check_learning_weathers

    check_learning_weathers(sorted({e.weather for e in chosen}), "train", cfg.allow_test_weather)
    n_commands = max(e.n_commands for e in chosen)
    preset = cfg.preset
    model_cfg = CILppConfig.from_dict({**preset.model.to_dict(), "n_commands": n_commands,
                                       "mask_mode": MASK_MODE[cfg.method],
                                       "speed_head": preset.speed_loss_weight > 0})  # fmt: skip
    train_eps, val_eps = split_episodes(chosen, cfg.val_fraction, seed=cfg.seed)
    if not val_eps:
        log.warning("only %d episode(s): no validation set, best.pt is chosen by the training loss", len(chosen))

    mask_meta, mask_state = None, None
    if cfg.mask_predictor is not None:
        from sumodrive.model.u2net import load_mask_predictor

        predictor, mask_meta = load_mask_predictor(cfg.mask_predictor)
        mask_state = predictor.state_dict()
    elif cfg.method in ("soft-mask", "hard-mask"):
        log.warning("no --mask-predictor: the checkpoint cannot drive (it needs masks at test time)")

    run_meta = {
        "preset": _preset_dict(preset),
        "method": cfg.method,
        "att_weight": cfg.lambda_att if cfg.method == "att-loss" else 0.0,
        "attention_layer": preset.attention_layer,
        "hours": cfg.hours,
        "hours_used": sum(e.frames for e in chosen) / 36000.0,
        "weathers": list(cfg.weathers) if cfg.weathers is not None else None,
        "weathers_used": sorted({e.weather for e in chosen}),
        "towns_used": sorted({e.town for e in chosen}),
        "rounds_used": {
            str(r): sum(e.frames for e in chosen if e.round == r) for r in sorted({e.round for e in chosen})
        },
        "train_episodes": [e.name for e in train_eps],
        "val_episodes": [e.name for e in val_eps],
        "val_fraction": cfg.val_fraction,
        "noisy_masks": cfg.noisy_masks,
        "seed": cfg.seed,
        "dataset_sha256": manifest_sha,
        "dataset": str(data),
        "preprocessing": preprocessing_meta(model_cfg, render_px),
        "appearance_version": appearance,
        "git_commit": head_commit(),
        "backbone_weights_sha256": file_sha256(cfg.backbone_weights) if cfg.backbone_weights else None,
        "mask_predictor_sha256": file_sha256(cfg.mask_predictor) if cfg.mask_predictor else None,
        "mask_predictor": mask_meta,
        "init_from_sha256": file_sha256(cfg.init_from) if cfg.init_from else None,
        "batch_size": cfg.batch_size or preset.batch_size,
        "device": str(device),  # information only: not a resume key
        "allow_test_weather": cfg.allow_test_weather,
    }
    if preset.augment:
        from sumodrive.model.augment import PhotometricAugment

        run_meta["augment"] = PhotometricAugment(cfg.seed).meta()

    torch.manual_seed(cfg.seed)
    np.random.seed(cfg.seed % 2**32)
    model = CILpp(model_cfg)
    if cfg.backbone_weights is not None:
        from sumodrive.model.resnet import ResNetWeightsError, load_torchvision_state_dict

        try:
            load_torchvision_state_dict(model.backbone, cfg.backbone_weights)
        except (ResNetWeightsError, OSError) as exc:
            raise SumodriveError(f"--backbone-weights {cfg.backbone_weights}: {exc}") from None
    if cfg.init_from is not None:
        try:
            start = read_checkpoint(cfg.init_from)
        except CheckpointError as exc:
            raise SumodriveError(f"--init-from {cfg.init_from}: {exc}") from None
        if start.config != model_cfg:
            diff = sorted(k for k, v in model_cfg.to_dict().items() if start.config.to_dict().get(k) != v)
            raise SumodriveError(f"--init-from {cfg.init_from} is another architecture (differs in {', '.join(diff)}); "
                                 "start from a checkpoint of the same preset and method")  # fmt: skip
        model.load_state_dict(start.state_dict)
        run_meta["init_from"] = {"path": str(cfg.init_from), "epoch": start.meta.get("epoch")}
    heads = aux_heads(model, preset, device)
    model.to(device)
    prepare_for_training(model, preset)
    params = list(model.parameters()) + (list(heads.parameters()) if heads is not None else [])
    optimizer = torch.optim.AdamW(params, lr=preset.lr, weight_decay=preset.weight_decay)

    last_path, best_path, metrics_path = out / "last.pt", out / "best.pt", out / "metrics.csv"
    start_epoch, best_val, rows = 0, math.inf, []
    if last_path.exists():
        start_epoch, best_val = _resume(last_path, run_meta, model, optimizer, device, heads)
        rows = [r for r in read_metrics(metrics_path) if r["epoch"] < start_epoch]
        log.info("resuming %s after epoch %d", out, start_epoch - 1)
    if start_epoch >= cfg.total_epochs:
        log.info("%s already holds %d epochs; nothing to do", out, start_epoch)

    ddp_model = model
    if dist_info.world_size > 1:
        from torch.nn.parallel import DistributedDataParallel

        ddp_model = DistributedDataParallel(model, device_ids=[device.index] if device.type == "cuda" else None)

    # validation thins the waits like training (one fixed draw: ``set_epoch(0)``), so that best.pt is
    # chosen on the objective that training optimises, not on one dominated by "brake when standing"
    ds_kw = dict(image_size=model_cfg.image_size, grid=preset.token_grid, n_commands=n_commands, noisy=cfg.noisy_masks,
                 with_masks=model_cfg.mask_mode != "none", progress=cfg.progress and dist_info.main,
                 frame_stride=preset.frame_stride, standstill_keep=preset.standstill_keep, seed=cfg.seed,
                 balance_bins=preset.balance_bins, with_labels=heads is not None)  # fmt: skip
    augment = None
    if preset.augment:
        from sumodrive.model.augment import PhotometricAugment

        augment = PhotometricAugment(cfg.seed)
    train_ds = DrivingDataset(data, train_eps, augment=augment, **ds_kw)
    val_ds = DrivingDataset(data, val_eps, **ds_kw) if val_eps else None
    batch = cfg.batch_size or preset.batch_size

    def epoch_loader(epoch: int) -> DataLoader:
        """The epoch's loader: with a frame stride each epoch has its own frames (and length), so
        the sampler is made after ``set_epoch``."""
        train_ds.set_epoch(epoch)
        if dist_info.world_size > 1:
            from torch.utils.data.distributed import DistributedSampler

            sampler = DistributedSampler(train_ds, dist_info.world_size, dist_info.rank, shuffle=True, seed=cfg.seed)
        else:
            sampler = EpochSampler(len(train_ds), cfg.seed)
        sampler.set_epoch(epoch)
        return DataLoader(train_ds, batch_size=batch, sampler=sampler, num_workers=cfg.loader_workers,
                          drop_last=len(train_ds) > batch, persistent_workers=False,
                          pin_memory=device.type == "cuda")  # fmt: skip

    writer = None
    if dist_info.main:
        out.mkdir(parents=True, exist_ok=True)
        from torch.utils.tensorboard import SummaryWriter

        writer = SummaryWriter(str(out / "tb"), purge_step=start_epoch)
    lam = run_meta["att_weight"]
    samples_per_s = float("nan")
    try:
        for epoch in range(start_epoch, cfg.total_epochs):
            lr = preset.lr_at_epoch(epoch)
            for group in optimizer.param_groups:
                group["lr"] = lr
            loader = epoch_loader(epoch)
            t0 = time.perf_counter()
            timing: dict[str, float] = {}
            train_act, train_att, n_train = _run_epoch(ddp_model, loader, optimizer, preset, lam, device,
                                                       desc=f"epoch {epoch + 1}/{cfg.total_epochs}",
                                                       progress=cfg.progress and dist_info.main,
                                                       heads=heads, timing=timing)  # fmt: skip
            train_s = time.perf_counter() - t0
            n_all, act_sum, att_sum = _all_reduce_sum([n_train, train_act * n_train, train_att * n_train],
                                                      dist_info, device)  # fmt: skip
            train_act, train_att = act_sum / max(n_all, 1), att_sum / max(n_all, 1)
            samples_per_s = n_all / train_s if train_s > 0 else float("nan")
            t_val = time.perf_counter()
            if val_ds is not None:
                val_ds.set_epoch(0)
                val_act, val_att = _evaluate(model, val_ds, batch, preset, device)
                val_obj = val_act + lam * val_att
            else:
                val_act = val_att = float("nan")
                val_obj = train_act + lam * train_att
            wall_s = time.perf_counter() - t0
            row = {"epoch": epoch, "lr": lr, "train_action_loss": train_act, "train_attention_loss": train_att,
                   "val_action_loss": val_act, "val_attention_loss": val_att, "samples_per_s": samples_per_s,
                   "wall_s": wall_s, "steps_s": timing["steps_s"], "data_s": timing["data_s"],
                   "val_s": time.perf_counter() - t_val}  # fmt: skip
            rows.append(row)
            improved = val_obj < best_val
            best_val = min(best_val, val_obj)
            if dist_info.main:
                extra = {"mask_predictor": mask_state} if mask_state is not None else {}
                if heads is not None:  # training-only heads: kept in last.pt for a resume
                    extra_last = {**extra, "aux_heads": heads.state_dict()}
                else:
                    extra_last = extra
                meta = {**run_meta, "epoch": epoch, "val_objective": val_obj, "best_val_objective": best_val}
                # last.pt is the commit point, written last: a kill before it repeats the epoch, and the
                # resume keeps the metrics rows of the epochs before it (the epoch's row was written first)
                write_metrics(metrics_path, rows)
                if improved:
                    save_checkpoint(best_path, model, model_cfg, meta, extra)
                opt_flat, groups = optimizer_tensors(optimizer)
                save_checkpoint(last_path, model, model_cfg, {**meta, "optimizer_param_groups": groups},
                                {**extra_last, "optimizer": opt_flat})  # fmt: skip
                if cfg.after_epoch is not None:
                    cfg.after_epoch()
                for k, v in row.items():
                    if k != "epoch":
                        writer.add_scalar(f"epoch/{k}", v, epoch)
                writer.flush()
                log.info("epoch %d: lr %.3g train act %.4f att %.4f | val act %.4f att %.4f | %.1f samples/s",
                         epoch, lr, train_act, train_att, val_act, val_att, samples_per_s)  # fmt: skip
    finally:
        if writer is not None:
            writer.close()
        if dist_info.world_size > 1:
            import torch.distributed as dist

            dist.destroy_process_group()
    return TrainResult(out, best_path, last_path, metrics_path, start_epoch, cfg.total_epochs, best_val, samples_per_s)


#: Preset fields added after runs were stored: left out of the run's record at their defaults, so
#: that those runs still resume.
_NEW_PRESET_FIELDS = {"precision": "fp32", "channels_last": False, "speed_loss_weight": 0.0, "balance_bins": False,
                      "augment": False, "aux_weight": 0.0, "attention_fp32": "block"}


def _preset_dict(preset: TrainPreset) -> dict:
    d = {f.name: getattr(preset, f.name) for f in fields(preset) if f.name not in ("model", "epochs")}
    for k, default in _NEW_PRESET_FIELDS.items():
        if d[k] == default:
            del d[k]
    d["model"] = preset.model.to_dict()
    d["lr_milestones"] = list(preset.lr_milestones)
    return d


def _resume(last_path: Path, run_meta: dict, model: CILpp, optimizer, device, heads=None) -> tuple[int, float]:
    try:
        # read onto the CPU: load_state_dict copies the weights to the model's device, and the
        # optimiser's load_state_dict moves its moments there but keeps Adam's step counts on the
        # CPU, as a non-capturable AdamW needs them
        contents = read_checkpoint(last_path)
    except CheckpointError as exc:
        raise SumodriveError(f"cannot resume from {last_path}: {exc}") from None
    stored = contents.meta
    fresh = json.loads(json.dumps(run_meta))
    differ = [k for k in RESUME_KEYS if stored.get(k) != fresh.get(k)]
    if contents.config != model.config:
        differ.append("architecture")
    if differ:
        detail = "; ".join(f"{k}: stored {stored.get(k)!r}, now {fresh.get(k)!r}" for k in differ[:3])
        raise SumodriveError(
            f"{last_path.parent} holds a run with another configuration ({detail}); "
            "use another --out or repeat the stored run's options"
        )
    if "optimizer" not in contents.extra_state or "optimizer_param_groups" not in stored:
        raise SumodriveError(f"{last_path} has no optimiser state; it is not a training run's last.pt")
    model.load_state_dict(contents.state_dict)
    model.to(device)
    if heads is not None:
        if "aux_heads" not in contents.extra_state:
            raise SumodriveError(f"{last_path} has no auxiliary heads; it is not a run of this configuration")
        heads.load_state_dict(contents.extra_state["aux_heads"])
    load_optimizer_tensors(optimizer, contents.extra_state["optimizer"], stored["optimizer_param_groups"])
    return int(stored["epoch"]) + 1, float(stored["best_val_objective"])


def _batch_inputs(batch: dict, device: torch.device, with_masks: bool):
    images = batch["images"].to(device, non_blocking=True)
    masks = batch["masks"].to(device, non_blocking=True) if with_masks else None
    return images, batch["speed"].to(device), batch["command"].to(device), masks


def prepare_for_training(model: CILpp, preset: TrainPreset) -> CILpp:
    """The preset's memory format for the weights (channels-last) and the part of each attention
    block kept in fp32 under autocast."""
    for module in model.modules():
        if isinstance(module, SelfAttention):
            module.fp32_projections = preset.attention_fp32 == "block"
    if preset.channels_last:
        model.to(memory_format=torch.channels_last)
    return model


def forward_precision(preset: TrainPreset, device: torch.device):
    """The context the training forward runs in: bf16 autocast for ``precision`` bf16, else none."""
    return torch.autocast(device.type, dtype=torch.bfloat16) if preset.precision == "bf16" else nullcontext()


_FEATURES: dict = {}


def _keep_features(module, inputs, output) -> None:
    """Forward hook on the backbone: its feature map, for the auxiliary heads."""
    _FEATURES["backbone"] = output


def aux_heads(model, preset: TrainPreset, device):
    """``preset.aux_weight`` > 0: the auxiliary segmentation and depth heads (``model.dense.DenseHeads``)
    on ``model``'s backbone feature map, which a forward hook hands to :func:`train_step`; else None."""
    if preset.aux_weight <= 0:
        return None
    from sumodrive.model.dense import DenseHeads

    heads = DenseHeads(model.backbone.out_channels)
    model.backbone.register_forward_hook(_keep_features)
    heads.to(device)
    if preset.channels_last:
        heads.to(memory_format=torch.channels_last)
    return heads


def train_step(model, optimizer, batch: dict, preset: TrainPreset, lam: float, device, with_masks: bool,
               heads=None, all_attention: bool = False):  # fmt: skip
    """One optimiser step on a loader batch: forward (in ``forward_precision``), action loss +
    ``lam`` x attention loss in fp32 (+ ``preset.aux_weight`` x the auxiliary segmentation and
    depth losses of ``heads``), backward, gradient clipping, AdamW. Returns (action loss,
    attention loss, batch size). Only the supervised layer's attention weights are materialised (the
    other layers run the fused kernel, the same fp32 arithmetic); ``all_attention`` computes every
    layer's, as before (the benchmark's baseline)."""
    images, speed, command, masks = _batch_inputs(batch, device, with_masks)
    action_target = batch["action"].to(device)
    target = batch["target"].to(device)
    with_speed = preset.speed_loss_weight > 0
    with forward_precision(preset, device):
        out = model(images, speed, command, masks, return_speed=with_speed,
                    attention_layers=None if all_attention else (preset.attention_layer,))
        aux = heads(_FEATURES.pop("backbone")) if heads is not None else None
    pred, attentions = out[0], out[1]
    l_act = action_loss(pred.float(), action_target)
    l_att = attention_loss(attentions[preset.attention_layer].float(), target, check_target=False)
    loss = l_act + lam * l_att if lam > 0 else l_act
    if with_speed:  # CILRS: the speed from the images alone, L1 on the normalised speed
        loss = loss + preset.speed_loss_weight * (out[2].float() - speed).abs().mean()
    if aux is not None:
        from sumodrive.model.dense import dense_losses

        ce, l1 = dense_losses(aux, batch["seg"].to(device), batch["depth"].to(device))
        loss = loss + preset.aux_weight * (ce + l1)
    optimizer.zero_grad(set_to_none=True)
    loss.backward()
    params = [p for g in optimizer.param_groups for p in g["params"]]
    torch.nn.utils.clip_grad_norm_(params, preset.grad_clip_norm)
    optimizer.step()
    return l_act, l_att, images.shape[0]


def _run_epoch(model, loader, optimizer, preset: TrainPreset, lam: float, device, desc: str, progress: bool,
               heads=None, timing: dict | None = None):  # fmt: skip
    """One pass over ``loader``; returns (mean action loss, mean attention loss, samples). ``timing``
    (if given) receives ``steps_s``, the seconds spent in optimiser steps, and ``data_s``, the
    seconds spent waiting for the loader's batches (worker start-up included)."""
    from tqdm import tqdm

    net = model.module if hasattr(model, "module") else model
    with_masks = net.config.mask_mode != "none"
    model.train()
    if heads is not None:
        heads.train()
    act_sum = att_sum = 0.0
    n = 0
    bar = tqdm(loader, desc=desc, unit="batch", file=sys.stderr, disable=not progress, dynamic_ncols=True, leave=False)
    steps_s = data_s = 0.0
    t_wait = time.perf_counter()
    for batch in bar:
        t_step = time.perf_counter()
        data_s += t_step - t_wait
        l_act, l_att, b = train_step(model, optimizer, batch, preset, lam, device, with_masks, heads)
        act_sum += float(l_act.detach()) * b
        att_sum += float(l_att.detach()) * b
        n += b
        bar.set_postfix(act=f"{act_sum / n:.4f}", att=f"{att_sum / n:.4f}")
        t_wait = time.perf_counter()
        steps_s += t_wait - t_step
    bar.close()
    if timing is not None:
        timing.update(steps_s=steps_s, data_s=data_s)
    if n == 0:
        raise SumodriveError(f"{desc} ran no optimiser step: fewer training frames than one batch per process; "
                             "lower --batch-size or train on more data")  # fmt: skip
    return act_sum / max(n, 1), att_sum / max(n, 1), n


@torch.no_grad()
def _evaluate(model: CILpp, dataset: DrivingDataset, batch: int, preset: TrainPreset, device):
    """Mean (action loss, attention loss) over ``dataset`` (every rank computes all of it)."""
    model.eval()
    with_masks = model.config.mask_mode != "none"
    act_sum = att_sum = 0.0
    n = 0
    for b in DataLoader(dataset, batch_size=batch, shuffle=False, pin_memory=device.type == "cuda"):
        images, speed, command, masks = _batch_inputs(b, device, with_masks)
        pred, attentions = model(images, speed, command, masks, attention_layers=(preset.attention_layer,))
        k = images.shape[0]
        act_sum += float(action_loss(pred, b["action"].to(device))) * k
        att_sum += float(attention_loss(attentions[preset.attention_layer], b["target"].to(device),
                                        check_target=False)) * k  # fmt: skip
        n += k
    return act_sum / max(n, 1), att_sum / max(n, 1)


def config_summary(cfg: TrainConfig) -> dict:
    """The run's options as a JSON-friendly dict (for logs)."""
    d = {k: (str(v) if isinstance(v, Path) else v) for k, v in asdict(cfg).items()
         if k not in ("preset", "after_epoch")}
    d["preset"] = cfg.preset.name
    return d
