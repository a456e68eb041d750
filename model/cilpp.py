"""CIL++: a shared ResNet over K cameras, a Transformer encoder over their tokens, an action MLP.

Data flow (shapes for B samples, K cameras, a ``h x w`` token grid per camera, N = K*h*w):

    images (B, K, 3, H, W) ──[mask: soft = 4th channel / hard = image*mask]──► (B*K, C_in, H, W)
      ──ResNet (shared)──► (B*K, C, h, w) ──camera-major flatten──► tokens (B, N, C)
      ──[Linear C→d if C != d]──► + Linear(speed) + Linear(command) (added to every token)
      ──► + positional embedding (1, N, d) ──► L pre-norm encoder layers ──► LayerNorm
      ──► mean over tokens (B, d) ──► MLP d→512→256→2 ──► actions (B, 2) = (steer, acceleration)

Token index of camera ``k``, grid row ``r``, column ``c``: ``k*h*w + r*w + c`` (camera-major).
Every encoder layer's self-attention, averaged over heads, is returned: a list of L (B, N, N)
tensors whose rows (queries) sum to 1 over the keys (last axis).
"""

from __future__ import annotations

from contextlib import nullcontext
from dataclasses import asdict, dataclass, fields

import torch
from torch import nn

from sumodrive.model.resnet import CUTS, ResNet, feature_size, output_channels, resnet

MASK_MODES = ("none", "soft", "hard")
#: ImageNet channel statistics (RGB) applied after scaling pixels to [0, 1].
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
#: Speed normalisation of CIL++: (speed_mps + SPEED_OFFSET_MPS) / SPEED_SCALE_MPS maps [-1, 11] m/s to [0, 1].
SPEED_OFFSET_MPS = 1.0
SPEED_SCALE_MPS = 12.0


def normalise_images(rgb_u8: torch.Tensor) -> torch.Tensor:
    """Camera images (B, K, H, W, 3) uint8 RGB -> (B, K, 3, H, W) float32, ImageNet-normalised."""
    if rgb_u8.ndim != 5 or rgb_u8.shape[-1] != 3 or rgb_u8.dtype != torch.uint8:
        raise ValueError(f"expected uint8 images (B, K, H, W, 3), got {rgb_u8.dtype} {tuple(rgb_u8.shape)}")
    mean = torch.tensor(IMAGENET_MEAN, device=rgb_u8.device).view(1, 1, 3, 1, 1)
    std = torch.tensor(IMAGENET_STD, device=rgb_u8.device).view(1, 1, 3, 1, 1)
    x = rgb_u8.permute(0, 1, 4, 2, 3).float() / 255.0  # (B, K, 3, H, W)
    return (x - mean) / std


def normalise_speed(speed_mps: torch.Tensor) -> torch.Tensor:
    """Forward speed (B,) m/s -> (B,) network input (speed + 1) / 12."""
    return (speed_mps.float() + SPEED_OFFSET_MPS) / SPEED_SCALE_MPS


def command_onehot(commands: torch.Tensor, n_commands: int) -> torch.Tensor:
    """CIL++ command codes (B,) in 1..n_commands -> (B, n_commands) float one-hot (code 1 = column 0)."""
    commands = commands.long()
    if commands.numel() and (commands.min() < 1 or commands.max() > n_commands):
        raise ValueError(
            f"command codes must be in 1..{n_commands} (CIL++ codes, harness.core.types), got "
            f"{sorted(set(commands.tolist()))}"
        )
    return torch.nn.functional.one_hot(commands - 1, n_commands).float()


SPEED_HEAD_WIDTH = 256  # hidden width of the speed head

#: Fields added after checkpoints were written, with the value those checkpoints mean.
_LATER_FIELDS = {"speed_head": False}


