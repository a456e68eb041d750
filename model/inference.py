"""Inference-only twin of a trained :class:`~model.cilpp.CILpp` for the closed loop (batch 1).

``InferenceNet(model)`` holds the same weights as ``model`` (in eval mode) and computes the same
actions in fewer, cheaper kernel calls; it returns no attention maps. What it changes:

* every BatchNorm is folded into the convolution before it (eval mode: ``y = conv(x)·s + t`` is
  a convolution with scaled weights and a bias), so the backbone is convolutions, ReLUs and
  residual adds only, called functionally (no module dispatch);
* the backbone runs in ``channels_last`` (NHWC) memory, oneDNN's native layout on the CPU: in
  NCHW every convolution reorders its input and output. The feature map then flattens to
  camera-major tokens without a copy of the permute;
* self-attention does :class:`~model.cilpp.SelfAttention`'s arithmetic but skips the
  head-averaged weights that only the attention loss and figures need (the fused
  ``scaled_dot_product_attention`` is slower at this size on the CPU: 139 vs 107 µs per layer);
* ``precision="bf16"`` keeps bfloat16 copies of the weights (AMX on recent Xeons) and returns
  float32 actions; it is an option, not the default (see ``benchmarks/model_bench.py``).

On the CPU, :func:`freeze` traces the net for its one input shape and freezes it with TorchScript
(``torch.jit.trace`` + ``torch.jit.freeze``): the same ATen kernels in the same order (the CPU
has no TorchScript fuser on by default), so the same bits, without the Python between them:
on the shipped policy 9.7 -> 8.4 ms per step (eager CIL++: 13.0), for ~0.25 s once per agent.
TorchScript is deprecated in favour of ``torch.compile``, which on this CPU took 74 s to compile
the net (every episode builds a fresh agent) for no better per-step time, so :func:`freeze` is
used where it works and checks itself: a trace that does not give the eager net's actions bit for bit, or any
failure (a torch without TorchScript), leaves the eager :class:`InferenceNet` in place.

Folding BN and the channels-last kernels change the rounding, not the function: on the shipped policy
and real 96 px frames the float32 actions agree with :class:`CILpp`'s within 1e-6 (tolerance used
by the tests and the benchmark: 1e-3). For a fixed device, precision and thread count the result
is the same bit for bit on every call and every load (no randomness, no autotuning).
"""

from __future__ import annotations

import copy
import logging
import warnings
from collections.abc import Callable

import torch
import torch.nn.functional as F
from torch import nn

from sumodrive.model.cilpp import CILpp

log = logging.getLogger(__name__)

PRECISIONS = ("fp32", "bf16")
_DTYPES = {"fp32": torch.float32, "bf16": torch.bfloat16}


def _fold_bn(conv: nn.Conv2d, bn: nn.BatchNorm2d) -> tuple[torch.Tensor, torch.Tensor]:
    """(weight, bias) of ``bn(conv(x))`` in eval mode as one convolution (float32 arithmetic)."""
    w = conv.weight.detach().float()
    scale = bn.weight.detach().float() / torch.sqrt(bn.running_var.detach().float() + bn.eps)
    bias = bn.bias.detach().float() - bn.running_mean.detach().float() * scale
    if conv.bias is not None:
        bias = bias + conv.bias.detach().float() * scale
    return w * scale.reshape(-1, 1, 1, 1), bias


class _Conv:
    """A folded convolution: weight, bias, stride, padding."""

    __slots__ = ("weight", "bias", "stride", "padding")

    def __init__(self, conv: nn.Conv2d, bn: nn.BatchNorm2d) -> None:
        self.weight, self.bias = _fold_bn(conv, bn)
        self.stride, self.padding = conv.stride, conv.padding

    def __call__(self, x: torch.Tensor) -> torch.Tensor:
        return F.conv2d(x, self.weight, self.bias, self.stride, self.padding)

    def to(self, device: torch.device, dtype: torch.dtype, channels_last: bool) -> None:
        fmt = torch.channels_last if channels_last else torch.contiguous_format
        self.weight = self.weight.to(device=device, dtype=dtype).contiguous(memory_format=fmt)
        self.bias = self.bias.to(device=device, dtype=dtype)


