"""A ResNet (BasicBlock) backbone whose state-dict keys match torchvision's.

Only the BasicBlock variants are built: ResNet-18 (``[2, 2, 2, 2]`` blocks) and ResNet-34
(``[3, 4, 6, 3]``). Unlike torchvision, the network can

* scale its channel counts with a base ``width`` (stages have ``w, 2w, 4w, 8w`` channels; 64 is
  torchvision's ResNet),
* stop after ``layer3`` or ``layer4`` (``cut``) and return that stage's feature map, unpooled,
* take 4 input channels (RGB + a saliency mask, the Soft-Mask baseline).

Building the network and loading weights are separate: :func:`load_torchvision_state_dict` reads a
torchvision ResNet-18/34 file into a network built here.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

import torch
from torch import nn

#: Blocks per stage for each supported depth.
BLOCKS_PER_STAGE: dict[int, tuple[int, int, int, int]] = {18: (2, 2, 2, 2), 34: (3, 4, 6, 3)}
#: Stages a network may stop after.
CUTS = ("layer3", "layer4")
#: Stage names in order.
STAGES = ("layer1", "layer2", "layer3", "layer4")


class ResNetWeightsError(ValueError):
    """A state dict does not fit the network it is being loaded into."""


def conv3x3(in_ch: int, out_ch: int, stride: int = 1) -> nn.Conv2d:
    """3x3 convolution, padding 1, no bias."""
    return nn.Conv2d(in_ch, out_ch, kernel_size=3, stride=stride, padding=1, bias=False)


def conv1x1(in_ch: int, out_ch: int, stride: int = 1) -> nn.Conv2d:
    """1x1 convolution, no bias."""
    return nn.Conv2d(in_ch, out_ch, kernel_size=1, stride=stride, bias=False)


class BasicBlock(nn.Module):
    """Two 3x3 convolutions with a residual connection (torchvision's ``BasicBlock`` layout)."""

    def __init__(self, in_ch: int, out_ch: int, stride: int = 1) -> None:
        super().__init__()
        self.conv1 = conv3x3(in_ch, out_ch, stride)
        self.bn1 = nn.BatchNorm2d(out_ch)
        self.relu = nn.ReLU(inplace=True)
        self.conv2 = conv3x3(out_ch, out_ch)
        self.bn2 = nn.BatchNorm2d(out_ch)
        self.downsample: nn.Sequential | None = None
        if stride != 1 or in_ch != out_ch:
            self.downsample = nn.Sequential(conv1x1(in_ch, out_ch, stride), nn.BatchNorm2d(out_ch))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, in_ch, H, W) -> (B, out_ch, H / stride, W / stride)."""
        identity = x if self.downsample is None else self.downsample(x)
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        return self.relu(out + identity)


def stage_channels(width: int) -> tuple[int, int, int, int]:
    """Output channels of ``layer1..layer4`` for a base width: ``(w, 2w, 4w, 8w)``."""
    return (width, 2 * width, 4 * width, 8 * width)


def output_channels(width: int, cut: str) -> int:
    """Channels of the feature map returned by a network with this width and cut."""
    _check_cut(cut)
    return stage_channels(width)[STAGES.index(cut)]


def _halve(size: int) -> int:
    """Output size of a stride-2 layer with 'same'-style padding (7x7/p3, 3x3/p1): ceil(size / 2)."""
    return (size - 1) // 2 + 1


def feature_size(size_px: int, cut: str) -> int:
    """Spatial size of the returned feature map for an input side of ``size_px`` pixels.

    conv1 (stride 2), max-pool (stride 2), and one stride-2 stage per stage after ``layer1``:
    ``layer3`` halves the input 4 times, ``layer4`` 5 times (each halving rounds up).
    """
    _check_cut(cut)
    n_halvings = 2 + STAGES.index(cut)
    for _ in range(n_halvings):
        size_px = _halve(size_px)
    return size_px


def _check_cut(cut: str) -> None:
    if cut not in CUTS:
        raise ValueError(f"cut must be one of {CUTS}, got {cut!r}")


class ResNet(nn.Module):
    """ResNet backbone with BasicBlocks.

    ``forward`` maps images (B, in_channels, H, W) to the feature map after the ``cut`` stage,
    (B, C, h, w) with ``C = output_channels(width, cut)`` and ``h = feature_size(H, cut)``.
    ``fc`` (and :meth:`logits`) exists only when ``num_classes`` is given, which needs
    ``cut="layer4"``; it is there so that full torchvision checkpoints can be mirrored exactly.
    """

    def __init__(
        self,
        blocks_per_stage: tuple[int, ...],
        width: int = 64,
        cut: str = "layer4",
        in_channels: int = 3,
        num_classes: int | None = None,
    ) -> None:
        super().__init__()
        _check_cut(cut)
        if len(blocks_per_stage) != 4 or any(int(n) < 1 for n in blocks_per_stage):
            raise ValueError(f"blocks_per_stage must be 4 positive counts, got {blocks_per_stage}")
        if width < 1:
            raise ValueError(f"width must be a positive channel count, got {width}")
        if in_channels not in (3, 4):
            raise ValueError(f"in_channels must be 3 (RGB) or 4 (RGB + mask), got {in_channels}")
        if num_classes is not None and cut != "layer4":
            raise ValueError("an fc head needs cut='layer4'; pass num_classes=None for a cut backbone")
        self.blocks_per_stage = tuple(int(n) for n in blocks_per_stage)
        self.width = int(width)
        self.cut = cut
        self.in_channels = int(in_channels)
        self.out_channels = output_channels(width, cut)

        self.conv1 = nn.Conv2d(in_channels, width, kernel_size=7, stride=2, padding=3, bias=False)
        self.bn1 = nn.BatchNorm2d(width)
        self.relu = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(kernel_size=3, stride=2, padding=1)
        n_stages = STAGES.index(cut) + 1
        in_ch = width
        for i, (n_blocks, out_ch) in enumerate(zip(self.blocks_per_stage, stage_channels(width), strict=True)):
            if i >= n_stages:
                break
            stride = 1 if i == 0 else 2
            blocks = [BasicBlock(in_ch, out_ch, stride)]
            blocks += [BasicBlock(out_ch, out_ch) for _ in range(n_blocks - 1)]
            setattr(self, STAGES[i], nn.Sequential(*blocks))
            in_ch = out_ch
        self.stages = STAGES[:n_stages]
        self.fc: nn.Linear | None = None
        if num_classes is not None:
            self.fc = nn.Linear(in_ch, num_classes)
        self._init_weights()

    def _init_weights(self) -> None:
        """torchvision's initialisation: He-normal (fan-out) convolutions, BN weight 1, bias 0."""
        for m in self.modules():
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.ones_(m.weight)
                nn.init.zeros_(m.bias)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, in_channels, H, W) -> (B, out_channels, h, w), the feature map after ``cut``."""
        if x.ndim != 4 or x.shape[1] != self.in_channels:
            raise ValueError(f"expected images (B, {self.in_channels}, H, W), got {tuple(x.shape)}")
        x = self.maxpool(self.relu(self.bn1(self.conv1(x))))
        for name in self.stages:
            x = getattr(self, name)(x)
        return x

    def logits(self, x: torch.Tensor) -> torch.Tensor:
        """(B, in_channels, H, W) -> (B, num_classes): global average pool and ``fc``."""
        if self.fc is None:
            raise ValueError("this ResNet has no fc head; build it with num_classes=... and cut='layer4'")
        return self.fc(torch.flatten(nn.functional.adaptive_avg_pool2d(self.forward(x), 1), 1))


def resnet(
    depth: int, width: int = 64, cut: str = "layer4", in_channels: int = 3, num_classes: int | None = None
) -> ResNet:
    """Build a ResNet-18 or ResNet-34 (see :class:`ResNet` for the arguments)."""
    if depth not in BLOCKS_PER_STAGE:
        raise ValueError(f"depth must be one of {sorted(BLOCKS_PER_STAGE)}, got {depth}")
    return ResNet(BLOCKS_PER_STAGE[depth], width, cut, in_channels, num_classes)


def resnet18(width: int = 64, cut: str = "layer4", in_channels: int = 3, num_classes: int | None = None) -> ResNet:
    """ResNet-18: ``[2, 2, 2, 2]`` BasicBlocks."""
    return resnet(18, width, cut, in_channels, num_classes)


def resnet34(width: int = 64, cut: str = "layer4", in_channels: int = 3, num_classes: int | None = None) -> ResNet:
    """ResNet-34: ``[3, 4, 6, 3]`` BasicBlocks."""
    return resnet(34, width, cut, in_channels, num_classes)


def expand_input_filters(weight: torch.Tensor, in_channels: int, init: str = "mean") -> torch.Tensor:
    """Add input filters to a 3-channel first convolution.

    weight: (out, 3, kh, kw) -> (out, in_channels, kh, kw); the RGB filters are kept as they are.
    ``init="mean"`` gives each extra filter the mean of the three RGB filters (the extra channel,
    a mask normalised to [-1, 1], then starts out acting like a grey image of similar scale);
    ``init="zero"`` makes the extra filters zero, so the network's output is unchanged at first.
    """
    if weight.ndim != 4 or weight.shape[1] != 3:
        raise ValueError(f"expected a 3-channel conv weight (out, 3, kh, kw), got {tuple(weight.shape)}")
    if in_channels < 3:
        raise ValueError(f"in_channels must be >= 3, got {in_channels}")
    n_extra = in_channels - 3
    if init == "mean":
        extra = weight.mean(dim=1, keepdim=True).expand(-1, n_extra, -1, -1)
    elif init == "zero":
        extra = weight.new_zeros((weight.shape[0], n_extra, weight.shape[2], weight.shape[3]))
    else:
        raise ValueError(f"init must be 'mean' or 'zero', got {init!r}")
    return torch.cat([weight, extra], dim=1)


def _read_state_dict(state_dict_or_path: Mapping[str, torch.Tensor] | str | os.PathLike) -> dict:
    if isinstance(state_dict_or_path, str | os.PathLike):
        path = os.fspath(state_dict_or_path)
        if not os.path.isfile(path):
            raise ResNetWeightsError(f"no weights file at {path!r}; pass the path of a torchvision .pth file")
        try:
            loaded = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:  # noqa: BLE001 - any failure means "not a readable torch file"
            raise ResNetWeightsError(f"{path!r} is not a readable torch weights file: {exc}") from exc
    else:
        loaded = state_dict_or_path
    if isinstance(loaded, Mapping) and loaded.get("format") == "sumodrive-cilpp":
        raise ResNetWeightsError("this is a sumodrive policy checkpoint, not backbone weights; pass backbone.pt of "
                                 "sumodrive pretrain or a torchvision ResNet .pth")  # fmt: skip
    if not isinstance(loaded, Mapping) or not all(isinstance(v, torch.Tensor) for v in loaded.values()):
        raise ResNetWeightsError("expected a flat state dict {name: tensor}, as torchvision's resnet files and "
                                 "sumodrive pretrain's backbone.pt hold")  # fmt: skip
    return dict(loaded)


def describe_state_dict(sd: Mapping[str, torch.Tensor]) -> str:
    """What ResNet a state dict holds, in words: depth, width, last stage and conv1's shape."""
    conv1 = sd.get("conv1.weight")
    if conv1 is None or conv1.ndim != 4:
        return f"no ResNet (no 4-d conv1.weight among its {len(sd)} tensors)"
    blocks = []
    for stage in STAGES:
        idx = {k.split(".")[1] for k in sd if k.startswith(f"{stage}.") and k.split(".")[1].isdigit()}
        if not idx:
            break
        blocks.append(len(idx))
    names = [f"ResNet-{d}" for d, per_stage in BLOCKS_PER_STAGE.items() if per_stage[: len(blocks)] == tuple(blocks)]
    depth_s = "/".join(names) if names else f"a ResNet with blocks {blocks}"
    last = STAGES[len(blocks) - 1] if blocks else "the stem"
    return (f"{depth_s} of width {conv1.shape[0]} up to {last} with {conv1.shape[1]} input channels "
            f"(conv1.weight {tuple(conv1.shape)})")


