"""Named architecture + training presets for CIL++.

* ``paper``: the paper's setting (CIL++ public code): 3 cameras at 300x300, ResNet-34 cut after
  layer4 (10x10 tokens per camera, d = 512), 80 epochs, LR 1e-4 halved at epochs 30, 50, 65
  (floor 1e-5), batch 120, λ_att = 10.
* ``cpu``: a small network meant to learn to drive from about 1 h of demonstrations in 30-60 min
  on 2 CPU cores (see :data:`CPU` for the choice and its measurement).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from sumodrive.model.cilpp import CILppConfig, token_grid

PRECISIONS = ("fp32", "bf16")
ATTENTION_FP32 = ("block", "core")


@dataclass(frozen=True)
class TrainPreset:
    """A model architecture plus the training hyper-parameters that go with it.

    epochs: passes over the (subsampled) training frames.
    lr: initial AdamW learning rate; multiplied by ``lr_gamma`` at each epoch in ``lr_milestones``
      (epochs counted from 0, the change applies from that epoch on), never below ``lr_floor``.
    batch_size: samples per optimiser step.
    weight_decay: AdamW decoupled weight decay (0 = plain Adam, as in the public CIL++ code).
    grad_clip_norm: max global gradient L2 norm.
    frame_stride: keep every n-th frame of the 10 FPS recordings (1 = all frames).
    standstill_keep: fraction of the training frames in which the expert stands and keeps
      braking (speed < 0.5 m/s, acceleration <= 0) kept each epoch (a fresh seeded draw per
      epoch; 1 = all). In busy towns about half of all frames are such waits, which teaches the
      net that a speed of 0 means "brake" (the inertia problem of speed-conditioned imitation);
      validation is thinned the same way with one fixed draw.
    attention_loss_weight: λ_att (used only by the attention-loss method); λ_act is 1.
    attention_layer: index into the encoder's layers whose attention the loss guides (-1 = last).
    speed_loss_weight: weight of the speed head's L1 loss (0: no speed head; > 0 builds the model
      with ``speed_head``, CILRS's answer to the inertia problem).
    balance_bins: each epoch draws its frames (as many as it has) with probabilities that give every
      (speed, acceleration-sign) bin the same share, instead of thinning the waits; the bins: speed
      below 0.5, 3 and 6 m/s and above, times accelerating or not.
    augment: the photometric augmentation of ``model.augment`` on every training image (seeded per
      epoch, sample and camera; never on validation).
    aux_weight: weight of auxiliary segmentation + depth losses (``model.dense.DenseHeads`` on the
      backbone's feature map, the renderer's labels) added to the imitation loss (0: none).
    precision: ``fp32``, or ``bf16``: the training forward under bf16 autocast (fp32 master
      weights, losses and optimiser; validation in fp32).
    channels_last: the network's weights (and so its convolutions) in channels-last memory format.
    attention_fp32: what of each self-attention block stays in fp32 under bf16 autocast:
      ``block`` (the q/k/v and output projections too, as before) or ``core`` (only the scores,
      softmax and weighted sum; the projections run in bf16 like every other linear layer).
    """

    name: str
    model: CILppConfig
    epochs: int
    lr: float
    lr_milestones: tuple[int, ...]
    batch_size: int
    weight_decay: float
    lr_gamma: float = 0.5
    lr_floor: float = 1e-5
    grad_clip_norm: float = 1.0
    frame_stride: int = 1
    standstill_keep: float = 1.0
    attention_loss_weight: float = 10.0
    attention_layer: int = -1
    precision: str = "fp32"
    channels_last: bool = False
    speed_loss_weight: float = 0.0
    balance_bins: bool = False
    augment: bool = False
    aux_weight: float = 0.0
    attention_fp32: str = "block"

    def __post_init__(self) -> None:
        if self.epochs < 1 or self.batch_size < 1 or self.frame_stride < 1:
            raise ValueError("epochs, batch_size and frame_stride must be positive")
        if not 0 < self.standstill_keep <= 1:
            raise ValueError(f"standstill_keep must be in (0, 1], got {self.standstill_keep}")
        if not self.aux_weight >= 0:
            raise ValueError(f"aux_weight must be >= 0, got {self.aux_weight}")
        if self.speed_loss_weight < 0:
            raise ValueError(f"speed_loss_weight must be >= 0, got {self.speed_loss_weight}")
        if self.attention_fp32 not in ATTENTION_FP32:
            raise ValueError(f"attention_fp32 must be one of {ATTENTION_FP32}, got {self.attention_fp32!r}")
        if self.precision not in PRECISIONS:
            raise ValueError(f"precision must be one of {PRECISIONS}, got {self.precision!r}")
        if self.lr <= 0 or self.lr_floor < 0 or not 0 < self.lr_gamma <= 1:
            raise ValueError("need lr > 0, lr_floor >= 0 and 0 < lr_gamma <= 1")
        if list(self.lr_milestones) != sorted(set(self.lr_milestones)) or any(
            not 0 < m < self.epochs for m in self.lr_milestones
        ):
            raise ValueError(f"lr_milestones must be increasing epochs in (0, {self.epochs}), got {self.lr_milestones}")
        if not -self.model.n_layers <= self.attention_layer < self.model.n_layers:
            raise ValueError(f"attention_layer {self.attention_layer} is outside the {self.model.n_layers} layers")

    @property
    def image_size(self) -> tuple[int, int]:
        """(H, W) pixels of the network's camera images."""
        return self.model.image_size

    @property
    def token_grid(self) -> tuple[int, int]:
        """(h, w) tokens per camera."""
        return token_grid(self.model)

    def lr_at_epoch(self, epoch: int) -> float:
        """Learning rate used during ``epoch`` (0-based)."""
        n_halvings = sum(1 for m in self.lr_milestones if epoch >= m)
        return max(self.lr * self.lr_gamma**n_halvings, self.lr_floor)


