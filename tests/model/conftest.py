"""Helpers the model tests share, as fixtures: small network configurations and a tiny dataset."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from sumodrive.harness.data.collect import CollectConfig, collect
from sumodrive.model.cilpp import CILppConfig
from sumodrive.model.presets import CPU

#: A tiny architecture on 48 px images: 3x3 tokens per camera, N = 27; in fp32 (the cpu preset's
#: bf16 path is tested on its own, against this one, in ``test_train``).
_TINY = replace(
    CPU,
    model=replace(CPU.model, backbone_width=8, image_size=(48, 48), d_model=32, n_layers=2, n_heads=2, ffn_dim=64,
                  mlp_dims=(32,)),
    batch_size=8, frame_stride=1, lr=1e-3, precision="fp32", channels_last=False,
)  # fmt: skip


def _collect_tiny(out: Path, image_size_px: int = 48) -> Path:
    """108 frames of town01 (3 episodes of 36 frames), regular traffic, ClearNoon."""
    collect(CollectConfig(town="town01", density="regular", weathers=("ClearNoon",), hours=0.003, out=out, seed=1,
                          image_size_px=image_size_px, max_episode_s=3.6, progress=False))  # fmt: skip
    return out


def _small_config(n_commands: int = 4) -> CILppConfig:
    """A small CIL++ configuration: fast on one CPU thread, same structure."""
    return CILppConfig(
        backbone_depth=18,
        backbone_width=8,
        backbone_cut="layer4",
        image_size=(64, 64),
        n_cameras=3,
        n_commands=n_commands,
        d_model=32,
        n_layers=2,
        n_heads=4,
        ffn_dim=64,
        mlp_dims=(32, 16),
    )


@pytest.fixture(scope="session")
def tiny_preset():
    """The tiny training preset (``CPU`` with a tiny architecture on 48 px images)."""
    return _TINY


@pytest.fixture(scope="session")
def collect_tiny():
    """``collect_tiny(out, image_size_px=48)``: collects the tiny dataset into ``out``, returns ``out``.
    Each module that needs the dataset collects it once, in a module-scoped fixture of its own."""
    return _collect_tiny


@pytest.fixture(scope="session")
def small_config():
    """``small_config(n_commands=4)``: the small CIL++ configuration the network tests share."""
    return _small_config