def load_torchvision_state_dict(
    model: ResNet,
    state_dict_or_path: Mapping[str, torch.Tensor] | str | os.PathLike,
    extra_channel_init: str = "mean",
) -> None:
    """Load torchvision ResNet-18/34 weights into ``model`` (in place).

    ``fc.*`` and the stages past the model's cut are ignored. A 3-channel ``conv1.weight`` loaded
    into a 4-channel model gets its extra filter from :func:`expand_input_filters` with
    ``extra_channel_init``. Every other tensor the model has must be present with the same shape;
    anything else raises :class:`ResNetWeightsError` listing the offending keys.
    """
    source = _read_state_dict(state_dict_or_path)
    skipped_prefixes = ["fc."] + [f"{s}." for s in STAGES if s not in model.stages]
    wanted = {k: v for k, v in source.items() if not any(k.startswith(p) for p in skipped_prefixes)}
    target = model.state_dict()
    if model.fc is not None:
        target = {k: v for k, v in target.items() if not k.startswith("fc.")}
    if "conv1.weight" in wanted and model.in_channels == 4 and wanted["conv1.weight"].shape[1] == 3:
        wanted["conv1.weight"] = expand_input_filters(wanted["conv1.weight"], 4, extra_channel_init)
    missing = sorted(set(target) - set(wanted))
    unexpected = sorted(set(wanted) - set(target))
    mismatched = sorted(
        f"{k}: file {tuple(wanted[k].shape)} vs model {tuple(target[k].shape)}"
        for k in set(target) & set(wanted)
        if wanted[k].shape != target[k].shape
    )
    if missing or unexpected or mismatched:
        depth = {v: k for k, v in BLOCKS_PER_STAGE.items()}.get(model.blocks_per_stage, "?")
        conv1_bad = [m for m in mismatched if m.startswith("conv1.weight")]
        if mismatched:
            first = (conv1_bad or mismatched)[0]
        else:
            first = f"missing {missing[0]}" if missing else f"unexpected {unexpected[0]}"
        raise ResNetWeightsError(
            f"the file holds {describe_state_dict(source)} but the model is ResNet-{depth} of width {model.width} "
            f"cut after {model.cut} with {model.in_channels} input channels (conv1.weight "
            f"{tuple(target['conv1.weight'].shape)}); first difference: {first} ({len(missing)} missing, "
            f"{len(unexpected)} unexpected, {len(mismatched)} of another shape). Use weights of the same depth and "
            "width (sumodrive pretrain --preset P writes the preset's), or train from scratch."
        )
    model.load_state_dict(wanted, strict=model.fc is None)