#: The paper's setting.
PAPER = TrainPreset(
    name="paper",
    model=CILppConfig(
        backbone_depth=34,
        backbone_width=64,
        backbone_cut="layer4",
        image_size=(300, 300),
        n_cameras=3,
        n_commands=4,
        d_model=512,
        n_layers=4,
        n_heads=4,
        ffn_dim=2048,
        mlp_dims=(512, 256),
    ),
    epochs=80,
    lr=1e-4,
    lr_milestones=(30, 50, 65),
    batch_size=120,
    weight_decay=0.0,
    frame_stride=1,
)

#: The 2-core CPU setting. Choice: ResNet-18 of base width 16 cut after layer3 (64 channels) at
#: 96x96 px (6x6 tokens per camera, N = 108), projected to a 128-wide encoder (FFN 512, 4 layers,
#: 4 heads), head 128→256→256→2, 1.09 M parameters; trained from scratch.
#: Measured with ``benchmarks/model_bench.py --candidates`` on the 2 CPU cores shared with other
#: jobs (torch 2.13, batch 16, 3 cameras, forward + losses + backward + clip + AdamW), samples/s
#: (median step; quiet-machine figures, contention lowered single runs by up to 10x):
#:   this preset                                          105-132   (batch-1 inference 5-6 ms)
#:   width 32, same cut/size/encoder (6x6)                 71-80
#:   width 16, cut layer4, 192 px, d 256 (6x6)             34-39
#:   width 64, cut layer4, 96 px, d 512 (3x3: too coarse)  11-23
#:   paper preset (ResNet-34, 300 px, 10x10, d 512)        0.4-1.0  (inference ~215 ms)
#: Budget: 1 h of 10 FPS town01-busy data is 36 000 frames; 90 % train, every 3rd frame per epoch
#: (consecutive 10 FPS frames are nearly identical; the offset moves each epoch) and 5 % of the
#: standing-and-braking frames (44 % of that data: waits at lights and in queues; only 9 % of the
#: standing frames start off) leave about 6 300 samples per epoch: ~1 min at ~125 samples/s
#: alone, ~2 min with two trainings sharing the 2 cores, so 12 epochs take 12-25 min (data
#: loading comes on top). Why 5 %: at a standstill the camera images of "wait" and "go" are
#: nearly the same at 96 px (a lamp is a few pixels), and the L1 loss fits the median label, so
#: the start-off frames must outnumber the kept waits for a policy to start at all. With every
#: wait kept both session-1 policies never started off; with a quarter kept they stopped at the
#: first junction for good (town01 ClearNoon, routes 0 and 1: agent blocked at RC 6).
#: lr 3e-4 / batch 32 / weight decay 0.01 are untuned starting values for a from-scratch net.
#: Precision (``benchmarks/model_bench.py --train-paths``, the real training step, batch 32, one
#: thread, interleaved, quiet machine, attention in bf16 too): fp32 68.7 samples/s, fp32
#: channels-last 75.7 (1.10x), bf16 autocast 110.6 (1.61x), bf16 + channels-last 127.5 (1.86x);
#: ``torch.compile`` of the bf16 + channels-last step 101 against 132 eager (slower, 45 s to
#: compile); ``torch.backends.mkldnn`` fp32-as-bf16 math 1.2-1.3x. Quality: 2-epoch att-loss runs on
#: the 1 h data, training seeds 0/1/2 (two runs side by side), final objective (val action L1 +
#: 10 x attention KL; the seeds themselves spread 20 %):
#:   fp32                                        2.297 / 1.870 / 1.980   mean 2.049
#:   bf16, attention block in fp32 (adopted then) 2.393 / 1.872 / 1.925   mean 2.064  (+0.7 %)
#:   bf16, attention matmuls bf16, softmax fp32  2.508 / 1.814 / 2.094   mean 2.138  (+4.3 %)
#:   the same, the supervised layer's in fp32    2.566 / 1.847 / 2.048   mean 2.154  (+5.1 %)
#: (seed 0 with the whole attention in bf16: +12 %). Only the first stays within 2 %, so the cpu
#: preset trains under bf16 autocast with channels-last weights and ``SelfAttention`` in fp32;
#: that costs speed (the attention is ~30 % of the bf16 step): 1.5-1.8x fp32 in runs on a loaded
#: machine against 2.0-2.2x for the bf16-matmul variants. ``--precision fp32`` gives the old path.
#: The fp32 block was then mostly its projections: per step, q/k/v and output projections in fp32
#: ~60 ms of ~250 (torch profiler), the scores/softmax/weighted sum ~50 ms. ``attention_fp32="core"``
#: (adopted) keeps only the latter in fp32 and runs the projections in bf16 like every other linear
#: layer: 163.5 samples/s against fp32's 79.0 (2.07x; the whole block in fp32 131.7, 1.67x; quiet
#: core, the other running an evaluation). Quality: 2-epoch runs of the shipped recipe (att-loss,
#: augmentation, the pretrained encoder; ``--hours 1`` of the 6.5 h data, seeds 0/1/2, one core),
#: objective val action L1 + 10 x attention KL:
#:   fp32                                       0.786 / 1.038 / 0.945   mean 0.923
#:   bf16, attention block in fp32 (before)     0.792 / 1.070 / 0.935   mean 0.933  (+1.0 %)
#:   bf16, attention core in fp32 (adopted)     0.796 / 1.001 / 0.924   mean 0.907  (-1.7 %)
#: (``sumodrive train --data D --preset cpu --method att-loss --seed S --augment --backbone-weights
#: results/unseen-weather/pretrain --hours 1 --epochs 2 [--precision fp32 | --attention-fp32 X]``).
CPU = TrainPreset(
    name="cpu",
    model=CILppConfig(
        backbone_depth=18,
        backbone_width=16,
        backbone_cut="layer3",
        image_size=(96, 96),
        n_cameras=3,
        n_commands=4,
        d_model=128,
        n_layers=4,
        n_heads=4,
        ffn_dim=512,
        mlp_dims=(256, 256),
    ),
    epochs=12,
    lr=3e-4,
    lr_milestones=(5, 8, 10),
    batch_size=32,
    weight_decay=0.01,
    frame_stride=3,
    standstill_keep=0.05,
    precision="bf16",
    channels_last=True,
    attention_fp32="core",
)

PRESETS: dict[str, TrainPreset] = {p.name: p for p in (PAPER, CPU)}


def get_preset(name: str, n_commands: int | None = None) -> TrainPreset:
    """A preset by name, optionally with another command-set size (4 or 6)."""
    if name not in PRESETS:
        raise ValueError(f"unknown preset {name!r}; choose one of {sorted(PRESETS)}")
    preset = PRESETS[name]
    if n_commands is None or n_commands == preset.model.n_commands:
        return preset

    return replace(preset, model=replace(preset.model, n_commands=n_commands))


def preset_record(preset: TrainPreset) -> dict:
    """Every field of ``preset`` as a JSON object (its architecture as ``CILppConfig.to_dict``): what
    a study records of a recipe's preset, so that any change of it shows."""
    from dataclasses import fields

    record = {}
    for f in fields(preset):
        value = getattr(preset, f.name)
        record[f.name] = value.to_dict() if f.name == "model" else list(value) if isinstance(value, tuple) else value
    return record
