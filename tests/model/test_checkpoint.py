"""Checkpoint format: round trip, atomic write, and the errors a user may meet."""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch

from sumodrive.model.checkpoint import CheckpointError, load_checkpoint, read_checkpoint, save_checkpoint
from sumodrive.model.cilpp import CILpp, CILppConfig

torch.set_num_threads(1)


@pytest.fixture
def small(small_config):
    """The shared small configuration, 6 commands."""
    return small_config(n_commands=6)


META = {
    "method": "attention_loss",
    "preprocessing": {"render_size_px": [300, 300], "resize_to": [64, 64], "normalisation": "imagenet"},
    "appearance_version": 3,
    "dataset_manifest_sha256": "ab" * 32,
}


def trained_like_model(config: CILppConfig) -> CILpp:
    """A model whose BN buffers and weights differ from a fresh one (one train-mode pass)."""
    torch.manual_seed(0)
    model = CILpp(config)
    images = torch.randn(2, config.n_cameras, 3, *config.image_size)
    model.train()(images, torch.rand(2), torch.eye(config.n_commands)[:2])
    with torch.no_grad():
        model.pos_embed.add_(0.01)
    return model.eval()


def inputs(config: CILppConfig):
    g = torch.Generator().manual_seed(5)
    return (
        torch.randn(2, config.n_cameras, 3, *config.image_size, generator=g),
        torch.rand(2, generator=g),
        torch.eye(config.n_commands)[[0, 5]],
    )


def test_round_trip_identical_outputs(tmp_path, small):
    model = trained_like_model(small)
    path = save_checkpoint(tmp_path / "run" / "best.pt", model, small, META)
    assert [p.name for p in path.parent.iterdir()] == ["best.pt"]  # no temporary file left behind
    loaded, meta = load_checkpoint(path, expected_appearance_version=3)
    assert not loaded.training
    assert loaded.config == small
    with torch.no_grad():
        a, atts = model(*inputs(small))
        b, btts = loaded(*inputs(small))
    assert torch.equal(a, b)
    assert all(torch.equal(x, y) for x, y in zip(atts, btts, strict=True))
    assert meta["method"] == "attention_loss"
    assert meta["preprocessing"]["resize_to"] == [64, 64]
    assert meta["command_codes"] == [1, 2, 3, 4, 5, 6]
    assert meta["config"] == small.to_dict()
    assert "git_commit" in meta


def test_overwrite_and_extra_state(tmp_path, small):
    path = tmp_path / "last.pt"
    save_checkpoint(path, CILpp(small), small, META)
    predictor = torch.nn.Conv2d(3, 1, 3)
    save_checkpoint(
        path,
        trained_like_model(small),
        small,
        {**META, "method": "soft_mask"},
        extra_state={"mask_predictor": predictor.state_dict()},
    )
    contents = read_checkpoint(path)
    assert contents.meta["method"] == "soft_mask"
    assert torch.equal(contents.extra_state["mask_predictor"]["weight"], predictor.weight)
    assert torch.equal(contents.state_dict["pos_embed"], trained_like_model(small).pos_embed)


def test_appearance_version_mismatch(tmp_path, small):
    path = save_checkpoint(tmp_path / "c.pt", CILpp(small), small, META)
    with pytest.raises(CheckpointError, match="appearance version 3.*version 4"):
        load_checkpoint(path, expected_appearance_version=4)
    load_checkpoint(path)  # no expectation: accepted


def test_not_a_file(tmp_path):
    with pytest.raises(CheckpointError, match="no checkpoint file"):
        load_checkpoint(tmp_path / "missing.pt")
    with pytest.raises(CheckpointError, match="no checkpoint file"):
        load_checkpoint(tmp_path)


def test_not_a_torch_file(tmp_path):
    path = tmp_path / "notes.pt"
    path.write_text("hello")
    with pytest.raises(CheckpointError, match="not a readable torch file"):
        load_checkpoint(path)


def test_not_a_sumodrive_checkpoint(tmp_path, small):
    path = tmp_path / "bare.pt"
    torch.save(CILpp(small).state_dict(), path)
    with pytest.raises(CheckpointError, match="not a sumodrive checkpoint"):
        load_checkpoint(path)


def test_state_dict_not_matching_config(tmp_path, small):
    path = save_checkpoint(tmp_path / "c.pt", CILpp(small), small, META)
    payload = torch.load(path, weights_only=True)
    payload["meta_json"] = payload["meta_json"].replace('"d_model": 32', '"d_model": 64')
    torch.save(payload, path)
    with pytest.raises(CheckpointError, match="do not match its architecture config"):
        load_checkpoint(path)


def test_save_argument_errors(tmp_path, small):
    model = CILpp(small)
    with pytest.raises(CheckpointError, match="appearance_version"):
        save_checkpoint(tmp_path / "c.pt", model, small, {"method": "cilpp", "preprocessing": {}})
    with pytest.raises(CheckpointError, match="JSON"):
        save_checkpoint(tmp_path / "c.pt", model, small, {**META, "when": object()})
    with pytest.raises(CheckpointError, match="does not describe the model"):
        save_checkpoint(tmp_path / "c.pt", model, replace(small, n_commands=4), META)
    with pytest.raises(CheckpointError, match="reserved"):
        save_checkpoint(tmp_path / "c.pt", model, small, {**META, "config": {}})
    assert list(tmp_path.iterdir()) == []
