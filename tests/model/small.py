"""A small CIL++ configuration the model tests share: fast on one CPU thread, same structure."""

from model.cilpp import CILppConfig


def small_config(n_commands: int = 4) -> CILppConfig:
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
