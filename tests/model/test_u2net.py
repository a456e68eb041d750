"""The U²-Net mask predictor, train-masks on a real tiny collection, and Soft/Hard-Mask policies
that carry their predictor and drive."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from sumodrive.harness.cli import main
from sumodrive.harness.core.config import load_suite
from sumodrive.harness.core.dataformat import CAMERAS
from sumodrive.harness.core.errors import SumodriveError
from sumodrive.harness.core.types import Observation
from sumodrive.harness.eval.episode import run_episode
from sumodrive.harness.runs.agents import resolve_agent
from sumodrive.model.agent import PolicyAgent, load_policy_agent
from sumodrive.model.checkpoint import read_checkpoint
from sumodrive.model.dataset import list_episodes, read_frame_pngs
from sumodrive.model.train import TrainConfig, train
from sumodrive.model.train_masks import MaskTrainConfig, train_masks
from sumodrive.model.u2net import RSU, U2Net, U2NetConfig, load_mask_predictor, mask_loss

torch.set_num_threads(1)


def test_rsu_and_u2net_keep_the_input_size_for_any_shape():
    torch.manual_seed(0)
    x = torch.randn(2, 4, 13, 22)
    assert RSU(4, 4, 3, 6)(x).shape == (2, 6, 13, 22)
    net = U2Net(U2NetConfig(width=4, heights=(4, 3)))
    for h, w in ((48, 48), (50, 37)):
        fused, sides = net(torch.randn(2, 3, h, w))
        assert fused.shape == (2, 1, h, w) and len(sides) == 3 and all(s.shape == (2, 1, h, w) for s in sides)
    p = net.eval().predict(torch.randn(1, 3, 32, 32))
    assert p.shape == (1, 32, 32) and float(p.min()) >= 0 and float(p.max()) <= 1
    with pytest.raises(ValueError):
        U2NetConfig(heights=(1,))


def test_mask_loss_is_lower_for_the_right_mask():
    target = torch.zeros(1, 1, 8, 8)
    target[..., 2:5, 3:6] = 1
    good = (target * 2 - 1) * 8  # logits agreeing with the target
    assert float(mask_loss(good, [good], target)) < 0.01 < float(mask_loss(-good, [-good], target))


@pytest.fixture(scope="module")
def data(tmp_path_factory, collect_tiny) -> Path:
    return collect_tiny(tmp_path_factory.mktemp("u2net") / "DATA")


@pytest.fixture(scope="module")
def predictor(data, tmp_path_factory, tiny_preset):
    out = tmp_path_factory.mktemp("masks")
    cfg = MaskTrainConfig(data=data, out=out, preset=tiny_preset, epochs=4, batch_size=8, val_fraction=0.34,
                          net=U2NetConfig(width=4, heights=(4, 3)), progress=False)  # fmt: skip
    return train_masks(cfg)


def test_train_masks_lowers_its_loss_and_writes_a_loadable_predictor(predictor):
    losses = [r["train_loss"] for r in predictor.rows]
    assert losses[-1] < 0.8 * losses[0]
    assert all(np.isfinite(r["val_loss"]) for r in predictor.rows)
    assert predictor.metrics.read_text().splitlines()[0] == "epoch,lr,train_loss,val_loss,samples_per_s,wall_s"
    model, meta = load_mask_predictor(predictor.best)
    assert isinstance(model, U2Net) and meta["config"]["width"] == 4 and not model.training
    other = predictor.metrics.with_name("other.pt")
    torch.save({"a": torch.zeros(1)}, other)
    with pytest.raises(SumodriveError, match="not a mask predictor"):
        load_mask_predictor(other)
    with pytest.raises(SumodriveError, match="no mask predictor"):
        load_mask_predictor(predictor.metrics.with_name("missing.pt"))


@pytest.mark.parametrize("method,noisy", [("hard-mask", False), ("soft-mask", True)])
def test_mask_baselines_carry_their_predictor_and_drive(data, predictor, tmp_path, method, noisy, tiny_preset):
    out = tmp_path / method
    res = train(TrainConfig(data=data, out=out, preset=tiny_preset, method=method, epochs=1, noisy_masks=noisy,
                            mask_predictor=predictor.best, val_fraction=0.34, progress=False))  # fmt: skip
    contents = read_checkpoint(res.best)
    assert contents.config.mask_mode == method.split("-")[0]
    assert contents.meta["att_weight"] == 0.0 and contents.meta["noisy_masks"] is noisy
    stored = contents.extra_state["mask_predictor"]
    original, _ = load_mask_predictor(predictor.best)
    assert all(torch.equal(stored[k], v) for k, v in original.state_dict().items())
    agent = resolve_agent(str(res.best))
    assert isinstance(agent, PolicyAgent) and agent.mask_predictor is not None
    assert agent.sensors().modalities == (frozenset({"rgb", "depth"}) if noisy else frozenset({"rgb"}))
    # the fast engine (mask modes included) gives the plain CIL++ forward's actions
    eager = load_policy_agent(res.best, engine="eager")
    episode = list_episodes(data)[0]
    for frame in (4, 17):
        rgb, _, depth = read_frame_pngs(episode, frame)
        obs = Observation(0.0, 3.0, 2, {cam: {"rgb": rgb[k], "depth": depth[k]} for k, cam in enumerate(CAMERAS)})
        got, ref = agent.actions(obs), eager.actions(obs)
        assert max(abs(a - b) for a, b in zip(got, ref, strict=True)) <= 1e-5
    suite = load_suite("quickstart")
    ep = run_episode(suite, 0, suite.weathers[0], 0, agent, max_steps=15)
    assert ep.steps == 15
    assert np.all(np.abs(ep.log.steer) <= 1) and np.all((ep.log.throttle >= 0) & (ep.log.brake <= 1))


def test_a_mask_checkpoint_without_predictor_cannot_drive(data, tmp_path, tiny_preset):
    res = train(TrainConfig(data=data, out=tmp_path / "hm", preset=tiny_preset, method="hard-mask", epochs=1,
                            val_fraction=0.34, progress=False))  # fmt: skip
    with pytest.raises(SumodriveError, match="needs a mask predictor"):
        resolve_agent(str(res.best))


def test_train_masks_cli_errors_are_one_line(data, tmp_path, capsys):
    # the happy path is the API run above (the CLI's cpu preset means a 96 px cache: too slow here)
    assert main(["train-masks", "--data", str(tmp_path / "none"), "--out", str(tmp_path / "o")]) == 2
    assert main(["train-masks", "--data", str(data), "--out", str(tmp_path / "o"), "--epochs", "0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith("error: ") for line in err)