@dataclass(frozen=True)
class CILppConfig:
    """Architecture of a CIL++ network (all fields JSON-friendly through ``to_dict``).

    backbone_depth: 18 or 34 (BasicBlock ResNet).
    backbone_width: base channel count w of the ResNet (stages w, 2w, 4w, 8w; 64 = torchvision).
    backbone_cut: "layer3" or "layer4", the stage whose (unpooled) feature map gives the tokens.
    image_size: (H, W) pixels of each camera image fed to the network.
    n_cameras: K, cameras per sample (shared backbone), ordered left, central, right for K = 3.
    n_commands: 4 (single-lane towns) or 6 (with lane changes); the one-hot width.
    d_model: token width of the encoder. When it equals the backbone's output channels the tokens
      are the features themselves (the paper: 512 = ResNet-34 layer4); otherwise a Linear layer
      projects each C-channel feature to d_model (``CILpp.token_proj``).
    n_layers, n_heads, ffn_dim: the Transformer encoder (pre-norm, ReLU FFN, dropout 0).
    mlp_dims: hidden widths of the action head (d_model → *mlp_dims → 2), ReLU between.
    mask_mode: "none" (plain CIL++ / attention loss), "soft" (mask as a 4th input channel,
      normalised (m - 0.5) / 0.5) or "hard" (normalised image multiplied by the mask).
    speed_head: an auxiliary head that predicts the (normalised) ego speed from the image tokens
      alone, before the speed is embedded (CILRS, Codevilla et al. 2019: against the inertia
      problem, the features must see what makes the car move or stop); used only in training.
    """

    backbone_depth: int = 34
    backbone_width: int = 64
    backbone_cut: str = "layer4"
    image_size: tuple[int, int] = (300, 300)
    n_cameras: int = 3
    n_commands: int = 4
    d_model: int = 512
    n_layers: int = 4
    n_heads: int = 4
    ffn_dim: int = 2048
    mlp_dims: tuple[int, ...] = (512, 256)
    mask_mode: str = "none"
    speed_head: bool = False

    def __post_init__(self) -> None:
        # Normalise list inputs (from JSON) to tuples so the dataclass stays hashable and frozen.
        object.__setattr__(self, "image_size", tuple(int(s) for s in self.image_size))
        object.__setattr__(self, "mlp_dims", tuple(int(s) for s in self.mlp_dims))
        if self.backbone_depth not in (18, 34):
            raise ValueError(f"backbone_depth must be 18 or 34, got {self.backbone_depth}")
        if self.backbone_width < 1:
            raise ValueError(f"backbone_width must be positive, got {self.backbone_width}")
        if self.backbone_cut not in CUTS:
            raise ValueError(f"backbone_cut must be one of {CUTS}, got {self.backbone_cut!r}")
        if len(self.image_size) != 2 or min(self.image_size) < 1:
            raise ValueError(f"image_size must be (H, W) positive pixels, got {self.image_size}")
        if self.n_cameras < 1:
            raise ValueError(f"n_cameras must be >= 1, got {self.n_cameras}")
        if self.n_commands not in (4, 6):
            raise ValueError(f"n_commands must be 4 or 6 (CIL++ command sets), got {self.n_commands}")
        if self.d_model < 1 or self.n_heads < 1 or self.d_model % self.n_heads != 0:
            raise ValueError(f"d_model ({self.d_model}) must be a positive multiple of n_heads ({self.n_heads})")
        if self.n_layers < 1 or self.ffn_dim < 1 or any(d < 1 for d in self.mlp_dims):
            raise ValueError("n_layers, ffn_dim and every mlp_dims entry must be positive")
        if self.mask_mode not in MASK_MODES:
            raise ValueError(f"mask_mode must be one of {MASK_MODES}, got {self.mask_mode!r}")

    @property
    def backbone_channels(self) -> int:
        """Channels C of the backbone's feature map."""
        return output_channels(self.backbone_width, self.backbone_cut)

    @property
    def projects_tokens(self) -> bool:
        """Whether a Linear C→d_model sits between backbone and encoder (C != d_model)."""
        return self.backbone_channels != self.d_model

    @property
    def n_tokens(self) -> int:
        """N = K * h * w."""
        h, w = token_grid(self)
        return self.n_cameras * h * w

    def to_dict(self) -> dict:
        """Plain JSON-serialisable dict (tuples become lists)."""
        d = asdict(self)
        d["image_size"] = list(self.image_size)
        d["mlp_dims"] = list(self.mlp_dims)
        for k, default in _LATER_FIELDS.items():  # written only when set: older files and runs agree
            if d[k] == default:
                del d[k]
        return d

    @classmethod
    def from_dict(cls, d: dict) -> CILppConfig:
        """Inverse of :meth:`to_dict`; unknown keys are an error (they signal another format)."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ValueError(f"unknown CILppConfig keys {unknown}; known keys are {sorted(known)}")
        return cls(**d)


def token_grid(config: CILppConfig) -> tuple[int, int]:
    """(h, w): the per-camera token grid for ``config.image_size`` and ``config.backbone_cut``."""
    height, width = config.image_size
    return feature_size(height, config.backbone_cut), feature_size(width, config.backbone_cut)


def flatten_camera_major(features: torch.Tensor) -> torch.Tensor:
    """Per-camera feature maps (B, K, C, h, w) -> tokens (B, K*h*w, C), index k*h*w + r*w + c."""
    b, k, c, h, w = features.shape
    return features.permute(0, 1, 3, 4, 2).reshape(b, k * h * w, c)  # (B, N, C)


class SelfAttention(nn.Module):
    """Multi-head self-attention that also returns its head-averaged attention weights."""

    #: Under autocast, also the q/k/v and output projections in fp32 (``TrainPreset.attention_fp32``
    #: ``block``, set by ``model.train.prepare_for_training``), else only the attention core. No
    #: effect without autocast (inference, fp32 training): everything is fp32 there.
    fp32_projections: bool = True

    def __init__(self, d_model: int, n_heads: int) -> None:
        super().__init__()
        self.n_heads = n_heads
        self.qkv = nn.Linear(d_model, 3 * d_model)
        self.out = nn.Linear(d_model, d_model)

    def forward(self, x: torch.Tensor, need_weights: bool = True) -> tuple[torch.Tensor, torch.Tensor | None]:
        """x (B, N, d) -> (output (B, N, d), attention (B, N, N) averaged over heads). The scores,
        softmax and weighted sum run in fp32 also under training's bf16 autocast: the attention
        weights are what the Attention Loss compares with the masks (``model.presets`` has the bf16
        variants measured); with ``fp32_projections`` the q/k/v and output projections too.
        ``need_weights=False`` computes the same fp32 attention with PyTorch's fused
        ``scaled_dot_product_attention`` (the weights are never materialised; the output agrees to
        float rounding) and returns None for them."""
        keep_all = self.fp32_projections and torch.is_autocast_enabled(x.device.type)
        with torch.autocast(x.device.type, enabled=False) if keep_all else nullcontext():
            x = x.float() if keep_all else x
            b, n, d = x.shape
            head_dim = d // self.n_heads
            qkv = self.qkv(x).reshape(b, n, 3, self.n_heads, head_dim).permute(2, 0, 3, 1, 4)  # (3, B, H, N, hd)
            with torch.autocast(x.device.type, enabled=False):
                q, k, v = qkv[0].float(), qkv[1].float(), qkv[2].float()
                if not need_weights:
                    out, weights = nn.functional.scaled_dot_product_attention(q, k, v), None  # (B, H, N, hd)
                else:
                    weights = torch.softmax(q @ k.transpose(-2, -1) * head_dim**-0.5, dim=-1)  # (B, H, N, N)
                    out = weights @ v
            out = self.out(out.transpose(1, 2).reshape(b, n, d))  # (B, N, d)
            return out, None if weights is None else weights.mean(dim=1)


class EncoderLayer(nn.Module):
    """Pre-norm Transformer encoder layer: x + MHSA(LN(x)), then x + FFN(LN(x)); dropout 0."""

    def __init__(self, d_model: int, n_heads: int, ffn_dim: int) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(d_model)
        self.attn = SelfAttention(d_model, n_heads)
        self.norm2 = nn.LayerNorm(d_model)
        self.ffn = nn.Sequential(nn.Linear(d_model, ffn_dim), nn.ReLU(), nn.Linear(ffn_dim, d_model))

    def forward(self, x: torch.Tensor, need_weights: bool = True) -> tuple[torch.Tensor, torch.Tensor | None]:
        """x (B, N, d) -> (x (B, N, d), attention (B, N, N), or None without ``need_weights``)."""
        attended, attention = self.attn(self.norm1(x), need_weights)
        x = x + attended
        x = x + self.ffn(self.norm2(x))
        return x, attention


class CILpp(nn.Module):
    """The CIL++ policy network (see the module docstring for the data flow)."""

    def __init__(self, config: CILppConfig) -> None:
        super().__init__()
        self.config = config
        in_channels = 4 if config.mask_mode == "soft" else 3
        self.backbone: ResNet = resnet(config.backbone_depth, config.backbone_width, config.backbone_cut, in_channels)
        d = config.d_model
        self.token_proj: nn.Linear | None = nn.Linear(config.backbone_channels, d) if config.projects_tokens else None
        self.speed_embed = nn.Linear(1, d)
        self.command_embed = nn.Linear(config.n_commands, d)
        self.pos_embed = nn.Parameter(torch.zeros(1, config.n_tokens, d))
        self.layers = nn.ModuleList(EncoderLayer(d, config.n_heads, config.ffn_dim) for _ in range(config.n_layers))
        self.final_norm = nn.LayerNorm(d)
        head: list[nn.Module] = []
        widths = (d, *config.mlp_dims)
        for w_in, w_out in zip(widths[:-1], widths[1:], strict=True):
            head += [nn.Linear(w_in, w_out), nn.ReLU()]
        head.append(nn.Linear(widths[-1], 2))
        self.action_head = nn.Sequential(*head)
        self.speed_head: nn.Sequential | None = None
        if config.speed_head:
            self.speed_head = nn.Sequential(nn.Linear(d, SPEED_HEAD_WIDTH), nn.ReLU(), nn.Linear(SPEED_HEAD_WIDTH, 1))
        self._init_weights()

    def _init_weights(self) -> None:
        """Linear layers outside the backbone: Xavier-uniform weights, bias 0.1 (CIL++).

        The backbone keeps its own (torchvision) initialisation; the positional embedding starts at
        zero; LayerNorms start as identity.
        """
        for name, m in self.named_modules():
            if isinstance(m, nn.Linear) and not name.startswith("backbone."):
                nn.init.xavier_uniform_(m.weight)
                nn.init.constant_(m.bias, 0.1)
        nn.init.zeros_(self.pos_embed)

    def _check_inputs(
        self,
        images: torch.Tensor,
        speed: torch.Tensor,
        command_onehot: torch.Tensor,
        masks: torch.Tensor | None,
    ) -> None:
        cfg = self.config
        expected = (cfg.n_cameras, 3, *cfg.image_size)
        if images.ndim != 5 or tuple(images.shape[1:]) != expected:
            raise ValueError(f"images must be (B, {', '.join(map(str, expected))}), got {tuple(images.shape)}")
        b = images.shape[0]
        if tuple(speed.shape) != (b,):
            raise ValueError(f"speed must be (B,) = ({b},) normalised speeds, got {tuple(speed.shape)}")
        if tuple(command_onehot.shape) != (b, cfg.n_commands):
            raise ValueError(
                f"command_onehot must be (B, n_commands) = ({b}, {cfg.n_commands}), got {tuple(command_onehot.shape)}"
            )
        if cfg.mask_mode == "none":
            if masks is not None:
                raise ValueError("masks were given but mask_mode is 'none'; drop them or use 'soft'/'hard'")
        elif masks is None or tuple(masks.shape) != (b, cfg.n_cameras, *cfg.image_size):
            got = None if masks is None else tuple(masks.shape)
            raise ValueError(
                f"mask_mode {cfg.mask_mode!r} needs masks (B, K, H, W) = "
                f"({b}, {cfg.n_cameras}, {cfg.image_size[0]}, {cfg.image_size[1]}), got {got}"
            )

    def encode_tokens(self, images: torch.Tensor, masks: torch.Tensor | None = None) -> torch.Tensor:
        """Backbone tokens before any embedding: images (B, K, 3, H, W) -> (B, N, C), camera-major.

        Applies the mask mode (soft: 4th channel (m - 0.5) / 0.5; hard: image * mask) first.
        """
        b, k, _, height, width = images.shape
        if self.config.mask_mode != "none" and masks is None:
            raise ValueError(f"mask_mode {self.config.mask_mode!r} needs masks (B, K, H, W)")
        x = images
        if self.config.mask_mode == "soft":
            x = torch.cat([images, ((masks - 0.5) / 0.5).unsqueeze(2)], dim=2)  # (B, K, 4, H, W)
        elif self.config.mask_mode == "hard":
            x = images * masks.unsqueeze(2)  # (B, K, 3, H, W)
        feats = self.backbone(x.reshape(b * k, x.shape[2], height, width))  # (B*K, C, h, w)
        feats = feats.reshape(b, k, *feats.shape[1:])  # (B, K, C, h, w)
        return flatten_camera_major(feats)  # (B, N, C)

    def forward(
        self,
        images: torch.Tensor,
        speed: torch.Tensor,
        command_onehot: torch.Tensor,
        masks: torch.Tensor | None = None,
        return_speed: bool = False,
        attention_layers: tuple[int, ...] | None = None,
    ) -> tuple[torch.Tensor, list[torch.Tensor]] | tuple[torch.Tensor, list[torch.Tensor], torch.Tensor]:
        """Predict actions (and, with ``return_speed``, the speed head's (B,) normalised speeds).

        images: (B, K, 3, H, W) ImageNet-normalised RGB; speed: (B,) normalised ((s + 1) / 12);
        command_onehot: (B, n_commands); masks: (B, K, H, W) in [0, 1], only for soft/hard modes;
        attention_layers: the layers (indices, negative from the end) whose attention weights are
        needed (None: all); the others run the fused attention kernel and give None in the list.
        Returns (actions (B, 2) = steer, acceleration; attentions: list of n_layers (B, N, N)).
        """
        self._check_inputs(images, speed, command_onehot, masks)
        tokens = self.encode_tokens(images, masks)  # (B, N, C)
        if self.token_proj is not None:
            tokens = self.token_proj(tokens)  # (B, N, d)
        speed_pred = None
        if return_speed:
            if self.speed_head is None:
                raise ValueError("return_speed needs a model built with speed_head=True")
            speed_pred = self.speed_head(tokens.mean(dim=1)).squeeze(1)  # from the images alone
        cond = self.speed_embed(speed.to(tokens.dtype).unsqueeze(1)) + self.command_embed(
            command_onehot.to(tokens.dtype)
        )  # (B, d)
        x = tokens + cond.unsqueeze(1) + self.pos_embed  # (B, N, d)
        attentions = []
        n_layers = len(self.layers)
        wanted = None if attention_layers is None else {i % n_layers for i in attention_layers}
        for i, layer in enumerate(self.layers):
            x, attention = layer(x, wanted is None or i in wanted)
            attentions.append(attention)
        x = self.final_norm(x)
        actions = self.action_head(x.mean(dim=1))  # (B, 2)
        if return_speed:
            return actions, attentions, speed_pred
        return actions, attentions
