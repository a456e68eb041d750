"""A small U²-Net: RGB (3, H, W) -> saliency mask M (1, H, W), for the Soft/Hard-Mask baselines.

U²-Net (Qin et al., 2020) nests U-Nets: each stage is a *residual U-block* (RSU), itself a small
encoder-decoder whose output is added to its input convolution. The outer U stacks
``len(heights)`` RSU encoder stages (max-pooling between them), a dilated bridge (RSU-F: no
pooling, growing dilation), and mirrored decoder stages that take the upsampled deeper output
concatenated with the skip. Every decoder stage (and the bridge) has a 3x3 side head to one
logit channel, upsampled to the input size; a 1x1 convolution fuses the side logits. The
prediction is ``sigmoid(fused logit)``.

Data flow for ``heights = (5, 4, 3)``, width ``w``::

    x (B, 3, H, W) ─RSU5(3→2w)─► e1 ─pool─ RSU4(2w→4w) ─► e2 ─pool─ RSU3(4w→8w) ─► e3 ─pool─
      RSU-F(8w→8w) ─► b ─up·cat(e3)─ RSU3 ─► d3 ─up·cat(e2)─ RSU4 ─► d2 ─up·cat(e1)─ RSU5 ─► d1
    side heads on (d1, d2, d3, b) → upsample to (H, W) → cat → 1x1 conv → fused logit (B, 1, H, W)

The checkpoint format of ``sumodrive train-masks`` lives here too (:func:`save_mask_predictor`,
:func:`load_mask_predictor`): one torch file of plain tensors and a JSON string, read with
``weights_only=True``.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import torch
import torch.nn.functional as F
from torch import nn

from sumodrive.harness.core.atomic import atomic_file
from sumodrive.harness.core.errors import SumodriveError

FORMAT_NAME = "sumodrive-u2net"
FORMAT_VERSION = 1


@dataclass(frozen=True)
class U2NetConfig:
    """Architecture of the mask predictor.

    width: base channel count w; encoder stage i outputs w * 2**(i+1) channels (capped at 8w),
      RSU middle layers use half the stage's output channels.
    heights: RSU height (levels of its inner U) of each outer encoder stage, outermost first;
      each must be >= 2. The number of outer stages is ``len(heights)``.
    bridge_dilations: dilations of the RSU-F bridge's inner encoder (no pooling).
    """

    width: int = 8
    heights: tuple[int, ...] = (5, 4, 3)
    bridge_dilations: tuple[int, ...] = (1, 2, 4)

    def __post_init__(self) -> None:
        object.__setattr__(self, "heights", tuple(int(h) for h in self.heights))
        object.__setattr__(self, "bridge_dilations", tuple(int(d) for d in self.bridge_dilations))
        if self.width < 1:
            raise ValueError(f"width must be positive, got {self.width}")
        if not self.heights or min(self.heights) < 2:
            raise ValueError(f"heights must be a non-empty tuple of values >= 2, got {self.heights}")
        if not self.bridge_dilations or min(self.bridge_dilations) < 1:
            raise ValueError(f"bridge_dilations must be positive, got {self.bridge_dilations}")

    def stage_channels(self, i: int) -> int:
        return self.width * min(2 ** (i + 1), 8)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["heights"], d["bridge_dilations"] = list(self.heights), list(self.bridge_dilations)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> U2NetConfig:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ValueError(f"unknown U2NetConfig keys {unknown}")
        return cls(**d)


class ConvBNReLU(nn.Module):
    """3x3 convolution (with dilation), batch norm, ReLU; keeps the spatial size."""

    def __init__(self, in_ch: int, out_ch: int, dilation: int = 1) -> None:
        super().__init__()
        self.conv = nn.Conv2d(in_ch, out_ch, 3, padding=dilation, dilation=dilation, bias=False)
        self.bn = nn.BatchNorm2d(out_ch)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.relu(self.bn(self.conv(x)))


def _up_to(x: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
    """Bilinear resize of x (B, C, h, w) to like's spatial size."""
    return F.interpolate(x, size=like.shape[-2:], mode="bilinear", align_corners=False)


