"""The policy agent: drives with a trained CIL++ checkpoint (``--agent PATH``).

Per step: the three RGB cameras (rendered at the checkpoint's recorded resolution) are resized
to the network's size exactly as the training cache did (``cv2.INTER_AREA`` when they differ),
scaled to [0, 1] and ImageNet-normalised (the dataset's own ``normalise_images_np``); the speed
becomes (s + 1) / 12 and the command a one-hot. The network's (steer, acceleration) maps to
controls as in CIL++: acceleration >= 0 is throttle, otherwise brake = -acceleration; everything is clipped.

Soft/Hard-Mask checkpoints carry their U²-Net mask predictor (``extra_state["mask_predictor"]``);
its sigmoid output is the mask. A checkpoint trained with noisy masks f(M) also applies f at
drive time to the predicted mask (thresholded at 0.5), which needs the depth camera. f's
granular holes and lane-marking exemption depend on the semantic class, which the agent does not
see: it passes an all-"unlabeled" segmentation, so the predicted mask gets f's depth-aware blobs,
dropouts and false positives but no class-specific holes.

Inference is batch-free (one sample) on ``device`` (default the CPU, one thread). By default
(``engine="fast"``) the network runs as :class:`model.inference.InferenceNet`: the same weights
with BatchNorm folded into the convolutions, a channels-last backbone and no attention maps, in
float32, on the CPU frozen with TorchScript at the first step (``jit=False``: not frozen; the
same actions); its actions agree with the plain :class:`CILpp` forward (``engine="eager"``, the
path before it) within 1e-6 on the shipped policy (``benchmarks/model_bench.py`` prints both,
with their ms per step). ``precision="bf16"`` (fast engine only) runs bfloat16 weights on the CPU's AMX
units: faster, but its actions differ from float32 by up to ~1e-2, so it is never the default.
The images are normalised through a 256-entry table per channel (``cv2.LUT``) that holds
exactly the values of the training dataset's ``normalise_images_np``. For a given device,
engine, precision and thread count the same checkpoint and observation give the same action
bit for bit, on every call and every load.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np
import torch

from sumodrive.harness.core.dataformat import CAMERAS
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Control, EpisodeInfo, Observation, Sensors, default_rig
from sumodrive.model.checkpoint import CheckpointError, load_checkpoint, read_checkpoint
from sumodrive.model.cilpp import CILpp, command_onehot, normalise_speed
from sumodrive.model.dataset import normalise_images_np
from sumodrive.model.device import exact_cuda_math, resolve_device
from sumodrive.model.inference import PRECISIONS, InferenceNet, freeze

#: Commands a 4-command network does not know (lane changes) are given as "follow lane".
CMD_FOLLOW = 4
#: How the network runs: "fast" (:class:`InferenceNet`, the default) or "eager" (the plain
#: :class:`CILpp` forward under ``torch.no_grad``, float32 only: the reference).
ENGINES = ("fast", "eager")


def normalisation_lut() -> np.ndarray:
    """(1, 256, 3) float32: entry [0, v, c] is ``normalise_images_np`` of byte value v in channel c
    (computed by that very function, so a lookup gives its values bit for bit)."""
    ramp = np.repeat(np.arange(256, dtype=np.uint8)[None, :, None, None], 3, axis=3)  # (1, 256, 1, 3)
    table = normalise_images_np(ramp)[0, :, :, 0]  # (3, 256)
    return np.ascontiguousarray(table.T)[None]  # (1, 256, 3): cv2.LUT's 3-channel table


def controls_from_actions(steer: float, acceleration: float) -> Control:
    """CIL++'s mapping: acc >= 0 -> throttle = acc, brake 0; else throttle 0, brake = -acc; clipped."""
    if acceleration >= 0.0:
        return Control(float(steer), float(acceleration), 0.0).clipped()
    return Control(float(steer), 0.0, float(-acceleration)).clipped()


