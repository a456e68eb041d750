"""The sumodrive checkpoint format: one torch file that is enough to rebuild and run a policy.

File layout (a dict readable with ``torch.load(..., weights_only=True)``)::

    {
      "format": "sumodrive-cilpp",
      "format_version": 1,
      "state_dict": {name: tensor},           # CILpp.state_dict()
      "extra_state": {name: {name: tensor}},  # optional modules, e.g. a Soft/Hard-Mask predictor
      "meta_json": "<JSON string>",           # see below
    }

``meta_json`` holds ``{"config": CILppConfig.to_dict(), "command_codes": [...], ...meta}``, where
the caller's ``meta`` must give at least ``method`` (e.g. "cilpp", "attention_loss", "soft_mask",
"hard_mask"), ``preprocessing`` (render resolution, resize, normalisation used in training) and
``appearance_version`` (the renderer's); ``git_commit`` is filled in when missing. The dataset
manifest hash, training preset and anything else JSON-serialisable may be added.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import torch

from sumodrive.harness.core.atomic import atomic_file
from sumodrive.harness.core.versions import head_commit
from sumodrive.model.cilpp import CILpp, CILppConfig

FORMAT_NAME = "sumodrive-cilpp"
FORMAT_VERSION = 1
#: Keys the caller's ``meta`` must provide.
REQUIRED_META_KEYS = ("method", "preprocessing", "appearance_version")
#: Command codes per command-set size (CIL++ codes, ``harness.core.types``).
COMMAND_CODES = {4: (1, 2, 3, 4), 6: (1, 2, 3, 4, 5, 6)}
_TOP_LEVEL_KEYS = ("format", "format_version", "state_dict", "meta_json")


class CheckpointError(ValueError):
    """A file is not a usable sumodrive checkpoint; the message says why and what to do."""


@dataclass(frozen=True)
class CheckpointContents:
    """What a checkpoint file holds, validated but not yet built into a model.

    state_dict: the CILpp weights; config: the architecture; meta: the decoded ``meta_json``
    (including ``config`` as a dict); extra_state: further modules' state dicts by name.
    """

    state_dict: dict
    config: CILppConfig
    meta: dict
    extra_state: dict = field(default_factory=dict)


def save_checkpoint(
    path: str | os.PathLike,
    model: CILpp,
    config: CILppConfig,
    meta: Mapping,
    extra_state: Mapping[str, Mapping[str, torch.Tensor]] | None = None,
) -> Path:
    """Write ``model``'s weights, ``config`` and ``meta`` to ``path`` atomically; return the path.

    The file is written to a temporary file in the same folder and moved over ``path`` with
    ``os.replace``, so a reader never sees half a checkpoint. ``meta`` must be JSON-serialisable
    and contain :data:`REQUIRED_META_KEYS`; it may not use the reserved keys ``config`` and
    ``command_codes``. ``extra_state`` maps names to state dicts of further modules (a mask
    predictor) that travel in the same file.
    """
    path = Path(path)
    if model.config != config:
        raise CheckpointError(
            f"config does not describe the model: model has {model.config}, config is {config}; pass model.config"
        )
    missing = [k for k in REQUIRED_META_KEYS if k not in meta]
    if missing:
        raise CheckpointError(f"meta lacks required keys {missing}; add them (see model/checkpoint.py)")
    reserved = [k for k in ("config", "command_codes") if k in meta]
    if reserved:
        raise CheckpointError(f"meta may not set reserved keys {reserved}; they are filled from config")
    full_meta = {"config": config.to_dict(), "command_codes": list(COMMAND_CODES[config.n_commands])}
    full_meta.update(meta)
    if full_meta.get("git_commit") is None:
        full_meta["git_commit"] = head_commit()
    try:
        meta_json = json.dumps(full_meta, sort_keys=True)
    except (TypeError, ValueError) as exc:
        raise CheckpointError(f"meta must be JSON-serialisable (str, numbers, lists, dicts): {exc}") from exc
    payload = {
        "format": FORMAT_NAME,
        "format_version": FORMAT_VERSION,
        "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
        "extra_state": {name: {k: v.detach().cpu() for k, v in sd.items()} for name, sd in (extra_state or {}).items()},
        "meta_json": meta_json,
    }
    with atomic_file(path) as f:
        torch.save(payload, f)
    return path


def read_checkpoint(path: str | os.PathLike, device: str | torch.device = "cpu") -> CheckpointContents:
    """Read and validate a checkpoint file without building the model; its tensors are loaded
    onto ``device`` (``torch.load(..., map_location=device, weights_only=True)``)."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"no checkpoint file at {str(path)!r}; pass the path of a .pt file from training")
    try:
        payload = torch.load(path, map_location=torch.device(device), weights_only=True)
    except Exception as exc:  # noqa: BLE001 - any failure here means "not a readable torch file"
        raise CheckpointError(
            f"{str(path)!r} is not a readable torch file of plain tensors ({type(exc).__name__}: {exc}); "
            "pass a checkpoint written by save_checkpoint"
        ) from exc
    if not isinstance(payload, dict) or any(k not in payload for k in _TOP_LEVEL_KEYS):
        have = sorted(payload) if isinstance(payload, dict) else type(payload).__name__
        raise CheckpointError(
            f"{str(path)!r} is not a sumodrive checkpoint: expected keys {list(_TOP_LEVEL_KEYS)}, "
            f"found {have}. A bare state dict (e.g. torchvision weights) goes through "
            "sumodrive.model.resnet.load_torchvision_state_dict"
        )
    if payload["format"] != FORMAT_NAME or payload["format_version"] != FORMAT_VERSION:
        raise CheckpointError(
            f"{str(path)!r} has format {payload['format']!r} v{payload['format_version']}; this code reads "
            f"{FORMAT_NAME!r} v{FORMAT_VERSION}"
        )
    try:
        meta = json.loads(payload["meta_json"])
        config = CILppConfig.from_dict(meta["config"])
    except (TypeError, ValueError, KeyError) as exc:
        raise CheckpointError(f"{str(path)!r} has unreadable metadata or architecture config: {exc}") from exc
    return CheckpointContents(
        state_dict=payload["state_dict"], config=config, meta=meta, extra_state=payload.get("extra_state", {})
    )


def load_checkpoint(
    path: str | os.PathLike,
    expected_appearance_version: str | int | None = None,
    device: str | torch.device = "cpu",
) -> tuple[CILpp, dict]:
    """Rebuild the model from a checkpoint: returns (model in eval mode on ``device``, meta dict).

    With ``expected_appearance_version`` (the current renderer's), a checkpoint trained on images
    of another appearance version is refused: its policy would see images unlike its training data.
    """
    device = torch.device(device)
    contents = read_checkpoint(path, device)
    if expected_appearance_version is not None:
        found = contents.meta.get("appearance_version")
        if found != expected_appearance_version:
            raise CheckpointError(
                f"{str(path)!r} was trained on renderer appearance version {found!r}, but the current "
                f"renderer is version {expected_appearance_version!r}; retrain on data rendered with the "
                "current renderer, or run the renderer version the checkpoint was trained with"
            )
    model = CILpp(contents.config).to(device)
    try:
        model.load_state_dict(contents.state_dict, strict=True)
    except (RuntimeError, TypeError, AttributeError) as exc:
        raise CheckpointError(
            f"{str(path)!r}: its weights do not match its architecture config {contents.config}: {exc}"
        ) from exc
    model.eval()
    return model, contents.meta