class RSU(nn.Module):
    """Residual U-block of height L: out = U(conv_in(x)) + conv_in(x).

    The inner U has L - 1 encoder convolutions (max-pool 2 before all but the first), a dilated
    bottom convolution, and L - 1 decoder convolutions on (upsampled deeper, skip) concatenations.
    """

    def __init__(self, height: int, in_ch: int, mid_ch: int, out_ch: int) -> None:
        super().__init__()
        self.conv_in = ConvBNReLU(in_ch, out_ch)
        self.encoder = nn.ModuleList(ConvBNReLU(out_ch if i == 0 else mid_ch, mid_ch) for i in range(height - 1))
        self.bottom = ConvBNReLU(mid_ch, mid_ch, dilation=2)
        self.decoder = nn.ModuleList(
            ConvBNReLU(2 * mid_ch, out_ch if i == height - 2 else mid_ch) for i in range(height - 1)
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """x (B, in, H, W) -> (B, out, H, W)."""
        residual = self.conv_in(x)  # (B, out, H, W)
        skips = []
        h = residual
        for i, enc in enumerate(self.encoder):
            h = enc(h if i == 0 else F.max_pool2d(h, 2, ceil_mode=True))
            skips.append(h)
        h = self.bottom(h)
        for dec, skip in zip(self.decoder, reversed(skips), strict=True):
            h = dec(torch.cat([_up_to(h, skip), skip], dim=1))
        return h + residual


class RSUF(nn.Module):
    """Residual U-block without pooling (RSU-F): dilated encoder convolutions, same resolution."""

    def __init__(self, dilations: tuple[int, ...], in_ch: int, mid_ch: int, out_ch: int) -> None:
        super().__init__()
        self.conv_in = ConvBNReLU(in_ch, out_ch)
        self.encoder = nn.ModuleList(
            ConvBNReLU(out_ch if i == 0 else mid_ch, mid_ch, d) for i, d in enumerate(dilations)
        )
        self.bottom = ConvBNReLU(mid_ch, mid_ch, dilation=2 * dilations[-1])
        n = len(dilations)
        self.decoder = nn.ModuleList(
            ConvBNReLU(2 * mid_ch, out_ch if i == n - 1 else mid_ch, dilations[n - 1 - i]) for i in range(n)
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """x (B, in, H, W) -> (B, out, H, W)."""
        residual = self.conv_in(x)
        skips = []
        h = residual
        for enc in self.encoder:
            h = enc(h)
            skips.append(h)
        h = self.bottom(h)
        for dec, skip in zip(self.decoder, reversed(skips), strict=True):
            h = dec(torch.cat([h, skip], dim=1))
        return h + residual


class U2Net(nn.Module):
    """The mask predictor (see the module docstring); inputs are ImageNet-normalised RGB."""

    def __init__(self, config: U2NetConfig) -> None:
        super().__init__()
        self.config = config
        n = len(config.heights)
        chans = [config.stage_channels(i) for i in range(n)]
        self.encoder = nn.ModuleList(
            RSU(h, 3 if i == 0 else chans[i - 1], max(chans[i] // 2, 1), chans[i]) for i, h in enumerate(config.heights)
        )
        self.bridge = RSUF(config.bridge_dilations, chans[-1], max(chans[-1] // 2, 1), chans[-1])
        # decoder stage i takes cat(upsampled deeper, e_i) and outputs the channels of stage i - 1
        # (the outermost outputs chans[0]); deeper = bridge for the innermost.
        self.decoder = nn.ModuleList(
            RSU(h, 2 * chans[i], max(chans[i] // 2, 1), chans[max(i - 1, 0)]) for i, h in enumerate(config.heights)
        )
        side_in = [chans[max(i - 1, 0)] for i in range(n)] + [chans[-1]]
        self.sides = nn.ModuleList(nn.Conv2d(c, 1, 3, padding=1) for c in side_in)
        self.fuse = nn.Conv2d(n + 1, 1, 1)
        self._init_weights()

    def _init_weights(self) -> None:
        for m in self.modules():
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
                if m.bias is not None:
                    nn.init.zeros_(m.bias)
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.ones_(m.weight)
                nn.init.zeros_(m.bias)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, list[torch.Tensor]]:
        """x (B, 3, H, W) -> (fused logit (B, 1, H, W), side logits: list of (B, 1, H, W))."""
        if x.ndim != 4 or x.shape[1] != 3:
            raise ValueError(f"expected RGB images (B, 3, H, W), got {tuple(x.shape)}")
        skips = []
        h = x
        for i, stage in enumerate(self.encoder):
            h = stage(h if i == 0 else F.max_pool2d(h, 2, ceil_mode=True))
            skips.append(h)
        h = self.bridge(F.max_pool2d(h, 2, ceil_mode=True))  # (B, 8w, H/2^n, W/2^n)
        deep = [h]
        for i in reversed(range(len(self.encoder))):
            h = self.decoder[i](torch.cat([_up_to(h, skips[i]), skips[i]], dim=1))
            deep.append(h)
        # deep = [bridge, d_n, ..., d_1]; sides are indexed (d_1, ..., d_n, bridge)
        ordered = list(reversed(deep[1:])) + [deep[0]]
        sides = [F.interpolate(s(f), size=x.shape[-2:], mode="bilinear", align_corners=False)
                 for s, f in zip(self.sides, ordered, strict=True)]  # fmt: skip
        fused = self.fuse(torch.cat(sides, dim=1))  # (B, 1, H, W)
        return fused, sides

    @torch.no_grad()
    def predict(self, x: torch.Tensor) -> torch.Tensor:
        """Saliency in [0, 1]: x (B, 3, H, W) -> (B, H, W) = sigmoid(fused logit)."""
        fused, _ = self(x)
        return torch.sigmoid(fused)[:, 0]


def mask_loss(fused: torch.Tensor, sides: list[torch.Tensor], target: torch.Tensor) -> torch.Tensor:
    """BCE on the fused and every side logit plus soft dice on the fused prediction.

    fused, sides: (B, 1, H, W) logits; target: (B, 1, H, W) in [0, 1]. Returns a scalar.
    """
    bce = sum(F.binary_cross_entropy_with_logits(s, target) for s in [fused, *sides]) / (len(sides) + 1)
    p = torch.sigmoid(fused)
    inter = (p * target).sum(dim=(1, 2, 3))
    denom = p.sum(dim=(1, 2, 3)) + target.sum(dim=(1, 2, 3))
    dice = 1.0 - (2.0 * inter + 1.0) / (denom + 1.0)
    return bce + dice.mean()


# ------------------------------------------------------------------ checkpoint


def save_mask_predictor(path: str | os.PathLike, model: U2Net, meta: dict) -> Path:
    """Write the predictor's weights, config and JSON ``meta`` to ``path`` atomically."""
    path = Path(path)
    payload = {
        "format": FORMAT_NAME,
        "format_version": FORMAT_VERSION,
        "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
        "meta_json": json.dumps({"config": model.config.to_dict(), **meta}, sort_keys=True),
    }
    with atomic_file(path) as f:
        torch.save(payload, f)
    return path


def build_mask_predictor(config_dict: dict, state_dict: dict, source: str) -> U2Net:
    """A predictor in eval mode from its config dict and weights; errors name ``source``."""
    try:
        model = U2Net(U2NetConfig.from_dict(config_dict))
        model.load_state_dict(state_dict, strict=True)
    except (TypeError, ValueError, RuntimeError, KeyError) as exc:
        raise SumodriveError(f"{source}: the mask predictor's weights do not match its config: {exc}") from None
    return model.eval()


def load_mask_predictor(path: str | os.PathLike) -> tuple[U2Net, dict]:
    """(predictor in eval mode, meta) from a ``train-masks`` checkpoint; never runs code from it."""
    path = Path(path)
    if not path.is_file():
        raise SumodriveError(f"no mask predictor at {str(path)!r}; pass DIR/best.pt of `sumodrive train-masks`")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - any failure means "not a readable torch file"
        raise SumodriveError(f"{str(path)!r} is not a readable torch file ({type(exc).__name__}); "
                             "pass DIR/best.pt of `sumodrive train-masks`") from None  # fmt: skip
    if not isinstance(payload, dict) or payload.get("format") != FORMAT_NAME:
        raise SumodriveError(f"{str(path)!r} is not a mask predictor written by `sumodrive train-masks`")
    if payload.get("format_version") != FORMAT_VERSION:
        raise SumodriveError(f"{str(path)!r} is mask-predictor format v{payload.get('format_version')}; "
                             f"this code reads v{FORMAT_VERSION}")  # fmt: skip
    try:
        meta = json.loads(payload["meta_json"])
    except (KeyError, TypeError, ValueError) as exc:
        raise SumodriveError(f"{str(path)!r} has unreadable metadata: {exc}") from None
    return build_mask_predictor(meta.get("config", {}), payload.get("state_dict", {}), str(path)), meta