class PolicyAgent:
    """An agent driving with ``model`` (eval mode) and its checkpoint's preprocessing ``meta``."""

    def __init__(
        self,
        model: CILpp,
        meta: dict,
        mask_predictor=None,
        name: str = "policy",
        device: str = "cpu",
        engine: str = "fast",
        precision: str = "fp32",
        jit: bool = True,
    ) -> None:
        if engine not in ENGINES:
            raise SumodriveError(f"engine must be one of {', '.join(ENGINES)}; got {engine!r}")
        if precision not in PRECISIONS:
            raise SumodriveError(f"precision must be one of {', '.join(PRECISIONS)}; got {precision!r}")
        if engine == "eager" and precision != "fp32":
            raise SumodriveError("the eager engine runs in fp32 only; use engine='fast' for bf16")
        self.device = resolve_device(device)
        exact_cuda_math(self.device)
        self.engine, self.precision = engine, precision
        self.model = model.eval().to(self.device)
        self.net = InferenceNet(self.model, precision).to_device(self.device) if engine == "fast" else None
        self.meta = meta
        self.config = model.config
        self._frozen = None  # the TorchScript-frozen net (fast engine, CPU), built on the first step
        self.mask_predictor = mask_predictor.eval().to(self.device) if mask_predictor is not None else None
        self.name = name
        self._try_jit = bool(jit) and self.net is not None and self.device.type == "cpu"
        self._lut = normalisation_lut()
        self._onehots = {c: command_onehot(torch.tensor([c]), self.config.n_commands).to(self.device)
                         for c in range(1, self.config.n_commands + 1)}  # fmt: skip
        pre = meta["preprocessing"]
        self.render_size = tuple(int(v) for v in pre["render_size_px"])
        self.image_size = tuple(int(v) for v in pre["image_size"])
        self.noisy_masks = bool(meta.get("noisy_masks", False)) and self.config.mask_mode != "none"
        if self.config.mask_mode != "none" and self.mask_predictor is None:
            raise SumodriveError(
                f"{name}: a {self.config.mask_mode}-mask checkpoint needs a mask predictor inside it; retrain with "
                "`sumodrive train --mask-predictor DIR/best.pt`"
            )
        self._info: EpisodeInfo | None = None
        self._step = 0

    def sensors(self) -> Sensors:
        modalities = {"rgb", "depth"} if self.noisy_masks else {"rgb"}
        h, w = self.render_size
        return Sensors(cameras=default_rig(width_px=w, height_px=h), modalities=frozenset(modalities))

    def reset(self, info: EpisodeInfo) -> None:
        torch.set_num_threads(1)
        self._info = info
        self._step = 0

    def preprocess(self, obs: Observation) -> tuple[torch.Tensor, np.ndarray]:
        """Camera images -> (network images (1, K, 3, H, W) float32 on the CPU, resized uint8 RGB
        (K, H, W, 3)); the images are the training dataset's ``normalise_images_np`` of the stack,
        bit for bit (looked up in :func:`normalisation_lut`)."""
        h, w = self.image_size
        stack = np.empty((len(CAMERAS), h, w, 3), np.uint8)
        images = np.empty((len(CAMERAS), 3, h, w), np.float32)
        for k, cam in enumerate(CAMERAS):
            try:
                x = np.asarray(obs.frames[cam]["rgb"])
            except KeyError:
                raise SumodriveError(f"the observation lacks the {cam} camera's rgb image") from None
            if x.shape[:2] != (h, w):
                x = cv2.resize(x, (w, h), interpolation=cv2.INTER_AREA)
            if x.shape != (h, w, 3) or x.dtype != np.uint8:
                raise SumodriveError(f"the {cam} camera's rgb image must be uint8 (H, W, 3); got {x.dtype} {x.shape}")
            stack[k] = x
            images[k] = cv2.LUT(stack[k], self._lut).transpose(2, 0, 1)
        return torch.from_numpy(images)[None], stack

    def masks(self, images: torch.Tensor, obs: Observation) -> torch.Tensor:
        """Predicted masks (1, K, H, W) in [0, 1] for the cameras (f applied if trained with it)."""
        pred = self.mask_predictor.predict(images[0])  # (K, H, W), on the device
        if not self.noisy_masks:
            return pred[None]
        pred = pred.cpu()
        from sumodrive.model.masks import frame_seed, noisy_mask

        h, w = self.image_size
        out = []
        info = self._info
        for k, cam in enumerate(CAMERAS):
            depth = np.asarray(obs.frames[cam]["depth"], dtype=np.float32)
            if depth.shape != (h, w):
                depth = cv2.resize(depth, (w, h), interpolation=cv2.INTER_NEAREST)
            binary = pred[k].numpy() >= 0.5
            seed = frame_seed(info.seed if info else 0, info.route_id if info else 0, self._step, k)
            out.append(noisy_mask(binary, np.zeros((h, w), np.uint8), depth, seed))
        return torch.from_numpy(np.stack(out))[None].to(self.device)

    def actions(self, obs: Observation) -> tuple[float, float]:
        """The network's (steer, acceleration) for one observation."""
        images, _ = self.preprocess(obs)
        images = images.to(self.device)
        command = int(obs.command)
        if command > self.config.n_commands:
            command = CMD_FOLLOW
        onehot = self._onehots.get(command)
        if onehot is None:  # outside 1..n_commands: command_onehot's error
            onehot = command_onehot(torch.tensor([command]), self.config.n_commands)
        speed = normalise_speed(torch.tensor([float(obs.speed_mps)])).to(self.device)
        with torch.inference_mode():
            masks = self.masks(images, obs) if self.config.mask_mode != "none" else None
            if self.net is not None:
                actions = self._fast(images, speed, onehot, masks)
            else:
                actions, _ = self.model(images, speed, onehot, masks)
            steer, acc = actions[0].tolist()  # one device-to-host copy
        return float(steer), float(acc)

    def _fast(self, images, speed, onehot, masks) -> torch.Tensor:
        """The fast engine: the frozen net when it could be built (for the first step's shapes, which
        are every step's), else the eager :class:`InferenceNet`; the same actions either way."""
        args = (images, speed, onehot) if masks is None else (images, speed, onehot, masks)
        if self._try_jit:
            self._try_jit = False
            self._frozen = freeze(self.net, args)
        if self._frozen is not None:
            return self._frozen(*args)
        return self.net(*args)

    def act(self, obs: Observation) -> Control:
        steer, acc = self.actions(obs)
        self._step += 1
        return controls_from_actions(steer, acc)


