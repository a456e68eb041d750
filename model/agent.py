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

Inference is batch-free (one sample), under ``torch.no_grad`` on one CPU thread, deterministic.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np
import torch

from harness.core.dataformat import CAMERAS
from harness.core.errors import SumodriveError
from harness.core.types import Control, EpisodeInfo, Observation, Sensors, default_rig
from model.checkpoint import CheckpointError, load_checkpoint, read_checkpoint
from model.cilpp import CILpp, command_onehot, normalise_speed
from model.dataset import normalise_images_np

#: Commands a 4-command network does not know (lane changes) are given as "follow lane".
CMD_FOLLOW = 4


def controls_from_actions(steer: float, acceleration: float) -> Control:
    """CIL++'s mapping: acc >= 0 -> throttle = acc, brake 0; else throttle 0, brake = -acc; clipped."""
    if acceleration >= 0.0:
        return Control(float(steer), float(acceleration), 0.0).clipped()
    return Control(float(steer), 0.0, float(-acceleration)).clipped()


class PolicyAgent:
    """An agent driving with ``model`` (eval mode) and its checkpoint's preprocessing ``meta``."""

    def __init__(self, model: CILpp, meta: dict, mask_predictor=None, name: str = "policy") -> None:
        self.model = model.eval()
        self.meta = meta
        self.config = model.config
        self.mask_predictor = mask_predictor.eval() if mask_predictor is not None else None
        self.name = name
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
        """Camera images -> (network images (1, K, 3, H, W), resized uint8 RGB (K, H, W, 3))."""
        h, w = self.image_size
        rgb = []
        for cam in CAMERAS:
            try:
                x = np.asarray(obs.frames[cam]["rgb"])
            except KeyError:
                raise SumodriveError(f"the observation lacks the {cam} camera's rgb image") from None
            if x.shape[:2] != (h, w):
                x = cv2.resize(x, (w, h), interpolation=cv2.INTER_AREA)
            rgb.append(x)
        stack = np.ascontiguousarray(np.stack(rgb))  # (K, H, W, 3)
        return torch.from_numpy(normalise_images_np(stack))[None], stack  # the training dataset's function

    def masks(self, images: torch.Tensor, obs: Observation) -> torch.Tensor:
        """Predicted masks (1, K, H, W) in [0, 1] for the cameras (f applied if trained with it)."""
        pred = self.mask_predictor.predict(images[0])  # (K, H, W)
        if not self.noisy_masks:
            return pred[None]
        from model.masks import frame_seed, noisy_mask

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
        return torch.from_numpy(np.stack(out))[None]

    def actions(self, obs: Observation) -> tuple[float, float]:
        """The network's (steer, acceleration) for one observation."""
        images, _ = self.preprocess(obs)
        command = int(obs.command)
        if command > self.config.n_commands:
            command = CMD_FOLLOW
        with torch.no_grad():
            masks = self.masks(images, obs) if self.config.mask_mode != "none" else None
            speed = normalise_speed(torch.tensor([float(obs.speed_mps)]))
            onehot = command_onehot(torch.tensor([command]), self.config.n_commands)
            actions, _ = self.model(images, speed, onehot, masks)
        return float(actions[0, 0]), float(actions[0, 1])

    def act(self, obs: Observation) -> Control:
        steer, acc = self.actions(obs)
        self._step += 1
        return controls_from_actions(steer, acc)


def load_policy_agent(path: str | os.PathLike) -> PolicyAgent:
    """A :class:`PolicyAgent` from a ``sumodrive train`` checkpoint; any problem with the file is a
    one-line :class:`SumodriveError` (wrong format, other renderer appearance version, weights
    that do not fit the stored architecture)."""
    from model.u2net import build_mask_predictor
    from render.version import APPEARANCE_VERSION

    path = Path(path)
    try:
        model, meta = load_checkpoint(path, expected_appearance_version=APPEARANCE_VERSION)
        extra = read_checkpoint(path).extra_state if model.config.mask_mode != "none" else {}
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
    return PolicyAgent(model, meta, predictor, name=str(meta.get("method", "policy")))