class InferenceNet(nn.Module):
    """Batch-free CIL++ inference with ``model``'s weights (see the module docstring).

    ``forward(images, speed, command_onehot, masks=None) -> actions (B, 2)`` float32, with the
    inputs of :meth:`CILpp.forward` (float32; cast to the net's precision inside).
    """

    def __init__(self, model: CILpp, precision: str = "fp32", channels_last: bool = True) -> None:
        super().__init__()
        if precision not in PRECISIONS:
            raise ValueError(f"precision must be one of {PRECISIONS}, got {precision!r}")
        model = copy.deepcopy(model).eval()  # the caller's model stays as it is
        self.config = model.config
        self.precision = precision
        self.dtype = _DTYPES[precision]
        self.channels_last = bool(channels_last)
        bb = model.backbone
        self.stem = _Conv(bb.conv1, bb.bn1)
        self.blocks: list[tuple[_Conv, _Conv, _Conv | None]] = []
        for name in bb.stages:
            for blk in getattr(bb, name):
                down = _Conv(blk.downsample[0], blk.downsample[1]) if blk.downsample is not None else None
                self.blocks.append((_Conv(blk.conv1, blk.bn1), _Conv(blk.conv2, blk.bn2), down))
        # the transformer side keeps its modules (their parameters move with ``to``)
        self.token_proj = model.token_proj
        self.speed_embed = model.speed_embed
        self.command_embed = model.command_embed
        self.pos_embed = model.pos_embed
        self.layers = model.layers
        self.final_norm = model.final_norm
        self.action_head = model.action_head
        self.n_heads = model.config.n_heads
        self.device = torch.device("cpu")
        self.requires_grad_(False)
        self.eval()
        self._place(self.device)

    def _convs(self) -> list[_Conv]:
        return [self.stem, *(c for blk in self.blocks for c in blk if c is not None)]

    def _place(self, device: torch.device) -> None:
        for c in self._convs():
            c.to(device, self.dtype, self.channels_last)
        nn.Module.to(self, device=device, dtype=self.dtype)

    def to_device(self, device: str | torch.device) -> InferenceNet:
        """Move the net (folded convolutions included) to ``device``; returns ``self``."""
        self.device = torch.device(device)
        self._place(self.device)
        return self

    def backbone(self, x: torch.Tensor) -> torch.Tensor:
        """(B*K, C_in, H, W) -> feature map (B*K, C, h, w) (channels_last memory if enabled)."""
        if self.channels_last:
            x = x.contiguous(memory_format=torch.channels_last)
        x = F.max_pool2d(F.relu_(self.stem(x)), 3, 2, 1)
        for c1, c2, down in self.blocks:
            identity = x if down is None else down(x)
            x = F.relu_(c2(F.relu_(c1(x))).add_(identity))
        return x

    @torch.inference_mode()
    def forward(
        self,
        images: torch.Tensor,
        speed: torch.Tensor,
        command_onehot: torch.Tensor,
        masks: torch.Tensor | None = None,
    ) -> torch.Tensor:
        cfg = self.config
        dt = self.dtype
        if cfg.mask_mode != "none" and masks is None:
            raise ValueError(f"mask_mode {cfg.mask_mode!r} needs masks (B, K, H, W)")
        b, n_cam, _, height, width = images.shape
        x = images.to(dt)
        if cfg.mask_mode == "soft":
            x = torch.cat([x, ((masks.to(dt) - 0.5) / 0.5).unsqueeze(2)], dim=2)
        elif cfg.mask_mode == "hard":
            x = x * masks.to(dt).unsqueeze(2)
        feats = self.backbone(x.reshape(b * n_cam, x.shape[2], height, width))  # (B*K, C, h, w)
        c, h, w = feats.shape[1:]
        # camera-major tokens (B, K*h*w, C); with channels_last memory the permute is already contiguous
        tokens = feats.reshape(b, n_cam, c, h, w).permute(0, 1, 3, 4, 2).reshape(b, n_cam * h * w, c)
        if self.token_proj is not None:
            tokens = self.token_proj(tokens)
        cond = self.speed_embed(speed.to(dt).unsqueeze(1)) + self.command_embed(command_onehot.to(dt))
        x = tokens + cond.unsqueeze(1) + self.pos_embed
        n, d = x.shape[1], x.shape[2]
        heads = self.n_heads
        scale = (d // heads) ** -0.5
        for layer in self.layers:
            qkv = layer.attn.qkv(layer.norm1(x)).reshape(b, n, 3, heads, d // heads).permute(2, 0, 3, 1, 4)
            q, k, v = qkv[0], qkv[1], qkv[2]  # (B, heads, N, hd)
            att = torch.softmax(q @ k.transpose(-2, -1) * scale, dim=-1) @ v  # SelfAttention's arithmetic
            x = x + layer.attn.out(att.transpose(1, 2).reshape(b, n, d))
            x = x + layer.ffn(layer.norm2(x))
        actions = self.action_head(self.final_norm(x).mean(dim=1))
        return actions.float()


def freeze(net: InferenceNet, example: tuple[torch.Tensor, ...]) -> Callable[..., torch.Tensor] | None:
    """``net`` traced on ``example`` (its ``forward`` arguments: images, speed, command one-hot
    and, for mask modes, masks) and frozen with TorchScript, for inputs of exactly these shapes;
    None where the net is not on the CPU, tracing fails, or the frozen net's actions on
    ``example`` are not the eager net's bit for bit (see the module docstring)."""
    if net.device.type != "cpu":
        return None
    try:
        with warnings.catch_warnings(), torch.no_grad():
            warnings.simplefilter("ignore")  # TracerWarnings, and TorchScript's deprecation notice
            frozen = torch.jit.freeze(torch.jit.trace(net, example, check_trace=False).eval())
            for _ in range(3):  # the profiling executor optimises the graph on the first calls
                got = frozen(*example)
            want = net(*example)
    except Exception as exc:  # noqa: BLE001 - any failure: the eager net runs instead
        log.info("TorchScript freeze unavailable (%s: %s); running the eager InferenceNet", type(exc).__name__, exc)
        return None
    if not torch.equal(got, want):
        log.info("the frozen net's actions differ from the eager InferenceNet's; running the eager one")
        return None
    return frozen