def load_policy_agent(
    path: str | os.PathLike, device: str = "cpu", engine: str = "fast", precision: str = "fp32", jit: bool = True
) -> PolicyAgent:
    """A :class:`PolicyAgent` from a ``sumodrive train`` checkpoint, its network on ``device``
    (``cpu``, ``cuda``, ``cuda:N`` or ``auto``; ``engine``, ``precision`` and ``jit``: see the
    module docstring); any problem with the file or the device is a one-line :class:`SumodriveError`
    (wrong format, other renderer appearance version, weights that do not fit the stored
    architecture, a CUDA device this machine lacks)."""
    from sumodrive.model.u2net import build_mask_predictor
    from sumodrive.render.version import APPEARANCE_VERSION

    path = Path(path)
    dev = resolve_device(device)  # before reading the file: an unusable device is the first error
    try:
        model, meta = load_checkpoint(path, expected_appearance_version=APPEARANCE_VERSION, device=dev)
        extra = read_checkpoint(path, device=dev).extra_state if model.config.mask_mode != "none" else {}
    except CheckpointError as exc:
        raise SumodriveError(str(exc).replace("\n", " ")) from None
    if "preprocessing" not in meta or "render_size_px" not in meta["preprocessing"]:
        raise SumodriveError(f"{path}: the checkpoint does not record its preprocessing (render_size_px); retrain it")
    predictor = None
    if model.config.mask_mode != "none" and "mask_predictor" in extra:
        cfg = (meta.get("mask_predictor") or {}).get("config")
        if cfg is None:
            raise SumodriveError(f"{path}: the mask predictor's config is missing from the checkpoint's meta")
        predictor = build_mask_predictor(cfg, extra["mask_predictor"], str(path))
    return PolicyAgent(model, meta, predictor, name=str(meta.get("method", "policy")), device=dev, engine=engine,
                       precision=precision, jit=jit)  # fmt: skip
